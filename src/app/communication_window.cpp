#include <QHostAddress>
#include <QTime>

#include <deltalab/app/communication_window.h>
#include <deltalab/app/robot_choice.h>
#include <deltalab/app/robot_session.h>
#include <deltalab/app/status_line.h>

#include "form.h"
#include "ui_communication_window.h"

namespace deltalab::app {

namespace {

using core::regs::WordOrder;

QString stateColor(link::LinkState state) {
    switch (state) {
    case link::LinkState::Connected: return toneColor(Tone::Good);
    case link::LinkState::Connecting:
    case link::LinkState::Reconnecting: return toneColor(Tone::Pending);
    case link::LinkState::Error: return toneColor(Tone::Error);
    case link::LinkState::Disconnected: break;
    }
    return toneColor(Tone::Unknown);
}

} // namespace

CommunicationWindow::CommunicationWindow(RobotSession& session, QWidget* parent)
    : QWidget(parent)
    , m_session(session)
    , m_ui(setUpForm<::Ui::CommunicationWindow>(this)) {
    // In a small subwindow the form scrolls instead of squeezing its rows together.
    m_ui->scrollContents->setMinimumSize(m_ui->scrollContents->sizeHint());
    for (const auto& o : core::regs::kWordOrderNames) {
        m_ui->orderCombo->addItem(QStringLiteral("%1 (%2)").arg(o.name, o.meaning),
                                  static_cast<int>(o.order));
    }
    // Each label explains its field too: a student points at the words first.
    for (QFormLayout* form : {m_ui->form, m_ui->timingForm}) {
        for (int row = 0; row < form->rowCount(); ++row) {
            QLayoutItem* label = form->itemAt(row, QFormLayout::LabelRole);
            QLayoutItem* field = form->itemAt(row, QFormLayout::FieldRole);
            if (label && field && label->widget() && field->widget()) {
                label->widget()->setToolTip(field->widget()->toolTip());
            }
        }
    }
    loadSettings();
    // The program may have been started on a robot other than the saved choice (--host).
    if (m_session.link().state() != link::LinkState::Disconnected || m_session.usingEmbedded()) {
        m_ui->embeddedRadio->setChecked(m_session.usingEmbedded());
        m_ui->externalRadio->setChecked(!m_session.usingEmbedded());
        if (!m_session.usingEmbedded()) {
            m_ui->hostEdit->setText(m_session.link().settings().host);
            m_ui->portSpin->setValue(m_session.link().settings().port);
        }
    }
    connect(m_ui->embeddedRadio, &QRadioButton::toggled, this, &CommunicationWindow::updateEnabled);
    connect(m_ui->connectButton, &QPushButton::clicked, this, &CommunicationWindow::connectRobot);
    connect(m_ui->disconnectButton, &QPushButton::clicked, this,
            &CommunicationWindow::disconnectRobot);
    connect(&m_session.link(), &link::RobotLink::stateChanged, this,
            &CommunicationWindow::onLinkState);
    connect(&m_session.link(), &link::RobotLink::mapDetected, this, [this](link::MapSupport m) {
        m_ui->mapLabel->setText(m == link::MapSupport::Extended
                                    ? tr("Register map: DeltaLab (full)")
                                    : tr("Register map: original block only (reduced mode)"));
    });
    connect(&m_session, &RobotSession::embeddedListening, this, [this](quint16 port) {
        if (m_ui->embeddedRadio->isChecked()) {
            m_ui->stateLabel->setText(tr("Embedded robot listening on 127.0.0.1:%1").arg(port));
        }
    });
    connect(&m_session, &RobotSession::errorOccurred, this, &CommunicationWindow::showError);
    // What the robot answered when it went wrong (an exception, a malformed reply, values that
    // do not match), as the last error.
    connect(&m_session.link(), &link::RobotLink::errorOccurred, this,
            &CommunicationWindow::showError);
    updateEnabled();
    onLinkState(m_session.link().state(), m_session.link().stateReason());
}

CommunicationWindow::~CommunicationWindow() = default;

void CommunicationWindow::loadSettings() {
    const RobotChoice c = RobotChoice::load();
    m_ui->embeddedRadio->setChecked(c.embedded);
    m_ui->externalRadio->setChecked(!c.embedded);
    m_ui->hostEdit->setText(c.link.host);
    m_ui->portSpin->setValue(c.link.port);
    m_ui->unitSpin->setValue(c.link.unitId);
    m_ui->pollSpin->setValue(c.link.pollIntervalMs);
    m_ui->timeoutSpin->setValue(c.link.timeoutMs);
    m_ui->orderCombo->setCurrentIndex(
        std::max(0, m_ui->orderCombo->findData(static_cast<int>(c.link.wordOrder))));
}

void CommunicationWindow::saveSettings(const link::LinkSettings& form) const {
    RobotChoice c;
    c.embedded = m_ui->embeddedRadio->isChecked();
    c.link = form;
    c.link.host = m_ui->hostEdit->text().trimmed(); // as typed, brackets and all
    c.save();
}

void CommunicationWindow::updateEnabled() {
    const bool external = m_ui->externalRadio->isChecked();
    for (QWidget* w : {static_cast<QWidget*>(m_ui->hostEdit), static_cast<QWidget*>(m_ui->portSpin),
                       static_cast<QWidget*>(m_ui->unitSpin)}) {
        w->setEnabled(external);
    }
}

std::optional<link::LinkSettings> CommunicationWindow::settingsFromForm(QString* error) const {
    link::LinkSettings s;
    QString host = m_ui->hostEdit->text().trimmed();
    if (m_ui->externalRadio->isChecked()) {
        // An IPv6 literal may come in URL brackets ([::1]); the link takes it bare.
        if (host.startsWith(QLatin1Char('[')) && host.endsWith(QLatin1Char(']'))) {
            host = host.mid(1, host.size() - 2);
        }
        QHostAddress address;
        if (!address.setAddress(host)) {
            *error = tr("'%1' is not an IP address (for example 192.0.2.10 or ::1)").arg(host);
            return std::nullopt;
        }
        if (m_ui->portSpin->value() < 1 || m_ui->portSpin->value() > 65535) {
            *error = tr("the port must be 1…65535");
            return std::nullopt;
        }
    }
    s.host = host;
    s.port = static_cast<quint16>(m_ui->portSpin->value());
    s.unitId = static_cast<quint8>(m_ui->unitSpin->value());
    s.pollIntervalMs = m_ui->pollSpin->value();
    s.timeoutMs = m_ui->timeoutSpin->value();
    s.wordOrder = static_cast<WordOrder>(m_ui->orderCombo->currentData().toInt());
    return s;
}

bool CommunicationWindow::connectRobot() {
    QString error;
    const auto s = settingsFromForm(&error);
    if (!s) {
        showError(tr("Not connected: %1").arg(error));
        return false;
    }
    saveSettings(*s);
    m_ui->errorLabel->clear();
    m_ui->mapLabel->clear();
    if (m_ui->embeddedRadio->isChecked()) {
        m_session.connectEmbedded(*s);
    } else {
        m_session.connectExternal(*s);
    }
    return true;
}

void CommunicationWindow::disconnectRobot() {
    m_session.disconnectRobot();
}

void CommunicationWindow::onLinkState(link::LinkState state, const QString& reason) {
    QString text = QString::fromLatin1(link::toString(state));
    text[0] = text[0].toUpper();
    if (state != link::LinkState::Disconnected) {
        // The robot the link really talks to, whatever the form shows now.
        text += (state == link::LinkState::Connected ? tr(" to %1") : tr(" (%1)")).arg(robotName());
    }
    if (!reason.isEmpty()) {
        text += QStringLiteral(" — ") + reason;
    }
    m_ui->stateLabel->setText(text);
    m_ui->stateLabel->setStyleSheet(QStringLiteral("color: %1;").arg(stateColor(state)));
    // Connect again with other settings at any time (the link closes and reopens).
    m_ui->connectButton->setEnabled(true);
    m_ui->disconnectButton->setEnabled(state != link::LinkState::Disconnected &&
                                       state != link::LinkState::Error);
    // Connecting or reconnecting says why when an attempt failed (refused, timed out) and
    // another follows; at the start of an attempt it only names the address tried.
    const bool failure =
        state == link::LinkState::Error ||
        ((state == link::LinkState::Connecting || state == link::LinkState::Reconnecting) &&
         !reason.isEmpty() && reason != link::attemptReason(m_session.link().settings()));
    if (failure) {
        showError(reason.isEmpty() ? QString() : tr("%1 — %2").arg(reason, robotName()));
    }
}

QString CommunicationWindow::robotName() const {
    const link::LinkSettings& s = m_session.link().settings();
    const QString address = s.host.contains(QLatin1Char(':'))
                                ? QStringLiteral("[%1]:%2").arg(s.host).arg(s.port)
                                : QStringLiteral("%1:%2").arg(s.host).arg(s.port);
    return m_session.usingEmbedded() ? tr("the embedded virtual robot on %1").arg(address)
                                     : tr("the robot at %1").arg(address);
}

void CommunicationWindow::showError(const QString& message) {
    // One sentence with the time it happened: "Connection refused — the robot at
    // 127.0.0.1:1502, at 14:33:29."
    QString sentence = message.trimmed();
    while (sentence.endsWith(QLatin1Char('.'))) {
        sentence.chop(1);
    }
    if (!sentence.isEmpty()) {
        sentence[0] = sentence[0].toUpper();
        sentence += tr(", at %1.").arg(QTime::currentTime().toString(QStringLiteral("HH:mm:ss")));
    }
    m_ui->errorLabel->setStyleSheet(toneStyle(Tone::Error));
    m_ui->errorLabel->setText(sentence);
}

} // namespace deltalab::app
