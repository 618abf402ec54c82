#include <algorithm>
#include <cmath>

#include <QApplication>
#include <QKeyEvent>
#include <QLabel>
#include <QSettings>
#include <QSignalBlocker>
#include <QTimer>
#include <QToolButton>

#include <deltalab/app/app_settings.h>
#include <deltalab/app/control_window.h>
#include <deltalab/app/point_table_model.h>
#include <deltalab/app/robot_session.h>
#include <deltalab/app/status_line.h>
#include <deltalab/core/workspace.h>

#include "form.h"
#include "ui_control_window.h"

namespace deltalab::app {

namespace {

/// Slider steps per unit: 0.01° or 0.01 mm resolution.
constexpr double kSliderScale = 100.0;
const QString kInvalidStyle = QStringLiteral("QDoubleSpinBox { background: #ffc8c8; }");

QString triple(const char* a, const char* b, const char* c, const Eigen::Vector3d& v,
               const char* unit) {
    auto n = [](double x) {
        const QString s = QString::number(x, 'f', 3);
        return s == QLatin1String("-0.000") ? QStringLiteral("0.000") : s;
    };
    return QStringLiteral("%1 %2   %3 %4   %5 %6 %7")
        .arg(QString::fromUtf8(a), n(v[0]), QString::fromUtf8(b), n(v[1]), QString::fromUtf8(c),
             n(v[2]), QString::fromUtf8(unit));
}

int toSlider(double v) {
    return static_cast<int>(std::lround(v * kSliderScale));
}

} // namespace

ControlWindow::ControlWindow(RobotSession& session, QWidget* parent)
    : QWidget(parent)
    , m_session(session)
    , m_ui(setUpForm<::Ui::ControlWindow>(this)) {
    m_joint = {Axis{m_ui->sliderA1, m_ui->spinA1, m_ui->jointMinus1, m_ui->jointPlus1},
               Axis{m_ui->sliderA2, m_ui->spinA2, m_ui->jointMinus2, m_ui->jointPlus2},
               Axis{m_ui->sliderA3, m_ui->spinA3, m_ui->jointMinus3, m_ui->jointPlus3}};
    m_world = {Axis{m_ui->sliderX, m_ui->spinX, m_ui->worldMinusX, m_ui->worldPlusX},
               Axis{m_ui->sliderY, m_ui->spinY, m_ui->worldMinusY, m_ui->worldPlusY},
               Axis{m_ui->sliderZ, m_ui->spinZ, m_ui->worldMinusZ, m_ui->worldPlusZ}};
    for (int i = 0; i < 3; ++i) {
        bindAxis(Mode::Joint, i);
        bindAxis(Mode::World, i);
    }
    // Typed angles may leave the limits (the field then turns red); sliders span the limits.
    for (const Axis& a : m_joint) {
        a.spin->setRange(-180.0, 180.0);
    }

    m_jogTimer = new QTimer(this);
    m_jogTimer->setObjectName(QStringLiteral("jogTimer"));
    m_jogTimer->setInterval(kJogPeriodMs);
    // The rate is the period, not the period give or take a coarse timer's 5 %.
    m_jogTimer->setTimerType(Qt::PreciseTimer);
    connect(m_jogTimer, &QTimer::timeout, this, &ControlWindow::onJogTimer);
    // Jog keys are caught before any child (a spin box would swallow the letters).
    for (QWidget* w : findChildren<QWidget*>()) {
        w->installEventFilter(this);
    }
    // Jogging stops the moment focus leaves this window.
    m_focusConnection =
        connect(qApp, &QApplication::focusChanged, this, [this](QWidget*, QWidget* now) {
            if (jogging() && (!now || !isAncestorOf(now))) {
                stopJog();
            }
        });

    QSettings settings;
    m_ui->jogStep->setValue(
        settings.value(settings::kJogStepDeg, settings::kDefaultJogStepDeg).toDouble());
    connect(m_ui->modeTabs, &QTabWidget::currentChanged, this, [this] {
        stopJog();
        QSettings s;
        const bool joint = mode() == Mode::Joint;
        const QString key = joint ? settings::kJogStepDeg : settings::kJogStepMm;
        const double fallback = joint ? settings::kDefaultJogStepDeg : settings::kDefaultJogStepMm;
        const QSignalBlocker block(m_ui->jogStep);
        m_ui->jogStep->setValue(s.value(key, fallback).toDouble());
        m_ui->jogUnit->setText(joint ? tr("° per step") : tr("mm per step"));
        m_ui->keyHint->setText(joint ? tr("Keys: Q/A, W/S, E/D jog α1, α2, α3 while held")
                                     : tr("Keys: Q/A, W/S, E/D jog X, Y, Z while held"));
    });
    connect(m_ui->jogStep, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        QSettings().setValue(mode() == Mode::Joint ? settings::kJogStepDeg : settings::kJogStepMm,
                             v);
    });
    connect(m_ui->saveButton, &QPushButton::clicked, this, &ControlWindow::saveAsPoint);
    connect(m_ui->moveButton, &QPushButton::clicked, this, &ControlWindow::sendFromWorld);
    // "Target sent" waits for the robot's answer to this window's own target.
    connect(&m_session, &RobotSession::targetSent, this,
            [this](const core::JointAngles&, quint16 sequence) { onTargetSent(sequence); });
    connect(&m_session.link(), &link::RobotLink::targetAccepted, this,
            &ControlWindow::onTargetAccepted);
    connect(&m_session.link(), &link::RobotLink::targetRefused, this,
            [this](quint16 sequence, int, const QString& reason) {
                onTargetRefused(sequence, reason);
            });
    connect(&m_session.link(), &link::RobotLink::mapDetected, this,
            [this](link::MapSupport support) {
                showSpeedSupport(support != link::MapSupport::Original);
            });
    connect(&m_session.link(), &link::RobotLink::holdingRegistersRead, this,
            &ControlWindow::onHoldingRead);
    connect(&m_session.link(), &link::RobotLink::stateChanged, this,
            [this](link::LinkState state, const QString& reason) {
                if (state == link::LinkState::Connected) {
                    return;
                }
                m_readBackId = 0; // its answer, ok = false, says nothing about the target
                m_ui->ackTarget->setText(QStringLiteral("—"));
                if (m_pendingSequence != 0) {
                    // The link drops a target it has not sent: it never reaches the robot.
                    m_pendingSequence = 0;
                    m_ui->statusLine->setStyleSheet(toneStyle(Tone::Error));
                    m_ui->statusLine->setText(
                        tr("Not sent: the link went down before the robot acknowledged the "
                           "target (%1)")
                            .arg(reason));
                }
            });
    connect(&m_session, &RobotSession::geometryChanged, this, &ControlWindow::applyGeometry);
    // Jogs start from the pose the robot holds, read on connect (not from 0°).
    connect(&m_session, &RobotSession::lastTargetAdopted, this, &ControlWindow::showLastTarget);
    connect(&m_session.link(), &link::RobotLink::feedbackReceived, this,
            &ControlWindow::onFeedback);
    connect(&m_session.motion(), &link::MotionControl::motionOwnerChanged, this,
            &ControlWindow::onMotionOwnerChanged);
    connect(&m_session.cell(), &CellMonitor::collisionChanged, this,
            &ControlWindow::onCollisionChanged);

