/// HOLD in the pendant (docs/design.md §4.3): the main window's HOLD button and Esc, from
/// whichever subwindow has the focus, halt the embedded virtual robot mid-move within its
/// braking distance, stop the replay that moved it, and leave it held, never "reached"; the
/// Position window's Stop halts the robot too. The next jog starts where the robot stopped.

#include <cmath>
#include <memory>
#include <vector>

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
#include <deltalab/link/robot_link.h>

#include "app_test_support.h"
#include "qt_gtest.h"

namespace deltalab::app {
namespace {

namespace regs = core::regs;

/// The 40 °/s default speed braking at the default 400 °/s² covers 2°.
constexpr double kSpeedDegPerS = 40.0;
constexpr double kBrakingDeg = kSpeedDegPerS * kSpeedDegPerS / (2 * 400.0);

/// Every feedback the link reports, with the time it reports it, to bound how far the robot
/// may have gone on before a HOLD reached it however slow the machine is: the angles of a
/// feedback were read after the feedback before it was reported (one request at a time, the
/// inputs first in each poll), and the first feedback that shows the robot held was read
/// after the HOLD arrived.
class FeedbackLog {
public:
    explicit FeedbackLog(link::RobotLink& link) {
        QObject::connect(&link, &link::RobotLink::feedbackReceived, &m_context,
                         [this](const link::RobotFeedback& f) { m_log.push_back(f); });
    }
    /// Marks the newest feedback as the one a HOLD is measured from; returns its θ1 [deg].
    double markBeforeHold() {
        m_before = m_log.size() - 1;
        return m_log[m_before].anglesDeg[0];
    }
    /// How far θ1 may have travelled since the marked feedback: at full speed from when that
    /// feedback's poll began to when the first held feedback arrived, then braking.
    double allowedTravelDeg() const {
        const qint64 from = m_before > 0 ? m_log[m_before - 1].timestampMs : 0;
        for (std::size_t i = m_before + 1; i < m_log.size(); ++i) {
            if (m_log[i].held()) {
                const double ms = static_cast<double>(m_log[i].timestampMs - from) + 1.0;
                return kSpeedDegPerS * ms / 1000.0 + kBrakingDeg + 0.05;
            }
        }
        return 0.0; // never seen held
    }

private:
    QObject m_context;
    std::vector<link::RobotFeedback> m_log;
    std::size_t m_before = 0;
};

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
    FeedbackLog log{session.link()};
    std::unique_ptr<MainWindow> window; // after the session: destroyed before it
};

TEST_F(HoldTest, EscInTheControlWindowHaltsAJogWithinTheBrakingDistance) {
    ASSERT_TRUE(session.sendJointTarget({80, 80, 80}, {0, 0, 0}).ok()); // 2 s at 40 °/s
    ASSERT_EVENTUALLY(feedback().anglesDeg[0] > 20.0, 10000);
    const double before = log.markBeforeHold();
    ASSERT_LT(before, 60.0);
    QWidget* focus = window->window<ControlWindow>()->spinBox(ControlWindow::Mode::Joint, 0);
    focus->setFocus();
    QTest::keyClick(focus, Qt::Key_Escape);
    ASSERT_EVENTUALLY(standingHeld(), 5000);
    const double travelled = feedback().anglesDeg[0] - before;
    EXPECT_GT(travelled, 0.0);
    EXPECT_LT(travelled, log.allowedTravelDeg());
    EXPECT_LT(feedback().anglesDeg[0], 79.0) << "stopped short of the target";
    EXPECT_NEAR(feedback().anglesDeg[1], feedback().anglesDeg[0], 0.05) << "on its path";
    EXPECT_EQ(feedback().status & regs::kStatusReached, 0);
    EXPECT_EQ(session.motion().owner(), link::MotionSource::None);
    EXPECT_TRUE(window->statusText().contains(QStringLiteral("■ held")))
        << window->statusText().toStdString();
    // The next jog starts where the robot stopped, not from 80°.
    ASSERT_EVENTUALLY(std::abs(session.lastTarget()[0] - feedback().anglesDeg[0]) < 0.1, 5000);
    EXPECT_NEAR(window->window<ControlWindow>()->spinBox(ControlWindow::Mode::Joint, 0)->value(),
                feedback().anglesDeg[0], 0.1);
}

TEST_F(HoldTest, TheHoldButtonStopsAReplayAndTheRobot) {
    core::PointList points;
    points.add({"P[1]", {70, 70, 70}, {0, 0, 0}});
    points.add({"P[2]", {0, 0, 0}, {0, 0, 0}});
    session.points().setPoints(points);
    QSignalSpy ended(&session.replay(), &link::ReplayDriver::replayEnded);
    auto* send =
        window->window<PositionWindow>()->findChild<QPushButton*>(QStringLiteral("sendButton"));
    ASSERT_NE(send, nullptr);
    QTest::mouseClick(send, Qt::LeftButton);
    ASSERT_EQ(session.motion().owner(), link::MotionSource::Replay);
    ASSERT_EVENTUALLY(feedback().anglesDeg[0] > 20.0, 10000);
    const double before = log.markBeforeHold();
    auto* hold = window->findChild<QToolButton*>(QStringLiteral("holdButton"));
    ASSERT_NE(hold, nullptr);
    QTest::mouseClick(hold, Qt::LeftButton);
    EXPECT_FALSE(session.replay().engine().active()) << "HOLD ends the replay";
    ASSERT_EQ(ended.count(), 1);
    EXPECT_FALSE(ended.first().first().toBool());
    ASSERT_EVENTUALLY(standingHeld(), 5000);
    EXPECT_LT(feedback().anglesDeg[0] - before, log.allowedTravelDeg());
    EXPECT_LT(feedback().anglesDeg[0], 69.0) << "stopped short of P[1]";
    EXPECT_EQ(session.motion().owner(), link::MotionSource::None);
}

TEST_F(HoldTest, ReplayStopHaltsTheRobotNotOnlyTheList) {
    core::PointList points;
    points.add({"P[1]", {70, 70, 70}, {0, 0, 0}});
    session.points().setPoints(points);
    PositionWindow* position = window->window<PositionWindow>();
    auto* send = position->findChild<QPushButton*>(QStringLiteral("sendButton"));
    auto* stop = position->findChild<QPushButton*>(QStringLiteral("stopButton"));
    ASSERT_TRUE(send && stop);
    QTest::mouseClick(send, Qt::LeftButton);
    ASSERT_EVENTUALLY(feedback().anglesDeg[0] > 20.0, 10000);
    const double before = log.markBeforeHold();
    QTest::mouseClick(stop, Qt::LeftButton);
    ASSERT_EVENTUALLY(standingHeld(), 5000);
    EXPECT_LT(feedback().anglesDeg[0] - before, log.allowedTravelDeg());
    EXPECT_LT(feedback().anglesDeg[0], 69.0) << "it stopped, short of 70°";
}

} // namespace
} // namespace deltalab::app
