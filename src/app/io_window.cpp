#include <QGridLayout>
#include <QHBoxLayout>
#include <QPushButton>
#include <QVBoxLayout>

#include <deltalab/app/io_lamp.h>
#include <deltalab/app/io_window.h>
#include <deltalab/app/robot_session.h>
#include <deltalab/app/status_line.h>
#include <deltalab/core/register_map.h>

#include "form.h"
#include "ui_io_window.h"

namespace deltalab::app {

namespace regs = core::regs;

namespace {

/// Lamps per row in the RO, DO and DI groups.
constexpr int kLampsPerRow = 8;
const QColor kEffectorColor(0xff, 0xb0, 0x20);
const QColor kFaultColor(0xe0, 0x30, 0x30);
const QColor kInputColor(0x30, 0x9c, 0xff);
const QString kUnavailableTip =
    QStringLiteral("Not offered by this robot (it has only the original register block)");

/// Where output k (0-based: RO[1..8] then DO[1..16]) lives.
int outputCoil(int robotOutput) {
    return robotOutput == 0 ? regs::kCoilEffector : regs::kCoilRobotOutputs + robotOutput - 1;
}

} // namespace

IoWindow::IoWindow(RobotSession& session, QWidget* parent)
    : QWidget(parent)
    , m_session(session)
    , m_ui(setUpForm<::Ui::IoWindow>(this)) {

    struct RobotLamp {
        const char* objectName;
        const char* caption;
        const char* tip;
        QColor color;
    };
    const RobotLamp robotLamps[] = {
        {"effectorLamp", "Effector RO[1]", "Coil 0: gripper / vacuum on", kEffectorColor},
        {"reachedLamp", "Position reached", "Coil 1: every joint within tolerance and settled",
         QColor(0x2e, 0xcc, 0x40)},
        {"sensorLamp", "Sensor RI[1]", "Coil 2: an object under the effector", kInputColor},
        {"movingLamp", "Moving", "Status bit 0 of input register 18: a joint is moving",
         QColor(0x2e, 0xcc, 0x40)},
        {"faultLamp", "Fault",
         "Status bit 2 of input register 18: a joint lags its setpoint by more than the "
         "following-error limit (a stalled motor, gains too low)",
         kFaultColor},
    };
    for (const RobotLamp& r : robotLamps) {
        auto* lamp = new IoLamp(tr(r.caption), m_ui->robotGroup);
        lamp->setObjectName(QString::fromLatin1(r.objectName));
        lamp->setToolTip(tr(r.tip));
        lamp->setOnColor(r.color);
        m_ui->robotLayout->addWidget(lamp);
    }
    m_ui->robotLayout->addStretch();
    buildOutputs();
    buildInputs();

    link::RobotLink& link = m_session.link();
    connect(&link, &link::RobotLink::feedbackReceived, this, &IoWindow::onFeedback);
    connect(&link, &link::RobotLink::stateChanged, this,
            [this](link::LinkState state, const QString&) { onStateChanged(state); });
    connect(&link, &link::RobotLink::coilWritten, this, &IoWindow::onCoilWritten);

    showUnknown();
    if (link.state() == link::LinkState::Connected) {
        onFeedback(link.lastFeedback());
    }
}

IoWindow::~IoWindow() = default;

void IoWindow::buildOutputs() {
    auto add = [this](QGridLayout* grid, const QString& name, const QString& objectSuffix, int coil,
                      bool extension, int index, const QColor& color) {
        auto* cell = new QWidget(grid->parentWidget());
        auto* row = new QHBoxLayout(cell);
        row->setContentsMargins(0, 0, 0, 0);
        row->setSpacing(2);
        Output out;
        out.name = name;
        out.coil = coil;
        out.extension = extension;
        out.lamp = new IoLamp({}, cell);
        out.lamp->setObjectName(objectSuffix + QStringLiteral("Lamp") + QString::number(index + 1));
        out.lamp->setOnColor(color);
        out.lamp->setToolTip(tr("%1 as the robot reports it (coil %2)").arg(name).arg(coil));
        out.button = new QPushButton(name, cell);
        out.button->setObjectName(objectSuffix + QStringLiteral("Button") +
                                  QString::number(index + 1));
        out.button->setToolTip(tr("Toggle %1 (write coil %2)").arg(name).arg(coil));
        out.button->setAutoDefault(false);
        out.button->setFocusPolicy(Qt::TabFocus);
        row->addWidget(out.lamp);
        row->addWidget(out.button);
        grid->addWidget(cell, index / kLampsPerRow, index % kLampsPerRow);
        const std::size_t k = m_outputs.size();
        connect(out.button, &QPushButton::clicked, this, [this, k] { toggle(k); });
        m_outputs.push_back(out);
    };
    for (int i = 0; i < regs::kRobotOutputCount; ++i) {
        add(m_ui->roGrid, QStringLiteral("RO[%1]").arg(i + 1), QStringLiteral("ro"), outputCoil(i),
            i > 0, i, i == 0 ? kEffectorColor : QColor(0x2e, 0xcc, 0x40));
    }
    for (int i = 0; i < regs::kDigitalOutputCount; ++i) {
        add(m_ui->doGrid, QStringLiteral("DO[%1]").arg(i + 1), QStringLiteral("do"),
            regs::kCoilDigitalOutputs + i, true, i, QColor(0x2e, 0xcc, 0x40));
    }
}

void IoWindow::buildInputs() {
    for (int i = 0; i < regs::kDigitalInputCount; ++i) {
        auto* lamp = new IoLamp(QStringLiteral("DI[%1]").arg(i + 1), m_ui->diGroup);
        lamp->setObjectName(QStringLiteral("diLamp") + QString::number(i + 1));
        lamp->setOnColor(kInputColor);
        lamp->setToolTip(
            tr("DI[%1] (discrete input %2)").arg(i + 1).arg(regs::kDiscreteInputs + i));
        m_ui->diGrid->addWidget(lamp, i / kLampsPerRow, i % kLampsPerRow);
        m_inputs.push_back(lamp);
    }
}

IoLamp* IoWindow::effectorLamp() const {
    return findChild<IoLamp*>(QStringLiteral("effectorLamp"));
}

IoLamp* IoWindow::reachedLamp() const {
    return findChild<IoLamp*>(QStringLiteral("reachedLamp"));
}

IoLamp* IoWindow::sensorLamp() const {
    return findChild<IoLamp*>(QStringLiteral("sensorLamp"));
}

IoLamp* IoWindow::robotOutputLamp(int n) const {
    return m_outputs.at(static_cast<std::size_t>(n - 1)).lamp;
}

QPushButton* IoWindow::robotOutputButton(int n) const {
    return m_outputs.at(static_cast<std::size_t>(n - 1)).button;
}

IoLamp* IoWindow::digitalOutputLamp(int n) const {
    return m_outputs.at(static_cast<std::size_t>(regs::kRobotOutputCount + n - 1)).lamp;
}

QPushButton* IoWindow::digitalOutputButton(int n) const {
    return m_outputs.at(static_cast<std::size_t>(regs::kRobotOutputCount + n - 1)).button;
}

IoLamp* IoWindow::digitalInputLamp(int n) const {
    return m_inputs.at(static_cast<std::size_t>(n - 1));
}

QString IoWindow::statusText() const {
    return m_ui->statusLabel->text();
}

void IoWindow::onFeedback(const link::RobotFeedback& feedback) {
    if (m_session.link().state() != link::LinkState::Connected) {
        return;
    }
    const bool extended = feedback.support == link::MapSupport::Extended;
    if (!m_haveFeedback) {
        setStatus(extended ? tr("Connected: all I/O available.")
                           : tr("Connected to a robot with only the original register block: "
                                "RO[2..8], DO and DI are not available."));
    }
    m_haveFeedback = true;
    auto show = [extended](IoLamp* lamp, bool on, bool needsExtension) {
        if (needsExtension && !extended) {
            lamp->setState(IoLamp::State::Unavailable);
            lamp->setToolTip(kUnavailableTip);
        } else {
            lamp->setOn(on);
        }
    };
    show(effectorLamp(), feedback.effectorOn, false);
    show(reachedLamp(), feedback.reached, false);
    show(sensorLamp(), feedback.sensor, false);
    show(findChild<IoLamp*>(QStringLiteral("movingLamp")),
         (feedback.status & regs::kStatusMoving) != 0, true);
    show(findChild<IoLamp*>(QStringLiteral("faultLamp")),
         (feedback.status & regs::kStatusFault) != 0, true);

    for (std::size_t k = 0; k < m_outputs.size(); ++k) {
        const Output& out = m_outputs[k];
        const bool on = k < regs::kRobotOutputCount
                            ? feedback.robotOutputs[k]
                            : feedback.digitalOutputs[k - regs::kRobotOutputCount];
        show(out.lamp, on, out.extension);
        const bool available = extended || !out.extension;
        out.button->setEnabled(available);
        if (!available) {
            out.button->setToolTip(kUnavailableTip);
        }
    }
    for (std::size_t i = 0; i < m_inputs.size(); ++i) {
        show(m_inputs[i], feedback.digitalInputs[i], true);
    }
}

void IoWindow::onStateChanged(link::LinkState state) {
    if (state != link::LinkState::Connected) {
        showUnknown();
        setStatus(tr("No robot connected."));
    }
}

void IoWindow::showUnknown() {
    m_haveFeedback = false;
    for (IoLamp* lamp : findChildren<IoLamp*>()) {
        lamp->setState(IoLamp::State::Unknown);
    }
    for (const Output& out : m_outputs) {
        out.button->setEnabled(false);
    }
}

void IoWindow::toggle(std::size_t output) {
    const Output& out = m_outputs.at(output);
    // The opposite of what the robot last reported, not of what was last clicked.
    const bool on = !out.lamp->isOn();
    m_session.link().writeCoil(out.coil, on);
    setStatus(tr("Writing %1 %2…").arg(out.name, on ? tr("ON") : tr("OFF")));
}

void IoWindow::onCoilWritten(int address, bool on, bool ok, const QString& error) {
    for (const Output& out : m_outputs) {
        if (out.coil != address) {
            continue;
        }
        out.lamp->setWriteFailed(!ok);
        if (ok) {
            setStatus(tr("%1 written %2.").arg(out.name, on ? tr("ON") : tr("OFF")));
        } else {
            out.lamp->setToolTip(tr("Writing %1 failed: %2").arg(out.name, error));
            setStatus(
                tr("Writing %1 %2 failed: %3").arg(out.name, on ? tr("ON") : tr("OFF"), error),
                true);
        }
        return;
    }
}

void IoWindow::setStatus(const QString& text, bool error) {
    showStatus(m_ui->statusLabel, text, error);
}

} // namespace deltalab::app
