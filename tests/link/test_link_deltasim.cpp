/// RobotLink and ReplayDriver against DeltaLab's own virtual robot on 127.0.0.1: a
/// VirtualRobotServer embedded in this process (same thread as the test: it is event-driven,
/// and the link talks to it from its own worker thread), and the deltasim program for the
/// robot that is killed and restarted mid-replay. The pymodbus tests (test_robot_link.cpp,
/// test_replay_driver.cpp) check the same behaviour against a server nobody here wrote.

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>
#include <gtest/gtest.h>

#include <deltalab/core/delta_kinematics.h>
#include <deltalab/link/replay_driver.h>
#include <deltalab/link/robot_link.h>
#include <deltalab/sim/virtual_robot_server.h>

#include "link_test_support.h"
#include "peer_process.h"
#include "qt_gtest.h"

namespace deltalab::link {
namespace {

namespace regs = core::regs;
using regs::WordOrder;

using test::fastLoopbackSettings;
using test::reachedRows;

/// The lab robot; `timeFactor` 0 = instant (every accepted target reached at once).
sim::SimConfig simConfig(double timeFactor, WordOrder order = WordOrder::ABCD) {
    sim::SimConfig c = sim::SimConfig::labDefaults();
    c.timeFactor = timeFactor;
    c.wordOrder = order;
    c.port = 0;
    return c;
}

/// Holding registers 0–13 as the server holds them (the last accepted move block).
std::vector<std::uint16_t> moveBlock(sim::VirtualRobotServer& server) {
    std::vector<std::uint16_t> out;
    const auto code = server.registers().readHoldingRegisters(0, regs::kHoldMoveBlockCount, &out);
    EXPECT_EQ(code, sim::modbus::ExceptionCode::None);
    return out;
}

core::PointList threePoints() {
    core::PointList list;
    list.add({"P[1]", {10, 20, 30}, {0, 0, 0}});
    list.add({"P[2]", {20, 30, 40}, {0, 0, 0}});
    list.add({"P[3]", {5, 5, 5}, {0, 0, 0}});
    return list;
}

bool connectLink(RobotLink& link, const LinkSettings& s) {
    link.connectTo(s);
    return QTest::qWaitFor([&] { return link.state() == LinkState::Connected; }, 10000);
}

// ---- every word order ----------------------------------------------------------------------

struct OrderCase {
    const char* name;
    WordOrder order;
    /// 23.456f is 0x41BBA5E3: the two registers each order must leave in holding 0–1.
    std::uint16_t first[2];
};

void PrintTo(const OrderCase& c, std::ostream* os) {
    *os << c.name;
}

class DeltasimWordOrder : public ::testing::TestWithParam<OrderCase> {};

TEST_P(DeltasimWordOrder, ServerHoldsExactlyTheFloatsSent) {
    const OrderCase& c = GetParam();
    sim::VirtualRobotServer server(simConfig(0, c.order));
    ASSERT_TRUE(server.listen(QHostAddress::LocalHost, 0)) << server.errorString().toStdString();
    RobotLink link;
    ASSERT_TRUE(connectLink(link, fastLoopbackSettings(server.serverPort(), c.order)));
    ASSERT_EQ(link.mapSupport(), MapSupport::Extended);

    const core::JointAngles target{23.456, -7.25, 33.125};
    const Eigen::Vector3d speeds{30.0, 0.0, 45.5};
    QSignalSpy reached(&link, &RobotLink::positionReached);
    link.sendJointTarget(target, speeds, 4242);
    ASSERT_TRUE(reached.wait(5000));
    EXPECT_EQ(reached.first().first().value<quint16>(), 4242);

    const std::vector<std::uint16_t> held = moveBlock(server);
    ASSERT_EQ(held.size(), regs::kHoldMoveBlockCount);
    EXPECT_EQ(held[0], c.first[0]);
    EXPECT_EQ(held[1], c.first[1]);
    for (int k = 0; k < 3; ++k) {
        const auto at = static_cast<std::size_t>(2 * k);
        EXPECT_EQ(regs::decodeFloat(held[at], held[at + 1], c.order), static_cast<float>(target[k]))
            << "target " << k + 1;
        EXPECT_EQ(regs::decodeFloat(held[regs::kHoldSpeed + at], held[regs::kHoldSpeed + at + 1],
                                    c.order),
                  static_cast<float>(speeds[k]))
            << "speed " << k + 1;
        // The robot itself took the same numbers, so the server decoded them in this order.
        EXPECT_EQ(server.registers().model().targetDeg()[static_cast<std::size_t>(k)],
                  static_cast<double>(static_cast<float>(target[k])));
    }
    EXPECT_EQ(held[regs::kHoldSequence], 4242);
    EXPECT_EQ(held[regs::kHoldOverride], 100);

    // And the way back: actual angles (input 0–5) decode in the same order.
    QSignalSpy feedback(&link, &RobotLink::feedbackReceived);
    ASSERT_TRUE(feedback.wait(5000));
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(link.lastFeedback().anglesDeg[k],
                  static_cast<double>(static_cast<float>(target[k])));
    }
}

INSTANTIATE_TEST_SUITE_P(Orders, DeltasimWordOrder,
                         ::testing::Values(OrderCase{"ABCD", WordOrder::ABCD, {16827, 42467}},
                                           OrderCase{"CDAB", WordOrder::CDAB, {42467, 16827}},
                                           OrderCase{"BADC", WordOrder::BADC, {47937, 58277}},
                                           OrderCase{"DCBA", WordOrder::DCBA, {58277, 47937}}),
                         [](const auto& p) { return std::string(p.param.name); });

/// Without a geometry of its own (the pendant's case), the link reads the robot's dimensions
/// on connect and checks its x, y, z against the FK of its angles with them. A wrong word order
/// garbles the dimensions or the pose (BADC too): an error before Connected, never a move.
struct MismatchCase {
    const char* name;
    WordOrder server;
    WordOrder link;
};

void PrintTo(const MismatchCase& c, std::ostream* os) {
    *os << c.name;
}

class DeltasimWrongWordOrder : public ::testing::TestWithParam<MismatchCase> {};

TEST_P(DeltasimWrongWordOrder, IsALinkErrorBeforeConnected) {
    const MismatchCase& c = GetParam();
    sim::VirtualRobotServer server(simConfig(0, c.server));
    ASSERT_TRUE(server.listen(QHostAddress::LocalHost, 0)) << server.errorString().toStdString();
    RobotLink link;
    QSignalSpy states(&link, &RobotLink::stateChanged);
    LinkSettings settings = fastLoopbackSettings(server.serverPort(), c.link);
    ASSERT_FALSE(settings.geometry);
    link.connectTo(settings);
    ASSERT_EVENTUALLY(link.state() == LinkState::Error, 10000);
    EXPECT_TRUE(link.stateReason().startsWith(
        QStringLiteral("the robot's values do not match: wrong float word order?")))
        << link.stateReason().toStdString();
    for (const auto& state : states) {
        EXPECT_NE(state.first().value<LinkState>(), LinkState::Connected);
    }
    EXPECT_EQ(server.registers().acceptedMoves(), 0u);
}

INSTANTIATE_TEST_SUITE_P(
    Orders, DeltasimWrongWordOrder,
    ::testing::Values(MismatchCase{"ABCD_as_CDAB", WordOrder::ABCD, WordOrder::CDAB},
                      MismatchCase{"ABCD_as_BADC", WordOrder::ABCD, WordOrder::BADC},
                      MismatchCase{"ABCD_as_DCBA", WordOrder::ABCD, WordOrder::DCBA},
                      MismatchCase{"CDAB_as_ABCD", WordOrder::CDAB, WordOrder::ABCD}),
    [](const auto& p) { return std::string(p.param.name); });

TEST(DeltasimRobotDimensions, ChangedWhileConnectedAreReadAgainNotAnError) {
    sim::VirtualRobotServer server(simConfig(0));
    ASSERT_TRUE(server.listen(QHostAddress::LocalHost, 0)) << server.errorString().toStdString();
    RobotLink link;
    ASSERT_TRUE(connectLink(link, fastLoopbackSettings(server.serverPort())));
    QSignalSpy reached(&link, &RobotLink::positionReached);
    link.sendJointTarget({20.0, 30.0, 40.0}, {0, 0, 0}, 7);
    ASSERT_TRUE(reached.wait(5000));
    // The instructor lengthens the forearms by 40 mm: the robot's x, y, z move by far more
    // than the check's tolerance.
    core::DeltaGeometry longer = core::DeltaGeometry::labRobot();
    longer.re += 40.0;
    const sim::ParameterCheck set = server.registers().setValues(
        regs::Writer::Instructor,
        {{static_cast<std::uint16_t>(regs::kParGeometry + 6), longer.re}});
    ASSERT_TRUE(set.ok()) << set.describe();
    const core::Position expected =
        core::DeltaKinematics(longer).forward(core::JointAngles{20.0, 30.0, 40.0}).position;
    ASSERT_EVENTUALLY((link.lastFeedback().positionMm - expected).norm() < 0.01, 5000)
        << link.stateReason().toStdString() << " at " << link.lastFeedback().positionMm.transpose()
        << " for " << expected.transpose();
    QSignalSpy feedback(&link, &RobotLink::feedbackReceived);
    ASSERT_EVENTUALLY(feedback.count() >= 10, 5000);
    EXPECT_EQ(link.state(), LinkState::Connected) << link.stateReason().toStdString();
}

// ---- reached, per point --------------------------------------------------------------------

class DeltasimReplay : public ::testing::TestWithParam<double> {};

TEST_P(DeltasimReplay, EachPointIsReachedInOrderBeforeTheNextIsSent) {
    sim::VirtualRobotServer server(simConfig(GetParam()));
    ASSERT_TRUE(server.listen(QHostAddress::LocalHost, 0)) << server.errorString().toStdString();
    RobotLink link;
    ASSERT_TRUE(connectLink(link, fastLoopbackSettings(server.serverPort())));
    ReplayDriver driver(link);
    driver.setPointTimeout(10000);
    QSignalSpy events(&driver, &ReplayDriver::replayEvent);
    QSignalSpy ended(&driver, &ReplayDriver::replayEnded);
    // Where the robot really is whenever a point counts as reached (same thread as the server).
    std::vector<std::array<double, 3>> poseAtReached;
    std::vector<std::uint64_t> movesAtReached;
    QObject::connect(&driver, &ReplayDriver::replayEvent, &server, [&](const core::ReplayEvent& e) {
        if (e.type == core::ReplayEventType::PointReached) {
            poseAtReached.push_back(server.registers().model().anglesDeg());
            movesAtReached.push_back(server.registers().acceptedMoves());
        }
    });
    const core::PointList points = threePoints();
    ASSERT_EQ(driver.start(points, core::DeltaKinematics()), core::ReplayResult::Ok);
    ASSERT_TRUE(ended.wait(30000));
    EXPECT_TRUE(ended.first().first().toBool()) << ended.first().at(1).toString().toStdString();

    EXPECT_EQ(reachedRows(events), (std::vector<std::size_t>{0, 1, 2}));
    ASSERT_EQ(poseAtReached.size(), 3u);
    const double tolerance = server.registers().model().parameters().motion.toleranceDeg;
    for (std::size_t row = 0; row < 3; ++row) {
        // Reached means there: the next point was not sent before this one was reached.
        EXPECT_EQ(movesAtReached[row], row + 1);
        for (std::size_t k = 0; k < 3; ++k) {
            EXPECT_NEAR(poseAtReached[row][k], points[row].anglesDeg[static_cast<Eigen::Index>(k)],
                        tolerance)
                << "row " << row << " joint " << k + 1;
        }
    }
    // The pose the link reports at the end is the last point's.
    QSignalSpy feedback(&link, &RobotLink::feedbackReceived);
    ASSERT_TRUE(feedback.wait(5000));
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(link.lastFeedback().anglesDeg[k], 5.0, tolerance);
    }
}

