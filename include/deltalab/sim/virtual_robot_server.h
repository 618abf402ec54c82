#pragma once

/// VirtualRobotServer: one virtual delta robot on a Modbus TCP port (docs/design.md §5).
///
/// It owns the robot (RobotRegisters over a RobotModel), a QTcpServer with its client sockets,
/// and the clock that steps the model: a QTimer that runs as many fixed 1 ms model steps as
/// the wall clock × time factor asks for (real time by default, faster with a factor > 1, or
/// "instant": every accepted target is reached before the next request is read). Everything
/// is event-driven: no waits, sleeps or nested event loops.
///
/// Security of a lab server: it binds 127.0.0.1 unless told otherwise, caps the clients per
/// port, closes a connection whose current incomplete frame is too old (frameTimeoutMs), that
/// sends no request within firstRequestTimeoutMs of connecting or for idleTimeoutMs later,
/// and can open a second, read-only observer port on the same robot for an instructor to
/// watch a student's robot without being able to move it, and an instructor port through
/// which the instructor sets faults and parameters and holds the robot, but cannot move it. At the
/// cap, a newcomer takes the place of the longest-idle connection that has sent no request yet (or
/// none for firstRequestTimeoutMs), so a handful of silent sockets cannot lock the students out.
///
/// Back-pressure: a client that sends requests and does not read the replies is no longer
/// read from once more than kMaxUnsentBytes of replies wait for it (Qt's read buffer is
/// bounded too, so the kernel's TCP window stops the sender), and is closed if none of them
/// leaves for unreadTimeoutMs. Memory per connection stays bounded whatever the peer does.
///
/// Why our own server and not QModbusTcpServer (docs/design.md §9): QModbusTcpServer cannot delay a
/// reply (fault injection), silently drops requests for other unit ids (the client only times
/// out), barely validates MBAP framing (length 0, protocol id), serves FC08 diagnostics that
/// can restart it, and with port 0 it listens but does not report the port it got. The
/// protocol itself lives in the Qt-free engine (modbus_protocol.h); this class is transport.
///
/// Threading: a VirtualRobotServer and everything it owns belong to the thread it lives in
/// (the GUI moves it to a QThread of its own). Call its functions only from that thread —
/// from elsewhere use QMetaObject::invokeMethod or queued connections to start()/stop() —
/// and receive its signals through queued connections.

#include <cstdint>
#include <memory>
#include <vector>

#include <QElapsedTimer>
#include <QHostAddress>
#include <QObject>
#include <QString>
#include <QTimer>

#include <deltalab/sim/robot_registers.h>
#include <deltalab/sim/sim_config.h>

class QTcpServer;
class QTcpSocket;

namespace deltalab::sim {

class VirtualRobotServer : public QObject {
    Q_OBJECT

public:
    /// The ports a robot listens on.
    enum class Port : std::uint8_t {
        Robot,      ///< the students' port: reads and writes as a Student
        Observer,   ///< read-only: every write gets exception 01
        Instructor, ///< writes with the instructor's rights: faults, parameters, HOLD; no motion
    };

    /// Replies waiting to be sent (in Qt's write buffer or held back by the delay fault)
    /// above which a connection's requests are no longer read [bytes].
    static constexpr qint64 kMaxUnsentBytes = 16 * 1024;
    /// Reading resumes once the replies waiting are down to this [bytes].
    static constexpr qint64 kResumeUnsentBytes = kMaxUnsentBytes / 2;
    /// At most this many received bytes are buffered per connection by Qt [bytes]; beyond it
    /// the kernel's receive window holds the rest.
    static constexpr qint64 kReadBufferBytes = 4 * 1024;
    /// After a failed accept (e.g. no file descriptor left) the port listens again this much
    /// later [ms].
    static constexpr int kAcceptRetryMs = 1000;

    explicit VirtualRobotServer(const SimConfig& config = SimConfig::labDefaults(),
                                QObject* parent = nullptr);
    ~VirtualRobotServer() override;

