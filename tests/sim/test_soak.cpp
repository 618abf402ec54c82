/// Soak: 30 clients on 127.0.0.1 poll one real `deltasim` process at 100 Hz each
/// while `deltactl replay` moves the robot through a point list — no error, no missed reply,
/// memory flat. Bounded in time and count: every poller sends a fixed number of requests on an
/// absolute 10 ms schedule, with a hard deadline.
///
/// The pollers are libmodbus clients (a peer nobody here wrote), one std::thread each, reading
/// the 22 input registers (angles, speeds, position, status) in one FC04. A late poll still
/// counts: only a missing reply, an error or an insane reply fails; nothing asserts speed.
/// deltasim's VmRSS is read from /proc/PID/status after a warm-up and at the end.
///
/// Environment (for a longer local soak, or a slower build):
///   DELTALAB_SOAK_SECONDS  polling time [s] (default 15 → 1500 polls per client at 100 Hz)
///   DELTALAB_SOAK_CLIENTS  polling clients (default 30)
///   DELTALAB_SOAK_RATE_HZ  polls per second per client (default 100)

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <gtest/gtest.h>
#include <modbus.h>

#include <deltalab/core/delta_geometry.h>
#include <deltalab/core/delta_kinematics.h>
#include <deltalab/core/register_map.h>

#include "peer_process.h"

