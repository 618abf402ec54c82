#include <algorithm>
#include <deque>
#include <sys/socket.h>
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

/// What a log line adds to a peer of `port`.
QString portSuffix(VirtualRobotServer::Port port) {
    switch (port) {
    case VirtualRobotServer::Port::Robot: return {};
    case VirtualRobotServer::Port::Observer: return " (observer)";
    case VirtualRobotServer::Port::Instructor: return " (instructor)";
    }
    return {};
}

} // namespace

/// One client: its socket, the bytes of an incomplete frame, and replies held back by the
/// delay fault. Lives in the server's thread.
class VirtualRobotServer::Connection {
public:
    Connection(QTcpSocket* s, Port p)
        : socket(s)
        , peer(peerName(s) + portSuffix(p))
        , port(p) {
        frameTimer.setSingleShot(true);
        idleTimer.setSingleShot(true);
        delayTimer.setSingleShot(true);
        unreadTimer.setSingleShot(true);
        delayClock.start();
        quiet.start();
    }

    /// The protocol engine's view of this connection: observers may only read.
    modbus::Access access() const {
        return port == Port::Observer ? modbus::Access::ReadOnly : modbus::Access::ReadWrite;
    }
    /// The transport faults (drop, delay, exceptions) are the students' exercise; an observer
    /// or the instructor sees the robot unharmed.
    bool takesTransportFaults() const { return port == Port::Robot; }
    /// Replies the client has not taken yet: in Qt's write buffer or held back [bytes].
    qint64 unsentBytes() const { return socket->bytesToWrite() + delayedBytes; }

