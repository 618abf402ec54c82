#include <algorithm>
#include <deque>
#include <utility>

#include <QPointer>
#include <QTcpServer>
#include <QTcpSocket>

#include <deltalab/sim/modbus_protocol.h>
#include <deltalab/sim/virtual_robot_server.h>

namespace deltalab::sim {

namespace {

/// How often the clock runs the model [ms]; each tick catches up with the wall clock.
constexpr int kClockIntervalMs = 5;
/// At most this many model steps per tick: beyond it the simulation falls behind (and says
/// so by running slower) rather than starving the sockets.
constexpr std::uint64_t kMaxStepsPerTick = 2000;
/// A socket we closed is deleted at the latest after this long, even if the peer lingers.
constexpr int kLingerMs = 5000;

QString peerName(const QTcpSocket* socket) {
    return socket->peerAddress().toString() + ":" + QString::number(socket->peerPort());
}

} // namespace

/// One client: its socket, the bytes of an incomplete frame, and replies held back by the
/// delay fault. Lives in the server's thread.
class VirtualRobotServer::Connection {
public:
    Connection(QTcpSocket* s, bool observer)
        : socket(s)
        , peer(peerName(s) + (observer ? " (observer)" : ""))
        , readOnly(observer) {
        frameTimer.setSingleShot(true);
        idleTimer.setSingleShot(true);
        delayTimer.setSingleShot(true);
        delayClock.start();
    }

    /// The protocol engine's view of this connection: observers may only read.
    modbus::Access access() const {
        return readOnly ? modbus::Access::ReadOnly : modbus::Access::ReadWrite;
    }
    /// The transport faults (drop, delay, exceptions) are the students' exercise; an observer
    /// sees the robot unharmed.
    bool takesTransportFaults() const { return !readOnly; }

