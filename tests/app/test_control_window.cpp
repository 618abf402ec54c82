/// ControlWindow driven through its real spin boxes, sliders, keys and buttons.

#include <QAbstractButton>
#include <QApplication>
#include <QDoubleSpinBox>
#include <QFile>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QTabBar>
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

/// A window on a connected fast embedded robot: targets are refused while the link is down.
class ControlWindowTest : public ::testing::Test {
protected:
    void SetUp() override { ASSERT_TRUE(test::connectFastEmbedded(session)); }

    QLabel* status() const { return window.findChild<QLabel*>(QStringLiteral("statusLine")); }
    QLabel* label(const char* name) const {
        return window.findChild<QLabel*>(QString::fromLatin1(name));
    }
    QAbstractButton* button(const char* name) const {
        return window.findChild<QAbstractButton*>(QString::fromLatin1(name));
    }
    /// Waits until the link has reported `n` more feedbacks: whatever was issued before has
    /// reached the robot by then (commands go before the next poll stage).
    void waitForPolls(int n) {
        QSignalSpy spy(&session.link(), &link::RobotLink::feedbackReceived);
        ASSERT_TRUE(QTest::qWaitFor([&] { return spy.size() >= n; }, 10000));
    }

    RobotSession session;
    ControlWindow window{session};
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
    ASSERT_EVENTUALLY(test::embeddedTarget(session).targetDeg[0] == 0.0, 5000);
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

TEST_F(ControlWindowTest, TheStatusSaysTargetSentOnlyOnceTheRobotAcknowledgedIt) {
    window.show();
    typeInto(window.spinBox(Mode::Joint, 0), 20);
    // The answer comes through the event loop: until then the target is on its way.
    EXPECT_TRUE(status()->text().contains(QStringLiteral("waiting for the robot")))
        << status()->text().toStdString();
    ASSERT_EVENTUALLY(status()->text().contains(QStringLiteral("Target sent")), 10000)
        << status()->text().toStdString();
    EXPECT_EQ(test::embeddedTarget(session).targetDeg[0], 20.0);
    // The Target line is what the robot holds, read back from holding 0–5.
    ASSERT_EVENTUALLY(label("ackTarget")->text().contains(QStringLiteral("α1 20.000")), 10000)
        << label("ackTarget")->text().toStdString();
}

TEST_F(ControlWindowTest, ATargetTheRobotRefusesIsNotShownAsSentOrAsItsTarget) {
    // The robot's own limit for joint 1 narrowed to 30° (holding 152), ours stays 89°: the
    // pendant sends 50°, the robot answers exception 03 and keeps what it held.
    QSignalSpy done(&session, &RobotSession::embeddedRequestFinished);
    ASSERT_NE(session.setEmbeddedValues({{core::regs::kParLimits + 2, 30.0}}), 0u);
    ASSERT_EVENTUALLY(done.size() == 1, 5000);
    ASSERT_EQ(done.first().at(1).toString(), QString());
    window.show();
    typeInto(window.spinBox(Mode::Joint, 0), 10);
    ASSERT_EVENTUALLY(label("ackTarget")->text().contains(QStringLiteral("α1 10.000")), 10000);

    typeInto(window.spinBox(Mode::Joint, 0), 50);
    ASSERT_EVENTUALLY(status()->text().contains(QStringLiteral("refused")), 10000)
        << status()->text().toStdString();
    EXPECT_FALSE(status()->text().contains(QStringLiteral("Target sent")));
    EXPECT_EQ(test::embeddedTarget(session).targetDeg[0], 10.0);
    waitForPolls(2); // the read-back after the refusal has come in
    EXPECT_TRUE(label("ackTarget")->text().contains(QStringLiteral("α1 10.000")))
        << label("ackTarget")->text().toStdString();
    // The refused pose is not the session's target either: Save as P[n] stores 10°.
    EXPECT_DOUBLE_EQ(session.lastTarget()[0], 10.0);
}

TEST(ControlWindowOffline, ATargetTypedWhileTheLinkIsDownIsRefusedWithTheReason) {
    RobotSession session; // never connected
    ControlWindow window(session);
    window.show();
    typeInto(window.spinBox(Mode::Joint, 0), 10);
    const auto* status = window.findChild<QLabel*>(QStringLiteral("statusLine"));
    EXPECT_TRUE(status->text().contains(QStringLiteral("Not sent: not connected to a robot")))
        << status->text().toStdString();
    EXPECT_TRUE(window.spinBox(Mode::Joint, 0)->styleSheet().contains(QStringLiteral("ffc8c8")));
    EXPECT_EQ(session.lastTarget(), core::JointAngles(0, 0, 0)); // not taken for the target
    EXPECT_EQ(window.findChild<QLabel*>(QStringLiteral("ackTarget"))->text(), QStringLiteral("—"));
    // A World pose too, on Move.
    window.setMode(Mode::World);
    typeInto(window.spinBox(Mode::World, 2), -250);
    EXPECT_TRUE(status->text().contains(QStringLiteral("not connected")))
        << status->text().toStdString();
    EXPECT_EQ(session.lastTarget(), core::JointAngles(0, 0, 0));
}

TEST_F(ControlWindowTest, WorldFieldsStageThePoseAndMoveSendsItOnce) {
    window.setMode(Mode::World);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    waitForPolls(1);
    const test::EmbeddedTarget before = test::embeddedTarget(session);
    // x, then y, then z, going from field to field with Tab: each only stages.
    const double pose[] = {0, -50, -200};
    for (int i = 0; i < 3; ++i) {
        QDoubleSpinBox* spin = window.spinBox(Mode::World, i);
        spin->setFocus();
        spin->selectAll();
        QTest::keyClicks(spin, QString::number(pose[i], 'f', 3));
        QTest::keyClick(spin, Qt::Key_Tab);
        ASSERT_EQ(spin->value(), pose[i]);
        waitForPolls(2); // a target sent by the field would be at the robot now
        EXPECT_EQ(test::embeddedTarget(session).acceptedMoves, before.acceptedMoves)
            << "field " << i << " moved the robot";
    }
    // The IK is shown before anything goes (deltactl ik 0 -50 -200 → 15.052 49.313 49.313)…
    EXPECT_TRUE(label("worldResult")->text().contains(QStringLiteral("15.052")))
        << label("worldResult")->text().toStdString();
    EXPECT_TRUE(status()->text().contains(QStringLiteral("Move")))
        << status()->text().toStdString();
    EXPECT_EQ(session.lastTarget(), core::JointAngles(0, 0, 0));
    // …and Move sends it, once.
    QTest::mouseClick(button("moveButton"), Qt::LeftButton);
    ASSERT_EVENTUALLY(std::fabs(test::embeddedTarget(session).targetDeg[0] - 15.052) < 1e-3, 10000);
    EXPECT_EQ(test::embeddedTarget(session).acceptedMoves, before.acceptedMoves + 1);
    EXPECT_NEAR(window.spinBox(Mode::Joint, 1)->value(), 49.313, 1e-3);
    ASSERT_EVENTUALLY(status()->text().contains(QStringLiteral("Target sent")), 10000);

    // An unreachable staged pose: red at once, and Move refuses it with the reason.
    QDoubleSpinBox* z = window.spinBox(Mode::World, 2);
    z->setFocus();
    z->selectAll();
    QTest::keyClicks(z, QStringLiteral("-400"));
    QTest::keyClick(z, Qt::Key_Tab);
    EXPECT_TRUE(z->styleSheet().contains(QStringLiteral("ffc8c8")));
    QTest::mouseClick(button("moveButton"), Qt::LeftButton);
    EXPECT_TRUE(status()->text().contains(QStringLiteral("unreachable")))
        << status()->text().toStdString();
    waitForPolls(2);
    EXPECT_EQ(test::embeddedTarget(session).acceptedMoves, before.acceptedMoves + 1);
}

/// One ± button per axis in each mode, held: a jog on the window's timer, steps of the jog
/// step × the override.
class ControlWindowJogButtonTest : public ControlWindowTest,
                                   public ::testing::WithParamInterface<Mode> {};

TEST_P(ControlWindowJogButtonTest, AHeldButtonJogsItsAxisAndTheReleaseStops) {
    const Mode mode = GetParam();
    window.setMode(mode);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    auto* override = window.findChild<QSpinBox*>(QStringLiteral("jogOverride"));
    ASSERT_NE(override, nullptr);
    override->setValue(50);
    const double step = window.findChild<QDoubleSpinBox*>(QStringLiteral("jogStep"))->value() * 0.5;
    QAbstractButton* plus = button(mode == Mode::Joint ? "jointPlus2" : "worldPlusY");
    ASSERT_NE(plus, nullptr);
    QDoubleSpinBox* spin = window.spinBox(mode, 1);
    const double start = spin->value();
    auto* timer = window.findChild<QTimer*>(QStringLiteral("jogTimer"));
    QSignalSpy ticks(timer, &QTimer::timeout);

    QTest::mousePress(plus, Qt::LeftButton);
    EXPECT_TRUE(window.jogging());
    EXPECT_NEAR(spin->value(), start + step, 1e-9); // one step at once
    ASSERT_EVENTUALLY(ticks.size() >= 3, 10000);
    QTest::mouseRelease(plus, Qt::LeftButton);
    EXPECT_FALSE(window.jogging());
    const int held = static_cast<int>(ticks.size());
    EXPECT_NEAR(spin->value(), start + (1 + held) * step, 1e-6);

    // The robot holds the last step's pose.
    core::JointAngles expected(window.spinBox(Mode::Joint, 0)->value(),
                               window.spinBox(Mode::Joint, 1)->value(),
                               window.spinBox(Mode::Joint, 2)->value());
    if (mode == Mode::World) {
        const core::IkResult ik = session.kinematics().inverse(core::Position(
            window.spinBox(Mode::World, 0)->value(), window.spinBox(Mode::World, 1)->value(),
            window.spinBox(Mode::World, 2)->value()));
        ASSERT_TRUE(ik.ok());
        expected = ik.angles;
    }
    ASSERT_EVENTUALLY(std::fabs(test::embeddedTarget(session).targetDeg[1] - expected[1]) < 1e-3,
                      10000)
        << test::embeddedTarget(session).targetDeg[1] << " vs " << expected[1];
    // Nothing after the release.
    const std::uint64_t moves = test::embeddedTarget(session).acceptedMoves;
    waitForPolls(3);
    EXPECT_EQ(ticks.size(), held);
    EXPECT_EQ(test::embeddedTarget(session).acceptedMoves, moves);

    // The minus button jogs the other way: one tap, one step.
    QAbstractButton* minus = button(mode == Mode::Joint ? "jointMinus2" : "worldMinusY");
    const double beforeTap = spin->value();
    QTest::mouseClick(minus, Qt::LeftButton);
    EXPECT_FALSE(window.jogging());
    EXPECT_NEAR(spin->value(), beforeTap - step, 1e-6);
}

std::string modeName(const ::testing::TestParamInfo<Mode>& param) {
    return param.param == Mode::Joint ? "Joint" : "World";
}

INSTANTIATE_TEST_SUITE_P(BothModes, ControlWindowJogButtonTest,
                         ::testing::Values(Mode::Joint, Mode::World), modeName);

TEST_F(ControlWindowTest, SaveStoresTheLastTargetSentAndSaysSoWhenAFieldIsRed) {
    window.show();
    typeInto(window.spinBox(Mode::Joint, 0), 12.5);
    typeInto(window.spinBox(Mode::Joint, 1), 95); // outside the limits: red, not sent
    QTest::mouseClick(button("saveButton"), Qt::LeftButton);
    ASSERT_EQ(session.points().points().size(), 1u);
    EXPECT_EQ(session.points().points()[0].anglesDeg, core::JointAngles(12.5, 0, 0));
    EXPECT_TRUE(status()->text().contains(QStringLiteral("last target sent")))
        << status()->text().toStdString();
    EXPECT_TRUE(status()->text().contains(QStringLiteral("joint 2")))
        << status()->text().toStdString();
}

TEST_F(ControlWindowTest, WorldModeSaveStoresTheWorldTabsSpeeds) {
    const char* joint[] = {"speedV1", "speedV2", "speedV3"};
    const char* world[] = {"speedVel1", "speedVel2", "speedVel3"};
    for (int i = 0; i < 3; ++i) {
        window.findChild<QDoubleSpinBox*>(QString::fromLatin1(joint[i]))->setValue(1 + i);
        window.findChild<QDoubleSpinBox*>(QString::fromLatin1(world[i]))->setValue(11 + i);
    }
    window.setMode(Mode::World);
    window.show();
    typeInto(window.spinBox(Mode::World, 2), -250);
    QTest::mouseClick(button("saveButton"), Qt::LeftButton);
    ASSERT_EQ(session.points().points().size(), 1u);
    EXPECT_EQ(session.points().points()[0].speedsDegPerS, Eigen::Vector3d(11, 12, 13));
    EXPECT_NEAR(session.points().points()[0].anglesDeg[0], 52.502, 1e-3);
}

TEST_F(ControlWindowTest, EveryControlSaysWhatItIsInItsTooltip) {
    // Units and meanings a student cannot guess: angles, positions, speeds, the jog step and
    // its override, the jog buttons, Move and Save.
    for (QWidget* w : window.findChildren<QWidget*>()) {
        if (qobject_cast<QAbstractSpinBox*>(w) || qobject_cast<QSlider*>(w) ||
            qobject_cast<QAbstractButton*>(w)) {
            if (w->parent() && qobject_cast<QAbstractSpinBox*>(w->parent())) {
                continue; // a spin box's own parts
            }
            if (qobject_cast<QTabBar*>(w->parent())) {
                continue; // the tab bar's scroll buttons
            }
            EXPECT_FALSE(w->toolTip().isEmpty()) << w->objectName().toStdString();
        }
    }
    EXPECT_TRUE(window.findChild<QSpinBox*>(QStringLiteral("jogOverride"))
                    ->toolTip()
                    .contains(QStringLiteral("%")));
    EXPECT_EQ(label("labelVel1")->text(), label("labelV1")->text()); // one name for a speed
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
    // No speed registers there: the speed fields say they are not sent.
    for (const char* name : {"labelV1", "labelVel3"}) {
        const auto* speed = window.findChild<QLabel*>(QString::fromLatin1(name));
        EXPECT_TRUE(speed->text().contains(QStringLiteral("not sent"))) << name;
    }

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
