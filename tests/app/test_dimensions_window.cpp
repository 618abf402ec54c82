/// The Dimensions window driven through its real widgets (QTest key clicks into the spin boxes,
/// mouse clicks on the buttons) on the offscreen platform: Apply changes the session's forward
/// kinematics, an invalid entry is refused, the workspace follows the entry, the geometry is
/// remembered, and the embedded robot's own geometry is compared with the pendant's.

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QSvgRenderer>
#include <QSvgWidget>
#include <QTest>
#include <gtest/gtest.h>

#include <deltalab/app/app_settings.h>
#include <deltalab/app/dimensions_window.h>
#include <deltalab/app/robot_session.h>
#include <deltalab/core/workspace.h>
#include <deltalab/sim/virtual_robot_server.h>

#include "qt_gtest.h"

namespace deltalab::app {
namespace {

/// Every test starts without a saved geometry. (The test main points QSettings at a
/// throw-away organisation, never the user's.)
void forgetSavedGeometry() {
    QSettings settings;
    settings.remove(settings::kGeometryGroup);
}

class DimensionsWindowTest : public ::testing::Test {
protected:
    void SetUp() override { forgetSavedGeometry(); }
    void TearDown() override { forgetSavedGeometry(); }

    template <typename T>
    static T* child(QWidget& w, const char* name) {
        T* found = w.findChild<T*>(QString::fromLatin1(name));
        EXPECT_NE(found, nullptr) << name;
        return found;
    }

    /// Types `value` into the spin box as a user would: select the number, type, Enter.
    static void type(QWidget& w, const char* spinName, double value) {
        auto* spin = child<QDoubleSpinBox>(w, spinName);
        ASSERT_NE(spin, nullptr);
        spin->setFocus();
        spin->selectAll();
        QTest::keyClicks(spin, spin->locale().toString(value, 'f', 3));
        QTest::keyClick(spin, Qt::Key_Enter);
        ASSERT_DOUBLE_EQ(spin->value(), value) << spinName;
    }

    static void click(QWidget& w, const char* buttonName) {
        auto* button = child<QPushButton>(w, buttonName);
        ASSERT_NE(button, nullptr);
        QTest::mouseClick(button, Qt::LeftButton);
    }

    /// Another robot's dimensions (a large delta), entered through the form.
    static void enterLargeRobot(QWidget& w) {
        type(w, "fSpin", 567);
        type(w, "eSpin", 152);
        type(w, "rfSpin", 524);
        type(w, "reSpin", 1244);
        type(w, "minAllSpin", -40);
        type(w, "maxAllSpin", 90);
    }

    static QString text(QWidget& w, const char* labelName) {
        auto* label = child<QLabel>(w, labelName);
        return label ? label->text() : QString();
    }

