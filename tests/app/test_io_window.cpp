/// IoWindow through its real buttons on the offscreen platform, against the embedded virtual
/// robot (the lamps must show what the robot reports back, checked against the robot's own
/// coils) and against an independent pymodbus robot with only the original register block
/// (reduced mode: the extension's I/O is unavailable; a refused write is shown).

#include <memory>
#include <vector>

#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>

#include <deltalab/app/io_lamp.h>
#include <deltalab/app/io_window.h>
#include <deltalab/app/robot_session.h>
#include <deltalab/core/register_map.h>

#include "app_test_support.h"
#include "peer_process.h"
#include "qt_gtest.h"

namespace deltalab::app {
namespace {

namespace regs = core::regs;
constexpr int kTimeoutMs = 10000;

/// One coil as the embedded robot holds it (read in the robot's thread).
bool robotCoil(RobotSession& session, int address) {
    std::vector<bool> out;
    sim::VirtualRobotServer* server = session.embeddedServer();
    if (!server) {
        return false;
    }
    QMetaObject::invokeMethod(
        server,
        [&] { server->registers().readCoils(static_cast<std::uint16_t>(address), 1, &out); },
        Qt::BlockingQueuedConnection);
    return !out.empty() && out[0];
}

class IoWindowTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(test::connectFastEmbedded(session, timeFactor()));
        window = std::make_unique<IoWindow>(session);
        window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
        ASSERT_EVENTUALLY(window->digitalOutputButton(1)->isEnabled(), kTimeoutMs);
    }
    virtual double timeFactor() const { return 20.0; }

    RobotSession session;
    std::unique_ptr<IoWindow> window;
};

TEST_F(IoWindowTest, ClickingDo3SetsCoil18AndTheLampShowsTheRobotsReport) {
    IoLamp* lamp = window->digitalOutputLamp(3);
    EXPECT_EQ(lamp->state(), IoLamp::State::Off);
    QSignalSpy written(&session.link(), &link::RobotLink::coilWritten);

    QTest::mouseClick(window->digitalOutputButton(3), Qt::LeftButton);
    // The lamp waits for the robot: nothing has been reported yet.
    EXPECT_FALSE(lamp->isOn());

    ASSERT_EVENTUALLY(written.count() >= 1, kTimeoutMs);
    EXPECT_EQ(written[0][0].toInt(), regs::kCoilDigitalOutputs + 2);
    EXPECT_TRUE(written[0][1].toBool());
    EXPECT_TRUE(written[0][2].toBool());
    EXPECT_TRUE(robotCoil(session, 18));
    ASSERT_EVENTUALLY(session.link().lastFeedback().digitalOutputs[2], kTimeoutMs);
    ASSERT_EVENTUALLY(lamp->isOn(), kTimeoutMs);
    for (int n = 1; n <= regs::kDigitalOutputCount; ++n) {
        EXPECT_EQ(window->digitalOutputLamp(n)->isOn(), n == 3) << "DO[" << n << "]";
    }
    EXPECT_FALSE(robotCoil(session, 17));
    EXPECT_FALSE(robotCoil(session, 19));

    // The second click turns it off again: a toggle of the reported state.
    QTest::mouseClick(window->digitalOutputButton(3), Qt::LeftButton);
    ASSERT_EVENTUALLY(!lamp->isOn(), kTimeoutMs);
    EXPECT_FALSE(robotCoil(session, 18));
    EXPECT_FALSE(session.link().lastFeedback().digitalOutputs[2]);
}

TEST_F(IoWindowTest, RobotOutputButtonsWriteTheirCoils) {
    // RO[n] for n ≥ 2 lives at coil 3 + n − 2.
    QTest::mouseClick(window->robotOutputButton(5), Qt::LeftButton);
    ASSERT_EVENTUALLY(window->robotOutputLamp(5)->isOn(), kTimeoutMs);
    EXPECT_TRUE(robotCoil(session, regs::kCoilRobotOutputs + 3));
    EXPECT_TRUE(session.link().lastFeedback().robotOutputs[4]);
    EXPECT_FALSE(window->effectorLamp()->isOn());
}

TEST_F(IoWindowTest, TogglingRo1TurnsTheEffectorLampAndStatusOn) {
    EXPECT_FALSE(window->effectorLamp()->isOn());
    QTest::mouseClick(window->robotOutputButton(1), Qt::LeftButton);
    ASSERT_EVENTUALLY(window->effectorLamp()->isOn(), kTimeoutMs);
    EXPECT_TRUE(window->robotOutputLamp(1)->isOn());
    EXPECT_TRUE(robotCoil(session, regs::kCoilEffector));
    ASSERT_EVENTUALLY(session.link().lastFeedback().status & regs::kStatusEffectorOn, kTimeoutMs);
    EXPECT_TRUE(window->statusText().contains(QStringLiteral("RO[1] written ON")))
        << window->statusText().toStdString();

    QTest::mouseClick(window->robotOutputButton(1), Qt::LeftButton);
    ASSERT_EVENTUALLY(!window->effectorLamp()->isOn(), kTimeoutMs);
    // The lamp is coil 0 and the status bit is input 18: two reads of one poll, and the write
    // can land between them, so the status may say OFF a poll after the lamp.
    ASSERT_EVENTUALLY(!(session.link().lastFeedback().status & regs::kStatusEffectorOn),
                      kTimeoutMs);
}

