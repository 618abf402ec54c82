#pragma once

/// MotionControl: the one owner of the robot's motion over a RobotLink (docs/design.md §4.3).
/// It holds the only sequence counter of its link and lends the robot to one source at a time:
/// a jog, a replay, a program (and later ones). Every target goes through it; a source that
/// does not own the robot is refused with a sentence saying who does. HOLD is always allowed,
/// from anyone, and ends a jog's ownership.
///
/// Ownership: a replay or a program acquire() the robot when it starts and release() it when
/// it ends. A jog needs no acquire(): sendJointTarget(Jog, …) takes a free robot and keeps it
/// until its last target is reached or refused, a HOLD, or the link drops — so a replay
/// cannot start on a robot still travelling to a jog's target, and a jog cannot replace a
/// replay's point.
///
/// Sequence numbers run 1…65535 and skip 0; on every (re)connection they continue after the
/// robot's last completed move, so nothing from before, or from a source of this pendant that
/// ran earlier, can be mistaken for the move a source waits for.
///
/// Threading: lives in the RobotLink's thread (the GUI thread or deltactl's main) and is driven
/// by the link's queued signals. Never blocks.

#include <cstddef>
#include <cstdint>
#include <map>

#include <Eigen/Core>
#include <QObject>
#include <QString>

#include <deltalab/core/kinematics_types.h>
#include <deltalab/link/robot_link.h>

namespace deltalab::link {

/// Who moves the robot.
enum class MotionSource {
    None,    ///< nobody: the robot is free
    Jog,     ///< the Control window (joint or world jog, a Send of a taught point)
    Replay,  ///< the Position window's replay
    Program, ///< a TP program
};

/// "a jog", "the replay", "a program"; empty for None.
QString describe(MotionSource source);

/// A source's own move numbers (its engine's or runner's) by the link numbers MotionControl
/// gave their targets: the most recent ones only; events of older targets are stale anyway.
class SequenceTranslation {
public:
    void remember(quint16 linkSequence, std::uint16_t own) {
        m_own[linkSequence] = own;
        while (m_own.size() > kRemembered) {
            // Evict the oldest: the one furthest behind the newest (numbers wrap).
            auto oldest = m_own.begin();
            for (auto it = m_own.begin(); it != m_own.end(); ++it) {
                if (static_cast<quint16>(linkSequence - it->first) >
                    static_cast<quint16>(linkSequence - oldest->first)) {
                    oldest = it;
                }
            }
            m_own.erase(oldest);
        }
    }
    /// The source's number for `linkSequence`; 0 when it is not one of the remembered.
    std::uint16_t own(quint16 linkSequence) const {
        const auto it = m_own.find(linkSequence);
        return it == m_own.end() ? 0 : it->second;
    }
    void clear() { m_own.clear(); }

private:
    static constexpr std::size_t kRemembered = 64;
    std::map<quint16, std::uint16_t> m_own;
};

class MotionControl : public QObject {
    Q_OBJECT
public:
    /// The link must outlive this object.
    explicit MotionControl(RobotLink& link, QObject* parent = nullptr);

    const RobotLink& link() const { return m_link; }
    RobotLink& link() { return m_link; }

    MotionSource owner() const { return m_owner; }
    /// Why `source` may not move the robot now ("the replay is moving the robot"); empty
    /// when it may.
    QString refusal(MotionSource source) const;
    /// Lends the robot to `source` (a replay or a program at its start). False, with
    /// `*whyNot` set, when another source owns it.
    bool acquire(MotionSource source, QString* whyNot = nullptr);
    /// `source` is done with the robot; nothing happens when it does not own it.
    void release(MotionSource source);

    /// Sends a joint target for `source` with a fresh sequence number, which it returns; 0 and
    /// nothing sent when `source` may not move the robot (refusal() says why). The caller has
    /// validated the target (RobotSession, the drivers).
    quint16 sendJointTarget(MotionSource source, const core::JointAngles& targetDeg,
                            const Eigen::Vector3d& speedsDegPerS);

    /// HOLD (RobotLink::hold()): allowed whoever owns the robot. holdRequested() goes out
    /// first, so that a replay stops and a program aborts (they release the robot), then the
    /// robot is halted where it is; a jog's ownership ends with it. A hold() from a slot of
    /// holdRequested() (a program's abort) adds nothing: the one HOLD follows.
    RobotLink::HoldMethod hold();

signals:
    /// The owner changed; `reason` is what a window shows beside a disabled control
    /// ("the replay is moving the robot"), empty when the robot is free.
    void motionOwnerChanged(deltalab::link::MotionSource owner, const QString& reason);
    /// hold() was called: whoever moves the robot stops (the robot is halted right after).
    void holdRequested();

private:
    void setOwner(MotionSource owner);
    quint16 nextSequence();
    /// Continues after the robot's last completed move when that is ahead of ours.
    void catchUp();

    RobotLink& m_link;
    MotionSource m_owner = MotionSource::None;
    quint16 m_sequence = 0;    ///< last sequence number used
    quint16 m_jogSequence = 0; ///< the last jog target's, while a jog owns the robot
    bool m_holding = false;    ///< inside hold(), while holdRequested() is delivered
};

/// Records in `linkUp` whether `state` is connected; true when that changed it (a link that
/// came up or went down, not one that only moved between the states of being down).
inline bool linkUpChanged(LinkState state, bool& linkUp) {
    const bool up = state == LinkState::Connected;
    if (up == linkUp) {
        return false;
    }
    linkUp = up;
    return true;
}

/// A replay's or a program's target: sent through `motion` as `source`'s, and remembered in
/// `sequences` under the source's own number `own`. The link's sequence, 0 when `source` does
/// not own the robot (nothing was sent).
inline quint16 sendOwnTarget(MotionControl& motion, MotionSource source,
                             SequenceTranslation& sequences, const core::JointAngles& targetDeg,
                             const Eigen::Vector3d& speedsDegPerS, std::uint16_t own) {
    const quint16 linkSequence = motion.sendJointTarget(source, targetDeg, speedsDegPerS);
    if (linkSequence != 0) {
        sequences.remember(linkSequence, own);
    }
    return linkSequence;
}

} // namespace deltalab::link

Q_DECLARE_METATYPE(deltalab::link::MotionSource)
