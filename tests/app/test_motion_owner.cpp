/// One owner for motion (docs/design.md §4.3): the Position window's replay, the Control
/// window's jog and the Programming window's Run share the embedded robot through the
/// session's MotionControl. A jog during a replay is refused with the reason and sends
/// nothing, the other windows' controls say who moves the robot, and the replay reports a row
/// reached only with the robot standing on it.

#include <memory>
#include <vector>

#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTest>
#include <gtest/gtest.h>

#include <deltalab/app/control_window.h>
#include <deltalab/app/point_table_model.h>
#include <deltalab/app/position_window.h>
#include <deltalab/app/programming_window.h>
#include <deltalab/app/robot_session.h>

#include "app_test_support.h"
#include "qt_gtest.h"

namespace deltalab::app {
namespace {

using core::ReplayEvent;
using core::ReplayEventType;
using link::MotionSource;

constexpr int kReplayTimeoutMs = 30000;

class MotionOwnerTest : public ::testing::Test {
protected:
    void SetUp() override {
        // Five times real time: a 20° point at 10 °/s still takes 0.4 s, time to jog in it.
        ASSERT_TRUE(test::connectFastEmbedded(session, 5.0));
        control = std::make_unique<ControlWindow>(session);
        position = std::make_unique<PositionWindow>(session);
        programming = std::make_unique<ProgrammingWindow>(session);
        for (QWidget* w :
             {static_cast<QWidget*>(control.get()), static_cast<QWidget*>(position.get()),
              static_cast<QWidget*>(programming.get())}) {
            w->show();
            ASSERT_TRUE(QTest::qWaitForWindowExposed(w));
        }
    }

    template <class T>
    T* child(QWidget* w, const char* name) const {
        T* c = w->findChild<T*>(QString::fromLatin1(name));
        EXPECT_NE(c, nullptr) << name;
        return c;
    }
    QString controlStatus() const { return child<QLabel>(control.get(), "statusLine")->text(); }
    QString positionStatus() const { return child<QLabel>(position.get(), "statusLabel")->text(); }
    QString programmingStatus() const {
        return child<QLabel>(programming.get(), "statusLabel")->text();
    }

