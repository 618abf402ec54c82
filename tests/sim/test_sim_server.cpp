// VirtualRobotServer over real sockets on 127.0.0.1, with libmodbus as the client: embedding
// in a thread, many clients, malformed frames, the connection cap, the idle timeout, the
// read-only observer port, injected faults, and the stream limits (frame age, silent sockets,
// back-pressure on a client that does not read).

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <fcntl.h>
#include <functional>
#include <poll.h>
#include <sys/socket.h>
#include <thread>
#include <unistd.h>

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QThread>
#include <gtest/gtest.h>

#include <deltalab/core/register_map.h>

#include "qt_gtest.h"
#include "server_fixture.h"

namespace {

namespace regs = deltalab::core::regs;
using deltalab::sim::SimConfig;
using deltalab::sim::VirtualRobotServer;
using namespace deltalab::test;

TEST(SimServer, StartsInItsOwnThreadOnAFreePortAndReportsIt) {
    SimConfig config = testConfig();
    auto* server = new VirtualRobotServer(config);
    QThread thread;
    server->moveToThread(&thread);
    QSignalSpy listening(server, &VirtualRobotServer::listening);
    QObject::connect(&thread, &QThread::started, server, &VirtualRobotServer::start);
    QObject::connect(&thread, &QThread::finished, server, &QObject::deleteLater);
    thread.start();
    // The server emits from its own thread, so the spy may have recorded `listening` before
    // the test gets here; QSignalSpy::wait() would then wait for a second one that never comes.
    ASSERT_EVENTUALLY(listening.count() > 0, 5000);
    const auto port = listening.at(0).at(1).value<quint16>();
    EXPECT_NE(port, 0);
    EXPECT_EQ(listening.at(0).at(0).value<QHostAddress>(), QHostAddress(QHostAddress::LocalHost));
    auto client = connectClient(port);
    ASSERT_TRUE(client);
    EXPECT_EQ(readInput(client.get(), regs::kInputMapVersion), regs::kMapVersion);
    client.reset();
    QMetaObject::invokeMethod(server, &VirtualRobotServer::stop, Qt::BlockingQueuedConnection);
    thread.quit();
    thread.wait();
}

TEST(SimServer, RealTimeMoveIsReachedAfterThePhysicsSettles) {
    SimConfig config = testConfig();
    config.timeFactor = 10; // ten simulated seconds per second
    ServerThread server(config);
    auto client = connectClient(server.port());
    ASSERT_TRUE(client);
    const auto start = std::chrono::steady_clock::now();
    ASSERT_TRUE(writeTarget(client.get(), 40, 20, 10));
    std::uint8_t reached = 1;
    ASSERT_EQ(modbus_read_bits(client.get(), regs::kCoilReached, 1, &reached), 1);
    EXPECT_EQ(reached, 0) << "the first read after the ack is never stale";
    const auto deadline = start + std::chrono::seconds(10);
    while (reached == 0 && std::chrono::steady_clock::now() < deadline) {
        ASSERT_EQ(modbus_read_bits(client.get(), regs::kCoilReached, 1, &reached), 1);
    }
    ASSERT_EQ(reached, 1);
    const double wallS =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // 40° at 40°/s with 400°/s² takes 1.1 simulated seconds: ≥ 0.11 s of wall time at ×10.
    EXPECT_GE(wallS, 0.1);
    std::uint16_t angles[6];
    ASSERT_EQ(modbus_read_input_registers(client.get(), regs::kInputAngles, 6, angles), 6);
    EXPECT_NEAR(getFloatAbcd(angles), 40.0, 0.05);
    EXPECT_NEAR(getFloatAbcd(angles + 2), 20.0, 0.05);
    EXPECT_NEAR(getFloatAbcd(angles + 4), 10.0, 0.05);
}

TEST(SimServer, HoldCoilStopsARealTimeMoveWithinTheBrakingDistance) {
    SimConfig config = testConfig();
    config.timeFactor = 2;
    ServerThread server(config);
    auto client = connectClient(server.port());
    ASSERT_TRUE(client);
    ASSERT_TRUE(writeTarget(client.get(), 60, 60, 60)); // 1.6 simulated seconds
    std::uint16_t angles[6];
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    float before = 0;
    while (before < 20 && std::chrono::steady_clock::now() < deadline) {
        ASSERT_EQ(modbus_read_input_registers(client.get(), regs::kInputAngles, 6, angles), 6);
        before = getFloatAbcd(angles);
    }
    ASSERT_GE(before, 20.f);
    ASSERT_LT(before, 40.f) << "mid-move, at its 40 °/s";
    ASSERT_EQ(modbus_write_bit(client.get(), regs::kCoilHold, 1), 1);
    // Until it stands still, and a while after: never "reached".
    bool everReached = false;
    int still = 0;
    while (still < 50 && std::chrono::steady_clock::now() < deadline) {
        std::uint8_t coils[11];
        ASSERT_EQ(modbus_read_bits(client.get(), 0, 11, coils), 11);
        everReached = everReached || coils[regs::kCoilReached] != 0;
        EXPECT_EQ(coils[regs::kCoilHold], 1);
        const int status = readInput(client.get(), regs::kInputStatus);
        ASSERT_NE(status & regs::kStatusHeld, 0);
        still = (status & regs::kStatusMoving) != 0 ? 0 : still + 1;
    }
    ASSERT_EQ(still, 50) << "it did not come to rest";
    EXPECT_FALSE(everReached);
    ASSERT_EQ(modbus_read_input_registers(client.get(), regs::kInputAngles, 6, angles), 6);
    const float travelled = getFloatAbcd(angles) - before;
    // 40 °/s braking at 400 °/s² covers 2°; add the arm's lag behind its setpoint and what it
    // moved while the write was on its way.
    EXPECT_GT(travelled, 0.f);
    EXPECT_LT(travelled, 2.5f);
    EXPECT_NEAR(getFloatAbcd(angles + 2), getFloatAbcd(angles), 0.05) << "on the path";
    // A new target ends the hold and is reached.
    ASSERT_TRUE(writeTarget(client.get(), 10, 10, 10));
    EXPECT_EQ(readInput(client.get(), regs::kInputStatus) & regs::kStatusHeld, 0);
}

TEST(SimServer, LibmodbusSeesExceptions01_02_03) {
    ServerThread server;
    auto client = connectClient(server.port());
    ASSERT_TRUE(client);
    // 01: FC08 diagnostics, sent raw.
    const std::uint8_t diag[] = {1, 0x08, 0x00, 0x00, 0x12, 0x34};
    ASSERT_GT(modbus_send_raw_request(client.get(), diag, sizeof diag), 0);
    std::uint8_t rsp[MODBUS_TCP_MAX_ADU_LENGTH];
    ASSERT_EQ(modbus_receive_confirmation(client.get(), rsp), 9);
    EXPECT_EQ(rsp[7], 0x88);
    EXPECT_EQ(rsp[8], 0x01);
    // 02: the gap between the move block and the parameters.
    std::uint16_t regsBuf[2];
    EXPECT_EQ(modbus_read_registers(client.get(), 50, 2, regsBuf), -1);
    EXPECT_EQ(errno, EMBXILADD);
    // 03: a NaN target; the reason is in input 19.
    EXPECT_FALSE(writeTarget(client.get(), 10, std::nanf(""), 10));
    EXPECT_EQ(errno, EMBXILVAL);
    EXPECT_EQ(readInput(client.get(), regs::kInputReason),
              static_cast<int>(regs::RejectReason::NonFinite));
    // 02: the read-only reached coil.
    EXPECT_EQ(modbus_write_bit(client.get(), regs::kCoilReached, 1), -1);
    EXPECT_EQ(errno, EMBXILADD);
}

TEST(SimServer, ServesManyClientsAtOnce) {
    ServerThread server;
    constexpr int kClients = 8;
    constexpr int kRounds = 50;
    std::atomic<int> good{0};
    std::vector<std::thread> clients;
    for (int i = 0; i < kClients; ++i) {
        clients.emplace_back([&, i] {
            auto c = connectClient(server.port());
            if (!c) {
                return;
            }
            for (int r = 0; r < kRounds; ++r) {
                const bool on = (r % 2) == 0;
                std::uint8_t back = 0;
                const int coil = regs::kCoilDigitalOutputs + i;
                if (modbus_write_bit(c.get(), coil, on) == 1 &&
                    modbus_read_bits(c.get(), coil, 1, &back) == 1 && back == (on ? 1 : 0)) {
                    ++good;
                }
            }
        });
    }
    for (auto& t : clients) {
        t.join();
    }
    EXPECT_EQ(good.load(), kClients * kRounds);
}

// ---- malformed frames ----

struct Malformed {
    const char* name;
    std::vector<std::uint8_t> bytes;
};

class SimServerMalformed : public ::testing::TestWithParam<Malformed> {};

TEST_P(SimServerMalformed, ClosesThatConnectionAndKeepsServingOthers) {
    SimConfig config = testConfig();
    config.frameTimeoutMs = 300; // for the truncated frame
    ServerThread server(config);
    auto bystander = connectClient(server.port());
    ASSERT_TRUE(bystander);
    ASSERT_EQ(readInput(bystander.get(), regs::kInputMapVersion), regs::kMapVersion);

    const int fd = rawConnect(server.port());
    ASSERT_GE(fd, 0);
    ASSERT_TRUE(rawSend(fd, GetParam().bytes));
    EXPECT_TRUE(closedByPeer(fd, 3000)) << "the server must close a garbled connection";
    ::close(fd);

    EXPECT_EQ(readInput(bystander.get(), regs::kInputMapVersion), regs::kMapVersion)
        << "the other client is still served";
    auto newcomer = connectClient(server.port());
    ASSERT_TRUE(newcomer);
    EXPECT_EQ(readInput(newcomer.get(), regs::kInputMapVersion), regs::kMapVersion);
}

std::vector<std::uint8_t> oversized() {
    std::vector<std::uint8_t> b{0, 1, 0, 0, 0x01, 0x2C, 1, 0x03}; // length 300
    b.resize(306, 0);
    return b;
}

INSTANTIATE_TEST_SUITE_P(
    Frames, SimServerMalformed,
    ::testing::Values(Malformed{"LengthZero", {0, 1, 0, 0, 0, 0}},
                      Malformed{"ProtocolIdNotZero", {0, 1, 0, 7, 0, 6, 1, 3, 0, 0, 0, 1}},
                      Malformed{"Oversized", oversized()},
                      Malformed{"Truncated", {0, 1, 0, 0, 0, 6, 1, 3, 0}},
                      Malformed{"TextNotModbus", {'G', 'E', 'T', ' ', '/', ' ', 'H', 'T'}}),
    [](const ::testing::TestParamInfo<Malformed>& p) { return p.param.name; });

// ---- the connection cap and injected faults ----

TEST(SimServer, RefusesConnectionsBeyondTheCap) {
    SimConfig config = testConfig();
    config.maxConnections = 2;
    ServerThread server(config);
    auto a = connectClient(server.port());
    auto b = connectClient(server.port());
    ASSERT_TRUE(a && b);
    ASSERT_EQ(readInput(a.get(), regs::kInputMapVersion), regs::kMapVersion);
    ASSERT_EQ(readInput(b.get(), regs::kInputMapVersion), regs::kMapVersion);
    const int third = rawConnect(server.port());
    ASSERT_GE(third, 0);
    EXPECT_TRUE(closedByPeer(third, 3000));
    ::close(third);
    EXPECT_EQ(readInput(a.get(), regs::kInputMapVersion), regs::kMapVersion);
}

TEST(SimServer, DropsTheConnectionAfterNRequests) {
    SimConfig config = testConfig();
    config.transport.dropAfterRequests = 3;
    ServerThread server(config);
    auto client = connectClient(server.port(), 1000);
    ASSERT_TRUE(client);
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(readInput(client.get(), regs::kInputMapVersion), regs::kMapVersion) << i;
    }
    EXPECT_EQ(readInput(client.get(), regs::kInputMapVersion), -1) << "request 4 is dropped";
    std::uint16_t shown = 0;
    auto fresh = connectClient(server.port());
    ASSERT_TRUE(fresh);
    ASSERT_EQ(modbus_read_registers(fresh.get(), regs::kParFaultDropAfter, 1, &shown), 1);
    EXPECT_EQ(shown, 3) << "the fault is readable in the parameter block";
}

