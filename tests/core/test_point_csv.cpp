// PointCsv: the point-list file format of docs/design.md §6 — the original tool's headerless rows,
// the header format, world points, and all-or-nothing loading / atomic saving.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <future>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>

#include <deltalab/core/delta_kinematics.h>
#include <deltalab/core/point_csv.h>
#include <deltalab/core/point_list.h>
#include <deltalab/core/text_file.h>

namespace fs = std::filesystem;
using deltalab::core::DeltaGeometry;
using deltalab::core::DeltaKinematics;
using deltalab::core::JointAngles;
using deltalab::core::PointCsv;
using deltalab::core::PointList;
using deltalab::core::Position;
using deltalab::core::TaughtPoint;

namespace {

struct CaseName {
    template <typename P>
    std::string operator()(const ::testing::TestParamInfo<P>& param) const {
        return param.param.name;
    }
};

std::string dataFile(const std::string& name) {
    return std::string(DELTALAB_TEST_DATA_DIR) + "/" + name;
}

TaughtPoint point(const std::string& label, JointAngles a, Eigen::Vector3d v = {0, 0, 0}) {
    TaughtPoint p;
    p.label = label;
    p.anglesDeg = a;
    p.speedsDegPerS = v;
    return p;
}

std::string slurp(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void spit(const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
}

/// A fresh directory per test, removed afterwards.
class ScratchDir {
public:
    ScratchDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        std::string name =
            std::string("deltalab-csv-") + info->name() + "-" + std::to_string(::getpid());
        for (char& c : name) {
            if (c == '/') {
                c = '_';
            }
        }
        m_path = fs::temp_directory_path() / name;
        fs::remove_all(m_path);
        fs::create_directories(m_path);
    }
    ~ScratchDir() {
        std::error_code ec;
        fs::remove_all(m_path, ec);
    }
    const fs::path& path() const { return m_path; }
    /// Every entry's name, sorted: to see that no temporary file was left behind.
    std::vector<std::string> entries() const {
        std::vector<std::string> out;
        for (const auto& e : fs::directory_iterator(m_path)) {
            out.push_back(e.path().filename().string());
        }
        std::sort(out.begin(), out.end());
        return out;
    }

private:
    fs::path m_path;
};

/// z of the effector when all three motors are at θ (x = y = 0), by plain trigonometry from the
/// lab robot's dimensions — independent of DeltaKinematics.
double symmetricZ(double thetaDeg) {
    const double f = 457, e = 115, rf = 112, re = 232;
    const double t = thetaDeg * M_PI / 180.0;
    const double gap = f / (2 * std::sqrt(3.0)) + rf * std::cos(t) - e / (2 * std::sqrt(3.0));
    return -rf * std::sin(t) - std::sqrt(re * re - gap * gap);
}

} // namespace

TEST(PointCsv, ReadsTheOriginalToolsHeaderlessFile) {
    // Written by the original tool: CRLF, a blank line, label + angles + speeds + trailing comma.
    const auto result = PointCsv::read(dataFile("original_tool.csv"), DeltaKinematics());
    ASSERT_TRUE(result.ok) << result.error.toString();
    const PointList expected({point("P[1]", {10, 20, 30}),
                              point("P[2]", {-5.5, 12.25, 40}, {15, 15, 15}),
                              point("P[3]", {0, 0, 0})});
    EXPECT_EQ(result.points, expected);
}

TEST(PointCsv, ReadsTheHeaderFormatWithBomAndCrlfIgnoringXyz) {
    const auto result = PointCsv::read(dataFile("header_bom_crlf.csv"), DeltaKinematics());
    ASSERT_TRUE(result.ok) << result.error.toString();
    ASSERT_EQ(result.points.size(), 2u);
    EXPECT_EQ(result.points[0], point("Perch", {10, 20, 30}, {30, 40, 50}));
    EXPECT_EQ(result.points[1], point("P[2]", {0, 0, 0}));
}

