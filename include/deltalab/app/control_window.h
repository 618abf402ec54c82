#pragma once

/// ControlWindow: jog the robot in Joint mode (α1..α3 → x, y, z) or World mode (x, y, z →
/// α1..α3) with spin boxes bound to sliders, speed settings, a jog step and a jog speed
/// override, jogging dead-man style (Q/A, W/S, E/D or the − / + buttons, only while held) and
/// "Save as P[n]".
///
/// A held jog key or button moves one step at the press and one more every kJogPeriodMs on
/// the window's own timer (object name "jogTimer") until its release: a hold of T ms is
/// 1 + T / kJogPeriodMs steps, whatever the desktop's key auto-repeat sends meanwhile. A step
/// is the jog step × the override [%].
///
/// Joint mode sends an angle when it is entered. World mode stages: the fields and sliders only
/// show the angles the inverse kinematics finds, and Move (or Enter in a field) sends the pose,
/// so typing x, then y, then z makes no intermediate moves; a jog sends each step.
///
/// Every target is checked by the session's kinematics, and refused while the link is down,
/// before anything is sent: the field turns red, the status line says why, and the last good
/// target stays. "Target sent" appears only once the robot acknowledged the target, and the
/// Target line shows what the robot holds, read back from it. When the robot stops at a
/// collision (status bit 6) the status line says what it hit and where, from the work cell's
/// report (RobotSession::cell()), until it moves again. GUI thread only.

#include <array>
#include <memory>

#include <Eigen/Core>
#include <QWidget>

class QAbstractButton;
class QDoubleSpinBox;
class QSlider;
class QTimer;

namespace Ui {
class ControlWindow;
}

namespace deltalab::core {
struct DeltaGeometry;
}

namespace deltalab::link {
struct RobotFeedback;
}

namespace deltalab::app {

class RobotSession;

class ControlWindow : public QWidget {
    Q_OBJECT
public:
    enum class Mode { Joint, World };
    /// Period of the steps of a held jog key [ms] (20 steps/s).
    static constexpr int kJogPeriodMs = 50;

    explicit ControlWindow(RobotSession& session, QWidget* parent = nullptr);
    ~ControlWindow() override;

    Mode mode() const;
    void setMode(Mode mode);
    /// The spin box of axis 0..2 in a mode (for tests and the key handler).
    QDoubleSpinBox* spinBox(Mode mode, int axis) const;
    QSlider* slider(Mode mode, int axis) const;
    /// True while a jog key or button is held.
    bool jogging() const;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;
    void hideEvent(QHideEvent* event) override;

private:
    /// One axis of a mode: its slider and spin box, kept in step.
    struct Axis {
        QSlider* slider = nullptr;
        QDoubleSpinBox* spin = nullptr;
        QAbstractButton* minus = nullptr; ///< held: jog down
        QAbstractButton* plus = nullptr;  ///< held: jog up
    };

    void bindAxis(Mode mode, int axis);
    void onSpinChanged(Mode mode, int axis);
    void sendFromJoint();
    /// Sends the World fields' pose (Move, Enter, a jog step).
    void sendFromWorld();
    /// Shows the IK of the World fields without sending it.
    void stageWorld();
    /// Shows a pose in both modes' fields and result lines without sending it.
    void showPose(const Eigen::Vector3d& anglesDeg, const Eigen::Vector3d& positionMm);
    /// A target went to the link: the fields show it, the status waits for the robot.
    void showTarget(const Eigen::Vector3d& anglesDeg, const Eigen::Vector3d& positionMm);
    void onTargetSent(quint16 sequence);
    void onTargetAccepted(quint16 sequence);
    void onTargetRefused(quint16 sequence, const QString& reason);
    /// Reads holding 0–5 back, for the Target line.
    void readBackTarget();
    void onHoldingRead(quint64 requestId, const QVector<quint16>& values, bool ok,
                       const QString& error);
    void markInvalid(Mode mode, int axis, const QString& reason);
    void clearInvalid();
    void applyGeometry(const core::DeltaGeometry& geometry);
    /// Shows the session's last target in both modes without sending it.
    void showLastTarget();
    void onFeedback(const link::RobotFeedback& feedback);
    /// Status bit 6: the status line says what the robot hit, until it moves again.
    void onCollisionChanged(bool collided, const QString& reason);
    /// The speed labels say whether the robot takes the speeds (the original block has none).
    void showSpeedSupport(bool sent);
    /// Jogging and the fields are off while a replay or a program moves the robot, with the
    /// reason in the status line; back on (showing the last target) when it is free.
    void onMotionOwnerChanged();
    void saveAsPoint();
    bool handleJogKey(QKeyEvent* event, bool pressed);
    /// Starts a jog of `axis` in `direction` (+1 / −1) in the current mode: one step now, one
    /// per tick of the jog timer until stopJog(). The keys and the buttons both use it.
    void startJog(int axis, double direction);
    void onJogButtonPressed(Mode mode, int axis, double direction, QAbstractButton* button);
    void onJogTimer();
    void jogStep();
    void stopJog();
    Eigen::Vector3d speeds(Mode mode) const;
    const std::array<Axis, 3>& axes(Mode mode) const;

    RobotSession& m_session;
    std::unique_ptr<::Ui::ControlWindow> m_ui;
    std::array<Axis, 3> m_joint;
    std::array<Axis, 3> m_world;
    QTimer* m_jogTimer = nullptr;
    QMetaObject::Connection m_focusConnection; ///< qApp's focusChanged, cut in the destructor
    int m_jogKey = 0;                          ///< the key that jogs, 0 for none
    QAbstractButton* m_jogButton = nullptr;    ///< the button that jogs, null for none
    int m_jogAxis = -1;
    int m_jogAxisBefore = 0; ///< axis of the step in progress (jogStep may stop the jog)
    double m_jogDirection = 0;
    /// The jog key just released, its event's timestamp and the time left to the next step
    /// then [ms]: a press of that key with the same timestamp is the window system's
    /// auto-repeat and resumes the hold (0: none).
    int m_releasedKey = 0;
    quint64 m_releaseTimestamp = 0;
    int m_jogRemainingMs = 0;
    QString m_collisionText;       ///< the collision the status line shows, or empty
    bool m_motionLocked = false;   ///< another source moves the robot (onMotionOwnerChanged)
    bool m_staged = false;         ///< the World fields hold a pose not sent (Move sends it)
    QString m_invalidReason;       ///< why a field is red; empty when none is
    quint16 m_pendingSequence = 0; ///< the target sent and not yet acknowledged, 0 for none
    quint64 m_readBackId = 0;      ///< the read of holding 0–5 in flight, 0 for none
    bool m_readBackAgain = false;  ///< another target was acknowledged during that read
};

} // namespace deltalab::app
