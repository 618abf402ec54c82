#include "cli_args.h"

#include <sstream>

namespace deltalab::cli {

namespace {

std::string describe(const core::CommandLine& line) {
    const std::string& what = line.offender();
    switch (line.problem()) {
    case core::CommandLineProblem::None: return {};
    case core::CommandLineProblem::UnknownOption:
    case core::CommandLineProblem::UnexpectedArgument: return "unknown option '" + what + "'";
    case core::CommandLineProblem::FlagWithValue: return "option '" + what + "' takes no value";
    case core::CommandLineProblem::MissingValue: return "option '" + what + "' needs a value";
    }
    return {};
}

} // namespace

bool parseNumberList(const std::string& text, std::size_t expected, std::vector<double>* out,
                     std::string* error) {
    out->clear();
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        double v = 0;
        if (!parseNumber(item, &v)) {
            *error = "'" + item + "' in '" + text + "' is not a number";
            return false;
        }
        out->push_back(v);
    }
    if (out->size() != expected || (!text.empty() && text.back() == ',')) {
        *error = "'" + text + "' must be " + std::to_string(expected) + " comma-separated numbers";
        return false;
    }
    return true;
}

CliArgs::CliArgs(const std::vector<std::string>& tokens, const std::set<std::string>& valueOptions,
                 const std::set<std::string>& flags)
    : core::CommandLine(tokens, core::CommandLineSpec{valueOptions, flags, {}, true})
    , m_error(describe(*this)) {}

} // namespace deltalab::cli
