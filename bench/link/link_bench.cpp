/// deltalab_bench_link: what the Modbus link costs, against DeltaLab's virtual robot in instant
/// mode on 127.0.0.1, with a libmodbus client against the same server in the same run as the
/// baseline (docs/benchmarks.md, "Modbus link").
///
///   cycle/libmodbus    one write+poll cycle done by libmodbus, blocking: FC16 of holding 0–13
///                      (target, speeds, sequence, override) then FC04 of input 0–21, timed
///                      around the two calls.
///   cycle/link         the same two requests done by RobotLink: the FC16 of sendJointTarget()
///                      and the FC04 of the poll that follows it, each timed by the link from
///                      sending the request to its reply (TrafficEntry::roundTripMs, worker
///                      thread). The idle time until the poll timer fires is a setting (the
///                      poll period), not a cost, and is left out.
///   cycle/link_caller  as cycle/link, but the write is timed where the caller sees it: from
///                      the call to sendJointTarget() to targetAccepted arriving in the caller's
///                      thread (both thread hops and the link's queue included).
///   jog/link           targets change at 100 Hz: the time from the call to sendJointTarget()
///                      to the moment the server's register holds that target (seen in the
///                      server's thread, right after it applied the request). Targets the link
///                      coalesced away (latest wins) are counted as "skipped".
///
/// One benchmark iteration runs a whole batch (kCycles cycles, kJogChanges jog changes); its
/// reported time is the batch's median, with p99, max and the sample count as counters. Run it
/// with repetitions (scripts/bench.sh link) for the spread between batches.
///
/// Threads: the benchmark and RobotLink in the main thread (RobotLink's worker in its own), the
/// server in a thread of its own. libmodbus blocks the main thread; nothing else runs then.

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QHostAddress>
#include <QTcpSocket>
#include <QThread>
#include <QTimer>
#include <benchmark/benchmark.h>
#include <modbus.h>

#include <deltalab/link/robot_link.h>
#include <deltalab/sim/virtual_robot_server.h>

#include "../support/event_loop_wait.h"

namespace {

namespace regs = deltalab::core::regs;
using deltalab::link::LinkSettings;
using deltalab::link::LinkState;
using deltalab::link::RobotLink;
using deltalab::link::TrafficEntry;
using Clock = std::chrono::steady_clock;

constexpr int kCycles = 500;       ///< write+poll cycles per batch
constexpr int kJogChanges = 300;   ///< jog target changes per batch (3 s at 100 Hz)
constexpr int kJogPeriodMs = 10;   ///< 100 Hz
constexpr int kWaitLimitMs = 5000; ///< any single wait longer than this aborts the run

double micros(Clock::duration d) {
    return std::chrono::duration<double, std::micro>(d).count();
}

/// Nearest-rank percentile of `v` (sorted in place), p in (0, 1].
double percentile(std::vector<double>& v, double p) {
    std::sort(v.begin(), v.end());
    const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size())));
    return v[std::max<std::size_t>(rank, 1) - 1];
}

/// The batch's median as the iteration time, the tail as counters [µs].
void report(benchmark::State& state, std::vector<double> us) {
    if (us.empty()) {
        state.SkipWithError("no samples");
        return;
    }
    const double median = percentile(us, 0.5);
    state.SetIterationTime(median * 1e-6);
    state.counters["p50_us"] = median;
    state.counters["p99_us"] = percentile(us, 0.99);
    state.counters["max_us"] = us.back();
    state.counters["samples"] = static_cast<double>(us.size());
}

/// Runs this thread's event loop until `done` or the limit; false on the limit.
bool waitFor(const std::function<bool()>& done, int limitMs = kWaitLimitMs) {
    return deltalab::bench::waitFor(done, limitMs);
}

/// A VirtualRobotServer (instant mode) created in, and living in, a thread of its own. It also
/// notes, in that thread, each time the θ1 target it holds changes.
class ServerThread {
public:
    struct Observation {
        Clock::time_point at;
        float theta1 = 0; ///< [deg]
    };

    ServerThread() {
        m_thread.setObjectName(QStringLiteral("server"));
        m_thread.start();
        m_context = new QObject;
        m_context->moveToThread(&m_thread);
        QObject::connect(&m_thread, &QThread::finished, m_context, &QObject::deleteLater);
        QMetaObject::invokeMethod(
            m_context, [this] { create(); }, Qt::BlockingQueuedConnection);
    }
    ~ServerThread() {
        QMetaObject::invokeMethod(
            m_context, [this] { m_server.reset(); }, Qt::BlockingQueuedConnection);
        m_thread.quit();
        m_thread.wait();
    }
    ServerThread(const ServerThread&) = delete;
    ServerThread& operator=(const ServerThread&) = delete;

    quint16 port() const { return m_port; }

