#include <QMetaObject>

#include <deltalab/link/robot_link.h>

#include "robot_link_worker.h"

namespace deltalab::link {

namespace {

/// The sequence number of hold()'s pose target: 0 is "no move", so nobody waiting for a move
/// of their own mistakes it for theirs.
constexpr quint16 kHoldSequence = 0;

void registerMetaTypes() {
    static const bool done = [] {
        qRegisterMetaType<LinkSettings>();
        qRegisterMetaType<LinkState>();
        qRegisterMetaType<MapSupport>();
        qRegisterMetaType<RobotFeedback>();
        qRegisterMetaType<TrafficEntry>();
        return true;
    }();
    (void)done;
}

} // namespace

RobotLink::RobotLink(QObject* parent)
    : RobotLink(LinkThread::Own, parent) {}

RobotLink::RobotLink(LinkThread thread, QObject* parent)
    : QObject(parent)
    , m_ownThread(thread == LinkThread::Own) {
    registerMetaTypes();
    m_worker = new RobotLinkWorker;
    if (m_ownThread) {
        m_thread.setObjectName(QStringLiteral("RobotLink"));
        m_worker->moveToThread(&m_thread);
        connect(&m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
    }

    // Worker signals arrive queued in this object's thread: explicitly queued, so that with
    // LinkThread::Caller too a handler runs only after the worker has returned to the event
    // loop, never inside it.
    connect(m_worker, &RobotLinkWorker::stateChanged, this, &RobotLink::onWorkerStateChanged,
            Qt::QueuedConnection);
    // A worker signal whose latest value this object keeps (for its getters) and passes on.
    const auto keepAndPass = [this](auto workerSignal, auto& kept, auto ownSignal) {
        connect(
            m_worker, workerSignal, this,
            [this, &kept, ownSignal](const auto& value) {
                kept = value;
                (this->*ownSignal)(value);
            },
            Qt::QueuedConnection);
    };
    keepAndPass(&RobotLinkWorker::mapDetected, m_support, &RobotLink::mapDetected);
    keepAndPass(&RobotLinkWorker::feedbackReceived, m_feedback, &RobotLink::feedbackReceived);
    keepAndPass(&RobotLinkWorker::errorOccurred, m_lastError, &RobotLink::errorOccurred);
    connect(
        m_worker, &RobotLinkWorker::targetAccepted, this,
        [this](quint16 sequence) {
            if (sequence == kHoldSequence && m_holdTargetPending) {
                m_holdTargetPending = false;
                emit holdDone(true, {});
            }
            emit targetAccepted(sequence);
        },
        Qt::QueuedConnection);
    connect(
        m_worker, &RobotLinkWorker::targetRefused, this,
        [this](quint16 sequence, int code, const QString& reason) {
            if (sequence == kHoldSequence && m_holdTargetPending) {
                m_holdTargetPending = false;
                emit holdDone(false, reason);
            }
            emit targetRefused(sequence, code, reason);
        },
        Qt::QueuedConnection);
    connect(m_worker, &RobotLinkWorker::positionReached, this, &RobotLink::positionReached,
            Qt::QueuedConnection);
    connect(
        m_worker, &RobotLinkWorker::coilWritten, this,
        [this](int address, bool on, bool ok, const QString& error, quint64 id) {
            if (id == m_holdCoilId) {
                m_holdCoilId = 0;
                emit holdDone(ok, error);
            }
            emit coilWritten(address, on, ok, error, id);
        },
        Qt::QueuedConnection);
    connect(m_worker, &RobotLinkWorker::holdingRegistersRead, this,
            &RobotLink::holdingRegistersRead, Qt::QueuedConnection);
    connect(m_worker, &RobotLinkWorker::inputRegistersRead, this, &RobotLink::inputRegistersRead,
            Qt::QueuedConnection);
    connect(m_worker, &RobotLinkWorker::holdingRegistersWritten, this,
            &RobotLink::holdingRegistersWritten, Qt::QueuedConnection);
    connect(m_worker, &RobotLinkWorker::trafficLogged, this, &RobotLink::trafficLogged,
            Qt::QueuedConnection);
    if (m_ownThread) {
        m_thread.start();
    }
}

RobotLink::~RobotLink() {
    if (!m_ownThread) {
        m_worker->stop();
        delete m_worker;
        return;
    }
    // The worker closes its client in its own thread before the thread ends.
    QMetaObject::invokeMethod(
        m_worker, [w = m_worker] { w->stop(); }, Qt::QueuedConnection);
    m_thread.quit();
    m_thread.wait();
}

void RobotLink::connectTo(const LinkSettings& settings) {
    m_settings = settings;
    m_lastError.clear();
    QMetaObject::invokeMethod(
        m_worker, [w = m_worker, settings] { w->start(settings); }, Qt::QueuedConnection);
}

void RobotLink::disconnectFrom() {
    QMetaObject::invokeMethod(
        m_worker, [w = m_worker] { w->stop(); }, Qt::QueuedConnection);
}

void RobotLink::sendJointTarget(const core::JointAngles& targetDeg,
                                const Eigen::Vector3d& speedsDegPerS, quint16 sequence,
                                bool replaceable) {
    QMetaObject::invokeMethod(
        m_worker,
        [w = m_worker, targetDeg, speedsDegPerS, sequence, replaceable] {
            w->sendTarget(targetDeg, speedsDegPerS, sequence, replaceable);
        },
        Qt::QueuedConnection);
}

void RobotLink::setOverride(int percent) {
    QMetaObject::invokeMethod(
        m_worker, [w = m_worker, percent] { w->setOverride(percent); }, Qt::QueuedConnection);
}

namespace {

/// Queues `call(worker, id)` in the worker's thread under the next request id (taken from
/// `nextId`); that id, which the worker's reply signal carries.
template <typename Call>
quint64 queueRequest(RobotLinkWorker* worker, quint64& nextId, Call call) {
    const quint64 id = nextId++;
    QMetaObject::invokeMethod(
        worker, [worker, call, id] { call(*worker, id); }, Qt::QueuedConnection);
    return id;
}

} // namespace

quint64 RobotLink::writeCoil(int address, bool on) {
    return queueRequest(m_worker, m_nextReadId, [address, on](RobotLinkWorker& w, quint64 id) {
        w.writeCoil(address, on, id);
    });
}

quint64 RobotLink::readHoldingRegisters(int address, int count) {
    return queueRequest(m_worker, m_nextReadId, [address, count](RobotLinkWorker& w, quint64 id) {
        w.readHoldingRegisters(address, count, id);
    });
}

quint64 RobotLink::readInputRegisters(int address, int count) {
    const quint64 id = m_nextReadId++;
    QMetaObject::invokeMethod(
        m_worker, [w = m_worker, address, count, id] { w->readInputRegisters(address, count, id); },
        Qt::QueuedConnection);
    return id;
}

quint64 RobotLink::writeHoldingRegisters(int address, const QVector<quint16>& values) {
    return queueRequest(m_worker, m_nextReadId, [address, values](RobotLinkWorker& w, quint64 id) {
        w.writeHoldingRegisters(address, values, id);
    });
}

void RobotLink::setPollInterval(int milliseconds) {
    m_settings.pollIntervalMs = milliseconds;
    QMetaObject::invokeMethod(
        m_worker, [w = m_worker, milliseconds] { w->setPollInterval(milliseconds); },
        Qt::QueuedConnection);
}

RobotLink::HoldMethod RobotLink::hold() {
    if (m_state != LinkState::Connected) {
        return HoldMethod::None;
    }
    if (m_feedback.hasHoldCoil()) {
        m_holdCoilId = writeCoil(core::regs::kCoilHold, true);
        return HoldMethod::Coil;
    }
    const std::optional<core::JointAngles> pose = m_feedback.poseDeg();
    if (!pose) {
        return HoldMethod::None;
    }
    m_holdTargetPending = true;
    sendJointTarget(*pose, Eigen::Vector3d::Zero(), kHoldSequence);
    return HoldMethod::PoseTarget;
}

void RobotLink::onWorkerStateChanged(LinkState state, const QString& reason) {
    m_state = state;
    m_stateReason = reason;
    if (state != LinkState::Connected && m_holdTargetPending) {
        // A target not yet acknowledged when the link drops is discarded by the worker.
        m_holdTargetPending = false;
        emit holdDone(false, reason.isEmpty() ? QString::fromLatin1(toString(state)) : reason);
    }
    if (state != LinkState::Connected) {
        m_support = state == LinkState::Disconnected ? MapSupport::Unknown : m_support;
    }
    emit stateChanged(state, reason);
}

} // namespace deltalab::link
