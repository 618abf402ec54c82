#pragma once

/// RobotStatusPanel: the live part of the Virtual robot window's Status tab, as on the original
/// lab robot's panel — the joint speeds the robot reports (input 6–11) in °/s and rad/s, and
/// Local control with Send position.
///
/// The speeds come from the link's feedback poll (nothing extra is read) and are shown while
/// the panel is visible. Local control is coil 12 (map version 4): the check box writes it and
/// follows what the robot reports (status bit 7), so a robot another client took over shows it
/// too. While it is on, Send position writes the three θ fields to the local target (holding
/// 14–19, in the link's word order) and the robot moves there; every other move from Modbus is
/// refused. It works for the embedded robot and any deltasim alike: everything goes over the
/// link. Against a robot without local control the box says so and is off.
///
/// Threading: GUI thread only. The coil and register writes are RobotLink requests answered
/// by its queued signals; nothing here waits.

#include <memory>

#include <QWidget>

#include <deltalab/core/kinematics_types.h>

namespace Ui {
class RobotStatusPanel;
}

namespace deltalab::link {
struct RobotFeedback;
}

namespace deltalab::app {

class RobotSession;

class RobotStatusPanel : public QWidget {
    Q_OBJECT
public:
    /// The session must outlive the panel.
    explicit RobotStatusPanel(RobotSession& session, QWidget* parent = nullptr);
    ~RobotStatusPanel() override;

    /// The local-control status line (what the last switch or Send position did).
    QString statusText() const;
    /// The speed shown for joint `joint` (1–3): "12.0 °/s (0.209 rad/s)", "–" before any.
    QString speedText(int joint) const;
    /// The three θ fields [deg].
    core::JointAngles localTargetDeg() const;
    void setLocalTargetDeg(const core::JointAngles& anglesDeg);

public slots:
    /// Writes coil 12: on hands the robot to this panel, off gives it back to Modbus.
    void setLocalControl(bool on);
    /// Writes the θ fields to the local target (only under local control).
    void sendPosition();

protected:
    void showEvent(QShowEvent* event) override;

private:
    void onFeedback(const link::RobotFeedback& feedback);
    void showSpeeds(const link::RobotFeedback& feedback);
    void updateControls();

    RobotSession& m_session;
    std::unique_ptr<::Ui::RobotStatusPanel> m_ui;
    bool m_local = false;      ///< the robot is under local control, as last known
    quint64 m_coilRequest = 0; ///< the write of coil 12 on its way, 0 for none
    quint64 m_sendRequest = 0; ///< the local target on its way, 0 for none
};

} // namespace deltalab::app
