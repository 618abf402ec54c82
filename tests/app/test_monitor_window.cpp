/// MonitorWindow on the embedded virtual robot (5× real time), driven through its buttons on
/// the offscreen platform: the plots receive samples, the actual angle follows a commanded
/// step like a motor with a PID loop (not a jump), Pause freezes the display while recording
/// goes on, and the CSV and PNG exports write what was recorded / shown. File choosers are
/// injected (docs/design.md §9).

#include <cmath>
#include <deque>
#include <memory>

#include <QChartView>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QLineSeries>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>
#include <QValueAxis>
#include <gtest/gtest.h>

#include <deltalab/app/monitor_window.h>
#include <deltalab/app/robot_session.h>

#include "app_test_support.h"
#include "qt_gtest.h"

namespace deltalab::app {
namespace {

// Slow enough that a 20 ms poll sees the motors on their way even under ASan on a loaded machine.
constexpr double kTimeFactor = 5.0;
constexpr int kTimeoutMs = 10000;

class MonitorWindowTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(dir.isValid());
        ASSERT_TRUE(test::connectFastEmbedded(session, kTimeFactor));
        window = std::make_unique<MonitorWindow>(session);
        window->setSaveFileChooser(
            [this](QWidget*, const QString&, const QString&, const QString&) {
                ++chooserCalls;
                return saveAnswer;
            });
        window->resize(900, 640);
        window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
    }

    void click(const char* name) {
        auto* b = window->findChild<QPushButton*>(QString::fromLatin1(name));
        ASSERT_NE(b, nullptr) << name;
        ASSERT_TRUE(b->isEnabled()) << name;
        QTest::mouseClick(b, Qt::LeftButton);
    }

    /// Steps the joints to `deg` and waits until the recorded actual angles are within 0.2°.
    void stepTo(const core::JointAngles& deg) {
        session.sendJointTarget(deg, {0, 0, 0});
        ASSERT_EVENTUALLY(settledAt(deg, 0.2), kTimeoutMs);
    }

    bool settledAt(const core::JointAngles& deg, double tolerance) const {
        const auto& s = window->samples();
        return !s.empty() && s.back().hasActuals &&
               (s.back().actualDeg - deg).cwiseAbs().maxCoeff() < tolerance &&
               s.back().targetDeg == deg;
    }

    QTemporaryDir dir;
    RobotSession session;
    std::unique_ptr<MonitorWindow> window;
    QString saveAnswer;
    int chooserCalls = 0;
};

TEST_F(MonitorWindowTest, PlotReceivesSamplesFromTheRobot) {
    ASSERT_EVENTUALLY(window->samples().size() >= 10, kTimeoutMs);
    ASSERT_EVENTUALLY(window->actualSeries(0)->count() >= 10, kTimeoutMs);
    const int before = window->actualSeries(0)->count();
    ASSERT_EVENTUALLY(window->actualSeries(0)->count() > before + 5, kTimeoutMs);
    for (int j = 0; j < 3; ++j) {
        EXPECT_GT(window->targetSeries(j)->count(), 0);
        EXPECT_GT(window->speedSeries(j)->count(), 0);
    }
    EXPECT_TRUE(window->samples().back().hasActuals);
}

TEST_F(MonitorWindowTest, ActualFollowsACommandedStepWithinAFewSimulatedSeconds) {
    ASSERT_EVENTUALLY(!window->samples().empty(), kTimeoutMs);
    const double sentAtS = window->samples().back().timeS;
    session.sendJointTarget({30, 30, 30}, {0, 0, 0});
    ASSERT_EVENTUALLY(settledAt({30, 30, 30}, 0.5), kTimeoutMs);
    const double simulatedS = (window->samples().back().timeS - sentAtS) * kTimeFactor;
    EXPECT_LT(simulatedS, 5.0) << "reached after " << simulatedS << " simulated s";

    // A motor, not a teleport: samples on the way, and a speed while moving.
    bool sawMidway = false;
    double peakSpeed = 0;
    for (const MonitorSample& s : window->samples()) {
        if (s.timeS > sentAtS && s.hasActuals) {
            sawMidway = sawMidway || (s.actualDeg[0] > 3.0 && s.actualDeg[0] < 27.0);
            peakSpeed = std::max(peakSpeed, s.speedDegPerS[0]);
        }
    }
    EXPECT_TRUE(sawMidway);
    EXPECT_GT(peakSpeed, 5.0);

    // What the chart shows: the target trace at 30, the actual trace ending near 30.
    ASSERT_EVENTUALLY(window->targetSeries(0)->count() > 0 &&
                          window->targetSeries(0)->points().last().y() == 30.0,
                      kTimeoutMs);
    ASSERT_EVENTUALLY(std::abs(window->actualSeries(2)->points().last().y() - 30.0) < 0.5,
                      kTimeoutMs);
}

