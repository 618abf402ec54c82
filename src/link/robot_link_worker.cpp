#include "robot_link_worker.h"

#include <algorithm>
#include <cmath>

#include <QHostAddress>
#include <QModbusReply>
#include <QModbusTcpClient>
#include <QTcpSocket>
#include <QTimer>
#include <QVariant>

#include <deltalab/core/delta_geometry.h>
#include <deltalab/core/register_table.h>

namespace deltalab::link {

namespace regs = core::regs;

namespace {

/// Margin on top of QModbusClient's own timeout × tries before the watchdog abandons a reply
/// that never finished (a truncated response can leave one hanging, docs/design.md §9).
constexpr int kWatchdogMarginMs = 250;
/// A connection attempt that has not succeeded after this many request timeouts is aborted.
constexpr int kConnectTimeoutFactor = 4;
/// Most registers one FC03 request may read (Modbus application protocol, 6.3).
constexpr int kMaxReadRegisters = 125;
/// Most registers one FC16 request may write (Modbus application protocol, 6.12).
constexpr int kMaxWriteRegisters = 123;
/// Exceptions that say the server could not act on any request just now (Modbus application
/// protocol, 7): a target answered with one of them is sent again, not refused.
constexpr int kExceptionServerFailure = 4;
constexpr int kExceptionServerBusy = 6;

int functionCode(QModbusDataUnit::RegisterType type, qsizetype count, bool write) {
    switch (type) {
    case QModbusDataUnit::Coils: return write ? (count == 1 ? 5 : 15) : 1;
    case QModbusDataUnit::DiscreteInputs: return 2;
    case QModbusDataUnit::HoldingRegisters: return write ? (count == 1 ? 6 : 16) : 3;
    case QModbusDataUnit::InputRegisters: return 4;
    default: return 0;
    }
}

/// Holding 0–5: the target the robot holds.
QModbusDataUnit poseUnit() {
    return QModbusDataUnit(QModbusDataUnit::HoldingRegisters, regs::kHoldTarget,
                           regs::kHoldTargetCount);
}

QVector<quint16> valuesOf(const QModbusDataUnit& unit) {
    return unit.values(); // by value: never iterate two temporaries' begin() and end()
}

QString exceptionText(int code) {
    const QString name = modbusExceptionName(code);
    return name.isEmpty() ? QStringLiteral("exception %1").arg(code) : name;
}

/// "04", "0B".
QString hexCode(int code) {
    return QStringLiteral("%1").arg(code, 2, 16, QLatin1Char('0')).toUpper();
}

/// A motion write the robot refused because its own panel drives it (map version 4).
bool refusedForLocalControl(int code, const RobotFeedback& feedback) {
    return code == 2 && feedback.localControl();
}

const QString kLocalControlRefusal =
    QStringLiteral("the robot is under local control on its panel: motion from the pendant is "
                   "refused");

} // namespace

QString modbusExceptionSentence(int code) {
    return QStringLiteral("exception %1 (%2)").arg(hexCode(code), exceptionText(code));
}

QString modbusExceptionName(int code) {
    switch (code) {
    case 1: return QStringLiteral("illegal function");
    case 2: return QStringLiteral("illegal data address");
    case 3: return QStringLiteral("illegal data value");
    case 4: return QStringLiteral("server device failure");
    case 5: return QStringLiteral("acknowledge");
    case 6: return QStringLiteral("server busy");
    case 10: return QStringLiteral("gateway path unavailable");
    case 11: return QStringLiteral("gateway target failed to respond");
    default: return {};
    }
}

QString attemptReason(const LinkSettings& settings) {
    return QStringLiteral("%1:%2").arg(settings.host).arg(settings.port);
}

const char* toString(LinkState state) {
    switch (state) {
    case LinkState::Disconnected: return "disconnected";
    case LinkState::Connecting: return "connecting";
    case LinkState::Connected: return "connected";
    case LinkState::Reconnecting: return "reconnecting";
    case LinkState::Error: return "error";
    }
    return "unknown";
}

RobotLinkWorker::RobotLinkWorker(QObject* parent)
    : QObject(parent) {}

RobotLinkWorker::~RobotLinkWorker() {
    if (m_client) {
        m_client->disconnect(this);
        m_client->disconnectDevice();
    }
}

void RobotLinkWorker::start(const LinkSettings& settings) {
    if (!m_client) {
        // Created here, in the link thread, on first use (QModbus must live where it is used).
        m_clock.start();
        m_client = new QModbusTcpClient(this);
        connect(m_client, &QModbusDevice::stateChanged, this,
                &RobotLinkWorker::onDeviceStateChanged);
        connect(m_client, &QModbusDevice::errorOccurred, this, &RobotLinkWorker::onDeviceError);
        const auto timer = [this](bool singleShot, auto onTimeout) {
            auto* t = new QTimer(this);
            t->setSingleShot(singleShot);
            connect(t, &QTimer::timeout, this, onTimeout);
            return t;
        };
        m_pollTimer = timer(false, &RobotLinkWorker::onPollTimer);
        m_watchdog = timer(true, &RobotLinkWorker::onWatchdog);
        m_reconnectTimer = timer(true, &RobotLinkWorker::openConnection);
        m_holdTimer = timer(true, &RobotLinkWorker::pump);
        m_settleTimer = timer(true, [this] {
            if (m_await) {
                m_urgentReads.push_back(RequestKind::ReadCoils);
                pump();
            }
        });
        m_settleTimer->setTimerType(Qt::PreciseTimer); // never early: see readStatusAfterAck()
        m_connectTimer = timer(true, [this] {
            if (m_client->state() != QModbusDevice::ConnectedState) {
                connectionLost(QStringLiteral("connection attempt timed out"));
            }
        });
    }
    m_settings = settings;
    m_kinematics.reset();
    if (settings.geometry) {
        m_kinematics.emplace(*settings.geometry);
    }
    m_userStopped = false;
    m_gaveUp = false;
    m_lastError.clear();
    m_everConnected = false;
    m_backoffMs = m_settings.reconnectMinMs;
    m_reconnectTimer->stop();
    if (m_client->state() != QModbusDevice::UnconnectedState) {
        // Re-connecting with new settings: close first; onDeviceStateChanged opens the new
        // connection at once (a close asked for is no lost connection to retry).
        m_reopening = true;
        m_client->disconnectDevice();
        return;
    }
    openConnection();
}

void RobotLinkWorker::stop() {
    m_userStopped = true;
    m_reopening = false;
    failQueuedCommands(QStringLiteral("disconnected"));
    m_await.reset();
    if (m_reconnectTimer) {
        m_reconnectTimer->stop();
        m_connectTimer->stop();
        m_pollTimer->stop();
        m_settleTimer->stop();
    }
    if (m_client && m_client->state() != QModbusDevice::UnconnectedState) {
        m_client->disconnectDevice();
    } else {
        setState(LinkState::Disconnected, {});
    }
}

void RobotLinkWorker::openConnection() {
    if (m_userStopped || m_gaveUp) {
        return;
    }
    // QModbusTcpClient parses "host:port" as a URL: an IPv6 literal needs its brackets.
    QString host = m_settings.host;
    if (!host.startsWith(QLatin1Char('[')) &&
        QHostAddress(host).protocol() == QAbstractSocket::IPv6Protocol) {
        host = QLatin1Char('[') + host + QLatin1Char(']');
    }
    m_client->setConnectionParameter(QModbusDevice::NetworkAddressParameter, host);
    m_client->setConnectionParameter(QModbusDevice::NetworkPortParameter,
                                     static_cast<int>(m_settings.port));
    m_client->setTimeout(m_settings.timeoutMs);
    m_client->setNumberOfRetries(m_settings.retries);
    setState(m_everConnected ? LinkState::Reconnecting : LinkState::Connecting,
             attemptReason(m_settings));
    m_connectTimer->start(std::max(1000, kConnectTimeoutFactor * m_settings.timeoutMs));
    if (!m_client->connectDevice()) {
        connectionLost(m_client->errorString());
    }
}

void RobotLinkWorker::onDeviceStateChanged(QModbusDevice::State state) {
    if (state == QModbusDevice::ConnectedState) {
        m_connectTimer->stop();
        if (!m_socketWatched) {
            // QModbusTcpClient's socket is its child; it reads every byte first, this only
            // notes that some came (see m_bytesSinceSend).
            if (auto* socket = m_client->findChild<QTcpSocket*>()) {
                m_socketWatched = true;
                connect(socket, &QIODevice::readyRead, this, [this] { m_bytesSinceSend = true; });
            }
        }
        m_everConnected = true;
        m_backoffMs = m_settings.reconnectMinMs;
        m_consecutiveTimeouts = 0;
        m_support = MapSupport::Unknown;
        m_poseReadable = true;
        m_pollStages.clear();
        m_urgentReads.clear();
        m_readBackDone = false;
        m_readBackExpected.clear();
        m_feedback = RobotFeedback{};
        // Detect the map first; Connected is announced once we know what the server offers.
        issue(
            RequestKind::Detect,
            QModbusDataUnit(QModbusDataUnit::InputRegisters, regs::kInputAngles, regs::kInputCount),
            false);
    } else if (state == QModbusDevice::UnconnectedState) {
        m_connectTimer->stop();
        m_pollTimer->stop();
        m_watchdog->stop();
        if (m_inFlight && m_inFlight->reply) {
            m_inFlight->reply->disconnect(this);
            m_inFlight->reply->deleteLater();
        }
        // The fate of anything not acknowledged is unknown: its sender decides what to resend.
        // Everything queued goes too, so that nothing issued after a lost command overtakes it
        // once the link is back. The state change goes out first: a sender hears that the
        // link dropped before it hears that its commands were lost with it.
        std::optional<Command> inFlight;
        if (m_inFlight) {
            inFlight = m_inFlight->command;
        }
        m_inFlight.reset();
        std::deque<Command> queued;
        queued.swap(m_commands);
        m_pollStages.clear();
        m_urgentReads.clear();
        m_settleTimer->stop();
        m_await.reset();
        if (m_userStopped) {
            setState(LinkState::Disconnected, {});
        } else if (m_reopening) {
            m_reopening = false;
            m_stateReasonPending.clear();
            openConnection();
        } else {
            scheduleReconnect();
        }
        const QString reason = QStringLiteral("connection closed");
        if (inFlight) {
            failCommand(*inFlight, reason);
        }
        for (const Command& c : queued) {
            failCommand(c, reason);
        }
    }
}

void RobotLinkWorker::onDeviceError(QModbusDevice::Error error) {
    if (error == QModbusDevice::ConnectionError && m_state != LinkState::Connected) {
        // Refused or unreachable: the state change to Unconnected follows and reconnects.
        m_stateReasonPending = m_client->errorString();
    }
}

void RobotLinkWorker::connectionLost(const QString& reason) {
    m_stateReasonPending = reason;
    if (m_client->state() != QModbusDevice::UnconnectedState) {
        m_client->disconnectDevice(); // onDeviceStateChanged(Unconnected) takes over
    } else {
        onDeviceStateChanged(QModbusDevice::UnconnectedState);
    }
}

void RobotLinkWorker::giveUp(const QString& reason) {
    m_gaveUp = true;
    m_await.reset(); // never "reached" from values that cannot be trusted
    m_pollStages.clear();
    m_urgentReads.clear();
    reportError(reason);
    connectionLost(reason);
}

void RobotLinkWorker::scheduleReconnect() {
    QString reason =
        m_stateReasonPending.isEmpty() ? QStringLiteral("connection closed") : m_stateReasonPending;
    m_stateReasonPending.clear();
    // Qt's socket errors end in a full stop ("TCP socket error (Connection refused)."); the
    // reason becomes a clause of a longer sentence here.
    while (reason.endsWith(QLatin1Char('.'))) {
        reason.chop(1);
    }
    if (!m_settings.autoReconnect || m_gaveUp) {
        setState(LinkState::Error, reason);
        return;
    }
    setState(m_everConnected ? LinkState::Reconnecting : LinkState::Connecting,
             QStringLiteral("%1; retrying in %2 ms").arg(reason).arg(m_backoffMs));
    m_reconnectTimer->start(m_backoffMs);
    m_backoffMs = std::min(m_settings.reconnectMaxMs, std::max(1, m_backoffMs * 2));
}

void RobotLinkWorker::setState(LinkState state, const QString& reason) {
    if (state == m_state && state != LinkState::Reconnecting && state != LinkState::Connecting) {
        return;
    }
    m_state = state;
    emit stateChanged(state, reason);
}

void RobotLinkWorker::sendTarget(const core::JointAngles& targetDeg,
                                 const Eigen::Vector3d& speedsDegPerS, quint16 sequence,
                                 bool replaceable) {
    if (m_state != LinkState::Connected) {
        // Sent before the sender heard that the link dropped (the signals cross): its fate is
        // the same as a target pending at the drop. Kept, it would go out after the reconnect,
        // before the sender even knows the link is back — while a replay is paused, say.
        return;
    }
    const Target target{targetDeg, speedsDegPerS, sequence, replaceable};
    if (replaceable && !m_commands.empty() && m_commands.back().kind == Command::Kind::Target &&
        m_commands.back().target.replaceable) {
        // A jog step directly after another not yet sent: it replaces it (latest wins). A
        // replay's or a program's target is never dropped.
        m_commands.back().target = target;
        m_commands.back().heldUntilMs = 0;
    } else {
        Command c;
        c.kind = Command::Kind::Target;
        c.target = target;
        m_commands.push_back(c);
    }
    pump();
}

void RobotLinkWorker::setOverride(int percent) {
    m_overridePercent = std::clamp(percent, 1, 100);
}

void RobotLinkWorker::writeCoil(int address, bool on, quint64 requestId) {
    Command c = Command::of(Command::Kind::Coil, address, requestId);
    c.on = on;
    // Never merged with an earlier write of the same coil: a program's ON then OFF (a pulse)
    // must both reach the robot, in their place among the other commands.
    queue(c);
}

namespace {

/// Why `count` registers at `address` cannot be one request of at most `max` ("bad read: …"),
/// empty when they can.
QString badSpan(const char* what, int address, int count, int max) {
    const bool bad = address < 0 || count < 1 || count > max || address + count > 0x10000;
    return bad ? QStringLiteral("bad %1: %2 registers at %3")
                     .arg(QLatin1String(what))
                     .arg(count)
                     .arg(address)
               : QString();
}

} // namespace

void RobotLinkWorker::readInputRegisters(int address, int count, quint64 requestId) {
    readRegisters(address, count, requestId, true);
}

void RobotLinkWorker::readHoldingRegisters(int address, int count, quint64 requestId) {
    readRegisters(address, count, requestId, false);
}

void RobotLinkWorker::emitRegistersRead(const Command& c, const QVector<quint16>& values, bool ok,
                                        const QString& error) {
    if (c.input) {
        emit inputRegistersRead(c.id, values, ok, error);
    } else {
        emit holdingRegistersRead(c.id, values, ok, error);
    }
}

void RobotLinkWorker::readRegisters(int address, int count, quint64 requestId, bool input) {
    Command c = Command::of(Command::Kind::ReadHolding, address, requestId);
    c.input = input;
    c.count = count;
    queue(c, badSpan("read", address, count, kMaxReadRegisters));
}

void RobotLinkWorker::writeHoldingRegisters(int address, const QVector<quint16>& values,
                                            quint64 requestId) {
    Command c = Command::of(Command::Kind::WriteHolding, address, requestId);
    c.values = values;
    queue(c, badSpan("write", address, static_cast<int>(values.size()), kMaxWriteRegisters));
}

void RobotLinkWorker::queue(const Command& c, const QString& problem) {
    if (!problem.isEmpty() || m_state != LinkState::Connected) {
        failCommand(c, problem.isEmpty() ? QStringLiteral("not connected") : problem);
        return;
    }
    m_commands.push_back(c);
    pump();
}

void RobotLinkWorker::retryFirst(Command command, qint64 heldUntilMs) {
    if (command.kind == Command::Kind::Target && !m_commands.empty() &&
        m_commands.front().kind == Command::Kind::Target) {
        return; // a newer target was issued right after it: that one replaces it
    }
    command.heldUntilMs = heldUntilMs;
    m_commands.push_front(std::move(command));
}

void RobotLinkWorker::failCommand(const Command& c, const QString& reason) {
    switch (c.kind) {
    case Command::Kind::Target:
        break; // its sender learns of the drop from stateChanged and decides
    case Command::Kind::Coil: emit coilWritten(c.address, c.on, false, reason, c.id); break;
    case Command::Kind::WriteHolding: emit holdingRegistersWritten(c.id, false, 0, reason); break;
    case Command::Kind::ReadHolding: emitRegistersRead(c, {}, false, reason); break;
    }
}

void RobotLinkWorker::failQueuedCommands(const QString& reason) {
    std::deque<Command> dropped;
    dropped.swap(m_commands); // a slot reacting to the failure may queue new commands
    for (const Command& c : dropped) {
        failCommand(c, reason);
    }
}

void RobotLinkWorker::setPollInterval(int milliseconds) {
    m_settings.pollIntervalMs = std::max(5, milliseconds);
    if (m_pollTimer && m_pollTimer->isActive()) {
        m_pollTimer->start(m_settings.pollIntervalMs);
    }
}

void RobotLinkWorker::onPollTimer() {
    if (!m_pollStages.empty() || m_support == MapSupport::Unknown) {
        return; // the previous cycle is still running: skip rather than pile up
    }
    if (m_support == MapSupport::Extended) {
        m_pollStages = {RequestKind::ReadInputs, RequestKind::ReadCoils, RequestKind::ReadDiscrete};
    } else if (m_poseReadable) {
        // The original block reports no actual angles: the target it holds is the pose, read
        // every cycle so that motion starts where the robot is, whoever moved it last.
        m_pollStages = {RequestKind::ReadPose, RequestKind::ReadCoils};
    } else {
        m_pollStages = {RequestKind::ReadCoils};
    }
    pump();
}

QModbusDataUnit RobotLinkWorker::targetUnit(const Target& t) const {
    const bool extended = m_support == MapSupport::Extended;
    QModbusDataUnit unit(QModbusDataUnit::HoldingRegisters, regs::kHoldTarget,
                         extended ? regs::kHoldMoveBlockCount : regs::kHoldTargetCount);
    for (int i = 0; i < 3; ++i) {
        const auto words = regs::encodeFloat(static_cast<float>(t.angles[i]), m_settings.wordOrder);
        unit.setValue(2 * i, words[0]);
        unit.setValue(2 * i + 1, words[1]);
    }
    if (extended) {
        for (int i = 0; i < 3; ++i) {
            const auto words =
                regs::encodeFloat(static_cast<float>(t.speeds[i]), m_settings.wordOrder);
            unit.setValue(regs::kHoldSpeed + 2 * i, words[0]);
            unit.setValue(regs::kHoldSpeed + 2 * i + 1, words[1]);
        }
        unit.setValue(regs::kHoldSequence, t.sequence);
        unit.setValue(regs::kHoldOverride, static_cast<quint16>(m_overridePercent));
    }
    return unit;
}

void RobotLinkWorker::pump() {
    if (m_inFlight || !m_client || m_client->state() != QModbusDevice::ConnectedState ||
        m_support == MapSupport::Unknown) {
        return;
    }
    // The status read that answers a target just acknowledged goes first: the replay's or the
    // program's next target follows it at once when it shows the move reached, instead of
    // waiting for the next poll.
    if (!m_urgentReads.empty()) {
        const RequestKind kind = m_urgentReads.front();
        m_urgentReads.pop_front();
        issueRead(kind);
        return;
    }
    // Commands go before the next poll stage, strictly in the order they were issued; one
    // leaves the queue only once its request is really on the wire.
    if (!m_commands.empty()) {
        const qint64 heldFor = m_commands.front().heldUntilMs - nowMs();
        if (heldFor <= 0) {
            issueFirstCommand();
            return;
        }
        // Held (the server was busy): nothing issued after it may overtake it, but the poll
        // goes on meanwhile.
        if (!m_holdTimer->isActive()) {
            m_holdTimer->start(static_cast<int>(heldFor));
        }
    }
    if (!m_pollStages.empty()) {
        const RequestKind kind = m_pollStages.front();
        m_pollStages.pop_front();
        issueRead(kind);
    }
}

void RobotLinkWorker::issueRead(RequestKind kind) {
    switch (kind) {
    case RequestKind::ReadInputs:
        issue(
            kind,
            QModbusDataUnit(QModbusDataUnit::InputRegisters, regs::kInputAngles, regs::kInputCount),
            false);
        break;
    case RequestKind::ReadCoils:
        issue(kind,
              QModbusDataUnit(QModbusDataUnit::Coils, 0,
                              m_support == MapSupport::Extended ? regs::kCoilCount
                                                                : regs::kOriginalCoilCount),
              false);
        break;
    case RequestKind::ReadDiscrete:
        issue(kind,
              QModbusDataUnit(QModbusDataUnit::DiscreteInputs, regs::kDiscreteInputs,
                              regs::kDigitalInputCount),
              false);
        break;
    case RequestKind::ReadPose:
    case RequestKind::ReadBack: issue(kind, poseUnit(), false); break;
    case RequestKind::ReadGeometry: {
        const regs::Span span = regs::geometrySpan();
        issue(kind, QModbusDataUnit(QModbusDataUnit::HoldingRegisters, span.first, span.count),
              false);
        break;
    }
    default: break;
    }
}

void RobotLinkWorker::readStatusAfterAck(const QModbusDataUnit& sent) {
    if (m_support == MapSupport::Extended) {
        if (!m_readBackDone) {
            // Once per connection: the robot must hold what was sent, word for word.
            m_readBackDone = true;
            m_readBackExpected = valuesOf(sent).mid(0, regs::kHoldTargetCount);
            m_urgentReads.push_back(RequestKind::ReadBack);
        }
        m_urgentReads.push_back(RequestKind::ReadInputs);
    } else {
        // A precise timer never fires early, so the read it triggers is sent at least the
        // settle delay after the acknowledgement, as handleRead() requires.
        m_settleTimer->start(m_settings.settleDelayMs);
    }
}

bool RobotLinkWorker::issueFirstCommand() {
    const Command& c = m_commands.front();
    bool sent = false;
    switch (c.kind) {
    case Command::Kind::Target:
        sent = issue(RequestKind::WriteTarget, targetUnit(c.target), true);
        break;
    case Command::Kind::Coil: {
        QModbusDataUnit unit(QModbusDataUnit::Coils, c.address, 1);
        unit.setValue(0, c.on ? 1 : 0);
        sent = issue(RequestKind::WriteCoil, unit, true);
        break;
    }
    case Command::Kind::WriteHolding:
        sent = issue(RequestKind::WriteHolding,
                     QModbusDataUnit(QModbusDataUnit::HoldingRegisters, c.address, c.values), true);
        break;
    case Command::Kind::ReadHolding:
        sent = issue(RequestKind::ReadHolding,
                     QModbusDataUnit(c.input ? QModbusDataUnit::InputRegisters
                                             : QModbusDataUnit::HoldingRegisters,
                                     c.address, static_cast<quint16>(c.count)),
                     false);
        break;
    }
    if (sent) {
        m_inFlight->command = c;
        m_inFlight->command->heldUntilMs = 0;
        m_commands.pop_front();
    }
    return sent;
}

bool RobotLinkWorker::issue(RequestKind kind, const QModbusDataUnit& unit, bool write) {
    QModbusReply* reply = write ? m_client->sendWriteRequest(unit, m_settings.unitId)
                                : m_client->sendReadRequest(unit, m_settings.unitId);
    if (!reply) {
        // Not connected after all (QModbusClient returns nullptr): the state change follows.
        return false;
    }
    m_bytesSinceSend = false;
    InFlight f;
    f.reply = reply;
    f.kind = kind;
    f.id = m_nextRequestId++;
    f.sentMs = nowMs();
    f.sentNs = m_clock.nsecsElapsed();
    f.unit = unit;
    m_inFlight = f;
    if (reply->isFinished()) {
        // Broadcast replies and local errors finish at once: handle on the next event-loop turn.
        QTimer::singleShot(0, this, [this, reply] { finishInFlight(reply, false); });
    } else {
        connect(reply, &QModbusReply::finished, this, &RobotLinkWorker::onReplyFinished);
    }
    m_watchdog->start(m_settings.timeoutMs * (m_settings.retries + 1) + kWatchdogMarginMs);
    return true;
}

void RobotLinkWorker::onReplyFinished() {
    finishInFlight(qobject_cast<QModbusReply*>(sender()), false);
}

void RobotLinkWorker::onWatchdog() {
    if (m_inFlight) {
        finishInFlight(m_inFlight->reply, true);
    }
}

void RobotLinkWorker::finishInFlight(QModbusReply* reply, bool timedOut) {
    // Each reply is handled once: a reply can report finished again when the socket closes.
    if (!m_inFlight || m_inFlight->reply != reply) {
        if (reply) {
            reply->disconnect(this);
            reply->deleteLater();
        }
        return;
    }
    m_watchdog->stop();
    const InFlight f = *m_inFlight;
    m_inFlight.reset();
    if (reply) {
        reply->disconnect(this);
        if (timedOut && !reply->isFinished()) {
            // Abandoned: let it delete itself whenever it finishes (or with the client).
            connect(reply, &QModbusReply::finished, reply, &QObject::deleteLater);
        } else {
            reply->deleteLater();
        }
    }

    TrafficEntry entry;
    entry.timestampMs = f.sentMs;
    const bool isWrite = f.kind == RequestKind::WriteTarget || f.kind == RequestKind::WriteCoil ||
                         f.kind == RequestKind::WriteHolding;
    entry.functionCode = functionCode(f.unit.registerType(), f.unit.valueCount(), isWrite);
    entry.address = f.unit.startAddress();
    entry.count = static_cast<int>(f.unit.valueCount());
    // In ns: a loopback request takes well under a millisecond.
    entry.roundTripMs = static_cast<double>(m_clock.nsecsElapsed() - f.sentNs) * 1e-6;

    const bool ok = !timedOut && reply && reply->error() == QModbusDevice::NoError;
    QModbusDataUnit result;
    bool consistent = ok;
    if (ok && !isWrite) {
        // QModbus checks little in responses: the address and the count are checked here.
        result = reply->result();
        consistent = result.startAddress() == f.unit.startAddress() &&
                     result.valueCount() >= f.unit.valueCount() &&
                     reply->serverAddress() == m_settings.unitId;
    }
    entry.ok = consistent;
    if (isWrite) {
        entry.values = valuesOf(f.unit); // what was sent, refused or not
    }
    if (ok && consistent) {
        if (!isWrite) {
            entry.values = valuesOf(result).mid(0, entry.count);
        }
    } else if (timedOut) {
        entry.error = QStringLiteral("no reply (watchdog)");
    } else if (!reply) {
        entry.error = QStringLiteral("request not sent");
    } else if (!ok) {
        entry.error = reply->errorString();
        if (reply->error() == QModbusDevice::ProtocolError) {
            entry.exceptionCode = static_cast<int>(reply->rawResult().exceptionCode());
            entry.error = exceptionText(entry.exceptionCode);
        }
    } else {
        entry.error =
            QStringLiteral("the answer does not fit the request: unit %1, %2 values at %3")
                .arg(reply->serverAddress())
                .arg(result.valueCount())
                .arg(result.startAddress());
    }
    emit trafficLogged(entry);

    if (ok && consistent) {
        m_consecutiveTimeouts = 0;
        switch (f.kind) {
        case RequestKind::WriteTarget:
            m_await = AwaitReached{f.command->target.sequence, f.id, nowMs()};
            emit targetAccepted(f.command->target.sequence);
            readStatusAfterAck(f.unit);
            break;
        case RequestKind::WriteCoil:
            if (f.command->address == regs::kCoilLocalControl) {
                // Known before the next poll says so: a target sent right after is explained.
                m_feedback.status = static_cast<std::uint16_t>(
                    f.command->on ? m_feedback.status | regs::kStatusLocalControl
                                  : m_feedback.status & ~unsigned{regs::kStatusLocalControl});
            }
            emit coilWritten(f.command->address, f.command->on, true, {}, f.command->id);
            break;
        case RequestKind::ReadHolding: emitRegistersRead(*f.command, entry.values, true, {}); break;
        case RequestKind::WriteHolding:
            emit holdingRegistersWritten(f.command->id, true, 0, {});
            break;
        default: handleRead(f, result); break;
        }
    } else {
        handleRequestFailure(f, reply,
                             timedOut || (reply && reply->error() == QModbusDevice::TimeoutError),
                             ok ? entry.error : QString());
    }
    pump();
}

void RobotLinkWorker::reportError(const QString& message) {
    if (message.isEmpty() || message == m_lastError) {
        return;
    }
    m_lastError = message;
    emit errorOccurred(message);
}

QString RobotLinkWorker::describeFailure(const InFlight& f, QModbusReply* reply, bool timedOut,
                                         const QString& malformed) const {
    const int first = f.unit.startAddress();
    const int last = first + static_cast<int>(f.unit.valueCount()) - 1;
    const QString span =
        first == last ? QString::number(first) : QStringLiteral("%1–%2").arg(first).arg(last);
    QString what;
    switch (f.kind) {
    case RequestKind::Detect:
        what = QStringLiteral("the map detection (FC04 input %1)").arg(span);
        break;
    case RequestKind::WriteTarget: what = QStringLiteral("the move (holding %1)").arg(span); break;
    case RequestKind::WriteCoil: what = QStringLiteral("the write of coil %1").arg(span); break;
    case RequestKind::ReadInputs:
        what = QStringLiteral("the status read (FC04 input %1)").arg(span);
        break;
    case RequestKind::ReadCoils: what = QStringLiteral("the coil read (FC01 %1)").arg(span); break;
    case RequestKind::ReadDiscrete:
        what = QStringLiteral("the input read (FC02 %1)").arg(span);
        break;
    case RequestKind::ReadPose:
    case RequestKind::ReadBack:
    case RequestKind::ReadHolding:
        what = (f.command && f.command->input ? QStringLiteral("the read of input %1")
                                              : QStringLiteral("the read of holding %1"))
                   .arg(span);
        break;
    case RequestKind::ReadGeometry:
        what = QStringLiteral("the read of the robot's dimensions (holding %1)").arg(span);
        break;
    case RequestKind::WriteHolding:
        what = QStringLiteral("the write of holding %1").arg(span);
        break;
    }
    const bool exception = reply && !timedOut && reply->error() == QModbusDevice::ProtocolError;
    if (exception) {
        const int code = static_cast<int>(reply->rawResult().exceptionCode());
        if (code == 0x0B || code == 0x0A) {
            // A gateway (or deltasim) says that this unit id does not answer behind it.
            return QStringLiteral("unit %1 does not answer (exception %2, %3)")
                .arg(m_settings.unitId)
                .arg(hexCode(code), exceptionText(code));
        }
        if (f.kind == RequestKind::WriteTarget && refusedForLocalControl(code, m_feedback)) {
            return QStringLiteral("%1 (exception %2 to %3)")
                .arg(kLocalControlRefusal, hexCode(code), what);
        }
        return QStringLiteral("the robot answered %1 to %2")
            .arg(modbusExceptionSentence(code), what);
    }
    if (timedOut) {
        const int waitedMs = m_settings.timeoutMs * (m_settings.retries + 1);
        return m_bytesSinceSend
                   ? QStringLiteral("malformed reply to %1: bytes came back, but no valid answer "
                                    "within %2 ms (a wrong transaction id, or a reply cut short)")
                         .arg(what)
                         .arg(waitedMs)
                   : QStringLiteral("no reply to %1 within %2 ms").arg(what).arg(waitedMs);
    }
    if (!reply) {
        return {};
    }
    if (!malformed.isEmpty()) {
        return QStringLiteral("malformed reply to %1: %2").arg(what, malformed);
    }
    // What came back, as QModbus saw it: its function code and data bytes.
    const QModbusResponse raw = reply->rawResult();
    return QStringLiteral("malformed reply to %1: %2 (function %3, data %4)")
        .arg(what, reply->errorString(), hexCode(static_cast<int>(raw.functionCode())),
             QString::fromLatin1(raw.data().toHex(' ')));
}

void RobotLinkWorker::handleRequestFailure(const InFlight& f, QModbusReply* reply, bool timedOut,
                                           const QString& malformed) {
    const bool exception = reply && !timedOut && reply->error() == QModbusDevice::ProtocolError;
    const int code = exception ? static_cast<int>(reply->rawResult().exceptionCode()) : 0;
    const QString failure = describeFailure(f, reply, timedOut, malformed);
    const bool fresh = failure != m_lastError;
    reportError(failure);
    switch (f.kind) {
    case RequestKind::Detect:
        if (!timedOut && !(exception && (code == 1 || code == 2))) {
            // Busy, device failure, a unit the gateway cannot reach, a malformed reply: says
            // nothing about the map. Ask again a poll later; meanwhile the state says what the
            // robot answered.
            if (fresh) {
                // Still connecting (or reconnecting): TCP is up, the robot is not usable yet.
                setState(m_state == LinkState::Reconnecting ? LinkState::Reconnecting
                                                            : LinkState::Connecting,
                         failure);
            }
            QTimer::singleShot(m_settings.pollIntervalMs, this, [this, unit = f.unit] {
                if (!m_inFlight && m_support == MapSupport::Unknown && m_client &&
                    m_client->state() == QModbusDevice::ConnectedState) {
                    issue(RequestKind::Detect, unit, false);
                }
            });
            return;
        }
        if (exception) {
            // Illegal function or address: no input registers, the original lab robot's map.
            detectedOriginal(
                QStringLiteral("no input registers: %1").arg(modbusExceptionSentence(code)));
            return;
        }
        break;
    case RequestKind::ReadPose:
        if (m_state != LinkState::Connected) {
            if (exception) {
                // Connected all the same (the original block is writable), but nothing may
                // assume a pose: say so.
                m_poseReadable = false;
                announceConnected(QStringLiteral("original register block (%1); holding 0–5 not "
                                                 "readable (%2): the pose it holds is unknown")
                                      .arg(m_originalWhy, modbusExceptionSentence(code)));
                return;
            }
            if (!timedOut) {
                // A malformed reply: ask again a poll later.
                QTimer::singleShot(m_settings.pollIntervalMs, this, [this, unit = f.unit] {
                    if (!m_inFlight && m_support == MapSupport::Original &&
                        m_state != LinkState::Connected && m_client &&
                        m_client->state() == QModbusDevice::ConnectedState) {
                        issue(RequestKind::ReadPose, unit, false);
                    }
                });
                return;
            }
            if (++m_consecutiveTimeouts >= m_settings.maxConsecutiveTimeouts) {
                connectionLost(
                    QStringLiteral("%1 requests in a row timed out").arg(m_consecutiveTimeouts));
            } else {
                issue(RequestKind::ReadPose, f.unit, false);
            }
            return;
        }
        if (exception) {
            m_poseReadable = false; // the coil stage of this cycle still runs
            return;
        }
        m_pollStages.clear();
        break;
    case RequestKind::ReadGeometry:
        if (m_state == LinkState::Connected) {
            break; // a re-read: the next poll's mismatch is then final (trustInputs)
        }
        if (exception) {
            m_kinematics.reset();
            if (trustInputs()) {
                announceConnected(QStringLiteral("DeltaLab register map; its dimensions are not "
                                                 "readable (%1): its x, y, z are not checked")
                                      .arg(modbusExceptionSentence(code)));
            }
            return;
        }
        if (timedOut) {
            if (++m_consecutiveTimeouts >= m_settings.maxConsecutiveTimeouts) {
                connectionLost(
                    QStringLiteral("%1 requests in a row timed out").arg(m_consecutiveTimeouts));
            } else {
                issueRead(RequestKind::ReadGeometry);
            }
            return;
        }
        // A malformed reply: ask again a poll later.
        QTimer::singleShot(m_settings.pollIntervalMs, this, [this] {
            if (!m_inFlight && m_support == MapSupport::Extended &&
                m_state != LinkState::Connected && m_client &&
                m_client->state() == QModbusDevice::ConnectedState) {
                issueRead(RequestKind::ReadGeometry);
            }
        });
        return;
    case RequestKind::WriteTarget:
    case RequestKind::WriteCoil:
        if (exception && (code == kExceptionServerFailure || code == kExceptionServerBusy)) {
            // Not a verdict on the write: the server did not take it (docs/design.md §4 refuses
            // a bad target with 03). Sent again a poll later, unless a newer target replaces it;
            // nothing issued after it may go first.
            retryFirst(*f.command, nowMs() + m_settings.pollIntervalMs);
            return;
        }
        if (exception && f.kind == RequestKind::WriteTarget) {
            emit targetRefused(f.command->target.sequence, code,
                               refusedForLocalControl(code, m_feedback) ? kLocalControlRefusal
                                                                        : exceptionText(code));
            return;
        }
        if (exception) {
            emit coilWritten(f.command->address, f.command->on, false,
                             modbusExceptionSentence(code), f.command->id);
            return;
        }
        // Unknown whether it landed: sent again before anything issued after it, unless a newer
        // target replaced it.
        retryFirst(*f.command, 0);
        break;
    case RequestKind::ReadHolding:
    case RequestKind::WriteHolding: {
        // Not retried: the caller asked once and decides whether to ask again (after a timeout
        // a write may or may not have landed; the caller reads).
        const QString reason =
            exception  ? exceptionText(code)
            : timedOut ? QStringLiteral("no reply")
                       : (reply ? reply->errorString() : QStringLiteral("request not sent"));
        if (f.kind == RequestKind::ReadHolding) {
            emitRegistersRead(*f.command, {}, false, reason);
        } else {
            emit holdingRegistersWritten(f.command->id, false, code, reason);
        }
        if (exception) {
            return;
        }
        break;
    }
    default:
        m_pollStages.clear(); // drop the rest of this poll cycle; the next tick starts afresh
        if (exception) {
            return;
        }
        break;
    }
    if (timedOut) {
        if (++m_consecutiveTimeouts >= m_settings.maxConsecutiveTimeouts) {
            connectionLost(
                QStringLiteral("%1 requests in a row timed out").arg(m_consecutiveTimeouts));
        } else if (f.kind == RequestKind::Detect) {
            issue(RequestKind::Detect, f.unit, false);
        }
    }
}

float RobotLinkWorker::floatAt(const QModbusDataUnit& unit, int offset) const {
    return regs::decodeFloat(unit.value(offset), unit.value(offset + 1), m_settings.wordOrder);
}

namespace {

QString wordsText(const QVector<quint16>& words) {
    QStringList parts;
    for (const quint16 w : words) {
        parts << QString::number(w);
    }
    return parts.join(QLatin1Char(' '));
}

QString tripleText(const Eigen::Vector3d& v) {
    return QStringLiteral("%1, %2, %3")
        .arg(v[0], 0, 'g', 6)
        .arg(v[1], 0, 'g', 6)
        .arg(v[2], 0, 'g', 6);
}

const QString kMismatch =
    QStringLiteral("the robot's values do not match: wrong float word order?");

} // namespace

bool RobotLinkWorker::trustInputs() {
    const struct {
        const Eigen::Vector3d& values;
        const char* name;
        int address;
    } groups[] = {{m_feedback.anglesDeg, "θ%1 actual", regs::kInputAngles},
                  {m_feedback.speedsDegPerS, "ω%1 actual", regs::kInputSpeeds},
                  {m_feedback.positionMm, "%1 actual", regs::kInputPosition}};
    for (const auto& g : groups) {
        for (int i = 0; i < 3; ++i) {
            if (!std::isfinite(g.values[i])) {
                const QString name = g.address == regs::kInputPosition
                                         ? QString::fromUtf8(g.name).arg(QLatin1Char("xyz"[i]))
                                         : QString::fromUtf8(g.name).arg(i + 1);
                giveUp(QStringLiteral("the robot reported a non-finite value: %1 = %2 (input "
                                      "registers %3–%4)")
                           .arg(name)
                           .arg(g.values[i])
                           .arg(g.address + 2 * i)
                           .arg(g.address + 2 * i + 1));
                return false;
            }
        }
    }
    if (!m_kinematics) {
        return true;
    }
    const core::FkResult fk = m_kinematics->forward(m_feedback.anglesDeg);
    if (fk.ok() && (fk.position - m_feedback.positionMm).norm() <= kPoseCheckToleranceMm) {
        m_geometryReread = false;
        return true;
    }
    if (!m_settings.geometry && !m_geometryReread) {
        // Its dimensions may have changed since they were read (an instructor's edit, the
        // Dimensions window's Send): read them again, before anything else, and check these
        // inputs against them; until then they are not reported.
        m_geometryReread = true;
        m_urgentReads.push_front(RequestKind::ReadGeometry);
        return false;
    }
    const core::DeltaGeometry& g = m_kinematics->geometry();
    giveUp(QStringLiteral("%1 Its x, y, z (%2 mm) are not the forward kinematics of its angles "
                          "(%3°: %4) for f, e, rf, re = %5, %6, %7, %8 mm")
               .arg(kMismatch, tripleText(m_feedback.positionMm), tripleText(m_feedback.anglesDeg),
                    fk.ok() ? QStringLiteral("%1 mm").arg(tripleText(fk.position))
                            : QStringLiteral("no pose"))
               .arg(g.f)
               .arg(g.e)
               .arg(g.rf)
               .arg(g.re));
    return false;
}

bool RobotLinkWorker::adoptRobotGeometry(const QModbusDataUnit& result) {
    const QVector<quint16> words = valuesOf(result);
    const core::DeltaGeometry g = regs::decodeGeometry(
        words.constData(), static_cast<std::size_t>(words.size()), m_settings.wordOrder);
    if (g.f == 0.0 && g.e == 0.0 && g.rf == 0.0 && g.re == 0.0) {
        m_kinematics.reset(); // a server with the map but without its parameter block
        return true;
    }
    if (const core::GeometryCheck check = core::validateGeometry(g); !check.ok()) {
        const regs::Span span = regs::geometrySpan();
        giveUp(QStringLiteral("%1 Its dimensions read as f, e, rf, re = %2, %3, %4, %5 mm "
                              "(holding %6–%7): %8")
                   .arg(kMismatch)
                   .arg(g.f, 0, 'g', 6)
                   .arg(g.e, 0, 'g', 6)
                   .arg(g.rf, 0, 'g', 6)
                   .arg(g.re, 0, 'g', 6)
                   .arg(span.first)
                   .arg(span.first + span.count - 1)
                   .arg(QString::fromStdString(check.message)));
        return false;
    }
    m_kinematics.emplace(g);
    return true;
}

void RobotLinkWorker::detectedOriginal(const QString& why) {
    m_support = MapSupport::Original;
    m_originalWhy = why;
    issue(RequestKind::ReadPose, poseUnit(), false); // Connected once the pose is known
}

void RobotLinkWorker::announceConnected(const QString& reason) {
    // Feedback first, so that whoever reacts to Connected already sees, for example, the
    // robot's last completed sequence number and the pose it holds.
    m_feedback.support = m_support;
    m_feedback.timestampMs = nowMs();
    emit feedbackReceived(m_feedback);
    emit mapDetected(m_support);
    setState(LinkState::Connected, reason);
    m_pollTimer->start(m_settings.pollIntervalMs);
}

void RobotLinkWorker::handleRead(const InFlight& f, const QModbusDataUnit& result) {
    switch (f.kind) {
    case RequestKind::Detect:
        if (const quint16 version = result.value(regs::kInputMapVersion);
            version < regs::kFirstMapVersion || version > regs::kMapVersion) {
            // Input registers, but not DeltaLab's (a generic server answering zeros, say): its
            // zeros are no sequence numbers to wait for.
            detectedOriginal(QStringLiteral("input register %1 holds %2, not a map version %3–%4")
                                 .arg(regs::kInputMapVersion)
                                 .arg(version)
                                 .arg(regs::kFirstMapVersion)
                                 .arg(regs::kMapVersion));
            return;
        }
        m_support = MapSupport::Extended;
        m_feedback.mapVersion = result.value(regs::kInputMapVersion);
        [[fallthrough]];
    case RequestKind::ReadInputs: {
        m_feedback.support = m_support;
        m_feedback.hasActuals = true;
        for (int i = 0; i < 3; ++i) {
            m_feedback.anglesDeg[i] = floatAt(result, regs::kInputAngles + 2 * i);
            m_feedback.speedsDegPerS[i] = floatAt(result, regs::kInputSpeeds + 2 * i);
            m_feedback.positionMm[i] = floatAt(result, regs::kInputPosition + 2 * i);
        }
        m_feedback.status = result.value(regs::kInputStatus);
        m_feedback.rejectReason = result.value(regs::kInputReason);
        m_feedback.completedSequence = result.value(regs::kInputCompletedSequence);
        if (f.kind == RequestKind::Detect && !m_settings.geometry) {
            // Its x, y, z are checked against its own dimensions: read them first, then these
            // inputs are checked and Connected announced.
            m_geometryReread = true;
            issueRead(RequestKind::ReadGeometry);
            return;
        }
        if (!trustInputs()) {
            return;
        }
        if (m_await && f.id > m_await->ackRequestId &&
            (m_feedback.status & regs::kStatusReached) != 0 &&
            m_feedback.completedSequence == m_await->sequence) {
            const quint16 sequence = m_await->sequence;
            m_await.reset();
            // The pose that shows the move reached goes out first, so that whoever reacts to
            // positionReached finds it in lastFeedback() (not the pose of the poll before).
            m_feedback.timestampMs = nowMs();
            emit feedbackReceived(m_feedback);
            emit positionReached(sequence);
        }
        if (f.kind == RequestKind::Detect) {
            announceConnected(QStringLiteral("DeltaLab register map"));
        }
        break;
    }
    case RequestKind::ReadPose:
        for (int i = 0; i < 3; ++i) {
            m_feedback.heldTargetDeg[i] = floatAt(result, regs::kHoldTarget + 2 * i);
            if (!std::isfinite(m_feedback.heldTargetDeg[i])) {
                giveUp(QStringLiteral("the robot reported a non-finite value: target θ%1 = %2 "
                                      "(holding %3–%4)")
                           .arg(i + 1)
                           .arg(m_feedback.heldTargetDeg[i])
                           .arg(2 * i)
                           .arg(2 * i + 1));
                return;
            }
        }
        m_feedback.hasHeldTarget = true;
        if (m_state != LinkState::Connected) {
            announceConnected(QStringLiteral("original register block (%1)").arg(m_originalWhy));
        }
        break;
    case RequestKind::ReadGeometry:
        if (!adoptRobotGeometry(result) || !trustInputs()) {
            return;
        }
        if (m_state != LinkState::Connected) {
            announceConnected(QStringLiteral("DeltaLab register map"));
        }
        break;
    case RequestKind::ReadBack: {
        const QVector<quint16> held = valuesOf(result).mid(0, regs::kHoldTargetCount);
        if (held != m_readBackExpected) {
            giveUp(QStringLiteral("%1 The target was sent as %2 and reads back as %3 (holding "
                                  "0–5)")
                       .arg(kMismatch, wordsText(m_readBackExpected), wordsText(held)));
            return;
        }
        break;
    }
    case RequestKind::ReadCoils: {
        auto coil = [&](int a) { return result.value(a) != 0; };
        m_feedback.support = m_support;
        m_feedback.effectorOn = coil(regs::kCoilEffector);
        m_feedback.reached = coil(regs::kCoilReached);
        m_feedback.sensor = coil(regs::kCoilSensor);
        m_feedback.robotOutputs[0] = m_feedback.effectorOn;
        if (m_support == MapSupport::Extended) {
            for (int i = 1; i < regs::kRobotOutputCount; ++i) {
                m_feedback.robotOutputs[static_cast<std::size_t>(i)] =
                    coil(regs::kCoilRobotOutputs + i - 1);
            }
            for (int i = 0; i < regs::kDigitalOutputCount; ++i) {
                m_feedback.digitalOutputs[static_cast<std::size_t>(i)] =
                    coil(regs::kCoilDigitalOutputs + i);
            }
        } else if (m_await && f.id > m_await->ackRequestId && m_feedback.reached &&
                   f.sentMs >= m_await->ackMs + m_settings.settleDelayMs) {
            // Original block: no sequence numbers; a settle delay guards against a stale flag.
            const quint16 sequence = m_await->sequence;
            m_await.reset();
            m_feedback.timestampMs = nowMs();
            emit feedbackReceived(m_feedback); // the reached poll first, as above
            emit positionReached(sequence);
        } else if (m_support == MapSupport::Original) {
            m_feedback.timestampMs = nowMs();
            emit feedbackReceived(m_feedback);
        }
        break;
    }
    case RequestKind::ReadDiscrete:
        for (int i = 0; i < regs::kDigitalInputCount; ++i) {
            m_feedback.digitalInputs[static_cast<std::size_t>(i)] = result.value(i) != 0;
        }
        m_feedback.timestampMs = nowMs();
        emit feedbackReceived(m_feedback);
        break;
    default: break;
    }
}

} // namespace deltalab::link
