#include <QCheckBox>
#include <QToolButton>

#include <deltalab/app/robot_session.h>
#include <deltalab/app/robot_view.h>
#include <deltalab/app/robot_view_window.h>

#include "form.h"
#include "ui_robot_view_window.h"

namespace deltalab::app {

RobotViewWindow::RobotViewWindow(RobotSession& session, QWidget* parent)
    : QWidget(parent)
    , m_session(session)
    , m_ui(setUpForm<Ui::RobotViewWindow>(this)) {
    RobotView* v = m_ui->robotView;
    v->setKinematics(m_session.kinematics());
    v->setActualAngles(m_session.lastTarget());

    const std::pair<QToolButton*, core::CameraPreset> presets[] = {
        {m_ui->topButton, core::CameraPreset::Top},
        {m_ui->frontButton, core::CameraPreset::Front},
        {m_ui->sideButton, core::CameraPreset::Side},
        {m_ui->isoButton, core::CameraPreset::Iso},
    };
    for (const auto& [button, preset] : presets) {
        connect(button, &QToolButton::clicked, v, [v, p = preset] { v->applyPreset(p); });
    }
    connect(m_ui->orthoCheck, &QCheckBox::toggled, v, [v](bool on) {
        v->setProjection(on ? core::Projection::Orthographic : core::Projection::Perspective);
    });
    connect(m_ui->envelopeCheck, &QCheckBox::toggled, v, &RobotView::setShowEnvelope);
    connect(m_ui->trailCheck, &QCheckBox::toggled, v, &RobotView::setShowTrail);
    connect(m_ui->ghostCheck, &QCheckBox::toggled, this, &RobotViewWindow::updateGhost);
    connect(m_ui->clearTrailButton, &QToolButton::clicked, v, &RobotView::clearTrail);

    connect(&m_session, &RobotSession::geometryChanged, this,
            [this] { view().setKinematics(m_session.kinematics()); });
    connect(&m_session, &RobotSession::targetSent, this, [this] {
        m_hasTarget = true;
        updateGhost();
    });
    connect(&m_session.link(), &link::RobotLink::feedbackReceived, this,
            &RobotViewWindow::onFeedback);
    connect(&m_session.link(), &link::RobotLink::stateChanged, this, [this](link::LinkState s) {
        refreshTableObjects();
        if (s != link::LinkState::Connected) {
            m_ui->statusLine->setText(tr("Link %1: showing the last known pose")
                                          .arg(QString::fromUtf8(link::toString(s))));
        }
    });
    connect(&m_session, &RobotSession::embeddedListening, this,
            &RobotViewWindow::refreshTableObjects);
    connect(&m_session, &RobotSession::embeddedSceneChanged, this,
            &RobotViewWindow::refreshTableObjects);
    connect(&m_session.cell(), &CellMonitor::reportChanged, this, &RobotViewWindow::onCellReport);
    connect(&m_session.cell(), &CellMonitor::collisionChanged, this, [this] {
        if (const auto& report = m_session.cell().report()) {
            onCellReport(*report); // the marker comes and goes with the collision stop
        }
    });
    refreshTableObjects();
}

RobotViewWindow::~RobotViewWindow() = default;

RobotView& RobotViewWindow::view() const {
    return *m_ui->robotView;
}

void RobotViewWindow::onFeedback(const link::RobotFeedback& feedback) {
    RobotView& v = view();
    if (feedback.hasActuals) {
        v.setActualAngles(feedback.anglesDeg);
        m_ui->statusLine->setText(tr("Actual angles from the robot"));
    } else {
        // The original register map has no actual angles: the best known pose is the target.
        v.setActualAngles(m_session.lastTarget());
        m_ui->statusLine->setText(
            tr("This robot reports no actual angles (original register map): showing the "
               "target"));
    }
    v.setEffectorOn(feedback.effectorOn);
    v.setSensor(feedback.sensor);
    const core::CellBelt& belt = m_session.knownCellScene().belt;
    if (belt.present) {
        const auto bit = [](const auto& bits, int n) {
            return n >= 1 && n <= static_cast<int>(bits.size()) && bits[std::size_t(n - 1)];
        };
        if (m_lastFeedbackMs >= 0 && bit(feedback.digitalOutputs, belt.runOutput)) {
            m_beltTravelMm +=
                belt.speedMmPerS * 1e-3 * double(feedback.timestampMs - m_lastFeedbackMs);
            v.setBeltTravel(m_beltTravelMm);
        }
        v.setPhotoEyeLit(bit(feedback.digitalInputs, belt.eyeInput));
    }
    m_lastFeedbackMs = feedback.timestampMs;
}

void RobotViewWindow::onCellReport(const CellReport& report) {
    const sim::SimConfig& config = m_session.embeddedConfig();
    const std::vector<sim::TableObject> objects =
        m_session.usingEmbedded() ? config.robot.objects : std::vector<sim::TableObject>{};
    const core::CellBelt& belt = m_session.knownCellScene().belt;
    core::CellLiveState live;
    for (std::size_t i = 0; i < report.parts.size(); ++i) {
        const CellReport::ReportedPart& p = report.parts[i];
        if (p.state == sim::PartState::Absent) {
            continue;
        }
        core::CellPartShape shape;
        shape.top = p.top;
        shape.radiusMm = i < objects.size() ? objects[i].radius : belt.partRadiusMm;
        shape.heightMm = i < objects.size() ? objects[i].height : belt.partHeightMm;
        shape.held = p.state == sim::PartState::Held;
        shape.placed = p.state == sim::PartState::Placed;
        live.parts.push_back(shape);
    }
    if (m_session.cell().collided()) {
        live.collision = report.collisionPoint;
    }
    view().setCellState(live);
}

void RobotViewWindow::updateGhost() {
    view().setTargetAngles(m_hasTarget && m_ui->ghostCheck->isChecked()
                               ? std::optional<core::JointAngles>(m_session.lastTarget())
                               : std::nullopt);
}

void RobotViewWindow::refreshTableObjects() {
    view().setCellScene(m_session.knownCellScene());
    view().setTableObjects(m_session.usingEmbedded() ? m_session.embeddedConfig().robot.objects
                                                     : std::vector<sim::TableObject>{});
    if (const auto& report = m_session.cell().report()) {
        onCellReport(*report); // the parts where the robot has them, not where they start
    }
}

} // namespace deltalab::app
