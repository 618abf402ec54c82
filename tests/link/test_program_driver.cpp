/// ProgramDriver: TP programs run by core's ProgramRunner on DeltaLab's virtual robot,
/// embedded in this process on 127.0.0.1 (same thread as the test; the link talks to it from
/// its worker thread). What the program did is checked in the robot's own registers.

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <QSignalSpy>
#include <QTest>
#include <gtest/gtest.h>

#include <deltalab/core/tp_checker.h>
#include <deltalab/core/tp_parser.h>
#include <deltalab/link/program_driver.h>
#include <deltalab/link/robot_link.h>
#include <deltalab/sim/virtual_robot_server.h>

#include "link_test_support.h"
#include "qt_gtest.h"

namespace deltalab::link {
namespace {

namespace regs = core::regs;
using core::tp::RunEvent;
using core::tp::RunEventType;
using core::tp::RunState;

core::tp::Program parseChecked(const std::string& text, const core::PointList& points) {
    const core::tp::ParseResult parsed = core::tp::TpParser::parse(text);
    core::tp::CheckOptions options;
    options.points = &points;
    const auto problems = core::tp::TpChecker::check(parsed, options);
    EXPECT_TRUE(problems.empty()) << (problems.empty() ? "" : problems.front().toString());
    return parsed.program;
}

/// A link and a driver on an embedded lab robot; `timeFactor` 0 = instant.
class ProgramDriverOnDeltasim : public ::testing::Test {
protected:
    void start(double timeFactor) {
        sim::SimConfig c = sim::SimConfig::labDefaults();
        c.timeFactor = timeFactor;
        c.port = 0;
        server = std::make_unique<sim::VirtualRobotServer>(c);
        ASSERT_TRUE(server->listen(QHostAddress::LocalHost, 0))
            << server->errorString().toStdString();
        link.connectTo(test::fastLoopbackSettings(server->serverPort()));
        ASSERT_EVENTUALLY(link.state() == LinkState::Connected, 10000);
        driver = std::make_unique<ProgramDriver>(link, core::DeltaKinematics{});
        driver->setMotionTimeout(10000);
        connect();
    }

    void connect() {
        QObject::connect(driver.get(), &ProgramDriver::finished, driver.get(),
                         [this](bool ok, const QString& message) {
                             ended = true;
                             endedOk = ok;
                             endMessage = message.toStdString();
                         });
        QObject::connect(driver.get(), &ProgramDriver::lineChanged, driver.get(),
                         [this](int line) { lines.push_back(line); });
        QObject::connect(driver.get(), &ProgramDriver::programEvent, driver.get(),
                         [this](const RunEvent& e) { events.push_back(e); });
    }

    bool coil(std::uint16_t address) {
        std::vector<bool> values;
        EXPECT_EQ(server->registers().readCoils(address, 1, &values),
                  sim::modbus::ExceptionCode::None);
        return !values.empty() && values[0];
    }

    std::size_t count(RunEventType type) const {
        std::size_t n = 0;
        for (const RunEvent& e : events) {
            n += e.type == type ? 1 : 0;
        }
        return n;
    }

