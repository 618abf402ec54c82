/// deltalab_lab_load: a classroom's load on one deltasim process (docs/benchmarks.md, "A lab
/// server under a class's pendants").
///
/// For each robot count N and each deltasim variant (its default thread count, and the same
/// load on `--threads 1` in the same run, interleaved), it starts `deltasim --port 0
/// --robots N` (real time, so every robot's model steps all along) and one libmodbus client
/// per robot, each in a thread of its own, doing what a pendant does: every 50 ms read input
/// 0–21, coils 0–31 and discrete inputs 0–15, and every 100 ms (every other cycle) write a
/// target to holding 0–5 (alternating between two poses, so the robots move).
///
/// Reported per run, over the measuring window after a warm-up:
///   - request latency p50 / p99 / max [ms] (one libmodbus call, request sent → reply read);
///   - requests on schedule [%]: a request is on schedule when its reply arrives before the
///     next 50 ms slot of its client's schedule begins; a client that falls behind skips the
///     slots it missed (as a QTimer does), and their requests count as not on schedule;
///   - errors (failed calls: exceptions, timeouts, lost connections);
///   - deltasim's CPU [% of one core] (utime + stime over the window) and VmRSS [MiB] at its end;
///   - the machine's 1-minute load average before and after.
///
/// Not a Google Benchmark: every run is a fixed-length load, not a loop of iterations.
/// Bounded: each run lasts warm-up + window + a few seconds; every call has a 1 s timeout.

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cinttypes>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <sys/resource.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include <QCoreApplication>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QStringList>
#include <modbus.h>

#include <deltalab/core/register_map.h>

#include "../support/fixed_run.h"

