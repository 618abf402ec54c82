#pragma once

/// ProgramDriver: runs core's TP ProgramRunner (docs/design.md §7) over a RobotLink, as
/// ReplayDriver runs the ReplayEngine. It is the runner's ProgramRobotPort — joint targets go to
/// RobotLink::sendJointTarget, RO/DO to RobotLink::writeCoil at the addresses of
/// core::regs, signals and the current pose come from RobotLink::lastFeedback() — and it feeds
/// the runner the link's events (accepted, refused, reached by sequence; link lost / restored
/// from stateChanged; coilWritten for the outputs). While a program is active a QTimer calls the
/// runner's step function every tickInterval with a QElapsedTimer clock, and every answer of
/// the robot (reached, an output acknowledged, new feedback) calls it at once, so the next
/// command goes out right after the answer that allows it. It adds what a step function
/// without a robot cannot have: a motion timeout (a target not reached in time stops the
/// program). The robot gets outputs and targets in program order (the link keeps the order
/// of its commands), and the program ends at END only once the robot acknowledged every
/// output; against the original register block only RO[1] and RI[1] exist (signalProblem).
///
/// Motion goes through a MotionControl (the session's, or one of its own): a program owns the
/// robot from start() to its end, and start() is refused (Busy) while another source moves it.
/// Sequence numbers: the runner numbers its targets from 1 in every driver; the link gets the
/// MotionControl's numbers, which continue after the robot's last completed move, mapped back
/// to the runner's, so a reached flag from before this program, or of another source, is never
/// mistaken for one of its moves.
///
/// A collision (status bit 6, after a target of this run was accepted: the bit from an earlier
/// collision clears with the next accepted target) ends the program at its line with what was
/// hit, read from the cell block ("line 9: the robot stopped: effector hit the table at
/// z = -290.0 mm").
///
/// abort() (or a motion timeout, or a run-time error) also stops the robot where it is, with
/// HOLD (MotionControl::hold()), so an aborted long move does not carry on to its end; a HOLD
/// from anywhere aborts the program.
///
/// Threading: lives in the RobotLink's thread (the GUI thread or deltactl's main); everything
/// is driven by the link's queued signals and the tick timer. Never blocks.

#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>

#include <deltalab/core/delta_kinematics.h>
#include <deltalab/core/program_runner.h>
#include <deltalab/link/motion_control.h>
#include <deltalab/link/robot_link.h>

namespace deltalab::link {

class ProgramDriver : public QObject, private core::ProgramRobotPort {
    Q_OBJECT
public:
    /// How the last run ended.
    enum class EndReason {
        None,         ///< not ended (never started, or still active)
        Finished,     ///< END or the last line of the main program
        Aborted,      ///< abort() or ABORT
        ProgramError, ///< a run-time error of the program (unreachable, untaught, wait timeout,
                      ///< a target the robot refused)
        LinkLost,     ///< the link dropped while the program was active
        Timeout,      ///< a target not reached within the motion timeout
        Collision,    ///< the robot stopped at a collision with the work cell (status bit 6)
    };

    /// Moves the robot through `motion`, which must outlive the driver (a pendant's session).
    /// `kinematics` and `options` are the runner's.
    ProgramDriver(MotionControl& motion, const core::DeltaKinematics& kinematics,
                  core::tp::RunnerOptions options = {}, QObject* parent = nullptr);
    /// The only source on `link` (deltactl, tests): the driver keeps a MotionControl of its own.
    ProgramDriver(RobotLink& link, const core::DeltaKinematics& kinematics,
                  core::tp::RunnerOptions options = {}, QObject* parent = nullptr);
    ~ProgramDriver() override;

    /// Replaces the runner's kinematics (a new geometry) while no program is active; the R[]
    /// and PR[] registers are kept. False while active.
    bool setKinematics(const core::DeltaKinematics& kinematics);

    /// Starts `program` (checked by the caller with TpChecker); P[n] from its /POS or `points`.
    /// With `startPaused` it stops before the first statement (then step() or resume()).
    core::tp::RunResult start(const core::tp::Program& program, const core::PointList& points,
                              core::tp::ProgramLoader loader = {}, bool startPaused = false);
    core::tp::RunResult pause() { return m_runner->pause(); }
    core::tp::RunResult resume();
    core::tp::RunResult step();
    core::tp::RunResult abort();
    /// OVERRIDE [%] (1…100) for the moves started afterwards.
    void setOverride(int percent) { m_runner->setOverride(percent); }

