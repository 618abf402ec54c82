/// ReplayDriver: core's replay engine over RobotLink, against a pymodbus robot on 127.0.0.1,
/// including a robot that dies mid-replay and comes back.

#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>

#include <deltalab/link/replay_driver.h>

#include "link_test_support.h"
#include "peer_process.h"
#include "qt_gtest.h"

namespace deltalab::link {
namespace {

core::PointList threePoints() {
    core::PointList list;
    list.add({"P[1]", {10, 20, 30}, {0, 0, 0}});
    list.add({"P[2]", {20, 30, 40}, {15, 15, 15}});
    list.add({"P[3]", {5, 5, 5}, {0, 0, 0}});
    return list;
}

class ReplayAgainstPeer : public ::testing::Test {
protected:
    QStringList peerArgs(quint16 port, const QStringList& extra = {}) const {
        return QStringList{
                   test::robotPeerScript(),  QStringLiteral("--log"), logPath,
                   QStringLiteral("--port"), QString::number(port),   QStringLiteral("--lifetime"),
                   QStringLiteral("60")} +
               extra;
    }

    static LinkSettings settingsFor(quint16 port) { return test::fastLoopbackSettings(port); }

    /// θ1 of every target write in the peer's log, in order.
    std::vector<float> targetsLogged() const {
        std::vector<float> out;
        QFile f(logPath);
        if (f.open(QIODevice::ReadOnly)) {
            for (const QString& line : QString::fromLatin1(f.readAll()).split('\n')) {
                const QStringList w = line.split(' ');
                if (w.size() >= 8 && w[0] == QLatin1String("hr") && w[1] == QLatin1String("0")) {
                    out.push_back(core::regs::decodeFloat(w[2].toUShort(), w[3].toUShort()));
                }
            }
        }
        return out;
    }

