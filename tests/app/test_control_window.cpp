/// ControlWindow driven through its real spin boxes, sliders, keys and buttons.

#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>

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