    QTcpSocket* socket;
    QString peer;
    /// Came in through the observer port.
    bool readOnly;
    std::vector<std::uint8_t> buffer;
    std::uint64_t requests = 0;
    /// Closes the connection when an incomplete frame waits too long.
    QTimer frameTimer;
    /// Closes the connection when no request comes for idleTimeoutMs.
    QTimer idleTimer;
    QTimer delayTimer;
    QElapsedTimer delayClock;
    std::deque<std::pair<qint64, QByteArray>> delayed; ///< (due [ms of delayClock], reply)
};

VirtualRobotServer::VirtualRobotServer(const SimConfig& config, QObject* parent)
    : QObject(parent)
    , m_config(config)
    , m_registers(config.robot, config.wordOrder)
    , m_rng(config.transport.seed) {
    m_registers.setTransportInfo(config.transport, config.timeFactor);
    // A child, so that moveToThread() takes the clock along (the GUI runs the server in its
    // own thread; an unparented member timer would stay behind and never start).
    m_clock.setParent(this);
    m_clock.setTimerType(Qt::PreciseTimer);
    m_clock.setInterval(kClockIntervalMs);
    connect(&m_clock, &QTimer::timeout, this, &VirtualRobotServer::onClockTick);
}

VirtualRobotServer::~VirtualRobotServer() {
    stop();
}

QTcpServer* VirtualRobotServer::openPort(const QHostAddress& address, std::uint16_t port,
                                         bool readOnly) {
    auto* server = new QTcpServer(this);
    connect(server, &QTcpServer::newConnection, this,
            [this, server, readOnly] { onNewConnection(server, readOnly); });
    if (!server->listen(address, port)) {
        m_error = QString("cannot listen on %1:%2: %3")
                      .arg(address.toString())
                      .arg(port)
                      .arg(server->errorString());
        delete server;
        return nullptr;
    }
    m_error.clear();
    return server;
}

bool VirtualRobotServer::listen(const QHostAddress& address, std::uint16_t port) {
    stop();
    m_server = openPort(address, port, false);
    if (m_server == nullptr) {
        return false;
    }
    if (m_config.timeFactor > 0) {
        m_wall.start();
        m_stepsDone = 0;
        m_wallOffsetNs = 0;
        m_clock.start();
    }
    return true;
}

bool VirtualRobotServer::isListening() const {
    return m_server != nullptr && m_server->isListening();
}

std::uint16_t VirtualRobotServer::serverPort() const {
    return m_server != nullptr ? m_server->serverPort() : 0;
}

QHostAddress VirtualRobotServer::serverAddress() const {
    return m_server != nullptr ? m_server->serverAddress() : QHostAddress();
}

bool VirtualRobotServer::listenObserver(const QHostAddress& address, std::uint16_t port) {
    delete m_observer;
    m_observer = openPort(address, port, true);
    return m_observer != nullptr;
}

bool VirtualRobotServer::isObserving() const {
    return m_observer != nullptr && m_observer->isListening();
}

std::uint16_t VirtualRobotServer::observerPort() const {
    return m_observer != nullptr ? m_observer->serverPort() : 0;
}

QHostAddress VirtualRobotServer::observerAddress() const {
    return m_observer != nullptr ? m_observer->serverAddress() : QHostAddress();
}

void VirtualRobotServer::start() {
    const bool ok =
        listen(m_config.bind, m_config.port) &&
        (!m_config.observerPort || listenObserver(m_config.bind, *m_config.observerPort));
    if (ok) {
        emit listening(serverAddress(), serverPort());
    } else {
        const QString error = m_error;
        stop();
        emit errorOccurred(error);
    }
}

void VirtualRobotServer::stop() {
    m_clock.stop();
    while (!m_connections.empty()) {
        closeConnection(m_connections.back().get(), "server stopped", true);
    }
    for (QTcpServer** server : {&m_server, &m_observer}) {
        if (*server != nullptr) {
            (*server)->close();
            delete *server;
            *server = nullptr;
        }
    }
}

void VirtualRobotServer::onClockTick() {
    // Run the model steps the wall clock owes, scaled by the time factor.
    const std::int64_t wallNs = m_wall.nsecsElapsed() - m_wallOffsetNs;
    const auto due =
        static_cast<std::uint64_t>(static_cast<double>(wallNs) * m_config.timeFactor * 1e-6);
    if (due <= m_stepsDone) {
        return;
    }
    std::uint64_t todo = due - m_stepsDone;
    if (todo > kMaxStepsPerTick) {
        // Overloaded: forgive the backlog instead of trying to catch up for ever.
        const double forgiven =
            static_cast<double>(todo - kMaxStepsPerTick) * 1e6 / m_config.timeFactor;
        m_wallOffsetNs += static_cast<std::int64_t>(forgiven);
        todo = kMaxStepsPerTick;
    }
    m_registers.model().run(todo);
    m_stepsDone += todo;
}

void VirtualRobotServer::onNewConnection(QTcpServer* server, bool readOnly) {
    // A slot of clientConnected may stop() the server meanwhile, which deletes `server`.
    const QPointer<QTcpServer> alive(server);
    while (alive && alive->hasPendingConnections()) {
        QTcpSocket* socket = alive->nextPendingConnection();
        // Each port has its own cap: a crowd of watchers cannot lock the students out.
        const auto onThisPort = std::count_if(
            m_connections.begin(), m_connections.end(),
            [readOnly](const std::unique_ptr<Connection>& c) { return c->readOnly == readOnly; });
        if (onThisPort >= m_config.maxConnections) {
            // The cap: refuse politely (FIN) and let the socket go when the peer has gone.
            const QString peer = peerName(socket);
            connect(socket, &QTcpSocket::disconnected, socket, &QObject::deleteLater);
            QTimer::singleShot(kLingerMs, socket, &QObject::deleteLater);
            socket->disconnectFromHost();
            emit clientDisconnected(peer, "connection limit reached");
            continue;
        }
        socket->setSocketOption(QAbstractSocket::LowDelayOption, 1);
        m_connections.push_back(std::make_unique<Connection>(socket, readOnly));
        Connection* c = m_connections.back().get();
        connect(socket, &QTcpSocket::readyRead, this, [this, c] { onReadyRead(c); });
        connect(socket, &QTcpSocket::disconnected, this,
                [this, c] { closeConnection(c, "closed by the client", false); });
        connect(&c->frameTimer, &QTimer::timeout, this,
                [this, c] { closeConnection(c, "incomplete frame timed out", true); });
        connect(&c->idleTimer, &QTimer::timeout, this, [this, c] {
            closeConnection(c, QString("idle for %1 ms").arg(m_config.idleTimeoutMs), false);
        });
        connect(&c->delayTimer, &QTimer::timeout, this, [this, c] { onDelayedRepliesDue(c); });
        restartIdleTimer(c);
        emit clientConnected(c->peer);
        if (socket->bytesAvailable() > 0) {
            onReadyRead(c);
        }
    }
}

bool VirtualRobotServer::injectException() {
    const double fraction = m_config.transport.exceptionFraction;
    if (fraction <= 0) {
        return false;
    }
    // splitmix64, seeded: the same requests fail in every run.
    m_rng += 0x9e3779b97f4a7c15ull;
    std::uint64_t z = m_rng;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0) < fraction;
}