TEST(PointCsv, SolvesWorldPointsThroughInverseKinematics) {
    const DeltaKinematics kin;
    const auto result = PointCsv::read(dataFile("world_points.csv"), kin);
    ASSERT_TRUE(result.ok) << result.error.toString();
    ASSERT_EQ(result.points.size(), 2u);
    // (0, 0, z(30°)) is where all three motors at 30° put the effector.
    EXPECT_EQ(result.points[0].label, "Centre");
    for (Eigen::Index j = 0; j < 3; ++j) {
        EXPECT_NEAR(result.points[0].anglesDeg[j], 30.0, 1e-9);
    }
    EXPECT_NEAR(symmetricZ(30), -180.56725091291045, 1e-9);
    const auto fk = kin.forward(result.points[1].anglesDeg);
    ASSERT_TRUE(fk.ok());
    EXPECT_NEAR((fk.position - Position(20, -30, -200)).norm(), 0.0, 1e-9);
    EXPECT_EQ(result.points[1].speedsDegPerS, Eigen::Vector3d::Zero());
}

struct GoodCase {
    const char* name;
    std::string text;
    std::vector<TaughtPoint> expected;
};

class PointCsvGood : public ::testing::TestWithParam<GoodCase> {};

TEST_P(PointCsvGood, ReadsAsExpected) {
    const auto result = PointCsv::readText(GetParam().text, "mem.csv", DeltaKinematics());
    ASSERT_TRUE(result.ok) << result.error.toString();
    EXPECT_EQ(result.points, PointList(GetParam().expected));
}

INSTANTIATE_TEST_SUITE_P(
    PointCsv, PointCsvGood,
    ::testing::Values(
        GoodCase{"HeaderlessNoSpeeds", "P[1],10,20,30,\n", {point("P[1]", {10, 20, 30})}},
        GoodCase{"HeaderlessNoTrailingComma",
                 "P[1],10,20,30,1,2,3\n",
                 {point("P[1]", {10, 20, 30}, {1, 2, 3})}},
        GoodCase{"HeaderlessSomeSpeeds", "P[4],1,2,3,7\n", {point("P[4]", {1, 2, 3}, {7, 0, 0})}},
        GoodCase{"HeaderlessEmptyLabelGetsRowLabel",
                 "P[1],1,1,1,\n,2,2,2,\n",
                 {point("P[1]", {1, 1, 1}), point("P[2]", {2, 2, 2})}},
        GoodCase{"NoFinalNewline", "P[1],10,20,30,0,0,0,", {point("P[1]", {10, 20, 30})}},
        GoodCase{"SpacesAndPlusSigns",
                 "  P[1] , +10 ,\t20, 3e1 ,0,0,0,\n",
                 {point("P[1]", {10, 20, 30})}},
        GoodCase{"HeaderWithoutXyz",
                 "point,a1,a2,a3,v1,v2,v3\nHome,0,0,0,10,10,10\n",
                 {point("Home", {0, 0, 0}, {10, 10, 10})}},
        GoodCase{"HeaderAnyOrderAndCase",
                 "A3,A1,Label,A2\n30,10,Pick,20\n",
                 {point("Pick", {10, 20, 30})}},
        GoodCase{"HeaderRowsWithTrailingComma",
                 "point,a1,a2,a3,\nP[1],1,2,3,\n",
                 {point("P[1]", {1, 2, 3})}},
        GoodCase{"HeaderOnly", "point,a1,a2,a3,v1,v2,v3,x,y,z\n", {}},
        GoodCase{"EmptyFile", "", {}}, GoodCase{"OnlyBlankLines", "\r\n  \n\n", {}},
        GoodCase{"XyzColumnsAreIgnoredWhenAnglesAreGiven",
                 "point,a1,a2,a3,x,y,z\nP[1],0,0,0,999,not a number,\n",
                 {point("P[1]", {0, 0, 0})}},
        GoodCase{"QuotedLabels",
                 "point,a1,a2,a3\n\"pick, left\",1,2,3\n\"say \"\"hi\"\"\",4,5,6\n",
                 {point("pick, left", {1, 2, 3}), point("say \"hi\"", {4, 5, 6})}}),
    CaseName());

