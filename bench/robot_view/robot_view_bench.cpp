/// deltalab_bench_robot_view: how long one frame of the Robot view takes to paint, on the
/// offscreen platform (software raster, the path a lab PC without OpenGL or a remote desktop
/// takes). Each frame is a whole paintEvent of a 720 × 560 RobotView, rendered with
/// QWidget::render() into a QImage (ARGB32 premultiplied, as the backing store), with the pose
/// change before it (the scene rebuild) — exactly what a feedback-driven repaint costs, minus the
/// copy to the screen.
///
///   frame/typical     the lab robot moving (a new pose every frame), its table object, the
///                     target ghost, a full trail (RobotView::kMaxTrailPoints points)
///   frame/envelope    the same with the workspace envelope shown (5 slice outlines)
///   frame/grab        frame/typical through QWidget::grab() (what the tests use)
///   frame/floor       the baseline, in the same run: a plain QWidget of the same size that
///                     only fills its background, rendered the same way — what render() and
///                     the raster cost before anything is drawn
///
/// One benchmark iteration renders kFrames frames; its reported time is the median frame
/// time, with p99, max and frames per second (1 / median) as counters. Single threaded.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <vector>

#include <QApplication>
#include <QEventLoop>
#include <QImage>
#include <QPainter>
#include <QWidget>
#include <benchmark/benchmark.h>

#include <deltalab/app/robot_view.h>
#include <deltalab/sim/sim_config.h>

namespace {

using deltalab::app::RobotView;
using deltalab::core::JointAngles;
using Clock = std::chrono::steady_clock;

constexpr int kFrames = 300;
constexpr int kWidth = 720;
constexpr int kHeight = 560;

enum class Mode { Render, RenderEnvelope, Grab, Floor };

/// Nearest-rank percentile of `v` (sorted in place), p in (0, 1].
double percentile(std::vector<double>& v, double p) {
    std::sort(v.begin(), v.end());
    const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size())));
    return v[std::max<std::size_t>(rank, 1) - 1];
}

/// A smooth joint-space motion inside the lab robot's limits [deg].
JointAngles poseAt(int i) {
    const double t = i * 0.05;
    return {30 + 25 * std::sin(t), 30 + 25 * std::sin(1.3 * t + 1),
            30 + 25 * std::sin(0.7 * t + 2)};
}

void BM_Frame(benchmark::State& state, Mode mode) {
    RobotView view;
    view.resize(kWidth, kHeight);
    view.setTableObjects(deltalab::sim::SimConfig::labDefaults().robot.objects);
    for (int i = 0; i < RobotView::kMaxTrailPoints + 10; ++i) {
        view.setActualAngles(poseAt(i));
    }
    view.setTargetAngles(JointAngles(45, 20, 30));
    view.setEffectorOn(true);
    view.setShowEnvelope(mode == Mode::RenderEnvelope);
    if (mode == Mode::RenderEnvelope && view.envelope().empty()) {
        // The outlines are computed off the GUI thread; time frames that draw them.
        QEventLoop loop;
        QObject::connect(&view, &RobotView::envelopeChanged, &loop, &QEventLoop::quit);
        loop.exec();
    }
    QWidget floor;
    floor.resize(kWidth, kHeight);
    floor.setAutoFillBackground(true);
    QImage image(kWidth, kHeight, QImage::Format_ARGB32_Premultiplied);
    int pose = 0;
    std::vector<double> ms;
    for (auto _ : state) {
        ms.clear();
        for (int f = 0; f < kFrames; ++f) {
            const Clock::time_point start = Clock::now();
            view.setActualAngles(poseAt(pose++)); // the scene rebuild is part of a frame
            if (mode == Mode::Grab) {
                const QPixmap pixmap = view.grab();
                benchmark::DoNotOptimize(pixmap.cacheKey());
            } else if (mode == Mode::Floor) {
                floor.render(&image);
            } else {
                view.render(&image);
            }
            ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
        }
        const double median = percentile(ms, 0.5);
        state.SetIterationTime(median / 1000.0);
        state.counters["p99_ms"] = percentile(ms, 0.99);
        state.counters["max_ms"] = ms.back();
        state.counters["fps"] = 1000.0 / median;
        state.counters["frames"] = static_cast<double>(ms.size());
    }
    benchmark::DoNotOptimize(image.bits());
}

} // namespace

int main(int argc, char** argv) {
    if (!std::getenv("QT_QPA_PLATFORM")) {
        setenv("QT_QPA_PLATFORM", "offscreen", 1);
    }
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
        return 1;
    }
    for (const auto& [name, mode] :
         {std::pair{"frame/typical", Mode::Render},
          std::pair{"frame/envelope", Mode::RenderEnvelope}, std::pair{"frame/grab", Mode::Grab},
          std::pair{"frame/floor", Mode::Floor}}) {
        benchmark::RegisterBenchmark(name, BM_Frame, mode)
            ->Iterations(1)
            ->UseManualTime()
            ->Unit(benchmark::kMillisecond);
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
