#include <deltalab/link/replay_driver.h>

namespace deltalab::link {

ReplayDriver::ReplayDriver(RobotLink& link, QObject* parent)
    : QObject(parent)
    , m_link(link)
    , m_engine(*this)
    , m_linkUp(link.state() == LinkState::Connected) {
    qRegisterMetaType<core::ReplayEvent>();
    m_pointTimer.setSingleShot(true);
    connect(&m_pointTimer, &QTimer::timeout, this, &ReplayDriver::onPointTimeout);
    m_engine.setListener([this](const core::ReplayEvent& e) { onEngineEvent(e); });
    if (!m_linkUp) {
        m_engine.onLinkLost();
    }

    connect(&m_link, &RobotLink::targetAccepted, this,
            [this](quint16 sequence) { m_engine.onTargetAccepted(sequence); });
    connect(&m_link, &RobotLink::targetRefused, this,
            [this](quint16 sequence, int code, const QString& reason) {
                m_engine.onTargetRefused(
                    sequence,
                    QStringLiteral("exception %1 (%2)").arg(code).arg(reason).toStdString());
            });
    connect(&m_link, &RobotLink::positionReached, this,
            [this](quint16 sequence) { m_engine.onReached(sequence); });
    connect(&m_link, &RobotLink::stateChanged, this,
            [this](LinkState state, const QString&) { onLinkStateChanged(state); });
}

core::ReplayResult ReplayDriver::start(const core::PointList& points,
                                       const core::DeltaKinematics& kinematics,
                                       core::ReplayOptions options) {
    if (options.firstSequence == 0) {
        options.firstSequence =
            static_cast<std::uint16_t>(m_link.lastFeedback().completedSequence + 1u);
    }
    m_timedOut = false;
    return m_engine.start(points, kinematics, options);
}

core::ReplayResult ReplayDriver::stop() {
    m_pointTimer.stop();
    return m_engine.stop();
}

void ReplayDriver::sendJointTarget(const core::JointAngles& targetDeg,
                                   const Eigen::Vector3d& speedsDegPerS, std::uint16_t sequence) {
    m_link.sendJointTarget(targetDeg, speedsDegPerS, sequence);
}

void ReplayDriver::onLinkStateChanged(LinkState state) {
    const bool up = state == LinkState::Connected;
    if (up == m_linkUp) {
        return;
    }
    m_linkUp = up;
    if (up) {
        m_engine.onLinkRestored();
    } else {
        m_engine.onLinkLost();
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
    case ReplayEventType::Paused:
        m_pointTimer.stop();
        break;
    case ReplayEventType::LinkLost:
        // The wait for the point becomes a wait for the link, with the whole timeout again:
        // a dropped link pauses the replay; only one that stays away that long ends it.
        if (m_pointTimeoutMs > 0) {
            m_linkLostRow = e.row;
            m_pointTimer.start(m_pointTimeoutMs);
        }
        break;
    default:
        break;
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
    default:
        break;
    }
}

void ReplayDriver::onPointTimeout() {
    m_timedOut = true;
    m_engine.stop();
}

} // namespace deltalab::link
