/// deltalab_classroom_load: the Classroom dashboard over a lab of N robots (docs/benchmarks.md,
/// "The Classroom dashboard over 60 robots").
///
/// For each robot count N (by default 0, 8 and 60, interleaved in a shuffled order per round),
/// it starts `deltasim --port 0 --observer-port 0 --instructor-port 0 --robots N` (real time),
/// writes a roster of its observer and instructor ports, opens a ClassroomWindow of 1600 × 1000
/// on the offscreen platform, waits until every robot has been read, and drives a few robots
/// (--movers, on their student ports, from a QModbusTcpClient in this thread) between two poses
/// every 2 s so that their tiles change. N = 0 is the floor: the same window over an empty
/// roster. After a warm-up, over a fixed window, a 16 ms PreciseTimer ticks in the GUI thread
/// and each tick repaints the whole visible window (QWidget::repaint(), the raster backing
/// store), as a 60 Hz display would ask for. Reported per run:
///   - event-loop gap p50 / p99 / max [ms]: the time between two ticks (16 ms when the GUI
///     thread keeps up; the tick's own repaint is part of it, as a frame is);
///   - frame time p50 / p99 / max [ms]: one repaint() of the window;
///   - readings per second: the replies the dashboard's LabWatch received (one request each),
///     the poll period it chose (LabWatch::pollIntervalFor) and the period measured per robot
///     (window / readings of that robot, the mean over the robots), and failed polls;
///   - the tiles visible in the scroll area;
///   - CPU [% of one core] of deltasim and of this process (the GUI thread, the watch thread,
///     the repaints) over the window, and the machine's 1-minute load average before and after.
///
/// Not a Google Benchmark: what is measured is a GUI's behaviour over time against a server
/// running in real time, not a call that can be repeated in iterations; every run is a fixed
/// window (like bench/lab). Bounded: each run lasts warm-up + window + the start (≤ 20 s);
/// loopback only.

#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <sys/resource.h>
#include <unistd.h>
#include <vector>

#include <QApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QModbusTcpClient>
#include <QScrollArea>
#include <QTemporaryDir>
#include <QTimer>

#include <deltalab/app/classroom_roster.h>
#include <deltalab/app/classroom_window.h>
#include <deltalab/core/register_map.h>
#include <deltalab/link/lab_watch.h>

#include "../support/event_loop_wait.h"
#include "../support/fixed_run.h"
#include "peer_process.h"

