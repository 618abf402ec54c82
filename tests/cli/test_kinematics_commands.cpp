#include <sstream>

#include <gtest/gtest.h>

#include "commands.h"

namespace deltalab::cli {
namespace {

struct CommandRun {
    int code;
    std::string out;
    std::string err;
};

CommandRun run(int (*command)(const Tokens&, std::ostream&, std::ostream&), const Tokens& args) {
    std::ostringstream out, err;
    const int code = command(args, out, err);
    return {code, out.str(), err.str()};
}

struct CliCase {
    const char* name;
    bool forward;
    Tokens args;
    int code;
    const char* out; ///< exact stdout, or "" when failing
    const char* err; ///< substring of stderr, or "" when succeeding
};

void PrintTo(const CliCase& c, std::ostream* os) {
    *os << c.name;
}

class DeltactlKinematics : public ::testing::TestWithParam<CliCase> {};

TEST_P(DeltactlKinematics, PrintsValuesOrExplainsTheError) {
    const CliCase& c = GetParam();
    const CommandRun r = run(c.forward ? runFk : runIk, c.args);
    EXPECT_EQ(r.code, c.code) << r.err;
    EXPECT_EQ(r.out, c.out);
    if (*c.err == '\0') {
        EXPECT_EQ(r.err, "");
    } else {
        EXPECT_NE(r.err.find(c.err), std::string::npos) << r.err;
        EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
    }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, DeltactlKinematics,
    ::testing::Values(
        // Values from an independent Newton solution of the sphere equations (tests/core).
        CliCase{
            "FkNegativeAngleAsTyped", true, {"38", "-19", "64"}, 0, "87.727 9.232 -156.287\n", ""},
        CliCase{"FkZeroIsNotNegativeZero", true, {"0", "0", "0"}, 0, "0.000 0.000 -97.047\n", ""},
        CliCase{"FkJson",
                true,
                {"38", "-19", "64", "--json"},
                0,
                "{\"x\": 87.727, \"y\": 9.232, \"z\": -156.287}\n",
                ""},
        CliCase{
            "IkNegativeCoordinates", false, {"0", "-50", "-200"}, 0, "15.052 49.313 49.313\n", ""},
        CliCase{"IkJsonBeforeValues",
                false,
                {"--json", "0", "0", "-250"},
                0,
                "{\"a1\": 52.502, \"a2\": 52.502, \"a3\": 52.502}\n",
                ""},
        CliCase{"FkOtherGeometry",
                true,
                {"20", "-10", "45", "--geometry", "567,152,524,1244", "--limits=-40,90"},
                0,
                "544.140 4.175 -1112.776\n",
                ""},
        CliCase{"IkOutsideWorkspace", false, {"0", "0", "-400"}, 2, "", "outside the workspace"},
        CliCase{"IkJointLimitNamesJoint", false, {"80", "40", "-280"}, 2, "", "joint 1 at 90.083"},
        CliCase{"IkNarrowLimitsNameJoint",
                false,
                {"0", "0", "-250", "--limits", "-10,40"},
                2,
                "",
                "joint 1"},
        CliCase{"IkAboveBase", false, {"0", "0", "5"}, 2, "", "z must be < 0"},
        CliCase{"FkOutsideLimits", true, {"0", "95", "0"}, 2, "", "joint 2 at 95.000"},
        CliCase{"FkTooFewValues", true, {"1", "2"}, 2, "", "expected 3 numbers"},
        CliCase{"FkNotANumber", true, {"1", "x", "2"}, 2, "", "'x' is not a number"},
        CliCase{"FkNaNIsNotANumber", true, {"1", "nan", "2"}, 2, "", "'nan' is not a number"},
        CliCase{
            "FkUnknownOption", true, {"1", "2", "3", "--fast"}, 2, "", "unknown option '--fast'"},
        CliCase{
            "FkBadGeometryList", true, {"1", "2", "3", "--geometry", "1,2,3"}, 2, "", "--geometry"},
        CliCase{"FkInvalidGeometry",
                true,
                {"1", "2", "3", "--geometry", "457,115,-112,232"},
                2,
                "",
                "invalid geometry: rf"},
        CliCase{
            "IkMissingOptionValue", false, {"0", "0", "-200", "--limits"}, 2, "", "needs a value"}),
    [](const auto& p) { return std::string(p.param.name); });

TEST(DeltactlWorkspace, PrintsVolumeAndZRange) {
    const CommandRun r = run(runWorkspace, {"--cell", "5"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("volume "), std::string::npos);
    // z range of the lab robot: all arms at 89° (bottom) and at −20° (top).
    EXPECT_NE(r.out.find("z -320.998 -72.234 mm"), std::string::npos) << r.out;
}

TEST(DeltactlWorkspace, JsonHasTheSameFigures) {
    const CommandRun r = run(runWorkspace, {"--json", "--cell", "5"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("\"z_min_mm\": -320.998"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"z_max_mm\": -72.234"), std::string::npos) << r.out;
}

TEST(DeltactlWorkspace, RejectsTinyCells) {
    const CommandRun r = run(runWorkspace, {"--cell", "0.01"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--cell"), std::string::npos);
}

TEST(DeltactlWorkspace, AHugeRobotExits2NamingTheLimitAndTheCellToUse) {
    // Used to abort on std::bad_alloc.
    const CommandRun r = run(runWorkspace, {"--geometry", "1000000,1000000,1000000,1000000"});
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err.rfind("error: the workspace needs ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(" cells of 4.000 mm, more than the limit of 20000000 cells; use --cell "),
              std::string::npos)
        << r.err;
    // The cell it names is refused no more for its size: 0.1 mm less still is.
    const std::size_t at = r.err.find("--cell ") + 7;
    const std::string cell = r.err.substr(at, r.err.find(' ', at) - at);
    const double mm = std::stod(cell);
    EXPECT_GT(mm, 4.0);
    const CommandRun finer = run(runWorkspace, {"--geometry", "1000000,1000000,1000000,1000000",
                                                "--cell", formatValue(mm - 0.1)});
    EXPECT_EQ(finer.code, 2);
    EXPECT_NE(finer.err.find("more than the limit"), std::string::npos) << finer.err;
}

TEST(DeltactlDemo, ShowsTheLabRobotWithoutPretendingAGui) {
    const CommandRun r = run(runDemo, {});
    ASSERT_EQ(r.code, 0);
    EXPECT_NE(r.out.find("f 457.000"), std::string::npos);
    EXPECT_NE(r.out.find("38.000 -19.000 64.000  ->  87.727 9.232 -156.287"), std::string::npos);
}

TEST(FormatValue, RoundsToThreeDecimalsWithoutNegativeZero) {
    EXPECT_EQ(formatValue(-0.0004), "0.000");
    EXPECT_EQ(formatValue(-0.0006), "-0.001");
    EXPECT_EQ(formatValue(12.3456), "12.346");
}

} // namespace
} // namespace deltalab::cli