TEST(PointCsv, WorldPointNeedingAJointOutsideItsLimitsIsRefused) {
    // Where θ = (-30, 20, 20) puts the effector on a robot without the -20° stop.
    DeltaGeometry wide;
    wide.setAllLimits({-90, 90});
    const auto fk = DeltaKinematics(wide).forward(JointAngles(-30, 20, 20));
    ASSERT_TRUE(fk.ok());
    char row[128];
    std::snprintf(row, sizeof row, "x,y,z\n%.17g,%.17g,%.17g\n", fk.position.x(), fk.position.y(),
                  fk.position.z());
    const auto onWide = PointCsv::readText(row, "w.csv", DeltaKinematics(wide));
    ASSERT_TRUE(onWide.ok) << onWide.error.toString();
    EXPECT_NEAR((onWide.points[0].anglesDeg - JointAngles(-30, 20, 20)).norm(), 0.0, 1e-9);
    const auto onLab = PointCsv::readText(row, "w.csv", DeltaKinematics());
    ASSERT_FALSE(onLab.ok);
    EXPECT_EQ(onLab.error.line, 2u);
    EXPECT_NE(onLab.error.message.find("joint 1 at -30.000 deg is outside its limits"),
              std::string::npos)
        << onLab.error.toString();
}

TEST(PointCsv, WorldRowWithoutLabelGetsItsRowLabel) {
    const auto result =
        PointCsv::readText("x,y,z\n0,0,-97.047283779406\n", "w.csv", DeltaKinematics());
    ASSERT_TRUE(result.ok) << result.error.toString();
    ASSERT_EQ(result.points.size(), 1u);
    EXPECT_EQ(result.points[0].label, "P[1]");
    EXPECT_NEAR(result.points[0].anglesDeg.norm(), 0.0, 1e-6); // z(0°) given to 12 decimals
}

TEST(PointCsv, RowsOfOneFileMayMixAnglesAndWorldPoints) {
    const auto result = PointCsv::readText(
        "point,a1,a2,a3,v1,v2,v3,x,y,z\nJ,10,20,30,0,0,0,,,\nW,,,,5,5,5,0,0,-180.56725091291045\n",
        "mixed.csv", DeltaKinematics());
    ASSERT_TRUE(result.ok) << result.error.toString();
    ASSERT_EQ(result.points.size(), 2u);
    EXPECT_EQ(result.points[0], point("J", {10, 20, 30}));
    EXPECT_NEAR((result.points[1].anglesDeg - JointAngles(30, 30, 30)).norm(), 0.0, 1e-9);
    EXPECT_EQ(result.points[1].speedsDegPerS, Eigen::Vector3d(5, 5, 5));
}

struct BadCase {
    const char* name;
    std::string text;
    std::size_t line;
    const char* reason; ///< part of the message
};

class PointCsvBad : public ::testing::TestWithParam<BadCase> {};

TEST_P(PointCsvBad, FailsWithFileLineAndReason) {
    const BadCase& c = GetParam();
    const auto result = PointCsv::readText(c.text, "lab/points.csv", DeltaKinematics());
    ASSERT_FALSE(result.ok);
    EXPECT_TRUE(result.points.empty());
    EXPECT_EQ(result.error.path, "lab/points.csv");
    EXPECT_EQ(result.error.line, c.line) << result.error.toString();
    const std::string text = result.error.toString();
    const std::string prefix = "lab/points.csv:" + std::to_string(c.line) + ": ";
    EXPECT_EQ(text.rfind(prefix, 0), 0u) << text;
    EXPECT_NE(text.find(c.reason), std::string::npos) << text;
}

