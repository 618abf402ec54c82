#pragma once

/// RobotSession: what every pendant window shares — the link to the robot, the embedded
/// virtual robot, the kinematics of the current geometry, the point table and the replay.
/// Passed to each window's constructor; there are no globals (docs/design.md §2.2 rule 8).
///
/// Threading: lives in the GUI thread. The RobotLink runs its Modbus client in its own thread;
/// the embedded VirtualRobotServer runs in another (m_simThread) and is only ever reached with
/// queued calls. Nothing here blocks.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <QObject>
#include <QThread>

#include <deltalab/app/cell_monitor.h>
#include <deltalab/core/delta_kinematics.h>
#include <deltalab/link/motion_control.h>
#include <deltalab/link/replay_driver.h>
#include <deltalab/link/robot_link.h>
#include <deltalab/sim/sim_config.h>

namespace deltalab::sim {
class VirtualRobotServer;
}

namespace deltalab::app {

class PointTableModel;

class RobotSession : public QObject {
    Q_OBJECT
public:
    explicit RobotSession(QObject* parent = nullptr);
    ~RobotSession() override;

    // ---- the robot ----
    /// Starts the embedded virtual robot (its own thread, 127.0.0.1, a free port) if it is
    /// not running, and connects the link to it once it listens.
    void connectEmbedded(const link::LinkSettings& base = {});
    /// Connects to an external robot; the embedded one is stopped.
    void connectExternal(const link::LinkSettings& settings);
    void disconnectRobot();
    /// The configuration the embedded robot starts with (default: the lab robot, real time,
    /// 127.0.0.1, a free port). Takes effect at the next start of the embedded robot; tests use
    /// it to run the physics faster than real time.
    void setEmbeddedConfig(const sim::SimConfig& config);
    /// The configuration the embedded robot (re)starts with — a copy kept here in the GUI
    /// thread, so windows can show its table objects without reaching into the sim thread.
    const sim::SimConfig& embeddedConfig() const { return m_embeddedConfig; }
    bool usingEmbedded() const { return m_usingEmbedded; }
    /// Port of the embedded robot, 0 until it listens.
    quint16 embeddedPort() const { return m_embeddedPort; }
    /// The embedded robot (lives in its own thread: reach it with queued calls only). Windows
    /// use the embedded-robot calls below instead.
    sim::VirtualRobotServer* embeddedServer() const { return m_embedded; }
    bool hasEmbeddedRobot() const { return m_embedded != nullptr; }

    // ---- the embedded robot's own panel (thread-safe: each call is posted into the robot's
    // thread, and its answer comes back as embeddedRequestFinished in the GUI thread) ----
    /// Sets parameters of the embedded robot by holding-register address with the instructor's
    /// rights (its model faults, which Modbus cannot change), with the checks of a Modbus
    /// write, all or nothing. Returns the request id, or 0 (and no signal) when there is no
    /// embedded robot.
    quint64 setEmbeddedValues(const std::vector<std::pair<std::uint16_t, double>>& values);
    /// Puts the embedded robot in the work cell `preset` (sim::scenePresetNames(), or "" for
    /// the default cell): its layout and parts replace the robot's, which starts the cell
    /// afresh; embeddedConfig() takes them at once (so a robot started later has them too)
    /// and embeddedSceneChanged says so. Returns the request id, or 0 (and no
    /// embeddedRequestFinished) when there is no embedded robot running, and 0 with nothing
    /// changed for an unknown name.
    quint64 setEmbeddedScene(const QString& preset);
    /// The name setEmbeddedScene() last took ("" for the default cell).
    const QString& embeddedScene() const { return m_embeddedScene; }
    /// The embedded robot's belt runs at `speedMmPerS` and a part arrives every
    /// `partIntervalS` of running: its cell, changed so, starts afresh, as setEmbeddedScene()
    /// does. Returns the request id, or 0 when there is no embedded robot running or its
    /// scene has no belt; the robot refuses values out of range (embeddedRequestFinished).
    quint64 setEmbeddedBelt(double speedMmPerS, double partIntervalS);

    link::RobotLink& link() { return m_link; }
    /// The one owner of motion: every target of every window goes through it, and it says who
    /// moves the robot (motionOwnerChanged) so windows can disable what may not move it now.
    link::MotionControl& motion() { return m_motion; }
    link::ReplayDriver& replay() { return m_replay; }
    /// The work cell of the robot on the link (read while it has one).
    CellMonitor& cell() { return m_cell; }
    /// The cell's layout as far as the pendant knows it: the embedded robot's scene; an
    /// external robot's is unknown (its registers tell only its parts), so an empty cell.
    core::CellScene knownCellScene() const;
    PointTableModel& points() { return *m_points; }

    // ---- kinematics ----
    const core::DeltaKinematics& kinematics() const { return m_kinematics; }
    const core::DeltaGeometry& geometry() const { return m_kinematics.geometry(); }
    /// Applies a validated geometry (the caller checked it): FK/IK, the table's x,y,z.
    void setGeometry(const core::DeltaGeometry& geometry);