    applyGeometry(m_session.geometry());
}

ControlWindow::~ControlWindow() {
    // QWidget's destructor moves the focus while this is no longer a ControlWindow (found by
    // UBSan): the focus handler must be gone before that.
    disconnect(m_focusConnection);
}

ControlWindow::Mode ControlWindow::mode() const {
    return m_ui->modeTabs->currentWidget() == m_ui->worldTab ? Mode::World : Mode::Joint;
}

void ControlWindow::setMode(Mode mode) {
    m_ui->modeTabs->setCurrentWidget(mode == Mode::World ? m_ui->worldTab : m_ui->jointTab);
}

const std::array<ControlWindow::Axis, 3>& ControlWindow::axes(Mode mode) const {
    return mode == Mode::Joint ? m_joint : m_world;
}

QDoubleSpinBox* ControlWindow::spinBox(Mode mode, int axis) const {
    return axes(mode)[static_cast<std::size_t>(axis)].spin;
}

QSlider* ControlWindow::slider(Mode mode, int axis) const {
    return axes(mode)[static_cast<std::size_t>(axis)].slider;
}

bool ControlWindow::jogging() const {
    return m_jogTimer->isActive();
}

void ControlWindow::bindAxis(Mode mode, int axis) {
    const Axis& a = axes(mode)[static_cast<std::size_t>(axis)];
    connect(a.slider, &QSlider::valueChanged, this, [this, a](int v) {
        // The spin box is the value; the slider only moves it.
        a.spin->setValue(v / kSliderScale);
    });
    connect(a.spin, &QDoubleSpinBox::valueChanged, this, [this, mode, axis, a](double v) {
        const QSignalBlocker block(a.slider);
        a.slider->setValue(toSlider(v));
        onSpinChanged(mode, axis);
    });
    // Dead-man buttons: a jog while held. A button also reports released when the pointer
    // leaves it with the button down, so dragging off stops the jog too.
    for (const auto& [button, direction] : {std::pair{a.minus, -1.0}, std::pair{a.plus, +1.0}}) {
        QAbstractButton* b = button;
        const double d = direction;
        connect(b, &QAbstractButton::pressed, this,
                [this, mode, axis, d, b] { onJogButtonPressed(mode, axis, d, b); });
        connect(b, &QAbstractButton::released, this, [this, b] {
            if (m_jogButton == b) {
                stopJog();
            }
        });
    }
}

