#include <algorithm>
#include <deque>
#include <memory>

#include <QElapsedTimer>
#include <QHostAddress>
#include <QModbusReply>
#include <QModbusTcpClient>
#include <QTimer>
#include <QVariant>

#include <deltalab/core/register_map.h>
#include <deltalab/link/lab_watch.h>
#include <deltalab/link/link_types.h>

namespace deltalab::link {

namespace regs = core::regs;

namespace {

constexpr int kUnitId = regs::kDefaultUnitId;

/// A client for `host`:`port` that fails fast: one attempt per request, kTimeoutMs each.
QModbusTcpClient* newClient(const QString& host, std::uint16_t port, QObject* parent) {
    auto* client = new QModbusTcpClient(parent);
    // QModbusTcpClient parses "host:port" as a URL: an IPv6 literal needs its brackets.
    const bool v6 = QHostAddress(host).protocol() == QAbstractSocket::IPv6Protocol;
    const QString address = v6 ? QLatin1Char('[') + host + QLatin1Char(']') : host;
    client->setConnectionParameter(QModbusDevice::NetworkAddressParameter, QVariant(address));
    client->setConnectionParameter(QModbusDevice::NetworkPortParameter,
                                   QVariant(static_cast<int>(port)));
    client->setTimeout(LabWatch::kTimeoutMs);
    client->setNumberOfRetries(0);
    return client;
}

/// What went wrong with a finished reply, in one line; empty when nothing did.
QString replyError(const QModbusReply* reply) {
    switch (reply->error()) {
    case QModbusDevice::NoError: return {};
    case QModbusDevice::ProtocolError:
        return QStringLiteral("the robot answered %1")
            .arg(modbusExceptionSentence(static_cast<int>(reply->rawResult().exceptionCode())));
    case QModbusDevice::TimeoutError:
        return QStringLiteral("no reply within %1 ms").arg(LabWatch::kTimeoutMs);
    default: return reply->errorString();
    }
}

} // namespace

/// Every client of the watch, in the watch's thread. Not a Q_OBJECT: it only receives queued
/// calls (functors) and sends its results to the LabWatch the same way.
class LabWatchWorker : public QObject {
public:
    explicit LabWatchWorker(LabWatch* front)
        : m_front(front)
        , m_tick(new QTimer(this)) {
        m_tick->setTimerType(Qt::CoarseTimer);
        connect(m_tick, &QTimer::timeout, this, &LabWatchWorker::onTick);
    }

    void watch(const std::vector<WatchedRobot>& robots);
    void write(int robot, const QModbusDataUnit& unit);

private:
    struct Robot {
        WatchedRobot address;
        QModbusTcpClient* watch = nullptr;
        QModbusTcpClient* desk = nullptr; ///< the instructor port, opened by the first write
        bool polling = false;             ///< a read is in flight
        bool writing = false;             ///< a write is in flight
        qint64 retryAtMs = 0;             ///< [ms of m_clock]
        qint64 attemptAtMs = 0;
        QString watchError;
        QString deskError;
        WatchState state = WatchState::Connecting;
        std::deque<QModbusDataUnit> writes;
        int polls = 0; ///< answered polls of the state, for the counters' turn
        bool hasCounters = false;
        std::array<std::uint16_t, 4> counters{};
    };

    void onTick();
    void open(int index);
    void poll(int index);
    void pollCounters(int index);
    void onWatchState(int index, QModbusDevice::State state);
    void setState(int index, WatchState state, const QString& reason);
    void openDesk(int index);
    void nextWrite(int index);
    void writeDone(int index, bool ok, const QString& error);
    /// Runs `f` once `reply` has finished (at once if it has), unless watch() was called
    /// meanwhile; the reply is deleted afterwards.
    template <class F>
    void onFinished(QModbusReply* reply, F f) {
        auto done = [this, reply, f, generation = m_generation] {
            reply->deleteLater();
            if (generation == m_generation) {
                f();
            }
        };
        if (reply->isFinished()) {
            done();
        } else {
            connect(reply, &QModbusReply::finished, this, done);
        }
    }
    /// Runs `f` with the LabWatch in its own thread.
    template <class F>
    void toFront(F f) {
        QMetaObject::invokeMethod(
            m_front, [front = m_front, f] { f(*front); }, Qt::QueuedConnection);
    }

