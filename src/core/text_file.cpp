#include <cerrno>
#include <system_error>
#include <utility>

#include <deltalab/core/text_file.h>

#if !defined(_WIN32)
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#else
#include <filesystem>
#include <fstream>
#endif

namespace deltalab::core {

namespace {

std::string systemMessage(int errorNumber) {
    return std::generic_category().message(errorNumber);
}

TextFileRead failed(TextFileStatus status, std::string reason = {}) {
    TextFileRead r;
    r.status = status;
    r.reason = std::move(reason);
    return r;
}

} // namespace

std::string TextFileRead::describe(std::size_t maxBytes) const {
    switch (status) {
    case TextFileStatus::Ok: return {};
    case TextFileStatus::CannotOpen: return "cannot open: " + reason;
    case TextFileStatus::NotRegularFile: return "not a regular file";
    case TextFileStatus::TooLarge:
        return "the file is larger than " + std::to_string(maxBytes) + " bytes";
    case TextFileStatus::ReadFailed: return "cannot read the file: " + reason;
    }
    return {};
}

#if !defined(_WIN32)

TextFileRead readTextFile(const std::string& path, std::size_t maxBytes) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
        return failed(TextFileStatus::CannotOpen, systemMessage(errno));
    }
    if (!S_ISREG(st.st_mode)) {
        return failed(TextFileStatus::NotRegularFile);
    }
    // O_NONBLOCK: should the path be swapped for a FIFO after the check, open() still returns
    // at once, and the fstat below refuses it.
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        return failed(TextFileStatus::CannotOpen, systemMessage(errno));
    }
    TextFileRead r;
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd);
        return failed(TextFileStatus::NotRegularFile);
    }
    if (static_cast<unsigned long long>(st.st_size) > maxBytes) {
        ::close(fd);
        return failed(TextFileStatus::TooLarge);
    }
    char buffer[65536];
    for (;;) {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n < 0) {
            if (errno == EINTR) {
                continue;
            }
            const int e = errno;
            ::close(fd);
            return failed(TextFileStatus::ReadFailed, systemMessage(e));
        }
        if (n == 0) {
            break;
        }
        r.text.append(buffer, static_cast<std::size_t>(n));
        if (r.text.size() > maxBytes) { // the file grew while being read
            ::close(fd);
            return failed(TextFileStatus::TooLarge);
        }
    }
    ::close(fd);
    r.status = TextFileStatus::Ok;
    return r;
}

#else

TextFileRead readTextFile(const std::string& path, std::size_t maxBytes) {
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (ec) {
        return failed(TextFileStatus::CannotOpen, ec.message());
    }
    if (!std::filesystem::is_regular_file(status)) {
        return failed(TextFileStatus::NotRegularFile);
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        return failed(TextFileStatus::CannotOpen, systemMessage(errno));
    }
    TextFileRead r;
    char buffer[65536];
    while (in) {
        in.read(buffer, sizeof buffer);
        r.text.append(buffer, static_cast<std::size_t>(in.gcount()));
        if (r.text.size() > maxBytes) {
            return failed(TextFileStatus::TooLarge);
        }
    }
    if (in.bad()) {
        return failed(TextFileStatus::ReadFailed, "I/O error");
    }
    r.status = TextFileStatus::Ok;
    return r;
}

#endif

} // namespace deltalab::core
