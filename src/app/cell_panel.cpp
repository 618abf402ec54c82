#include <initializer_list>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QPushButton>

#include <deltalab/app/cell_panel.h>
#include <deltalab/app/robot_session.h>
#include <deltalab/app/status_line.h>
#include <deltalab/sim/scene_presets.h>

#include "form.h"
#include "ui_cell_panel.h"

namespace deltalab::app {

namespace regs = core::regs;

CellPanel::CellPanel(RobotSession& session, QWidget* parent)
    : QWidget(parent)
    , m_session(session)
    , m_ui(setUpForm<::Ui::CellPanel>(this)) {
    m_ui->sceneCombo->addItem(tr("default (one part)"), QString());
    for (const std::string& name : sim::scenePresetNames()) {
        m_ui->sceneCombo->addItem(QString::fromStdString(name), QString::fromStdString(name));
    }
    connect(m_ui->sceneCombo, &QComboBox::activated, this,
            [this](int index) { chooseScene(m_ui->sceneCombo->itemData(index).toString()); });
    connect(m_ui->resetButton, &QPushButton::clicked, this, &CellPanel::resetScene);
    connect(m_ui->applyBeltButton, &QPushButton::clicked, this,
            [this] { setBelt(m_ui->beltSpeedSpin->value(), m_ui->beltIntervalSpin->value()); });

    connect(&m_session.cell(), &CellMonitor::reportChanged, this, &CellPanel::showReport);
    connect(&m_session.link(), &link::RobotLink::stateChanged, this, &CellPanel::updateControls);
    connect(&m_session.link(), &link::RobotLink::feedbackReceived, this, [this] {
        if (m_ui->resetButton->isEnabled() != m_session.cell().available()) {
            updateControls();
        }
    });
    connect(&m_session, &RobotSession::embeddedSceneChanged, this, &CellPanel::showScene);
    connect(&m_session, &RobotSession::embeddedListening, this, &CellPanel::showScene);
    connect(&m_session.link(), &link::RobotLink::coilWritten, this,
            [this](int, bool, bool ok, const QString& error, quint64 requestId) {
                if (requestId != m_resetRequest) {
                    return;
                }
                m_resetRequest = 0;
                showStatus(m_ui->cellStatus,
                           ok ? tr("Scene reset: every part is back where the scene has it")
                              : tr("Scene not reset: %1").arg(error),
                           !ok);
                m_session.cell().refresh();
            });
    connect(&m_session, &RobotSession::embeddedRequestFinished, this,
            [this](quint64 requestId, const QString& error) {
                if (requestId != m_sceneRequest) {
                    return;
                }
                m_sceneRequest = 0;
                showStatus(m_ui->cellStatus,
                           error.isEmpty() ? tr("The robot is in the new scene")
                                           : tr("Scene not changed: %1").arg(error),
                           !error.isEmpty());
                m_session.cell().refresh();
            });
    showScene();
}

CellPanel::~CellPanel() = default;

QString CellPanel::statusText() const {
    return m_ui->cellStatus->text();
}

void CellPanel::resetScene() {
    if (!m_session.cell().available()) {
        showStatus(m_ui->cellStatus, tr("This robot has no work cell (map version 3)"), true);
        return;
    }
    m_resetRequest = m_session.link().writeCoil(regs::kCoilSceneReset, true);
}

void CellPanel::chooseScene(const QString& preset) {
    m_sceneRequest = m_session.setEmbeddedScene(preset);
    if (m_sceneRequest == 0) {
        showStatus(m_ui->cellStatus, tr("Scene %1 is used when the embedded robot starts")
                                         .arg(preset.isEmpty() ? tr("default") : preset));
    }
}

void CellPanel::setBelt(double speedMmPerS, double partIntervalS) {
    m_sceneRequest = m_session.setEmbeddedBelt(speedMmPerS, partIntervalS);
    if (m_sceneRequest == 0) {
        showStatus(m_ui->cellStatus, m_session.knownCellScene().belt.present
                                         ? tr("The belt's values are used when the embedded "
                                              "robot starts")
                                         : tr("This scene has no belt"));
    }
}

void CellPanel::showReport(const CellReport& report) {
    m_ui->placedValue->setNum(report.placed);
    m_ui->droppedValue->setNum(report.dropped);
    m_ui->missedValue->setNum(report.missed);
    m_ui->collisionsValue->setNum(report.collisions);
}

void CellPanel::showScene() {
    const int index = m_ui->sceneCombo->findData(m_session.embeddedScene());
    m_ui->sceneCombo->setCurrentIndex(std::max(index, 0));
    const core::CellBelt& belt = m_session.knownCellScene().belt;
    m_ui->beltBox->setVisible(belt.present);
    m_ui->beltSpeedSpin->setValue(belt.speedMmPerS);
    m_ui->beltSpeedValue->setText(tr("while DO[%1] is on").arg(belt.runOutput));
    m_ui->beltIntervalSpin->setValue(belt.partIntervalS);
    m_ui->beltIntervalValue->setText(tr("of running, %1 parts in all; photo-eye on DI[%2]")
                                         .arg(belt.partCount)
                                         .arg(belt.eyeInput));
    updateControls();
}

void CellPanel::updateControls() {
    const bool embedded = m_session.usingEmbedded();
    m_ui->sceneCombo->setEnabled(embedded);
    m_ui->sceneCombo->setToolTip(
        embedded ? tr("The work cell the embedded robot stands in; choosing one starts it afresh")
                 : tr("An external robot's scene is its own (deltasim --scene)"));
    m_ui->resetButton->setEnabled(m_session.cell().available());
    // An external robot's belt is its own (deltasim --config): shown, not changed.
    for (QWidget* w : std::initializer_list<QWidget*>{m_ui->beltSpeedSpin, m_ui->beltIntervalSpin,
                                                      m_ui->applyBeltButton}) {
        w->setEnabled(embedded);
    }
    if (!m_session.cell().available()) {
        for (QLabel* value :
             {m_ui->placedValue, m_ui->droppedValue, m_ui->missedValue, m_ui->collisionsValue}) {
            value->setText(QStringLiteral("–"));
        }
    }
}

} // namespace deltalab::app