INSTANTIATE_TEST_SUITE_P(
    PointCsv, PointCsvBad,
    ::testing::Values(
        BadCase{"NonNumericAngle", "P[1],10,20,30,\nP[2],10,abc,30,\n", 2,
                "a2 \"abc\" is not a number"},
        BadCase{"NumberWithJunk", "P[1],10,20x,30,\n", 1, "a2 \"20x\" is not a number"},
        BadCase{"CommaDecimal", "P[1],10,20,30,1\xC2\xA0,0,0,\n", 1, "v1"},
        BadCase{"NaNAngle", "P[1],nan,20,30,\n", 1, "a1 \"nan\" is not a finite number"},
        BadCase{"InfSpeed", "point,a1,a2,a3,v1,v2,v3\nP[1],1,2,3,0,inf,0\n", 2,
                "v2 \"inf\" is not a finite number"},
        BadCase{"HugeNumber", "P[1],1e999,20,30,\n", 1, "out of range"},
        BadCase{"TooFewFieldsHeaderless", "P[1],10,20,30,\n\nP[2],10,20\n", 3,
                "4 to 7 fields), got 3"},
        BadCase{"TooManyFieldsHeaderless", "P[1],1,2,3,0,0,0,0,0\n", 1, "got 9"},
        BadCase{"WrongCountWithHeader", "point,a1,a2,a3,v1,v2,v3\nP[1],1,2,3,0,0\n", 2,
                "expected 7 fields as in the header, got 6"},
        BadCase{"EmptyAngle", "P[1],1,,3,\n", 1, "a2 is empty"},
        BadCase{"PartlyEmptyAnglesWithXyz", "point,a1,a2,a3,x,y,z\nP,1,,3,0,0,-200\n", 2,
                "a2 is empty"},
        BadCase{"OutsideLimits", "P[1],10,95,30,\n", 1, "joint 2 at 95.000 deg is outside"},
        BadCase{"BelowLimits", "P[1],10,20,30,\nP[2],-21,0,0,\n", 2, "joint 1 at -21.000 deg"},
        BadCase{"NegativeSpeed", "P[1],10,20,30,0,-5,0,\n", 1, "v2 = -5"},
        BadCase{"UnreachableWorldPoint", "point,x,y,z\nfar,0,0,-400\n", 2,
                "(0.000, 0.000, -400.000) mm: unreachable"},
        BadCase{"WorldPointAboveBase", "x,y,z\n0,0,10\n", 2, "above base"},
        BadCase{"WorldPointTooHigh", "x,y,z\n0,0,-97.047283779406\n0,0,-60\n", 3,
                "(0.000, 0.000, -60.000) mm: unreachable"},
        BadCase{"UnknownColumn", "point,a1,a2,a3,speed\n", 1, "unknown column \"speed\""},
        BadCase{"DuplicateColumn", "point,a1,a2,a3,a1\n", 1, "\"a1\" appears twice"},
        BadCase{"IncompleteAngles", "point,a1,a2\n", 1, "no column a3"},
        BadCase{"NoCoordinates", "point,v1\n", 1, "needs the columns a1, a2, a3 or x, y, z"},
        BadCase{"UnclosedQuote", "point,a1,a2,a3\n\"P,1,2,3\n", 2, "not closed"},
        BadCase{"BomThenCrlfBadRow", "\xEF\xBB\xBFP[1],1,2,3,\r\nP[2],x,2,3,\r\n", 2, "a1 \"x\""},
        BadCase{"NulByte", std::string("P[1],1,2,3,\n\0\n", 14), 2, "NUL"}),
    CaseName());

TEST(PointCsv, AnglesTheArmsCannotCloseOnAreRefusedWithTheLine) {
    DeltaGeometry shortForearms;
    shortForearms.re = 150;
    const auto result = PointCsv::readText("P[1],89,89,89,\nP[2],0,0,0,\n", "short.csv",
                                           DeltaKinematics(shortForearms));
    ASSERT_FALSE(result.ok);
    EXPECT_EQ(result.error.line, 2u);
    EXPECT_NE(result.error.toString().find("short.csv:2: unreachable"), std::string::npos)
        << result.error.toString();
}

TEST(PointCsv, BadFileLeavesTheCallersTableAsItWas) {
    // The way the Position window loads: replace the table only when the whole file is good.
    PointList table({point("Keep", {1, 2, 3})});
    const PointList before = table;
    const auto result = PointCsv::read(dataFile("bad_non_numeric.csv"), DeltaKinematics());
    if (result.ok) {
        table = result.points;
    }
    ASSERT_FALSE(result.ok);
    EXPECT_EQ(result.error.toString(),
              dataFile("bad_non_numeric.csv") + ":3: a2 \"abc\" is not a number");
    EXPECT_EQ(table, before);
}

TEST(PointCsv, MissingFileIsAnErrorNamingIt) {
    const auto result = PointCsv::read("/nonexistent-deltalab/points.csv", DeltaKinematics());
    ASSERT_FALSE(result.ok);
    EXPECT_EQ(result.error.line, 0u);
    EXPECT_EQ(result.error.toString().rfind("/nonexistent-deltalab/points.csv: cannot open", 0), 0u)
        << result.error.toString();
}

