#pragma once

/// RobotLink: the Modbus TCP client of the robot, event-driven, in its own thread.
///
/// Threading: a RobotLink lives in the thread that creates it (the GUI thread, or deltactl's
/// main thread) and never blocks it. It owns a QThread running a worker that owns the
/// QModbusTcpClient, created inside that thread (QModbus objects must be used from their own
/// thread). Every public method posts a queued call to the worker and returns at once; every
/// signal is emitted by the worker and delivered queued in the RobotLink's thread. The cached
/// getters (state(), lastFeedback()) are updated from those signals, so they are read and
/// written only in the RobotLink's thread.
///
/// LinkThread::Caller runs the worker in the RobotLink's own thread instead, for a program
/// whose thread does nothing but drive the link (deltactl): the calls and signals stay queued,
/// so the order of events is the same, but no reply waits for another thread to be scheduled.
/// The worker never blocks, so this is safe in any event loop; a GUI keeps the default
/// (LinkThread::Own), so that a busy window never delays the link's replies and timers.
///
/// Behaviour (docs/design.md §4, §9): at most one request in flight; commands (targets, coil and
/// register writes, register reads) reach the wire in the order they were issued, and only a
/// target issued directly after another one not yet sent replaces it (jogging: latest wins);
/// feedback polled on a timer; on connect it detects whether the server has the DeltaLab
/// extension or only the original block and works with both; "position reached" is trusted
/// only from a read sent after the target was acknowledged that also shows the move's
/// sequence number completed (extension), or from a coil read sent a settle delay after the
/// acknowledgement (original block). Timeouts and retries are set explicitly, a watchdog
/// abandons replies that never finish, and the link reconnects with backoff after a drop or
/// repeated timeouts. A target pending when the link drops is discarded, and so is one that
/// arrives while the link is not Connected: whoever sent it (the replay engine) learns of the
/// drop from stateChanged and decides whether to send it again. A target answered with
/// exception 04 (server device failure) or 06 (server busy) was not taken, and says nothing
/// about the target: the link sends it again a poll interval later (unless a newer one replaced
/// it); only other exceptions (03: outside limits…) are reported as targetRefused.

#include <Eigen/Core>
#include <QObject>
#include <QPointer>
#include <QThread>

#include <deltalab/link/link_types.h>

namespace deltalab::link {

class RobotLinkWorker;

/// Where a RobotLink's worker runs (see the threading note above).
enum class LinkThread {
    Own,    ///< a thread of its own (the default: the pendant)
    Caller, ///< the thread that creates the RobotLink (deltactl)
};

class RobotLink : public QObject {
    Q_OBJECT
public:
    explicit RobotLink(QObject* parent = nullptr);
    explicit RobotLink(LinkThread thread, QObject* parent = nullptr);
    ~RobotLink() override;

    /// Connects (or re-connects with new settings). Progress arrives as stateChanged.
    void connectTo(const LinkSettings& settings);
    /// Closes the connection and stops reconnecting.
    void disconnectFrom();

    /// Commands a joint move: target θ [deg], joint speed limits [deg/s] (0 = robot default),
    /// sequence number. A `replaceable` target (a jog step) replaces the replaceable target
    /// issued just before it if that one is not yet sent and nothing was issued in between
    /// (jogging: latest wins); any other target (a replay's point, a program's move) always
    /// reaches the robot, in its place. A pendant's windows do not call this: their targets go
    /// through the session's MotionControl, which numbers them and lends the robot to one
    /// source at a time.
    void sendJointTarget(const core::JointAngles& targetDeg, const Eigen::Vector3d& speedsDegPerS,
                         quint16 sequence, bool replaceable = false);
    /// Speed override [%] (1–100) written with every following move.
    void setOverride(int percent);
    /// Writes one coil (effector, RO, DO): address from core::regs. Goes to the robot in its
    /// place among the targets and register writes issued before and after it, and is never
    /// merged with another write. Returns the request id that coilWritten will carry; the
    /// answer always comes (ok = false when not Connected or lost with the connection).
    quint64 writeCoil(int address, bool on);
    /// Feedback poll period [ms].
    void setPollInterval(int milliseconds);
    /// Reads `count` (1–125) holding registers from `address` (FC03), e.g. the virtual robot's
    /// parameter block (core::regs::kParGeometry…). Queued behind targets and coil writes, ahead
    /// of the next poll; never retried. Returns the request id that holdingRegistersRead will
    /// carry. The answer always comes, as a signal: a read asked for while not Connected, or
    /// lost with the connection, reports ok = false. The raw registers are returned: decode
    /// floats with core::regs::decodeFloat and settings().wordOrder.
    quint64 readHoldingRegisters(int address, int count);
    /// The same for `count` (1–125) input registers (FC04), e.g. the work cell's counters
    /// (core::regs::kInputPlaced…); answered by inputRegistersRead.
    quint64 readInputRegisters(int address, int count);
    /// Writes `values` (1–123 registers) from `address`: FC06 for one register, FC16 for more
    /// (QModbusClient picks by count), e.g. the virtual robot's parameters (core::regs::kParPid…;
    /// floats encoded with core::regs::encodeFloat and settings().wordOrder, whole floats only).
    /// Queued behind targets and coil writes, ahead of readHoldingRegisters() asked for later
    /// and of the next poll; never retried (a write that timed out may have landed: the caller
    /// reads back and decides). Returns the request id that holdingRegistersWritten will carry;
    /// the answer always comes, ok = false when not Connected or lost with the connection.
    quint64 writeHoldingRegisters(int address, const QVector<quint16>& values);