void ControlWindow::onSpinChanged(Mode mode, int) {
    if (mode == Mode::Joint) {
        sendFromJoint();
    } else {
        stageWorld(); // Move (or Enter) sends it
    }
}

Eigen::Vector3d ControlWindow::speeds(Mode mode) const {
    if (mode == Mode::Joint) {
        return {m_ui->speedV1->value(), m_ui->speedV2->value(), m_ui->speedV3->value()};
    }
    return {m_ui->speedVel1->value(), m_ui->speedVel2->value(), m_ui->speedVel3->value()};
}

void ControlWindow::sendFromJoint() {
    const core::JointAngles angles(m_joint[0].spin->value(), m_joint[1].spin->value(),
                                   m_joint[2].spin->value());
    // The pose's own problem first (it names the joint), then why nothing may be sent now.
    const core::FkResult fk = m_session.kinematics().forward(angles);
    if (!fk.ok()) {
        markInvalid(Mode::Joint, fk.joint - 1,
                    QString::fromStdString(m_session.kinematics().describe(fk)));
        return;
    }
    if (const QString why = m_session.targetRefusal(); !why.isEmpty()) {
        markInvalid(Mode::Joint, -1, why); // a jog then stops at the last target
        return;
    }
    const core::FkResult r = m_session.sendJointTarget(angles, speeds(Mode::Joint));
    if (r.ok()) {
        showTarget(angles, r.position);
    }
}

void ControlWindow::sendFromWorld() {
    const core::Position p(m_world[0].spin->value(), m_world[1].spin->value(),
                           m_world[2].spin->value());
    const core::IkResult ik = m_session.kinematics().inverse(p);
    if (!ik.ok()) {
        // A world pose fails as a whole: every coordinate field is marked.
        markInvalid(Mode::World, -1, QString::fromStdString(m_session.kinematics().describe(ik)));
        return;
    }
    if (const QString why = m_session.targetRefusal(); !why.isEmpty()) {
        markInvalid(Mode::World, -1, why);
        return;
    }
    const core::IkResult r = m_session.sendWorldTarget(p, speeds(Mode::World));
    if (r.ok()) {
        showTarget(r.angles, p);
    }
}

void ControlWindow::stageWorld() {
    const core::Position p(m_world[0].spin->value(), m_world[1].spin->value(),
                           m_world[2].spin->value());
    m_staged = true;
    const core::IkResult r = m_session.kinematics().inverse(p);
    if (!r.ok()) {
        markInvalid(Mode::World, -1, QString::fromStdString(m_session.kinematics().describe(r)));
        m_ui->worldResult->setText(tr("α1 — α2 — α3 — (no solution)"));
        return;
    }
    clearInvalid();
    m_ui->worldResult->setText(triple("α1", "α2", "α3", r.angles, "°"));
    m_ui->statusLine->setStyleSheet(toneStyle(Tone::Pending));
    m_ui->statusLine->setText(tr("Staged, not sent: press Move (or Enter) to send it"));
}