namespace {

namespace regs = deltalab::core::regs;
using namespace deltalab::bench; // the fixed-run helpers (fixed_run.h)
using Clock = std::chrono::steady_clock;

constexpr auto kPeriod = std::chrono::milliseconds(50);

struct Options {
    QString deltasim = QStringLiteral(DELTALAB_DELTASIM_PATH);
    std::vector<int> robots = {30, 100, 256};
    /// deltasim's --threads per variant; 0 = its default (as many as the machine has cores).
    std::vector<int> threads = {0, 1};
    deltalab::bench::RunOptions run{3, 20, 1, {}};
};

/// What one client saw in the measuring window.
struct ClientResult {
    std::vector<float> latencyMs;
    std::uint64_t planned = 0; ///< requests its schedule asked for
    std::uint64_t onTime = 0;  ///< …answered before the next slot
    std::uint64_t errors = 0;
    int lastError = 0; ///< errno of the last failed call
    bool connected = false;
};

struct RunResult {
    int robots = 0;
    int threads = 0; ///< as asked (0 = deltasim's default)
    int round = 0;
    std::uint64_t requests = 0;
    double p50Ms = 0, p99Ms = 0, maxMs = 0;
    double onSchedulePct = 0;
    std::uint64_t errors = 0;
    int connectFailures = 0;
    std::string lastError; ///< what the last failed call said
    double cpuPct = 0;
    double rssMiB = 0;
    double loadBefore = 0, loadAfter = 0;
    double windowS = 0;
    std::string failure; ///< non-empty when the run could not be made
};

double rssMiB(qint64 pid) {
    static const QRegularExpression kVmRss(QStringLiteral("^VmRSS:\\s+(\\d+) kB"),
                                           QRegularExpression::MultilineOption);
    const auto m = kVmRss.match(QString::fromLatin1(procFile(QString("/proc/%1/status").arg(pid))));
    return m.hasMatch() ? m.captured(1).toDouble() / 1024.0 : 0;
}

void encodeTarget(float a, float b, float c, std::uint16_t* words) {
    const float v[3] = {a, b, c};
    for (int k = 0; k < 3; ++k) {
        const auto w = regs::encodeFloat(v[k]);
        words[2 * k] = w[0];
        words[2 * k + 1] = w[1];
    }
}

/// One pendant-like client on `port`, cycles at start + phase + k·50 ms until `end`; only
/// the cycles from `measureFrom` on are recorded.
ClientResult runClient(std::uint16_t port, Clock::time_point start, Clock::duration phase,
                       Clock::time_point measureFrom, Clock::time_point end) {
    ClientResult r;
    modbus_t* ctx = modbus_new_tcp("127.0.0.1", port);
    if (ctx == nullptr) {
        return r;
    }
    modbus_set_response_timeout(ctx, 1, 0);
    if (modbus_connect(ctx) != 0) {
        modbus_free(ctx);
        return r;
    }
    r.connected = true;
    r.latencyMs.reserve(static_cast<std::size_t>(
        std::chrono::duration_cast<std::chrono::milliseconds>(end - measureFrom).count() / 50 * 4));
    std::uint16_t inputs[regs::kInputCount];
    std::uint8_t coils[32];
    std::uint8_t discrete[16];
    std::uint16_t poseA[6], poseB[6];
    encodeTarget(10, 15, 20, poseA);
    encodeTarget(14, 11, 24, poseB);
    std::int64_t k = 0;
    while (true) {
        const Clock::time_point slot = start + phase + k * kPeriod;
        if (slot >= end) {
            break;
        }
        std::this_thread::sleep_until(slot);
        const bool measured = slot >= measureFrom;
        const Clock::time_point next = slot + kPeriod;
        const bool writes = (k % 2) == 0;
        auto timed = [&](auto&& call) {
            const auto t0 = Clock::now();
            const bool ok = call();
            const auto t1 = Clock::now();
            if (!measured) {
                return;
            }
            ++r.planned;
            if (!ok) {
                ++r.errors;
                r.lastError = errno;
                modbus_flush(ctx); // a late reply must not be taken for the next one
                return;
            }
            r.latencyMs.push_back(std::chrono::duration<float, std::milli>(t1 - t0).count());
            if (t1 < next) {
                ++r.onTime;
            }
        };
        timed([&] {
            return modbus_read_input_registers(ctx, 0, regs::kInputCount, inputs) ==
                   regs::kInputCount;
        });
        timed([&] { return modbus_read_bits(ctx, 0, 32, coils) == 32; });
        timed([&] { return modbus_read_input_bits(ctx, 0, 16, discrete) == 16; });
        if (writes) {
            timed([&] {
                return modbus_write_registers(ctx, regs::kHoldTarget, 6,
                                              (k / 2) % 2 == 0 ? poseA : poseB) == 6;
            });
        }
        // Behind schedule: skip the slots already gone, as a timer would; their requests were
        // planned and are not on schedule.
        std::int64_t following = k + 1;
        const Clock::time_point now = Clock::now();
        while (start + phase + following * kPeriod < now &&
               start + phase + following * kPeriod < end) {
            if (start + phase + following * kPeriod >= measureFrom) {
                r.planned += (following % 2) == 0 ? 4 : 3;
            }
            ++following;
        }
        k = following;
    }
    modbus_close(ctx);
    modbus_free(ctx);
    return r;
}

/// Starts deltasim with `args` and collects the ports of its `robots` "listening on" lines.
std::vector<std::uint16_t> startDeltasim(QProcess& p, const QString& program,
                                         const QStringList& args, int robots, std::string* why) {
    p.setProcessChannelMode(QProcess::SeparateChannels);
    p.start(program, args);
    std::vector<std::uint16_t> ports;
    if (!p.waitForStarted(5000)) {
        *why = "deltasim did not start: " + p.errorString().toStdString();
        return ports;
    }
    static const QRegularExpression kLine(R"(^deltasim listening on [0-9.]+:(\d+)$)");
    while (static_cast<int>(ports.size()) < robots) {
        if (!p.canReadLine() && !p.waitForReadyRead(30000)) {
            *why = "deltasim stopped or stayed silent: " + p.readAllStandardError().toStdString();
            break;
        }
        while (p.canReadLine()) {
            const auto m = kLine.match(QString::fromLocal8Bit(p.readLine()).trimmed());
            if (m.hasMatch()) {
                ports.push_back(static_cast<std::uint16_t>(m.captured(1).toUInt()));
            }
        }
    }
    return ports;
}

RunResult runOnce(const Options& o, int robots, int threads) {
    RunResult result;
    result.robots = robots;
    result.threads = threads;
    QProcess sim;
    QStringList args = {"--port", "0", "--robots", QString::number(robots)};
    if (threads > 0) {
        args << "--threads" << QString::number(threads);
    }
    const std::vector<std::uint16_t> ports =
        startDeltasim(sim, o.deltasim, args, robots, &result.failure);
    if (static_cast<int>(ports.size()) != robots) {
        sim.kill();
        sim.waitForFinished(5000);
        if (result.failure.empty()) {
            result.failure = "deltasim printed " + std::to_string(ports.size()) + " ports";
        }
        return result;
    }
    const qint64 pid = sim.processId();
    result.loadBefore = loadAverage();

    const Clock::time_point start = Clock::now() + std::chrono::milliseconds(500);
    const Clock::time_point measureFrom = start + std::chrono::seconds(o.run.warmupS);
    const Clock::time_point end = measureFrom + std::chrono::seconds(o.run.seconds);
    std::vector<ClientResult> clients(static_cast<std::size_t>(robots));
    std::vector<std::thread> workers;
    workers.reserve(clients.size());
    for (int i = 0; i < robots; ++i) {
        const auto phase = kPeriod * i / robots; // clients spread over the period
        workers.emplace_back([&, i, phase] {
            clients[static_cast<std::size_t>(i)] =
                runClient(ports[static_cast<std::size_t>(i)], start, phase, measureFrom, end);
        });
    }
    std::this_thread::sleep_until(measureFrom);
    const double cpu0 = cpuSeconds(pid);
    const auto wall0 = Clock::now();
    std::this_thread::sleep_until(end);
    const double cpu1 = cpuSeconds(pid);
    const auto wall1 = Clock::now();
    result.rssMiB = rssMiB(pid);
    for (auto& w : workers) {
        w.join();
    }
    result.loadAfter = loadAverage();
    result.windowS = std::chrono::duration<double>(wall1 - wall0).count();
    result.cpuPct = 100.0 * (cpu1 - cpu0) / result.windowS;
    ::kill(static_cast<pid_t>(pid), SIGTERM);
    if (!sim.waitForFinished(10000)) {
        sim.kill();
        sim.waitForFinished(5000);
    }

    std::vector<float> all;
    std::uint64_t planned = 0, onTime = 0;
    for (const ClientResult& c : clients) {
        all.insert(all.end(), c.latencyMs.begin(), c.latencyMs.end());
        planned += c.planned;
        onTime += c.onTime;
        result.errors += c.errors;
        result.connectFailures += c.connected ? 0 : 1;
        if (c.lastError != 0) {
            result.lastError = modbus_strerror(c.lastError);
        }
    }
    result.requests = planned;
    result.onSchedulePct =
        planned > 0 ? 100.0 * static_cast<double>(onTime) / static_cast<double>(planned) : 0;
    if (!all.empty()) {
        std::sort(all.begin(), all.end());
        result.p50Ms = all[all.size() / 2];
        result.p99Ms = all[std::min(all.size() - 1, all.size() * 99 / 100)];
        result.maxMs = all.back();
    }
    return result;
}

constexpr const char* kUsage =
    "usage: deltalab_lab_load [--deltasim PATH] [--robots 30,100,256] [--threads 0,1]\n"
    "                         [--seconds S] [--warmup S] [--rounds R] [--json FILE]\n"
    "  --threads   deltasim --threads per variant; 0 = its default (one per core)\n"
    "  --seconds   measuring window per run (default 20), after --warmup (default 3)\n"
    "  --rounds    repeat every (robots, threads) pair, interleaved (default 1)\n";

std::string threadsName(int threads) {
    return threads == 0 ? std::string("default") : std::to_string(threads);
}

} // namespace