INSTANTIATE_TEST_SUITE_P(TimeFactors, DeltasimReplay, ::testing::Values(0.0, 10.0),
                         [](const auto& p) {
                             return p.param == 0 ? std::string("Instant")
                                                 : "Speed" + std::to_string(int(p.param));
                         });

// ---- refused targets -----------------------------------------------------------------------

struct RefusedCase {
    const char* name;
    core::JointAngles target;
    regs::RejectReason reason;
};

void PrintTo(const RefusedCase& c, std::ostream* os) {
    *os << c.name;
}

class DeltasimRefuses : public ::testing::TestWithParam<RefusedCase> {};

TEST_P(DeltasimRefuses, TargetIsRefusedWithException3AndThePreviousTargetKept) {
    sim::VirtualRobotServer server(simConfig(0));
    ASSERT_TRUE(server.listen(QHostAddress::LocalHost, 0)) << server.errorString().toStdString();
    RobotLink link;
    ASSERT_TRUE(connectLink(link, fastLoopbackSettings(server.serverPort())));
    QSignalSpy reached(&link, &RobotLink::positionReached);
    link.sendJointTarget({10, 20, 30}, {0, 0, 0}, 1);
    ASSERT_TRUE(reached.wait(5000));
    const std::vector<std::uint16_t> before = moveBlock(server);
    const std::uint64_t movesBefore = server.registers().acceptedMoves();

    // Straight through RobotLink: ReplayDriver and RobotSession would refuse it before sending.
    QSignalSpy refused(&link, &RobotLink::targetRefused);
    link.sendJointTarget(GetParam().target, {0, 0, 0}, 2);
    ASSERT_TRUE(refused.wait(5000));
    EXPECT_EQ(refused.first().at(0).value<quint16>(), 2);
    EXPECT_EQ(refused.first().at(1).toInt(), 3); // illegal data value
    EXPECT_EQ(server.registers().acceptedMoves(), movesBefore);
    EXPECT_EQ(moveBlock(server), before);
    EXPECT_EQ(server.registers().lastReject(), GetParam().reason);
    // The link saw the reason too (input 19) and still works.
    ASSERT_EVENTUALLY((link.lastFeedback().rejectReason) ==
                          (static_cast<std::uint16_t>(GetParam().reason)),
                      5000);
    EXPECT_EQ(link.state(), LinkState::Connected);
    link.sendJointTarget({5, 5, 5}, {0, 0, 0}, 3);
    ASSERT_EVENTUALLY(reached.last().first().value<quint16>() == 3, 5000);
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

INSTANTIATE_TEST_SUITE_P(
    Targets, DeltasimRefuses,
    ::testing::Values(RefusedCase{"NaN", {10, kNaN, 30}, regs::RejectReason::NonFinite},
                      RefusedCase{"Infinity", {kInf, 20, 30}, regs::RejectReason::NonFinite},
                      RefusedCase{"AboveMax", {10, 95, 30}, regs::RejectReason::OutsideLimits},
                      RefusedCase{"BelowMin", {10, 20, -25}, regs::RejectReason::OutsideLimits}),
    [](const auto& p) { return std::string(p.param.name); });

TEST(DeltasimLocalControl, ATargetRefusedUnderLocalControlSaysSoAndIsNotSentAgain) {
    sim::VirtualRobotServer server(simConfig(0));
    ASSERT_TRUE(server.listen(QHostAddress::LocalHost, 0)) << server.errorString().toStdString();
    RobotLink link;
    ASSERT_TRUE(connectLink(link, fastLoopbackSettings(server.serverPort())));
    EXPECT_TRUE(link.lastFeedback().hasLocalControl());
    QSignalSpy coil(&link, &RobotLink::coilWritten);
    link.writeCoil(regs::kCoilLocalControl, true);
    ASSERT_TRUE(coil.wait(5000));
    ASSERT_TRUE(coil.first().at(2).toBool()) << coil.first().at(3).toString().toStdString();
    const std::uint64_t movesBefore = server.registers().acceptedMoves();

    // Sent at once, before a poll has reported status bit 7: the link knows from its own write.
    QSignalSpy refused(&link, &RobotLink::targetRefused);
    QSignalSpy errors(&link, &RobotLink::errorOccurred);
    link.sendJointTarget({10, 20, 30}, {0, 0, 0}, 4);
    ASSERT_TRUE(refused.wait(5000));
    EXPECT_EQ(refused.first().at(0).value<quint16>(), 4);
    EXPECT_EQ(refused.first().at(1).toInt(), 2);
    EXPECT_EQ(refused.first().at(2).toString(),
              QStringLiteral("the robot is under local control on its panel: motion from the "
                             "pendant is refused"));
    ASSERT_FALSE(errors.isEmpty());
    EXPECT_TRUE(errors.last().first().toString().startsWith(
        QStringLiteral("the robot is under local control on its panel")))
        << errors.last().first().toString().toStdString();
    EXPECT_EQ(server.registers().lastReject(), regs::RejectReason::LocalControl);
    ASSERT_EVENTUALLY(link.lastFeedback().localControl(), 5000);
    QSignalSpy polls(&link, &RobotLink::feedbackReceived);
    ASSERT_EVENTUALLY(polls.size() >= 4, 5000); // a refused target is not sent again
    EXPECT_EQ(refused.size(), 1);
    EXPECT_EQ(server.registers().acceptedMoves(), movesBefore);

    // Local control off: the next target is taken.
    link.writeCoil(regs::kCoilLocalControl, false);
    QSignalSpy reached(&link, &RobotLink::positionReached);
    link.sendJointTarget({10, 20, 30}, {0, 0, 0}, 5);
    ASSERT_EVENTUALLY(!reached.isEmpty() && reached.last().first().value<quint16>() == 5, 5000);
    EXPECT_FALSE(link.lastFeedback().localControl());
}

// ---- faults --------------------------------------------------------------------------------

TEST(DeltasimFault, ServerAnsweringExceptionsNeverHangsTheLink) {
    sim::SimConfig config = simConfig(0);
    config.transport.exceptionFraction = 0.3;
    config.transport.exceptionCode = 0x04; // server device failure
    sim::VirtualRobotServer server(config);
    ASSERT_TRUE(server.listen(QHostAddress::LocalHost, 0)) << server.errorString().toStdString();
    RobotLink link;
    QSignalSpy states(&link, &RobotLink::stateChanged);
    QSignalSpy traffic(&link, &RobotLink::trafficLogged);
    ASSERT_TRUE(connectLink(link, fastLoopbackSettings(server.serverPort())));
    // An exception is not an "illegal address": the map is still the full one.
    EXPECT_EQ(link.mapSupport(), MapSupport::Extended);

    // Every target is accepted once and reached: one answered with 04 (the server could not
    // take it, which says nothing about the target) is sent again, never refused.
    QSignalSpy accepted(&link, &RobotLink::targetAccepted);
    QSignalSpy refused(&link, &RobotLink::targetRefused);
    QSignalSpy reached(&link, &RobotLink::positionReached);
    constexpr int kTargets = 20;
    for (quint16 seq = 1; seq <= kTargets; ++seq) {
        link.sendJointTarget({static_cast<double>(seq), 10, 20}, {0, 0, 0}, seq);
        ASSERT_TRUE(QTest::qWaitFor(
            [&] { return !reached.isEmpty() && reached.last().first().value<quint16>() == seq; },
            5000))
            << "target " << seq << " never reported reached";
    }
    EXPECT_EQ(accepted.count(), kTargets);
    EXPECT_TRUE(refused.isEmpty());
    // Exceptions were seen on the wire, and the connection stayed up throughout.
    int exceptions = 0;
    for (const auto& t : traffic) {
        exceptions += t.first().value<TrafficEntry>().exceptionCode == 4 ? 1 : 0;
    }
    EXPECT_GT(exceptions, 0);
    for (const auto& s : states) {
        const auto state = s.first().value<LinkState>();
        EXPECT_TRUE(state == LinkState::Connecting || state == LinkState::Connected)
            << toString(state) << ": " << s.at(1).toString().toStdString();
    }
    EXPECT_EQ(link.state(), LinkState::Connected);
}

TEST(DeltasimFault, ExceptionOnTheDetectionReadIsRetriedNotTakenForTheOriginalBlock) {
    // With every other request failing, the first read on connect fails for some seeds: find
    // one by looking at a fresh connection each time (deterministic per seed).
    sim::SimConfig config = simConfig(0);
    config.transport.exceptionFraction = 0.5;
    config.transport.exceptionCode = 0x06; // server busy
    int detectionsHit = 0;
    for (std::uint64_t seed = 1; seed <= 8 && detectionsHit < 2; ++seed) {
        config.transport.seed = seed;
        sim::VirtualRobotServer server(config);
        ASSERT_TRUE(server.listen(QHostAddress::LocalHost, 0));
        RobotLink link;
        QSignalSpy traffic(&link, &RobotLink::trafficLogged);
        ASSERT_TRUE(connectLink(link, fastLoopbackSettings(server.serverPort())));
        ASSERT_FALSE(traffic.isEmpty());
        const auto first = traffic.first().first().value<TrafficEntry>();
        if (first.functionCode == 4 && first.exceptionCode == 6) {
            ++detectionsHit;
        }
        EXPECT_EQ(link.mapSupport(), MapSupport::Extended) << "seed " << seed;
        link.disconnectFrom();
        ASSERT_EVENTUALLY((link.state()) == (LinkState::Disconnected), 5000);
    }
    EXPECT_GT(detectionsHit, 0) << "no seed made the detection read fail; pick others";
}

TEST(DeltasimFault, SlowServerWithinTheTimeoutStillWorks) {
    sim::SimConfig config = simConfig(0);
    config.transport.replyDelayMs = 120;
    sim::VirtualRobotServer server(config);
    ASSERT_TRUE(server.listen(QHostAddress::LocalHost, 0));
    RobotLink link;
    QSignalSpy states(&link, &RobotLink::stateChanged);
    QSignalSpy traffic(&link, &RobotLink::trafficLogged);
    ASSERT_TRUE(connectLink(link, fastLoopbackSettings(server.serverPort()))); // timeout 300 ms
    QSignalSpy reached(&link, &RobotLink::positionReached);
    link.sendJointTarget({10, 20, 30}, {0, 0, 0}, 11);
    ASSERT_TRUE(reached.wait(5000));
    EXPECT_EQ(reached.first().first().value<quint16>(), 11);
    for (const auto& t : traffic) {
        const auto entry = t.first().value<TrafficEntry>();
        EXPECT_TRUE(entry.ok) << entry.error.toStdString();
        EXPECT_GE(entry.roundTripMs, 100.0);
    }
    EXPECT_EQ(link.state(), LinkState::Connected);
    for (const auto& s : states) {
        EXPECT_NE(s.first().value<LinkState>(), LinkState::Reconnecting);
    }
}

TEST(DeltasimFault, ServerSlowerThanTheTimeoutIsDroppedAndReconnectedWhenItRecovers) {
    const quint16 port = test::freeLoopbackPort();
    sim::SimConfig slowConfig = simConfig(0);
    slowConfig.transport.replyDelayMs = 400;
    auto server = std::make_unique<sim::VirtualRobotServer>(slowConfig);
    ASSERT_TRUE(server->listen(QHostAddress::LocalHost, port));
    RobotLink link;
    LinkSettings s = fastLoopbackSettings(port);
    s.timeoutMs = 150;
    s.maxConsecutiveTimeouts = 2;
    QSignalSpy states(&link, &RobotLink::stateChanged);
    link.connectTo(s);
    // Detection replies come too late: the link gives up on the connection and retries.
    ASSERT_EVENTUALLY(server->connectionCount() > 0, 5000);
    ASSERT_EVENTUALLY(link.stateReason().contains(QStringLiteral("timed out")), 10000);
    EXPECT_NE(link.state(), LinkState::Connected);

    // The robot recovers (same port, no delay): the link reconnects on its own and works.
    server = std::make_unique<sim::VirtualRobotServer>(simConfig(0));
    ASSERT_TRUE(server->listen(QHostAddress::LocalHost, port))
        << server->errorString().toStdString();
    ASSERT_EVENTUALLY((link.state()) == (LinkState::Connected), 10000);
    QSignalSpy reached(&link, &RobotLink::positionReached);
    link.sendJointTarget({10, 20, 30}, {0, 0, 0}, 5);
    ASSERT_TRUE(reached.wait(5000));
    EXPECT_EQ(server->registers().acceptedMoves(), 1u);
}

// ---- the deltasim program killed and restarted mid-replay ------------------------------------

TEST(DeltasimProcess, KilledMidReplayPausesReconnectsAndResumesAtThePoint) {
    const quint16 port = test::freeLoopbackPort();
    const QStringList args{QStringLiteral("--port"), QString::number(port)};
    auto robot = std::make_unique<test::PeerProcess>();
    // Real time: each 10° move takes ≈ 0.3 s, so the kill lands while P[2] is on its way.
    ASSERT_TRUE(robot->start(QStringLiteral(DELTASIM_BINARY), args)) << robot->log().toStdString();
    RobotLink link;
    ASSERT_TRUE(connectLink(link, fastLoopbackSettings(port)));
    ReplayDriver driver(link);
    driver.setPointTimeout(10000);
    QSignalSpy events(&driver, &ReplayDriver::replayEvent);
    QSignalSpy ended(&driver, &ReplayDriver::replayEnded);
    bool killed = false;
    QObject::connect(&driver, &ReplayDriver::replayEvent, &driver, [&](const core::ReplayEvent& e) {
        if (e.type == core::ReplayEventType::PointReached && e.row == 0 && !killed) {
            killed = true;
            robot->kill();
        }
    });
    core::ReplayOptions options;
    options.autoResume = true;
    ASSERT_EQ(driver.start(threePoints(), core::DeltaKinematics(), options),
              core::ReplayResult::Ok);

    ASSERT_EVENTUALLY((driver.engine().state()) == (core::ReplayState::LinkLost), 10000);
    EXPECT_TRUE(killed);
    EXPECT_EQ(driver.engine().currentRow(), 1u); // paused at P[2], not past it
    EXPECT_EQ(driver.engine().pointsReached(), 1u);
    EXPECT_TRUE(ended.isEmpty());

    // Back on the same port (instant this time, so the rest is quick).
    robot = std::make_unique<test::PeerProcess>();
    ASSERT_TRUE(robot->start(QStringLiteral(DELTASIM_BINARY), args + QStringList{"--instant"}))
        << robot->log().toStdString();
    ASSERT_TRUE(ended.wait(15000));
    EXPECT_TRUE(ended.first().first().toBool()) << ended.first().at(1).toString().toStdString();

    // Each point reached once, in order, with the pause in between.
    EXPECT_EQ(reachedRows(events), (std::vector<std::size_t>{0, 1, 2}));
    std::vector<core::ReplayEventType> states;
    for (const auto& e : events) {
        const auto type = e.first().value<core::ReplayEvent>().type;
        if (type == core::ReplayEventType::LinkLost || type == core::ReplayEventType::Resumed ||
            type == core::ReplayEventType::PointReached) {
            states.push_back(type);
        }
    }
    using T = core::ReplayEventType;
    EXPECT_EQ(states, (std::vector<T>{T::PointReached, T::LinkLost, T::Resumed, T::PointReached,
                                      T::PointReached}));
    EXPECT_EQ(driver.engine().pointsReached(), 3u);
    // The restarted robot ends at P[3].
    QSignalSpy feedback(&link, &RobotLink::feedbackReceived);
    ASSERT_TRUE(feedback.wait(5000));
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(link.lastFeedback().anglesDeg[k], 5.0, 1e-3);
    }
}

} // namespace
} // namespace deltalab::link