    // ---- targets: validated here, so an unreachable pose is never sent ----
    // They are jog targets (link::MotionSource::Jog): while a replay or a program moves the
    // robot they are refused with targetRejected and jogRefusal() says why.
    /// Why a jog may not move the robot now ("The replay is moving the robot"); empty when it
    /// may.
    QString jogRefusal() const { return m_motion.refusal(link::MotionSource::Jog); }
    /// Why a window should not send a target now: jogRefusal(), or the link is not connected
    /// (the link would drop the target unsent); empty when it may. The send calls below check
    /// only jogRefusal(): without a link they still make the target the last one (the
    /// Position window's Add takes it as the pose), so a window that must not pretend checks
    /// this first.
    QString targetRefusal() const;
    /// Sends θ [deg] when FK succeeds and a jog may move the robot; returns the FK result
    /// either way (check jogRefusal() first to tell a refused jog from a sent one).
    core::FkResult sendJointTarget(const core::JointAngles& anglesDeg,
                                   const Eigen::Vector3d& speedsDegPerS);
    /// Sends the IK solution of p [mm] when it exists and a jog may move the robot; returns
    /// the IK result either way.
    core::IkResult sendWorldTarget(const core::Position& positionMm,
                                   const Eigen::Vector3d& speedsDegPerS);
    /// The last target that passed validation and was sent [deg]; on connect and when a replay
    /// or a program ends, the pose the robot holds (RobotFeedback::poseDeg()), so that a jog
    /// starts where the robot is.
    const core::JointAngles& lastTarget() const { return m_lastTarget; }

    /// HOLD (the main window's button and Esc): stops the replay or the program that moves the
    /// robot and halts the robot where it is (link::MotionControl::hold()). The next jog
    /// starts where it stopped. False (nothing sent) when not connected.
    bool hold();

signals:
    void geometryChanged(const deltalab::core::DeltaGeometry& geometry);
    /// A target passed validation and went to the link.
    void targetSent(const deltalab::core::JointAngles& anglesDeg, quint16 sequence);
    /// lastTarget() became the pose the robot holds (nothing was sent): on connect, and when a
    /// replay or a program hands the robot back.
    void lastTargetAdopted(const deltalab::core::JointAngles& anglesDeg);
    /// hold() went out (`how`: "HOLD" or the pose sent as the target), or could not.
    void holdSent(bool ok, const QString& how);
    /// A target was refused before sending; `reason` is one sentence.
    void targetRejected(const QString& reason);
    void embeddedListening(quint16 port);
    /// embeddedConfig()'s cell (layout and parts) changed: setEmbeddedScene().
    void embeddedSceneChanged();
    /// An embedded-robot call finished: `error` is empty when it was done, else why not.
    void embeddedRequestFinished(quint64 requestId, const QString& error);
    void errorOccurred(const QString& message);

private:
    /// Sends a jog target, unless it is `unreachable` (then, as when the motion owner refuses
    /// it, targetRejected says why).
    void sendJog(const core::JointAngles& anglesDeg, const Eigen::Vector3d& speedsDegPerS,
                 const std::optional<std::string>& unreachable);
    /// Runs `task` in the embedded robot's thread and queues its answer ("" = done) back as
    /// embeddedRequestFinished; returns the request id, 0 without an embedded robot.
    quint64 postToEmbedded(std::function<std::string(sim::VirtualRobotServer&)> task);
    /// embeddedConfig() and the embedded robot take `scene` and `parts`: the one way a cell
    /// changes.
    quint64 applyEmbeddedCell(const core::CellScene& scene,
                              const std::vector<sim::TableObject>& parts);
    void startEmbeddedServer();
    void stopEmbeddedServer();

    link::RobotLink m_link;
    link::MotionControl m_motion{m_link};
    link::ReplayDriver m_replay{m_motion};
    CellMonitor m_cell{m_link};
    core::DeltaKinematics m_kinematics;
    PointTableModel* m_points = nullptr;
    /// The robot's own pose becomes the last target (and the last one it took): on connect,
    /// after a HOLD, when a replay or program hands the robot back, after a refusal, after
    /// local control.
    void adoptPose(const core::JointAngles& anglesDeg);

    core::JointAngles m_lastTarget = core::JointAngles::Zero();
    quint16 m_lastTargetSequence = 0; ///< the move m_lastTarget went out as
    /// The last jog target the robot acknowledged (or the pose adopted on connect).
    std::optional<core::JointAngles> m_acceptedTarget;
    bool m_adoptAfterHold = false; ///< a HOLD went out: adopt the pose it stops at
    /// The robot was under local control: adopt the pose it rests at once that ends.
    bool m_adoptAfterLocalControl = false;

    QThread m_simThread;
    sim::VirtualRobotServer* m_embedded = nullptr; ///< lives in m_simThread
    quint16 m_embeddedPort = 0;
    sim::SimConfig m_embeddedConfig = sim::SimConfig::labDefaults();
    QString m_embeddedScene;
    bool m_usingEmbedded = false;
    link::LinkSettings m_embeddedSettings;
    quint64 m_nextEmbeddedRequest = 1;
};

} // namespace deltalab::app
