/// deltalab_bench_replay: how many points per second a point-list replay gets through, against
/// one `deltasim --instant` process (every accepted target is reached at once, so only the
/// protocol and the client's schedule count), with a libmodbus client doing the same protocol
/// work against the same process in the same run as the baseline (docs/benchmarks.md, "Replay
/// throughput").
///
///   replay/<poll>/link       ReplayDriver over a RobotLink whose feedback poll period is
///                            <poll> (poll5: 5 ms, the shortest the link allows; poll50: 50 ms,
///                            its default, what the GUI uses). One point: the FC16 of the
///                            target (holding 0–13: angles, speeds, sequence, override), then
///                            the link's polls until one sent after the acknowledgement shows
///                            "reached" with the point's sequence number; then the next point.
///   replay/poll5/deltactl    `deltactl replay FILE.csv --poll 5`, the whole command timed from
///                            the process start to its exit (start-up, CSV read and check,
///                            connect and detect included).
///   replay/<poll>/libmodbus  the same protocol work by a blocking libmodbus client: FC16 of
///                            holding 0–13, then FC04 of input 0–21 (status and completed
///                            sequence) on the next tick of a <poll> clock, repeated until the
///                            status shows the point reached. The same schedule as the link,
///                            without its event loop, thread hops and extra reads (the link's
///                            poll also reads the coils and the discrete inputs for the GUI).
///   replay/nopoll/libmodbus  as above, but the status is read right after the write: the
///                            floor of what one point costs on this server.
///   replay/process/deltactl  `deltactl replay FILE.csv` with the default options (50 ms poll),
///                            300 points, timed from the process start to its exit: the link
///                            reads the status right after each acknowledged target, so the
///                            poll period does not pace it.
///   replay/process/libmodbus the baseline for it: deltalab_libmodbus_replay (a libmodbus-only
///                            program, bench/replay/libmodbus_replay_client.cpp) replaying the
///                            same file, status read right after each write, also timed from
///                            its process start to its exit.
///
/// One benchmark iteration replays the whole list once; its time is the replay's wall time,
/// with `points` as a counter so that scripts/bench_ratios.py reports time per point, and
/// `points_per_s`. Run it with repetitions (scripts/bench.sh replay) for medians.
///
/// Threads: the benchmark and the RobotLink in the main thread (the link's worker in its own);
/// deltasim and deltactl are other processes.

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTimer>
#include <benchmark/benchmark.h>
#include <modbus.h>

#include <deltalab/core/delta_kinematics.h>
#include <deltalab/core/point_list.h>
#include <deltalab/core/register_map.h>
#include <deltalab/link/replay_driver.h>
#include <deltalab/link/robot_link.h>

#include "../support/event_loop_wait.h"

namespace {

namespace regs = deltalab::core::regs;
using deltalab::link::LinkSettings;
using deltalab::link::LinkState;
using deltalab::link::ReplayDriver;
using deltalab::link::RobotLink;
using Clock = std::chrono::steady_clock;

constexpr int kWaitLimitMs = 30000; ///< any single wait longer than this aborts the run

quint16 g_port = 0;                 ///< the deltasim process's port
deltalab::core::PointList g_points; ///< the list every run replays (the longest needed)

double seconds(Clock::duration d) {
    return std::chrono::duration<double>(d).count();
}

/// A list of `count` distinct reachable points of the lab robot (each one a real move from
/// the one before), speeds 0 (the robot's default).
deltalab::core::PointList makePoints(std::size_t count) {
    const deltalab::core::DeltaKinematics kin;
    std::vector<deltalab::core::TaughtPoint> points;
    for (std::size_t i = 0; points.size() < count; ++i) {
        const double k = static_cast<double>(i);
        deltalab::core::TaughtPoint p;
        p.label = "P[" + std::to_string(points.size() + 1) + "]";
        p.anglesDeg = {10.0 + std::fmod(7.0 * k, 50.0), 15.0 + std::fmod(11.0 * k, 45.0),
                       20.0 + std::fmod(13.0 * k, 40.0)};
        if (kin.forward(p.anglesDeg).ok() &&
            (points.empty() || p.anglesDeg != points.back().anglesDeg)) {
            points.push_back(p);
        }
    }
    return deltalab::core::PointList(std::move(points));
}

bool writeCsv(const deltalab::core::PointList& points, const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
        return false;
    }
    QByteArray text = "point,a1,a2,a3,v1,v2,v3\n";
    for (const auto& p : points.points()) {
        text += QByteArray::fromStdString(p.label) + ',' +
                QByteArray::number(p.anglesDeg[0], 'f', 6) + ',' +
                QByteArray::number(p.anglesDeg[1], 'f', 6) + ',' +
                QByteArray::number(p.anglesDeg[2], 'f', 6) + ",0,0,0\n";
    }
    return file.write(text) == text.size();
}