void VirtualRobotServer::onReadyRead(Connection* c) {
    const QByteArray data = c->socket->readAll();
    c->buffer.insert(c->buffer.end(), data.begin(), data.end());
    const bool faulty = c->takesTransportFaults();
    const std::uint64_t requestsBefore = c->requests;
    std::size_t offset = 0;
    while (true) {
        const std::uint8_t* at = c->buffer.data() + offset;
        const std::size_t left = c->buffer.size() - offset;
        const modbus::FrameScan scan = modbus::scanFrame(at, left);
        if (scan.status == modbus::FrameScan::Status::Invalid) {
            // The stream cannot be resynchronised: close this client, keep serving the others.
            closeConnection(c, QString("bad frame: ") + modbus::toString(scan.error), false);
            return;
        }
        if (scan.status == modbus::FrameScan::Status::Incomplete) {
            break;
        }
        ++c->requests;
        const std::uint16_t dropAfter = m_config.transport.dropAfterRequests;
        if (faulty && dropAfter > 0 && c->requests > dropAfter) {
            closeConnection(
                c, QString("dropped by fault injection after %1 requests").arg(dropAfter), true);
            return;
        }
        std::vector<std::uint8_t> reply;
        if (faulty && injectException()) {
            reply = modbus::exceptionReply(
                at, scan.size,
                static_cast<modbus::ExceptionCode>(m_config.transport.exceptionCode));
        } else {
            reply = modbus::answerFrame(m_registers, m_config.unitId, at, scan.size, c->access());
            if (m_config.timeFactor <= 0 && !m_registers.model().reached()) {
                // Instant mode: the move completes before the next request is read, so the
                // reply to the write still comes first and "reached" is never stale.
                m_registers.model().jumpToTarget();
            }
        }
        sendReply(c, std::move(reply));
        offset += scan.size;
    }
    c->buffer.erase(c->buffer.begin(), c->buffer.begin() + static_cast<std::ptrdiff_t>(offset));
    if (c->requests != requestsBefore) {
        restartIdleTimer(c);
    }
    if (c->buffer.empty()) {
        c->frameTimer.stop();
    } else if (!c->frameTimer.isActive()) {
        c->frameTimer.start(m_config.frameTimeoutMs);
    }
}

void VirtualRobotServer::sendReply(Connection* c, std::vector<std::uint8_t> reply) {
    QByteArray bytes(reinterpret_cast<const char*>(reply.data()),
                     static_cast<qsizetype>(reply.size()));
    const int delay = c->takesTransportFaults() ? m_config.transport.replyDelayMs : 0;
    if (delay <= 0) {
        c->socket->write(bytes);
        return;
    }
    // Delayed replies keep their order: one queue per connection, one timer for its head.
    c->delayed.emplace_back(c->delayClock.elapsed() + delay, std::move(bytes));
    if (!c->delayTimer.isActive()) {
        c->delayTimer.start(delay);
    }
}

void VirtualRobotServer::onDelayedRepliesDue(Connection* c) {
    const qint64 now = c->delayClock.elapsed();
    while (!c->delayed.empty() && c->delayed.front().first <= now) {
        c->socket->write(c->delayed.front().second);
        c->delayed.pop_front();
    }
    if (!c->delayed.empty()) {
        c->delayTimer.start(static_cast<int>(std::max<qint64>(1, c->delayed.front().first - now)));
    }
    // A client waiting for a reply we held back is not idle: count from the reply.
    restartIdleTimer(c);
}

void VirtualRobotServer::restartIdleTimer(Connection* c) {
    if (m_config.idleTimeoutMs > 0) {
        c->idleTimer.start(m_config.idleTimeoutMs);
    }
}

void VirtualRobotServer::closeConnection(Connection* c, const QString& reason, bool abort) {
    QTcpSocket* socket = c->socket;
    const QString peer = c->peer;
    // From here on the socket no longer talks to us; it deletes itself once it is closed.
    QObject::disconnect(socket, nullptr, this, nullptr);
    removeConnection(c);
    if (abort || socket->state() != QAbstractSocket::ConnectedState) {
        socket->abort();
        socket->deleteLater();
    } else {
        connect(socket, &QTcpSocket::disconnected, socket, &QObject::deleteLater);
        QTimer::singleShot(kLingerMs, socket, &QObject::deleteLater);
        socket->disconnectFromHost();
    }
    emit clientDisconnected(peer, reason);
}

void VirtualRobotServer::removeConnection(Connection* c) {
    auto it = std::find_if(m_connections.begin(), m_connections.end(),
                           [c](const std::unique_ptr<Connection>& p) { return p.get() == c; });
    if (it != m_connections.end()) {
        m_connections.erase(it);
    }
}

} // namespace deltalab::sim
