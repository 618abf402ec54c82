#pragma once

/// The one command-line splitter deltactl and deltasim share: positional values,
/// `--name value`, `--name=value`, flags and single-letter aliases (`-h`). A token that reads
/// as a number is a value even when it starts with '-', so `deltactl move -10 5 3` works as
/// typed, and an option that takes a value always takes the next token. What the values mean
/// and how a problem is worded stay with each program.

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace deltalab::core {

/// Why a command line could not be split.
enum class CommandLineProblem {
    None,
    UnknownOption,      ///< `--name` or `-x` that is neither a flag nor a value option
    UnexpectedArgument, ///< a positional value where the program takes none
    FlagWithValue,      ///< `--flag=value`
    MissingValue,       ///< a value option as the last token
};

struct CommandLineSpec {
    std::set<std::string> valueOptions;  ///< long names without "--" that take a value
    std::set<std::string> flags;         ///< long names without "--" that take none
    std::map<char, std::string> aliases; ///< `-h` → "help": a letter for a flag
    bool positionals = true;             ///< false: any positional value is a problem
};

class CommandLine {
public:
    /// One option as given, in command-line order; a flag's value is empty.
    struct Option {
        std::string name; ///< without "--"
        std::string value;
    };

    CommandLine(const std::vector<std::string>& tokens, const CommandLineSpec& spec);

    CommandLineProblem problem() const { return m_problem; }
    /// What the problem is about as typed: "--name" (without "=value") or the whole token.
    const std::string& offender() const { return m_offender; }

    const std::vector<std::string>& positionals() const { return m_positionals; }
    const std::vector<Option>& options() const { return m_options; }
    bool flag(const std::string& name) const;
    /// The last value given for `name`.
    std::optional<std::string> value(const std::string& name) const;

private:
    void fail(CommandLineProblem problem, std::string offender);

    std::vector<std::string> m_positionals;
    std::vector<Option> m_options;
    CommandLineProblem m_problem = CommandLineProblem::None;
    std::string m_offender;
};

/// True when the whole of `text` is a finite plain decimal number; the value goes to `out`.
bool parseNumber(const std::string& text, double* out);

} // namespace deltalab::core
