#pragma once

/// The worker behind RobotLink. Threading: created in the RobotLink's thread, then moved to the
/// link thread; every slot runs in the link thread (queued from RobotLink), and the
/// QModbusTcpClient and timers are created in start(), in that thread. Nothing here is touched
/// from any other thread.

#include <deque>
#include <optional>

#include <Eigen/Core>
#include <QElapsedTimer>
#include <QModbusDataUnit>
#include <QModbusDevice>
#include <QObject>
#include <QPointer>

#include <deltalab/core/delta_kinematics.h>
#include <deltalab/link/link_types.h>

class QModbusTcpClient;
class QModbusReply;
class QTimer;

namespace deltalab::link {

class RobotLinkWorker : public QObject {
    Q_OBJECT
public:
    explicit RobotLinkWorker(QObject* parent = nullptr);
    ~RobotLinkWorker() override;

    // Slots, invoked queued from RobotLink.
    void start(const deltalab::link::LinkSettings& settings);
    void stop();
    void sendTarget(const core::JointAngles& targetDeg, const Eigen::Vector3d& speedsDegPerS,
                    quint16 sequence, bool replaceable);
    void setOverride(int percent);
    void writeCoil(int address, bool on, quint64 requestId);
    void setPollInterval(int milliseconds);
    void readHoldingRegisters(int address, int count, quint64 requestId);
    void readInputRegisters(int address, int count, quint64 requestId);
    void writeHoldingRegisters(int address, const QVector<quint16>& values, quint64 requestId);

signals:
    void stateChanged(deltalab::link::LinkState state, const QString& reason);
    void mapDetected(deltalab::link::MapSupport support);
    void feedbackReceived(const deltalab::link::RobotFeedback& feedback);
    void targetAccepted(quint16 sequence);
    void targetRefused(quint16 sequence, int exceptionCode, const QString& reason);
    void positionReached(quint16 sequence);
    void coilWritten(int address, bool on, bool ok, const QString& error, quint64 requestId);
    void holdingRegistersRead(quint64 requestId, const QVector<quint16>& values, bool ok,
                              const QString& error);
    void inputRegistersRead(quint64 requestId, const QVector<quint16>& values, bool ok,
                            const QString& error);
    void holdingRegistersWritten(quint64 requestId, bool ok, int exceptionCode,
                                 const QString& error);
    void trafficLogged(const deltalab::link::TrafficEntry& entry);
    /// One sentence about what the robot answered (or failed to): an exception, a malformed
    /// reply, a reply that never came, values that cannot be trusted. Emitted when it differs
    /// from the previous one.
    void errorOccurred(const QString& message);

private:
    enum class RequestKind {
        Detect,
        WriteTarget,
        WriteCoil,
        ReadInputs,
        ReadCoils,
        ReadDiscrete,
        ReadPose,     ///< holding 0–5: the target the robot holds (original block)
        ReadBack,     ///< holding 0–5 after the first acknowledged target (extended map)
        ReadGeometry, ///< the robot's own dimensions (extended map), to check its x, y, z
        ReadHolding,  ///< a caller's readHoldingRegisters() or readInputRegisters()
        WriteHolding, ///< a caller's writeHoldingRegisters()
    };

    struct Target {
        core::JointAngles angles = core::JointAngles::Zero();
        Eigen::Vector3d speeds = Eigen::Vector3d::Zero();
        quint16 sequence = 0;
        bool replaceable = false; ///< a jog step: a newer one issued right after replaces it
    };

    /// One caller's command not yet on the wire (or sent again after a failure). Commands go
    /// out strictly in the order they were issued; only a target that directly follows
    /// another target replaces it (jogging: latest wins).
    struct Command {
        enum class Kind { Target, Coil, WriteHolding, ReadHolding };
        Kind kind = Kind::Target;
        Target target;           ///< Target
        int address = 0;         ///< Coil, WriteHolding, ReadHolding
        bool on = false;         ///< Coil
        QVector<quint16> values; ///< WriteHolding
        int count = 0;           ///< ReadHolding
        bool input = false;      ///< ReadHolding: of the input registers (FC04), not holding
        quint64 id = 0;          ///< the caller's request id (Coil, WriteHolding, ReadHolding)
        /// A target the server answered busy / failure waits until then before it goes
        /// again [ms], and so does everything issued after it.
        qint64 heldUntilMs = 0;

        /// A caller's command of `kind` on `address`, with its request id.
        static Command of(Kind kind, int address, quint64 id) {
            Command c;
            c.kind = kind;
            c.address = address;
            c.id = id;
            return c;
        }
    };

    void readRegisters(int address, int count, quint64 requestId, bool input);
    /// holdingRegistersRead or inputRegistersRead, as `c` asked.
    void emitRegistersRead(const Command& c, const QVector<quint16>& values, bool ok,
                           const QString& error);

    struct InFlight {
        QPointer<QModbusReply> reply;
        RequestKind kind = RequestKind::Detect;
        quint64 id = 0;
        qint64 sentMs = 0;
        qint64 sentNs = 0; ///< same instant [ns], for the round-trip time
        QModbusDataUnit unit;
        std::optional<Command> command; ///< the caller's command it carries, if any
    };

    /// The move whose "reached" we wait for.
    struct AwaitReached {
        quint16 sequence = 0;
        quint64 ackRequestId = 0; ///< only reads issued after this request count
        qint64 ackMs = 0;
    };