TEST_F(MonitorWindowTest, PauseFreezesTheDisplayWhileRecordingGoesOn) {
    ASSERT_EVENTUALLY(window->actualSeries(0)->count() >= 5, kTimeoutMs);
    click("pauseButton");
    ASSERT_TRUE(window->isPaused());
    const QList<QPointF> frozen = window->actualSeries(0)->points();
    const std::size_t recorded = window->samples().size();

    session.sendJointTarget({20, 10, 5}, {0, 0, 0});
    ASSERT_EVENTUALLY(window->samples().size() >= recorded + 20, kTimeoutMs);
    EXPECT_EQ(window->actualSeries(0)->points(), frozen);

    click("pauseButton"); // Resume
    EXPECT_FALSE(window->isPaused());
    ASSERT_EVENTUALLY(window->actualSeries(0)->points().last().x() > frozen.last().x(), kTimeoutMs);
}

TEST_F(MonitorWindowTest, ClearEmptiesTheRecordingAndRestartsTheTimeAxis) {
    ASSERT_EVENTUALLY(window->samples().size() >= 5, kTimeoutMs);
    click("clearButton");
    EXPECT_TRUE(window->samples().empty());
    EXPECT_EQ(window->actualSeries(0)->count(), 0);
    ASSERT_EVENTUALLY(!window->samples().empty(), kTimeoutMs);
    EXPECT_EQ(window->samples().front().timeS, 0.0);
}

TEST_F(MonitorWindowTest, TimeWindowSetsTheShownSpan) {
    ASSERT_EVENTUALLY(window->actualSeries(0)->count() >= 5, kTimeoutMs);
    auto* combo = window->findChild<QComboBox*>(QStringLiteral("windowCombo"));
    ASSERT_NE(combo, nullptr);
    combo->setCurrentIndex(combo->findData(5));
    EXPECT_EQ(window->timeWindowS(), 5.0);
    auto* axis = window->angleChartView()->chart()->axes(Qt::Horizontal).value(0);
    ASSERT_NE(axis, nullptr);
    auto* valueAxis = qobject_cast<QValueAxis*>(axis);
    ASSERT_NE(valueAxis, nullptr);
    EXPECT_DOUBLE_EQ(valueAxis->max() - valueAxis->min(), 5.0);
}