    RobotSession session;
};

TEST_F(DimensionsWindowTest, OpensOnTheLabRobotWithNothingToApply) {
    DimensionsWindow w(session);
    EXPECT_EQ(w.objectName(), QStringLiteral("DimensionsWindow"));
    EXPECT_EQ(w.windowTitle(), QStringLiteral("Dimensions"));
    EXPECT_EQ(session.geometry(), core::DeltaGeometry::labRobot());
    EXPECT_EQ(w.enteredGeometry(), core::DeltaGeometry::labRobot());
    EXPECT_DOUBLE_EQ(child<QDoubleSpinBox>(w, "rfSpin")->value(), 112.0);
    EXPECT_EQ(child<QDoubleSpinBox>(w, "reSpin")->decimals(), 3);
    EXPECT_FALSE(child<QPushButton>(w, "applyButton")->isEnabled());
}

TEST_F(DimensionsWindowTest, ApplyChangesForwardKinematics) {
    DimensionsWindow w(session);
    w.show();
    enterLargeRobot(w);
    ASSERT_TRUE(child<QPushButton>(w, "applyButton")->isEnabled())
        << text(w, "validationLabel").toStdString();
    click(w, "applyButton");

    const core::FkResult fk = session.kinematics().forward({20.0, -10.0, 45.0});
    ASSERT_TRUE(fk.ok());
    // An independent Newton solution of the three forearm constraints for this robot.
    EXPECT_NEAR(fk.position.x(), 544.140, 1e-3);
    EXPECT_NEAR(fk.position.y(), 4.175, 1e-3);
    EXPECT_NEAR(fk.position.z(), -1112.776, 1e-3);
    EXPECT_DOUBLE_EQ(session.geometry().limits[2].minDeg, -40.0);
    EXPECT_DOUBLE_EQ(session.geometry().limits[2].maxDeg, 90.0);
    EXPECT_FALSE(child<QPushButton>(w, "applyButton")->isEnabled()); // nothing left to apply
}

TEST_F(DimensionsWindowTest, InvalidEntryDisablesApplyAndShowsTheReason) {
    DimensionsWindow w(session);
    w.show();
    type(w, "rfSpin", 150); // valid: Apply becomes possible
    EXPECT_TRUE(child<QPushButton>(w, "applyButton")->isEnabled());
    type(w, "reSpin", 10); // far too short to reach from the base to the effector

    core::DeltaGeometry entered = core::DeltaGeometry::labRobot();
    entered.rf = 150;
    entered.re = 10;
    const core::GeometryCheck check = core::validateGeometry(entered);
    ASSERT_FALSE(check.ok());
    auto* validation = child<QLabel>(w, "validationLabel");
    EXPECT_EQ(validation->text(), QString::fromStdString(check.message));
    EXPECT_TRUE(validation->text().contains(QStringLiteral("re 10.000"))) << check.message;
    EXPECT_TRUE(validation->styleSheet().contains(QStringLiteral("#b00020"))); // red
    EXPECT_FALSE(child<QPushButton>(w, "applyButton")->isEnabled());

    click(w, "applyButton"); // disabled: nothing happens
    EXPECT_FALSE(w.apply());
    EXPECT_EQ(session.geometry(), core::DeltaGeometry::labRobot());
    EXPECT_EQ(DimensionsWindow::savedGeometry(), core::DeltaGeometry::labRobot());
}

TEST_F(DimensionsWindowTest, ANegativeLengthIsKeptAsTypedAndRefusedWithTheReason) {
    DimensionsWindow w(session);
    w.show();
    auto* f = child<QDoubleSpinBox>(w, "fSpin");
    ASSERT_NE(f, nullptr);
    f->setFocus();
    f->selectAll();
    QTest::keyClicks(f, QStringLiteral("-5"));
    QTest::keyClick(f, Qt::Key_Enter);
    EXPECT_DOUBLE_EQ(f->value(), -5.0); // not turned into 5 without a word
    const QString reason = text(w, "validationLabel");
    EXPECT_TRUE(reason.contains(QStringLiteral("must be positive"))) << reason.toStdString();
    EXPECT_TRUE(reason.startsWith(QStringLiteral("f ")) &&
                reason.contains(QStringLiteral("-5.000")))
        << reason.toStdString();
    EXPECT_FALSE(child<QPushButton>(w, "applyButton")->isEnabled());
    EXPECT_FALSE(w.apply());
    EXPECT_EQ(session.geometry(), core::DeltaGeometry::labRobot());
}

TEST_F(DimensionsWindowTest, WorkspaceLabelsFollowTheDimensions) {
    DimensionsWindow w(session);
    w.show();
    const QString dash = QStringLiteral("—");
    ASSERT_EVENTUALLY(text(w, "volumeLabel") != dash, 5000);
    const QString labZ = text(w, "zRangeLabel");
    const QString labVolume = text(w, "volumeLabel");
    // The z range is FK over the joint grid: the same numbers as the core's own sample.
    const core::WorkspaceSample lab =
        core::sampleWorkspace(core::DeltaKinematics(core::DeltaGeometry::labRobot()), {4.0, 30});
    EXPECT_TRUE(labZ.startsWith(QString::number(lab.zMinMm, 'f', 1) + QStringLiteral(" … ") +
                                QString::number(lab.zMaxMm, 'f', 1)))
        << labZ.toStdString();
    // Volume in litres, coarse cells: within 2 % of the core's fine sample.
    const double litres = labVolume.section(QLatin1Char(' '), 0, 0).toDouble();
    EXPECT_NEAR(litres, lab.volumeMm3 * 1e-6, 0.02 * lab.volumeMm3 * 1e-6)
        << labVolume.toStdString();

    type(w, "reSpin", 300); // longer forearms: the workspace reaches further down
    ASSERT_EVENTUALLY(text(w, "volumeLabel") != labVolume && text(w, "volumeLabel") != dash, 5000);
    EXPECT_NE(text(w, "zRangeLabel"), labZ);
    EXPECT_LT(text(w, "zRangeLabel").section(QLatin1Char(' '), 0, 0).toDouble(), lab.zMinMm);

    type(w, "reSpin", 10); // invalid: no workspace to show
    EXPECT_EQ(text(w, "volumeLabel"), dash);
    EXPECT_EQ(text(w, "zRangeLabel"), dash);
}

TEST_F(DimensionsWindowTest, PerJointLimitsApplyToTheirJointOnly) {
    DimensionsWindow w(session);
    w.show();
    QTest::mouseClick(child<QCheckBox>(w, "perJointCheck"), Qt::LeftButton);
    ASSERT_TRUE(child<QCheckBox>(w, "perJointCheck")->isChecked());
    EXPECT_FALSE(child<QDoubleSpinBox>(w, "minAllSpin")->isEnabled());
    type(w, "max2Spin", 60);
    click(w, "applyButton");
    EXPECT_DOUBLE_EQ(session.geometry().limits[1].maxDeg, 60.0);
    EXPECT_DOUBLE_EQ(session.geometry().limits[0].maxDeg, 89.0);
    EXPECT_DOUBLE_EQ(session.geometry().limits[2].maxDeg, 89.0);
    // Joint 2 may not go past 60° any more.
    EXPECT_EQ(session.kinematics().forward({30.0, 70.0, 30.0}).status,
              core::KinematicsStatus::JointLimit);
}

TEST_F(DimensionsWindowTest, AppliedGeometryIsRememberedAndResetRestoresTheLabRobot) {
    {
        DimensionsWindow w(session);
        w.show();
        enterLargeRobot(w);
        click(w, "applyButton");
    }
    RobotSession next; // the next start of the program
    DimensionsWindow w(next);
    EXPECT_DOUBLE_EQ(next.geometry().re, 1244.0);
    EXPECT_DOUBLE_EQ(next.geometry().limits[0].minDeg, -40.0);
    EXPECT_DOUBLE_EQ(child<QDoubleSpinBox>(w, "fSpin")->value(), 567.0);

    click(w, "resetButton"); // fills in the lab robot; Apply makes it current
    EXPECT_EQ(w.enteredGeometry(), core::DeltaGeometry::labRobot());
    EXPECT_DOUBLE_EQ(next.geometry().re, 1244.0);
    click(w, "applyButton");
    EXPECT_EQ(next.geometry(), core::DeltaGeometry::labRobot());
    EXPECT_EQ(DimensionsWindow::savedGeometry(), core::DeltaGeometry::labRobot());
}

TEST_F(DimensionsWindowTest, SaysWhetherTheEmbeddedRobotsGeometryMatches) {
    DimensionsWindow w(session);
    w.show();
    session.connectEmbedded();
    ASSERT_EVENTUALLY((session.link().state()) == (link::LinkState::Connected), 15000);
    ASSERT_EVENTUALLY(text(w, "robotLabel").contains(QStringLiteral("matches")), 5000);
    EXPECT_TRUE(text(w, "robotLabel")
                    .startsWith(QStringLiteral("Robot reports f 457.000, e 115.000, rf 112.000, "
                                               "re 232.000 mm, limits -20.0…89.0°")))
        << text(w, "robotLabel").toStdString();
    ASSERT_TRUE(w.robotGeometry().has_value());
    EXPECT_EQ(*w.robotGeometry(), core::DeltaGeometry::labRobot());

    enterLargeRobot(w);
    click(w, "applyButton");
    ASSERT_EVENTUALLY(text(w, "robotLabel").contains(QStringLiteral("differs")), 5000);
    EXPECT_TRUE(text(w, "robotLabel").contains(QStringLiteral("(f, e, rf, re, joint 1 limits")))
        << text(w, "robotLabel").toStdString();
    EXPECT_TRUE(text(w, "robotLabel").contains(QStringLiteral("re 232.000")));

    session.disconnectRobot();
    ASSERT_EVENTUALLY(text(w, "robotLabel").contains(QStringLiteral("No robot")), 5000);
}

TEST_F(DimensionsWindowTest, SendToRobotWritesTheAppliedGeometryAndTheRobotReportsIt) {
    DimensionsWindow w(session);
    w.show();
    session.connectEmbedded();
    ASSERT_EVENTUALLY((session.link().state()) == (link::LinkState::Connected), 15000);
    ASSERT_EVENTUALLY(text(w, "robotLabel").contains(QStringLiteral("matches")), 5000);
    EXPECT_FALSE(child<QPushButton>(w, "sendToRobotButton")->isEnabled()); // nothing to send

    enterLargeRobot(w);
    type(w, "reSpin", 1244.3); // not a whole number: survives the float32 registers
    click(w, "applyButton");
    ASSERT_EVENTUALLY(text(w, "robotLabel").contains(QStringLiteral("differs")), 5000);
    click(w, "sendToRobotButton");
    ASSERT_EVENTUALLY(text(w, "robotLabel").contains(QStringLiteral("matches")), 5000);
    EXPECT_TRUE(text(w, "robotLabel").contains(QStringLiteral("re 1244.300")))
        << text(w, "robotLabel").toStdString();
    EXPECT_FALSE(child<QPushButton>(w, "sendToRobotButton")->isEnabled());

    // The virtual robot itself now has them: its FK is the pendant's.
    core::DeltaGeometry robot;
    sim::VirtualRobotServer* server = session.embeddedServer();
    QMetaObject::invokeMethod(
        server, [&] { robot = server->registers().model().parameters().geometry; },
        Qt::BlockingQueuedConnection);
    EXPECT_NEAR(robot.re, 1244.3, 1e-4);
    EXPECT_EQ(robot.f, 567);
    EXPECT_EQ(robot.limits[2].minDeg, -40);
    EXPECT_EQ(robot.limits[2].maxDeg, 90);
}

TEST_F(DimensionsWindowTest, DiagramRenders) {
    DimensionsWindow w(session); // registers the resources
    QSvgRenderer renderer(QStringLiteral(":/dimensions.svg"));
    ASSERT_TRUE(renderer.isValid());
    EXPECT_EQ(renderer.viewBox().size(), QSize(320, 450));

    w.resize(640, 500);
    w.show();
    auto* diagram = child<QSvgWidget>(w, "diagram");
    ASSERT_NE(diagram, nullptr);
    const QImage image = diagram->grab().toImage().convertToFormat(QImage::Format_RGB32);
    ASSERT_FALSE(image.isNull());
    // Not blank: the upper arm's blue (#1f5fbf) and the effector's orange (#f6c177) are drawn.
    int blue = 0;
    int orange = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            blue +=
                std::abs(c.red() - 0x1f) + std::abs(c.green() - 0x5f) + std::abs(c.blue() - 0xbf) <
                30;
            orange +=
                std::abs(c.red() - 0xf6) + std::abs(c.green() - 0xc1) + std::abs(c.blue() - 0x77) <
                30;
        }
    }
    EXPECT_GT(blue, 100);
    EXPECT_GT(orange, 100);
}

} // namespace
} // namespace deltalab::app