TEST(SimServer, DelaysEveryReply) {
    SimConfig config = testConfig();
    config.transport.replyDelayMs = 150;
    ServerThread server(config);
    auto client = connectClient(server.port());
    ASSERT_TRUE(client);
    const auto start = std::chrono::steady_clock::now();
    std::uint16_t shown = 0;
    ASSERT_EQ(modbus_read_registers(client.get(), regs::kParFaultDelayMs, 1, &shown), 1);
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                        std::chrono::steady_clock::now() - start)
                        .count();
    EXPECT_EQ(shown, 150);
    EXPECT_GE(ms, 150);
}

TEST(SimServer, AnswersTheConfiguredFractionWithAnException) {
    SimConfig config = testConfig();
    config.transport.exceptionFraction = 0.5;
    config.transport.exceptionCode = 0x06; // server busy
    ServerThread server(config);
    auto client = connectClient(server.port());
    ASSERT_TRUE(client);
    int busy = 0;
    int other = 0;
    constexpr int kRequests = 200;
    for (int i = 0; i < kRequests; ++i) {
        std::uint16_t v = 0;
        if (modbus_read_input_registers(client.get(), regs::kInputMapVersion, 1, &v) != 1) {
            (errno == EMBXSBUSY ? busy : other)++;
        }
    }
    EXPECT_EQ(other, 0);
    EXPECT_GT(busy, kRequests * 3 / 10);
    EXPECT_LT(busy, kRequests * 7 / 10);
}

