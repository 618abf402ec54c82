/// Pace: the link reads the status right after a target is acknowledged, so a robot that
/// reaches at once gets its next target at once — a replay or a program is paced by the robot,
/// not by the feedback poll. Against an independent pymodbus robot that reaches every target
/// on receipt (tests/link/peers/robot_peer.py), with a poll period far longer than the whole
/// run: the run ends without a single poll cycle (no coil or discrete-input read on the wire).

#include <algorithm>
#include <vector>

#include <QSignalSpy>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include <deltalab/core/tp_checker.h>
#include <deltalab/core/tp_parser.h>
#include <deltalab/link/program_driver.h>
#include <deltalab/link/replay_driver.h>
#include <deltalab/link/robot_link.h>

#include "link_test_support.h"
#include "peer_process.h"
#include "qt_gtest.h"

namespace deltalab::link {
namespace {

/// Longer than any run here may take: a poll cycle would mean the run waited for one.
constexpr int kLongPollMs = 60000;

class PaceAgainstPeer : public ::testing::TestWithParam<LinkThread> {
protected:
    void SetUp() override {
        ASSERT_TRUE(peer.start(QStringLiteral("/usr/bin/python3"),
                               {test::robotPeerScript(), QStringLiteral("--log"),
                                dir.filePath(QStringLiteral("writes.log")),
                                QStringLiteral("--lifetime"), QStringLiteral("60")}))
            << peer.log().toStdString();
        LinkSettings s = test::fastLoopbackSettings(peer.port());
        s.pollIntervalMs = kLongPollMs;
        QObject::connect(&link, &RobotLink::trafficLogged, &link, [this](const TrafficEntry& e) {
            functionCodes.push_back(e.functionCode);
        });
        link.connectTo(s);
        ASSERT_EVENTUALLY(link.state() == LinkState::Connected, 10000);
    }

    /// How many requests with this function code went out.
    int count(int functionCode) const {
        return static_cast<int>(
            std::count(functionCodes.begin(), functionCodes.end(), functionCode));
    }

    QTemporaryDir dir;
    test::PeerProcess peer;
    RobotLink link{GetParam()};
    std::vector<int> functionCodes;
};

TEST_P(PaceAgainstPeer, AReplayGoesOnAsSoonAsEachPointIsReached) {
    ReplayDriver replay(link);
    QSignalSpy ended(&replay, &ReplayDriver::replayEnded);
    const core::PointList points{{{"P[1]", {10, 20, 30}, {0, 0, 0}},
                                  {"P[2]", {20, 10, 5}, {0, 0, 0}},
                                  {"P[3]", {5, 5, 5}, {0, 0, 0}},
                                  {"P[4]", {30, 30, 30}, {0, 0, 0}}}};
    ASSERT_EQ(replay.start(points, core::DeltaKinematics{}), core::ReplayResult::Ok);
    ASSERT_EVENTUALLY(!ended.isEmpty(), 20000);
    EXPECT_TRUE(ended.first().at(0).toBool()) << ended.first().at(1).toString().toStdString();
    EXPECT_EQ(count(16), 4);    // one FC16 per point
    EXPECT_GE(count(4), 1 + 4); // the detection, then a status read after each target
    EXPECT_EQ(count(1), 0);     // no poll cycle was needed
    EXPECT_EQ(count(2), 0);
}

TEST_P(PaceAgainstPeer, AProgramGoesOnAsSoonAsEachMoveIsReached) {
    const core::PointList points{
        {{"P[1]", {10, 20, 30}, {0, 0, 0}}, {"P[2]", {20, 10, 5}, {0, 0, 0}}}};
    const core::tp::ParseResult parsed = core::tp::TpParser::parse(
        "/PROG PACE\n/MN\n 1: J P[1] 100% FINE ;\n 2: RO[1]=ON ;\n 3: J P[2] 100% FINE ;\n"
        " 4: J P[1] 100% FINE ;\n/END\n");
    core::tp::CheckOptions check;
    check.points = &points;
    ASSERT_TRUE(core::tp::TpChecker::check(parsed, check).empty());
    ProgramDriver driver(link, core::DeltaKinematics{});
    driver.setMotionTimeout(20000);
    bool ended = false;
    bool endedOk = false;
    QString message;
    QObject::connect(&driver, &ProgramDriver::finished, &driver, [&](bool ok, const QString& m) {
        ended = true;
        endedOk = ok;
        message = m;
    });
    ASSERT_EQ(driver.start(parsed.program, points), core::tp::RunResult::Ok);
    ASSERT_EVENTUALLY(ended, 20000);
    EXPECT_TRUE(endedOk) << message.toStdString();
    EXPECT_EQ(count(16), 3);
    EXPECT_EQ(count(5), 1); // RO[1]
    EXPECT_EQ(count(1), 0);
    EXPECT_EQ(count(2), 0);
}

INSTANTIATE_TEST_SUITE_P(Threads, PaceAgainstPeer,
                         ::testing::Values(LinkThread::Own, LinkThread::Caller),
                         test::linkThreadName);

} // namespace
} // namespace deltalab::link