TEST(PointCsv, WritesHeaderAnglesSpeedsAndInformationalXyz) {
    const PointList list({point("P[1]", {0, 0, 0}), point("Perch", {10, 20, 30}, {5, 0, 12.5}),
                          point("pick, left", {30, 30, 30})});
    const std::string text = PointCsv::toText(list, DeltaKinematics());
    // z values from plain trigonometry (symmetricZ), rounded to 3 decimals.
    EXPECT_NEAR(symmetricZ(0), -97.047, 5e-4);
    EXPECT_NEAR(symmetricZ(30), -180.567, 5e-4);
    EXPECT_EQ(text, "point,a1,a2,a3,v1,v2,v3,x,y,z\n"
                    "P[1],0,0,0,0,0,0,0.000,0.000,-97.047\n"
                    "Perch,10,20,30,5,0,12.5,10.127,-16.346,-148.275\n"
                    "\"pick, left\",30,30,30,0,0,0,0.000,0.000,-180.567\n");
}

TEST(PointCsv, WritesEmptyXyzForAPoseTheGeometryCannotReach) {
    DeltaGeometry shortForearms;
    shortForearms.re = 150;
    const std::string text =
        PointCsv::toText(PointList({point("P[1]", {0, 0, 0})}), DeltaKinematics(shortForearms));
    EXPECT_EQ(text, "point,a1,a2,a3,v1,v2,v3,x,y,z\nP[1],0,0,0,0,0,0,,,\n");
}

TEST(PointCsv, SaveThenLoadGivesTheSameList) {
    ScratchDir dir;
    const fs::path file = dir.path() / "points.csv";
    const PointList list({point("P[1]", {0.1, 1.0 / 3.0, -19.999999999999996}, {0.1, 2.5, 90}),
                          point("say \"hi\", twice", {88.99999999999999, -0.0, 1e-300}),
                          point(" padded ", {45.123456789012345, 12, 13}, {1e-7, 0, 3}),
                          point("P[4]", {-20, 89, 0})});
    const auto saved = PointCsv::write(file.string(), list, DeltaKinematics());
    ASSERT_TRUE(saved.ok) << saved.error.toString();
    const auto loaded = PointCsv::read(file.string(), DeltaKinematics());
    ASSERT_TRUE(loaded.ok) << loaded.error.toString();
    EXPECT_EQ(loaded.points, list); // bit-exact doubles, labels with quotes, commas and spaces
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"points.csv"}));
}

TEST(PointCsv, SaveReplacesAnExistingFileAndKeepsItsPermissions) {
    ScratchDir dir;
    const fs::path file = dir.path() / "points.csv";
    spit(file, "old contents\n");
    fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    const PointList list({point("P[1]", {1, 2, 3})});
    const auto saved = PointCsv::write(file.string(), list, DeltaKinematics());
    ASSERT_TRUE(saved.ok) << saved.error.toString();
    EXPECT_EQ(slurp(file), PointCsv::toText(list, DeltaKinematics()));
    EXPECT_EQ(fs::status(file).permissions() & fs::perms::all,
              fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"points.csv"}));
}

TEST(PointCsv, FailedSaveOverADirectoryLeavesItAndNoTemporaryFile) {
    // A directory where the file should go fails for root too (unlike a read-only directory).
    ScratchDir dir;
    const fs::path target = dir.path() / "points.csv";
    fs::create_directory(target);
    spit(target / "inside.txt", "precious");
    const auto saved =
        PointCsv::write(target.string(), PointList({point("P[1]", {1, 2, 3})}), DeltaKinematics());
    ASSERT_FALSE(saved.ok);
    EXPECT_EQ(saved.error.path, target.string());
    EXPECT_EQ(saved.error.toString().rfind(target.string() + ": ", 0), 0u)
        << saved.error.toString();
    EXPECT_TRUE(fs::is_directory(target));
    EXPECT_EQ(slurp(target / "inside.txt"), "precious");
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"points.csv"}));
}

TEST(PointCsv, FailedSaveWhenTheFolderIsAFileLeavesThatFile) {
    // "points.csv/new.csv": the parent is a regular file, ENOTDIR even for root.
    ScratchDir dir;
    const fs::path notADir = dir.path() / "points.csv";
    spit(notADir, "P[1],1,2,3,\n");
    const std::string target = (notADir / "new.csv").string();
    const auto saved =
        PointCsv::write(target, PointList({point("P[1]", {4, 5, 6})}), DeltaKinematics());
    ASSERT_FALSE(saved.ok);
    EXPECT_EQ(saved.error.toString().rfind(target + ": cannot create a temporary file", 0), 0u)
        << saved.error.toString();
    EXPECT_EQ(slurp(notADir), "P[1],1,2,3,\n");
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"points.csv"}));
}

