/// HOLD in the pendant (docs/design.md §4.3): the main window's HOLD button and Esc, from
/// whichever subwindow has the focus, halt the embedded virtual robot mid-move within its
/// braking distance, stop the replay that moved it, and leave it held, never "reached"; the
/// Position window's Stop halts the robot too. The next jog starts where the robot stopped.

#include <cmath>
#include <memory>

#include <QDoubleSpinBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <QToolButton>
#include <gtest/gtest.h>

#include <deltalab/app/control_window.h>
#include <deltalab/app/main_window.h>
#include <deltalab/app/point_table_model.h>
#include <deltalab/app/position_window.h>
#include <deltalab/app/robot_session.h>

#include "app_test_support.h"
#include "qt_gtest.h"

namespace deltalab::app {
namespace {

namespace regs = core::regs;

class HoldTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(test::connectFastEmbedded(session, 1.0)); // real time
        window = std::make_unique<MainWindow>(session);
        window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
    }

    const link::RobotFeedback& feedback() { return session.link().lastFeedback(); }
    bool standingHeld() {
        return feedback().held() && (feedback().status & regs::kStatusMoving) == 0;
    }

    RobotSession session;
    std::unique_ptr<MainWindow> window; // after the session: destroyed before it
};

/// The 40 °/s default speed braking at the default 400 °/s² covers 2°; the robot also moves on
/// during the poll the last feedback is from and while the HOLD is on its way (20 ms polls:
/// at most 2 × 20 ms at 40 °/s, 1.6°).
constexpr double kBrakingDeg = 40.0 * 40.0 / (2 * 400.0);
constexpr double kLatencyDeg = 40.0 * 0.040;

TEST_F(HoldTest, EscInTheControlWindowHaltsAJogWithinTheBrakingDistance) {
    ASSERT_TRUE(session.sendJointTarget({80, 80, 80}, {0, 0, 0}).ok()); // 2 s at 40 °/s
    ASSERT_EVENTUALLY(feedback().anglesDeg[0] > 20.0, 10000);
    const double before = feedback().anglesDeg[0];
    ASSERT_LT(before, 60.0);
    QWidget* focus = window->controlWindow()->spinBox(ControlWindow::Mode::Joint, 0);
    focus->setFocus();
    QTest::keyClick(focus, Qt::Key_Escape);
    ASSERT_EVENTUALLY(standingHeld(), 5000);
    const double travelled = feedback().anglesDeg[0] - before;
    EXPECT_GT(travelled, 0.0);
    EXPECT_LT(travelled, kBrakingDeg + kLatencyDeg + 0.1);
    EXPECT_NEAR(feedback().anglesDeg[1], feedback().anglesDeg[0], 0.05) << "on its path";
    EXPECT_EQ(feedback().status & regs::kStatusReached, 0);
    EXPECT_EQ(session.motion().owner(), link::MotionSource::None);
    EXPECT_TRUE(window->statusText().contains(QStringLiteral("■ held")))
        << window->statusText().toStdString();
    // The next jog starts where the robot stopped, not from 80°.
    ASSERT_EVENTUALLY(std::abs(session.lastTarget()[0] - feedback().anglesDeg[0]) < 0.1, 5000);
    EXPECT_NEAR(window->controlWindow()->spinBox(ControlWindow::Mode::Joint, 0)->value(),
                feedback().anglesDeg[0], 0.1);
}

TEST_F(HoldTest, TheHoldButtonStopsAReplayAndTheRobot) {
    core::PointList points;
    points.add({"P[1]", {70, 70, 70}, {0, 0, 0}});
    points.add({"P[2]", {0, 0, 0}, {0, 0, 0}});
    session.points().setPoints(points);
    QSignalSpy ended(&session.replay(), &link::ReplayDriver::replayEnded);
    auto* send = window->positionWindow()->findChild<QPushButton*>(QStringLiteral("sendButton"));
    ASSERT_NE(send, nullptr);
    QTest::mouseClick(send, Qt::LeftButton);
    ASSERT_EQ(session.motion().owner(), link::MotionSource::Replay);
    ASSERT_EVENTUALLY(feedback().anglesDeg[0] > 20.0, 10000);
    const double before = feedback().anglesDeg[0];
    auto* hold = window->findChild<QToolButton*>(QStringLiteral("holdButton"));
    ASSERT_NE(hold, nullptr);
    QTest::mouseClick(hold, Qt::LeftButton);
    EXPECT_FALSE(session.replay().engine().active()) << "HOLD ends the replay";
    ASSERT_EQ(ended.count(), 1);
    EXPECT_FALSE(ended.first().first().toBool());
    ASSERT_EVENTUALLY(standingHeld(), 5000);
    EXPECT_LT(feedback().anglesDeg[0] - before, kBrakingDeg + kLatencyDeg + 0.1);
    EXPECT_EQ(session.motion().owner(), link::MotionSource::None);
}

TEST_F(HoldTest, ReplayStopHaltsTheRobotNotOnlyTheList) {
    core::PointList points;
    points.add({"P[1]", {70, 70, 70}, {0, 0, 0}});
    session.points().setPoints(points);
    PositionWindow* position = window->positionWindow();
    auto* send = position->findChild<QPushButton*>(QStringLiteral("sendButton"));
    auto* stop = position->findChild<QPushButton*>(QStringLiteral("stopButton"));
    ASSERT_TRUE(send && stop);
    QTest::mouseClick(send, Qt::LeftButton);
    ASSERT_EVENTUALLY(feedback().anglesDeg[0] > 20.0, 10000);
    const double before = feedback().anglesDeg[0];
    QTest::mouseClick(stop, Qt::LeftButton);
    ASSERT_EVENTUALLY(standingHeld(), 5000);
    EXPECT_LT(feedback().anglesDeg[0] - before, kBrakingDeg + kLatencyDeg + 0.1)
        << "it stopped, short of 70°";
}

} // namespace
} // namespace deltalab::app
