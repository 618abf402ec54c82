/// The original lab robot's register block (holding 0–5, coils 0–2) against an independent
/// pymodbus robot (tests/link/peers/robot_peer.py): the link reads the pose the robot holds
/// before anything moves, and a server without DeltaLab's map version is driven in this
/// reduced mode, whatever else it answers.

#include <cmath>
#include <string>

#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include <deltalab/core/replay_engine.h>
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

namespace regs = core::regs;

class OriginalBlockPeer : public ::testing::Test {
protected:
    bool startPeer(const QStringList& extra) {
        logPath = dir.filePath(QStringLiteral("writes.log"));
        QStringList args{test::robotPeerScript(), QStringLiteral("--log"), logPath,
                         QStringLiteral("--lifetime"), QStringLiteral("60")};
        return peer.start(QStringLiteral("/usr/bin/python3"), args + extra);
    }

    bool connectLink() {
        LinkSettings s = test::fastLoopbackSettings(peer.port());
        s.settleDelayMs = 60;
        link.connectTo(s);
        QSignalSpy connected(&link, &RobotLink::stateChanged);
        for (int i = 0; i < 100 && link.state() != LinkState::Connected; ++i) {
            connected.wait(100);
        }
        return link.state() == LinkState::Connected;
    }

    /// The targets the peer received (holding 0–5 of each write from 0), as angles [deg].
    std::vector<core::JointAngles> targetsWritten() const {
        std::vector<core::JointAngles> out;
        QFile f(logPath);
        if (!f.open(QIODevice::ReadOnly)) {
            return out;
        }
        for (const QString& line : QString::fromLatin1(f.readAll()).split('\n')) {
            const QStringList w = line.split(' ');
            if (w.size() < 8 || w[0] != QStringLiteral("hr") || w[1] != QStringLiteral("0")) {
                continue;
            }
            core::JointAngles a;
            for (int i = 0; i < 3; ++i) {
                a[i] = regs::decodeFloat(w[2 + 2 * i].toUShort(), w[3 + 2 * i].toUShort());
            }
            out.push_back(a);
        }
        return out;
    }

    QTemporaryDir dir;
    QString logPath;
    test::PeerProcess peer;
    RobotLink link;
};

TEST_F(OriginalBlockPeer, ThePoseTheRobotHoldsIsReadOnConnect) {
    ASSERT_TRUE(startPeer(
        {QStringLiteral("--original"), QStringLiteral("--hold"), QStringLiteral("40,40,40")}))
        << peer.log().toStdString();
    ASSERT_TRUE(connectLink());
    EXPECT_EQ(link.mapSupport(), MapSupport::Original);
    const RobotFeedback& f = link.lastFeedback();
    EXPECT_FALSE(f.hasActuals);
    ASSERT_TRUE(f.hasHeldTarget);
    ASSERT_TRUE(f.poseDeg().has_value());
    EXPECT_EQ(*f.poseDeg(), core::JointAngles(40, 40, 40));
    EXPECT_TRUE(link.stateReason().contains(QStringLiteral("original register block")))
        << link.stateReason().toStdString();
    EXPECT_TRUE(targetsWritten().empty()); // reading the pose moved nothing
}

TEST_F(OriginalBlockPeer, AnLMoveStartsFromThePoseTheRobotHolds) {
    ASSERT_TRUE(startPeer(
        {QStringLiteral("--original"), QStringLiteral("--hold"), QStringLiteral("40,40,40")}))
        << peer.log().toStdString();
    ASSERT_TRUE(connectLink());
    const core::PointList points{{{"P[1]", {44, 40, 40}, {0, 0, 0}}}};
    const core::tp::ParseResult parsed =
        core::tp::TpParser::parse("/PROG LINE\n/MN\n 1: L P[1] 200mm/sec FINE ;\n/END\n");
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
    ASSERT_EVENTUALLY(ended, 30000);
    EXPECT_TRUE(endedOk) << message.toStdString();
    const std::vector<core::JointAngles> targets = targetsWritten();
    ASSERT_FALSE(targets.empty());
    // A straight line from (40, 40, 40) to (44, 40, 40) stays close to both in joint space;
    // streamed from 0° its first targets would be near 0°.
    for (const core::JointAngles& t : targets) {
        for (int i = 0; i < 3; ++i) {
            EXPECT_GT(t[i], 39.0) << "joint " << i + 1 << " of " << t.transpose();
            EXPECT_LT(t[i], 45.0) << "joint " << i + 1 << " of " << t.transpose();
        }
    }
    EXPECT_NEAR(targets.back()[0], 44.0, 1e-3);
}

TEST_F(OriginalBlockPeer, AServerWithoutTheMapVersionIsDrivenAsTheOriginalBlock) {
    // Every register there and answered, but input 21 reads 0: a generic Modbus server (or one
    // answering zeros), not DeltaLab's map. Its zeros are no sequence numbers.
    ASSERT_TRUE(startPeer({QStringLiteral("--no-map-version")})) << peer.log().toStdString();
    ASSERT_TRUE(connectLink());
    EXPECT_EQ(link.mapSupport(), MapSupport::Original);
    EXPECT_TRUE(link.stateReason().contains(QStringLiteral("input register 21 holds 0")))
        << link.stateReason().toStdString();

    ReplayDriver replay(link);
    replay.setPointTimeout(15000);
    QSignalSpy ended(&replay, &ReplayDriver::replayEnded);
    const core::PointList points{
        {{"P[1]", {10, 20, 30}, {0, 0, 0}}, {"P[2]", {20, 10, 5}, {0, 0, 0}}}};
    ASSERT_EQ(replay.start(points, core::DeltaKinematics{}), core::ReplayResult::Ok);
    ASSERT_EVENTUALLY(!ended.isEmpty(), 30000);
    EXPECT_TRUE(ended.first().at(0).toBool()) << ended.first().at(1).toString().toStdString();
    const std::vector<core::JointAngles> targets = targetsWritten();
    ASSERT_EQ(targets.size(), 2u);
    EXPECT_EQ(targets[1], core::JointAngles(20, 10, 5));
}

} // namespace
} // namespace deltalab::link