void ControlWindow::showTarget(const Eigen::Vector3d& anglesDeg,
                               const Eigen::Vector3d& positionMm) {
    clearInvalid();
    showPose(anglesDeg, positionMm);
    m_ui->statusLine->setStyleSheet(toneStyle(Tone::Pending));
    m_ui->statusLine->setText(tr("Sending the target: waiting for the robot to acknowledge it"));
}

void ControlWindow::showPose(const Eigen::Vector3d& anglesDeg, const Eigen::Vector3d& positionMm) {
    m_staged = false;
    // Both modes show the same target: the other mode's fields follow without sending again.
    for (int i = 0; i < 3; ++i) {
        const auto k = static_cast<std::size_t>(i);
        for (const auto& [axis, value] :
             {std::pair{m_joint[k], anglesDeg[i]}, std::pair{m_world[k], positionMm[i]}}) {
            if (std::fabs(axis.spin->value() - value) > 5e-4) {
                const QSignalBlocker blockSpin(axis.spin);
                const QSignalBlocker blockSlider(axis.slider);
                axis.spin->setValue(value);
                axis.slider->setValue(toSlider(value));
            }
        }
    }
    m_ui->jointResult->setText(triple("x", "y", "z", positionMm, "mm"));
    m_ui->worldResult->setText(triple("α1", "α2", "α3", anglesDeg, "°"));
}

void ControlWindow::onTargetSent(quint16 sequence) {
    m_pendingSequence = sequence; // a later target replaces it (the link coalesces jogs)
}

void ControlWindow::onTargetAccepted(quint16 sequence) {
    if (sequence == 0 || sequence != m_pendingSequence) {
        return; // not this window's newest target
    }
    m_pendingSequence = 0;
    m_ui->statusLine->setStyleSheet({});
    m_ui->statusLine->setText(tr("Target sent: the robot acknowledged it"));
    readBackTarget();
}

void ControlWindow::onTargetRefused(quint16 sequence, const QString& reason) {
    if (sequence == 0 || sequence != m_pendingSequence) {
        return;
    }
    m_pendingSequence = 0;
    m_ui->statusLine->setStyleSheet(toneStyle(Tone::Error));
    m_ui->statusLine->setText(tr("The robot refused the target: %1").arg(reason));
    readBackTarget(); // what it holds instead
}

void ControlWindow::readBackTarget() {
    if (m_session.link().state() != link::LinkState::Connected) {
        return;
    }
    if (m_readBackId != 0) {
        m_readBackAgain = true; // one read at a time; the newest answer wins
        return;
    }
    m_readBackAgain = false;
    m_readBackId = m_session.link().readHoldingRegisters(core::regs::kHoldTarget,
                                                         core::regs::kHoldTargetCount);
}

void ControlWindow::onHoldingRead(quint64 requestId, const QVector<quint16>& values, bool ok,
                                  const QString& error) {
    if (requestId == 0 || requestId != m_readBackId) {
        return; // another window's read
    }
    m_readBackId = 0;
    if (ok && values.size() >= core::regs::kHoldTargetCount) {
        const core::regs::WordOrder order = m_session.link().settings().wordOrder;
        Eigen::Vector3d held;
        for (int i = 0; i < 3; ++i) {
            held[i] = core::regs::decodeFloat(values[2 * i], values[2 * i + 1], order);
        }
        m_ui->ackTarget->setText(triple("α1", "α2", "α3", held, "°"));
    } else {
        m_ui->ackTarget->setText(tr("not read back: %1").arg(error));
    }
    if (m_readBackAgain) {
        readBackTarget();
    }
}

void ControlWindow::markInvalid(Mode mode, int axis, const QString& reason) {
    clearInvalid();
    const auto& list = axes(mode);
    for (int i = 0; i < 3; ++i) {
        if (axis < 0 || axis == i) {
            list[static_cast<std::size_t>(i)].spin->setStyleSheet(kInvalidStyle);
        }
    }
    m_invalidReason = reason;
    m_ui->statusLine->setStyleSheet(toneStyle(Tone::Error));
    m_ui->statusLine->setText(tr("Not sent: %1").arg(reason));
}

