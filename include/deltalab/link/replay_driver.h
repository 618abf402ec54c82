#pragma once

/// ReplayDriver: runs core's ReplayEngine over a RobotLink. It is the engine's RobotPort and
/// feeds it the link's events (accepted, refused, reached, link lost / restored), and it adds
/// what a state machine without clocks cannot have: a per-point timeout.
///
/// Its targets go through a MotionControl (the session's, or one of its own): a replay owns
/// the robot from start() to its end, and the link's sequence numbers are the MotionControl's,
/// mapped back to the engine's, so no other source's move can be taken for one of its points.
///
/// Threading: lives in the RobotLink's thread (the GUI thread or deltactl's main); everything
/// is driven by the link's queued signals and a QTimer. Never blocks.

#include <map>
#include <memory>

#include <QObject>
#include <QTimer>

#include <deltalab/core/replay_engine.h>
#include <deltalab/link/motion_control.h>
#include <deltalab/link/robot_link.h>

namespace deltalab::link {

class ReplayDriver : public QObject, private core::RobotPort {
    Q_OBJECT
public:
    /// Moves the robot through `motion`, which must outlive the driver (a pendant's session).
    explicit ReplayDriver(MotionControl& motion, QObject* parent = nullptr);
    /// The only source on `link` (deltactl, tests): the driver keeps a MotionControl of its own.
    explicit ReplayDriver(RobotLink& link, QObject* parent = nullptr);
    ~ReplayDriver() override;

    /// Validates the whole list against `kinematics` and, only if every row passes, starts
    /// sending; Busy (nothing sent) while another source moves the robot. Sequence numbers
    /// continue after the robot's last completed move, so a reached flag from before this
    /// replay can never be mistaken for one of its points.
    core::ReplayResult start(const core::PointList& points, const core::DeltaKinematics& kinematics,
                             core::ReplayOptions options = {});
    core::ReplayResult pause() { return m_engine.pause(); }
    core::ReplayResult resume() { return m_engine.resume(); }
    /// Stops the list, and the robot where it is (HOLD) when a point was on its way.
    core::ReplayResult stop();

    /// A point not reached this long after it was sent stops the replay [ms]; 0 = no limit.
    /// The same limit applies to a lost link: the replay waits this long after the drop for the
    /// link to come back (the wait for the point starts again when it is resent).
    void setPointTimeout(int milliseconds) { m_pointTimeoutMs = milliseconds; }

    const core::ReplayEngine& engine() const { return m_engine; }
    const MotionControl& motion() const { return m_motion; }

signals:
    /// Every engine event (progress lines, state changes), in order.
    void replayEvent(const deltalab::core::ReplayEvent& event);
    /// The replay ended: Finished (ok), Stopped, Failed or timed out, with one sentence why.
    void replayEnded(bool ok, const QString& message);

private:
    void sendJointTarget(const core::JointAngles& targetDeg, const Eigen::Vector3d& speedsDegPerS,
                         std::uint16_t sequence) override;
    void onEngineEvent(const core::ReplayEvent& event);
    void onLinkStateChanged(LinkState state);
    void onPointTimeout();
    /// The engine's sequence of a link sequence; 0 when it is not one of this replay's.
    std::uint16_t engineSequence(quint16 linkSequence) const;

    std::unique_ptr<MotionControl> m_ownMotion; ///< when constructed on a bare RobotLink
    MotionControl& m_motion;
    RobotLink& m_link;
    SequenceTranslation m_sequences; ///< link → engine, this replay's targets
    core::ReplayEngine m_engine;
    QTimer m_pointTimer;
    int m_pointTimeoutMs = 0;
    bool m_linkUp = false;
    bool m_timedOut = false;
    std::size_t m_linkLostRow = 0; ///< the row the replay was at when the link dropped
};

} // namespace deltalab::link

Q_DECLARE_METATYPE(deltalab::core::ReplayEvent)
