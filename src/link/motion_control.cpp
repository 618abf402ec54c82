#include <deltalab/link/motion_control.h>

namespace deltalab::link {

QString describe(MotionSource source) {
    switch (source) {
    case MotionSource::None: return {};
    case MotionSource::Jog: return QStringLiteral("a jog");
    case MotionSource::Replay: return QStringLiteral("the replay");
    case MotionSource::Program: return QStringLiteral("a program");
    }
    return {};
}

namespace {

/// "The replay is moving the robot"; empty for None.
QString movingSentence(MotionSource owner) {
    QString who = describe(owner);
    if (who.isEmpty()) {
        return who;
    }
    who[0] = who[0].toUpper();
    return QStringLiteral("%1 is moving the robot").arg(who);
}

} // namespace

MotionControl::MotionControl(RobotLink& link, QObject* parent)
    : QObject(parent)
    , m_link(link) {
    qRegisterMetaType<MotionSource>();
    // Numbers continue after the robot's last completed move on every connection (that
    // feedback comes before mapDetected).
    connect(&m_link, &RobotLink::mapDetected, this,
            [this] { m_sequence = m_link.lastFeedback().completedSequence; });
    connect(&m_link, &RobotLink::positionReached, this, [this](quint16 sequence) {
        if (m_owner == MotionSource::Jog && sequence == m_jogSequence) {
            setOwner(MotionSource::None);
        }
    });
    connect(&m_link, &RobotLink::targetRefused, this,
            [this](quint16 sequence, int, const QString&) {
                if (m_owner == MotionSource::Jog && sequence == m_jogSequence) {
                    setOwner(MotionSource::None);
                }
            });
    connect(&m_link, &RobotLink::stateChanged, this, [this](LinkState state, const QString&) {
        // A jog target not yet acknowledged is dropped with the link: nothing travels for it.
        if (state != LinkState::Connected && m_owner == MotionSource::Jog) {
            setOwner(MotionSource::None);
        }
    });
}

QString MotionControl::refusal(MotionSource source) const {
    if (m_owner == MotionSource::None || m_owner == source) {
        return {};
    }
    return movingSentence(m_owner);
}

bool MotionControl::acquire(MotionSource source, QString* whyNot) {
    const QString why = refusal(source);
    if (!why.isEmpty()) {
        if (whyNot) {
            *whyNot = why;
        }
        return false;
    }
    catchUp();
    setOwner(source);
    return true;
}

void MotionControl::catchUp() {
    // Numbers continue after the robot's last completed move, which another client may have
    // numbered past ours since the connection began.
    const quint16 completed = m_link.lastFeedback().completedSequence;
    if (static_cast<quint16>(completed - m_sequence) < 32768u) {
        m_sequence = completed;
    }
}

void MotionControl::release(MotionSource source) {
    if (m_owner == source && source != MotionSource::None) {
        setOwner(MotionSource::None);
    }
}

quint16 MotionControl::sendJointTarget(MotionSource source, const core::JointAngles& targetDeg,
                                       const Eigen::Vector3d& speedsDegPerS) {
    if (source == MotionSource::None || !refusal(source).isEmpty()) {
        return 0;
    }
    if (m_owner == MotionSource::None) {
        catchUp();
    }
    const quint16 sequence = nextSequence();
    // A jog owns the robot only while its target can travel: a link that is not Connected
    // drops it, and nothing would ever give the robot back.
    if (source == MotionSource::Jog && m_link.state() == LinkState::Connected) {
        m_jogSequence = sequence;
        setOwner(source);
    } else if (source != MotionSource::Jog) {
        setOwner(source);
    }
    m_link.sendJointTarget(targetDeg, speedsDegPerS, sequence, source == MotionSource::Jog);
    return sequence;
}

RobotLink::HoldMethod MotionControl::hold() {
    if (m_holding) {
        return RobotLink::HoldMethod::None; // the HOLD under way covers it
    }
    m_holding = true;
    emit holdRequested();
    m_holding = false;
    const RobotLink::HoldMethod method = m_link.hold();
    if (m_owner == MotionSource::Jog) {
        setOwner(MotionSource::None);
    }
    return method;
}

void MotionControl::setOwner(MotionSource owner) {
    if (owner == m_owner) {
        return;
    }
    m_owner = owner;
    emit motionOwnerChanged(owner, movingSentence(owner));
}

quint16 MotionControl::nextSequence() {
    m_sequence = static_cast<quint16>(m_sequence + 1);
    if (m_sequence == 0) {
        m_sequence = 1;
    }
    return m_sequence;
}

} // namespace deltalab::link