/// The first `count` points of g_points.
deltalab::core::PointList firstPoints(std::size_t count) {
    return deltalab::core::PointList(std::vector<deltalab::core::TaughtPoint>(
        g_points.points().begin(), g_points.points().begin() + static_cast<std::ptrdiff_t>(count)));
}

void report(benchmark::State& state, std::size_t points, double wallS) {
    state.SetIterationTime(wallS);
    state.counters["points"] = static_cast<double>(points);
    state.counters["points_per_s"] = static_cast<double>(points) / wallS;
}

/// Runs this thread's event loop until `done` or the limit; false on the limit.
bool waitFor(const std::function<bool()>& done, int limitMs = kWaitLimitMs) {
    return deltalab::bench::waitFor(done, limitMs);
}

/// `pollMs` 0: the status is read right after the write; otherwise on the next tick of a
/// `pollMs` clock started with the replay, like the link's poll timer.
void BM_ReplayLibmodbus(benchmark::State& state, int pollMs, std::size_t count) {
    modbus_t* ctx = modbus_new_tcp("127.0.0.1", g_port);
    if (ctx == nullptr || modbus_set_slave(ctx, regs::kDefaultUnitId) != 0 ||
        modbus_set_response_timeout(ctx, 1, 0) != 0 || modbus_connect(ctx) != 0) {
        state.SkipWithError("libmodbus cannot connect");
        if (ctx != nullptr) {
            modbus_free(ctx);
        }
        return;
    }
    const deltalab::core::PointList points = firstPoints(count);
    // Continue after the server's last completed move, as ReplayDriver does.
    std::array<std::uint16_t, regs::kInputCount> input{};
    if (modbus_read_input_registers(ctx, 0, regs::kInputCount, input.data()) != regs::kInputCount) {
        state.SkipWithError("libmodbus cannot read the status");
        modbus_free(ctx);
        return;
    }
    std::uint16_t sequence = input[regs::kInputCompletedSequence];
    const auto period = std::chrono::milliseconds(pollMs);
    for (auto _ : state) {
        const auto t0 = Clock::now();
        auto nextTick = t0 + period;
        bool ok = true;
        for (const auto& p : points.points()) {
            std::array<std::uint16_t, regs::kHoldMoveBlockCount> block{};
            for (int k = 0; k < 3; ++k) {
                const auto words = regs::encodeFloat(static_cast<float>(p.anglesDeg[k]));
                block[static_cast<std::size_t>(2 * k)] = words[0];
                block[static_cast<std::size_t>(2 * k + 1)] = words[1];
            }
            sequence = static_cast<std::uint16_t>(sequence % 65535u + 1u);
            block[regs::kHoldSequence] = sequence;
            block[regs::kHoldOverride] = 100;
            if (modbus_write_registers(ctx, regs::kHoldTarget, regs::kHoldMoveBlockCount,
                                       block.data()) != regs::kHoldMoveBlockCount) {
                ok = false;
                break;
            }
            for (;;) {
                if (pollMs > 0) {
                    const auto now = Clock::now();
                    while (nextTick <= now) {
                        nextTick += period;
                    }
                    std::this_thread::sleep_until(nextTick);
                }
                if (modbus_read_input_registers(ctx, regs::kInputAngles, regs::kInputCount,
                                                input.data()) != regs::kInputCount) {
                    ok = false;
                    break;
                }
                if ((input[regs::kInputStatus] & regs::kStatusReached) != 0 &&
                    input[regs::kInputCompletedSequence] == sequence) {
                    break;
                }
            }
            if (!ok) {
                break;
            }
        }
        const auto t1 = Clock::now();
        if (!ok) {
            state.SkipWithError("libmodbus replay failed");
            break;
        }
        report(state, points.size(), seconds(t1 - t0));
    }
    modbus_close(ctx);
    modbus_free(ctx);
}