    std::vector<Observation> takeObservations() {
        std::lock_guard<std::mutex> lock(m_mutex);
        std::vector<Observation> out;
        out.swap(m_observations);
        return out;
    }

private:
    void create() {
        deltalab::sim::SimConfig config = deltalab::sim::SimConfig::labDefaults();
        config.timeFactor = 0; // instant: every accepted target is reached at once
        m_server = std::make_unique<deltalab::sim::VirtualRobotServer>(config);
        if (m_server->listen(QHostAddress::LocalHost, 0)) {
            m_port = m_server->serverPort();
        }
        QObject::connect(m_server.get(), &deltalab::sim::VirtualRobotServer::clientConnected,
                         m_server.get(), [this] { hookSockets(); });
    }

    /// The server has no write hook: its client sockets (children of its QTcpServer) are
    /// watched instead. This readyRead slot is connected after the server's own, so it runs
    /// right after the request in that chunk has been applied to the registers.
    void hookSockets() {
        for (QTcpSocket* socket : m_server->findChildren<QTcpSocket*>()) {
            if (!socket->property("benchHooked").toBool()) {
                socket->setProperty("benchHooked", true);
                QObject::connect(socket, &QTcpSocket::readyRead, m_server.get(),
                                 [this] { observe(); });
            }
        }
    }

    void observe() {
        const auto theta1 = static_cast<float>(m_server->registers().model().targetDeg()[0]);
        if (theta1 != m_lastTheta1) {
            m_lastTheta1 = theta1;
            std::lock_guard<std::mutex> lock(m_mutex);
            m_observations.push_back({Clock::now(), theta1});
        }
    }

    QThread m_thread;
    QObject* m_context = nullptr;
    std::unique_ptr<deltalab::sim::VirtualRobotServer> m_server; ///< lives in m_thread
    quint16 m_port = 0;
    float m_lastTheta1 = 0; ///< server thread only
    std::mutex m_mutex;
    std::vector<Observation> m_observations;
};

ServerThread* g_server = nullptr;

/// Two reachable poses to alternate between, so that every cycle is a real move [deg].
const std::array<std::array<float, 3>, 2> kPoses = {{{10.0f, 20.0f, 30.0f}, {20.0f, 30.0f, 40.0f}}};

void BM_CycleLibmodbus(benchmark::State& state) {
    modbus_t* ctx = modbus_new_tcp("127.0.0.1", g_server->port());
    if (ctx == nullptr || modbus_set_slave(ctx, regs::kDefaultUnitId) != 0 ||
        modbus_set_response_timeout(ctx, 1, 0) != 0 || modbus_connect(ctx) != 0) {
        state.SkipWithError("libmodbus cannot connect");
        if (ctx != nullptr) {
            modbus_free(ctx);
        }
        return;
    }
    std::uint16_t sequence = 0;
    for (auto _ : state) {
        std::vector<double> us;
        us.reserve(kCycles);
        for (int i = 0; i < kCycles; ++i) {
            const auto& pose = kPoses[static_cast<std::size_t>(i % 2)];
            std::array<std::uint16_t, regs::kHoldMoveBlockCount> block{};
            for (std::size_t k = 0; k < 3; ++k) {
                const auto words = regs::encodeFloat(pose[k]);
                block[2 * k] = words[0];
                block[2 * k + 1] = words[1];
            }
            sequence = static_cast<std::uint16_t>(sequence % 65535u + 1u);
            block[regs::kHoldSequence] = sequence;
            block[regs::kHoldOverride] = 100;
            std::array<std::uint16_t, regs::kInputCount> input{};
            const auto t0 = Clock::now();
            const int written = modbus_write_registers(ctx, regs::kHoldTarget,
                                                       regs::kHoldMoveBlockCount, block.data());
            const int read = modbus_read_input_registers(ctx, regs::kInputAngles, regs::kInputCount,
                                                         input.data());
            const auto t1 = Clock::now();
            if (written != regs::kHoldMoveBlockCount || read != regs::kInputCount ||
                regs::decodeFloat(input[0], input[1]) != pose[0]) {
                state.SkipWithError("libmodbus cycle failed");
                break;
            }
            us.push_back(micros(t1 - t0));
        }
        report(state, std::move(us));
    }
    modbus_close(ctx);
    modbus_free(ctx);
}

LinkSettings linkSettings(int pollIntervalMs) {
    LinkSettings s;
    s.host = QStringLiteral("127.0.0.1");
    s.port = g_server->port();
    s.pollIntervalMs = pollIntervalMs;
    s.timeoutMs = 1000;
    return s;
}

