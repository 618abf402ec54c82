/// Values the link must not trust, from an independent pymodbus robot
/// (tests/link/peers/robot_peer.py): non-finite feedback, and a target that reads back other
/// than it was sent. Either is a link error (LinkState::Error, not retried), and the move is
/// never reported reached.

#include <QSignalSpy>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include <deltalab/link/robot_link.h>

#include "link_test_support.h"
#include "peer_process.h"
#include "qt_gtest.h"

namespace deltalab::link {
namespace {

class UntrustworthyPeer : public ::testing::Test {
protected:
    bool startPeer(const QString& option) {
        return peer.start(QStringLiteral("/usr/bin/python3"),
                          {test::robotPeerScript(), QStringLiteral("--log"),
                           dir.filePath(QStringLiteral("writes.log")), QStringLiteral("--lifetime"),
                           QStringLiteral("60"), option});
    }

    QTemporaryDir dir;
    test::PeerProcess peer;
    RobotLink link;
};

TEST_F(UntrustworthyPeer, NonFiniteFeedbackIsALinkErrorBeforeConnected) {
    ASSERT_TRUE(startPeer(QStringLiteral("--nan-feedback"))) << peer.log().toStdString();
    QSignalSpy states(&link, &RobotLink::stateChanged);
    link.connectTo(test::fastLoopbackSettings(peer.port()));
    ASSERT_EVENTUALLY(link.state() == LinkState::Error, 10000);
    EXPECT_TRUE(link.stateReason().contains(QStringLiteral("non-finite value: θ1 actual = nan")))
        << link.stateReason().toStdString();
    for (const auto& s : states) {
        EXPECT_NE(s.first().value<LinkState>(), LinkState::Connected);
    }
    // Not retried: the same values would come back.
    const qsizetype count = states.count();
    QTest::qWait(300); // several reconnect periods (50–200 ms)
    EXPECT_EQ(states.count(), count);
    EXPECT_EQ(link.state(), LinkState::Error);
}

TEST_F(UntrustworthyPeer, ATargetThatReadsBackOtherThanSentIsNeverReached) {
    ASSERT_TRUE(startPeer(QStringLiteral("--swap-stored-words"))) << peer.log().toStdString();
    link.connectTo(test::fastLoopbackSettings(peer.port()));
    ASSERT_EVENTUALLY(link.state() == LinkState::Connected, 10000);
    QSignalSpy reached(&link, &RobotLink::positionReached);
    // The peer marks every target reached at once: only the read-back stands in the way.
    link.sendJointTarget({10.0, 20.0, 30.0}, {0, 0, 0}, 5);
    ASSERT_EVENTUALLY(link.state() == LinkState::Error, 10000);
    EXPECT_TRUE(link.stateReason().startsWith(
        QStringLiteral("the robot's values do not match: wrong float word order?")))
        << link.stateReason().toStdString();
    // 10.0f = 0x41200000: sent as 16672 0, read back swapped.
    EXPECT_TRUE(link.stateReason().contains(QStringLiteral("sent as 16672 0 ")))
        << link.stateReason().toStdString();
    EXPECT_TRUE(link.stateReason().contains(QStringLiteral("reads back as 0 16672 ")))
        << link.stateReason().toStdString();
    EXPECT_TRUE(reached.isEmpty());
}

} // namespace
} // namespace deltalab::link