TEST(SimServer, StalledMotorFaultKeepsThatJointStillEvenInInstantMode) {
    SimConfig config = testConfig();
    config.robot.faults.stalledJoint = 1;
    ServerThread server(config);
    auto client = connectClient(server.port());
    ASSERT_TRUE(client);
    ASSERT_TRUE(writeTarget(client.get(), 30, 30, 30));
    std::uint16_t angles[6];
    ASSERT_EQ(modbus_read_input_registers(client.get(), regs::kInputAngles, 6, angles), 6);
    EXPECT_NEAR(getFloatAbcd(angles), 0.0, 1e-6);
    EXPECT_NEAR(getFloatAbcd(angles + 2), 30.0, 1e-4);
    std::uint8_t reached = 1;
    ASSERT_EQ(modbus_read_bits(client.get(), regs::kCoilReached, 1, &reached), 1);
    EXPECT_EQ(reached, 0);
}

} // namespace

namespace {

// ---- the idle timeout ----

/// A libmodbus client reading the map version over and over, in a thread of its own until
/// destroyed (libmodbus blocks, so the test's thread stays free to run the server's loop).
class Poller {
public:
    explicit Poller(std::uint16_t port)
        : m_thread([this, port] {
            auto client = connectClient(port);
            while (!m_stop) {
                std::uint16_t v = 0;
                const bool ok =
                    client &&
                    modbus_read_input_registers(client.get(), regs::kInputMapVersion, 1, &v) == 1 &&
                    v == regs::kMapVersion;
                (ok ? m_good : m_bad)++;
            }
        }) {}
    ~Poller() {
        m_stop = true;
        m_thread.join();
    }
    int good() const { return m_good; }
    int bad() const { return m_bad; }

private:
    std::atomic<bool> m_stop{false};
    std::atomic<int> m_good{0};
    std::atomic<int> m_bad{0};
    std::thread m_thread;
};

TEST(SimServer, IdleTimeoutClosesAnIdleClientButNotOneThatKeepsPolling) {
    SimConfig config = testConfig();
    config.idleTimeoutMs = 300;
    // In this thread, so that the spy sees the reason; the event loop runs in the waits below.
    VirtualRobotServer server(config);
    ASSERT_TRUE(server.listen(QHostAddress(QHostAddress::LocalHost), 0));
    const std::uint16_t port = server.serverPort();
    QSignalSpy closed(&server, &VirtualRobotServer::clientDisconnected);
    QElapsedTimer sinceConnect;
    sinceConnect.start();
    const int idle = rawConnect(port);
    ASSERT_GE(idle, 0);
    Poller poller(port);

    ASSERT_EVENTUALLY(closed.count() >= 1, 5000);
    EXPECT_GE(sinceConnect.elapsed(), 250) << "not before the timeout";
    EXPECT_EQ(closed.at(0).at(1).toString(), QString("idle for 300 ms"));
    EXPECT_TRUE(closedByPeer(idle, 1000)) << "the idle socket sees the close";
    ::close(idle);
    // Three more timeouts' worth of polling: the poller is never idle, so never closed.
    QElapsedTimer polling;
    polling.start();
    ASSERT_EVENTUALLY(polling.elapsed() >= 900, 3000);
    EXPECT_EQ(closed.count(), 1) << closed.at(closed.count() - 1).at(1).toString().toStdString();
    EXPECT_EQ(server.connectionCount(), 1);
    EXPECT_EQ(poller.bad(), 0);
    EXPECT_GT(poller.good(), 10);
}

// ---- the read-only observer port ----

SimConfig observedConfig() {
    SimConfig config = testConfig();
    config.observerPort = 0; // ServerThread picks a free one
    return config;
}

TEST(SimServerObserver, SeesTheSameRobotAsTheMainPortAfterAMove) {
    ServerThread server(observedConfig());
    ASSERT_NE(server.observerPort(), 0);
    ASSERT_NE(server.observerPort(), server.port());
    auto student = connectClient(server.port());
    auto instructor = connectClient(server.observerPort());
    ASSERT_TRUE(student && instructor);
    ASSERT_TRUE(writeTarget(student.get(), 25, -10, 35));
    ASSERT_EQ(modbus_write_bit(student.get(), regs::kCoilDigitalOutputs, 1), 1);

    std::uint16_t target[6];
    ASSERT_EQ(modbus_read_registers(instructor.get(), regs::kHoldTarget, 6, target), 6);
    EXPECT_FLOAT_EQ(getFloatAbcd(target), 25.0f);
    EXPECT_FLOAT_EQ(getFloatAbcd(target + 2), -10.0f);
    EXPECT_FLOAT_EQ(getFloatAbcd(target + 4), 35.0f);
    std::uint16_t angles[6];
    ASSERT_EQ(modbus_read_input_registers(instructor.get(), regs::kInputAngles, 6, angles), 6);
    EXPECT_NEAR(getFloatAbcd(angles), 25.0, 1e-4) << "instant: already there";
    EXPECT_NEAR(getFloatAbcd(angles + 4), 35.0, 1e-4);
    std::uint8_t reached = 0;
    ASSERT_EQ(modbus_read_bits(instructor.get(), regs::kCoilReached, 1, &reached), 1);
    EXPECT_EQ(reached, 1);
    std::uint8_t out = 0;
    ASSERT_EQ(modbus_read_bits(instructor.get(), regs::kCoilDigitalOutputs, 1, &out), 1);
    EXPECT_EQ(out, 1) << "DO[1] set by the student";
    EXPECT_TRUE(viewOf(instructor.get()) == viewOf(student.get())) << "every table, every value";
}

struct ObserverWrite {
    const char* name;
    /// Writes through libmodbus something a read-write connection gets accepted.
    std::function<int(modbus_t*)> write;
};

class SimServerObserverWrite : public ::testing::TestWithParam<ObserverWrite> {};

TEST_P(SimServerObserverWrite, IsRefusedWithIllegalFunctionAndChangesNothing) {
    ServerThread server(observedConfig());
    auto student = connectClient(server.port());
    auto instructor = connectClient(server.observerPort());
    ASSERT_TRUE(student && instructor);
    ASSERT_TRUE(writeTarget(student.get(), 5, 6, 7));
    const View before = viewOf(student.get());
    ASSERT_TRUE(before.ok);

    errno = 0;
    EXPECT_EQ(GetParam().write(instructor.get()), -1);
    EXPECT_EQ(errno, EMBXILFUN) << modbus_strerror(errno);
    EXPECT_TRUE(viewOf(student.get()) == before) << "nothing changed";
    std::uint16_t reason = 99;
    ASSERT_EQ(modbus_read_input_registers(student.get(), regs::kInputReason, 1, &reason), 1);
    EXPECT_EQ(reason, 0) << "refused before the robot saw it";
    // The same write through the main port is accepted: only the port refused it.
    EXPECT_NE(GetParam().write(student.get()), -1) << modbus_strerror(errno);
    EXPECT_FALSE(viewOf(student.get()) == before);
}

int writeOverride(modbus_t* c) {
    return modbus_write_register(c, regs::kHoldOverride, 50);
}
int writeCoil(modbus_t* c) {
    return modbus_write_bit(c, regs::kCoilDigitalOutputs, 1);
}
int writeCoils(modbus_t* c) {
    const std::uint8_t on[8] = {1, 1, 1, 1, 1, 1, 1, 1};
    return modbus_write_bits(c, regs::kCoilDigitalOutputs, 8, on);
}
int writeMove(modbus_t* c) {
    return writeTarget(c, 10, 20, 30) ? 6 : -1;
}
int writeAndReadMove(modbus_t* c) {
    std::uint16_t words[6];
    setFloatAbcd(10, words);
    setFloatAbcd(20, words + 2);
    setFloatAbcd(30, words + 4);
    std::uint16_t back[6];
    return modbus_write_and_read_registers(c, regs::kHoldTarget, 6, words, regs::kHoldTarget, 6,
                                           back);
}

INSTANTIATE_TEST_SUITE_P(
    Fc, SimServerObserverWrite,
    ::testing::Values(ObserverWrite{"Fc05", writeCoil}, ObserverWrite{"Fc06", writeOverride},
                      ObserverWrite{"Fc15", writeCoils}, ObserverWrite{"Fc16", writeMove},
                      ObserverWrite{"Fc23", writeAndReadMove}),
    [](const ::testing::TestParamInfo<ObserverWrite>& p) { return p.param.name; });

TEST(SimServerObserver, HasItsOwnConnectionCapAndIsSparedTheTransportFaults) {
    SimConfig config = observedConfig();
    config.maxConnections = 1;
    config.transport.dropAfterRequests = 2;
    ServerThread server(config);
    auto student = connectClient(server.port(), 1000);
    ASSERT_TRUE(student);
    ASSERT_EQ(readInput(student.get(), regs::kInputMapVersion), regs::kMapVersion);
    // The main port is full; the observer port still takes its one client.
    auto instructor = connectClient(server.observerPort(), 1000);
    ASSERT_TRUE(instructor);
    for (int i = 0; i < 5; ++i) {
        EXPECT_EQ(readInput(instructor.get(), regs::kInputMapVersion), regs::kMapVersion)
            << "request " << i + 1 << ": the drop fault is for the students' port";
    }
    const int second = rawConnect(server.observerPort());
    ASSERT_GE(second, 0);
    EXPECT_TRUE(closedByPeer(second, 3000)) << "beyond the observer port's own cap";
    ::close(second);
    EXPECT_EQ(readInput(student.get(), regs::kInputMapVersion), regs::kMapVersion);
    EXPECT_EQ(readInput(student.get(), regs::kInputMapVersion), -1) << "request 3 is dropped";
}

TEST(SimServerObserver, StopClosesTheObserverPortToo) {
    SimConfig config = testConfig();
    VirtualRobotServer server(config);
    ASSERT_TRUE(server.listen(QHostAddress(QHostAddress::LocalHost), 0));
    EXPECT_FALSE(server.isObserving());
    EXPECT_EQ(server.observerPort(), 0);
    ASSERT_TRUE(server.listenObserver(QHostAddress(QHostAddress::LocalHost), 0));
    EXPECT_TRUE(server.isObserving());
    EXPECT_NE(server.observerPort(), 0);
    EXPECT_EQ(server.observerAddress(), QHostAddress(QHostAddress::LocalHost));
    // A second observer on a port already taken fails and says so.
    VirtualRobotServer other(config);
    ASSERT_TRUE(other.listen(QHostAddress(QHostAddress::LocalHost), 0));
    EXPECT_FALSE(other.listenObserver(QHostAddress(QHostAddress::LocalHost), server.serverPort()));
    EXPECT_TRUE(other.errorString().contains(QString::number(server.serverPort())))
        << other.errorString().toStdString();
    server.stop();
    EXPECT_FALSE(server.isObserving());
    EXPECT_FALSE(server.isListening());
}

} // namespace

