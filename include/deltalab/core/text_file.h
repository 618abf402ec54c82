#pragma once

/// Reading a whole text file that a user named (a point list, a program), safely: anything that
/// is not a regular file — a FIFO with no writer, a device, a directory — is refused before it
/// is opened for reading, so no read can block forever or never end; a file larger than the
/// caller's bound is refused without reading it all.

#include <cstddef>
#include <string>

namespace deltalab::core {

enum class TextFileStatus {
    Ok,
    CannotOpen,     ///< missing, no permission…
    NotRegularFile, ///< a FIFO, socket, device or directory
    TooLarge,       ///< more than the caller's maxBytes
    ReadFailed,     ///< an I/O error while reading
};

struct TextFileRead {
    TextFileStatus status = TextFileStatus::CannotOpen;
    std::string text;   ///< the whole file when ok
    std::string reason; ///< the system's reason for CannotOpen / ReadFailed

    bool ok() const { return status == TextFileStatus::Ok; }
    /// What went wrong, without the path: "not a regular file", "cannot open: No such file or
    /// directory", "the file is larger than 16777216 bytes"; "" when ok.
    std::string describe(std::size_t maxBytes) const;
};

/// Reads the file at `path` whole, refusing more than `maxBytes` [bytes].
TextFileRead readTextFile(const std::string& path, std::size_t maxBytes);

} // namespace deltalab::core