    LabWatch* m_front;
    QTimer* m_tick;
    QElapsedTimer m_clock;
    std::vector<std::unique_ptr<Robot>> m_robots;
    std::size_t m_next = 0;
    /// Counts the calls of watch(): an answer for a roster replaced meanwhile is dropped.
    quint64 m_generation = 0;
};

void LabWatchWorker::watch(const std::vector<WatchedRobot>& robots) {
    ++m_generation;
    for (const auto& r : m_robots) {
        for (QModbusTcpClient* client : {r->watch, r->desk}) {
            if (client) {
                client->disconnect(this);
                client->disconnectDevice();
                client->deleteLater();
            }
        }
    }
    m_robots.clear();
    m_next = 0;
    m_clock.start();
    for (const WatchedRobot& address : robots) {
        auto robot = std::make_unique<Robot>();
        robot->address = address;
        m_robots.push_back(std::move(robot));
    }
    if (m_robots.empty()) {
        m_tick->stop();
        return;
    }
    const int n = static_cast<int>(m_robots.size());
    m_tick->start(std::max(1, LabWatch::pollIntervalFor(n) / n));
    // The first visit of every robot opens its connection; start them all now rather than one
    // a tick, so that a large class shows its state within a second.
    for (int i = 0; i < n; ++i) {
        open(i);
    }
}

void LabWatchWorker::onTick() {
    if (m_robots.empty()) {
        return;
    }
    const int index = static_cast<int>(m_next);
    Robot& r = *m_robots[m_next];
    m_next = (m_next + 1) % m_robots.size();
    const qint64 now = m_clock.elapsed();
    switch (r.watch ? r.watch->state() : QModbusDevice::UnconnectedState) {
    case QModbusDevice::UnconnectedState:
        if (now >= r.retryAtMs) {
            open(index);
        }
        break;
    case QModbusDevice::ConnectingState:
        if (now - r.attemptAtMs > LabWatch::kTimeoutMs) {
            r.watchError = QStringLiteral("no answer within %1 ms").arg(LabWatch::kTimeoutMs);
            r.watch->disconnectDevice();
        }
        break;
    case QModbusDevice::ConnectedState: poll(index); break;
    default: break;
    }
}

void LabWatchWorker::open(int index) {
    Robot& r = *m_robots[static_cast<std::size_t>(index)];
    if (!r.watch) {
        r.watch = newClient(r.address.host, r.address.observerPort, this);
        connect(r.watch, &QModbusDevice::stateChanged, this,
                [this, index](QModbusDevice::State s) { onWatchState(index, s); });
        connect(r.watch, &QModbusDevice::errorOccurred, this, [this, index] {
            Robot& robot = *m_robots[static_cast<std::size_t>(index)];
            robot.watchError = robot.watch->errorString();
        });
    }
    r.watchError.clear();
    r.attemptAtMs = m_clock.elapsed();
    if (!r.watch->connectDevice()) {
        r.retryAtMs = r.attemptAtMs + LabWatch::kRetryMs;
        setState(index, WatchState::Unreachable, r.watch->errorString());
    }
}

void LabWatchWorker::onWatchState(int index, QModbusDevice::State state) {
    Robot& r = *m_robots[static_cast<std::size_t>(index)];
    if (state == QModbusDevice::ConnectedState) {
        poll(index); // Connected is said by the first reading
    } else if (state == QModbusDevice::UnconnectedState) {
        r.polling = false;
        r.retryAtMs = m_clock.elapsed() + LabWatch::kRetryMs;
        setState(index, WatchState::Unreachable,
                 r.watchError.isEmpty() ? QStringLiteral("connection closed") : r.watchError);
    }
}

void LabWatchWorker::poll(int index) {
    Robot& r = *m_robots[static_cast<std::size_t>(index)];
    if (r.polling) {
        return;
    }
    QModbusReply* reply = r.watch->sendReadRequest(
        QModbusDataUnit(QModbusDataUnit::InputRegisters, 0, regs::kInputCount), kUnitId);
    if (!reply) {
        return; // the client says why through errorOccurred / stateChanged
    }
    r.polling = true;
    onFinished(reply, [this, index, reply] {
        Robot& robot = *m_robots[static_cast<std::size_t>(index)];
        robot.polling = false;
        const QString error = replyError(reply);
        const QVector<quint16> v = reply->result().values();
        if (!error.isEmpty() || v.size() < regs::kInputCount) {
            setState(index, WatchState::Unreachable, error);
            return;
        }
        WatchReading reading;
        auto word = [&v](int at) { return v[at]; };
        for (int k = 0; k < 3; ++k) {
            reading.anglesDeg[static_cast<std::size_t>(k)] = static_cast<double>(regs::decodeFloat(
                word(regs::kInputAngles + 2 * k), word(regs::kInputAngles + 2 * k + 1)));
            reading.positionMm[static_cast<std::size_t>(k)] = static_cast<double>(regs::decodeFloat(
                word(regs::kInputPosition + 2 * k), word(regs::kInputPosition + 2 * k + 1)));
        }
        reading.status = word(regs::kInputStatus);
        reading.completedSequence = word(regs::kInputCompletedSequence);
        reading.mapVersion = word(regs::kInputMapVersion);
        reading.hasCounters = robot.hasCounters;
        reading.counters = robot.counters;
        setState(index, WatchState::Connected, {});
        toFront([index, reading](LabWatch& front) { emit front.readingReceived(index, reading); });
        if (reading.mapVersion >= 3 && robot.polls++ % LabWatch::kCountersEvery == 0) {
            pollCounters(index);
        }
    });
}

void LabWatchWorker::pollCounters(int index) {
    Robot& r = *m_robots[static_cast<std::size_t>(index)];
    QModbusReply* reply = r.watch->sendReadRequest(
        QModbusDataUnit(QModbusDataUnit::InputRegisters, regs::kInputPlaced,
                        static_cast<quint16>(r.counters.size())),
        kUnitId);
    if (!reply) {
        return;
    }
    r.polling = true; // one request in flight per robot, the counters' included
    onFinished(reply, [this, index, reply] {
        Robot& robot = *m_robots[static_cast<std::size_t>(index)];
        robot.polling = false;
        const QVector<quint16> v = reply->result().values();
        // A robot that answers without them (an exception) has no work cell: no counters.
        robot.hasCounters =
            replyError(reply).isEmpty() && v.size() == static_cast<int>(robot.counters.size());
        for (std::size_t k = 0; robot.hasCounters && k < robot.counters.size(); ++k) {
            robot.counters[k] = v[static_cast<int>(k)];
        }
    });
}

void LabWatchWorker::setState(int index, WatchState state, const QString& reason) {
    Robot& r = *m_robots[static_cast<std::size_t>(index)];
    if (r.state == state && state == WatchState::Connected) {
        return; // said once per connection
    }
    r.state = state;
    toFront(
        [index, state, reason](LabWatch& front) { emit front.stateChanged(index, state, reason); });
}

void LabWatchWorker::write(int index, const QModbusDataUnit& unit) {
    if (index < 0 || static_cast<std::size_t>(index) >= m_robots.size()) {
        return;
    }
    Robot& r = *m_robots[static_cast<std::size_t>(index)];
    if (r.address.instructorPort == 0) {
        writeDone(index, false, QStringLiteral("no instructor port in the roster"));
        return;
    }
    r.writes.push_back(unit);
    openDesk(index);
    nextWrite(index);
}

void LabWatchWorker::openDesk(int index) {
    Robot& r = *m_robots[static_cast<std::size_t>(index)];
    if (!r.desk) {
        r.desk = newClient(r.address.host, r.address.instructorPort, this);
        connect(r.desk, &QModbusDevice::errorOccurred, this, [this, index] {
            Robot& robot = *m_robots[static_cast<std::size_t>(index)];
            robot.deskError = robot.desk->errorString();
        });
        connect(r.desk, &QModbusDevice::stateChanged, this, [this, index](QModbusDevice::State s) {
            Robot& robot = *m_robots[static_cast<std::size_t>(index)];
            if (s == QModbusDevice::ConnectedState) {
                nextWrite(index);
            } else if (s == QModbusDevice::UnconnectedState) {
                // What waits is not sent on a later connection: the instructor acts again.
                const QString why = robot.deskError.isEmpty() ? QStringLiteral("connection closed")
                                                              : robot.deskError;
                const std::size_t lost = robot.writes.size();
                robot.writes.clear();
                robot.writing = false;
                for (std::size_t k = 0; k < lost; ++k) {
                    writeDone(index, false, why);
                }
            }
        });
    }
    if (r.desk->state() == QModbusDevice::UnconnectedState) {
        r.deskError.clear();
        if (!r.desk->connectDevice()) {
            r.deskError = r.desk->errorString();
            return;
        }
        QTimer::singleShot(LabWatch::kTimeoutMs, r.desk, [desk = r.desk, this, index] {
            if (desk->state() == QModbusDevice::ConnectingState) {
                m_robots[static_cast<std::size_t>(index)]->deskError =
                    QStringLiteral("no answer within %1 ms").arg(LabWatch::kTimeoutMs);
                desk->disconnectDevice();
            }
        });
    }
}

void LabWatchWorker::nextWrite(int index) {
    Robot& r = *m_robots[static_cast<std::size_t>(index)];
    if (r.writing || r.writes.empty() || r.desk->state() != QModbusDevice::ConnectedState) {
        return;
    }
    QModbusReply* reply = r.desk->sendWriteRequest(r.writes.front(), kUnitId);
    r.writes.pop_front();
    if (!reply) {
        writeDone(index, false, r.desk->errorString());
        nextWrite(index);
        return;
    }
    r.writing = true;
    onFinished(reply, [this, index, reply] {
        m_robots[static_cast<std::size_t>(index)]->writing = false;
        const QString error = replyError(reply);
        writeDone(index, error.isEmpty(), error);
        nextWrite(index);
    });
}

void LabWatchWorker::writeDone(int index, bool ok, const QString& error) {
    toFront(
        [index, ok, error](LabWatch& front) { emit front.instructorWriteDone(index, ok, error); });
}

LabWatch::LabWatch(QObject* parent)
    : QObject(parent)
    , m_worker(new LabWatchWorker(this)) {
    m_thread.setObjectName(QStringLiteral("lab-watch"));
    m_worker->moveToThread(&m_thread);
    m_thread.start();
}

LabWatch::~LabWatch() {
    // The worker and its clients go in their own thread, before it stops.
    LabWatchWorker* worker = m_worker;
    QMetaObject::invokeMethod(
        worker, [worker] { delete worker; }, Qt::BlockingQueuedConnection);
    m_thread.quit();
    m_thread.wait();
}

int LabWatch::pollIntervalFor(int robots) {
    // Each robot costs 1 + 1/kCountersEvery requests per interval.
    const int spread =
        robots * 1000 * (kCountersEvery + 1) / (kCountersEvery * kMaxRequestsPerSecond);
    return std::clamp(spread, kFastestPollMs, kSlowestPollMs);
}

void LabWatch::watch(const std::vector<WatchedRobot>& robots) {
    LabWatchWorker* worker = m_worker;
    QMetaObject::invokeMethod(
        worker, [worker, robots] { worker->watch(robots); }, Qt::QueuedConnection);
}

void LabWatch::writeInstructorRegisters(int robot, int address, const QVector<quint16>& values) {
    LabWatchWorker* worker = m_worker;
    const QModbusDataUnit unit(QModbusDataUnit::HoldingRegisters, address, values);
    QMetaObject::invokeMethod(
        worker, [worker, robot, unit] { worker->write(robot, unit); }, Qt::QueuedConnection);
}

void LabWatch::writeInstructorCoil(int robot, int address, bool on) {
    LabWatchWorker* worker = m_worker;
    QModbusDataUnit unit(QModbusDataUnit::Coils, address, 1);
    unit.setValue(0, on ? 1 : 0);
    QMetaObject::invokeMethod(
        worker, [worker, robot, unit] { worker->write(robot, unit); }, Qt::QueuedConnection);
}

} // namespace deltalab::link