namespace {

// ---- the stream limits: frame age, silent sockets, back-pressure ----

/// How many of `replies` are FC04 answers to 22 registers with transaction ids 0, 1, 2, …
int countInOrderReplies(const std::vector<std::uint8_t>& replies) {
    constexpr std::size_t kReplySize = 7 + 2 + 2 * 22;
    int good = 0;
    for (std::size_t at = 0; at + kReplySize <= replies.size(); at += kReplySize) {
        const unsigned tid = (unsigned{replies[at]} << 8) | replies[at + 1];
        if (tid != static_cast<unsigned>(good) || replies[at + 7] != 0x04 ||
            replies[at + 8] != 44) {
            break;
        }
        ++good;
    }
    return good;
}

TEST(SimServerLimits, FrameTimeoutMeasuresTheCurrentFrameNotTheWholeStream) {
    SimConfig config = testConfig();
    config.frameTimeoutMs = 1500;
    ServerThread server(config);
    const int fd = rawConnect(server.port());
    ASSERT_GE(fd, 0);
    // Every write ends half-way through a frame: the rest of frame i, then the first half of
    // frame i + 1. Each incomplete frame is one gap old when it completes, but the stream is
    // never empty for ~2.5 s, well past the timeout.
    constexpr int kFrames = 125;
    constexpr auto kGap = std::chrono::milliseconds(20);
    std::vector<std::uint8_t> stream;
    for (int i = 0; i < kFrames; ++i) {
        const auto frame = readInputsFrame(static_cast<std::uint16_t>(i), 0, 22);
        stream.insert(stream.end(), frame.begin(), frame.end());
    }
    constexpr std::ptrdiff_t kFrameSize = 12;
    ASSERT_TRUE(rawSend(fd, {stream.begin(), stream.begin() + kFrameSize / 2}));
    bool sent = true;
    for (int i = 0; i < kFrames && sent; ++i) {
        std::this_thread::sleep_for(kGap);
        const auto from = stream.begin() + i * kFrameSize + kFrameSize / 2;
        const auto to = i + 1 < kFrames ? from + kFrameSize : stream.end();
        sent = rawSend(fd, {from, to});
    }
    const auto replies = rawReceive(fd, kFrames * std::size_t{53}, 5000);
    ::close(fd);
    EXPECT_TRUE(sent) << "the server closed the stream";
    EXPECT_EQ(countInOrderReplies(replies), kFrames) << "every frame answered, in order";
}

TEST(SimServerLimits, ClosesASocketThatSendsNoRequestInTimeButNotAPollingClient) {
    SimConfig config = testConfig();
    config.firstRequestTimeoutMs = 300;
    VirtualRobotServer server(config); // in this thread, so that the spy sees the reason
    ASSERT_TRUE(server.listen(QHostAddress(QHostAddress::LocalHost), 0));
    QSignalSpy closed(&server, &VirtualRobotServer::clientDisconnected);
    const int silent = rawConnect(server.serverPort());
    ASSERT_GE(silent, 0);
    Poller poller(server.serverPort());

    ASSERT_EVENTUALLY(closed.count() >= 1, 5000);
    EXPECT_EQ(closed.at(0).at(1).toString(), QString("no request within 300 ms"));
    EXPECT_TRUE(closedByPeer(silent, 1000)) << "the silent socket sees the close";
    ::close(silent);
    // Three more timeouts' worth of polling: it sent its first request long ago.
    QElapsedTimer polling;
    polling.start();
    ASSERT_EVENTUALLY(polling.elapsed() >= 900, 3000);
    EXPECT_EQ(closed.count(), 1) << closed.at(closed.count() - 1).at(1).toString().toStdString();
    EXPECT_EQ(server.connectionCount(), 1);
    EXPECT_EQ(poller.bad(), 0);
    EXPECT_GT(poller.good(), 10);
}

TEST(SimServerLimits, SixteenSilentSocketsDoNotLockAClientOut) {
    SimConfig config = testConfig();
    ASSERT_EQ(config.maxConnections, 16) << "the default cap";
    ServerThread server(config);
    std::vector<int> silent;
    for (int i = 0; i < config.maxConnections; ++i) {
        silent.push_back(rawConnect(server.port()));
        ASSERT_GE(silent.back(), 0);
    }
    int open = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (open < config.maxConnections && std::chrono::steady_clock::now() < deadline) {
        server.inServerThread([&](VirtualRobotServer& s) { open = s.connectionCount(); });
    }
    ASSERT_EQ(open, config.maxConnections) << "the cap is full of silent sockets";

    auto pendant = connectClient(server.port());
    ASSERT_TRUE(pendant);
    EXPECT_EQ(readInput(pendant.get(), regs::kInputMapVersion), regs::kMapVersion)
        << "a silent socket made room";
    int closedSilent = 0;
    for (const int fd : silent) {
        closedSilent += closedByPeer(fd, 50) ? 1 : 0;
        ::close(fd);
    }
    EXPECT_EQ(closedSilent, 1) << "exactly one made room";
}

TEST(SimServerLimits, AClientThatKeepsPollingKeepsItsPlaceAtTheCap) {
    SimConfig config = testConfig();
    config.maxConnections = 1;
    ServerThread server(config);
    auto pendant = connectClient(server.port());
    ASSERT_TRUE(pendant);
    ASSERT_EQ(readInput(pendant.get(), regs::kInputMapVersion), regs::kMapVersion);
    const int newcomer = rawConnect(server.port());
    ASSERT_GE(newcomer, 0);
    EXPECT_TRUE(closedByPeer(newcomer, 3000)) << "the newcomer is refused";
    ::close(newcomer);
    EXPECT_EQ(readInput(pendant.get(), regs::kInputMapVersion), regs::kMapVersion);
}

/// Sends FC04 requests back to back from a non-blocking socket, never reading, until the
/// socket has refused more for `stuckMs` in a row or `limit` has passed; the bytes sent.
std::size_t floodWithoutReading(int fd, std::chrono::milliseconds stuckMs,
                                std::chrono::milliseconds limit) {
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
    std::vector<std::uint8_t> batch;
    for (int i = 0; i < 256; ++i) {
        const auto frame = readInputsFrame(static_cast<std::uint16_t>(i), 0, 22);
        batch.insert(batch.end(), frame.begin(), frame.end());
    }
    const auto end = std::chrono::steady_clock::now() + limit;
    auto lastProgress = std::chrono::steady_clock::now();
    std::size_t sent = 0;
    std::size_t at = 0; // into the batch, so that frames stay whole on the wire
    while (std::chrono::steady_clock::now() < end &&
           std::chrono::steady_clock::now() - lastProgress < stuckMs) {
        const ssize_t n = ::send(fd, batch.data() + at, batch.size() - at, MSG_NOSIGNAL);
        if (n > 0) {
            sent += static_cast<std::size_t>(n);
            at = (at + static_cast<std::size_t>(n)) % batch.size();
            lastProgress = std::chrono::steady_clock::now();
        } else if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) {
            break; // closed by the server
        } else {
            pollfd p{fd, POLLOUT, 0};
            ::poll(&p, 1, 20);
        }
    }
    return sent;
}