void ControlWindow::clearInvalid() {
    m_invalidReason.clear();
    for (const auto* list : {&m_joint, &m_world}) {
        for (const Axis& a : *list) {
            a.spin->setStyleSheet({});
        }
    }
}

void ControlWindow::applyGeometry(const core::DeltaGeometry& geometry) {
    for (int i = 0; i < 3; ++i) {
        const core::JointLimits& l = geometry.limits[static_cast<std::size_t>(i)];
        const QSignalBlocker block(m_joint[static_cast<std::size_t>(i)].slider);
        m_joint[static_cast<std::size_t>(i)].slider->setRange(toSlider(l.minDeg),
                                                              toSlider(l.maxDeg));
    }
    // World sliders span the workspace's bounding box (a coarse sample is enough for a slider).
    const core::WorkspaceSample w = core::sampleWorkspace(m_session.kinematics(), {10.0, 24});
    const double reach = geometry.f + geometry.rf + geometry.re; // beyond any pose [mm]
    Eigen::Vector3d lo(-reach, -reach, -reach), hi(reach, reach, 0.0);
    if (w.ok) {
        lo = w.bounds.min() - Eigen::Vector3d::Constant(10.0);
        hi = w.bounds.max() + Eigen::Vector3d::Constant(10.0);
        hi.z() = std::min(hi.z(), 0.0);
    }
    for (int i = 0; i < 3; ++i) {
        const Axis& a = m_world[static_cast<std::size_t>(i)];
        const QSignalBlocker blockSlider(a.slider);
        const QSignalBlocker blockSpin(a.spin);
        a.slider->setRange(toSlider(lo[i]), toSlider(hi[i]));
        // Typed coordinates may leave the workspace (the fields then turn red).
        a.spin->setRange(-reach, i == 2 ? 0.0 : reach);
    }
    showLastTarget();
}

void ControlWindow::showLastTarget() {
    const core::FkResult fk = m_session.kinematics().forward(m_session.lastTarget());
    if (fk.ok()) {
        clearInvalid();
        showPose(m_session.lastTarget(), fk.position);
        m_ui->statusLine->setStyleSheet({});
        m_ui->statusLine->clear();
        readBackTarget();
    } else {
        markInvalid(Mode::Joint, fk.joint - 1,
                    QString::fromStdString(m_session.kinematics().describe(fk)));
    }
}

void ControlWindow::showSpeedSupport(bool sent) {
    const std::array<QLabel*, 6> labels = {m_ui->labelV1,   m_ui->labelV2,   m_ui->labelV3,
                                           m_ui->labelVel1, m_ui->labelVel2, m_ui->labelVel3};
    for (std::size_t i = 0; i < labels.size(); ++i) {
        const int k = static_cast<int>(i % 3) + 1;
        labels[i]->setText(sent ? tr("V%1 [°/s]").arg(k) : tr("V%1 [°/s], not sent").arg(k));
        labels[i]->setToolTip(
            sent ? tr("Speed limit of motor %1 for this move [°/s]; 0 = the robot's default. "
                      "Sent with the target")
                       .arg(k)
                 : tr("This robot has only the original register block, which has no speed "
                      "registers: it moves at its own speed and this value is not sent (Save "
                      "as P[n] still stores it)"));
    }
}

void ControlWindow::onFeedback(const link::RobotFeedback& f) {
    if (f.hasActuals) {
        m_ui->actualAngles->setText(triple("α1", "α2", "α3", f.anglesDeg, "°"));
        m_ui->actualPosition->setText(triple("x", "y", "z", f.positionMm, "mm"));
    } else {
        m_ui->actualAngles->setText(tr("not reported by this robot"));
        m_ui->actualPosition->setText(tr("not reported by this robot"));
    }
    const bool reached = f.hasActuals ? (f.status & core::regs::kStatusReached) != 0 : f.reached;
    m_ui->reachedLamp->setText(reached ? QStringLiteral("● reached") : QStringLiteral("○ moving"));
    m_ui->reachedLamp->setStyleSheet(toneStyle(reached ? Tone::Good : Tone::Pending));
}