    QTcpSocket* socket;
    QString peer;
    /// The port it came in through.
    Port port;
    /// Received bytes not answered yet: complete frames while reading is paused, then the
    /// start of an incomplete one.
    std::vector<std::uint8_t> buffer;
    std::uint64_t requests = 0;
    /// Reading paused by back-pressure: too many replies wait for the client.
    bool paused = false;
    /// Closes the connection when its current incomplete frame is frameTimeoutMs old.
    QTimer frameTimer;
    /// Closes the connection when no (first) request comes in time.
    QTimer idleTimer;
    /// Closes a paused connection when none of its replies leaves for unreadTimeoutMs.
    QTimer unreadTimer;
    QTimer delayTimer;
    QElapsedTimer delayClock;
    /// Since the last complete request or held-back reply (or the connection, before either).
    QElapsedTimer quiet;
    std::deque<std::pair<qint64, QByteArray>> delayed; ///< (due [ms of delayClock], reply)
    qint64 delayedBytes = 0;                           ///< bytes in `delayed`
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
                                         Port kind) {
    auto* server = new QTcpServer(this);
    connect(server, &QTcpServer::newConnection, this,
            [this, server, kind] { onNewConnection(server, kind); });
    // Qt stops accepting on a port after an error such as EMFILE; the clients already
    // connected are served on, and the port listens again once descriptors may be free.
    connect(server, &QTcpServer::acceptError, this, [this, server](QAbstractSocket::SocketError) {
        emit warning(QString("cannot accept a connection on port %1: %2; trying again in %3 ms")
                         .arg(server->serverPort())
                         .arg(server->errorString())
                         .arg(kAcceptRetryMs));
        QTimer::singleShot(kAcceptRetryMs, server, [server] { server->resumeAccepting(); });
    });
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
    m_server = openPort(address, port, Port::Robot);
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

std::uint16_t VirtualRobotServer::portOf(const QTcpServer* server) {
    return server != nullptr ? server->serverPort() : 0;
}

bool VirtualRobotServer::listeningOn(const QTcpServer* server) {
    return server != nullptr && server->isListening();
}

QHostAddress VirtualRobotServer::addressOf(const QTcpServer* server) {
    return server != nullptr ? server->serverAddress() : QHostAddress();
}

bool VirtualRobotServer::listenObserver(const QHostAddress& address, std::uint16_t port) {
    delete m_observer;
    m_observer = openPort(address, port, Port::Observer);
    return m_observer != nullptr;
}

bool VirtualRobotServer::listenInstructor(const QHostAddress& address, std::uint16_t port) {
    delete m_instructor;
    m_instructor = openPort(address, port, Port::Instructor);
    return m_instructor != nullptr;
}

bool VirtualRobotServer::listenExtraPorts() {
    const QHostAddress& bind = m_config.bind;
    return (!m_config.observerPort || listenObserver(bind, *m_config.observerPort)) &&
           (!m_config.instructorPort || listenInstructor(bind, *m_config.instructorPort));
}

void VirtualRobotServer::start() {
    const bool ok = listen(m_config.bind, m_config.port) && listenExtraPorts();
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
    for (QTcpServer** server : {&m_server, &m_observer, &m_instructor}) {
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

void VirtualRobotServer::onNewConnection(QTcpServer* server, Port kind) {
    // A slot of clientConnected may stop() the server meanwhile, which deletes `server`.
    const QPointer<QTcpServer> alive(server);
    while (alive && alive->hasPendingConnections()) {
        QTcpSocket* socket = alive->nextPendingConnection();
        // Each port has its own cap: a crowd of watchers cannot lock the students out.
        const auto onThisPort =
            std::count_if(m_connections.begin(), m_connections.end(),
                          [kind](const std::unique_ptr<Connection>& c) { return c->port == kind; });
        if (onThisPort >= m_config.maxConnections) {
            if (Connection* idle = evictionCandidate(kind)) {
                // A silent or long-idle socket gives its place to the newcomer, which is more
                // likely a real client than the one that has said nothing.
                closeConnection(idle,
                                QString("made room for a new connection (idle for %1 ms)")
                                    .arg(idle->quiet.elapsed()),
                                true);
            } else {
                // The cap: refuse politely (FIN) and let the socket go when the peer has gone.
                const QString peer = peerName(socket);
                connect(socket, &QTcpSocket::disconnected, socket, &QObject::deleteLater);
                QTimer::singleShot(kLingerMs, socket, &QObject::deleteLater);
                socket->disconnectFromHost();
                emit clientDisconnected(peer, "connection limit reached");
                continue;
            }
            if (!alive) {
                socket->abort();
                delete socket;
                return;
            }
        }
        socket->setSocketOption(QAbstractSocket::LowDelayOption, 1);
        // Bounded: while reading is paused the kernel's TCP window, not our memory, holds
        // what the client keeps sending.
        socket->setReadBufferSize(kReadBufferBytes);
        m_connections.push_back(std::make_unique<Connection>(socket, kind));
        Connection* c = m_connections.back().get();
        connect(socket, &QTcpSocket::readyRead, this, [this, c] { onReadyRead(c); });
        connect(socket, &QTcpSocket::bytesWritten, this, [this, c] { onBytesWritten(c); });
        connect(socket, &QTcpSocket::disconnected, this,
                [this, c] { closeConnection(c, "closed by the client", false); });
        connect(&c->frameTimer, &QTimer::timeout, this,
                [this, c] { closeConnection(c, "incomplete frame timed out", true); });
        connect(&c->idleTimer, &QTimer::timeout, this, [this, c] { onIdleTimeout(c); });
        connect(&c->unreadTimer, &QTimer::timeout, this, [this, c] {
            closeConnection(c, QString("replies unread for %1 ms").arg(m_config.unreadTimeoutMs),
                            true);
        });
        connect(&c->delayTimer, &QTimer::timeout, this, [this, c] { onDelayedRepliesDue(c); });
        armIdleTimer(c);
        emit clientConnected(c->peer);
        if (socket->bytesAvailable() > 0) {
            onReadyRead(c);
        }
    }
}

VirtualRobotServer::Connection* VirtualRobotServer::evictionCandidate(Port kind) const {
    Connection* candidate = nullptr;
    qint64 longest = -1;
    for (const std::unique_ptr<Connection>& c : m_connections) {
        if (c->port != kind) {
            continue;
        }
        const qint64 idleMs = c->quiet.elapsed();
        // A client that polls (the pendant, deltactl) keeps its place; one that has said
        // nothing yet, or nothing for as long as a newcomer gets for its first request, does
        // not.
        const bool evictable = c->requests == 0 || (m_config.firstRequestTimeoutMs > 0 &&
                                                    idleMs >= m_config.firstRequestTimeoutMs);
        if (evictable && idleMs > longest) {
            candidate = c.get();
            longest = idleMs;
        }
    }
    return candidate;
}

bool VirtualRobotServer::injectException() {
    const double fraction = m_registers.transportFaults().exceptionFraction;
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
    if (c->paused) {
        return; // the bytes wait in the (bounded) socket buffer and the kernel
    }
    if (m_clock.isActive()) {
        // The steps owed since the last tick first: a reply shows the robot as it is now.
        onClockTick();
    }
    const std::uint64_t requestsBefore = c->requests;
    std::size_t offset = 0;
    while (true) {
        if (c->unsentBytes() > kMaxUnsentBytes) {
            // Stop reading this client's requests until the event loop has handed its replies
            // to the kernel (bytesWritten); a client that does not read them stays paused.
            // (No flush() here: a write error there would close the connection under us.)
            c->paused = true;
            c->unreadTimer.start(m_config.unreadTimeoutMs);
            break;
        }
        const std::uint8_t* at = c->buffer.data() + offset;
        const std::size_t left = c->buffer.size() - offset;
        const modbus::FrameScan scan = modbus::scanFrame(at, left);
        if (scan.status == modbus::FrameScan::Status::Invalid) {
            // The stream cannot be resynchronised: close this client, keep serving the others.
            closeConnection(c, QString("bad frame: ") + modbus::toString(scan.error), false);
            return;
        }
        if (scan.status == modbus::FrameScan::Status::Incomplete) {
            if (c->socket->bytesAvailable() == 0) {
                break;
            }
            // At most kReadBufferBytes: Qt buffers no more than that.
            const QByteArray data = c->socket->readAll();
            c->buffer.erase(c->buffer.begin(),
                            c->buffer.begin() + static_cast<std::ptrdiff_t>(offset));
            offset = 0;
            c->buffer.insert(c->buffer.end(), data.begin(), data.end());
            continue;
        }
        if (!answer(c, at, scan.size)) {
            return;
        }
        offset += scan.size;
    }
    c->buffer.erase(c->buffer.begin(), c->buffer.begin() + static_cast<std::ptrdiff_t>(offset));
    const bool frameCompleted = c->requests != requestsBefore;
    if (frameCompleted) {
        c->quiet.restart();
        if (requestsBefore == 0) {
            armIdleTimer(c); // from the first-request limit to the idle one
        }
    }
    if (c->paused || c->buffer.empty()) {
        // Paused, the buffer holds whole frames we have not read yet: our wait, not the
        // client's; the unread timer watches that.
        c->frameTimer.stop();
    } else if (frameCompleted || !c->frameTimer.isActive()) {
        // The incomplete frame left over began after the last complete one: its age counts
        // from now, whatever the frames before it took.
        c->frameTimer.start(m_config.frameTimeoutMs);
    }
}

bool VirtualRobotServer::answer(Connection* c, const std::uint8_t* frame, std::size_t size) {
    ++c->requests;
    const bool faulty = c->takesTransportFaults();
    const TransportFaults& faults = m_registers.transportFaults();
    const std::uint16_t dropAfter = faults.dropAfterRequests;
    if (faulty && dropAfter > 0 && c->requests > dropAfter) {
        closeConnection(c, QString("dropped by fault injection after %1 requests").arg(dropAfter),
                        true);
        return false;
    }
    std::vector<std::uint8_t> reply;
    if (faulty && injectException()) {
        reply = modbus::exceptionReply(frame, size,
                                       static_cast<modbus::ExceptionCode>(faults.exceptionCode));
    } else {
        // The instructor port writes with the instructor's rights (register_table.h, Writer).
        modbus::DataModel& model =
            c->port == Port::Instructor ? m_registers.instructorView() : m_registers;
        reply = modbus::answerFrame(model, m_config.unitId, frame, size, c->access());
        if (m_config.timeFactor <= 0 && !m_registers.model().reached() &&
            !m_registers.model().held()) {
            // Instant mode: the move completes before the next request is read, so the
            // reply to the write still comes first and "reached" is never stale.
            m_registers.model().jumpToTarget();
        }
    }
    sendReply(c, std::move(reply));
    return true;
}

void VirtualRobotServer::onBytesWritten(Connection* c) {
    if (!c->paused) {
        return;
    }
    if (c->unsentBytes() > kResumeUnsentBytes) {
        // Slow, but reading: not stuck.
        c->unreadTimer.start(m_config.unreadTimeoutMs);
        return;
    }
    c->paused = false;
    c->unreadTimer.stop();
    onReadyRead(c); // the frames read before the pause, then what the socket holds
}

void VirtualRobotServer::sendReply(Connection* c, std::vector<std::uint8_t> reply) {
    QByteArray bytes(reinterpret_cast<const char*>(reply.data()),
                     static_cast<qsizetype>(reply.size()));
    const int delay = c->takesTransportFaults() ? m_registers.transportFaults().replyDelayMs : 0;
    if (delay <= 0) {
        writeOut(c, bytes);
        return;
    }
    // Delayed replies keep their order: one queue per connection, one timer for its head.
    c->delayedBytes += bytes.size();
    c->delayed.emplace_back(c->delayClock.elapsed() + delay, std::move(bytes));
    if (!c->delayTimer.isActive()) {
        c->delayTimer.start(delay);
    }
}

void VirtualRobotServer::writeOut(Connection* c, const QByteArray& bytes) {
    const char* data = bytes.constData();
    qsizetype size = bytes.size();
    if (c->socket->bytesToWrite() == 0) {
        // Straight to the kernel when nothing waits before it: through Qt's buffer every reply
        // would cost a write notifier turned on and off and one more event-loop pass, which
        // with a lab of robots in one loop is most of a request's cost. What the kernel does
        // not take, and any error, goes the Qt way (order kept, errors reported there).
        const ssize_t n = ::send(static_cast<int>(c->socket->socketDescriptor()), data,
                                 static_cast<std::size_t>(size), MSG_NOSIGNAL | MSG_DONTWAIT);
        if (n == size) {
            return;
        }
        if (n > 0) {
            data += n;
            size -= n;
        }
    }
    c->socket->write(data, size);
}

void VirtualRobotServer::onDelayedRepliesDue(Connection* c) {
    const qint64 now = c->delayClock.elapsed();
    while (!c->delayed.empty() && c->delayed.front().first <= now) {
        c->delayedBytes -= c->delayed.front().second.size();
        writeOut(c, c->delayed.front().second);
        c->delayed.pop_front();
    }
    if (!c->delayed.empty()) {
        c->delayTimer.start(static_cast<int>(std::max<qint64>(1, c->delayed.front().first - now)));
    }
    // A client waiting for a reply we held back is not idle: count from the reply.
    c->quiet.restart();
}

int VirtualRobotServer::idleLimitMs(const Connection* c, QString* reason) const {
    const int idleMs = m_config.idleTimeoutMs;
    const int firstMs = m_config.firstRequestTimeoutMs;
    // Before the first request, the shorter of the two applies.
    if (c->requests == 0 && firstMs > 0 && (idleMs == 0 || firstMs < idleMs)) {
        *reason = QString("no request within %1 ms").arg(firstMs);
        return firstMs;
    }
    *reason = QString("idle for %1 ms").arg(idleMs);
    return idleMs;
}

void VirtualRobotServer::armIdleTimer(Connection* c) {
    QString reason;
    const int limitMs = idleLimitMs(c, &reason);
    if (limitMs <= 0) {
        c->idleTimer.stop();
        return;
    }
    // Not restarted by every request (a timer restart per request costs more than the
    // request): it fires at the deadline the last activity it saw gave, and looks again.
    const qint64 leftMs = limitMs - c->quiet.elapsed();
    c->idleTimer.start(static_cast<int>(std::max<qint64>(1, leftMs)));
}

void VirtualRobotServer::onIdleTimeout(Connection* c) {
    QString reason;
    const int limitMs = idleLimitMs(c, &reason);
    if (limitMs > 0 && c->quiet.elapsed() >= limitMs) {
        closeConnection(c, reason, false);
    } else {
        armIdleTimer(c);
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