/// True when the peer resets or closes `fd` within `timeoutMs`, without reading from it.
bool resetWithoutReading(int fd, int timeoutMs) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
    while (std::chrono::steady_clock::now() < deadline) {
        pollfd p{fd, POLLRDHUP, 0};
        if (::poll(&p, 1, 20) > 0 && (p.revents & (POLLERR | POLLHUP | POLLRDHUP)) != 0) {
            return true;
        }
    }
    return false;
}

TEST(SimServerLimits, StopsReadingAClientThatDoesNotReadItsRepliesThenClosesIt) {
    SimConfig config = testConfig();
    config.unreadTimeoutMs = 500;
    config.frameTimeoutMs = 600000; // the flood may stop mid-frame: not what is tested here
    ServerThread server(config);
    auto bystander = connectClient(server.port());
    ASSERT_TRUE(bystander);
    ASSERT_EQ(readInput(bystander.get(), regs::kInputMapVersion), regs::kMapVersion);
    const int fd = rawConnect(server.port());
    ASSERT_GE(fd, 0);
    // The sender stalls once the kernel's buffers on both sides are full: the server stopped
    // reading. (Without back-pressure it reads everything and the sender never stalls.)
    const std::size_t sent =
        floodWithoutReading(fd, std::chrono::milliseconds(300), std::chrono::seconds(10));
    EXPECT_GT(sent, 0u);
    // Still not reading (reading would unstick it): wait for the reset alone.
    EXPECT_TRUE(resetWithoutReading(fd, 10000)) << "closed once stuck for the unread timeout";
    ::close(fd);
    EXPECT_EQ(readInput(bystander.get(), regs::kInputMapVersion), regs::kMapVersion)
        << "the other client was served all along";
}

TEST(SimServerLimits, APipeliningClientThatReadsGetsEveryReplyInOrder) {
    ServerThread server;
    const int fd = rawConnect(server.port());
    ASSERT_GE(fd, 0);
    // Far more replies than the unsent bound, all at once: reading pauses and resumes as the
    // client takes them, and none is lost.
    constexpr int kFrames = 4000;
    std::vector<std::uint8_t> stream;
    for (int i = 0; i < kFrames; ++i) {
        const auto frame = readInputsFrame(static_cast<std::uint16_t>(i), 0, 22);
        stream.insert(stream.end(), frame.begin(), frame.end());
    }
    std::thread writer([&] { rawSend(fd, stream); });
    const auto replies = rawReceive(fd, kFrames * std::size_t{53}, 20000);
    writer.join();
    ::close(fd);
    EXPECT_EQ(countInOrderReplies(replies), kFrames);
}

} // namespace