void BM_ReplayLink(benchmark::State& state, int pollMs, std::size_t count) {
    RobotLink link;
    LinkSettings settings;
    settings.host = QStringLiteral("127.0.0.1");
    settings.port = g_port;
    settings.pollIntervalMs = pollMs;
    settings.timeoutMs = 1000;
    link.connectTo(settings);
    if (!waitFor([&] { return link.state() == LinkState::Connected; })) {
        state.SkipWithError("RobotLink cannot connect");
        return;
    }
    ReplayDriver driver(link);
    driver.setPointTimeout(5000);
    bool ended = false;
    bool endedOk = false;
    QObject::connect(&driver, &ReplayDriver::replayEnded, &link, [&](bool ok, const QString&) {
        ended = true;
        endedOk = ok;
    });
    const deltalab::core::PointList points = firstPoints(count);
    const deltalab::core::DeltaKinematics kin;
    for (auto _ : state) {
        ended = false;
        const auto t0 = Clock::now();
        if (driver.start(points, kin) != deltalab::core::ReplayResult::Ok) {
            state.SkipWithError("the replay did not start");
            break;
        }
        const bool done = waitFor([&] { return ended; });
        const auto t1 = Clock::now();
        if (!done || !endedOk) {
            state.SkipWithError("the replay did not finish");
            break;
        }
        report(state, points.size(), seconds(t1 - t0));
    }
}

void BM_ReplayDeltactl(benchmark::State& state, int pollMs, std::size_t count) {
    QTemporaryDir dir;
    const QString csv = dir.filePath(QStringLiteral("points.csv"));
    if (!dir.isValid() || !writeCsv(firstPoints(count), csv)) {
        state.SkipWithError("cannot write the point list");
        return;
    }
    const QStringList args = {QStringLiteral("replay"),    csv,
                              QStringLiteral("--host"),    QStringLiteral("127.0.0.1"),
                              QStringLiteral("--port"),    QString::number(g_port),
                              QStringLiteral("--poll"),    QString::number(pollMs),
                              QStringLiteral("--timeout"), QStringLiteral("5")};
    for (auto _ : state) {
        QProcess deltactl;
        deltactl.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        const auto t0 = Clock::now();
        deltactl.start(QStringLiteral(DELTALAB_DELTACTL_PATH), args);
        // Its stdout (a line per point) is read, not printed; reading keeps the pipe flowing.
        while (deltactl.state() != QProcess::NotRunning) {
            deltactl.waitForFinished(kWaitLimitMs);
            deltactl.readAllStandardOutput();
        }
        const auto t1 = Clock::now();
        if (deltactl.exitStatus() != QProcess::NormalExit || deltactl.exitCode() != 0) {
            state.SkipWithError("deltactl replay failed");
            break;
        }
        report(state, count, seconds(t1 - t0));
    }
}

/// `program args` as a process timed from its start to its exit (its stdout read and dropped);
/// 0 s and an error when it fails.
double timeProcess(benchmark::State& state, const QString& program, const QStringList& args) {
    QProcess process;
    process.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    const auto t0 = Clock::now();
    process.start(program, args);
    while (process.state() != QProcess::NotRunning) {
        process.waitForFinished(kWaitLimitMs);
        process.readAllStandardOutput(); // keeps the pipe flowing
    }
    const auto t1 = Clock::now();
    if (process.exitStatus() != QProcess::NormalExit || process.exitCode() != 0) {
        state.SkipWithError(("failed: " + program.toStdString()).c_str());
        return 0;
    }
    return seconds(t1 - t0);
}