TEST(PointCsv, UnsavableListLeavesTheExistingFileUntouched) {
    ScratchDir dir;
    const fs::path file = dir.path() / "points.csv";
    spit(file, "P[1],1,2,3,\n");
    PointList list({point("P[1]", {1, 2, 3}), point("two\nlines", {4, 5, 6})});
    const auto saved = PointCsv::write(file.string(), list, DeltaKinematics());
    ASSERT_FALSE(saved.ok);
    EXPECT_NE(saved.error.toString().find("row 2"), std::string::npos) << saved.error.toString();
    EXPECT_NE(saved.error.toString().find("line break"), std::string::npos);
    list.replace(1, point("P[2]", {4, std::nan(""), 6}));
    const auto savedNaN = PointCsv::write(file.string(), list, DeltaKinematics());
    ASSERT_FALSE(savedNaN.ok);
    EXPECT_NE(savedNaN.error.toString().find("not a finite number"), std::string::npos);
    EXPECT_EQ(slurp(file), "P[1],1,2,3,\n");
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"points.csv"}));
}

TEST(PointCsv, SavesPointsOutsideTheCurrentLimitsAndReportsThemOnLoad) {
    // Angles are kept as taught when an instructor narrows the limits; loading then names them.
    ScratchDir dir;
    const fs::path file = dir.path() / "points.csv";
    DeltaGeometry narrow;
    narrow.setAllLimits({-10, 40});
    const PointList list({point("P[1]", {10, 20, 30}), point("P[2]", {10, 60, 30})});
    const auto saved = PointCsv::write(file.string(), list, DeltaKinematics(narrow));
    ASSERT_TRUE(saved.ok) << saved.error.toString();
    const auto loaded = PointCsv::read(file.string(), DeltaKinematics(narrow));
    ASSERT_FALSE(loaded.ok);
    EXPECT_EQ(loaded.error.line, 3u);
    EXPECT_NE(loaded.error.message.find("joint 2 at 60.000 deg"), std::string::npos);
    const auto loadedLab = PointCsv::read(file.string(), DeltaKinematics());
    ASSERT_TRUE(loadedLab.ok);
    EXPECT_EQ(loadedLab.points, list);
}

TEST(PointCsv, MangledInputNeverCrashesAndNamesALineInTheFile) {
    // A poor man's fuzzer: every truncation and one-byte corruption of a good file.
    const std::string good = "\xEF\xBB\xBFpoint,a1,a2,a3,v1,v2,v3,x,y,z\r\n"
                             "\"P,1\",10,20,30,0,0,0,1,2,3\r\nP[2],1e1,-5,0.5,1,2,3,,,\r\n";
    const DeltaKinematics kin;
    const char replacements[] = {',', '"', '\n', '\r', 'x', '-', '\0', '9', ' '};
    std::size_t failures = 0;
    for (std::size_t i = 0; i <= good.size(); ++i) {
        std::vector<std::string> variants{good.substr(0, i)};
        for (char r : replacements) {
            if (i < good.size()) {
                std::string v = good;
                v[i] = r;
                variants.push_back(v);
            }
        }
        for (const std::string& v : variants) {
            const auto result = PointCsv::readText(v, "fuzz.csv", kin);
            const auto lines = static_cast<std::size_t>(std::count(v.begin(), v.end(), '\n')) + 1;
            if (!result.ok) {
                ++failures;
                EXPECT_GE(result.error.line, 1u);
                EXPECT_LE(result.error.line, lines);
                EXPECT_FALSE(result.error.message.empty());
                EXPECT_TRUE(result.points.empty());
            } else {
                EXPECT_LE(result.points.size(), 3u);
            }
        }
    }
    EXPECT_GT(failures, 0u);
}

// ---- the original tool's files: blank rows, and writing its format ----

struct EmptyRowsCase {
    const char* name;
    std::string text;
    std::size_t points;
    std::size_t skipped;
};

class PointCsvEmptyRows : public ::testing::TestWithParam<EmptyRowsCase> {};

TEST_P(PointCsvEmptyRows, AreSkippedAndCounted) {
    const EmptyRowsCase& c = GetParam();
    const auto result = PointCsv::readText(c.text, "old.csv", DeltaKinematics());
    ASSERT_TRUE(result.ok) << result.error.toString();
    EXPECT_EQ(result.points.size(), c.points);
    EXPECT_EQ(result.skippedEmptyRows, c.skipped);
}

