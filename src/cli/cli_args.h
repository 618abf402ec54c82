#pragma once

/// deltactl's command line: core's `CommandLine` (positional values, `--name value`,
/// `--name=value`, flags; a token that reads as a number is a value, so
/// `deltactl fk 38 -19 64` works as typed) with deltactl's wording of its problems.

#include <set>
#include <string>
#include <vector>

#include <deltalab/core/command_line.h>

namespace deltalab::cli {

using core::parseNumber;

class CliArgs : public core::CommandLine {
public:
    /// `valueOptions` take a value, `flags` do not; anything else starting with '-' is an error.
    CliArgs(const std::vector<std::string>& tokens, const std::set<std::string>& valueOptions,
            const std::set<std::string>& flags);

    /// Empty when parsing succeeded, else a sentence for "error: …".
    const std::string& error() const { return m_error; }

private:
    std::string m_error;
};

/// Splits "a,b,c" into finite numbers; false (with `error` set) on a bad or missing item.
bool parseNumberList(const std::string& text, std::size_t expected, std::vector<double>* out,
                     std::string* error);

} // namespace deltalab::cli
