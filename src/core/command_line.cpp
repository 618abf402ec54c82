#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include <deltalab/core/command_line.h>

namespace deltalab::core {

bool parseNumber(const std::string& text, double* out) {
    if (text.empty()) {
        return false;
    }
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v)) {
        return false;
    }
    // strtod accepts "inf", "nan" and hex floats; a robot's numbers are plain decimals.
    for (char c : text) {
        if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.' ||
              c == 'e' || c == 'E')) {
            return false;
        }
    }
    *out = v;
    return true;
}

CommandLine::CommandLine(const std::vector<std::string>& tokens, const CommandLineSpec& spec) {
    for (std::size_t i = 0; i < tokens.size(); ++i) {
        const std::string& t = tokens[i];
        double ignored = 0;
        if (parseNumber(t, &ignored) || t.size() < 2 || t[0] != '-') {
            if (!spec.positionals) {
                fail(CommandLineProblem::UnexpectedArgument, t);
                return;
            }
            m_positionals.push_back(t);
            continue;
        }
        if (t[1] != '-') {
            const auto alias = spec.aliases.find(t[1]);
            if (t.size() != 2 || alias == spec.aliases.end()) {
                fail(CommandLineProblem::UnknownOption, t);
                return;
            }
            m_options.push_back({alias->second, {}});
            continue;
        }
        std::string name = t.substr(2);
        std::optional<std::string> inlineValue;
        if (const auto eq = name.find('='); eq != std::string::npos && eq > 0) {
            inlineValue = name.substr(eq + 1);
            name = name.substr(0, eq);
        }
        if (spec.flags.count(name) != 0) {
            if (inlineValue) {
                fail(CommandLineProblem::FlagWithValue, "--" + name);
                return;
            }
            m_options.push_back({name, {}});
        } else if (spec.valueOptions.count(name) != 0) {
            if (inlineValue) {
                m_options.push_back({name, *inlineValue});
            } else if (i + 1 < tokens.size()) {
                m_options.push_back({name, tokens[++i]});
            } else {
                fail(CommandLineProblem::MissingValue, "--" + name);
                return;
            }
        } else {
            fail(CommandLineProblem::UnknownOption, "--" + name);
            return;
        }
    }
}

void CommandLine::fail(CommandLineProblem problem, std::string offender) {
    m_problem = problem;
    m_offender = std::move(offender);
}

bool CommandLine::flag(const std::string& name) const {
    for (const Option& o : m_options) {
        if (o.name == name) {
            return true;
        }
    }
    return false;
}

std::optional<std::string> CommandLine::value(const std::string& name) const {
    for (auto it = m_options.rbegin(); it != m_options.rend(); ++it) {
        if (it->name == name) {
            return it->value;
        }
    }
    return std::nullopt;
}

} // namespace deltalab::core
