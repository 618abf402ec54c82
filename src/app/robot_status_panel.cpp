#include <array>
#include <cmath>

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>

#include <deltalab/app/robot_session.h>
#include <deltalab/app/robot_status_panel.h>
#include <deltalab/app/status_line.h>
#include <deltalab/core/register_map.h>

#include "form.h"
#include "ui_robot_status_panel.h"

namespace deltalab::app {

namespace regs = core::regs;

namespace {

constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;

} // namespace

RobotStatusPanel::RobotStatusPanel(RobotSession& session, QWidget* parent)
    : QWidget(parent)
    , m_session(session)
    , m_ui(setUpForm<::Ui::RobotStatusPanel>(this)) {
    link::RobotLink& robotLink = m_session.link();
    // clicked, not toggled: only the user's click writes the coil, not the robot's report.
    connect(m_ui->localControlBox, &QCheckBox::clicked, this, &RobotStatusPanel::setLocalControl);
    connect(m_ui->sendButton, &QPushButton::clicked, this, &RobotStatusPanel::sendPosition);
    connect(&robotLink, &link::RobotLink::feedbackReceived, this, &RobotStatusPanel::onFeedback);
    connect(&robotLink, &link::RobotLink::stateChanged, this, [this](link::LinkState state) {
        if (state != link::LinkState::Connected) {
            m_coilRequest = 0; // answered ok = false by the link; nothing to wait for
            m_sendRequest = 0;
            m_local = false;
        }
        updateControls();
    });
    // Whether the robot has local control at all is known once its map is.
    connect(&robotLink, &link::RobotLink::mapDetected, this, &RobotStatusPanel::updateControls);
    connect(&robotLink, &link::RobotLink::coilWritten, this,
            [this](int, bool on, bool ok, const QString& error, quint64 requestId) {
                if (requestId == 0 || requestId != m_coilRequest) {
                    return;
                }
                m_coilRequest = 0;
                if (ok) {
                    m_local = on;
                    if (on) {
                        // Send position starts from where the robot is.
                        if (const auto pose = m_session.link().lastFeedback().poseDeg()) {
                            setLocalTargetDeg(*pose);
                        }
                    }
                    showStatus(m_ui->localStatus,
                               on ? tr("Under local control: the robot moves only with Send "
                                       "position; moves from the pendant are refused")
                                  : tr("Local control off: the robot takes moves from Modbus "
                                       "again"));
                } else {
                    showStatus(m_ui->localStatus, tr("Local control not changed: %1").arg(error),
                               true);
                }
                updateControls();
            });
    connect(&robotLink, &link::RobotLink::holdingRegistersWritten, this,
            [this](quint64 requestId, bool ok, int exceptionCode, const QString& error) {
                if (requestId == 0 || requestId != m_sendRequest) {
                    return;
                }
                m_sendRequest = 0;
                const core::JointAngles t = localTargetDeg();
                if (ok) {
                    showStatus(m_ui->localStatus, tr("Sent: the robot moves to θ = %1°, %2°, %3°")
                                                      .arg(t[0], 0, 'f', 2)
                                                      .arg(t[1], 0, 'f', 2)
                                                      .arg(t[2], 0, 'f', 2));
                } else if (exceptionCode == 3) {
                    showStatus(m_ui->localStatus,
                               tr("Refused: the robot cannot go there (outside its joint limits "
                                  "or out of reach, exception 03)"),
                               true);
                } else if (exceptionCode == 2) {
                    showStatus(m_ui->localStatus,
                               tr("Refused: the robot is not under local control (exception 02)"),
                               true);
                } else {
                    showStatus(m_ui->localStatus, tr("Not sent: %1").arg(error), true);
                }
                updateControls();
            });
    updateControls();
}

RobotStatusPanel::~RobotStatusPanel() = default;

QString RobotStatusPanel::statusText() const {
    return m_ui->localStatus->text();
}

QString RobotStatusPanel::speedText(int joint) const {
    const std::array<QLabel*, 3> labels{m_ui->speed1, m_ui->speed2, m_ui->speed3};
    return labels.at(static_cast<std::size_t>(joint - 1))->text();
}

core::JointAngles RobotStatusPanel::localTargetDeg() const {
    return {m_ui->theta1->value(), m_ui->theta2->value(), m_ui->theta3->value()};
}

void RobotStatusPanel::setLocalTargetDeg(const core::JointAngles& anglesDeg) {
    m_ui->theta1->setValue(anglesDeg[0]);
    m_ui->theta2->setValue(anglesDeg[1]);
    m_ui->theta3->setValue(anglesDeg[2]);
}

void RobotStatusPanel::setLocalControl(bool on) {
    link::RobotLink& robotLink = m_session.link();
    if (robotLink.state() != link::LinkState::Connected ||
        !robotLink.lastFeedback().hasLocalControl()) {
        updateControls();
        return;
    }
    m_coilRequest = robotLink.writeCoil(regs::kCoilLocalControl, on);
    updateControls();
}

void RobotStatusPanel::sendPosition() {
    link::RobotLink& robotLink = m_session.link();
    if (m_sendRequest != 0 || robotLink.state() != link::LinkState::Connected) {
        return;
    }
    if (!m_local) {
        showStatus(m_ui->localStatus,
                   tr("Not sent: the robot is not under local control (tick Local control "
                      "first)"),
                   true);
        return;
    }
    const regs::WordOrder order = robotLink.settings().wordOrder;
    QVector<quint16> words;
    const core::JointAngles t = localTargetDeg();
    for (int k = 0; k < 3; ++k) {
        const auto w = regs::encodeFloat(static_cast<float>(t[k]), order);
        words << w[0] << w[1];
    }
    m_sendRequest = robotLink.writeHoldingRegisters(regs::kHoldLocalTarget, words);
    updateControls();
}

void RobotStatusPanel::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    showSpeeds(m_session.link().lastFeedback());
}