namespace {

namespace regs = deltalab::core::regs;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

/// A positive whole number from the environment, or the fallback.
int envInt(const char* name, int fallback) {
    const char* text = std::getenv(name);
    if (!text || !*text) {
        return fallback;
    }
    char* end = nullptr;
    const long v = std::strtol(text, &end, 10);
    return (*end == '\0' && v > 0 && v <= 100000) ? static_cast<int>(v) : fallback;
}

struct ModbusFree {
    void operator()(modbus_t* ctx) const {
        modbus_close(ctx);
        modbus_free(ctx);
    }
};
using Modbus = std::unique_ptr<modbus_t, ModbusFree>;

Modbus connectModbus(std::uint16_t port, std::chrono::milliseconds responseTimeout) {
    Modbus ctx(modbus_new_tcp("127.0.0.1", port));
    if (!ctx) {
        return nullptr;
    }
    const auto ms = responseTimeout.count();
    modbus_set_response_timeout(ctx.get(), static_cast<std::uint32_t>(ms / 1000),
                                static_cast<std::uint32_t>((ms % 1000) * 1000));
    if (modbus_set_slave(ctx.get(), regs::kDefaultUnitId) != 0 || modbus_connect(ctx.get()) != 0) {
        return nullptr;
    }
    return ctx;
}

float floatAt(const std::array<std::uint16_t, regs::kInputCount>& r, int address) {
    const auto a = static_cast<std::size_t>(address);
    return regs::decodeFloat(r[a], r[a + 1]);
}

/// Why one input-register image is not something the robot can report; empty when it is sane.
/// A torn image (angles from one step, position from another) fails the FK check.
std::string insaneReason(const std::array<std::uint16_t, regs::kInputCount>& r,
                         const deltalab::core::DeltaKinematics& kin, bool* moving) {
    std::array<double, 3> angle{};
    for (int k = 0; k < 3; ++k) {
        angle[static_cast<std::size_t>(k)] = floatAt(r, regs::kInputAngles + 2 * k);
        const double speed = floatAt(r, regs::kInputSpeeds + 2 * k);
        const double a = angle[static_cast<std::size_t>(k)];
        // The lab robot's limits are −20…89°; its default speed is 40 deg/s.
        if (!std::isfinite(a) || a < -21.0 || a > 90.0) {
            return "angle " + std::to_string(k + 1) + " = " + std::to_string(a);
        }
        if (!std::isfinite(speed) || std::abs(speed) > 400.0) {
            return "speed " + std::to_string(k + 1) + " = " + std::to_string(speed);
        }
    }
    const deltalab::core::Position xyz(floatAt(r, regs::kInputPosition),
                                       floatAt(r, regs::kInputPosition + 2),
                                       floatAt(r, regs::kInputPosition + 4));
    if (!xyz.allFinite() || xyz.z() >= 0) {
        return "position z = " + std::to_string(xyz.z());
    }
    const auto fk = kin.forward(deltalab::core::JointAngles(angle[0], angle[1], angle[2]));
    // Floats hold the angles to ~1e-5 deg, i.e. ~1e-4 mm at the effector.
    if (!fk.ok() || (fk.position - xyz).norm() > 0.05) {
        return "position is not FK(angles): off by " +
               std::to_string(fk.ok() ? (fk.position - xyz).norm() : -1.0) + " mm";
    }
    const std::uint16_t status = r[regs::kInputStatus];
    const unsigned known = regs::kStatusMoving | regs::kStatusReached | regs::kStatusFault |
                           regs::kStatusEffectorOn | regs::kStatusSensor;
    if ((status & ~known) != 0 || (status & regs::kStatusFault) != 0) {
        return "status bits " + std::to_string(status);
    }
    // "reached" means settled on the target, so it never comes with "moving".
    if ((status & regs::kStatusMoving) && (status & regs::kStatusReached)) {
        return "moving and reached at once";
    }
    if (r[regs::kInputReason] != 0) {
        return "reject reason " + std::to_string(r[regs::kInputReason]);
    }
    if (r[regs::kInputMapVersion] != regs::kMapVersion) {
        return "map version " + std::to_string(r[regs::kInputMapVersion]);
    }
    *moving = (status & regs::kStatusMoving) != 0;
    return {};
}

/// What one polling client did.
struct PollerResult {
    int requests = 0;
    int replies = 0;
    int errors = 0;     ///< libmodbus reported a failure (timeout, exception, short frame)
    int insane = 0;     ///< a reply arrived but could not be the robot's state
    int movingSeen = 0; ///< replies with the moving bit: the replay was under way
    int late = 0;       ///< polls sent more than one period after their slot
    double maxReplyMs = 0;
    std::string firstProblem;
};

/// The pollers' finish line: each reports when its polls are done, then keeps its connection
/// open until released, so the last RSS sample still sees every client connected.
class Gate {
public:
    explicit Gate(int clients)
        : m_running(clients) {}
    void finish() {
        const std::lock_guard<std::mutex> lock(m_mutex);
        --m_running;
        m_changed.notify_all();
    }
    bool anyRunning() {
        const std::lock_guard<std::mutex> lock(m_mutex);
        return m_running > 0;
    }
    void waitAllFinished() {
        std::unique_lock<std::mutex> lock(m_mutex);
        m_changed.wait(lock, [this] { return m_running == 0; });
    }
    void release() {
        const std::lock_guard<std::mutex> lock(m_mutex);
        m_released = true;
        m_changed.notify_all();
    }
    void waitReleased() {
        std::unique_lock<std::mutex> lock(m_mutex);
        m_changed.wait(lock, [this] { return m_released; });
    }

private:
    std::mutex m_mutex;
    std::condition_variable m_changed;
    int m_running;
    bool m_released = false;
};

/// Releases and joins the pollers however the test leaves (an ASSERT returns early).
struct JoinPollers {
    Gate& gate;
    std::vector<std::thread>& threads;
    ~JoinPollers() {
        gate.release();
        for (std::thread& t : threads) {
            if (t.joinable()) {
                t.join();
            }
        }
    }
};

/// Polls input 0–21 `polls` times, slot i at start + phase + i·period; stops at `deadline`.
/// Then reports to `gate` and holds the connection until the gate is released.
PollerResult poll(std::uint16_t port, int polls, Clock::duration period, Clock::time_point start,
                  Clock::time_point deadline, Gate& gate) {
    PollerResult result;
    const deltalab::core::DeltaKinematics kin(deltalab::core::DeltaGeometry::labRobot());
    const Modbus ctx = connectModbus(port, 5s);
    if (!ctx) {
        result.firstProblem = std::string("connect: ") + modbus_strerror(errno);
        gate.finish();
        return result;
    }
    std::array<std::uint16_t, regs::kInputCount> image{};
    for (int i = 0; i < polls; ++i) {
        const Clock::time_point slot = start + i * period;
        std::this_thread::sleep_until(slot); // the 100 Hz schedule, not a wait for a condition
        const Clock::time_point sent = Clock::now();
        if (sent > deadline) {
            result.firstProblem = result.firstProblem.empty()
                                      ? "hard deadline passed after " + std::to_string(i) + " polls"
                                      : result.firstProblem;
            break;
        }
        result.late += (sent - slot > period) ? 1 : 0;
        ++result.requests;
        const int n = modbus_read_input_registers(ctx.get(), regs::kInputAngles, regs::kInputCount,
                                                  image.data());
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - sent).count();
        if (n != regs::kInputCount) {
            ++result.errors;
            if (result.firstProblem.empty()) {
                result.firstProblem = "poll " + std::to_string(i) + ": " +
                                      (n < 0 ? modbus_strerror(errno) : "short reply");
            }
            continue;
        }
        ++result.replies;
        result.maxReplyMs = std::max(result.maxReplyMs, ms);
        bool moving = false;
        const std::string why = insaneReason(image, kin, &moving);
        if (!why.empty()) {
            ++result.insane;
            if (result.firstProblem.empty()) {
                result.firstProblem = "poll " + std::to_string(i) + ": " + why;
            }
        }
        result.movingSeen += moving ? 1 : 0;
    }
    gate.finish();
    gate.waitReleased();
    return result;
}