    /// Starts listening on `address`:`port` (port 0 = any free port); false with
    /// errorString() set when the port cannot be bound.
    bool listen(const QHostAddress& address, std::uint16_t port);
    bool isListening() const { return listeningOn(m_server); }
    /// The port actually bound (the free one picked for port 0).
    std::uint16_t serverPort() const { return portOf(m_server); }
    QHostAddress serverAddress() const { return addressOf(m_server); }
    /// Opens the read-only observer port on `address`:`port` (0 = any free port) on the same
    /// robot; call it after listen(), which (like stop()) closes an observer port already
    /// open. Its connections read every table, and every writing function code (05, 06, 15,
    /// 16, 23) is answered with exception 01. They have a connection cap of their own
    /// (maxConnections) and the transport faults spare them: the instructor watches the robot,
    /// not the exercise's broken wire. False with errorString() set when it cannot be bound.
    bool listenObserver(const QHostAddress& address, std::uint16_t port);
    bool isObserving() const { return listeningOn(m_observer); }
    /// The observer port actually bound, 0 when there is none.
    std::uint16_t observerPort() const { return portOf(m_observer); }
    QHostAddress observerAddress() const { return addressOf(m_observer); }
    /// Opens the instructor port on `address`:`port` (0 = any free port), after listen() as
    /// for the observer port. Its connections write as core::regs::Writer::Instructor: the
    /// faults, the parameters and HOLD are writable, the student's commands (the move block,
    /// the outputs) are refused with exception 02. It has its own connection cap and is spared
    /// the transport faults. False with errorString() set when it cannot be bound.
    bool listenInstructor(const QHostAddress& address, std::uint16_t port);
    /// The instructor port actually bound, 0 when there is none.
    std::uint16_t instructorPort() const { return portOf(m_instructor); }
    /// listenObserver() and listenInstructor() as the config asks (after listen()).
    bool listenExtraPorts();
    QString errorString() const { return m_error; }
    /// Open connections on every port.
    int connectionCount() const { return static_cast<int>(m_connections.size()); }

    const SimConfig& config() const { return m_config; }
    /// The robot behind the registers (for an embedding GUI or a test in the same thread).
    RobotRegisters& registers() { return m_registers; }

public slots:
    /// listen() on the configured address and port, and listenExtraPorts(); emits listening() or
    /// errorOccurred() (then nothing is left open).
    void start();
    /// Closes the listening sockets and every connection.
    void stop();

signals:
    void listening(const QHostAddress& address, quint16 port);
    void errorOccurred(const QString& message);
    void clientConnected(const QString& peer);
    /// `reason` says why when the server closed it ("bad frame: …", "dropped by fault …",
    /// "idle for N ms", "no request within N ms", "replies unread for N ms", "made room for
    /// a new connection"). An observer's `peer` ends in " (observer)", an instructor's in
    /// " (instructor)".
    void clientDisconnected(const QString& peer, const QString& reason);
    /// Something went wrong that the server gets over by itself, e.g. a connection it could
    /// not accept (too many open files); it tries again kAcceptRetryMs later.
    void warning(const QString& message);

private:
    class Connection;

    /// What the accessors say of a port that may not be open (nullptr).
    static bool listeningOn(const QTcpServer* server);
    static std::uint16_t portOf(const QTcpServer* server);
    static QHostAddress addressOf(const QTcpServer* server);
    QTcpServer* openPort(const QHostAddress& address, std::uint16_t port, Port kind);
    void onNewConnection(QTcpServer* server, Port kind);
    void onClockTick();
    void onReadyRead(Connection* connection);
    void onBytesWritten(Connection* connection);
    /// Answers one complete frame at the start of `frame`; false when that closed the
    /// connection (which is then gone).
    bool answer(Connection* connection, const std::uint8_t* frame, std::size_t size);
    /// The connection on `server`'s port that may make room for a newcomer, or null.
    Connection* evictionCandidate(Port kind) const;
    void closeConnection(Connection* connection, const QString& reason, bool abort);
    void removeConnection(Connection* connection);
    void sendReply(Connection* connection, std::vector<std::uint8_t> reply);
    void onDelayedRepliesDue(Connection* connection);
    /// Writes a reply out, in order behind anything Qt still buffers.
    void writeOut(Connection* connection, const QByteArray& bytes);
    /// The idle limit that applies now (first request, or idle) [ms], 0 = none, and the
    /// reason a close for it gives.
    int idleLimitMs(const Connection* connection, QString* reason) const;
    void armIdleTimer(Connection* connection);
    void onIdleTimeout(Connection* connection);
    bool injectException();

    SimConfig m_config;
    RobotRegisters m_registers;
    QTcpServer* m_server = nullptr;
    QTcpServer* m_observer = nullptr;   ///< the read-only port, when open
    QTcpServer* m_instructor = nullptr; ///< the instructor port, when open
    QTimer m_clock;
    QElapsedTimer m_wall;
    std::uint64_t m_stepsDone = 0;   ///< model steps run since the clock started
    std::int64_t m_wallOffsetNs = 0; ///< wall time forgiven after an overload [ns]
    std::uint64_t m_rng = 0;
    std::vector<std::unique_ptr<Connection>> m_connections;
    QString m_error;
};

} // namespace deltalab::sim
