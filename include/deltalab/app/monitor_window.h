#pragma once

/// MonitorWindow: the pendant's live plots — per joint, the target angle against the
/// actual angle the robot reports, and the actual joint speeds, over a chosen time window
/// (5 / 10 / 30 / 60 s), with pause / resume, clear, and export to CSV and PNG. What a trainee
/// tuning a PID looks at: the step response of each joint.
///
/// Recording: every link::RobotLink::feedbackReceived becomes one MonitorSample (time of the
/// poll, the target in force then — RobotSession::lastTarget() / targetSent — and the actual
/// angles and speeds), kept in a bounded buffer of the last kHistoryS seconds (and at most
/// kMaxSamples samples). Recording never stops: **Pause freezes only the display** (the plots
/// keep the picture they had) while samples keep being recorded; Resume jumps back to live.
/// Export writes everything recorded, paused or not. Clear empties the buffer and restarts the
/// time axis at 0.
///
/// Painting stays cheap: samples only go into the buffer; a timer (kRefreshIntervalMs) copies
/// the visible window into the series with QXYSeries::replace when something changed, and
/// only while the window is visible.
///
/// CSV (one header line, then one line per sample, '.' decimal point):
///   time_s,target1_deg,target2_deg,target3_deg,actual1_deg,actual2_deg,actual3_deg,
///   speed1_deg_per_s,speed2_deg_per_s,speed3_deg_per_s
/// time [s] since the first sample after construction or Clear; actual and speed fields are
/// empty for a robot that does not report actuals (original register block). Both exports go
/// through a temporary file renamed into place (QSaveFile), so a failed export never leaves a
/// half-written file. File choosers are injectable (a modal dialog blocks a test, docs/design.md
/// §9).
///
/// Threading: GUI thread only; reacts to the link's queued signals and a timer, never waits.

#include <array>
#include <cstddef>
#include <deque>
#include <functional>
#include <memory>

#include <Eigen/Core>
#include <QString>
#include <QWidget>

#include <deltalab/app/file_dialogs.h>
#include <deltalab/core/kinematics_types.h>

class QChartView;
class QLineSeries;
class QTimer;
class QValueAxis;

namespace Ui {
class MonitorWindow;
}

namespace deltalab::link {
struct RobotFeedback;
}

namespace deltalab::app {

class RobotSession;

/// One recorded poll.
struct MonitorSample {
    double timeS = 0;                                        ///< [s] since recording began
    core::JointAngles targetDeg = core::JointAngles::Zero(); ///< target in force [deg]
    core::JointAngles actualDeg = core::JointAngles::Zero(); ///< actual θ [deg]
    Eigen::Vector3d speedDegPerS = Eigen::Vector3d::Zero();  ///< actual ω [deg/s]
    bool hasActuals = false; ///< actualDeg and speedDegPerS came from the robot
};

class MonitorWindow : public QWidget {
    Q_OBJECT
public:
    /// Chooses a file to write: its path, or empty when cancelled. Same signature as
    /// QFileDialog::getSaveFileName.
    using FileChooser = app::FileChooser; ///< file_dialogs.h

    /// Recorded history [s].
    static constexpr double kHistoryS = 60.0;
    /// Upper bound on the buffer: 60 s at 100 Hz (the fastest poll the pendant offers).
    static constexpr std::size_t kMaxSamples = 6000;
    /// Period of the display refresh [ms] (25 Hz).
    static constexpr int kRefreshIntervalMs = 40;

    /// The session must outlive the window.
    explicit MonitorWindow(RobotSession& session, QWidget* parent = nullptr);
    ~MonitorWindow() override;

    /// Default: QFileDialog::getSaveFileName. Used by Export CSV and Export PNG.
    void setSaveFileChooser(FileChooser chooser);

    /// The recorded samples, oldest first.
    const std::deque<MonitorSample>& samples() const { return m_samples; }
    bool isPaused() const { return m_paused; }
    /// Shown time window [s].
    double timeWindowS() const;
    void setTimeWindowS(double seconds);

    /// The plotted series of joint 0..2: target angle, actual angle, actual speed.
    QLineSeries* targetSeries(int joint) const;
    QLineSeries* actualSeries(int joint) const;
    QLineSeries* speedSeries(int joint) const;
    /// The two chart views (angles, speeds).
    QChartView* angleChartView() const { return m_angleView; }
    QChartView* speedChartView() const { return m_speedView; }

    /// Writes every recorded sample as CSV (format above), atomically. False on failure (the
    /// status line says why).
    bool saveCsv(const QString& path);
    /// Writes a PNG of both charts as they are shown, atomically.
    bool savePng(const QString& path);
    QString statusText() const;

public slots:
    void setPaused(bool paused);
    void clear();
    /// Ask for a file (the chooser), then saveCsv / savePng.
    void exportCsv();
    void exportPng();

private:
    void buildCharts();
    void onFeedback(const link::RobotFeedback& feedback);
    /// Copies the visible window into the series (the timer, when something changed).
    void refresh();
    void updateReadout();
    void setStatus(const QString& text, bool error = false);
    QString askSavePath(const QString& caption, const QString& fileName, const QString& filter);

    RobotSession& m_session;
    std::unique_ptr<::Ui::MonitorWindow> m_ui;
    FileChooser m_saveChooser;

    std::deque<MonitorSample> m_samples;
    qint64 m_timeZeroMs = -1; ///< link timestamp of time 0 [ms]; -1 until the first sample
    core::JointAngles m_target = core::JointAngles::Zero(); ///< target in force [deg]
    bool m_paused = false;
    bool m_dirty = false;

    QTimer* m_refreshTimer = nullptr;
    QChartView* m_angleView = nullptr;
    QChartView* m_speedView = nullptr;
    std::array<QLineSeries*, 3> m_targetSeries{};
    std::array<QLineSeries*, 3> m_actualSeries{};
    std::array<QLineSeries*, 3> m_speedSeries{};
    QValueAxis* m_angleTimeAxis = nullptr;
    QValueAxis* m_angleValueAxis = nullptr;
    QValueAxis* m_speedTimeAxis = nullptr;
    QValueAxis* m_speedValueAxis = nullptr;
};

} // namespace deltalab::app