INSTANTIATE_TEST_SUITE_P(
    PointCsv, PointCsvEmptyRows,
    ::testing::Values(
        // The original tool's grid saves its blank new row as " , , , , , ,".
        EmptyRowsCase{
            "OriginalToolsBlankNewRow",
            "P[1],10,20,30,0,0,0,\r\n , , , , , ,\r\nP[2],5,5,5,0,0,0,\r\n , , , , , ,\r\n", 2, 2},
        EmptyRowsCase{"BeforeTheFirstPoint", " , , , , , ,\nP[1],10,20,30,\n", 1, 1},
        EmptyRowsCase{"WithAHeader", "point,a1,a2,a3,v1,v2,v3\nP[1],1,2,3,0,0,0\n,,,,,,\n", 1, 1},
        EmptyRowsCase{"QuotedEmptyCells", "P[1],1,2,3,\n\"\",\"\" , ,\n", 1, 1},
        EmptyRowsCase{"BlankLinesAreNotRows", "P[1],1,2,3,\n\n   \n", 1, 0},
        EmptyRowsCase{"OnlyEmptyRows", " , , , , , ,\n , , , , , ,\n", 0, 2}),
    CaseName());

TEST(PointCsv, APartlyEmptyRowIsStillRefused) {
    for (const char* text : {"P[1],1,2,3,\nP[2], , , , , , ,\n", "P[1],1,2,3,\n , ,2, , , ,\n"}) {
        const auto result = PointCsv::readText(text, "old.csv", DeltaKinematics());
        ASSERT_FALSE(result.ok) << text;
        EXPECT_EQ(result.error.line, 2u) << result.error.toString();
        EXPECT_NE(result.error.message.find("is empty"), std::string::npos)
            << result.error.toString();
    }
}

TEST(PointCsv, WritesTheOriginalToolsHeaderlessRows) {
    const PointList list({point("P[1]", {0, 0, 0}), point("Perch", {10, 20.5, 30}, {5, 0, 12.5}),
                          point("pick, left\nline two", {1.0 / 3.0, -19.25, 88})});
    // Rows numbered P[n] (the old tool has no labels), angles and speeds exact, trailing comma.
    EXPECT_EQ(PointCsv::toText(list, DeltaKinematics(), deltalab::core::PointCsvFormat::Original),
              "P[1],0,0,0,0,0,0,\n"
              "P[2],10,20.5,30,5,0,12.5,\n"
              "P[3],0.3333333333333333,-19.25,88,0,0,0,\n");
}

TEST(PointCsv, OriginalFormatSavesAtomicallyAndReadsBackAsTheOriginalFormat) {
    ScratchDir dir;
    const fs::path file = dir.path() / "for_the_old_tool.csv";
    const PointList list({point("home", {0.1, 1.0 / 3.0, -19.999999999999996}, {0.1, 2.5, 90}),
                          point("P[7]", {45.123456789012345, 12, 13})});
    const auto saved = PointCsv::write(file.string(), list, DeltaKinematics(),
                                       deltalab::core::PointCsvFormat::Original);
    ASSERT_TRUE(saved.ok) << saved.error.toString();
    EXPECT_EQ(slurp(file).rfind("P[1],0.1,", 0), 0u) << slurp(file);
    const auto loaded = PointCsv::read(file.string(), DeltaKinematics());
    ASSERT_TRUE(loaded.ok) << loaded.error.toString();
    EXPECT_EQ(loaded.format, deltalab::core::PointCsvFormat::Original);
    ASSERT_EQ(loaded.points.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(loaded.points[i].label, "P[" + std::to_string(i + 1) + "]");
        EXPECT_EQ(loaded.points[i].anglesDeg, list[i].anglesDeg); // bit-exact
        EXPECT_EQ(loaded.points[i].speedsDegPerS, list[i].speedsDegPerS);
    }
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"for_the_old_tool.csv"}));
    // DeltaLab's own format is read back as such.
    ASSERT_TRUE(PointCsv::write(file.string(), list, DeltaKinematics()).ok);
    EXPECT_EQ(PointCsv::read(file.string(), DeltaKinematics()).format,
              deltalab::core::PointCsvFormat::DeltaLab);
}

// ---- errors quote a bounded part of a field ----