    void openConnection();
    void onDeviceStateChanged(QModbusDevice::State state);
    void onDeviceError(QModbusDevice::Error error);
    void onPollTimer();
    void onWatchdog();
    void onReplyFinished();
    void pump();
    bool issue(RequestKind kind, const QModbusDataUnit& unit, bool write);
    void finishInFlight(QModbusReply* reply, bool timedOut);
    void handleRead(const InFlight& f, const QModbusDataUnit& result);
    /// `malformed`: why a reply without an error did not fit its request (empty otherwise).
    void handleRequestFailure(const InFlight& f, QModbusReply* reply, bool timedOut,
                              const QString& malformed);
    /// What went wrong with `f`, in one sentence for errorOccurred.
    QString describeFailure(const InFlight& f, QModbusReply* reply, bool timedOut,
                            const QString& malformed) const;
    void reportError(const QString& message);
    void connectionLost(const QString& reason);
    /// The robot's values cannot be trusted: close, and stay in Error with `reason` (a
    /// reconnect would read the same values).
    void giveUp(const QString& reason);
    /// Checks a read of input 0–21 (finite values; x, y, z against FK of the angles when the
    /// geometry is known); gives up and returns false when it fails.
    bool trustInputs();
    /// Takes the dimensions the robot reports (a ReadGeometry reply) for trustInputs(); gives
    /// up and returns false when they make no sense (a wrong word order garbles them too).
    bool adoptRobotGeometry(const QModbusDataUnit& result);
    /// The server does not have the DeltaLab map (`why`): drive it as the original lab robot,
    /// once the pose it holds has been read.
    void detectedOriginal(const QString& why);
    /// Detection is over: the first feedback, mapDetected, then Connected with `reason`.
    void announceConnected(const QString& reason);
    /// Answers a command that will not reach the robot: ok = false with `reason` (a target is
    /// dropped silently: its sender learns of the drop from stateChanged).
    void failCommand(const Command& command, const QString& reason);
    /// Puts `command` behind those issued before it, or fails it at once: with `problem` (a
    /// request the robot could not take) or "not connected".
    void queue(const Command& command, const QString& problem = QString());
    /// failCommand() for every command still queued; the queue is empty afterwards.
    void failQueuedCommands(const QString& reason);
    /// Puts a command whose request failed back at the front of the queue, to go again first
    /// (not before `heldUntilMs`); a target is dropped instead when a newer one follows it.
    void retryFirst(Command command, qint64 heldUntilMs);
    /// Sends the queue's first command when its turn has come; true when it went out.
    bool issueFirstCommand();
    /// Sends one of the link's own reads (a poll stage, or a read after an acknowledgement).
    void issueRead(RequestKind kind);
    /// Asks for the status right after a target was acknowledged: at once on the extended map
    /// (a fast robot has reached already, and the next target can follow at once), a settle
    /// delay later on the original block (its reached flag means nothing before that).
    void readStatusAfterAck(const QModbusDataUnit& sent);
    void setState(LinkState state, const QString& reason);
    void scheduleReconnect();
    QModbusDataUnit targetUnit(const Target& target) const;
    float floatAt(const QModbusDataUnit& unit, int offset) const;
    qint64 nowMs() const { return m_clock.elapsed(); }

    LinkSettings m_settings;
    /// The geometry trustInputs() checks x, y, z with: settings.geometry when given, else
    /// the robot's own dimensions as it reports them (none: not checked).
    std::optional<core::DeltaKinematics> m_kinematics;
    /// A mismatch against the robot's own dimensions has re-read them; a second one is final.
    bool m_geometryReread = false;
    QModbusTcpClient* m_client = nullptr;
    QTimer* m_pollTimer = nullptr;
    QTimer* m_watchdog = nullptr;
    QTimer* m_reconnectTimer = nullptr;
    QTimer* m_connectTimer = nullptr;
    QElapsedTimer m_clock;

    LinkState m_state = LinkState::Disconnected;
    QString m_stateReasonPending; ///< why the connection went down, for the next state change
    bool m_userStopped = true;
    bool m_reopening = false; ///< start() closed the connection to open one with new settings
    bool m_everConnected = false;
    int m_backoffMs = 0;
    int m_consecutiveTimeouts = 0;
    MapSupport m_support = MapSupport::Unknown;
    /// Why the server was taken for the original block, for the Connected state's reason.
    QString m_originalWhy;
    /// Holding 0–5 answered on this connection (false: the pose the robot holds is unknown).
    bool m_poseReadable = true;
    bool m_gaveUp = false; ///< giveUp() since the last start(): no reconnect
    QString m_lastError;   ///< the last errorOccurred message
    /// Bytes arrived on the client's socket since the request in flight was sent: a timeout
    /// then means a reply came that QModbus could not match (transaction id) or finish.
    bool m_bytesSinceSend = false;
    bool m_socketWatched = false;
    /// The registers of the first target acknowledged on this connection, until read back.
    QVector<quint16> m_readBackExpected;
    bool m_readBackDone = false; ///< this connection's first target was read back

    std::optional<InFlight> m_inFlight;
    quint64 m_nextRequestId = 1;
    /// The callers' commands, in the order they were issued (see Command).
    std::deque<Command> m_commands;
    QTimer* m_holdTimer = nullptr; ///< pumps again when a held target's wait is over
    std::optional<AwaitReached> m_await;
    int m_overridePercent = 100;

    /// Poll cycle: the stages still to run in this cycle (empty when idle).
    std::deque<RequestKind> m_pollStages;
    /// Reads that answer a target just acknowledged: they go before everything else.
    std::deque<RequestKind> m_urgentReads;
    QTimer* m_settleTimer = nullptr; ///< original block: the coil read after the settle delay
    RobotFeedback m_feedback;
};

} // namespace deltalab::link