/// A replay of `count` points by a whole program, process start included: deltactl with its
/// default options (`libmodbus` false), or the libmodbus-only baseline client.
void BM_ReplayProcess(benchmark::State& state, bool libmodbus, std::size_t count) {
    QTemporaryDir dir;
    const QString csv = dir.filePath(QStringLiteral("points.csv"));
    if (!dir.isValid() || !writeCsv(firstPoints(count), csv)) {
        state.SkipWithError("cannot write the point list");
        return;
    }
    const QString port = QString::number(g_port);
    for (auto _ : state) {
        const double s =
            libmodbus ? timeProcess(state, QStringLiteral(DELTALAB_LIBMODBUS_REPLAY_PATH),
                                    {QStringLiteral("127.0.0.1"), port, csv})
                      : timeProcess(state, QStringLiteral(DELTALAB_DELTACTL_PATH),
                                    {QStringLiteral("replay"), csv, QStringLiteral("--host"),
                                     QStringLiteral("127.0.0.1"), QStringLiteral("--port"), port});
        if (s <= 0) {
            break;
        }
        report(state, count, s);
    }
}

/// Starts `deltasim --instant --port 0` and returns its port (0 on failure).
quint16 startDeltasim(QProcess& sim) {
    sim.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    sim.start(QStringLiteral(DELTALAB_DELTASIM_PATH),
              {QStringLiteral("--instant"), QStringLiteral("--port"), QStringLiteral("0")});
    static const QRegularExpression listening(QStringLiteral("listening on [^:\\s]+:(\\d+)"));
    QByteArray out;
    QElapsedTimer clock;
    clock.start();
    while (clock.elapsed() < 10000 && sim.state() != QProcess::NotRunning) {
        sim.waitForReadyRead(100);
        out += sim.readAllStandardOutput();
        const auto match = listening.match(QString::fromUtf8(out));
        if (match.hasMatch()) {
            return static_cast<quint16>(match.captured(1).toUInt());
        }
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
        return 1;
    }
    QProcess sim;
    g_port = startDeltasim(sim);
    if (g_port == 0) {
        std::fprintf(stderr, "error: %s --instant did not start listening\n",
                     DELTALAB_DELTASIM_PATH);
        return 1;
    }
    // Each run replays enough points to last ≈ 1–2 s at its schedule.
    constexpr std::size_t kPointsPoll5 = 200;
    constexpr std::size_t kPointsPoll50 = 40;
    constexpr std::size_t kPointsNoPoll = 2000;
    constexpr std::size_t kPointsProcess = 300; // the goal of docs/benchmarks.md: 300 points
    g_points = makePoints(kPointsNoPoll);

    const auto add = [](const char* name, auto fn, auto arg, std::size_t count) {
        benchmark::RegisterBenchmark(name, fn, arg, count)
            ->Iterations(1)
            ->UseManualTime()
            ->Unit(benchmark::kMillisecond);
    };
    add("replay/nopoll/libmodbus", BM_ReplayLibmodbus, 0, kPointsNoPoll);
    add("replay/poll5/libmodbus", BM_ReplayLibmodbus, 5, kPointsPoll5);
    add("replay/poll5/link", BM_ReplayLink, 5, kPointsPoll5);
    add("replay/poll5/deltactl", BM_ReplayDeltactl, 5, kPointsPoll5);
    add("replay/poll50/libmodbus", BM_ReplayLibmodbus, 50, kPointsPoll50);
    add("replay/poll50/link", BM_ReplayLink, 50, kPointsPoll50);
    add("replay/process/libmodbus", BM_ReplayProcess, true, kPointsProcess);
    add("replay/process/deltactl", BM_ReplayProcess, false, kPointsProcess);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();

    sim.terminate();
    if (!sim.waitForFinished(3000)) {
        sim.kill();
        sim.waitForFinished(3000);
    }
    return 0;
}
