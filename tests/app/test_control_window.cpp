/// ControlWindow driven through its real spin boxes, sliders, keys and buttons.

#include <QApplication>
#include <QDoubleSpinBox>
#include <QFile>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <gtest/gtest.h>

#include <deltalab/app/app_settings.h>
#include <deltalab/app/control_window.h>
#include <deltalab/app/point_table_model.h>
#include <deltalab/app/robot_session.h>

#include "app_test_support.h"
#include "peer_process.h"
#include "qt_gtest.h"

namespace deltalab::app {
namespace {

using Mode = ControlWindow::Mode;

/// Types a value into a spin box as a user would, then presses Enter.
void typeInto(QDoubleSpinBox* spin, double value) {
    spin->selectAll();
    QTest::keyClicks(spin, QString::number(value, 'f', 3));
    QTest::keyClick(spin, Qt::Key_Return);
}

/// A key event as the window system delivers it: with its timestamp and its auto-repeat mark.
void sendKey(QWidget* to, QEvent::Type type, int key, bool autoRepeat, quint64 timestampMs) {
    QKeyEvent event(type, key, Qt::NoModifier, QKeySequence(key).toString().toLower(), autoRepeat);
    event.setTimestamp(timestampMs);
    QApplication::sendEvent(to, &event);
}

class ControlWindowTest : public ::testing::Test {
protected:
    RobotSession session;
    ControlWindow window{session};
    QLabel* status() const { return window.findChild<QLabel*>(QStringLiteral("statusLine")); }
};

TEST_F(ControlWindowTest, JointAnglesShowTheCorePositionInWorldFields) {
    window.show();
    typeInto(window.spinBox(Mode::Joint, 0), 10);
    typeInto(window.spinBox(Mode::Joint, 1), 20);
    typeInto(window.spinBox(Mode::Joint, 2), 30);
    // FK of (10, 20, 30) from an independent Newton solution: (10.127, −16.346, −148.275).
    EXPECT_NEAR(window.spinBox(Mode::World, 0)->value(), 10.127, 1e-3);
    EXPECT_NEAR(window.spinBox(Mode::World, 1)->value(), -16.346, 1e-3);
    EXPECT_NEAR(window.spinBox(Mode::World, 2)->value(), -148.275, 1e-3);
    EXPECT_EQ(session.lastTarget(), core::JointAngles(10, 20, 30));
    const QLabel* result = window.findChild<QLabel*>(QStringLiteral("jointResult"));
    EXPECT_TRUE(result->text().contains(QStringLiteral("10.127"))) << result->text().toStdString();
}

TEST_F(ControlWindowTest, SliderMovesTheSpinBoxAndSendsTheTarget) {
    window.show();
    window.slider(Mode::Joint, 1)->setValue(4250); // 42.50°
    EXPECT_DOUBLE_EQ(window.spinBox(Mode::Joint, 1)->value(), 42.5);
    EXPECT_EQ(session.lastTarget()[1], 42.5);
}

TEST_F(ControlWindowTest, WorldPositionSolvesTheAngles) {
    window.setMode(Mode::World);
    window.show();
    typeInto(window.spinBox(Mode::World, 0), 0);
    typeInto(window.spinBox(Mode::World, 1), -50);
    typeInto(window.spinBox(Mode::World, 2), -200);
    // deltactl ik 0 -50 -200 → 15.052 49.313 49.313
    EXPECT_NEAR(window.spinBox(Mode::Joint, 0)->value(), 15.052, 1e-3);
    EXPECT_NEAR(window.spinBox(Mode::Joint, 1)->value(), 49.313, 1e-3);
    EXPECT_NEAR(session.lastTarget()[2], 49.313, 1e-3);
}

TEST_F(ControlWindowTest, UnreachableWorldPoseIsNotSentAndTheFieldTurnsRed) {
    ASSERT_TRUE(test::connectFastEmbedded(session));
    window.setMode(Mode::World);
    window.show();
    typeInto(window.spinBox(Mode::World, 2), -250); // (0, 0, −250): 52.502° on every joint
    ASSERT_TRUE(QTest::qWaitFor(
        [&] { return std::fabs(test::embeddedTarget(session).targetDeg[0] - 52.502) < 1e-3; },
        5000));
    const test::EmbeddedTarget before = test::embeddedTarget(session);

    typeInto(window.spinBox(Mode::World, 2), -400); // below the reach of the arms
    EXPECT_TRUE(window.spinBox(Mode::World, 2)->styleSheet().contains(QStringLiteral("ffc8c8")));
    EXPECT_TRUE(status()->text().contains(QStringLiteral("unreachable")))
        << status()->text().toStdString();
    EXPECT_NEAR(session.lastTarget()[0], 52.502, 1e-3); // the last good target stays
    QTest::qWait(200);                                  // time for a wrongly sent target to arrive
    const test::EmbeddedTarget after = test::embeddedTarget(session);
    EXPECT_EQ(after.acceptedMoves, before.acceptedMoves);
    EXPECT_EQ(after.targetDeg, before.targetDeg);
}

TEST_F(ControlWindowTest, AngleOutsideTheLimitsIsNotSentAndNamesTheJoint) {
    window.show();
    typeInto(window.spinBox(Mode::Joint, 1), 95);
    EXPECT_TRUE(window.spinBox(Mode::Joint, 1)->styleSheet().contains(QStringLiteral("ffc8c8")));
    EXPECT_FALSE(window.spinBox(Mode::Joint, 0)->styleSheet().contains(QStringLiteral("ffc8c8")));
    EXPECT_TRUE(status()->text().contains(QStringLiteral("joint 2")));
    EXPECT_EQ(session.lastTarget(), core::JointAngles(0, 0, 0));
}

TEST_F(ControlWindowTest, SaveAppendsTheTargetAsTheNextPoint) {
    window.show();
    typeInto(window.spinBox(Mode::Joint, 0), 12.5);
    auto* save = window.findChild<QPushButton*>(QStringLiteral("saveButton"));
    QTest::mouseClick(save, Qt::LeftButton);
    typeInto(window.spinBox(Mode::Joint, 1), 7);
    QTest::mouseClick(save, Qt::LeftButton);
    const core::PointList& points = session.points().points();
    ASSERT_EQ(points.size(), 2u);
    EXPECT_EQ(points[0].label, "P[1]");
    EXPECT_EQ(points[1].label, "P[2]");
    EXPECT_EQ(points[0].anglesDeg, core::JointAngles(12.5, 0, 0));
    EXPECT_EQ(points[1].anglesDeg, core::JointAngles(12.5, 7, 0));
}

TEST_F(ControlWindowTest, HeldKeyJogsAndReleaseStops) {
    window.show();
    window.activateWindow();
    window.setFocus();
    QTest::keyPress(&window, Qt::Key_Q);
    EXPECT_TRUE(window.jogging());
    EXPECT_DOUBLE_EQ(window.spinBox(Mode::Joint, 0)->value(), 1.0); // one step at once
    QTest::qWait(180);                                              // the timer repeats
    const double held = window.spinBox(Mode::Joint, 0)->value();
    EXPECT_GT(held, 1.0);
    QTest::keyRelease(&window, Qt::Key_Q);
    EXPECT_FALSE(window.jogging());
    QTest::qWait(150);
    EXPECT_DOUBLE_EQ(window.spinBox(Mode::Joint, 0)->value(), held);
    // A key that jogs down axis 3.
    QTest::keyPress(window.spinBox(Mode::Joint, 2), Qt::Key_D);
    QTest::keyRelease(window.spinBox(Mode::Joint, 2), Qt::Key_D);
    EXPECT_DOUBLE_EQ(window.spinBox(Mode::Joint, 2)->value(), -1.0);
}

TEST_F(ControlWindowTest, AHeldKeyStepsOnTheWindowsTimerWhateverTheAutoRepeatSends) {
    // What X11 sends for a held key once its auto-repeat starts, mixed: release + press pairs
    // marked as repeats, pairs with one timestamp that Qt could not mark (it read the release
    // before the press had arrived), and plain presses (XKB's detectable auto-repeat). None of
    // them is a new press: the robot gets one step at the press and one per tick of the jog
    // timer, counted at the wire by the robot itself.
    ASSERT_TRUE(test::connectFastEmbedded(session));
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    window.setFocus();
    auto* jogStep = window.findChild<QDoubleSpinBox*>(QStringLiteral("jogStep"));
    ASSERT_NE(jogStep, nullptr);
    ASSERT_EQ(jogStep->value(), settings::kDefaultJogStepDeg); // the default jog step
    auto* timer = window.findChild<QTimer*>(QStringLiteral("jogTimer"));
    ASSERT_NE(timer, nullptr);
    ASSERT_EQ(window.spinBox(Mode::Joint, 0)->value(), 0.0);
    const test::EmbeddedTarget before = test::embeddedTarget(session);
    ASSERT_EQ(before.targetDeg[0], 0.0);

    QSignalSpy ticks(timer, &QTimer::timeout);
    quint64 t = 100000;
    sendKey(&window, QEvent::KeyPress, Qt::Key_Q, false, t);
    ASSERT_TRUE(window.jogging());
    constexpr int kRepeats = 30;
    for (int i = 0; i < kRepeats; ++i) {
        // Between two ticks of the timer, the desktop's auto-repeat (every 33 ms here).
        ASSERT_TRUE(QTest::qWaitFor([&] { return ticks.size() > i; }, 10000));
        t += 33;
        switch (i % 3) {
        case 0:
            sendKey(&window, QEvent::KeyRelease, Qt::Key_Q, true, t);
            sendKey(&window, QEvent::KeyPress, Qt::Key_Q, true, t);
            break;
        case 1:
            sendKey(&window, QEvent::KeyRelease, Qt::Key_Q, false, t);
            EXPECT_FALSE(window.jogging()); // a real release stops at once…
            sendKey(window.spinBox(Mode::Joint, 1), QEvent::KeyPress, Qt::Key_Q, false, t);
            EXPECT_TRUE(window.jogging()); // …and a press at its very time was its repeat
            break;
        default:
            sendKey(window.spinBox(Mode::Joint, 2), QEvent::KeyPress, Qt::Key_Q, false, t);
            break;
        }
    }
    sendKey(&window, QEvent::KeyRelease, Qt::Key_Q, false, t + 20);
    EXPECT_FALSE(window.jogging());
    const int ticksHeld = static_cast<int>(ticks.size());
    ASSERT_GE(ticksHeld, kRepeats);

    // Held for ticksHeld periods at one step per period, plus the step of the press.
    const int holdMs = ticksHeld * ControlWindow::kJogPeriodMs;
    const int steps = 1 + holdMs / ControlWindow::kJogPeriodMs;
    const double expectedDeg = steps * settings::kDefaultJogStepDeg;
    EXPECT_EQ(window.spinBox(Mode::Joint, 0)->value(), expectedDeg);
    ASSERT_EVENTUALLY(test::embeddedTarget(session).targetDeg[0] == expectedDeg, 10000)
        << "the robot holds " << test::embeddedTarget(session).targetDeg[0] << "°, " << steps
        << " steps of " << settings::kDefaultJogStepDeg << "° expected";
    const test::EmbeddedTarget after = test::embeddedTarget(session);
    // One move per step at most: on a loaded machine the link sends only the newest jog target
    // of those waiting, so fewer may reach the wire, never more (an extra press would show).
    EXPECT_GE(after.acceptedMoves - before.acceptedMoves, 1u);
    EXPECT_LE(after.acceptedMoves - before.acceptedMoves, static_cast<std::uint64_t>(steps));
    EXPECT_EQ(after.targetDeg[1], 0.0);
    EXPECT_EQ(after.targetDeg[2], 0.0);
    // Nothing follows the release.
    QTest::qWait(3 * ControlWindow::kJogPeriodMs);
    EXPECT_EQ(ticks.size(), ticksHeld);
    EXPECT_EQ(test::embeddedTarget(session).acceptedMoves, after.acceptedMoves);
}

TEST_F(ControlWindowTest, ATapAfterAReleaseIsANewPress) {
    // Two taps of a key are two steps: only a press at the release's very timestamp is an
    // auto-repeat, and no other stop (focus, hide) ever resumes.
    window.show();
    window.setFocus();
    sendKey(&window, QEvent::KeyPress, Qt::Key_W, false, 5000);
    sendKey(&window, QEvent::KeyRelease, Qt::Key_W, false, 5010);
    sendKey(&window, QEvent::KeyPress, Qt::Key_W, false, 5011);
    sendKey(&window, QEvent::KeyRelease, Qt::Key_W, false, 5020);
    EXPECT_DOUBLE_EQ(window.spinBox(Mode::Joint, 1)->value(), 2.0);
    EXPECT_FALSE(window.jogging());
    // QTest's synthetic events carry no timestamp (0): they are never taken for repeats.
    QTest::keyClick(&window, Qt::Key_W);
    QTest::keyClick(&window, Qt::Key_W);
    EXPECT_DOUBLE_EQ(window.spinBox(Mode::Joint, 1)->value(), 4.0);
}

TEST_F(ControlWindowTest, JogStopsWhenTheWindowLosesFocus) {
    QWidget other;
    window.show();
    other.show();
    window.setFocus();
    QTest::keyPress(&window, Qt::Key_W);
    ASSERT_TRUE(window.jogging());
    window.hide(); // hidden (or focus elsewhere): no key release will ever arrive
    EXPECT_FALSE(window.jogging());
}

TEST_F(ControlWindowTest, JogStopsAtTheEdgeOfTheWorkspace) {
    window.show();
    typeInto(window.spinBox(Mode::Joint, 0), 88.5);
    window.setFocus();
    QTest::keyPress(&window, Qt::Key_Q); // 89.5° would break the 89° stop
    EXPECT_FALSE(window.jogging());
    EXPECT_DOUBLE_EQ(window.spinBox(Mode::Joint, 0)->value(), 88.5);
    EXPECT_EQ(session.lastTarget()[0], 88.5);
    QTest::keyRelease(&window, Qt::Key_Q);
}

TEST(ControlWindowOriginalBlock, AJogStartsFromThePoseTheRobotHolds) {
    // An independent pymodbus robot with only the original block, holding 40/40/40: it has no
    // actual angles, so the pose to jog from is the target it holds (read on connect).
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString log = dir.filePath(QStringLiteral("writes.log"));
    test::PeerProcess peer;
    ASSERT_TRUE(
        peer.start(QStringLiteral("/usr/bin/python3"),
                   {test::robotPeerScript(), QStringLiteral("--original"), QStringLiteral("--hold"),
                    QStringLiteral("40,40,40"), QStringLiteral("--log"), log,
                    QStringLiteral("--lifetime"), QStringLiteral("60")}))
        << peer.log().toStdString();
    RobotSession session;
    ControlWindow window(session);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    link::LinkSettings s;
    s.port = peer.port();
    s.pollIntervalMs = 20;
    session.connectExternal(s);
    ASSERT_EVENTUALLY(window.spinBox(Mode::Joint, 0)->value() == 40.0, 10000);
    EXPECT_EQ(window.spinBox(Mode::Joint, 1)->value(), 40.0);
    EXPECT_EQ(window.spinBox(Mode::Joint, 2)->value(), 40.0);
    EXPECT_EQ(session.lastTarget(), core::JointAngles(40, 40, 40));

    window.activateWindow();
    window.setFocus();
    QTest::keyPress(&window, Qt::Key_Q); // +1° on joint 1, one step
    QTest::keyRelease(&window, Qt::Key_Q);
    EXPECT_EQ(session.lastTarget(), core::JointAngles(41, 40, 40));
    const auto targetWrites = [&log] {
        QStringList writes;
        QFile f(log);
        if (f.open(QIODevice::ReadOnly)) {
            for (const QString& line : QString::fromLatin1(f.readAll()).split('\n')) {
                if (line.startsWith(QStringLiteral("hr 0 "))) {
                    writes << line;
                }
            }
        }
        return writes;
    };
    ASSERT_EVENTUALLY(!targetWrites().isEmpty(), 10000);
    const QStringList writes = targetWrites();
    const QStringList w = writes.first().split(' ');
    ASSERT_EQ(w.size(), 8); // holding 0–5 only
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(core::regs::decodeFloat(w[2 + 2 * i].toUShort(), w[3 + 2 * i].toUShort()),
                  i == 0 ? 41.0f : 40.0f)
            << "joint " << i + 1;
    }
}

} // namespace
} // namespace deltalab::app
