/// An instructor's pendant on a student's robot through the robot's read-only observer port
/// (docs/design.md §5): the instructor sees every move the student makes, and whatever the
/// instructor tries to send is refused by the robot with exception 01, shown in the status
/// bar, and changes nothing.

#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QTest>
#include <gtest/gtest.h>

#include <deltalab/app/app_settings.h>
#include <deltalab/app/dimensions_window.h>
#include <deltalab/app/main_window.h>
#include <deltalab/app/robot_session.h>
#include <deltalab/sim/virtual_robot_server.h>

#include "app_test_support.h"
#include "qt_gtest.h"

namespace deltalab::app {
namespace {

constexpr int kTimeoutMs = 10000;

class ObserverPendantTest : public ::testing::Test {
protected:
    void SetUp() override {
        // The student's pendant, on its embedded robot with an observer port.
        sim::SimConfig config = sim::SimConfig::labDefaults();
        config.timeFactor = 0; // instant: the test is about who may write, not about motion
        config.observerPort = 0;
        student.setEmbeddedConfig(config);
        link::LinkSettings fast;
        fast.pollIntervalMs = 20;
        student.connectEmbedded(fast);
        ASSERT_EVENTUALLY(student.link().state() == link::LinkState::Connected, kTimeoutMs);
        const quint16 observerPort = embeddedObserverPort();
        ASSERT_NE(observerPort, 0);

        // The instructor's pendant, a whole main window, on that observer port.
        link::LinkSettings watch = fast;
        watch.port = observerPort;
        instructor.connectExternal(watch);
        ASSERT_EVENTUALLY(instructor.link().state() == link::LinkState::Connected, kTimeoutMs);
        window.show();
    }

    quint16 embeddedObserverPort() {
        quint16 port = 0;
        sim::VirtualRobotServer* server = student.embeddedServer();
        QMetaObject::invokeMethod(
            server, [&] { port = server->observerPort(); }, Qt::BlockingQueuedConnection);
        return port;
    }

    static bool near(const core::JointAngles& a, const core::JointAngles& b) {
        return (a - b).cwiseAbs().maxCoeff() < 0.01;
    }

    void TearDown() override {
        QSettings settings; // the test main points QSettings at a scratch file
        settings.remove(settings::kGeometryGroup);
    }

    RobotSession student;
    RobotSession instructor;
    MainWindow window{instructor};
};

TEST_F(ObserverPendantTest, InstructorSeesTheStudentsMoves) {
    EXPECT_EQ(instructor.link().mapSupport(), link::MapSupport::Extended);
    const core::JointAngles target(25, 10, 40);
    ASSERT_TRUE(student.sendJointTarget(target, {0, 0, 0}).ok());
    ASSERT_EVENTUALLY(near(instructor.link().lastFeedback().anglesDeg, target), kTimeoutMs);
    // Watching raises no error.
    EXPECT_TRUE(window.statusText().startsWith(QStringLiteral("Link: connected")))
        << window.statusText().toStdString();
    EXPECT_TRUE(window.statusText().endsWith(QStringLiteral("| "))) // the error field is empty
        << window.statusText().toStdString();
}

TEST_F(ObserverPendantTest, InstructorsTargetIsRefusedWith01AndTheRobotKeepsTheStudents) {
    const core::JointAngles studentTarget(20, 20, 20);
    ASSERT_TRUE(student.sendJointTarget(studentTarget, {0, 0, 0}).ok());
    ASSERT_EVENTUALLY(near(instructor.link().lastFeedback().anglesDeg, studentTarget), kTimeoutMs);
    const std::uint64_t acceptedBefore = test::embeddedTarget(student).acceptedMoves;

    ASSERT_TRUE(instructor.sendJointTarget({-10, 30, 5}, {0, 0, 0}).ok()); // valid, but read-only
    ASSERT_EVENTUALLY(window.statusText().contains(QStringLiteral("exception 1")), kTimeoutMs);
    EXPECT_TRUE(window.statusText().contains(QStringLiteral("illegal function")))
        << window.statusText().toStdString();

    const test::EmbeddedTarget after = test::embeddedTarget(student);
    EXPECT_EQ(after.acceptedMoves, acceptedBefore);
    EXPECT_EQ(core::JointAngles(after.targetDeg[0], after.targetDeg[1], after.targetDeg[2]),
              studentTarget);
    // Still watching: the link stays up after the refusal.
    EXPECT_EQ(instructor.link().state(), link::LinkState::Connected);
    const core::JointAngles next(5, 5, 5);
    ASSERT_TRUE(student.sendJointTarget(next, {0, 0, 0}).ok());
    ASSERT_EVENTUALLY(near(instructor.link().lastFeedback().anglesDeg, next), kTimeoutMs);
}

TEST_F(ObserverPendantTest, InstructorsDimensionsAreRefusedWith01AndTheRobotKeepsItsOwn) {
    DimensionsWindow* dims = window.window<DimensionsWindow>();
    ASSERT_EVENTUALLY(dims->robotGeometry().has_value(), kTimeoutMs);
    core::DeltaGeometry bigger = core::DeltaGeometry::labRobot();
    bigger.re = 260;
    dims->setEnteredGeometry(bigger);
    ASSERT_TRUE(dims->apply());
    ASSERT_EVENTUALLY(
        dims->findChild<QPushButton*>(QStringLiteral("sendToRobotButton"))->isEnabled(),
        kTimeoutMs);
    ASSERT_TRUE(dims->sendToRobot());
    auto* label = dims->findChild<QLabel*>(QStringLiteral("robotLabel"));
    ASSERT_EVENTUALLY(label->text().contains(QStringLiteral("refused the dimensions: exception 1 "
                                                            "(illegal function)")),
                      kTimeoutMs);
    EXPECT_TRUE(label->text().contains(QStringLiteral("re 232.000")))
        << label->text().toStdString();

    core::DeltaGeometry robot;
    sim::VirtualRobotServer* server = student.embeddedServer();
    QMetaObject::invokeMethod(
        server, [&] { robot = server->registers().model().parameters().geometry; },
        Qt::BlockingQueuedConnection);
    EXPECT_EQ(robot, core::DeltaGeometry::labRobot());
}

} // namespace
} // namespace deltalab::app