    RobotSession session;
    std::unique_ptr<ControlWindow> control; // after the session: destroyed before it
    std::unique_ptr<PositionWindow> position;
    std::unique_ptr<ProgrammingWindow> programming;
};

TEST_F(MotionOwnerTest, AJogDuringAReplayIsRefusedWithTheReasonAndTheReplayReachesOnlyTruePoses) {
    core::PointList points;
    points.add({"P[1]", {30, 30, 30}, {10, 10, 10}});
    points.add({"P[2]", {5, 20, 10}, {10, 10, 10}});
    session.points().setPoints(points);
    // Where the robot stands each time the replay says a row is reached.
    std::vector<std::size_t> reachedRows;
    std::vector<core::JointAngles> poseWhenReached;
    QObject::connect(&session.replay(), &link::ReplayDriver::replayEvent, position.get(),
                     [&](const ReplayEvent& e) {
                         if (e.type == ReplayEventType::PointReached) {
                             reachedRows.push_back(e.row);
                             poseWhenReached.push_back(session.link().lastFeedback().anglesDeg);
                         }
                     });
    QSignalSpy ended(&session.replay(), &link::ReplayDriver::replayEnded);
    QSignalSpy owners(&session.motion(), &link::MotionControl::motionOwnerChanged);

    const std::uint64_t movesBefore = test::embeddedTarget(session).acceptedMoves;
    auto* send = child<QPushButton>(position.get(), "sendButton");
    ASSERT_TRUE(send->isEnabled());
    QTest::mouseClick(send, Qt::LeftButton);
    ASSERT_EQ(session.motion().owner(), MotionSource::Replay);
    ASSERT_GE(owners.count(), 1);
    EXPECT_EQ(owners.last().at(1).toString(), QStringLiteral("The replay is moving the robot"));

    // The Control window is locked and says why; a jog typed anyway sends nothing.
    auto* tabs = child<QTabWidget>(control.get(), "modeTabs");
    EXPECT_FALSE(tabs->isEnabled());
    EXPECT_TRUE(controlStatus().contains(QLatin1String("The replay is moving the robot")))
        << controlStatus().toStdString();
    control->spinBox(ControlWindow::Mode::Joint, 0)->setValue(-15.0);
    EXPECT_TRUE(controlStatus().contains(QLatin1String("Not sent: The replay is moving the robot")))
        << controlStatus().toStdString();
    QSignalSpy rejected(&session, &RobotSession::targetRejected);
    const core::FkResult fk = session.sendJointTarget({-15, 0, 0}, {0, 0, 0});
    EXPECT_TRUE(fk.ok()) << "a pose the robot could take: refused for its owner alone";
    ASSERT_EQ(rejected.count(), 1);
    EXPECT_EQ(rejected.first().first().toString(),
              QStringLiteral("The replay is moving the robot"));
    // The Programming window's Run is off too, its tooltip says why.
    auto* run = child<QPushButton>(programming.get(), "runButton");
    EXPECT_FALSE(run->isEnabled());
    EXPECT_TRUE(run->toolTip().contains(QLatin1String("The replay is moving the robot")))
        << run->toolTip().toStdString();

    ASSERT_EVENTUALLY(ended.count() == 1, kReplayTimeoutMs);
    EXPECT_TRUE(ended.first().first().toBool()) << ended.first().at(1).toString().toStdString();
    // Nothing but the replay's own two points reached the robot.
    EXPECT_EQ(test::embeddedTarget(session).acceptedMoves - movesBefore, 2u)
        << "the jog must not have been sent";
    ASSERT_EQ(reachedRows, (std::vector<std::size_t>{0, 1}));
    for (std::size_t i = 0; i < reachedRows.size(); ++i) {
        for (int j = 0; j < 3; ++j) {
            EXPECT_NEAR(poseWhenReached[i][j], points[reachedRows[i]].anglesDeg[j], 0.1)
                << "row " << reachedRows[i] + 1 << " joint " << j + 1
                << ": reached reported where the robot was not";
        }
    }

    // The robot is free again: jogging is back, starting where the replay left it.
    EXPECT_EQ(session.motion().owner(), MotionSource::None);
    EXPECT_TRUE(tabs->isEnabled());
    EXPECT_TRUE(run->isEnabled());
    EXPECT_NEAR(session.lastTarget()[0], 5.0, 0.1) << "jogs start from the last point, not -15";
    control->spinBox(ControlWindow::Mode::Joint, 2)->setValue(12.0);
    // "Target sent" once the robot acknowledged it.
    ASSERT_EVENTUALLY(controlStatus().startsWith(QStringLiteral("Target sent")), 5000)
        << controlStatus().toStdString();
    ASSERT_EVENTUALLY(test::embeddedTarget(session).targetDeg[2] == 12.0, 5000);
}

TEST_F(MotionOwnerTest, AReplayCannotStartWhileAJogIsOnItsWayAndSaysWhy) {
    session.points().setPoints([] {
        core::PointList l;
        l.add({"P[1]", {10, 10, 10}, {0, 0, 0}});
        return l;
    }());
    // A long jog: 60° at 10 °/s.
    ASSERT_TRUE(session.sendJointTarget({60, 60, 60}, {10, 10, 10}).ok());
    ASSERT_EQ(session.motion().owner(), MotionSource::Jog);
    auto* send = child<QPushButton>(position.get(), "sendButton");
    EXPECT_FALSE(send->isEnabled());
    EXPECT_TRUE(send->toolTip().contains(QLatin1String("A jog is moving the robot")))
        << send->toolTip().toStdString();
    EXPECT_EQ(session.replay().start(session.points().points(), session.kinematics()),
              core::ReplayResult::Busy);
    EXPECT_FALSE(session.replay().engine().active());
    // Once the jog is reached, the robot is free and the replay may start.
    ASSERT_EVENTUALLY(session.motion().owner() == MotionSource::None, kReplayTimeoutMs);
    EXPECT_TRUE(send->isEnabled());
}

TEST_F(MotionOwnerTest, StatusLinesSayWhoMovesTheRobotOnlyWhileItDoes) {
    const QString before = positionStatus();
    const QString programBefore = programmingStatus();
    ASSERT_TRUE(session.sendJointTarget({20, 20, 20}, {0, 0, 0}).ok());
    ASSERT_EQ(session.motion().owner(), MotionSource::Jog);
    EXPECT_EQ(positionStatus(), QStringLiteral("A jog is moving the robot"));
    EXPECT_EQ(programmingStatus(), QStringLiteral("A jog is moving the robot"));
    // Reached: the robot is free, and the lines say again what they said before.
    ASSERT_EVENTUALLY(session.motion().owner() == MotionSource::None, kReplayTimeoutMs);
    EXPECT_EQ(positionStatus(), before);
    EXPECT_EQ(programmingStatus(), programBefore);
}

} // namespace
} // namespace deltalab::app
