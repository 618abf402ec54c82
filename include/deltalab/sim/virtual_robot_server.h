#pragma once

/// VirtualRobotServer: one virtual delta robot on a Modbus TCP port (DESIGN.md §5).
///
/// It owns the robot (RobotRegisters over a RobotModel), a QTcpServer with its client sockets,
/// and the clock that steps the model: a QTimer that runs as many fixed 1 ms model steps as
/// the wall clock × time factor asks for (real time by default, faster with a factor > 1, or
/// "instant": every accepted target is reached before the next request is read). Everything
/// is event-driven: no waits, sleeps or nested event loops.
///
/// Security of a lab server: it binds 127.0.0.1 unless told otherwise, caps the clients per
/// port, closes a connection whose incomplete frame waits too long (frameTimeoutMs) or that
/// sends no request for idleTimeoutMs, and can open a second, read-only observer port on the
/// same robot for an instructor to watch a student's robot without being able to move it.
///
/// Why our own server and not QModbusTcpServer (DESIGN.md §9): QModbusTcpServer cannot delay a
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
    explicit VirtualRobotServer(const SimConfig& config = SimConfig::labDefaults(),
                                QObject* parent = nullptr);
    ~VirtualRobotServer() override;

    /// Starts listening on `address`:`port` (port 0 = any free port); false with
    /// errorString() set when the port cannot be bound.
    bool listen(const QHostAddress& address, std::uint16_t port);
    bool isListening() const;
    /// The port actually bound (the free one picked for port 0).
    std::uint16_t serverPort() const;
    QHostAddress serverAddress() const;
    /// Opens the read-only observer port on `address`:`port` (0 = any free port) on the same
    /// robot; call it after listen(), which (like stop()) closes an observer port already
    /// open. Its connections read every table, and every writing function code (05, 06, 15,
    /// 16, 23) is answered with exception 01. They have a connection cap of their own
    /// (maxConnections) and the transport faults spare them: the instructor watches the robot,
    /// not the exercise's broken wire. False with errorString() set when it cannot be bound.
    bool listenObserver(const QHostAddress& address, std::uint16_t port);
    bool isObserving() const;
    /// The observer port actually bound, 0 when there is none.
    std::uint16_t observerPort() const;
    QHostAddress observerAddress() const;
    QString errorString() const { return m_error; }
    /// Open connections on both ports.
    int connectionCount() const { return static_cast<int>(m_connections.size()); }

    const SimConfig& config() const { return m_config; }
    /// The robot behind the registers (for an embedding GUI or a test in the same thread).
    RobotRegisters& registers() { return m_registers; }

public slots:
    /// listen() on the configured address and port, and listenObserver() when the config has
    /// an observer port; emits listening() or errorOccurred() (then nothing is left open).
    void start();
    /// Closes the listening sockets and every connection.
    void stop();

signals:
    void listening(const QHostAddress& address, quint16 port);
    void errorOccurred(const QString& message);
    void clientConnected(const QString& peer);
    /// `reason` says why when the server closed it ("bad frame: …", "dropped by fault …",
    /// "idle for N ms"). An observer's `peer` ends in " (observer)".
    void clientDisconnected(const QString& peer, const QString& reason);

private:
    class Connection;

    QTcpServer* openPort(const QHostAddress& address, std::uint16_t port, bool readOnly);
    void onNewConnection(QTcpServer* server, bool readOnly);
    void onClockTick();
    void onReadyRead(Connection* connection);
    void closeConnection(Connection* connection, const QString& reason, bool abort);
    void removeConnection(Connection* connection);
    void sendReply(Connection* connection, std::vector<std::uint8_t> reply);
    void onDelayedRepliesDue(Connection* connection);
    void restartIdleTimer(Connection* connection);
    bool injectException();

    SimConfig m_config;
    RobotRegisters m_registers;
    QTcpServer* m_server = nullptr;
    QTcpServer* m_observer = nullptr; ///< the read-only port, when open
    QTimer m_clock;
    QElapsedTimer m_wall;
    std::uint64_t m_stepsDone = 0;   ///< model steps run since the clock started
    std::int64_t m_wallOffsetNs = 0; ///< wall time forgiven after an overload [ns]
    std::uint64_t m_rng = 0;
    std::vector<std::unique_ptr<Connection>> m_connections;
    QString m_error;
};

} // namespace deltalab::sim
