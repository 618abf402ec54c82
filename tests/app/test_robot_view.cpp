/// RobotView and RobotViewWindow: what they paint (pixels of grab()), the camera gestures and
/// presets, the ghost, the trail, the envelope, repaint coalescing, and following the embedded
/// robot's feedback.

#include <cstdlib>

#include <QCheckBox>
#include <QDir>
#include <QImage>
#include <QLabel>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTest>
#include <QToolButton>
#include <QWheelEvent>
#include <gtest/gtest.h>

#include <deltalab/app/robot_session.h>
#include <deltalab/app/robot_view.h>
#include <deltalab/app/robot_view_window.h>

#include "../support/qt_gtest.h"
#include "app_test_support.h"

namespace deltalab::app {
namespace {

/// Pixels that differ between two images of the same size.
int differingPixels(const QImage& a, const QImage& b) {
    EXPECT_EQ(a.size(), b.size());
    const QImage x = a.convertToFormat(QImage::Format_RGB32);
    const QImage y = b.convertToFormat(QImage::Format_RGB32);
    int n = 0;
    for (int row = 0; row < x.height(); ++row) {
        const auto* p = reinterpret_cast<const QRgb*>(x.constScanLine(row));
        const auto* q = reinterpret_cast<const QRgb*>(y.constScanLine(row));
        for (int col = 0; col < x.width(); ++col) {
            n += p[col] != q[col] ? 1 : 0;
        }
    }
    return n;
}

/// Pixels within `tolerance` (per channel) of `colour`.
int pixelsNear(const QImage& image, QColor colour, int tolerance = 12) {
    const QImage x = image.convertToFormat(QImage::Format_RGB32);
    int n = 0;
    for (int row = 0; row < x.height(); ++row) {
        const auto* p = reinterpret_cast<const QRgb*>(x.constScanLine(row));
        for (int col = 0; col < x.width(); ++col) {
            n += std::abs(qRed(p[col]) - colour.red()) <= tolerance &&
                         std::abs(qGreen(p[col]) - colour.green()) <= tolerance &&
                         std::abs(qBlue(p[col]) - colour.blue()) <= tolerance
                     ? 1
                     : 0;
        }
    }
    return n;
}

QImage shot(QWidget& w) {
    return w.grab().toImage();
}

void drag(QWidget& w, Qt::MouseButton button, QPoint from, QPoint to) {
    QMouseEvent press(QEvent::MouseButtonPress, from, w.mapToGlobal(from), button, button,
                      Qt::NoModifier);
    QApplication::sendEvent(&w, &press);
    QMouseEvent move(QEvent::MouseMove, to, w.mapToGlobal(to), Qt::NoButton, button,
                     Qt::NoModifier);
    QApplication::sendEvent(&w, &move);
    QMouseEvent release(QEvent::MouseButtonRelease, to, w.mapToGlobal(to), button, Qt::NoButton,
                        Qt::NoModifier);
    QApplication::sendEvent(&w, &release);
}

class RobotViewTest : public ::testing::Test {
protected:
    RobotViewTest() { view.resize(480, 400); }
    RobotView view;
};

TEST_F(RobotViewTest, NamesItselfAndDrawsTheRobot) {
    EXPECT_EQ(view.objectName(), QStringLiteral("RobotView"));
    EXPECT_EQ(view.windowTitle(), QStringLiteral("Robot view"));
    const QImage image = shot(view);
    // The upper arms are orange; the lab robot's three of them cover many pixels.
    EXPECT_GT(pixelsNear(image, QColor(0xe0, 0x7a, 0x2f), 40), 200);
}

TEST_F(RobotViewTest, PixelsChangeWhenThePoseChanges) {
    view.setActualAngles({0, 0, 0});
    const QImage before = shot(view);
    view.setActualAngles({40, 10, -5});
    const QImage after = shot(view);
    EXPECT_GT(differingPixels(before, after), 500);
    EXPECT_EQ(view.scene().actual.anglesDeg, core::JointAngles(40, 10, -5));
}

TEST_F(RobotViewTest, EffectorStateColoursThePlatform) {
    view.setActualAngles({30, 30, 30});
    const QColor on(0x2e, 0xb8, 0x5c);
    EXPECT_EQ(pixelsNear(shot(view), on, 10), 0);
    view.setEffectorOn(true);
    EXPECT_GT(pixelsNear(shot(view), on, 10), 50);
}

TEST_F(RobotViewTest, CameraPresetsGiveDifferentImages) {
    view.setActualAngles({20, 35, 50});
    std::vector<QImage> images;
    for (const core::CameraPreset p : {core::CameraPreset::Top, core::CameraPreset::Front,
                                       core::CameraPreset::Side, core::CameraPreset::Iso}) {
        view.applyPreset(p);
        images.push_back(shot(view));
    }
    for (std::size_t i = 0; i < images.size(); ++i) {
        for (std::size_t j = i + 1; j < images.size(); ++j) {
            EXPECT_GT(differingPixels(images[i], images[j]), 2000) << i << " vs " << j;
        }
    }
    // Orthographic differs from perspective for the same preset.
    view.setProjection(core::Projection::Orthographic);
    EXPECT_GT(differingPixels(images.back(), shot(view)), 500);
}

TEST_F(RobotViewTest, GhostAppearsOnlyWhenTheTargetDiffers) {
    view.setActualAngles({10, 20, 30});
    const QImage alone = shot(view);
    view.setTargetAngles(core::JointAngles(10, 20, 30));
    EXPECT_FALSE(view.scene().ghost);
    EXPECT_EQ(differingPixels(alone, shot(view)), 0);
    view.setTargetAngles(core::JointAngles(60, 0, 10));
    ASSERT_TRUE(view.scene().ghost);
    EXPECT_GT(differingPixels(alone, shot(view)), 300);
    view.setTargetAngles(std::nullopt);
    EXPECT_FALSE(view.scene().ghost);
    EXPECT_EQ(differingPixels(alone, shot(view)), 0);
}

TEST_F(RobotViewTest, TrailGrowsWithMotionIsBoundedAndClears) {
    view.setActualAngles({0, 0, 0});
    EXPECT_EQ(view.trailSize(), 1);
    for (int i = 1; i <= 40; ++i) {
        view.setActualAngles({i * 1.0, 20.0 - i * 0.5, i * 0.8});
    }
    EXPECT_EQ(view.trailSize(), 41);
    const QImage withTrail = shot(view);
    view.setShowTrail(false);
    EXPECT_GT(differingPixels(withTrail, shot(view)), 50);
    view.setShowTrail(true);
    // Standing still adds nothing.
    view.setActualAngles({40.0, 0.0, 32.0});
    EXPECT_EQ(view.trailSize(), 41);
    view.clearTrail();
    EXPECT_EQ(view.trailSize(), 0);
    for (int i = 0; i < RobotView::kMaxTrailPoints + 100; ++i) {
        view.setActualAngles({10.0 + (i % 2) * 5.0, 10, 10});
    }
    EXPECT_EQ(view.trailSize(), RobotView::kMaxTrailPoints);
}

TEST_F(RobotViewTest, EnvelopeOnDemandComputedOffTheGuiThread) {
    const QImage without = shot(view);
    QSignalSpy ready(&view, &RobotView::envelopeChanged);
    view.setShowEnvelope(true);
    // The outlines arrive through the event loop, not inside the call.
    EXPECT_TRUE(view.envelope().empty());
    ASSERT_EVENTUALLY(view.envelope().size() == 5u, 10000);
    EXPECT_EQ(ready.count(), 1);
    EXPECT_GT(differingPixels(without, shot(view)), 300);
    // A new geometry drops the old outlines at once and computes new ones.
    core::DeltaGeometry g = core::DeltaGeometry::labRobot();
    g.re = 300;
    const double zBefore = view.envelope().back().zMm;
    view.setKinematics(core::DeltaKinematics(g));
    EXPECT_TRUE(view.envelope().empty());
    ASSERT_EVENTUALLY(!view.envelope().empty(), 10000);
    EXPECT_LT(view.envelope().back().zMm, zBefore - 20);
}

TEST_F(RobotViewTest, EnvelopeOfAGeometryReplacedMidComputationIsNotShown) {
    view.setShowEnvelope(true);
    core::DeltaGeometry g = core::DeltaGeometry::labRobot();
    g.re = 300;
    view.setKinematics(core::DeltaKinematics(g)); // while the lab robot's outlines are computed
    ASSERT_EVENTUALLY(!view.envelope().empty(), 10000);
    const std::vector<core::WorkspaceOutline> expected =
        core::workspaceOutlines(core::DeltaKinematics(g));
    ASSERT_EQ(view.envelope().size(), expected.size());
    EXPECT_EQ(view.envelope().back().zMm, expected.back().zMm);
}

TEST_F(RobotViewTest, MouseOrbitsPansAndZooms) {
    view.applyPreset(core::CameraPreset::Front);
    const double yaw = view.camera().yawDeg();
    drag(view, Qt::LeftButton, {200, 200}, {250, 200});
    EXPECT_NEAR(view.camera().yawDeg(), yaw - 50 * 0.4, 1e-9);
    const Eigen::Vector3d target = view.camera().target();
    drag(view, Qt::RightButton, {200, 200}, {240, 200});
    EXPECT_LT(view.camera().target().x(), target.x() - 1); // the scene follows the cursor right
    const double distance = view.camera().distanceMm();
    QWheelEvent wheel(QPointF(200, 200), view.mapToGlobal(QPointF(200, 200)), QPoint(),
                      QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(&view, &wheel);
    EXPECT_LT(view.camera().distanceMm(), distance * 0.95);
}

TEST_F(RobotViewTest, FeedbackRepaintsAreCoalesced) {
    view.show();
    ASSERT_EVENTUALLY(view.paintCount() > 0, 2000);
    QTest::qWait(50);
    const int before = view.paintCount();
    // 200 pose changes in one go: a burst of feedback faster than any screen.
    for (int i = 0; i < 200; ++i) {
        view.setActualAngles({i * 0.2, 10, 20});
    }
    ASSERT_EVENTUALLY(view.paintCount() > before, 2000);
    QTest::qWait(4 * RobotView::kMinFramePeriodMs);
    EXPECT_LE(view.paintCount() - before, 3);
}

TEST(RobotViewWindowTest, FollowsTheEmbeddedRobot) {
    RobotSession session;
    ASSERT_TRUE(test::connectFastEmbedded(session, 2.0));
    RobotViewWindow window(session);
    window.resize(720, 600);
    window.show();
    RobotView& view = window.view();
    EXPECT_EQ(window.windowTitle(), QStringLiteral("Robot view"));
    EXPECT_EQ(view.scene().actual.anglesDeg, core::JointAngles::Zero());
    const QImage atRest = shot(view);

    const core::JointAngles target(30, 45, 15);
    // 10°/s: a move of 45° takes 4.5 s of robot time, 2.25 s here: some hundred feedback polls,
    // dozens even on a slow sanitizer build (at 20× real time a loaded one saw only two).
    ASSERT_TRUE(session.sendJointTarget(target, {10, 10, 10}).ok());
    // The ghost shows the target at once; the robot has not moved yet.
    ASSERT_TRUE(view.scene().ghost);
    EXPECT_EQ(view.scene().ghost->anglesDeg, target);
    // The drawn pose follows the actual angles to the target; the ghost then goes.
    ASSERT_EVENTUALLY((view.scene().actual.anglesDeg - target).cwiseAbs().maxCoeff() < 0.1, 10000);
    ASSERT_EVENTUALLY(!view.scene().ghost, 5000);
    EXPECT_GT(view.trailSize(), 3); // intermediate poses were drawn on the way
    EXPECT_GT(differingPixels(atRest, shot(view)), 500);

    // The effector coil comes back through the feedback and colours the platform.
    session.link().writeCoil(0, true);
    ASSERT_EVENTUALLY(view.effectorOn(), 5000);

    // The window's toggles reach the view.
    window.findChild<QCheckBox*>(QStringLiteral("envelopeCheck"))->setChecked(true);
    EXPECT_TRUE(view.showEnvelope());
    window.findChild<QToolButton*>(QStringLiteral("topButton"))->click();
    EXPECT_DOUBLE_EQ(view.camera().pitchDeg(), 90.0);
    window.findChild<QToolButton*>(QStringLiteral("clearTrailButton"))->click();
    EXPECT_EQ(view.trailSize(), 0);
    window.findChild<QToolButton*>(QStringLiteral("isoButton"))->click();

    // Documentation screenshot (scripts or a developer set the directory; tests never write).
    if (const char* dir = std::getenv("DELTALAB_SCREENSHOT_DIR")) {
        window.findChild<QCheckBox*>(QStringLiteral("envelopeCheck"))->setChecked(false);
        view.clearTrail();
        const core::JointAngles next(10, 60, 40);
        ASSERT_TRUE(session.sendJointTarget(next, {0, 0, 0}).ok());
        ASSERT_EVENTUALLY((view.scene().actual.anglesDeg - next).cwiseAbs().maxCoeff() < 0.1,
                          10000);
        // Half way through a slow move: the ghost shows where the robot is going.
        session.sendJointTarget({45, 20, 30}, {4, 4, 4});
        window.findChild<QCheckBox*>(QStringLiteral("envelopeCheck"))->setChecked(true);
        QTest::qWait(200);
        const QString path = QDir(QString::fromLocal8Bit(dir)).filePath("robot-view.png");
        EXPECT_TRUE(window.grab().save(path)) << path.toStdString();
    }
}

/// The toolbar is two rows: in a window of 400 px, a third of a laptop screen, no caption is
/// cut off ("Orthog", "Worksp" in one row).
TEST(RobotViewWindowTest, ToolbarCaptionsAreWholeInANarrowWindow) {
    RobotSession session;
    RobotViewWindow window(session);
    window.resize(400, 360);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    EXPECT_LE(window.minimumSizeHint().width(), 400);
    EXPECT_EQ(test::cutOffCaptions(&window).join(QStringLiteral("; ")).toStdString(), "");
    EXPECT_TRUE(window.findChild<QCheckBox*>(QStringLiteral("orthoCheck"))->isVisible());
}

} // namespace
} // namespace deltalab::app