namespace {

namespace regs = deltalab::core::regs;
using deltalab::app::ClassroomTile;
using deltalab::app::ClassroomWindow;
using namespace deltalab::bench; // the fixed-run helpers (fixed_run.h)
using deltalab::link::LabWatch;
using deltalab::link::WatchReading;
using deltalab::link::WatchState;

constexpr int kTickMs = 16;
constexpr int kMoveEveryMs = 2000;
constexpr int kStartLimitMs = 20000;

struct Options {
    std::vector<int> robots = {0, 8, 60};
    int movers = 4;
    deltalab::bench::RunOptions run{5, 20, 1, {}};
    int width = 1600;
    int height = 1000;
};

struct Percentiles {
    double p50 = 0, p99 = 0, max = 0;
};

struct RunResult {
    int robots = 0;
    int round = 0;
    int movers = 0;
    int visibleTiles = 0;
    std::size_t ticks = 0;
    Percentiles gapMs, frameMs;
    double readingsPerS = 0;
    int pollMs = 0;            ///< what LabWatch::pollIntervalFor chose
    double measuredPollMs = 0; ///< window / readings per robot, mean over the robots
    std::uint64_t failedPolls = 0;
    double simCpuPct = 0, selfCpuPct = 0;
    double loadBefore = 0, loadAfter = 0;
    double windowS = 0;
    std::string failure;
};

/// Nearest-rank percentiles of `v` [ns] in ms.
Percentiles percentiles(std::vector<qint64> v) {
    Percentiles p;
    if (v.empty()) {
        return p;
    }
    std::sort(v.begin(), v.end());
    auto at = [&v](double q) {
        const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
        return static_cast<double>(v[std::max<std::size_t>(rank, 1) - 1]) / 1e6;
    };
    p.p50 = at(0.50);
    p.p99 = at(0.99);
    p.max = static_cast<double>(v.back()) / 1e6;
    return p;
}

QVector<quint16> targetWords(float a, float b, float c) {
    QVector<quint16> words;
    for (float v : {a, b, c}) {
        const auto w = regs::encodeFloat(v);
        words << w[0] << w[1];
    }
    return words;
}

/// The tiles of `window` that the scroll area shows, wholly or in part.
int visibleTiles(const ClassroomWindow& window) {
    const auto* area = window.findChild<QScrollArea*>(QStringLiteral("tilesArea"));
    if (!area) {
        return 0;
    }
    const QRect view = area->viewport()->rect();
    int n = 0;
    for (int robot : window.shownOrder()) {
        const ClassroomTile* tile = window.tile(robot);
        const QRect r(tile->mapTo(area->viewport(), QPoint(0, 0)), tile->size());
        n += tile->isVisible() && view.intersects(r) ? 1 : 0;
    }
    return n;
}

RunResult runOnce(const Options& o, int robots) {
    RunResult result;
    result.robots = robots;
    result.pollMs = robots > 0 ? LabWatch::pollIntervalFor(robots) : 0;

    deltalab::test::PeerProcess lab;
    std::vector<quint16> studentPorts;
    QTemporaryDir dir;
    QString rosterPath;
    if (robots > 0) {
        if (!lab.start(QStringLiteral(DELTALAB_DELTASIM_PATH),
                       {"--port", "0", "--observer-port", "0", "--instructor-port", "0", "--robots",
                        QString::number(robots)})) {
            result.failure = "deltasim did not start: " + lab.log().toStdString();
            return result;
        }
        studentPorts = lab.waitForPorts(QStringLiteral("listening"), robots);
        const auto observers = lab.waitForPorts(QStringLiteral("observer"), robots);
        const auto instructors = lab.waitForPorts(QStringLiteral("instructor"), robots);
        if (static_cast<int>(instructors.size()) != robots) {
            result.failure = "deltasim printed too few ports";
            return result;
        }
        rosterPath = dir.filePath(QStringLiteral("class.csv"));
        QFile roster(rosterPath);
        if (!roster.open(QIODevice::WriteOnly | QIODevice::Text)) {
            result.failure = "cannot write the roster";
            return result;
        }
        roster.write("name,host,port,instructor\n");
        for (int i = 0; i < robots; ++i) {
            roster.write(QStringLiteral("Student %1,127.0.0.1,%2,%3\n")
                             .arg(i + 1)
                             .arg(observers[std::size_t(i)])
                             .arg(instructors[std::size_t(i)])
                             .toUtf8());
        }
    }

    ClassroomWindow window;
    window.setWatchLauncher([](const deltalab::app::RosterEntry&) { return false; });
    window.resize(o.width, o.height);
    window.show();

    bool measuring = false;
    std::vector<std::uint64_t> readings(static_cast<std::size_t>(robots), 0);
    QObject::connect(&window.watch(), &LabWatch::readingReceived, &window,
                     [&](int robot, const WatchReading&) {
                         if (measuring && robot >= 0 && robot < robots) {
                             ++readings[std::size_t(robot)];
                         }
                     });
    QObject::connect(&window.watch(), &LabWatch::stateChanged, &window,
                     [&](int, WatchState state, const QString&) {
                         if (measuring && state == WatchState::Unreachable) {
                             ++result.failedPolls;
                         }
                     });
    if (robots > 0) {
        if (!window.loadRoster(rosterPath)) {
            result.failure = "the roster was refused: " + window.statusText().toStdString();
            return result;
        }
        const bool allRead = deltalab::bench::waitFor(
            [&] {
                for (int i = 0; i < robots; ++i) {
                    if (!window.state(i).hasReading) {
                        return false;
                    }
                }
                return true;
            },
            kStartLimitMs);
        if (!allRead) {
            result.failure = "not every robot was read within 20 s";
            return result;
        }
    } else {
        window.setRoster({}, QStringLiteral("an empty roster"));
    }

    // A few students move their robots: a new target every 2 s, alternating two poses.
    result.movers = std::min(o.movers, robots);
    std::vector<std::unique_ptr<QModbusTcpClient>> students;
    for (int i = 0; i < result.movers; ++i) {
        auto client = std::make_unique<QModbusTcpClient>();
        client->setConnectionParameter(QModbusDevice::NetworkAddressParameter, "127.0.0.1");
        client->setConnectionParameter(QModbusDevice::NetworkPortParameter,
                                       static_cast<int>(studentPorts[std::size_t(i)]));
        client->connectDevice();
        students.push_back(std::move(client));
    }
    if (!deltalab::bench::waitFor(
            [&] {
                return std::all_of(students.begin(), students.end(), [](const auto& c) {
                    return c->state() == QModbusDevice::ConnectedState;
                });
            },
            kStartLimitMs)) {
        result.failure = "a student's client did not connect";
        return result;
    }
    const QVector<quint16> poses[2] = {targetWords(10, 15, 20), targetWords(40, 30, 45)};
    int moves = 0;
    QTimer mover;
    mover.setInterval(kMoveEveryMs / std::max(1, result.movers));
    QObject::connect(&mover, &QTimer::timeout, [&] {
        QModbusTcpClient& c = *students[std::size_t(moves % result.movers)];
        const int pose = (moves / result.movers) % 2;
        ++moves;
        const QModbusDataUnit unit(QModbusDataUnit::HoldingRegisters, regs::kHoldTarget,
                                   poses[pose]);
        if (QModbusReply* reply = c.sendWriteRequest(unit, regs::kDefaultUnitId)) {
            QObject::connect(reply, &QModbusReply::finished, reply, &QObject::deleteLater);
        }
    });
    if (result.movers > 0) {
        mover.start();
    }

    // The ticks: warm-up, then the window.
    std::vector<qint64> gaps, frames;
    const std::size_t expected = static_cast<std::size_t>(o.run.seconds) * 1000 / kTickMs + 16;
    gaps.reserve(expected);
    frames.reserve(expected);
    QElapsedTimer clock;
    clock.start();
    qint64 lastTick = -1;
    QTimer tick;
    tick.setTimerType(Qt::PreciseTimer);
    tick.setInterval(kTickMs);
    QObject::connect(&tick, &QTimer::timeout, [&] {
        const qint64 now = clock.nsecsElapsed();
        if (measuring && lastTick >= 0) {
            gaps.push_back(now - lastTick);
        }
        lastTick = now;
        window.repaint();
        if (measuring) {
            frames.push_back(clock.nsecsElapsed() - now);
        }
    });
    tick.start();

    const qint64 simPid = lab.processId();
    double sim0 = 0, self0 = 0;
    qint64 wall0 = 0;
    auto selfCpu = [] {
        rusage u{};
        ::getrusage(RUSAGE_SELF, &u);
        return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
               static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e6;
    };
    QEventLoop loop;
    QTimer::singleShot(o.run.warmupS * 1000, &loop, [&] {
        result.loadBefore = loadAverage();
        sim0 = simPid > 0 ? cpuSeconds(simPid) : 0;
        self0 = selfCpu();
        wall0 = clock.nsecsElapsed();
        lastTick = -1;
        measuring = true;
        QTimer::singleShot(o.run.seconds * 1000, &loop, [&] {
            measuring = false;
            const double seconds = static_cast<double>(clock.nsecsElapsed() - wall0) / 1e9;
            result.windowS = seconds;
            result.simCpuPct = simPid > 0 ? 100.0 * (cpuSeconds(simPid) - sim0) / seconds : 0;
            result.selfCpuPct = 100.0 * (selfCpu() - self0) / seconds;
            loop.quit();
        });
    });
    loop.exec();
    tick.stop();
    mover.stop();
    result.loadAfter = loadAverage();
    result.visibleTiles = visibleTiles(window);
    result.ticks = gaps.size();
    result.gapMs = percentiles(gaps);
    result.frameMs = percentiles(frames);
    std::uint64_t total = 0;
    double periodSum = 0;
    for (std::uint64_t r : readings) {
        total += r;
        periodSum += r > 0 ? result.windowS * 1000.0 / static_cast<double>(r) : 0;
    }
    result.readingsPerS = static_cast<double>(total) / result.windowS;
    result.measuredPollMs = robots > 0 ? periodSum / robots : 0;
    return result;
}

constexpr const char* kUsage =
    "usage: deltalab_classroom_load [--robots 0,8,60] [--movers 4] [--seconds S]\n"
    "                              [--warmup S] [--rounds R] [--size 1600x1000]\n"
    "                              [--json FILE]\n"
    "  --robots   robot counts, one run each per round (0 = an empty roster)\n"
    "  --movers   robots driven between two poses during the run (default 4)\n"
    "  --seconds  measuring window per run (default 20), after --warmup (default 5)\n"
    "  --rounds   repeat every count, interleaved in a shuffled order (default 1)\n";

} // namespace