    QTemporaryDir dir;
    QString logPath = dir.filePath(QStringLiteral("writes.log"));
    RobotLink link;
    core::DeltaKinematics kin;
};

TEST_F(ReplayAgainstPeer, ReplaysEveryPointOnceInOrder) {
    test::PeerProcess peer;
    ASSERT_TRUE(peer.start(QStringLiteral("/usr/bin/python3"), peerArgs(0)));
    link.connectTo(settingsFor(peer.port()));
    ASSERT_EVENTUALLY((link.state()) == (LinkState::Connected), 10000);
    ReplayDriver driver(link);
    QSignalSpy ended(&driver, &ReplayDriver::replayEnded);
    core::ReplayOptions options;
    options.loops = 2;
    ASSERT_EQ(driver.start(threePoints(), kin, options), core::ReplayResult::Ok);
    ASSERT_TRUE(ended.wait(10000));
    EXPECT_TRUE(ended.first().first().toBool()) << ended.first().at(1).toString().toStdString();
    EXPECT_EQ(driver.engine().pointsReached(), 6u);
    EXPECT_EQ(targetsLogged(), (std::vector<float>{10, 20, 5, 10, 20, 5}));
}

TEST_F(ReplayAgainstPeer, RobotKilledMidReplayPausesReconnectsAndResumesAtThePoint) {
    const quint16 port = test::freeLoopbackPort();
    auto peer = std::make_unique<test::PeerProcess>();
    // The robot dies on receiving the second target: P[1] was reached, P[2] never arrived.
    ASSERT_TRUE(
        peer->start(QStringLiteral("/usr/bin/python3"),
                    peerArgs(port, {QStringLiteral("--crash-on-target"), QStringLiteral("2")})));
    link.connectTo(settingsFor(port));
    ASSERT_EVENTUALLY((link.state()) == (LinkState::Connected), 10000);
    ReplayDriver driver(link);
    QSignalSpy events(&driver, &ReplayDriver::replayEvent);
    QSignalSpy ended(&driver, &ReplayDriver::replayEnded);
    core::ReplayOptions options;
    options.autoResume = true;
    ASSERT_EQ(driver.start(threePoints(), kin, options), core::ReplayResult::Ok);

    ASSERT_EVENTUALLY((driver.engine().state()) == (core::ReplayState::LinkLost), 10000);
    EXPECT_EQ(driver.engine().currentRow(), 1u); // paused at P[2], not past it
    EXPECT_EQ(driver.engine().pointsReached(), 1u);
    EXPECT_TRUE(ended.isEmpty());

    // The robot comes back on the same port; the replay goes on from P[2].
    peer = std::make_unique<test::PeerProcess>();
    ASSERT_TRUE(peer->start(QStringLiteral("/usr/bin/python3"), peerArgs(port)));
    ASSERT_TRUE(ended.wait(15000));
    EXPECT_TRUE(ended.first().first().toBool()) << ended.first().at(1).toString().toStdString();
    // Across both robot processes: each point once, in order.
    EXPECT_EQ(targetsLogged(), (std::vector<float>{10, 20, 5}));
    bool sawLinkLost = false, sawResumed = false;
    for (const auto& e : events) {
        const auto type = e.first().value<core::ReplayEvent>().type;
        sawLinkLost = sawLinkLost || type == core::ReplayEventType::LinkLost;
        sawResumed = sawResumed || (sawLinkLost && type == core::ReplayEventType::Resumed);
    }
    EXPECT_TRUE(sawLinkLost);
    EXPECT_TRUE(sawResumed);
}

TEST_F(ReplayAgainstPeer, RefusedPointFailsTheReplayNamingTheRow) {
    test::PeerProcess peer;
    ASSERT_TRUE(peer.start(QStringLiteral("/usr/bin/python3"),
                           peerArgs(0, {QStringLiteral("--refuse-targets")})));
    link.connectTo(settingsFor(peer.port()));
    ASSERT_EVENTUALLY((link.state()) == (LinkState::Connected), 10000);
    ReplayDriver driver(link);
    QSignalSpy ended(&driver, &ReplayDriver::replayEnded);
    ASSERT_EQ(driver.start(threePoints(), kin), core::ReplayResult::Ok);
    ASSERT_TRUE(ended.wait(10000));
    EXPECT_FALSE(ended.first().first().toBool());
    EXPECT_EQ(driver.engine().error().kind, core::ReplayErrorKind::TargetRefused);
    EXPECT_EQ(driver.engine().error().row, 0u);
    EXPECT_TRUE(ended.first().at(1).toString().contains(QStringLiteral("P[1]")))
        << ended.first().at(1).toString().toStdString();
}

TEST_F(ReplayAgainstPeer, UnreachablePointIsRefusedBeforeAnythingIsSent) {
    test::PeerProcess peer;
    ASSERT_TRUE(peer.start(QStringLiteral("/usr/bin/python3"), peerArgs(0)));
    link.connectTo(settingsFor(peer.port()));
    ASSERT_EVENTUALLY((link.state()) == (LinkState::Connected), 10000);
    ReplayDriver driver(link);
    core::PointList list = threePoints();
    list.add({"P[4]", {0, 95, 0}, {0, 0, 0}}); // joint 2 beyond its 89° stop
    EXPECT_EQ(driver.start(list, kin), core::ReplayResult::InvalidPoint);
    EXPECT_EQ(driver.engine().error().row, 3u);
    QTest::qWait(200); // give a wrongly sent target time to arrive
    EXPECT_TRUE(targetsLogged().empty());
}

TEST_F(ReplayAgainstPeer, PointNotReachedInTimeStopsTheReplay) {
    // A robot that takes targets but never reports reached: the original block without the
    // peer's instant reach would do; here the link's settle delay is longer than the timeout.
    test::PeerProcess peer;
    ASSERT_TRUE(peer.start(QStringLiteral("/usr/bin/python3"),
                           peerArgs(0, {QStringLiteral("--original")})));
    LinkSettings s = settingsFor(peer.port());
    s.settleDelayMs = 5000;
    link.connectTo(s);
    ASSERT_EVENTUALLY((link.state()) == (LinkState::Connected), 10000);
    ReplayDriver driver(link);
    driver.setPointTimeout(300);
    QSignalSpy ended(&driver, &ReplayDriver::replayEnded);
    ASSERT_EQ(driver.start(threePoints(), kin), core::ReplayResult::Ok);
    ASSERT_TRUE(ended.wait(5000));
    EXPECT_FALSE(ended.first().first().toBool());
    EXPECT_TRUE(ended.first().at(1).toString().contains(QStringLiteral("not reached")));
    EXPECT_EQ(targetsLogged().size(), 1u);
}

} // namespace
} // namespace deltalab::link
