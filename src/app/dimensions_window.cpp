#include <algorithm>
#include <cmath>

#include <QElapsedTimer>
#include <QLocale>
#include <QSettings>
#include <QSvgRenderer>

#include <deltalab/app/app_settings.h>
#include <deltalab/app/dimensions_window.h>
#include <deltalab/app/robot_session.h>
#include <deltalab/app/status_line.h>
#include <deltalab/core/register_map.h>
#include <deltalab/core/register_table.h>

#include "background_task.h"
#include "register_link.h"
#include "ui_dimensions_window.h"

// The resources live in the static deltalab_app library: register them before first use
// (Q_INIT_RESOURCE must be called from the global namespace).
static void initDeltalabResources() {
    Q_INIT_RESOURCE(deltalab);
}

namespace deltalab::app {

namespace {

namespace regs = core::regs;

/// Cells across the robot's reach when sampling the workspace: ~1 % volume accuracy, a few
/// tens of milliseconds for any size of robot (the cell grows with the robot).
constexpr double kWorkspaceCellsAcrossReach = 60.0;
constexpr double kMinWorkspaceCellMm = 2.0;
constexpr int kWorkspaceJointSteps = 30;
/// Delay between the last keystroke and the workspace sample [ms].
constexpr int kWorkspaceDelayMs = 120;

/// Reported float vs. the pendant's double: equal to well within a float's precision [mm|deg].
bool sameValue(double robot, double pendant) {
    return std::abs(robot - pendant) <= std::max(1e-3, 1e-6 * std::abs(pendant));
}

QString mm(double value) {
    return QString::number(value, 'f', 3);
}

const QString kRed = toneColor(Tone::Error);
const QString kGreen = toneColor(Tone::Good);
const QString kAmber = toneColor(Tone::Pending);
const QString kGrey = toneColor(Tone::Unknown);

// Keys inside settings::kGeometryGroup.
const QString kKeyF = QStringLiteral("f");
const QString kKeyE = QStringLiteral("e");
const QString kKeyRf = QStringLiteral("rf");
const QString kKeyRe = QStringLiteral("re");
QString minKey(int joint) {
    return QStringLiteral("joint%1/minDeg").arg(joint + 1);
}
QString maxKey(int joint) {
    return QStringLiteral("joint%1/maxDeg").arg(joint + 1);
}

std::size_t idx(int joint) {
    return static_cast<std::size_t>(joint);
}

bool sameLimitsOnAllJoints(const core::DeltaGeometry& g) {
    return std::all_of(g.limits.begin(), g.limits.end(), [&](const core::JointLimits& l) {
        return l.minDeg == g.limits[0].minDeg && l.maxDeg == g.limits[0].maxDeg;
    });
}

QString describeLimits(const core::DeltaGeometry& g) {
    auto range = [](const core::JointLimits& l) {
        return QStringLiteral("%1…%2°").arg(QString::number(l.minDeg, 'f', 1),
                                            QString::number(l.maxDeg, 'f', 1));
    };
    if (sameLimitsOnAllJoints(g)) {
        return range(g.limits[0]);
    }
    return QStringLiteral("%1 / %2 / %3")
        .arg(range(g.limits[0]), range(g.limits[1]), range(g.limits[2]));
}

void setColoredText(QLabel* label, const QString& text, const QString& color) {
    label->setText(text);
    label->setStyleSheet(QStringLiteral("color: %1;").arg(color));
}

} // namespace

DimensionsWindow::DimensionsWindow(RobotSession& session, QWidget* parent)
    : QWidget(parent)
    , m_session(session)
    , m_ui(std::make_unique<Ui::DimensionsWindow>()) {
    initDeltalabResources();
    m_ui->setupUi(this);
    setObjectName(QStringLiteral("DimensionsWindow"));
    m_minSpins = {m_ui->min1Spin, m_ui->min2Spin, m_ui->min3Spin};
    m_maxSpins = {m_ui->max1Spin, m_ui->max2Spin, m_ui->max3Spin};

    m_ui->diagram->load(QStringLiteral(":/dimensions.svg"));
    m_ui->diagram->renderer()->setAspectRatioMode(Qt::KeepAspectRatio);

    QDoubleSpinBox* const allSpins[] = {m_ui->fSpin,    m_ui->eSpin,      m_ui->rfSpin,
                                        m_ui->reSpin,   m_ui->minAllSpin, m_ui->maxAllSpin,
                                        m_ui->min1Spin, m_ui->max1Spin,   m_ui->min2Spin,
                                        m_ui->max2Spin, m_ui->min3Spin,   m_ui->max3Spin};
    for (QDoubleSpinBox* spin : allSpins) {
        connect(spin, &QDoubleSpinBox::valueChanged, this, &DimensionsWindow::onFieldsEdited);
    }
    connect(m_ui->perJointCheck, &QCheckBox::toggled, this, &DimensionsWindow::onPerJointToggled);
    connect(m_ui->applyButton, &QPushButton::clicked, this, &DimensionsWindow::apply);
    connect(m_ui->sendToRobotButton, &QPushButton::clicked, this, &DimensionsWindow::sendToRobot);
    connect(m_ui->resetButton, &QPushButton::clicked, this,
            [this] { setEnteredGeometry(core::DeltaGeometry::labRobot()); });

    m_workspaceDelay.setSingleShot(true);
    m_workspaceDelay.setInterval(kWorkspaceDelayMs);
    connect(&m_workspaceDelay, &QTimer::timeout, this, &DimensionsWindow::startWorkspace);
    connect(&m_workspaceWatcher, &QFutureWatcher<WorkspaceResult>::finished, this,
            &DimensionsWindow::onWorkspaceFinished);

    link::RobotLink& robotLink = m_session.link();
    connectRegisterReplies(robotLink, this, &DimensionsWindow::onLinkStateChanged,
                           &DimensionsWindow::onHoldingRegistersRead,
                           &DimensionsWindow::onHoldingRegistersWritten);
    connect(&m_session, &RobotSession::geometryChanged, this,
            &DimensionsWindow::onSessionGeometryChanged);

    // The saved geometry is the one the pendant computes with from the start.
    const core::DeltaGeometry saved = savedGeometry();
    if (saved != m_session.geometry()) {
        m_session.setGeometry(saved); // onSessionGeometryChanged fills the form
    }
    setEnteredGeometry(m_session.geometry());
    onLinkStateChanged(robotLink.state());
}

DimensionsWindow::~DimensionsWindow() = default;

core::DeltaGeometry DimensionsWindow::enteredGeometry() const {
    core::DeltaGeometry g;
    g.f = m_ui->fSpin->value();
    g.e = m_ui->eSpin->value();
    g.rf = m_ui->rfSpin->value();
    g.re = m_ui->reSpin->value();
    if (m_ui->perJointCheck->isChecked()) {
        for (int k = 0; k < 3; ++k) {
            g.limits[idx(k)] = {m_minSpins[idx(k)]->value(), m_maxSpins[idx(k)]->value()};
        }
    } else {
        g.setAllLimits({m_ui->minAllSpin->value(), m_ui->maxAllSpin->value()});
    }
    return g;
}

void DimensionsWindow::setEnteredGeometry(const core::DeltaGeometry& g) {
    m_loading = true;
    m_ui->fSpin->setValue(g.f);
    m_ui->eSpin->setValue(g.e);
    m_ui->rfSpin->setValue(g.rf);
    m_ui->reSpin->setValue(g.re);
    m_ui->minAllSpin->setValue(g.limits[0].minDeg);
    m_ui->maxAllSpin->setValue(g.limits[0].maxDeg);
    for (int k = 0; k < 3; ++k) {
        m_minSpins[idx(k)]->setValue(g.limits[idx(k)].minDeg);
        m_maxSpins[idx(k)]->setValue(g.limits[idx(k)].maxDeg);
    }
    m_ui->perJointCheck->setChecked(!sameLimitsOnAllJoints(g));
    m_loading = false;
    onPerJointToggled(m_ui->perJointCheck->isChecked());
}

void DimensionsWindow::onPerJointToggled(bool perJoint) {
    m_ui->minAllSpin->setEnabled(!perJoint);
    m_ui->maxAllSpin->setEnabled(!perJoint);
    m_ui->allJointsLabel->setEnabled(!perJoint);
    for (int k = 0; k < 3; ++k) {
        m_minSpins[idx(k)]->setVisible(perJoint);
        m_maxSpins[idx(k)]->setVisible(perJoint);
    }
    m_ui->joint1Label->setVisible(perJoint);
    m_ui->joint2Label->setVisible(perJoint);
    m_ui->joint3Label->setVisible(perJoint);
    onFieldsEdited();
}

void DimensionsWindow::onFieldsEdited() {
    if (m_loading) {
        return;
    }
    if (!m_ui->perJointCheck->isChecked()) {
        // One pair for all joints: the per-joint fields follow, ready for "different limits".
        m_loading = true;
        for (int k = 0; k < 3; ++k) {
            m_minSpins[idx(k)]->setValue(m_ui->minAllSpin->value());
            m_maxSpins[idx(k)]->setValue(m_ui->maxAllSpin->value());
        }
        m_loading = false;
    }
    const core::DeltaGeometry g = enteredGeometry();
    const core::GeometryCheck check = core::validateGeometry(g);
    const bool applied = g == m_session.geometry();
    m_ui->applyButton->setEnabled(check.ok() && !applied);
    if (!check.ok()) {
        setColoredText(m_ui->validationLabel, QString::fromStdString(check.message), kRed);
    } else if (!applied) {
        setColoredText(m_ui->validationLabel,
                       tr("Not applied yet: press Apply to compute with these dimensions."),
                       kAmber);
    } else {
        setColoredText(m_ui->validationLabel,
                       tr("These are the dimensions the pendant computes with."), kGrey);
    }
    if (check.ok()) {
        m_workspaceDelay.start();
    } else {
        m_workspaceDelay.stop();
        showWorkspace(nullptr);
    }
}

bool DimensionsWindow::apply() {
    const core::DeltaGeometry g = enteredGeometry();
    if (!core::validateGeometry(g).ok()) {
        return false;
    }
    saveGeometry(g);
    if (g != m_session.geometry()) {
        m_session.setGeometry(g);
        emit geometryApplied(g);
    }
    onFieldsEdited();
    m_robotWriteError.clear();
    requestRobotGeometry();
    return true;
}

void DimensionsWindow::onSessionGeometryChanged(const core::DeltaGeometry& geometry) {
    // Applied here or elsewhere: the form shows what the pendant now computes with.
    if (enteredGeometry() != geometry) {
        setEnteredGeometry(geometry);
    } else {
        onFieldsEdited();
    }
    showRobotReport();
}

// ---- the workspace, sampled off the GUI thread ----

void DimensionsWindow::startWorkspace() {
    if (m_workspaceWatcher.isRunning()) {
        m_workspaceAgain = true; // sample the latest form when this one is done
        return;
    }
    const core::DeltaGeometry g = enteredGeometry();
    const core::DeltaKinematics kinematics(g);
    if (!kinematics.valid()) {
        showWorkspace(nullptr);
        return;
    }
    const double reachMm = std::abs(g.f - g.e) / (2.0 * std::sqrt(3.0)) + g.rf + g.re;
    const core::WorkspaceOptions options{
        std::max(kMinWorkspaceCellMm, reachMm / kWorkspaceCellsAcrossReach), kWorkspaceJointSteps};
    startInBackground(m_workspaceWatcher, [kinematics, options, g] {
        QElapsedTimer clock;
        clock.start();
        WorkspaceResult result{g, core::sampleWorkspace(kinematics, options), 0.0};
        result.elapsedMs = static_cast<double>(clock.nsecsElapsed()) * 1e-6;
        return result;
    });
}

void DimensionsWindow::onWorkspaceFinished() {
    const QFuture<WorkspaceResult> future = m_workspaceWatcher.future();
    if (future.resultCount() > 0) {
        const WorkspaceResult result = future.result();
        // A sample of dimensions no longer in the form is not shown.
        if (result.geometry == enteredGeometry()) {
            showWorkspace(&result);
        }
    }
    if (m_workspaceAgain) {
        m_workspaceAgain = false;
        startWorkspace();
    }
}

void DimensionsWindow::showWorkspace(const WorkspaceResult* result) {
    if (!result || !result->sample.ok) {
        m_ui->zRangeLabel->setText(QStringLiteral("—"));
        m_ui->volumeLabel->setText(result ? tr("nothing reachable") : QStringLiteral("—"));
        m_ui->zRangeLabel->setToolTip({});
        return;
    }
    const core::WorkspaceSample& s = result->sample;
    m_ui->zRangeLabel->setText(tr("%1 … %2 mm (height %3 mm)")
                                   .arg(QString::number(s.zMinMm, 'f', 1),
                                        QString::number(s.zMaxMm, 'f', 1),
                                        QString::number(s.zMaxMm - s.zMinMm, 'f', 1)));
    const double litres = s.volumeMm3 * 1e-6;
    const int decimals = litres >= 100.0 ? 0 : (litres >= 10.0 ? 1 : 2);
    m_ui->volumeLabel->setText(
        tr("%1 L (cells of %2 mm)")
            .arg(QString::number(litres, 'f', decimals), QString::number(s.cellMm, 'f', 1)));
    m_ui->zRangeLabel->setToolTip(tr("Sampled in %1 ms: %2 of %3 cells reachable.")
                                      .arg(QString::number(result->elapsedMs, 'f', 0))
                                      .arg(s.reachableCells)
                                      .arg(s.testedCells));
}

// ---- the robot's own geometry ----

void DimensionsWindow::onLinkStateChanged(link::LinkState state) {
    m_robotGeometry.reset();
    m_robotReadId = 0;
    m_robotWriteId = 0;
    m_robotWriteError.clear();
    const link::RobotLink& robotLink = m_session.link();
    if (state != link::LinkState::Connected) {
        m_robotStatus = tr("No robot connected: its own dimensions are not known.");
    } else if (robotLink.mapSupport() != link::MapSupport::Extended) {
        m_robotStatus = tr("The robot has only the original register block: it does not report "
                           "its dimensions.");
    } else {
        m_robotStatus = tr("Reading the robot's dimensions…");
        requestRobotGeometry();
    }
    showRobotReport();
}

void DimensionsWindow::requestRobotGeometry() {
    const link::RobotLink& robotLink = m_session.link();
    if (robotLink.state() != link::LinkState::Connected ||
        robotLink.mapSupport() != link::MapSupport::Extended) {
        return;
    }
    const regs::Span span = regs::geometrySpan();
    m_robotReadId = m_session.link().readHoldingRegisters(span.first, span.count);
}

void DimensionsWindow::onHoldingRegistersRead(quint64 requestId, const QVector<quint16>& values,
                                              bool ok, const QString& error) {
    if (requestId != m_robotReadId) {
        return; // someone else's read, or one this window no longer waits for
    }
    m_robotReadId = 0;
    const regs::Span span = regs::geometrySpan();
    if (!ok || values.size() != span.count) {
        m_robotGeometry.reset();
        m_robotStatus = tr("Could not read the robot's dimensions: %1.").arg(error);
        showRobotReport();
        return;
    }
    const core::DeltaGeometry g =
        regs::decodeGeometry(values.constData(), static_cast<std::size_t>(values.size()),
                             m_session.link().settings().wordOrder);
    if (g.f == 0.0 && g.e == 0.0 && g.rf == 0.0 && g.re == 0.0) {
        // A server with the extension map but no parameter block of ours (registers unused).
        m_robotGeometry.reset();
        m_robotStatus = tr("The robot does not report its dimensions (registers %1–%2 are zero).")
                            .arg(span.first)
                            .arg(span.first + span.count - 1);
    } else {
        m_robotGeometry = g;
    }
    showRobotReport();
}

bool DimensionsWindow::sendToRobot() {
    const link::RobotLink& robotLink = m_session.link();
    if (!m_robotGeometry || differences(*m_robotGeometry).isEmpty() || m_robotWriteId != 0 ||
        robotLink.state() != link::LinkState::Connected) {
        return false;
    }
    core::RobotParameters robot;
    robot.geometry = m_session.geometry();
    const regs::Span span = regs::geometrySpan();
    QVector<quint16> values(span.count);
    for (const regs::RegisterInfo* row : regs::rowsOf(regs::Page::Geometry)) {
        const auto words =
            regs::encodeFloat(static_cast<float>(row->get(robot)), robotLink.settings().wordOrder);
        const auto i = static_cast<qsizetype>(row->address - span.first);
        values[i] = words[0];
        values[i + 1] = words[1];
    }
    m_robotWriteError.clear();
    m_robotWriteId = m_session.link().writeHoldingRegisters(span.first, values);
    showRobotReport();
    return true;
}

void DimensionsWindow::onHoldingRegistersWritten(quint64 requestId, bool ok, int exceptionCode,
                                                 const QString& error) {
    if (requestId != m_robotWriteId) {
        return;
    }
    m_robotWriteId = 0;
    if (!ok) {
        // The robot keeps what it had (a refused FC16 changes nothing): say why, keep the report.
        m_robotWriteError = exceptionCode != 0
                                ? tr("The robot refused the dimensions: exception %1 (%2).")
                                      .arg(exceptionCode)
                                      .arg(link::modbusExceptionName(exceptionCode))
                                : tr("Could not send the dimensions: %1.").arg(error);
    }
    // Either way, what counts is what the robot reports now.
    requestRobotGeometry();
    showRobotReport();
}

QStringList DimensionsWindow::differences(const core::DeltaGeometry& robot) const {
    const core::DeltaGeometry& p = m_session.geometry();
    QStringList differ;
    const struct {
        const char* name;
        double robot;
        double pendant;
    } lengths[] = {
        {"f", robot.f, p.f}, {"e", robot.e, p.e}, {"rf", robot.rf, p.rf}, {"re", robot.re, p.re}};
    for (const auto& l : lengths) {
        if (!sameValue(l.robot, l.pendant)) {
            differ << QString::fromLatin1(l.name);
        }
    }
    for (int k = 0; k < 3; ++k) {
        if (!sameValue(robot.limits[idx(k)].minDeg, p.limits[idx(k)].minDeg) ||
            !sameValue(robot.limits[idx(k)].maxDeg, p.limits[idx(k)].maxDeg)) {
            differ << tr("joint %1 limits").arg(k + 1);
        }
    }
    return differ;
}

void DimensionsWindow::showRobotReport() {
    const QStringList differ = m_robotGeometry ? differences(*m_robotGeometry) : QStringList{};
    m_ui->sendToRobotButton->setEnabled(!differ.isEmpty() && m_robotWriteId == 0);
    if (m_robotWriteId != 0) {
        setColoredText(m_ui->robotLabel, tr("Sending the dimensions to the robot…"), kGrey);
        return;
    }
    if (!m_robotGeometry) {
        setColoredText(m_ui->robotLabel, m_robotStatus, kGrey);
        return;
    }
    const core::DeltaGeometry& r = *m_robotGeometry;
    const QString reported = tr("Robot reports f %1, e %2, rf %3, re %4 mm, limits %5")
                                 .arg(mm(r.f), mm(r.e), mm(r.rf), mm(r.re), describeLimits(r));
    if (differ.isEmpty()) {
        setColoredText(m_ui->robotLabel, tr("%1 — matches the pendant's dimensions.").arg(reported),
                       kGreen);
    } else {
        QString text = tr("%1 — differs from the pendant's dimensions (%2).")
                           .arg(reported, differ.join(QStringLiteral(", ")));
        if (!m_robotWriteError.isEmpty()) {
            text += QLatin1Char(' ') + m_robotWriteError;
        }
        setColoredText(m_ui->robotLabel, text, kRed);
    }
}

// ---- persistence ----

core::DeltaGeometry DimensionsWindow::savedGeometry() {
    QSettings settings;
    settings.beginGroup(settings::kGeometryGroup);
    if (!settings.contains(kKeyF)) {
        return core::DeltaGeometry::labRobot();
    }
    bool allOk = true;
    auto number = [&](const QString& key) {
        bool ok = false;
        const double v = settings.value(key).toDouble(&ok);
        allOk = allOk && ok;
        return v;
    };
    core::DeltaGeometry g;
    g.f = number(kKeyF);
    g.e = number(kKeyE);
    g.rf = number(kKeyRf);
    g.re = number(kKeyRe);
    for (int k = 0; k < 3; ++k) {
        g.limits[idx(k)] = {number(minKey(k)), number(maxKey(k))};
    }
    // A damaged or hand-edited entry must not leave the pendant without kinematics.
    return allOk && core::validateGeometry(g).ok() ? g : core::DeltaGeometry::labRobot();
}

void DimensionsWindow::saveGeometry(const core::DeltaGeometry& g) {
    QSettings settings;
    settings.beginGroup(settings::kGeometryGroup);
    settings.setValue(kKeyF, g.f);
    settings.setValue(kKeyE, g.e);
    settings.setValue(kKeyRf, g.rf);
    settings.setValue(kKeyRe, g.re);
    for (int k = 0; k < 3; ++k) {
        settings.setValue(minKey(k), g.limits[idx(k)].minDeg);
        settings.setValue(maxKey(k), g.limits[idx(k)].maxDeg);
    }
}

} // namespace deltalab::app