void ControlWindow::onCollisionChanged(bool collided, const QString& reason) {
    if (collided) {
        m_collisionText = reason.isEmpty()
                              ? tr("Stopped by a collision (reading what it hit…)")
                              : tr("Stopped by a collision: %1. The next target that does not "
                                   "go deeper moves the robot again")
                                    .arg(reason);
        showStatus(m_ui->statusLine, m_collisionText, Tone::Error);
    } else if (!m_collisionText.isEmpty()) {
        if (m_ui->statusLine->text() == m_collisionText) {
            showStatus(m_ui->statusLine, {});
        }
        m_collisionText.clear();
    }
}

void ControlWindow::onMotionOwnerChanged() {
    const QString busy = m_session.jogRefusal();
    const bool locked = !busy.isEmpty();
    if (locked) {
        stopJog();
        m_ui->modeTabs->setEnabled(false);
        showBusyReason(m_ui->modeTabs, tr("%1: jogging is off until it ends").arg(busy));
        m_ui->statusLine->setStyleSheet(toneStyle(Tone::Pending));
        m_ui->statusLine->setText(tr("%1: jogging is off until it ends").arg(busy));
    } else if (m_motionLocked) {
        m_ui->modeTabs->setEnabled(true);
        showBusyReason(m_ui->modeTabs, {});
        showLastTarget(); // where the session says the robot is (it adopted its pose)
    }
    m_motionLocked = locked;
}

void ControlWindow::saveAsPoint() {
    // The point is the last target that went to the robot, never a red or a staged field: the
    // status line says so when the fields show something else.
    const QString notSaved = !m_invalidReason.isEmpty()
                                 ? tr("the red field was not sent (%1)").arg(m_invalidReason)
                             : m_staged ? tr("the staged x, y, z were not sent (Move sends them)")
                                        : QString();
    PointTableModel& points = m_session.points();
    const int row = points.appendPose(m_session.lastTarget(), speeds(mode()));
    const QString label =
        points.data(points.index(row, PointTableModel::Label), Qt::DisplayRole).toString();
    if (notSaved.isEmpty()) {
        m_ui->statusLine->setStyleSheet({});
        m_ui->statusLine->setText(
            tr("Saved the target as %1 (row %2 of Position)").arg(label).arg(row + 1));
    } else {
        m_ui->statusLine->setStyleSheet(toneStyle(Tone::Pending));
        m_ui->statusLine->setText(tr("Saved the last target sent as %1 (row %2 of Position): %3")
                                      .arg(label)
                                      .arg(row + 1)
                                      .arg(notSaved));
    }
}

// ---- keyboard jogging ----

bool ControlWindow::handleJogKey(QKeyEvent* event, bool pressed) {
    static const struct {
        int key;
        int axis;
        double direction;
    } kKeys[] = {{Qt::Key_Q, 0, +1}, {Qt::Key_A, 0, -1}, {Qt::Key_W, 1, +1},
                 {Qt::Key_S, 1, -1}, {Qt::Key_E, 2, +1}, {Qt::Key_D, 2, -1}};
    if (event->modifiers() & (Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier)) {
        return false;
    }
    for (const auto& k : kKeys) {
        if (event->key() != k.key) {
            continue;
        }
        // A held key steps on this window's timer only: whatever the window system's
        // auto-repeat sends is not a new press or release.
        if (event->isAutoRepeat()) {
            return true;
        }
        if (pressed) {
            if (jogging() && m_jogKey == k.key) {
                return true; // a repeat sent as a plain press (XKB's detectable auto-repeat)
            }
            const bool repeat = m_releasedKey == k.key && event->timestamp() != 0 &&
                                event->timestamp() == m_releaseTimestamp;
            if (repeat) {
                m_jogKey = k.key;
                m_jogAxis = k.axis;
                m_jogDirection = k.direction;
                m_releasedKey = 0;
                // X sends its auto-repeat as a release and a press with the same timestamp;
                // when the press reaches Qt after it has handled the release, neither is marked
                // as a repeat. The hold goes on where its timer was, without an extra step.
                m_jogTimer->setInterval(std::max(0, m_jogRemainingMs));
                m_jogTimer->start();
                return true;
            }
            startJog(k.axis, k.direction);
            m_jogKey = k.key; // after startJog(), which ends any other jog
        } else if (m_jogKey == k.key) {
            // Stops at once; a press with this release's timestamp resumes (above).
            const int remaining = m_jogTimer->remainingTime();
            stopJog();
            m_releasedKey = k.key;
            m_releaseTimestamp = event->timestamp();
            m_jogRemainingMs = remaining;
        }
        return true;
    }
    return false;
}