/// Real time ×2 so that a move lasts long enough to be seen polling.
class IoWindowMotionTest : public IoWindowTest {
protected:
    double timeFactor() const override { return 2.0; }
};

TEST_F(IoWindowMotionTest, ReachedLampFollowsMotion) {
    ASSERT_EVENTUALLY(window->reachedLamp()->isOn(), kTimeoutMs);
    IoLamp* moving = window->findChild<IoLamp*>(QStringLiteral("movingLamp"));
    ASSERT_NE(moving, nullptr);
    bool sawMoving = false;
    // 20° at 20 °/s: about a simulated second.
    session.sendJointTarget({20, 20, 20}, {20, 20, 20});
    ASSERT_EVENTUALLY(!window->reachedLamp()->isOn(), kTimeoutMs);
    ASSERT_EVENTUALLY((sawMoving = sawMoving || moving->isOn(), window->reachedLamp()->isOn()),
                      kTimeoutMs);
    EXPECT_TRUE(sawMoving);
    EXPECT_FALSE(moving->isOn());
    const link::RobotFeedback& f = session.link().lastFeedback();
    EXPECT_NEAR(f.anglesDeg[0], 20.0, 0.5);
    EXPECT_TRUE(f.reached);
}

TEST(IoWindowNoRobot, LampsAreUnknownAndButtonsDisabledWhileDisconnected) {
    RobotSession session;
    IoWindow window(session);
    EXPECT_EQ(window.effectorLamp()->state(), IoLamp::State::Unknown);
    EXPECT_EQ(window.digitalInputLamp(1)->state(), IoLamp::State::Unknown);
    EXPECT_FALSE(window.robotOutputButton(1)->isEnabled());
    EXPECT_FALSE(window.digitalOutputButton(16)->isEnabled());
    EXPECT_EQ(window.objectName(), QStringLiteral("IoWindow"));
    EXPECT_EQ(window.windowTitle(), QStringLiteral("I/O"));
}

TEST(IoWindowOriginalBlock, ExtensionIoIsUnavailableAndARefusedWriteIsShown) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    test::PeerProcess peer;
    ASSERT_TRUE(
        peer.start(QStringLiteral("/usr/bin/python3"),
                   {test::robotPeerScript(), QStringLiteral("--original"), QStringLiteral("--log"),
                    dir.filePath(QStringLiteral("writes.log")), QStringLiteral("--lifetime"),
                    QStringLiteral("60"), QStringLiteral("--port"), QStringLiteral("0")}))
        << peer.log().toStdString();
    RobotSession session;
    IoWindow window(session);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    link::LinkSettings s;
    s.port = peer.port();
    s.pollIntervalMs = 20;
    session.connectExternal(s);
    ASSERT_EVENTUALLY(window.robotOutputButton(1)->isEnabled(), kTimeoutMs);
    EXPECT_EQ(session.link().mapSupport(), link::MapSupport::Original);

    EXPECT_EQ(window.effectorLamp()->state(), IoLamp::State::Off);
    EXPECT_EQ(window.sensorLamp()->state(), IoLamp::State::Off);
    EXPECT_EQ(window.robotOutputLamp(1)->state(), IoLamp::State::Off);
    for (int n = 2; n <= regs::kRobotOutputCount; ++n) {
        EXPECT_EQ(window.robotOutputLamp(n)->state(), IoLamp::State::Unavailable) << n;
        EXPECT_FALSE(window.robotOutputButton(n)->isEnabled()) << n;
    }
    for (int n = 1; n <= regs::kDigitalOutputCount; ++n) {
        EXPECT_EQ(window.digitalOutputLamp(n)->state(), IoLamp::State::Unavailable) << n;
        EXPECT_FALSE(window.digitalOutputButton(n)->isEnabled()) << n;
        EXPECT_EQ(window.digitalInputLamp(n)->state(), IoLamp::State::Unavailable) << n;
    }
    EXPECT_TRUE(window.statusText().contains(QStringLiteral("original register block")));

    // The effector (coil 0) is in the original block: it works.
    QTest::mouseClick(window.robotOutputButton(1), Qt::LeftButton);
    ASSERT_EVENTUALLY(window.effectorLamp()->isOn(), kTimeoutMs);
    EXPECT_TRUE(window.robotOutputLamp(1)->isOn());

    // A write the server refuses (DO[3] does not exist there: exception 02) is shown.
    session.link().writeCoil(regs::kCoilDigitalOutputs + 2, true);
    ASSERT_EVENTUALLY(window.digitalOutputLamp(3)->writeFailed(), kTimeoutMs);
    EXPECT_TRUE(window.statusText().startsWith(QStringLiteral("Writing DO[3] ON failed")))
        << window.statusText().toStdString();
    EXPECT_EQ(window.digitalOutputLamp(3)->state(), IoLamp::State::Unavailable);
}

} // namespace
} // namespace deltalab::app