int main(int argc, char* argv[]) {
    QCoreApplication app(argc, argv);
    Options o;
    auto take = [&o](const QString& name, const QString& value) {
        bool ok = true;
        if (name == "--deltasim") {
            o.deltasim = value;
        } else if (name == "--robots") {
            o.robots = parseCounts(value, &ok);
        } else if (name == "--threads") {
            o.threads = parseCounts(value, &ok);
        } else {
            return takeRunOption(name, value, &o.run);
        }
        return ok ? Option::Taken : Option::Bad;
    };
    const int exitCode = parseOptions(QCoreApplication::arguments().mid(1), kUsage, take);
    if (exitCode >= 0) {
        return exitCode;
    }
    // Each client is a socket here: as many descriptors as the kernel lets us have.
    rlimit files{};
    if (::getrlimit(RLIMIT_NOFILE, &files) == 0 && files.rlim_cur < files.rlim_max) {
        files.rlim_cur = files.rlim_max;
        ::setrlimit(RLIMIT_NOFILE, &files);
    }

    // Every (robots, threads) pair once per round, in a shuffled order, so that a burst of load
    // elsewhere hits the variants alike.
    std::vector<std::pair<int, int>> plan;
    for (int round = 0; round < o.run.rounds; ++round) {
        std::vector<std::pair<int, int>> pairs;
        for (int n : o.robots) {
            for (int t : o.threads) {
                pairs.emplace_back(n, t);
            }
        }
        std::shuffle(pairs.begin(), pairs.end(),
                     std::mt19937(2026u + static_cast<unsigned>(round)));
        plan.insert(plan.end(), pairs.begin(), pairs.end());
    }

    std::vector<RunResult> results;
    std::printf("| robots | deltasim threads | requests | p50 [ms] | p99 [ms] | max [ms] | on "
                "schedule | errors | deltasim CPU [%% of a core] | VmRSS [MiB] | load avg "
                "before → after |\n|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
    std::fflush(stdout);
    int round = 0;
    for (std::size_t i = 0; i < plan.size(); ++i) {
        if (i > 0 && i % (o.robots.size() * o.threads.size()) == 0) {
            ++round;
        }
        RunResult r = runOnce(o, plan[i].first, plan[i].second);
        r.round = round;
        if (!r.failure.empty()) {
            std::printf("| %d | %s | run failed: %s |\n", r.robots, threadsName(r.threads).c_str(),
                        r.failure.c_str());
        } else {
            std::printf("| %d | %s | %" PRIu64 " | %.2f | %.2f | %.1f | %.2f %% | %" PRIu64
                        "%s | %.0f | %.1f | %.1f → %.1f |\n",
                        r.robots, threadsName(r.threads).c_str(), r.requests, r.p50Ms, r.p99Ms,
                        r.maxMs, r.onSchedulePct, r.errors,
                        r.connectFailures > 0
                            ? (" (" + std::to_string(r.connectFailures) + " not connected)").c_str()
                            : "",
                        r.cpuPct, r.rssMiB, r.loadBefore, r.loadAfter);
        }
        if (!r.lastError.empty()) {
            std::fprintf(stderr, "  (last error: %s)\n", r.lastError.c_str());
        }
        std::fflush(stdout);
        results.push_back(r);
    }
    if (!o.run.json.isEmpty()) {
        std::string text = "[\n";
        for (std::size_t i = 0; i < results.size(); ++i) {
            const RunResult& r = results[i];
            char line[768];
            std::snprintf(line, sizeof line,
                          "  {\"robots\": %d, \"threads\": \"%s\", \"round\": %d, "
                          "\"requests\": %" PRIu64 ", \"p50_ms\": %.3f, \"p99_ms\": %.3f, "
                          "\"max_ms\": %.3f, \"on_schedule_pct\": %.3f, \"errors\": %" PRIu64
                          ", \"not_connected\": %d, \"cpu_pct\": %.1f, \"rss_mib\": %.2f, "
                          "\"load_before\": %.2f, \"load_after\": %.2f, \"failure\": \"%s\"}%s\n",
                          r.robots, threadsName(r.threads).c_str(), r.round, r.requests, r.p50Ms,
                          r.p99Ms, r.maxMs, r.onSchedulePct, r.errors, r.connectFailures, r.cpuPct,
                          r.rssMiB, r.loadBefore, r.loadAfter, r.failure.c_str(),
                          i + 1 < results.size() ? "," : "");
            text += line;
        }
        text += "]\n";
        if (!writeWhole(o.run.json, text)) {
            std::fprintf(stderr, "cannot write %s\n", o.run.json.toUtf8().constData());
            return 3;
        }
    }
    return 0;
}