    /// How hold() stops the robot.
    enum class HoldMethod {
        None,       ///< nothing sent: not Connected, or the robot's pose is not known yet
        Coil,       ///< the HOLD coil (core::regs::kCoilHold, map version 2)
        PoseTarget, ///< the pose the robot reports, sent as its target (sequence 0)
    };
    /// HOLD: stops the robot where it is (docs/register-map.md, coil 10). On map version 2 it
    /// writes the HOLD coil, which the robot obeys at once (it brakes at its acceleration limits
    /// and holds; "reached" stays 0 until the next target). On map version 1 and the original
    /// block, which have no such coil, it sends the pose the robot reports as the target: the
    /// actual angles on version 1; on the original block, which reports none, the target the
    /// robot holds. It goes to the wire in its place after what was issued before it. Every
    /// call that returns other than None is answered by one holdDone().
    HoldMethod hold();

    LinkState state() const { return m_state; }
    QString stateReason() const { return m_stateReason; }
    MapSupport mapSupport() const { return m_support; }
    const RobotFeedback& lastFeedback() const { return m_feedback; }
    /// The last errorOccurred message (empty before the first since connectTo()).
    QString lastError() const { return m_lastError; }
    const LinkSettings& settings() const { return m_settings; }

signals:
    void stateChanged(deltalab::link::LinkState state, const QString& reason);
    void mapDetected(deltalab::link::MapSupport support);
    void feedbackReceived(const deltalab::link::RobotFeedback& feedback);
    void targetAccepted(quint16 sequence);
    /// The server answered the target with a Modbus exception (e.g. 03: outside limits); never
    /// for 04 or 06, which the link answers by sending the target again.
    void targetRefused(quint16 sequence, int exceptionCode, const QString& reason);
    void positionReached(quint16 sequence);
    /// The answer to writeCoil(): acknowledged by the robot (ok), or refused / lost with a
    /// one-line `error`.
    void coilWritten(int address, bool on, bool ok, const QString& error, quint64 requestId);
    /// The answer to readHoldingRegisters(): `values` has the requested count when ok, and is
    /// empty with a one-line `error` (exception, timeout, not connected) otherwise.
    void holdingRegistersRead(quint64 requestId, const QVector<quint16>& values, bool ok,
                              const QString& error);
    /// The answer to readInputRegisters(), as holdingRegistersRead.
    void inputRegistersRead(quint64 requestId, const QVector<quint16>& values, bool ok,
                            const QString& error);
    /// The answer to writeHoldingRegisters(): ok, or the Modbus exception code (0 for none:
    /// timeout, not connected) and a one-line `error`.
    void holdingRegistersWritten(quint64 requestId, bool ok, int exceptionCode,
                                 const QString& error);
    /// The answer to hold(): the robot acknowledged the HOLD coil or the pose target (ok), or
    /// refused it / the link lost it, with a one-line `error`.
    void holdDone(bool ok, const QString& error);
    void trafficLogged(const deltalab::link::TrafficEntry& entry);
    /// What the robot answered when it went wrong, in one sentence: "unit 7 does not answer
    /// (exception 0B, gateway target failed to respond)", "the robot answered exception 04
    /// (server device failure) to the move (holding 0–13)", "malformed reply to …", "no reply
    /// to … within 500 ms". Emitted when it differs from the previous one.
    void errorOccurred(const QString& message);

private:
    void onWorkerStateChanged(LinkState state, const QString& reason);

    const bool m_ownThread;
    QThread m_thread;                    ///< unused with LinkThread::Caller
    RobotLinkWorker* m_worker = nullptr; ///< lives in m_thread; deleted when it finishes
    LinkSettings m_settings;
    LinkState m_state = LinkState::Disconnected;
    QString m_stateReason;
    MapSupport m_support = MapSupport::Unknown;
    RobotFeedback m_feedback;
    QString m_lastError;
    quint64 m_holdCoilId = 0;         ///< the pending hold()'s coil write, 0 when none
    bool m_holdTargetPending = false; ///< a hold()'s pose target awaits its acknowledgement
    quint64 m_nextReadId = 1;         ///< ids of readHoldingRegisters() and writeHoldingRegisters()
};

} // namespace deltalab::link