TEST(PointCsv, AHugeBadFieldIsQuotedShort) {
    const std::string field(15u * 1024u * 1024u, '7');
    const std::string badField = "x" + field;
    const struct {
        std::string text;
        const char* what;
    } cases[] = {
        {"P[1],10," + badField + ",30,\n", "a2 \"x7777"},
        {"point,a1,a2,a3," + badField + "\n", "unknown column \"x7777"},
        {"P[1],1,2,3," + field + ",0,0,\n", "v1 \"7777"}, // a number out of range
    };
    for (const auto& c : cases) {
        const auto result = PointCsv::readText(c.text, "big.csv", DeltaKinematics());
        ASSERT_FALSE(result.ok);
        const std::string message = result.error.toString();
        EXPECT_LT(message.size(), 200u) << message.substr(0, 300);
        EXPECT_NE(message.find(c.what), std::string::npos) << message.substr(0, 300);
        EXPECT_NE(message.find("...\" ("), std::string::npos) << message.substr(0, 300);
    }
}

TEST(PointCsv, AQuotedFieldKeepsItsFirst60CharactersWhole) {
    // 70 two-byte characters: the quote cuts after 60 characters, never inside one.
    std::string label;
    for (int i = 0; i < 70; ++i) {
        label += "\xC3\xA9"; // é
    }
    const auto result =
        PointCsv::readText("P[1],1," + label + ",3,\n", "utf8.csv", DeltaKinematics());
    ASSERT_FALSE(result.ok);
    std::string sixty;
    for (int i = 0; i < 60; ++i) {
        sixty += "\xC3\xA9";
    }
    EXPECT_NE(result.error.message.find("a2 \"" + sixty + "...\" (140 bytes) is not a number"),
              std::string::npos)
        << result.error.message;
}

TEST(PointCsv, ControlCharactersInAQuotedFieldAreEscaped) {
    const auto result = PointCsv::readText("P[1],1,\x1B[2J,3,\n", "escape.csv", DeltaKinematics());
    ASSERT_FALSE(result.ok);
    EXPECT_NE(result.error.message.find("a2 \"\\x1B[2J\" is not a number"), std::string::npos)
        << result.error.message;
}

// ---- only regular files are read ----

TEST(PointCsv, AFifoWithNoWriterIsRefusedWithoutBlocking) {
    ScratchDir dir;
    const fs::path fifo = dir.path() / "points.csv";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    auto reading = std::async(std::launch::async,
                              [&] { return PointCsv::read(fifo.string(), DeltaKinematics()); });
    if (reading.wait_for(std::chrono::seconds(20)) != std::future_status::ready) {
        // Unblock the reader stuck in open() so that the test ends (and fails).
        const int fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
        if (fd >= 0) {
            ::close(fd);
        }
        ADD_FAILURE() << "reading a FIFO blocked";
    }
    const auto result = reading.get();
    ASSERT_FALSE(result.ok);
    EXPECT_EQ(result.error.toString(), fifo.string() + ": not a regular file");
}

TEST(PointCsv, DevicesAndDirectoriesAreNotRegularFiles) {
    ScratchDir dir;
    for (const std::string& path :
         {std::string("/dev/zero"), std::string("/dev/null"), dir.path().string()}) {
        const auto result = PointCsv::read(path, DeltaKinematics());
        ASSERT_FALSE(result.ok) << path;
        EXPECT_EQ(result.error.toString(), path + ": not a regular file");
    }
}

TEST(TextFile, ReadsARegularFileWholeAndRefusesOneLargerThanTheBound) {
    ScratchDir dir;
    const fs::path file = dir.path() / "p.ls";
    spit(file, std::string(1000, 'a') + "\n");
    const auto whole = deltalab::core::readTextFile(file.string(), 1001);
    ASSERT_TRUE(whole.ok()) << whole.describe(1001);
    EXPECT_EQ(whole.text.size(), 1001u);
    const auto tooLarge = deltalab::core::readTextFile(file.string(), 1000);
    EXPECT_EQ(tooLarge.status, deltalab::core::TextFileStatus::TooLarge);
    EXPECT_EQ(tooLarge.describe(1000), "the file is larger than 1000 bytes");
    const auto missing = deltalab::core::readTextFile((dir.path() / "none").string(), 1000);
    EXPECT_EQ(missing.status, deltalab::core::TextFileStatus::CannotOpen);
    EXPECT_EQ(missing.describe(1000), "cannot open: No such file or directory");
}