    /// A target not reached this long after it was sent stops the program [ms]; 0 = no limit.
    void setMotionTimeout(int milliseconds) { m_motionTimeoutMs = milliseconds; }
    /// Period of the runner's step function while active [ms] (default 10).
    void setTickInterval(int milliseconds) { m_tick.setInterval(milliseconds); }

    const core::tp::ProgramRunner& runner() const { return *m_runner; }
    EndReason endReason() const { return m_endReason; }
    /// The line of the statement running or next to run (1-based file line; 0 = none).
    int currentLine() const { return static_cast<int>(m_runner->currentPosition().line); }

signals:
    /// A statement began at this 1-based file line (of runner().currentProgram()).
    void lineChanged(int line);
    /// Every runner event, in order.
    void programEvent(const deltalab::core::tp::RunEvent& event);
    /// Running ↔ Paused changes as well as the end (after `finished`).
    void stateChanged(deltalab::core::tp::RunState state);
    /// The program ended: ok at END; otherwise one sentence with the line ("line 8: link
    /// lost", "line 4: position not reachable …", "aborted at line 3").
    void finished(bool ok, const QString& message);

private:
    // core::ProgramRobotPort
    void sendJointTarget(const core::JointAngles& targetDeg, const Eigen::Vector3d& speedsDegPerS,
                         std::uint16_t sequence) override;
    void setOutput(core::IoSignal signal, int index, bool on, std::uint32_t write) override;
    std::optional<std::string> signalProblem(core::IoSignal signal, int index) const override;
    bool readSignal(core::IoSignal signal, int index) const override;
    core::JointAngles currentAngles() const override;

    void makeRunner(const core::DeltaKinematics& kinematics);
    void onRunnerEvent(const core::tp::RunEvent& event);
    void onTick();
    /// onTick() now, while a program is active.
    void tickNow();
    void onLinkStateChanged(LinkState state);
    void onMotionTimeout();
    /// Feedback while active: ends the program at a collision, else lets the runner go on.
    void onFeedback(const RobotFeedback& feedback);
    /// The cell block's collision registers (kind, by part, x, y, z), read after a collision.
    void onCollisionRead(const QVector<quint16>& values, bool ok, const QString& error);
    void holdRobot();
    void end(EndReason reason, bool ok, const QString& message);
    /// The runner's sequence for a link sequence; 0 when it is not one of this run's.
    std::uint16_t runnerSequence(quint16 linkSequence) const;
    static int coilAddress(core::IoSignal signal, int index);

    std::unique_ptr<MotionControl> m_ownMotion; ///< when constructed on a bare RobotLink
    MotionControl& m_motion;
    RobotLink& m_link;
    core::tp::RunnerOptions m_options;
    std::unique_ptr<core::tp::ProgramRunner> m_runner;
    QTimer m_tick;
    QTimer m_motionTimer;
    QElapsedTimer m_clock;
    int m_motionTimeoutMs = 0;
    bool m_linkUp = false;
    bool m_moving = false;         ///< a target was sent and not yet reached
    bool m_targetAccepted = false; ///< the robot accepted a target of this run
    quint64 m_collisionRead = 0;   ///< request id of the collision registers' read, 0 = none
    EndReason m_endReason = EndReason::None;
    EndReason m_pendingReason = EndReason::None; ///< why the driver itself stopped the runner
    QString m_pendingMessage;
    quint16 m_lastLinkSequence = 0;  ///< of the target in flight
    SequenceTranslation m_sequences; ///< link → runner, recent targets only
    /// The last write of a coil, until the robot answered it.
    struct WrittenCoil {
        bool on = false;
        quint64 requestId = 0;
    };
    std::map<int, WrittenCoil> m_writtenCoils;       ///< coil address → its last write
    std::map<quint64, std::uint32_t> m_outputWrites; ///< link request id → the runner's write
    core::JointAngles m_commanded = core::JointAngles::Zero(); ///< last target sent [deg]
};

} // namespace deltalab::link

Q_DECLARE_METATYPE(deltalab::core::tp::RunEvent)
Q_DECLARE_METATYPE(deltalab::core::tp::RunState)
