#include <algorithm>
#include <cmath>
#include <limits>

#include <QChart>
#include <QChartView>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QLineSeries>
#include <QPixmap>
#include <QSaveFile>
#include <QSignalBlocker>
#include <QStandardPaths>
#include <QTimer>
#include <QValueAxis>

#include <deltalab/app/monitor_window.h>
#include <deltalab/app/point_table_model.h>
#include <deltalab/app/robot_session.h>
#include <deltalab/app/status_line.h>
#include <deltalab/core/point_list.h>

#include "ui_monitor_window.h"

namespace deltalab::app {

namespace {

/// The offered time windows [s].
constexpr int kWindowsS[] = {5, 10, 30, 60};
constexpr int kDefaultWindowIndex = 1; // 10 s
/// More points than this per series in the shown window are thinned (a chart a few hundred
/// pixels wide cannot show them anyway).
constexpr std::ptrdiff_t kMaxPlotPoints = 1500;
/// Smallest shown span of the value axes [deg] / [deg/s].
constexpr double kMinAngleSpanDeg = 10.0;
constexpr double kMinSpeedSpanDegPerS = 20.0;

const QColor kJointColors[3] = {QColor(0x1f, 0x6f, 0xc4), QColor(0xe0, 0x6c, 0x00),
                                QColor(0x1f, 0x9a, 0x3c)};
const QString kCsvFilter = QStringLiteral("CSV files (*.csv);;All files (*)");
const QString kPngFilter = QStringLiteral("PNG images (*.png);;All files (*)");

/// A "nice" step (1, 2 or 5 × 10^k) giving about `ticks` intervals over `span`.
double niceStep(double span, int ticks) {
    const double raw = span / ticks;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    const double f = raw / magnitude;
    const double nice = f <= 1.0 ? 1.0 : f <= 2.0 ? 2.0 : f <= 5.0 ? 5.0 : 10.0;
    return nice * magnitude;
}

/// Sets a value axis to [lo, hi] widened to whole steps, with at least `minSpan`.
void setNiceRange(QValueAxis* axis, double lo, double hi, double minSpan) {
    if (!(lo <= hi)) { // nothing to show (or NaN)
        lo = -minSpan / 2;
        hi = minSpan / 2;
    }
    const double mid = (lo + hi) / 2;
    const double span = std::max(hi - lo, minSpan) * 1.1; // a little air above and below
    const double step = niceStep(span, 5);
    const double nlo = std::floor((mid - span / 2) / step) * step;
    const double nhi = std::ceil((mid + span / 2) / step) * step;
    if (axis->min() != nlo || axis->max() != nhi) {
        axis->setTickInterval(step);
        axis->setRange(nlo, nhi);
    }
}

QValueAxis* makeAxis(const QString& title, const QString& format) {
    auto* axis = new QValueAxis;
    axis->setTitleText(title);
    axis->setLabelFormat(format);
    axis->setTickType(QValueAxis::TicksDynamic);
    axis->setTickAnchor(0.0);
    axis->setMinorTickCount(1);
    // Qt Charts sizes the label column for the range it had at the last layout; when a move
    // widens the speed range ("0" → "-150") it elides the new labels to "…" instead.
    axis->setTruncateLabels(false);
    return axis;
}

QLineSeries* makeSeries(QChart* chart, const QString& name, const QColor& color, qreal width,
                        Qt::PenStyle style) {
    auto* series = new QLineSeries;
    series->setName(name);
    QPen pen(color, width, style);
    pen.setCapStyle(Qt::FlatCap);
    series->setPen(pen);
    chart->addSeries(series);
    return series;
}

QChart* makeChart(const QString& title) {
    auto* chart = new QChart;
    chart->setTitle(title);
    chart->legend()->setAlignment(Qt::AlignRight);
    chart->setMargins(QMargins(4, 4, 4, 4));
    chart->setBackgroundRoundness(0);
    return chart;
}

QString number(double v, int decimals) {
    const QString s = QString::number(v, 'f', decimals);
    // "-0.000" reads like a sign error to a trainee.
    return s.toDouble() == 0.0 ? QString::number(0.0, 'f', decimals) : s;
}

} // namespace

MonitorWindow::MonitorWindow(RobotSession& session, QWidget* parent)
    : QWidget(parent)
    , m_session(session)
    , m_ui(std::make_unique<::Ui::MonitorWindow>())
    , m_saveChooser(saveFileDialog()) {
    m_ui->setupUi(this);
    for (int s : kWindowsS) {
        m_ui->windowCombo->addItem(tr("%1 s").arg(s), s);
    }
    m_ui->windowCombo->setCurrentIndex(kDefaultWindowIndex);
    buildCharts();

    m_target = m_session.lastTarget();
    connect(&m_session, &RobotSession::targetSent, this,
            [this](const core::JointAngles& anglesDeg, quint16) { m_target = anglesDeg; });
    // A replay sends its targets through the link directly; take them from its events.
    connect(&m_session.replay(), &link::ReplayDriver::replayEvent, this,
            [this](const core::ReplayEvent& event) {
                if (event.type != core::ReplayEventType::PointSent) {
                    return;
                }
                if (const core::TaughtPoint* p = m_session.points().points().at(event.row)) {
                    m_target = p->anglesDeg;
                }
            });
    connect(&m_session.link(), &link::RobotLink::feedbackReceived, this,
            &MonitorWindow::onFeedback);

    connect(m_ui->windowCombo, &QComboBox::currentIndexChanged, this, [this] {
        m_dirty = true;
        refresh();
    });
    connect(m_ui->pauseButton, &QPushButton::toggled, this, &MonitorWindow::setPaused);
    connect(m_ui->clearButton, &QPushButton::clicked, this, &MonitorWindow::clear);
    connect(m_ui->exportCsvButton, &QPushButton::clicked, this, &MonitorWindow::exportCsv);
    connect(m_ui->exportPngButton, &QPushButton::clicked, this, &MonitorWindow::exportPng);

    m_refreshTimer = new QTimer(this);
    m_refreshTimer->setInterval(kRefreshIntervalMs);
    connect(m_refreshTimer, &QTimer::timeout, this, &MonitorWindow::refresh);
    m_refreshTimer->start();
    m_dirty = true;
    refresh();
}

MonitorWindow::~MonitorWindow() = default;

void MonitorWindow::buildCharts() {
    QChart* angles = makeChart(tr("Joint angles: target (dashed) and actual"));
    QChart* speeds = makeChart(tr("Joint speeds (actual)"));
    for (std::size_t j = 0; j < 3; ++j) {
        const QColor c = kJointColors[j];
        const int n = static_cast<int>(j) + 1;
        m_targetSeries[j] =
            makeSeries(angles, tr("θ%1 target").arg(n), c.lighter(130), 1.5, Qt::DashLine);
        m_actualSeries[j] = makeSeries(angles, tr("θ%1 actual").arg(n), c, 2.0, Qt::SolidLine);
        m_speedSeries[j] = makeSeries(speeds, tr("ω%1").arg(n), c, 2.0, Qt::SolidLine);
    }
    m_angleTimeAxis = makeAxis(tr("t [s]"), QStringLiteral("%.0f"));
    m_angleValueAxis = makeAxis(tr("θ [°]"), QStringLiteral("%.0f"));
    m_speedTimeAxis = makeAxis(tr("t [s]"), QStringLiteral("%.0f"));
    m_speedValueAxis = makeAxis(tr("ω [°/s]"), QStringLiteral("%.0f"));
    angles->addAxis(m_angleTimeAxis, Qt::AlignBottom);
    angles->addAxis(m_angleValueAxis, Qt::AlignLeft);
    speeds->addAxis(m_speedTimeAxis, Qt::AlignBottom);
    speeds->addAxis(m_speedValueAxis, Qt::AlignLeft);
    for (std::size_t j = 0; j < 3; ++j) {
        for (QLineSeries* s : {m_targetSeries[j], m_actualSeries[j]}) {
            s->attachAxis(m_angleTimeAxis);
            s->attachAxis(m_angleValueAxis);
        }
        m_speedSeries[j]->attachAxis(m_speedTimeAxis);
        m_speedSeries[j]->attachAxis(m_speedValueAxis);
    }

    m_angleView = new QChartView(angles, m_ui->chartArea);
    m_angleView->setObjectName(QStringLiteral("angleChartView"));
    m_speedView = new QChartView(speeds, m_ui->chartArea);
    m_speedView->setObjectName(QStringLiteral("speedChartView"));
    for (QChartView* v : {m_angleView, m_speedView}) {
        v->setRenderHint(QPainter::Antialiasing);
        v->setMinimumHeight(180);
    }
    m_ui->chartLayout->addWidget(m_angleView, 3);
    m_ui->chartLayout->addWidget(m_speedView, 2);
}

void MonitorWindow::setSaveFileChooser(FileChooser chooser) {
    m_saveChooser = std::move(chooser);
}

double MonitorWindow::timeWindowS() const {
    return m_ui->windowCombo->currentData().toDouble();
}

void MonitorWindow::setTimeWindowS(double seconds) {
    const int i = m_ui->windowCombo->findData(static_cast<int>(std::lround(seconds)));
    if (i >= 0) {
        m_ui->windowCombo->setCurrentIndex(i);
    }
}

QLineSeries* MonitorWindow::targetSeries(int joint) const {
    return m_targetSeries.at(static_cast<std::size_t>(joint));
}

QLineSeries* MonitorWindow::actualSeries(int joint) const {
    return m_actualSeries.at(static_cast<std::size_t>(joint));
}

QLineSeries* MonitorWindow::speedSeries(int joint) const {
    return m_speedSeries.at(static_cast<std::size_t>(joint));
}

QString MonitorWindow::statusText() const {
    return m_ui->statusLabel->text();
}

void MonitorWindow::onFeedback(const link::RobotFeedback& feedback) {
    if (m_timeZeroMs < 0) {
        m_timeZeroMs = feedback.timestampMs;
    }
    MonitorSample s;
    s.timeS = static_cast<double>(feedback.timestampMs - m_timeZeroMs) / 1000.0;
    if (!m_samples.empty() && s.timeS < m_samples.back().timeS) {
        // The link's clock restarted (a new link): a new recording.
        m_samples.clear();
        m_timeZeroMs = feedback.timestampMs;
        s.timeS = 0;
    }
    s.targetDeg = m_target;
    s.hasActuals = feedback.hasActuals;
    if (feedback.hasActuals) {
        s.actualDeg = feedback.anglesDeg;
        s.speedDegPerS = feedback.speedsDegPerS;
    }
    if (m_samples.empty() && m_timeZeroMs == feedback.timestampMs) {
        setStatus(tr("Recording."));
    }
    m_samples.push_back(s);
    while (m_samples.size() > kMaxSamples || m_samples.front().timeS < s.timeS - kHistoryS) {
        m_samples.pop_front();
    }
    m_dirty = true;
}

void MonitorWindow::refresh() {
    if (!m_dirty || m_paused || !isVisible()) {
        return;
    }
    m_dirty = false;
    const double window = timeWindowS();
    const double right = std::max(m_samples.empty() ? 0.0 : m_samples.back().timeS, window);
    const double left = right - window;

    // The shown samples, and one before so the lines reach the left edge.
    auto first = std::lower_bound(m_samples.begin(), m_samples.end(), left,
                                  [](const MonitorSample& s, double t) { return s.timeS < t; });
    if (first != m_samples.begin()) {
        --first;
    }
    const std::ptrdiff_t count = m_samples.end() - first;
    const std::ptrdiff_t stride = std::max<std::ptrdiff_t>(1, count / kMaxPlotPoints + 1);

    std::array<QList<QPointF>, 3> target;
    std::array<QList<QPointF>, 3> actual;
    std::array<QList<QPointF>, 3> speed;
    for (std::size_t j = 0; j < 3; ++j) {
        target[j].reserve(count / stride + 2);
        actual[j].reserve(count / stride + 2);
        speed[j].reserve(count / stride + 2);
    }
    constexpr double inf = std::numeric_limits<double>::infinity();
    double angleLo = inf, angleHi = -inf, speedLo = inf, speedHi = -inf;
    for (std::ptrdiff_t i = 0; i < count; i += stride) {
        // Always end on the newest sample.
        const MonitorSample& s = (i + stride >= count) ? m_samples.back() : first[i];
        for (std::size_t j = 0; j < 3; ++j) {
            const auto k = static_cast<Eigen::Index>(j);
            target[j].append({s.timeS, s.targetDeg[k]});
            angleLo = std::min(angleLo, s.targetDeg[k]);
            angleHi = std::max(angleHi, s.targetDeg[k]);
            if (s.hasActuals) {
                actual[j].append({s.timeS, s.actualDeg[k]});
                speed[j].append({s.timeS, s.speedDegPerS[k]});
                angleLo = std::min(angleLo, s.actualDeg[k]);
                angleHi = std::max(angleHi, s.actualDeg[k]);
                speedLo = std::min(speedLo, s.speedDegPerS[k]);
                speedHi = std::max(speedHi, s.speedDegPerS[k]);
            }
        }
    }
    for (std::size_t j = 0; j < 3; ++j) {
        m_targetSeries[j]->replace(target[j]);
        m_actualSeries[j]->replace(actual[j]);
        m_speedSeries[j]->replace(speed[j]);
    }

    const double timeStep = niceStep(window, 5);
    for (QValueAxis* axis : {m_angleTimeAxis, m_speedTimeAxis}) {
        axis->setTickInterval(timeStep);
        axis->setRange(left, right);
    }
    setNiceRange(m_angleValueAxis, angleLo, angleHi, kMinAngleSpanDeg);
    if (speedLo > speedHi) {
        speedLo = speedHi = 0;
    }
    // Speeds swing both ways: keep 0 in view so "standing still" is a flat line on the axis.
    setNiceRange(m_speedValueAxis, std::min(speedLo, 0.0), std::max(speedHi, 0.0),
                 kMinSpeedSpanDegPerS);
    updateReadout();
}

void MonitorWindow::updateReadout() {
    if (m_samples.empty()) {
        m_ui->readoutLabel->setText(QStringLiteral("—"));
        return;
    }
    const MonitorSample& s = m_samples.back();
    auto triple = [](const Eigen::Vector3d& v, int decimals) {
        return QStringLiteral("%1 / %2 / %3")
            .arg(number(v[0], decimals), number(v[1], decimals), number(v[2], decimals));
    };
    QString text = tr("target θ %1 °").arg(triple(s.targetDeg, 2));
    if (s.hasActuals) {
        text += tr("    actual θ %1 °    ω %2 °/s")
                    .arg(triple(s.actualDeg, 2), triple(s.speedDegPerS, 1));
    } else {
        text += tr("    (this robot reports no actual angles)");
    }
    text += tr("    (%n sample(s) recorded)", nullptr, static_cast<int>(m_samples.size()));
    m_ui->readoutLabel->setText(text);
}

void MonitorWindow::setPaused(bool paused) {
    m_paused = paused;
    {
        const QSignalBlocker block(m_ui->pauseButton);
        m_ui->pauseButton->setChecked(paused);
    }
    m_ui->pauseButton->setText(paused ? tr("Resume") : tr("Pause"));
    if (paused) {
        setStatus(tr("Display paused; recording goes on."));
    } else {
        setStatus(m_samples.empty() ? tr("Waiting for the robot…") : tr("Recording."));
        m_dirty = true;
        refresh();
    }
}

void MonitorWindow::clear() {
    m_samples.clear();
    m_timeZeroMs = -1;
    m_dirty = true;
    const bool paused = m_paused;
    m_paused = false; // a cleared plot is shown empty even while paused
    refresh();
    m_paused = paused;
}

QString MonitorWindow::askSavePath(const QString& caption, const QString& fileName,
                                   const QString& filter) {
    const QString dir = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    QString path = m_saveChooser(this, caption, QDir(dir).filePath(fileName), filter);
    if (!path.isEmpty() && QFileInfo(path).suffix().isEmpty()) {
        path += QLatin1Char('.') + QFileInfo(fileName).suffix();
    }
    return path;
}

void MonitorWindow::exportCsv() {
    const QString path =
        askSavePath(tr("Export samples"), QStringLiteral("monitor.csv"), kCsvFilter);
    if (path.isEmpty()) {
        setStatus(tr("Not exported."));
        return;
    }
    saveCsv(path);
}

void MonitorWindow::exportPng() {
    const QString path = askSavePath(tr("Export plot"), QStringLiteral("monitor.png"), kPngFilter);
    if (path.isEmpty()) {
        setStatus(tr("Not exported."));
        return;
    }
    savePng(path);
}

bool MonitorWindow::saveCsv(const QString& path) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Text)) {
        setStatus(tr("Cannot write %1: %2").arg(QDir::toNativeSeparators(path), file.errorString()),
                  true);
        return false;
    }
    QByteArray out;
    out.reserve(static_cast<qsizetype>(m_samples.size()) * 100 + 200);
    out += "time_s,target1_deg,target2_deg,target3_deg,actual1_deg,actual2_deg,actual3_deg,"
           "speed1_deg_per_s,speed2_deg_per_s,speed3_deg_per_s\n";
    for (const MonitorSample& s : m_samples) {
        out += QByteArray::number(s.timeS, 'f', 3);
        for (Eigen::Index j = 0; j < 3; ++j) {
            out += ',' + QByteArray::number(s.targetDeg[j], 'f', 4);
        }
        for (const Eigen::Vector3d* v : {&s.actualDeg, &s.speedDegPerS}) {
            for (Eigen::Index j = 0; j < 3; ++j) {
                out += ',';
                if (s.hasActuals) {
                    out += QByteArray::number((*v)[j], 'f', 4);
                }
            }
        }
        out += '\n';
    }
    if (file.write(out) != out.size() || !file.commit()) {
        setStatus(tr("Cannot write %1: %2").arg(QDir::toNativeSeparators(path), file.errorString()),
                  true);
        return false;
    }
    setStatus(tr("Exported %n sample(s) to %1", nullptr, static_cast<int>(m_samples.size()))
                  .arg(QDir::toNativeSeparators(path)));
    return true;
}

bool MonitorWindow::savePng(const QString& path) {
    const QPixmap picture = m_ui->chartArea->grab();
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || !picture.save(&file, "PNG") || !file.commit()) {
        setStatus(tr("Cannot write %1: %2").arg(QDir::toNativeSeparators(path), file.errorString()),
                  true);
        return false;
    }
    setStatus(tr("Exported the plot to %1").arg(QDir::toNativeSeparators(path)));
    return true;
}

void MonitorWindow::setStatus(const QString& text, bool error) {
    showStatus(m_ui->statusLabel, text, error);
}

} // namespace deltalab::app