void RobotStatusPanel::onFeedback(const link::RobotFeedback& feedback) {
    if (m_coilRequest == 0 && feedback.localControl() != m_local) {
        // Another client (or the instructor) switched it: the robot's word is the truth.
        m_local = feedback.localControl();
        if (m_local) {
            if (const auto pose = feedback.poseDeg()) {
                setLocalTargetDeg(*pose);
            }
        }
        showStatus(m_ui->localStatus,
                   m_local ? tr("The robot is under local control") : tr("Local control off"));
        updateControls();
    }
    if (isVisible()) {
        showSpeeds(feedback);
    }
}

void RobotStatusPanel::showSpeeds(const link::RobotFeedback& feedback) {
    const std::array<QLabel*, 3> labels{m_ui->speed1, m_ui->speed2, m_ui->speed3};
    for (int k = 0; k < 3; ++k) {
        const double degPerS = feedback.speedsDegPerS[k];
        labels[static_cast<std::size_t>(k)]->setText(feedback.hasActuals
                                                         ? tr("%1 °/s (%2 rad/s)")
                                                               .arg(degPerS, 0, 'f', 1)
                                                               .arg(degPerS * kRadPerDeg, 0, 'f', 3)
                                                         : QStringLiteral("–"));
    }
}

void RobotStatusPanel::updateControls() {
    const link::RobotLink& robotLink = m_session.link();
    const bool connected = robotLink.state() == link::LinkState::Connected;
    const bool offered = connected && robotLink.lastFeedback().hasLocalControl();
    {
        const QSignalBlocker block(m_ui->localControlBox);
        m_ui->localControlBox->setChecked(m_local);
    }
    m_ui->localControlBox->setEnabled(offered && m_coilRequest == 0);
    const bool sendable = offered && m_local && m_coilRequest == 0;
    for (QWidget* w : std::array<QWidget*, 3>{m_ui->theta1, m_ui->theta2, m_ui->theta3}) {
        w->setEnabled(sendable);
    }
    m_ui->sendButton->setEnabled(sendable && m_sendRequest == 0);
    if (connected && !offered && robotLink.lastFeedback().support != link::MapSupport::Unknown) {
        showStatus(m_ui->localStatus,
                   tr("This robot has no local control (map version 4: the embedded robot and "
                      "deltasim have it)"),
                   Tone::Unknown);
    }
}

} // namespace deltalab::app
