#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <deltalab/core/command_line.h>

namespace {

using deltalab::core::CommandLine;
using deltalab::core::CommandLineProblem;
using deltalab::core::CommandLineSpec;

CommandLineSpec robotSpec(bool positionals) {
    CommandLineSpec spec;
    spec.valueOptions = {"port", "speed"};
    spec.flags = {"json", "help"};
    spec.aliases = {{'h', "help"}};
    spec.positionals = positionals;
    return spec;
}

struct ProblemCase {
    const char* name;
    std::vector<std::string> tokens;
    bool positionals;
    CommandLineProblem problem;
    const char* offender;
};

class CommandLineProblems : public ::testing::TestWithParam<ProblemCase> {};

TEST_P(CommandLineProblems, NameWhatIsWrongAsTyped) {
    const ProblemCase& c = GetParam();
    const CommandLine line(c.tokens, robotSpec(c.positionals));
    EXPECT_EQ(line.problem(), c.problem);
    EXPECT_EQ(line.offender(), c.offender);
}

INSTANTIATE_TEST_SUITE_P(
    CommandLine, CommandLineProblems,
    ::testing::Values(
        ProblemCase{
            "UnknownLong", {"1", "--fast"}, true, CommandLineProblem::UnknownOption, "--fast"},
        ProblemCase{"UnknownLongWithValue",
                    {"--fast=2"},
                    true,
                    CommandLineProblem::UnknownOption,
                    "--fast"},
        ProblemCase{"UnknownShort", {"-x"}, true, CommandLineProblem::UnknownOption, "-x"},
        ProblemCase{"AliasWithValue", {"-h=1"}, true, CommandLineProblem::UnknownOption, "-h=1"},
        ProblemCase{
            "FlagWithValue", {"--json=1"}, true, CommandLineProblem::FlagWithValue, "--json"},
        ProblemCase{"MissingValue", {"--port"}, true, CommandLineProblem::MissingValue, "--port"},
        ProblemCase{"PositionalRefused",
                    {"--json", "-5"},
                    false,
                    CommandLineProblem::UnexpectedArgument,
                    "-5"},
        ProblemCase{"FirstProblemWins",
                    {"stray", "--fast"},
                    false,
                    CommandLineProblem::UnexpectedArgument,
                    "stray"}),
    [](const ::testing::TestParamInfo<ProblemCase>& p) { return std::string(p.param.name); });

TEST(CommandLine, NegativeNumbersAreValues) {
    const CommandLine line({"-10", "5", "--port", "-3", "-1.5e2"}, robotSpec(true));
    ASSERT_EQ(line.problem(), CommandLineProblem::None);
    EXPECT_EQ(line.positionals(), (std::vector<std::string>{"-10", "5", "-1.5e2"}));
    EXPECT_EQ(line.value("port"), "-3");
}

TEST(CommandLine, KeepsTheOrderAndTheLastValueWins) {
    const CommandLine line({"--speed=2", "-h", "--port", "1502", "--speed", "3"}, robotSpec(false));
    ASSERT_EQ(line.problem(), CommandLineProblem::None);
    ASSERT_EQ(line.options().size(), 4u);
    EXPECT_EQ(line.options()[0].name, "speed");
    EXPECT_EQ(line.options()[0].value, "2");
    EXPECT_EQ(line.options()[1].name, "help");
    EXPECT_EQ(line.value("speed"), "3");
    EXPECT_TRUE(line.flag("help"));
    EXPECT_FALSE(line.flag("json"));
    EXPECT_FALSE(line.value("unused").has_value());
}

TEST(CommandLine, AValueOptionTakesTheNextTokenWhateverItLooksLike) {
    const CommandLine line({"--port", "--json"}, robotSpec(true));
    ASSERT_EQ(line.problem(), CommandLineProblem::None);
    EXPECT_EQ(line.value("port"), "--json");
    EXPECT_FALSE(line.flag("json"));
}

TEST(CommandLine, ParseNumberTakesOnlyPlainDecimals) {
    double v = 0;
    EXPECT_TRUE(deltalab::core::parseNumber("-12.5", &v));
    EXPECT_DOUBLE_EQ(v, -12.5);
    for (const char* text : {"", "inf", "nan", "0x10", "1e999", "5mm", " 5"}) {
        EXPECT_FALSE(deltalab::core::parseNumber(text, &v)) << text;
    }
}

} // namespace
