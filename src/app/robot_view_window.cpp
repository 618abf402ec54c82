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
}

void RobotViewWindow::updateGhost() {
    view().setTargetAngles(m_hasTarget && m_ui->ghostCheck->isChecked()
                               ? std::optional<core::JointAngles>(m_session.lastTarget())
                               : std::nullopt);
}

void RobotViewWindow::refreshTableObjects() {
    view().setTableObjects(m_session.usingEmbedded() ? m_session.embeddedConfig().robot.objects
                                                     : std::vector<sim::TableObject>{});
}

} // namespace deltalab::app
