#include <deltalab/link/replay_driver.h>

namespace deltalab::link {

ReplayDriver::ReplayDriver(RobotLink& link, QObject* parent)
    : ReplayDriver(*new MotionControl(link), parent) {
    m_ownMotion.reset(&m_motion);
}

ReplayDriver::~ReplayDriver() = default;

ReplayDriver::ReplayDriver(MotionControl& motion, QObject* parent)
    : QObject(parent)
    , m_motion(motion)
    , m_link(motion.link())
    , m_engine(*this)
    , m_linkUp(m_link.state() == LinkState::Connected) {
    qRegisterMetaType<core::ReplayEvent>();
    m_pointTimer.setSingleShot(true);
    connect(&m_pointTimer, &QTimer::timeout, this, &ReplayDriver::onPointTimeout);
    m_engine.setListener([this](const core::ReplayEvent& e) { onEngineEvent(e); });
    if (!m_linkUp) {
        m_engine.onLinkLost();
    }

    connect(&m_link, &RobotLink::targetAccepted, this, [this](quint16 sequence) {
        if (const std::uint16_t s = engineSequence(sequence)) {
            m_engine.onTargetAccepted(s);
        }
    });
    connect(&m_link, &RobotLink::targetRefused, this,
            [this](quint16 sequence, int code, const QString& reason) {
                if (const std::uint16_t s = engineSequence(sequence)) {
                    m_engine.onTargetRefused(
                        s, QStringLiteral("exception %1 (%2)").arg(code).arg(reason).toStdString());
                }
            });
    connect(&m_link, &RobotLink::positionReached, this, [this](quint16 sequence) {
        if (const std::uint16_t s = engineSequence(sequence)) {
            m_engine.onReached(s);
        }
    });
    connect(&m_link, &RobotLink::stateChanged, this,
            [this](LinkState state, const QString&) { onLinkStateChanged(state); });
    // A HOLD from anywhere (the pendant's HOLD, Esc) ends the replay; the robot is halted by it.
    connect(&m_motion, &MotionControl::holdRequested, this, [this] {
        if (m_engine.active()) {
            m_pointTimer.stop();
            m_engine.stop();
        }
    });
}

core::ReplayResult ReplayDriver::start(const core::PointList& points,
                                       const core::DeltaKinematics& kinematics,
                                       core::ReplayOptions options) {
    // The engine numbers its own targets; the link sees the MotionControl's numbers, which
    // continue after the robot's last completed move.
    if (options.firstSequence == 0) {
        options.firstSequence = 1;
    }
    if (!m_engine.active() && !m_motion.acquire(MotionSource::Replay)) {
        return core::ReplayResult::Busy;
    }
    m_sequences.clear();
    m_timedOut = false;
    const core::ReplayResult result = m_engine.start(points, kinematics, options);
    if (!m_engine.active()) {
        m_motion.release(MotionSource::Replay);
    }
    return result;
}

std::uint16_t ReplayDriver::engineSequence(quint16 linkSequence) const {
    return m_sequences.own(linkSequence);
}

core::ReplayResult ReplayDriver::stop() {
    m_pointTimer.stop();
    const core::ReplayState state = m_engine.state();
    const bool moving = state == core::ReplayState::Running || state == core::ReplayState::Pausing;
    const core::ReplayResult result = m_engine.stop();
    if (moving && m_linkUp) {
        m_motion.hold(); // the point on its way is not finished: the robot stops now
    }
    return result;
}

void ReplayDriver::sendJointTarget(const core::JointAngles& targetDeg,
                                   const Eigen::Vector3d& speedsDegPerS, std::uint16_t sequence) {
    // The replay owns the robot while it sends: the target always goes.
    sendOwnTarget(m_motion, MotionSource::Replay, m_sequences, targetDeg, speedsDegPerS, sequence);
}

void ReplayDriver::onLinkStateChanged(LinkState state) {
    if (linkUpChanged(state, m_linkUp)) {
        m_linkUp ? m_engine.onLinkRestored() : m_engine.onLinkLost();
    }
}

void ReplayDriver::onEngineEvent(const core::ReplayEvent& e) {
    using core::ReplayEventType;
    switch (e.type) {
    case ReplayEventType::PointSent:
        if (m_pointTimeoutMs > 0) {
            m_pointTimer.start(m_pointTimeoutMs);
        }
        break;
    case ReplayEventType::PointReached:
    case ReplayEventType::Paused: m_pointTimer.stop(); break;
    case ReplayEventType::LinkLost:
        // The wait for the point becomes a wait for the link, with the whole timeout again:
        // a dropped link pauses the replay; only one that stays away that long ends it.
        if (m_pointTimeoutMs > 0) {
            m_linkLostRow = e.row;
            m_pointTimer.start(m_pointTimeoutMs);
        }
        break;
    default: break;
    }
    if (e.type == ReplayEventType::Finished || e.type == ReplayEventType::Stopped ||
        e.type == ReplayEventType::Failed) {
        m_motion.release(MotionSource::Replay); // before replayEnded: its slots may move it
    }
    emit replayEvent(e);
    switch (e.type) {
    case ReplayEventType::Finished:
        m_pointTimer.stop();
        emit replayEnded(true, QString::fromStdString(e.describe()));
        break;
    case ReplayEventType::Stopped:
        m_pointTimer.stop();
        if (!m_timedOut) {
            emit replayEnded(false, QStringLiteral("stopped at row %1").arg(e.row + 1));
        } else if (m_engine.linkUp()) {
            emit replayEnded(false, QStringLiteral("row %1 was not reached in %2 ms")
                                        .arg(e.row + 1)
                                        .arg(m_pointTimeoutMs));
        } else {
            emit replayEnded(false, QStringLiteral("link lost at row %1 and not back in %2 ms")
                                        .arg(m_linkLostRow + 1)
                                        .arg(m_pointTimeoutMs));
        }
        break;
    case ReplayEventType::Failed:
        m_pointTimer.stop();
        emit replayEnded(false, QString::fromStdString(e.message));
        break;
    default: break;
    }
}

void ReplayDriver::onPointTimeout() {
    m_timedOut = true;
    m_engine.stop();
}

} // namespace deltalab::link