    std::unique_ptr<sim::VirtualRobotServer> server;
    RobotLink link;
    std::unique_ptr<ProgramDriver> driver;
    core::PointList points{{{"P[1]", {30, 30, 30}, {0, 0, 0}}, {"P[2]", {40, 20, 50}, {0, 0, 0}}}};
    bool ended = false;
    bool endedOk = false;
    std::string endMessage;
    std::vector<int> lines;
    std::vector<RunEvent> events;
};

TEST_F(ProgramDriverOnDeltasim, LabelJumpsAndAForLoopReachEnd) {
    ASSERT_NO_FATAL_FAILURE(start(0));
    const core::tp::Program program = parseChecked("R[1]=0 ;\n"                // 1
                                                   "JMP LBL[2] ;\n"            // 2
                                                   "LBL[1] ;\n"                // 3
                                                   "R[1]=99 ;\n"               // 4 skipped
                                                   "LBL[2] ;\n"                // 5
                                                   "FOR R[2]=1 TO 3 ;\n"       // 6
                                                   "J P[1] 100% FINE ;\n"      // 7
                                                   "J P[2] 100% FINE ;\n"      // 8
                                                   "R[1]=R[1]+R[2] ;\n"        // 9
                                                   "ENDFOR ;\n"                // 10
                                                   "IF R[1]<>6,JMP LBL[1] ;\n" // 11
                                                   "END ;\n",                  // 12
                                                   points);
    ASSERT_EQ(driver->start(program, points), core::tp::RunResult::Ok);
    ASSERT_EVENTUALLY(ended, 20000);
    EXPECT_TRUE(endedOk) << endMessage;
    EXPECT_EQ(driver->endReason(), ProgramDriver::EndReason::Finished);
    EXPECT_EQ(driver->runner().registerValue(1), 6.0); // 1 + 2 + 3, line 4 never ran
    EXPECT_EQ(std::count(lines.begin(), lines.end(), 4), 0);
    EXPECT_EQ(std::count(lines.begin(), lines.end(), 7), 3);
    EXPECT_EQ(lines.back(), 12);
    // Six moves reached the robot, and it holds the last one.
    EXPECT_EQ(server->registers().acceptedMoves(), 6u);
    const auto target = server->registers().model().targetDeg();
    EXPECT_NEAR(target[0], 40.0, 1e-4);
    EXPECT_NEAR(target[1], 20.0, 1e-4);
    EXPECT_NEAR(target[2], 50.0, 1e-4);
}

TEST_F(ProgramDriverOnDeltasim, RegistersOutliveANewGeometryAndTheNextRun) {
    ASSERT_NO_FATAL_FAILURE(start(0));
    const core::tp::Program first = parseChecked("R[4]=12.5 ;\n"
                                                 "J P[1] 100% FINE ;\n"
                                                 "PR[2]=JPOS ;\n"
                                                 "PR[2,3]=PR[2,3]+5 ;\n"
                                                 "END ;\n",
                                                 points);
    ASSERT_EQ(driver->start(first, points), core::tp::RunResult::Ok);
    ASSERT_EVENTUALLY(ended, 10000);
    ASSERT_TRUE(endedOk) << endMessage;
    const core::tp::PositionRegister taught = driver->runner().positionRegister(2);
    EXPECT_TRUE(taught.joint);
    EXPECT_NEAR(taught.values[2], points[0].anglesDeg[2] + 5, 1e-3);

    // The instructor applies other dimensions between two runs.
    core::DeltaGeometry g = core::DeltaGeometry::labRobot();
    g.re = 240;
    ASSERT_TRUE(driver->setKinematics(core::DeltaKinematics(g)));
    EXPECT_EQ(driver->runner().registerValue(4), 12.5);
    EXPECT_EQ(driver->runner().positionRegister(2).values, taught.values);

    // The next run moves to what the last one taught.
    ended = false;
    const core::tp::Program second = parseChecked("J PR[2] 100% FINE ;\n"
                                                  "R[5]=R[4]*2 ;\n"
                                                  "END ;\n",
                                                  points);
    ASSERT_EQ(driver->start(second, points), core::tp::RunResult::Ok);
    ASSERT_EVENTUALLY(ended, 10000);
    ASSERT_TRUE(endedOk) << endMessage;
    EXPECT_EQ(driver->runner().registerValue(5), 25.0);
    const auto target = server->registers().model().targetDeg();
    for (std::size_t j = 0; j < 3; ++j) {
        EXPECT_NEAR(target[j], taught.values[j], 1e-3) << "joint " << j + 1;
    }
}

TEST_F(ProgramDriverOnDeltasim, OutputWritesAreSeenInTheRobotsCoils) {
    ASSERT_NO_FATAL_FAILURE(start(0));
    const core::tp::Program program = parseChecked("RO[1]=ON ;\n"
                                                   "RO[3]=ON ;\n"
                                                   "DO[2]=ON ;\n"
                                                   "DO[5]=ON ;\n"
                                                   "DO[5]=OFF ;\n"
                                                   "IF RO[3]=ON,JMP LBL[1] ;\n"
                                                   "ABORT ;\n"
                                                   "LBL[1] ;\n"
                                                   "WAIT DO[2]=ON ;\n"
                                                   "END ;\n",
                                                   points);
    ASSERT_EQ(driver->start(program, points), core::tp::RunResult::Ok);
    ASSERT_EVENTUALLY(ended, 10000);
    EXPECT_TRUE(endedOk) << endMessage;
    EXPECT_EQ(count(RunEventType::OutputSet), 5u);
    // The writes are queued to the robot in order; wait for the last.
    ASSERT_EVENTUALLY(
        !link.lastFeedback().digitalOutputs[4] && link.lastFeedback().digitalOutputs[1], 5000);
    EXPECT_TRUE(coil(regs::kCoilEffector));            // RO[1]
    EXPECT_FALSE(coil(regs::kCoilRobotOutputs));       // RO[2]
    EXPECT_TRUE(coil(regs::kCoilRobotOutputs + 1));    // RO[3]
    EXPECT_TRUE(coil(regs::kCoilDigitalOutputs + 1));  // DO[2]
    EXPECT_FALSE(coil(regs::kCoilDigitalOutputs + 4)); // DO[5]
    EXPECT_TRUE(link.lastFeedback().effectorOn);
}

TEST_F(ProgramDriverOnDeltasim, LMoveWhoseMiddleLeavesTheWorkspaceIsRefusedBeforeMoving) {
    ASSERT_NO_FATAL_FAILURE(start(0));
    // Both ends reachable, the middle is not (the path of test_cartesian_path.cpp).
    const core::tp::Program program =
        parseChecked("/PROG BAD\n/MN\n 1: J P[1] 100% FINE ;\n 2: L P[2] 100mm/sec FINE ;\n"
                     "/POS\n"
                     "P[1]{\n GP1:\n UF : 0, UT : 0,\n X = -50 mm, Y = -30 mm, Z = -110 mm\n};\n"
                     "P[2]{\n GP1:\n UF : 0, UT : 0,\n X = 50 mm, Y = -30 mm, Z = -110 mm\n};\n"
                     "/END\n",
                     points);
    ASSERT_EQ(driver->start(program, points), core::tp::RunResult::Ok);
    ASSERT_EVENTUALLY(ended, 10000);
    EXPECT_FALSE(endedOk);
    EXPECT_EQ(driver->endReason(), ProgramDriver::EndReason::ProgramError);
    EXPECT_EQ(driver->runner().error().pos.line, 4u);
    EXPECT_NE(endMessage.find("BAD line 4: position not reachable"), std::string::npos)
        << endMessage;
    // Only the J move reached the robot: nothing of the L move was sent.
    EXPECT_EQ(server->registers().acceptedMoves(), 1u);
    EXPECT_EQ(count(RunEventType::TargetSent), 1u);
}

TEST_F(ProgramDriverOnDeltasim, LinkLostDuringAMoveStopsTheProgramWithTheLine) {
    ASSERT_NO_FATAL_FAILURE(start(1.0)); // real time: a 10% move takes seconds
    const core::tp::Program program = parseChecked("R[1]=1 ;\n"
                                                   "J P[1] 100% FINE ;\n"
                                                   "J P[2] 5% FINE ;\n"
                                                   "R[1]=2 ;\n",
                                                   points);
    ASSERT_EQ(driver->start(program, points), core::tp::RunResult::Ok);
    ASSERT_EVENTUALLY(
        count(RunEventType::TargetSent) == 2u && server->registers().acceptedMoves() == 2u, 15000);
    ASSERT_EQ(driver->runner().state(), RunState::Running);
    server->stop(); // the robot goes away mid-move
    ASSERT_EVENTUALLY(ended, 10000);
    EXPECT_FALSE(endedOk);
    EXPECT_EQ(driver->endReason(), ProgramDriver::EndReason::LinkLost);
    EXPECT_EQ(endMessage, "line 3: link lost");
    EXPECT_EQ(driver->runner().state(), RunState::Failed);
    EXPECT_EQ(driver->runner().registerValue(1), 1.0); // line 4 never ran
}

TEST_F(ProgramDriverOnDeltasim, AbortMidMoveStopsTheRobotWhereItIs) {
    ASSERT_NO_FATAL_FAILURE(start(1.0));
    const core::tp::Program program = parseChecked("J P[1] 100% FINE ;\n"
                                                   "J P[2] 5% FINE ;\n",
                                                   points);
    ASSERT_EQ(driver->start(program, points), core::tp::RunResult::Ok);
    ASSERT_EVENTUALLY(server->registers().acceptedMoves() == 2u &&
                          link.lastFeedback().speedsDegPerS.norm() > 0.5,
                      15000);
    ASSERT_EQ(driver->abort(), core::tp::RunResult::Ok);
    EXPECT_TRUE(ended);
    EXPECT_EQ(endMessage, "aborted at line 2");
    EXPECT_EQ(driver->endReason(), ProgramDriver::EndReason::Aborted);
    // The robot got a HOLD: it stops where it is, short of P[2], and is never "reached".
    ASSERT_EVENTUALLY(server->registers().model().held(), 5000);
    EXPECT_EQ(server->registers().acceptedMoves(), 2u) << "no target more";
    const auto target = server->registers().model().targetDeg();
    EXPECT_GT(std::abs(target[2] - 50.0), 1.0);
    EXPECT_FALSE(server->registers().model().reached());
}

TEST_F(ProgramDriverOnDeltasim, SingleStepRunsOneStatementPerStep) {
    ASSERT_NO_FATAL_FAILURE(start(0));
    const core::tp::Program program = parseChecked("R[1]=1 ;\n"
                                                   "J P[1] 100% FINE ;\n"
                                                   "R[1]=3 ;\n"
                                                   "END ;\n",
                                                   points);
    ASSERT_EQ(driver->start(program, points, {}, true), core::tp::RunResult::Ok);
    EXPECT_EQ(driver->currentLine(), 1);
    for (int line = 1; line <= 3; ++line) {
        ASSERT_EQ(driver->step(), core::tp::RunResult::Ok);
        ASSERT_EVENTUALLY(driver->runner().state() == RunState::Paused &&
                              driver->runner().statementsExecuted() ==
                                  static_cast<std::size_t>(line),
                          10000);
        EXPECT_EQ(lines.back(), line);
    }
    EXPECT_EQ(driver->runner().registerValue(1), 3.0);
    EXPECT_EQ(server->registers().acceptedMoves(), 1u);
    ASSERT_EQ(driver->resume(), core::tp::RunResult::Ok);
    ASSERT_EVENTUALLY(ended, 5000);
    EXPECT_TRUE(endedOk);
}

} // namespace
} // namespace deltalab::link