TEST_F(MonitorWindowTest, CsvExportWritesHeaderAndTheRecordedSamples) {
    stepTo({15.0, 15.0, 15.0});
    saveAnswer = dir.filePath(QStringLiteral("step")); // no suffix: .csv is added
    click("exportCsvButton");
    // The export ran synchronously in the click: the buffer is the one written.
    const std::deque<MonitorSample> recorded = window->samples();
    EXPECT_EQ(chooserCalls, 1);
    QFile f(dir.filePath(QStringLiteral("step.csv")));
    ASSERT_TRUE(f.open(QIODevice::ReadOnly | QIODevice::Text))
        << window->statusText().toStdString();
    const QStringList lines = QString::fromUtf8(f.readAll()).split('\n', Qt::SkipEmptyParts);
    ASSERT_EQ(static_cast<std::size_t>(lines.size()), recorded.size() + 1);
    EXPECT_EQ(lines[0], QStringLiteral("time_s,target1_deg,target2_deg,target3_deg,actual1_deg,"
                                       "actual2_deg,actual3_deg,speed1_deg_per_s,"
                                       "speed2_deg_per_s,speed3_deg_per_s"));
    for (std::size_t i = 0; i < recorded.size(); ++i) {
        const QStringList fields = lines[static_cast<qsizetype>(i + 1)].split(',');
        ASSERT_EQ(fields.size(), 10) << "row " << i;
        const MonitorSample& s = recorded[i];
        EXPECT_NEAR(fields[0].toDouble(), s.timeS, 5e-4) << "row " << i;
        for (int j = 0; j < 3; ++j) {
            EXPECT_NEAR(fields[1 + j].toDouble(), s.targetDeg[j], 5e-5) << "row " << i;
            EXPECT_NEAR(fields[4 + j].toDouble(), s.actualDeg[j], 5e-5) << "row " << i;
            EXPECT_NEAR(fields[7 + j].toDouble(), s.speedDegPerS[j], 5e-5) << "row " << i;
        }
    }
    // The last row is the settled step.
    EXPECT_NEAR(lines.last().split(',')[4].toDouble(), 15.0, 0.2);
    EXPECT_TRUE(window->statusText().contains(QStringLiteral("Exported")));
}

/// Pixels of the plot areas (left of the legends) within a small distance of `color`.
int pixelsOf(const QImage& image, const QColor& color) {
    int n = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width() * 3 / 4; ++x) {
            const QColor c = image.pixelColor(x, y);
            n += std::abs(c.red() - color.red()) + std::abs(c.green() - color.green()) +
                     std::abs(c.blue() - color.blue()) <
                 30;
        }
    }
    return n;
}

TEST_F(MonitorWindowTest, PngExportWritesAnImageOfThePlotsAsShown) {
    // An empty, frozen plot first…
    click("pauseButton");
    click("clearButton");
    saveAnswer = dir.filePath(QStringLiteral("empty.png"));
    click("exportPngButton");
    const QImage empty(saveAnswer);
    ASSERT_FALSE(empty.isNull()) << window->statusText().toStdString();
    EXPECT_EQ(empty.size(), window->angleChartView()->parentWidget()->size());

    // …then a step of each joint to its own angle, shown live.
    click("pauseButton");
    stepTo({25.0, 10.0, -5.0});
    ASSERT_EVENTUALLY(window->actualSeries(0)->count() > 0 &&
                          std::abs(window->actualSeries(0)->points().last().y() - 25.0) < 0.3,
                      kTimeoutMs);
    saveAnswer = dir.filePath(QStringLiteral("plot")); // .png is added
    click("exportPngButton");
    const QImage plot(dir.filePath(QStringLiteral("plot.png")));
    ASSERT_FALSE(plot.isNull()) << window->statusText().toStdString();
    EXPECT_EQ(plot.size(), empty.size());

    // The actual traces (#1f6fc4, #e06c00, #1f9a3c) appear in the plot areas.
    for (const QColor& c :
         {QColor(0x1f, 0x6f, 0xc4), QColor(0xe0, 0x6c, 0x00), QColor(0x1f, 0x9a, 0x3c)}) {
        EXPECT_EQ(pixelsOf(empty, c), 0) << c.name().toStdString();
        EXPECT_GT(pixelsOf(plot, c), 20) << c.name().toStdString();
    }
}

TEST_F(MonitorWindowTest, CancelledExportWritesNothing) {
    saveAnswer.clear();
    click("exportCsvButton");
    click("exportPngButton");
    EXPECT_EQ(chooserCalls, 2);
    EXPECT_TRUE(QDir(dir.path()).isEmpty());
    EXPECT_EQ(window->statusText(), QStringLiteral("Not exported."));
}

TEST_F(MonitorWindowTest, FailedExportIsReportedAndLeavesNoFile) {
    saveAnswer = dir.filePath(QStringLiteral("no/such/dir/out.csv"));
    click("exportCsvButton");
    EXPECT_FALSE(QFile::exists(saveAnswer));
    EXPECT_TRUE(window->statusText().startsWith(QStringLiteral("Cannot write")));
}

} // namespace
} // namespace deltalab::app