void ControlWindow::startJog(int axis, double direction) {
    stopJog();
    if (mode() == Mode::World && m_staged) {
        // A jog goes from the last target, not from a pose nobody sent.
        const core::FkResult fk = m_session.kinematics().forward(m_session.lastTarget());
        if (fk.ok()) {
            clearInvalid();
            showPose(m_session.lastTarget(), fk.position);
        }
    }
    m_jogAxis = axis;
    m_jogDirection = direction;
    m_jogTimer->setInterval(kJogPeriodMs);
    m_jogTimer->start(); // before the first step, which may stop the jog at once
    jogStep();
}

void ControlWindow::onJogButtonPressed(Mode buttonMode, int axis, double direction,
                                       QAbstractButton* button) {
    if (buttonMode != mode()) {
        return; // a button of the hidden tab
    }
    startJog(axis, direction);
    if (jogging()) {
        m_jogButton = button;
    }
}

void ControlWindow::onJogTimer() {
    if (m_jogTimer->interval() != kJogPeriodMs) {
        m_jogTimer->setInterval(kJogPeriodMs); // the first tick after a resumed hold
    }
    jogStep();
}

void ControlWindow::jogStep() {
    if (m_jogAxis < 0) {
        return;
    }
    m_jogAxisBefore = m_jogAxis;
    QDoubleSpinBox* spin = spinBox(mode(), m_jogAxis);
    const double before = spin->value();
    const double step = m_ui->jogStep->value() * m_ui->jogOverride->value() / 100.0;
    spin->setValue(before + m_jogDirection * step); // Joint: sends; World: stages
    if (mode() == Mode::World && spin->styleSheet() != kInvalidStyle && spin->value() != before) {
        sendFromWorld();
    }
    if (spin->styleSheet() == kInvalidStyle) {
        // The step would leave the workspace: stop at the last good pose; the status says why.
        stopJog();
        const QSignalBlocker blockSpin(spin);
        const QSignalBlocker blockSlider(slider(mode(), m_jogAxisBefore));
        spin->setValue(before);
        slider(mode(), m_jogAxisBefore)->setValue(toSlider(before));
        clearInvalid();
        m_staged = false; // the fields are back at the last target
    }
}

void ControlWindow::stopJog() {
    m_jogTimer->stop();
    m_jogKey = 0;
    m_jogButton = nullptr;
    m_jogAxis = -1;
    m_releasedKey = 0; // a jog stopped for any reason but its key's release never resumes
}

bool ControlWindow::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() == QEvent::KeyPress) {
        const int key = static_cast<QKeyEvent*>(event)->key();
        if (key == Qt::Key_Return || key == Qt::Key_Enter) {
            for (const Axis& a : m_world) {
                if (watched == a.spin) {
                    a.spin->interpretText(); // stages what was typed
                    sendFromWorld();         // Enter in a World field is Move
                    return true;
                }
            }
        }
    }
    if (event->type() == QEvent::KeyPress || event->type() == QEvent::KeyRelease) {
        if (handleJogKey(static_cast<QKeyEvent*>(event), event->type() == QEvent::KeyPress)) {
            return true;
        }
    }
    return QWidget::eventFilter(watched, event);
}

void ControlWindow::keyPressEvent(QKeyEvent* event) {
    if (!handleJogKey(event, true)) {
        QWidget::keyPressEvent(event);
    }
}

void ControlWindow::keyReleaseEvent(QKeyEvent* event) {
    if (!handleJogKey(event, false)) {
        QWidget::keyReleaseEvent(event);
    }
}

void ControlWindow::hideEvent(QHideEvent* event) {
    stopJog();
    QWidget::hideEvent(event);
}

} // namespace deltalab::app