/// `callerView` false: cycle/link; true: cycle/link_caller.
void BM_CycleLink(benchmark::State& state, bool callerView) {
    RobotLink link;
    // The shortest poll period the link allows, so that a batch does not idle for long.
    link.connectTo(linkSettings(5));
    if (!waitFor([&] { return link.state() == LinkState::Connected; })) {
        state.SkipWithError("RobotLink cannot connect");
        return;
    }
    std::vector<TrafficEntry> traffic;
    QObject::connect(&link, &RobotLink::trafficLogged, &link,
                     [&](const TrafficEntry& e) { traffic.push_back(e); });
    quint16 acceptedSequence = 0;
    Clock::time_point acceptedAt;
    QObject::connect(&link, &RobotLink::targetAccepted, &link, [&](quint16 sequence) {
        acceptedAt = Clock::now();
        acceptedSequence = sequence;
    });
    for (auto _ : state) {
        std::vector<double> us;
        us.reserve(kCycles);
        for (int i = 0; i < kCycles; ++i) {
            const auto& pose = kPoses[static_cast<std::size_t>(i % 2)];
            const std::size_t first = traffic.size();
            // The bench is the link's only client: its own numbers, 1…65535.
            const quint16 sequence = static_cast<quint16>(i % 65535 + 1);
            const auto t0 = Clock::now();
            link.sendJointTarget({pose[0], pose[1], pose[2]}, Eigen::Vector3d::Zero(), sequence);
            // The FC16 of this target, then the first FC04 sent after it.
            std::size_t write = 0;
            std::size_t poll = 0;
            const bool ok = waitFor([&] {
                for (std::size_t n = first; n < traffic.size(); ++n) {
                    const TrafficEntry& e = traffic[n];
                    if (write == 0 && e.functionCode == 16 && e.ok &&
                        e.values.size() == regs::kHoldMoveBlockCount &&
                        e.values[regs::kHoldSequence] == sequence) {
                        write = n + 1;
                    } else if (write != 0 && n + 1 > write && e.functionCode == 4 && e.ok) {
                        poll = n + 1;
                        return acceptedSequence == sequence;
                    }
                }
                return false;
            });
            if (!ok) {
                state.SkipWithError("RobotLink cycle did not complete");
                break;
            }
            const double pollUs = traffic[poll - 1].roundTripMs * 1e3;
            const double writeUs =
                callerView ? micros(acceptedAt - t0) : traffic[write - 1].roundTripMs * 1e3;
            us.push_back(writeUs + pollUs);
        }
        report(state, std::move(us));
    }
}

void BM_JogLink(benchmark::State& state) {
    RobotLink link;
    // The link's default poll period (20 Hz): a jog competes with the feedback polls.
    link.connectTo(linkSettings(LinkSettings{}.pollIntervalMs));
    if (!waitFor([&] { return link.state() == LinkState::Connected; })) {
        state.SkipWithError("RobotLink cannot connect");
        return;
    }
    int base = 0; // a fresh range of targets per batch, so no value repeats
    for (auto _ : state) {
        g_server->takeObservations();
        std::map<float, Clock::time_point> sentAt;
        QTimer tick;
        tick.setTimerType(Qt::PreciseTimer);
        int sent = 0;
        QObject::connect(&tick, &QTimer::timeout, &link, [&] {
            if (sent >= kJogChanges) {
                tick.stop();
                return;
            }
            // θ1 steps by 0.01° inside the limits; every target is a distinct float.
            const float theta1 = 10.0f + 0.01f * static_cast<float>((base + sent) % 5000);
            sentAt[theta1] = Clock::now();
            link.sendJointTarget({theta1, 20.0, 30.0}, Eigen::Vector3d::Zero(),
                                 static_cast<quint16>((base + sent) % 65535 + 1));
            ++sent;
        });
        tick.start(kJogPeriodMs);
        // Every change sent, then a little time for the last one to land.
        if (!waitFor([&] { return sent >= kJogChanges; }, kJogChanges * kJogPeriodMs * 4)) {
            state.SkipWithError("jog ticks did not run");
            break;
        }
        const float last = 10.0f + 0.01f * static_cast<float>((base + sent - 1) % 5000);
        std::vector<ServerThread::Observation> seen;
        waitFor(
            [&] {
                for (const auto& o : g_server->takeObservations()) {
                    seen.push_back(o);
                }
                return !seen.empty() && seen.back().theta1 == last;
            },
            1000);
        base += kJogChanges;
        std::vector<double> us;
        for (const auto& o : seen) {
            const auto it = sentAt.find(o.theta1);
            if (it != sentAt.end()) {
                us.push_back(micros(o.at - it->second));
            }
        }
        state.counters["skipped"] =
            static_cast<double>(kJogChanges) - static_cast<double>(us.size());
        report(state, std::move(us));
    }
}

} // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
        return 1;
    }
    auto server = std::make_unique<ServerThread>();
    if (server->port() == 0) {
        std::fprintf(stderr, "error: the virtual robot cannot listen on 127.0.0.1\n");
        return 1;
    }
    g_server = server.get();
    benchmark::RegisterBenchmark("cycle/libmodbus", BM_CycleLibmodbus)
        ->Iterations(1)
        ->UseManualTime()
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark("cycle/link", BM_CycleLink, false)
        ->Iterations(1)
        ->UseManualTime()
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark("cycle/link_caller", BM_CycleLink, true)
        ->Iterations(1)
        ->UseManualTime()
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark("jog/link", BM_JogLink)
        ->Iterations(1)
        ->UseManualTime()
        ->Unit(benchmark::kMicrosecond);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    g_server = nullptr;
    server.reset();
    return 0;
}
