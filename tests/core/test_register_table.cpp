/// The register table: the documentation's tables are what it generates, its rows do not
/// overlap, every address constant of register_map.h is one of its rows, every parameter's
/// default (from RobotParameters) is inside its own range, and it answers the questions the
/// server, the panels and the traffic log ask (floats, spans, writers).

#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include <deltalab/core/register_table.h>

namespace deltalab::core::regs {
namespace {

std::string readDoc() {
    std::ifstream in(std::string(DELTALAB_DOCS_DIR) + "/register-map.md", std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

TEST(RegisterTable, DocumentationTablesAreTheGeneratedOnes) {
    const std::string doc = readDoc();
    ASSERT_FALSE(doc.empty());
    ASSERT_NE(doc.find("<!-- register-table holding 100"), std::string::npos);
    std::string error;
    const std::string generated = updateGeneratedTables(doc, &error);
    ASSERT_TRUE(error.empty()) << error;
    EXPECT_EQ(generated, doc) << "docs/register-map.md disagrees with core/register_table.h: run "
                                 "build/tools/deltalab_register_doc docs/register-map.md";
}

TEST(RegisterTable, AChangedRowShowsInTheGeneratedTable) {
    const std::string doc = "x\n<!-- register-table holding 13 14 -->\nstale\n"
                            "<!-- end register-table -->\ny\n";
    const std::string out = updateGeneratedTables(doc);
    EXPECT_EQ(out.find("stale"), std::string::npos);
    EXPECT_NE(out.find("| 13 | uint16 | speed override | % | RW (student) | 100 | 1–100 |"),
              std::string::npos)
        << out;
    EXPECT_EQ(out.substr(0, 2), "x\n");
    EXPECT_EQ(out.substr(out.size() - 2), "y\n");
}

TEST(RegisterTable, ABadMarkerIsAnErrorAndChangesNothing) {
    const std::string doc = "<!-- register-table nowhere 0 10 -->\n<!-- end register-table -->\n";
    std::string error;
    EXPECT_EQ(updateGeneratedTables(doc, &error), doc);
    EXPECT_NE(error.find("nowhere"), std::string::npos) << error;
}

TEST(RegisterTable, RowsOfOneTableDoNotOverlap) {
    for (Table t :
         {Table::Coils, Table::DiscreteInputs, Table::HoldingRegisters, Table::InputRegisters}) {
        const auto rows = rowsOf(t);
        ASSERT_FALSE(rows.empty());
        for (std::size_t i = 1; i < rows.size(); ++i) {
            EXPECT_GE(rows[i]->address, rows[i - 1]->end())
                << rows[i - 1]->label() << " overlaps " << rows[i]->label();
        }
    }
}

TEST(RegisterTable, EveryNamedAddressIsARow) {
    const std::pair<Table, std::uint16_t> named[] = {
        {Table::HoldingRegisters, kHoldTarget},
        {Table::HoldingRegisters, kHoldSpeed},
        {Table::HoldingRegisters, kHoldSequence},
        {Table::HoldingRegisters, kHoldOverride},
        {Table::HoldingRegisters, kParPid},
        {Table::HoldingRegisters, kParMotorInertia},
        {Table::HoldingRegisters, kParMotorKm},
        {Table::HoldingRegisters, kParMotorKt},
        {Table::HoldingRegisters, kParMotorL},
        {Table::HoldingRegisters, kParMotorR},
        {Table::HoldingRegisters, kParMotorMaxTorque},
        {Table::HoldingRegisters, kParMotorVoltage},
        {Table::HoldingRegisters, kParMotorFriction},
        {Table::HoldingRegisters, kParGearRatio},
        {Table::HoldingRegisters, kParMassUpperArm},
        {Table::HoldingRegisters, kParMassForearm},
        {Table::HoldingRegisters, kParMassPlatform},
        {Table::HoldingRegisters, kParGeometry},
        {Table::HoldingRegisters, kParLimits},
        {Table::HoldingRegisters, kParTolerance},
        {Table::HoldingRegisters, kParSettleSpeed},
        {Table::HoldingRegisters, kParSettleTime},
        {Table::HoldingRegisters, kParDefaultSpeed},
        {Table::HoldingRegisters, kParAcceleration},
        {Table::HoldingRegisters, kParDriveEnable},
        {Table::HoldingRegisters, kParGravityEnable},
        {Table::HoldingRegisters, kParFaultDropAfter},
        {Table::HoldingRegisters, kParFaultDelayMs},
        {Table::HoldingRegisters, kParFaultExceptionPermille},
        {Table::HoldingRegisters, kParFaultExceptionCode},
        {Table::HoldingRegisters, kParFaultStalledMotor},
        {Table::HoldingRegisters, kParFaultStuckSensor},
        {Table::HoldingRegisters, kParFaultEncoderNoise},
        {Table::HoldingRegisters, kParTimeFactor},
        {Table::Coils, kCoilEffector},
        {Table::Coils, kCoilReached},
        {Table::Coils, kCoilSensor},
        {Table::Coils, kCoilRobotOutputs},
        {Table::Coils, kCoilDigitalOutputs},
        {Table::DiscreteInputs, kDiscreteInputs},
        {Table::InputRegisters, kInputAngles},
        {Table::InputRegisters, kInputSpeeds},
        {Table::InputRegisters, kInputPosition},
        {Table::InputRegisters, kInputStatus},
        {Table::InputRegisters, kInputReason},
        {Table::InputRegisters, kInputCompletedSequence},
        {Table::InputRegisters, kInputMapVersion},
    };
    for (const auto& [table, address] : named) {
        EXPECT_NE(find(table, address), nullptr) << address;
    }
    EXPECT_EQ(findCovering(Table::Coils, kCoilDigitalOutputs + 15)->address, kCoilDigitalOutputs);
}

TEST(RegisterTable, EveryDefaultIsInsideItsOwnRange) {
    for (const RegisterInfo& r : registerTable()) {
        const double d = r.defaultOf();
        if (std::isnan(d)) {
            EXPECT_EQ(r.writer, Writer::Nobody) << r.label() << ": a writable row has a default";
            continue;
        }
        EXPECT_TRUE(r.limits.contains(d)) << r.label() << " default " << d;
    }
    // The parameters' defaults are RobotParameters' own, the original lab robot's.
    EXPECT_DOUBLE_EQ(find(Table::HoldingRegisters, kParMotorKm)->defaultOf(), 0.115);
    EXPECT_DOUBLE_EQ(find(Table::HoldingRegisters, kParGeometry + 6)->defaultOf(), 232.0);
    EXPECT_DOUBLE_EQ(find(Table::HoldingRegisters, kParDriveEnable)->defaultOf(), 7.0);
    EXPECT_DOUBLE_EQ(find(Table::HoldingRegisters, kHoldOverride)->defaultOf(), 100.0);
}

TEST(RegisterTable, ParameterRowsReachTheirValue) {
    RobotParameters p;
    const RegisterInfo* kd2 = find(Table::HoldingRegisters, kParPid + kParPidStride + 4);
    ASSERT_NE(kd2, nullptr);
    EXPECT_EQ(kd2->label(), "Kd, joint 2");
    kd2->set(p, 0.5);
    EXPECT_DOUBLE_EQ(p.pid[1].kd, 0.5);
    EXPECT_DOUBLE_EQ(p.pid[0].kd, RobotParameters{}.pid[0].kd);
    const RegisterInfo* gravity = find(Table::HoldingRegisters, kParGravityEnable);
    gravity->set(p, 0);
    EXPECT_FALSE(p.gravity);
    EXPECT_EQ(gravity->choice(1), "on");
    const RegisterInfo* stuck = find(Table::HoldingRegisters, kParFaultStuckSensor);
    stuck->set(p, 2);
    EXPECT_EQ(p.faults.stuckSensor, ModelFaults::StuckSensor::StuckOn);
    EXPECT_EQ(stuck->choice(2), "stuck on");
    EXPECT_EQ(stuck->choice(3), "");
}

TEST(RegisterTable, WritersDecideWhoMayWrite) {
    const RegisterInfo* kp = find(Table::HoldingRegisters, kParPid);
    const RegisterInfo* stall = find(Table::HoldingRegisters, kParFaultStalledMotor);
    const RegisterInfo* time = find(Table::HoldingRegisters, kParTimeFactor);
    EXPECT_TRUE(kp->writable(Writer::Student));
    EXPECT_TRUE(kp->writable(Writer::Instructor));
    EXPECT_FALSE(stall->writable(Writer::Student));
    EXPECT_TRUE(stall->writable(Writer::Instructor));
    EXPECT_FALSE(time->writable(Writer::Instructor));
    EXPECT_FALSE(find(Table::Coils, kCoilReached)->writable(Writer::Instructor));
    // The student's commands are the student's: the instructor holds the robot, never moves it.
    for (const RegisterInfo* command :
         {find(Table::HoldingRegisters, kHoldTarget), find(Table::HoldingRegisters, kHoldOverride),
          find(Table::Coils, kCoilEffector), find(Table::Coils, kCoilDigitalOutputs)}) {
        EXPECT_TRUE(command->writable(Writer::Student)) << command->label();
        EXPECT_FALSE(command->writable(Writer::Instructor)) << command->label();
    }
    const RegisterInfo* hold = find(Table::Coils, kCoilHold);
    EXPECT_TRUE(hold->writable(Writer::Student));
    EXPECT_TRUE(hold->writable(Writer::Instructor));
    EXPECT_TRUE(find(Table::HoldingRegisters, kParFaultDelayMs)->writable(Writer::Instructor));
    EXPECT_FALSE(find(Table::HoldingRegisters, kParFaultDelayMs)->writable(Writer::Student));
}

TEST(RegisterTable, FloatsAreKnownByTheirFirstRegister) {
    EXPECT_TRUE(startsFloat(Table::HoldingRegisters, kHoldTarget));
    EXPECT_FALSE(startsFloat(Table::HoldingRegisters, kHoldTarget + 1));
    EXPECT_FALSE(startsFloat(Table::HoldingRegisters, kHoldOverride));
    EXPECT_TRUE(startsFloat(Table::HoldingRegisters, kParFaultEncoderNoise));
    EXPECT_FALSE(startsFloat(Table::HoldingRegisters, kParDriveEnable));
    EXPECT_TRUE(startsFloat(Table::InputRegisters, kInputPosition + 4));
    EXPECT_FALSE(startsFloat(Table::InputRegisters, kInputStatus));
    EXPECT_FALSE(startsFloat(Table::Coils, 0));
}

TEST(RegisterTable, SpansCoverTheirRowsInFewRequests) {
    // The Virtual robot window's pages, joined across gaps of at most 2 registers.
    std::vector<const RegisterInfo*> rows;
    for (Page page : {Page::Status, Page::Mass, Page::Motor, Page::Pid, Page::Faults}) {
        const auto onPage = rowsOf(page);
        rows.insert(rows.end(), onPage.begin(), onPage.end());
    }
    const std::vector<Span> spans = spansOf(rows, 2);
    ASSERT_FALSE(spans.empty());
    EXPECT_EQ(spans.front().first, kParPid) << "the PID gains open the first span";
    for (const RegisterInfo* r : rows) {
        int covering = 0;
        for (const Span& s : spans) {
            covering += r->address >= s.first && r->end() <= std::uint32_t{s.first} + s.count;
        }
        EXPECT_EQ(covering, 1) << r->label();
    }
    for (std::size_t i = 0; i < spans.size(); ++i) {
        EXPECT_LE(spans[i].count, 125);
        if (i > 0) {
            // Apart by more than the gap, or the count limit split them.
            const std::uint32_t previousEnd =
                std::uint32_t{spans[i - 1].first} + spans[i - 1].count;
            EXPECT_GE(spans[i].first, previousEnd);
        }
        // A span neither starts nor ends in a gap: its ends are rows.
        EXPECT_NE(findCovering(Table::HoldingRegisters, spans[i].first), nullptr);
        EXPECT_NE(findCovering(Table::HoldingRegisters,
                               static_cast<std::uint16_t>(spans[i].first + spans[i].count - 1)),
                  nullptr);
    }
    // The geometry between the motor and the motion settings is the Dimensions window's: not
    // read here.
    for (const Span& s : spans) {
        EXPECT_FALSE(kParGeometry >= s.first && kParGeometry < s.first + s.count);
    }
    // With a wider gap, fewer spans; with a count limit, more.
    EXPECT_LT(spansOf(rows, 8).size(), spans.size());
    EXPECT_GT(spansOf(rows, 2, 10).size(), spans.size());
    // The Dimensions window's geometry block: 142–161 in one span.
    const std::vector<Span> geometry = spansOf(rowsOf(Page::Geometry), 0);
    ASSERT_EQ(geometry.size(), 1u);
    EXPECT_EQ(geometry[0].first, kParGeometry);
    EXPECT_EQ(geometry[0].count, 20);
}

TEST(RegisterTable, LimitsSayWhatTheyAccept) {
    EXPECT_EQ(Limits::positive().describe(), "> 0");
    EXPECT_EQ(Limits::atLeast(0).describe(), "≥ 0");
    EXPECT_EQ(Limits::between(1, 100).describe(), "1–100");
    EXPECT_EQ(Limits::any().describe(), "");
    EXPECT_FALSE(Limits::positive().contains(0));
    EXPECT_TRUE(Limits::atLeast(0).contains(0));
    EXPECT_FALSE(Limits::between(1, 100).contains(100.5));
}

TEST(RegisterTable, ValidationUsesTheRowsRanges) {
    RobotParameters p;
    EXPECT_TRUE(validateParameters(p).ok()) << validateParameters(p).describe();
    EXPECT_EQ(validateParameters(p).describe(), "");
    p.motors[1].kt = 0;
    EXPECT_NE(validateParameters(p).describe().find(
                  "Kt torque constant, joint 2 [N·m/A] must be > 0 (got 0)"),
              std::string::npos)
        << validateParameters(p).describe();
    EXPECT_EQ(validateParameters(p).error, ParameterError::OutOfRange);
    ASSERT_NE(validateParameters(p).row, nullptr);
    EXPECT_EQ(validateParameters(p).row->address, motorRegister(2, kParMotorKt));
    p = RobotParameters{};
    p.driveEnableMask = 9;
    EXPECT_NE(validateParameters(p).describe().find("Drive powered must be 0–7"),
              std::string::npos);
}

struct BadParameters {
    const char* name;
    void (*spoil)(RobotParameters&);
    ParameterError error;
    const char* message; ///< describe(), whole; nullptr: validateGeometry()'s message
};

class ValidateParameters : public ::testing::TestWithParam<BadParameters> {};

TEST_P(ValidateParameters, SaysWhichValueIsWrong) {
    RobotParameters p;
    GetParam().spoil(p);
    const ParameterCheck check = validateParameters(p);
    EXPECT_FALSE(check.ok());
    EXPECT_EQ(check.error, GetParam().error);
    const std::string expected =
        GetParam().message ? GetParam().message : validateGeometry(p.geometry).message;
    EXPECT_FALSE(expected.empty());
    EXPECT_EQ(check.describe(), expected);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ValidateParameters,
    ::testing::Values(
        BadParameters{"Geometry", [](RobotParameters& p) { p.geometry.limits[1].minDeg = 95; },
                      ParameterError::Geometry, nullptr},
        BadParameters{"Row", [](RobotParameters& p) { p.pid[2].kd = -0.5; },
                      ParameterError::OutOfRange, "Kd, joint 3 [V·s/deg] must be ≥ 0 (got -0.5)"},
        BadParameters{"FollowingError", [](RobotParameters& p) { p.motion.followingErrorDeg = 0; },
                      ParameterError::NotPositive,
                      "following error must be a positive number (got 0)"},
        BadParameters{"SensorRange", [](RobotParameters& p) { p.sensorRangeMm = -2.5; },
                      ParameterError::Negative, "sensor range must be a number ≥ 0 (got -2.5)"},
        BadParameters{"TableObject",
                      [](RobotParameters& p) {
                          TableObject o;
                          o.name = "box";
                          o.radius = 0;
                          p.objects.push_back(o);
                      },
                      ParameterError::BadObject,
                      "table object 'box' needs finite x, y, z and a positive radius"}),
    [](const ::testing::TestParamInfo<BadParameters>& p) { return p.param.name; });

} // namespace
} // namespace deltalab::core::regs