int main(int argc, char* argv[]) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    QApplication app(argc, argv);
    Options o;
    auto take = [&o](const QString& name, const QString& value) {
        bool ok = true;
        if (name == "--robots") {
            o.robots = parseCounts(value, &ok);
            ok = ok && *std::max_element(o.robots.begin(), o.robots.end()) <= 1000;
        } else if (name == "--movers") {
            ok = intIn(value, 0, 1000, &o.movers);
        } else if (name == "--size") {
            const QStringList wh = value.split('x');
            ok = wh.size() == 2 && intIn(wh[0], 200, 10000, &o.width) &&
                 intIn(wh[1], 200, 10000, &o.height);
        } else {
            return takeRunOption(name, value, &o.run);
        }
        return ok ? Option::Taken : Option::Bad;
    };
    const int exitCode = parseOptions(QCoreApplication::arguments().mid(1), kUsage, take);
    if (exitCode >= 0) {
        return exitCode;
    }

    std::vector<std::pair<int, int>> plan; // (round, robots)
    for (int round = 0; round < o.run.rounds; ++round) {
        std::vector<int> counts = o.robots;
        std::shuffle(counts.begin(), counts.end(),
                     std::mt19937(2026u + static_cast<unsigned>(round)));
        for (int n : counts) {
            plan.emplace_back(round, n);
        }
    }

    std::printf("| robots | round | tiles visible | movers | ticks | loop gap p50 / p99 / max "
                "[ms] | frame p50 / p99 / max [ms] | readings/s | poll period chosen / measured "
                "[ms] | failed polls | CPU deltasim / dashboard [%% of a core] | load avg before "
                "→ after |\n|---:|---:|---:|---:|---:|---|---|---:|---|---:|---|---|\n");
    std::fflush(stdout);
    std::vector<RunResult> results;
    for (const auto& [round, robots] : plan) {
        RunResult r = runOnce(o, robots);
        r.round = round;
        if (!r.failure.empty()) {
            std::printf("| %d | %d | run failed: %s |\n", r.robots, r.round, r.failure.c_str());
        } else {
            std::printf("| %d | %d | %d | %d | %zu | %.1f / %.1f / %.1f | %.2f / %.2f / %.2f | "
                        "%.1f | %d / %.0f | %" PRIu64 " | %.1f / %.1f | %.2f → %.2f |\n",
                        r.robots, r.round, r.visibleTiles, r.movers, r.ticks, r.gapMs.p50,
                        r.gapMs.p99, r.gapMs.max, r.frameMs.p50, r.frameMs.p99, r.frameMs.max,
                        r.readingsPerS, r.pollMs, r.measuredPollMs, r.failedPolls, r.simCpuPct,
                        r.selfCpuPct, r.loadBefore, r.loadAfter);
        }
        std::fflush(stdout);
        results.push_back(r);
    }
    if (!o.run.json.isEmpty()) {
        std::string text = "[\n";
        for (std::size_t i = 0; i < results.size(); ++i) {
            const RunResult& r = results[i];
            char line[1024];
            std::snprintf(
                line, sizeof line,
                "  {\"robots\": %d, \"round\": %d, \"visible_tiles\": %d, \"movers\": %d, "
                "\"ticks\": %zu, \"gap_ms\": [%.3f, %.3f, %.3f], \"frame_ms\": [%.3f, "
                "%.3f, %.3f], \"readings_per_s\": %.2f, \"poll_ms\": %d, "
                "\"measured_poll_ms\": %.1f, \"failed_polls\": %" PRIu64
                ", \"sim_cpu_pct\": %.1f, \"self_cpu_pct\": %.1f, \"load_before\": "
                "%.2f, \"load_after\": %.2f, \"failure\": \"%s\"}%s\n",
                r.robots, r.round, r.visibleTiles, r.movers, r.ticks, r.gapMs.p50, r.gapMs.p99,
                r.gapMs.max, r.frameMs.p50, r.frameMs.p99, r.frameMs.max, r.readingsPerS, r.pollMs,
                r.measuredPollMs, r.failedPolls, r.simCpuPct, r.selfCpuPct, r.loadBefore,
                r.loadAfter, r.failure.c_str(), i + 1 < results.size() ? "," : "");
            text += line;
        }
        text += "]\n";
        if (!deltalab::bench::writeWhole(o.run.json, text)) {
            std::fprintf(stderr, "cannot write %s\n", o.run.json.toUtf8().constData());
            return 3;
        }
    }
    return 0;
}
