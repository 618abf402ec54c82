// Hostile sizes: every stage (parser, checker, printer, runner) walks an expression
// recursively, so the parser bounds nesting and length with an error at the offending token
// instead of letting a deep tree exhaust the stack.

#include <string>

#include <gtest/gtest.h>

#include <deltalab/core/delta_kinematics.h>
#include <deltalab/core/dry_run_port.h>
#include <deltalab/core/program_runner.h>
#include <deltalab/core/tp_checker.h>
#include <deltalab/core/tp_parser.h>
#include <deltalab/core/tp_printer.h>

namespace deltalab::core::tp {
namespace {

std::string repeat(const std::string& s, std::size_t n) {
    std::string out;
    out.reserve(s.size() * n);
    for (std::size_t i = 0; i < n; ++i) {
        out += s;
    }
    return out;
}

/// Runs the program on a dry-run port until it ends (bounded by simulated time).
RunState runDry(const ParseResult& parsed) {
    DeltaKinematics kin;
    DryRunPort port;
    ProgramRunner runner(port, kin);
    port.attach(&runner);
    if (runner.start(parsed.program, PointList{}) != RunResult::Ok) {
        return RunState::Idle;
    }
    DryRunPort::run(runner, port, 0.01, 10);
    return runner.state();
}

struct Hostile {
    const char* name;
    std::string source;
    std::size_t column; ///< where the one problem is reported (line 1)
    const char* message;
};

void PrintTo(const Hostile& h, std::ostream* os) {
    *os << h.name;
}

class TpLimits : public ::testing::TestWithParam<Hostile> {};

const char* const kTooDeep =
    "expression nested too deeply: more than 32 levels of parentheses and unary operators";
const char* const kTooLong = "expression too long: more than 256 operators in a line";

TEST_P(TpLimits, HostileExpressionIsOneErrorAndNoStageCrashes) {
    const Hostile& h = GetParam();
    const ParseResult parsed = TpParser::parse(h.source);
    const std::vector<Problem> problems = TpChecker::check(parsed);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].toString(), "1:" + std::to_string(h.column) + ": " + h.message);
    EXPECT_LT(TpPrinter::print(parsed.program).size(), 8u); // the broken line prints empty
    EXPECT_EQ(runDry(parsed), RunState::Failed);            // "syntax error" at that line
}

INSTANTIATE_TEST_SUITE_P(
    HostileInput, TpLimits,
    ::testing::Values(
        // 5000 nested parentheses: the 33rd '(' is column 5 + 32.
        Hostile{"NestedParentheses", "R[1]=" + repeat("(", 5000) + "1" + repeat(")", 5000) + " ;\n",
                38, kTooDeep},
        // 50k-term chains: the 257th operator is at column 5 + 2 * 256 + 1.
        Hostile{"PlusChain", "R[1]=1" + repeat("+1", 49999) + " ;\n", 519, kTooLong},
        Hostile{"AndChain", "R[1]=1" + repeat(" AND 1", 49999) + " ;\n", 5 + 6 * 256 + 3, kTooLong},
        Hostile{"NotChain", "R[1]=" + repeat("NOT ", 50000) + "1 ;\n", 6 + 4 * 32, kTooDeep},
        Hostile{"UnaryMinusChain", "R[1]=" + repeat("-", 50000) + "1 ;\n", 38, kTooDeep},
        Hostile{"DeepCondition", "WAIT " + repeat("(", 40) + "DI[1]" + repeat(")", 40) + " ;\n",
                6 + 32, kTooDeep},
        Hostile{"LongForBound", "FOR R[1]=1 TO 1" + repeat("*1", 300) + " ;\n", 16 + 2 * 256,
                kTooLong}));

TEST(TpLimits, ExpressionsAtTheLimitsParseCheckPrintAndRun) {
    const std::string deep =
        "R[1]=" + repeat("(", 16) + repeat("-", 16) + "1" + repeat(")", 16) + " ;\n";
    const std::string longest = "R[2]=1" + repeat("+1", 256) + " ;\n";
    const ParseResult parsed = TpParser::parse(deep + longest);
    ASSERT_TRUE(TpChecker::check(parsed).empty());
    const std::string printed = TpPrinter::print(parsed.program);
    EXPECT_EQ(TpPrinter::print(TpParser::parse(printed).program), printed);

    DeltaKinematics kin;
    DryRunPort port;
    ProgramRunner runner(port, kin);
    port.attach(&runner);
    ASSERT_EQ(runner.start(parsed.program, PointList{}), RunResult::Ok);
    DryRunPort::run(runner, port, 0.01, 10);
    EXPECT_EQ(runner.state(), RunState::Finished);
    EXPECT_EQ(runner.registers().at(1), 1.0); // sixteen negations of 1
    EXPECT_EQ(runner.registers().at(2), 257.0);
}

} // namespace
} // namespace deltalab::core::tp