/// Points for the replay: a closed loop of joint angles, 10…60° on each joint (inside the lab
/// robot's −20…89° and reachable), about 5° per joint between neighbours.
QByteArray replayCsv(int points) {
    QByteArray csv = "point,a1,a2,a3,v1,v2,v3\n";
    constexpr double kTwoPi = 6.283185307179586;
    for (int i = 0; i < points; ++i) {
        csv += "P" + QByteArray::number(i + 1);
        for (int k = 0; k < 3; ++k) {
            const double phase = kTwoPi * (static_cast<double>(i) / points + k / 3.0);
            csv += "," + QByteArray::number(35.0 + 25.0 * std::sin(phase), 'f', 3);
        }
        csv += ",0,0,0\n";
    }
    return csv;
}

TEST(SimSoak, ThirtyClientsAt100HzWhileReplayingNoMissedReplyAndFlatMemory) {
    const int seconds = envInt("DELTALAB_SOAK_SECONDS", 15);
    const int clients = envInt("DELTALAB_SOAK_CLIENTS", 30);
    const int rateHz = envInt("DELTALAB_SOAK_RATE_HZ", 100);
    const int polls = seconds * rateHz;
    const auto period = std::chrono::duration_cast<Clock::duration>(1s) / rateHz;
    constexpr int kReplayPoints = 30;
    std::cout << "soak: " << clients << " clients x " << rateHz << " Hz x " << polls << " polls ("
              << seconds << " s), replaying " << kReplayPoints << " points\n";

    // The robot: real dynamics at twice real time, so the replay moves; room for every client,
    // the replay's connection and the ones still lingering from the previous replay.
    QProcess sim;
    sim.setProcessChannelMode(QProcess::MergedChannels);
    sim.setProcessEnvironment(deltalab::test::memoryMeasuredEnvironment());
    sim.start(QStringLiteral(DELTALAB_DELTASIM_PATH),
              {QStringLiteral("--port"), QStringLiteral("0"), QStringLiteral("--speed"),
               QStringLiteral("2"), QStringLiteral("--max-connections"),
               QString::number(clients + 16)});
    ASSERT_TRUE(sim.waitForStarted(5000)) << sim.errorString().toStdString();
    QString simLog;
    std::uint16_t port = 0;
    static const QRegularExpression kListening(QStringLiteral("listening on [0-9.]+:(\\d+)"));
    const Clock::time_point listenDeadline = Clock::now() + 20s;
    // A sanitized start on a loaded machine may stay silent past one wait: only an exit stops.
    while (port == 0 && Clock::now() < listenDeadline && sim.state() != QProcess::NotRunning) {
        sim.waitForReadyRead(1000);
        simLog += QString::fromLocal8Bit(sim.readAll());
        const auto match = kListening.match(simLog);
        if (match.hasMatch()) {
            port = static_cast<std::uint16_t>(match.captured(1).toUInt());
        }
    }
    ASSERT_NE(port, 0) << "deltasim did not say it listens: " << simLog.toStdString();
    const qint64 pid = sim.processId();

    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString csvPath = dir.filePath(QStringLiteral("soak_points.csv"));
    {
        QFile csv(csvPath);
        ASSERT_TRUE(csv.open(QIODevice::WriteOnly));
        csv.write(replayCsv(kReplayPoints));
    }

    // Pollers: independent phases (client c starts c/clients of a period later), one schedule.
    // The hard deadline leaves room for a build several times slower (ASan) to catch up.
    const Clock::time_point start = Clock::now() + 500ms;
    const Clock::time_point deadline = start + 3 * std::chrono::seconds(seconds) + 30s;
    std::vector<PollerResult> results(static_cast<std::size_t>(clients));
    Gate gate(clients);
    std::vector<std::thread> threads;
    const JoinPollers joinPollers{gate, threads};
    for (int c = 0; c < clients; ++c) {
        threads.emplace_back([&, c] {
            results[static_cast<std::size_t>(c)] =
                poll(port, polls, period, start + c * period / clients, deadline, gate);
        });
    }

    // Meanwhile: replays one after another for as long as the pollers run (at least one), and
    // deltasim's RSS once a second. The first sample counts after a 2 s warm-up, when every
    // connection is open and the allocator has seen the steady request pattern.
    std::this_thread::sleep_until(start);
    const Clock::time_point warmedUp = start + 2s;
    std::vector<std::pair<double, long>> rss; // [s since start], [KiB]
    std::optional<long> baseline;
    int replays = 0;
    int linkInterruptions = 0; // the replay's link dropped and came back (tolerated, printed)
    std::vector<std::string> replayFailures;
    Clock::time_point nextSample = warmedUp;
    const auto sampleIfDue = [&] {
        if (Clock::now() >= nextSample) {
            if (const std::optional<long> kib = deltalab::test::residentKiB(pid)) {
                rss.emplace_back(std::chrono::duration<double>(Clock::now() - start).count(), *kib);
                baseline = baseline ? baseline : kib;
            }
            nextSample += 1s;
        }
    };
    const QStringList replayArgs = {QStringLiteral("replay"),    csvPath,
                                    QStringLiteral("--host"),    QStringLiteral("127.0.0.1"),
                                    QStringLiteral("--port"),    QString::number(port),
                                    QStringLiteral("--timeout"), QStringLiteral("20")};
    while (gate.anyRunning() || replays == 0) {
        QProcess replay;
        replay.start(QStringLiteral(DELTALAB_DELTACTL_PATH), replayArgs);
        if (!replay.waitForStarted(5000)) {
            replayFailures.push_back("deltactl did not start: " +
                                     replay.errorString().toStdString());
            break;
        }
        ++replays;
        const Clock::time_point replayDeadline = Clock::now() + 120s;
        bool finished = false;
        while (!finished && Clock::now() < replayDeadline) {
            const auto wait = std::max<Clock::duration>(nextSample - Clock::now(), 1ms);
            finished = replay.waitForFinished(static_cast<int>(
                std::chrono::duration_cast<std::chrono::milliseconds>(wait).count()));
            sampleIfDue();
        }
        if (!finished) {
            replay.kill();
            replay.waitForFinished(5000);
        }
        const QString out = QString::fromUtf8(replay.readAllStandardOutput());
        linkInterruptions +=
            static_cast<int>((QLatin1Char('\n') + out).count(QStringLiteral("\nlink ")));
        const QString err = QString::fromUtf8(replay.readAllStandardError());
        const QString last = QStringLiteral("row %1 of %1 reached").arg(kReplayPoints);
        if (!finished || replay.exitStatus() != QProcess::NormalExit || replay.exitCode() != 0 ||
            out.count(QStringLiteral(" reached")) != kReplayPoints ||
            !out.trimmed().endsWith(last)) {
            replayFailures.push_back("replay " + std::to_string(replays) + " exit " +
                                     std::to_string(replay.exitCode()) + ": " + out.toStdString() +
                                     err.toStdString());
            break;
        }
    }
    // After a failed replay the pollers go on, and so do the samples (the report shows them).
    while (gate.anyRunning()) {
        std::this_thread::sleep_until(nextSample);
        sampleIfDue();
    }
    // The last sample with every poller done but still connected, as at the first one.
    gate.waitAllFinished();
    const std::optional<long> endRss = deltalab::test::residentKiB(pid);
    if (endRss) {
        rss.emplace_back(std::chrono::duration<double>(Clock::now() - start).count(), *endRss);
    }

    // Still alive and answering a fresh connection, settled on the list's last point. Not fatal
    // here: the per-client counts below say more about what went wrong.
    EXPECT_EQ(sim.state(), QProcess::Running) << sim.readAll().toStdString();
    if (const Modbus check = connectModbus(port, 5s)) {
        std::array<std::uint16_t, regs::kInputCount> image{};
        const int n = modbus_read_input_registers(check.get(), regs::kInputAngles,
                                                  regs::kInputCount, image.data());
        EXPECT_EQ(n, regs::kInputCount)
            << "a fresh client after the soak: " << modbus_strerror(errno);
        if (n == regs::kInputCount) {
            EXPECT_EQ(image[regs::kInputMapVersion], regs::kMapVersion);
            EXPECT_TRUE(image[regs::kInputStatus] & regs::kStatusReached);
        }
    } else {
        ADD_FAILURE() << "deltasim refuses a new client after the soak: " << modbus_strerror(errno);
    }
    gate.release();
    for (std::thread& t : threads) {
        t.join();
    }

    long requests = 0;
    long replies = 0;
    long moving = 0;
    long late = 0;
    double maxReplyMs = 0;
    for (int c = 0; c < clients; ++c) {
        const PollerResult& r = results[static_cast<std::size_t>(c)];
        SCOPED_TRACE("client " + std::to_string(c) + ": " + r.firstProblem);
        EXPECT_EQ(r.requests, polls) << "every poll sent before the hard deadline";
        EXPECT_EQ(r.replies, r.requests) << "no missed reply";
        EXPECT_EQ(r.errors, 0);
        EXPECT_EQ(r.insane, 0);
        requests += r.requests;
        replies += r.replies;
        moving += r.movingSeen;
        late += r.late;
        maxReplyMs = std::max(maxReplyMs, r.maxReplyMs);
    }
    std::cout << "soak: " << requests << " requests, " << replies << " replies, " << late
              << " late polls, slowest reply " << maxReplyMs << " ms, " << moving
              << " replies while moving, " << replays << " replays of " << kReplayPoints
              << " points (" << linkInterruptions
              << " link interruptions)\nsoak: deltasim VmRSS [KiB]:";
    // One sample a second; a long soak prints about 20 of them, always the first and the last.
    const std::size_t every = std::max<std::size_t>(1, rss.size() / 20);
    long peak = 0;
    for (std::size_t i = 0; i < rss.size(); ++i) {
        peak = std::max(peak, rss[i].second);
        if (i % every == 0 || i + 1 == rss.size()) {
            std::cout << " " << std::fixed << std::setprecision(1) << rss[i].first
                      << "s=" << rss[i].second;
        }
    }
    std::cout << " (peak " << peak << ")" << std::endl;
    EXPECT_TRUE(replayFailures.empty()) << replayFailures.front();
    EXPECT_GT(moving, 0) << "the pollers never saw the robot move: the replay did not overlap";

    // Memory flat: every connection is open at the first sample and still open at the last, so
    // a request allocates and frees the same blocks and the heap stops growing after the warm-up.
    // Measured growth over the default 45 000 requests: 0-4 KiB of 12.6 MiB (RelWithDebInfo).
    // 1 MiB (8 % of that RSS) is far above that noise and below what leaking one heap block per
    // request would leave (glibc's smallest chunk is 32 B: 1.4 MiB). Under ASan the sanitizer's
    // own bookkeeping grows by about 30 B a request (1.3 MiB of 30 MiB, with the heap flat:
    // LeakSanitizer checks it at the exit below), so there the bound only catches gross growth.
    ASSERT_TRUE(baseline && endRss) << "no RSS samples of deltasim (pid " << pid << ")";
    constexpr long kMaxGrowthKiB = deltalab::test::kAddressSanitizer ? 8 * 1024 : 1024;
    EXPECT_LE(*endRss - *baseline, kMaxGrowthKiB)
        << "deltasim grew from " << *baseline << " KiB to " << *endRss << " KiB";

    // A clean stop: SIGTERM quits its event loop (under ASan, LeakSanitizer checks the exit).
    sim.terminate();
    ASSERT_TRUE(sim.waitForFinished(20000));
    EXPECT_EQ(sim.exitStatus(), QProcess::NormalExit);
    EXPECT_EQ(sim.exitCode(), 0) << sim.readAll().toStdString();
}

} // namespace
