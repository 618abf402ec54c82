#pragma once

/// ControlWindow: jog the robot in Joint mode (α1..α3 → x, y, z) or World mode (x, y, z →
/// α1..α3) with spin boxes bound to sliders, speed settings, a jog step, keyboard jogging
/// (Q/A, W/S, E/D while held) and "Save as P[n]".
///
/// A held jog key moves one jog step at the press and one more every kJogPeriodMs on the
/// window's own timer (object name "jogTimer") until its release: a hold of T ms is
/// 1 + T / kJogPeriodMs steps, whatever the desktop's key auto-repeat sends meanwhile.
///
/// Every change is checked by the session's kinematics before anything is sent: an
/// unreachable pose or one outside the limits turns the field red, the status line says why,
/// and the last good target stays. GUI thread only.

#include <array>
#include <memory>

#include <Eigen/Core>
#include <QWidget>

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
    /// True while a jog key is held.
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
    };

    void bindAxis(Mode mode, int axis);
    void onSpinChanged(Mode mode, int axis);
    void sendFromJoint();
    void sendFromWorld();
    void showTarget(const Eigen::Vector3d& anglesDeg, const Eigen::Vector3d& positionMm);
    void markInvalid(Mode mode, int axis, const QString& reason);
    void clearInvalid();
    void applyGeometry(const core::DeltaGeometry& geometry);
    /// Shows the session's last target in both modes without sending it.
    void showLastTarget();
    void onFeedback(const link::RobotFeedback& feedback);
    /// Jogging and the fields are off while a replay or a program moves the robot, with the
    /// reason in the status line; back on (showing the last target) when it is free.
    void onMotionOwnerChanged();
    void saveAsPoint();
    bool handleJogKey(QKeyEvent* event, bool pressed);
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
    int m_jogKey = 0;
    int m_jogAxis = -1;
    int m_jogAxisBefore = 0; ///< axis of the step in progress (jogStep may stop the jog)
    double m_jogDirection = 0;
    /// The jog key just released, its event's timestamp and the time left to the next step
    /// then [ms]: a press of that key with the same timestamp is the window system's
    /// auto-repeat and resumes the hold (0: none).
    int m_releasedKey = 0;
    quint64 m_releaseTimestamp = 0;
    int m_jogRemainingMs = 0;
    bool m_motionLocked = false; ///< another source moves the robot (onMotionOwnerChanged)
};

} // namespace deltalab::app
