#pragma once

/// RobotView: the 3D drawing of the delta robot, painted with QPainter (no OpenGL, so it works
/// on the offscreen platform, in VMs and over remote desktop). It projects the pure scene of
/// core::RobotSceneBuilder (base, motors, upper arms, parallelogram forearms, effector) with a
/// core::OrbitCamera and paints it back to front (painter's algorithm on each part's mean
/// depth), with a translucent ghost of the target pose, the work cell (core::cellView: the
/// table, bins, the belt with its moving stripes and photo-eye, the parts where the robot
/// reports them, a held part with the effector, a marker where the robot collided), a bounded
/// trail of the effector path and, on demand, outlines of a few workspace z slices.
///
/// Mouse: left-drag orbits, right- or middle-drag pans, the wheel zooms, a double click frames
/// the robot again. It knows no RobotSession: RobotViewWindow feeds it from the link.
///
/// Repaints are coalesced: pose changes schedule at most one update() per kMinFramePeriodMs
/// (≈ 60 Hz), whatever the feedback rate. GUI thread only.

#include <deque>
#include <optional>
#include <vector>

#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QPoint>
#include <QTimer>
#include <QWidget>

#include <deltalab/core/delta_kinematics.h>
#include <deltalab/core/orbit_camera.h>
#include <deltalab/core/robot_scene.h>
#include <deltalab/sim/robot_parameters.h>

class QPainter;

namespace deltalab::app {

class RobotView : public QWidget {
    Q_OBJECT
public:
    /// At most one scheduled repaint per this period [ms] (≈ 60 Hz).
    static constexpr int kMinFramePeriodMs = 16;
    /// The trail keeps this many effector positions, oldest dropped first.
    static constexpr int kMaxTrailPoints = 2000;
    /// A new trail point needs the effector to have moved this far [mm].
    static constexpr double kTrailStepMm = 0.5;

    explicit RobotView(QWidget* parent = nullptr);

    /// A new geometry: rebuilds the scene, drops the trail and the envelope, frames the robot.
    void setKinematics(const core::DeltaKinematics& kinematics);
    const core::DeltaKinematics& kinematics() const { return m_builder.kinematics(); }

    /// The robot's actual motor angles [deg]; extends the trail.
    void setActualAngles(const core::JointAngles& anglesDeg);
    /// The commanded pose [deg], drawn as a ghost while it differs from the actual one.
    void setTargetAngles(const std::optional<core::JointAngles>& anglesDeg);
    void setEffectorOn(bool on);
    /// The effector sensor sees an object (the nearest table object is highlighted).
    void setSensor(bool on);
    /// The parts where the scene starts them (drawn until setCellState() says where they are).
    void setTableObjects(const std::vector<sim::TableObject>& objects);
    /// The cell's layout (table, bins, belt) [mm]; reframes the view when its lowest surface
    /// moved.
    void setCellScene(const core::CellScene& scene);
    /// The cell's live state: the parts where the robot reports them (a held part is drawn at
    /// the effector, keeping its offset from it), how far the belt has run, the photo-eye, the
    /// collision marker.
    void setCellState(const core::CellLiveState& state);
    /// How far the belt has run [mm] (its stripes move with it).
    void setBeltTravel(double mm);
    /// The photo-eye sees a part.
    void setPhotoEyeLit(bool lit);
    /// What the cell looks like now, as drawn (held parts at the effector).
    core::CellView cellView() const;

    const core::RobotScene& scene() const { return m_scene; }
    bool effectorOn() const { return m_effectorOn; }

    /// Shows the outlines of a few workspace slices; they are computed off the GUI thread the
    /// first time they are shown for a geometry, and drawn when envelopeChanged() says so.
    void setShowEnvelope(bool show);
    bool showEnvelope() const { return m_showEnvelope; }
    /// The current geometry's slice outlines; empty until computed.
    const std::vector<core::WorkspaceOutline>& envelope() const { return m_envelope; }

    void setShowTrail(bool show);
    bool showTrail() const { return m_showTrail; }
    void clearTrail();
    int trailSize() const { return static_cast<int>(m_trail.size()); }

    /// The camera; changing it through setCamera() repaints.
    const core::OrbitCamera& camera() const { return m_camera; }
    void setCamera(const core::OrbitCamera& camera);
    /// The preset's view direction, framed on the robot's reach.
    void applyPreset(core::CameraPreset preset);
    void setProjection(core::Projection projection);

    /// Paints the whole view into `painter` for a viewport of `size` (paintEvent's body; also
    /// the frame-time benchmark's unit of work).
    void paintScene(QPainter& painter, const QSize& size) const;
    /// Repaints done so far (paintEvent calls), for tests and the benchmark.
    int paintCount() const { return m_paintCount; }

    QSize sizeHint() const override { return {560, 480}; }
    QSize minimumSizeHint() const override { return {200, 160}; }

signals:
    void cameraChanged();
    /// envelope() now holds the outlines of the current geometry.
    void envelopeChanged();

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

private:
    void rebuildScene();
    void scheduleRepaint();
    /// Centre and radius of a sphere around the robot's reach and table [mm].
    void frameRobot();
    double floorZ() const;

    core::RobotSceneBuilder m_builder{core::DeltaKinematics{}};
    core::RobotScene m_scene;
    core::JointAngles m_actualDeg = core::JointAngles::Zero();
    std::optional<core::JointAngles> m_targetDeg;
    bool m_effectorOn = false;
    bool m_sensor = false;
    std::vector<sim::TableObject> m_objects;
    core::CellScene m_cellScene;
    core::CellLiveState m_cellState;
    /// Held parts' top − the effector when their place was reported (x, y only) [mm].
    std::vector<Eigen::Vector3d> m_heldOffsets;

    struct EnvelopeResult {
        core::DeltaGeometry geometry;
        std::vector<core::WorkspaceOutline> outlines;
    };
    void requestEnvelope();
    void onEnvelopeFinished();

    bool m_showEnvelope = false;
    bool m_envelopeValid = false;
    std::vector<core::WorkspaceOutline> m_envelope;
    QFutureWatcher<EnvelopeResult> m_envelopeWatcher;
    bool m_envelopeAgain = false; ///< the geometry changed while outlines were being computed
    bool m_showTrail = true;
    std::deque<Eigen::Vector3d> m_trail;

    core::OrbitCamera m_camera;
    core::CameraPreset m_preset = core::CameraPreset::Iso;
    QTimer m_repaintTimer;
    QElapsedTimer m_sincePaint; ///< since the last paintEvent
    Qt::MouseButton m_dragButton = Qt::NoButton;
    QPoint m_lastMouse;
    int m_paintCount = 0;
};

} // namespace deltalab::app
