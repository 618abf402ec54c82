// deltalab_bench_sim: deltasim benchmarks (docs/benchmarks.md, "Virtual robot server").
//
// A write+poll cycle — FC16 of a target (holding 0–5), then FC01 of the reached coil — from
// one libmodbus client over 127.0.0.1, served by
//   * VirtualRobotServer (instant mode, in its own QThread, as the GUI embeds it), and
//   * a minimal libmodbus server (modbus_mapping + modbus_receive/modbus_reply in a thread),
// in the same run (cycle/deltasim, cycle/libmodbus_server). Reported: cycles/s (items_per_second
// counts Modbus requests), and the median and p99 latency of a cycle. Plus the model's 1 ms steps
// per second (model/steps).

#include <algorithm>
#include <arpa/inet.h>
#include <atomic>
#include <chrono>
#include <netinet/in.h>
#include <sys/socket.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include <QCoreApplication>
#include <QMetaObject>
#include <QThread>
#include <benchmark/benchmark.h>
#include <modbus.h>

#include <deltalab/core/register_map.h>
#include <deltalab/sim/robot_model.h>
#include <deltalab/sim/virtual_robot_server.h>

namespace {

namespace regs = deltalab::core::regs;

/// Runs write+poll cycles against 127.0.0.1:port and reports latency percentiles.
void runCycles(benchmark::State& state, std::uint16_t port) {
    modbus_t* ctx = modbus_new_tcp("127.0.0.1", port);
    if (ctx == nullptr || modbus_connect(ctx) != 0) {
        state.SkipWithError("cannot connect");
        return;
    }
    std::vector<double> latencyUs;
    latencyUs.reserve(1 << 16);
    float angle = 0;
    for (auto _ : state) {
        std::uint16_t words[6];
        for (int k = 0; k < 3; ++k) {
            const auto w = regs::encodeFloat(angle);
            words[2 * k] = w[0];
            words[2 * k + 1] = w[1];
        }
        angle = angle > 40 ? 0.f : angle + 1.f;
        const auto t0 = std::chrono::steady_clock::now();
        std::uint8_t reached = 0;
        if (modbus_write_registers(ctx, regs::kHoldTarget, 6, words) != 6 ||
            modbus_read_bits(ctx, regs::kCoilReached, 1, &reached) != 1) {
            state.SkipWithError("request failed");
            break;
        }
        latencyUs.push_back(
            std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0)
                .count());
    }
    modbus_close(ctx);
    modbus_free(ctx);
    if (latencyUs.empty()) {
        return;
    }
    std::sort(latencyUs.begin(), latencyUs.end());
    state.counters["median_us"] = latencyUs[latencyUs.size() / 2];
    state.counters["p99_us"] = latencyUs[latencyUs.size() * 99 / 100];
    state.counters["cycles_per_s"] =
        benchmark::Counter(static_cast<double>(latencyUs.size()), benchmark::Counter::kIsRate);
    state.SetItemsProcessed(static_cast<std::int64_t>(latencyUs.size()) * 2);
}

void BM_WritePollCycle_Deltasim(benchmark::State& state) {
    deltalab::sim::SimConfig config;
    config.timeFactor = 0; // instant: the cycle measures the server, not the physics
    auto* server = new deltalab::sim::VirtualRobotServer(config);
    QThread thread;
    server->moveToThread(&thread);
    thread.start();
    std::uint16_t port = 0;
    QMetaObject::invokeMethod(
        server,
        [&] {
            if (server->listen(QHostAddress(QHostAddress::LocalHost), 0)) {
                port = server->serverPort();
            }
        },
        Qt::BlockingQueuedConnection);
    if (port != 0) {
        runCycles(state, port);
    } else {
        state.SkipWithError("cannot listen");
    }
    QMetaObject::invokeMethod(
        server, [server] { delete server; }, Qt::BlockingQueuedConnection);
    thread.quit();
    thread.wait();
}
BENCHMARK(BM_WritePollCycle_Deltasim)->Name("cycle/deltasim")->UseRealTime()->MinTime(2.0);

void BM_WritePollCycle_MinimalLibmodbusServer(benchmark::State& state) {
    modbus_t* server = modbus_new_tcp("127.0.0.1", 0);
    modbus_mapping_t* map = modbus_mapping_new(32, 16, 202, 22);
    const int listenFd = modbus_tcp_listen(server, 1);
    sockaddr_in addr{};
    socklen_t len = sizeof addr;
    if (listenFd < 0 || ::getsockname(listenFd, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
        state.SkipWithError("cannot listen");
        return;
    }
    std::atomic<bool> stop{false};
    std::thread serving([&] {
        int fd = listenFd;
        if (modbus_tcp_accept(server, &fd) < 0) {
            return;
        }
        std::uint8_t query[MODBUS_TCP_MAX_ADU_LENGTH];
        while (!stop) {
            const int n = modbus_receive(server, query);
            if (n > 0) {
                modbus_reply(server, query, n, map);
            } else if (n < 0) {
                break; // the client closed
            }
        }
    });
    runCycles(state, ntohs(addr.sin_port));
    stop = true;
    serving.join();
    ::close(listenFd);
    modbus_mapping_free(map);
    modbus_close(server);
    modbus_free(server);
}
BENCHMARK(BM_WritePollCycle_MinimalLibmodbusServer)
    ->Name("cycle/libmodbus_server")
    ->UseRealTime()
    ->MinTime(2.0);

void BM_ModelSteps(benchmark::State& state) {
    deltalab::sim::RobotModel model;
    std::uint64_t n = 0;
    for (auto _ : state) {
        if (n % 3000 == 0) { // a new 3 s move every 3000 steps, so the arms are moving
            const double a = (n / 3000) % 2 == 0 ? 50.0 : 5.0;
            model.setTarget({a, 60.0 - a, a / 2});
        }
        model.step();
        ++n;
    }
    benchmark::DoNotOptimize(model.anglesDeg());
    state.SetItemsProcessed(static_cast<std::int64_t>(n));
    // Simulated seconds per second of CPU: steps/s ÷ 1000.
    state.counters["real_time_factor"] = benchmark::Counter(
        static_cast<double>(n) * deltalab::sim::RobotModel::kStepS, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ModelSteps)->Name("model/steps");

} // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
