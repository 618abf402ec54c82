// The deltasim program as docs/design.md §8 specifies it, run as a process.

#include <csignal>
#include <functional>
#include <vector>

#include <QProcess>
#include <QRegularExpression>
#include <QTcpServer>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include <deltalab/core/register_map.h>

#include "server_fixture.h"

namespace {

namespace regs = deltalab::core::regs;
using namespace deltalab::test;

/// Starts deltasim and collects the ports of its first `robots` "listening on" lines.
std::vector<std::uint16_t> startDeltasim(QProcess& p, const QStringList& args, int robots) {
    p.start(DELTALAB_DELTASIM_PATH, args);
    std::vector<std::uint16_t> ports;
    if (!p.waitForStarted(5000)) {
        return ports;
    }
    static const QRegularExpression line(R"(^deltasim listening on 127\.0\.0\.1:(\d+)$)");
    QByteArray pending;
    while (static_cast<int>(ports.size()) < robots) {
        if (!p.canReadLine() && !p.waitForReadyRead(10000)) {
            break;
        }
        while (p.canReadLine()) {
            const QString text = QString::fromLocal8Bit(p.readLine()).trimmed();
            const auto m = line.match(text);
            if (m.hasMatch()) {
                ports.push_back(static_cast<std::uint16_t>(m.captured(1).toUInt()));
            }
        }
    }
    return ports;
}

/// The first `count` stdout lines of a started deltasim (fewer if it stops or stays silent).
QStringList readLines(QProcess& p, int count) {
    QStringList lines;
    while (lines.size() < count) {
        if (!p.canReadLine() && !p.waitForReadyRead(10000)) {
            break;
        }
        while (p.canReadLine() && lines.size() < count) {
            lines << QString::fromLocal8Bit(p.readLine()).trimmed();
        }
    }
    return lines;
}

/// The port of a "deltasim listening on" / "deltasim observer on" line, 0 if it is not one.
std::uint16_t portOf(const QString& line, const char* kind) {
    const QRegularExpression re(QString(R"(^deltasim %1 on 127\.0\.0\.1:(\d+)$)").arg(kind));
    const auto m = re.match(line);
    return m.hasMatch() ? static_cast<std::uint16_t>(m.captured(1).toUInt()) : 0;
}

int stopWith(QProcess& p, int signal) {
    ::kill(static_cast<pid_t>(p.processId()), signal);
    if (!p.waitForFinished(5000)) {
        p.kill();
        p.waitForFinished(2000);
        return -1;
    }
    return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
}

TEST(DeltasimProgram, PrintsOneListeningLinePerRobotAndStopsOnSigterm) {
    QProcess p;
    const auto ports = startDeltasim(p, {"--port", "0", "--robots", "3", "--instant"}, 3);
    ASSERT_EQ(ports.size(), 3u);
    EXPECT_NE(ports[0], ports[1]);
    EXPECT_NE(ports[1], ports[2]);
    // Three independent robots: a move on one does not move the others.
    auto first = connectClient(ports[0]);
    auto second = connectClient(ports[1]);
    ASSERT_TRUE(first && second);
    std::uint16_t words[6];
    for (int k = 0; k < 3; ++k) {
        setFloatAbcd(20.0f, words + 2 * k);
    }
    ASSERT_EQ(modbus_write_registers(first.get(), regs::kHoldTarget, 6, words), 6);
    std::uint16_t a[2];
    ASSERT_EQ(modbus_read_input_registers(first.get(), regs::kInputAngles, 2, a), 2);
    EXPECT_FLOAT_EQ(getFloatAbcd(a), 20.0f);
    ASSERT_EQ(modbus_read_input_registers(second.get(), regs::kInputAngles, 2, a), 2);
    EXPECT_FLOAT_EQ(getFloatAbcd(a), 0.0f);
    EXPECT_EQ(stopWith(p, SIGTERM), 0);
}

TEST(DeltasimProgram, StopsCleanlyOnSigint) {
    QProcess p;
    ASSERT_EQ(startDeltasim(p, {"--port", "0"}, 1).size(), 1u);
    EXPECT_EQ(stopWith(p, SIGINT), 0);
}

/// Calls `attempt(base)` with a port that was free a moment ago (and base + 1 < 65536) until it
/// returns true — false means something else took base or base + 1 meanwhile; at most 5 tries.
bool onAFreePairOfPorts(const std::function<bool(quint16 base)>& attempt) {
    for (int tries = 0; tries < 5; ++tries) {
        QTcpServer probe;
        if (!probe.listen(QHostAddress::LocalHost, 0)) {
            return false;
        }
        const quint16 base = probe.serverPort();
        probe.close();
        if (base < 65535 && attempt(base)) {
            return true;
        }
    }
    return false;
}

TEST(DeltasimProgram, RobotsTakeConsecutivePorts) {
    const bool ran = onAFreePairOfPorts([](quint16 base) {
        QProcess p;
        const auto ports =
            startDeltasim(p, {"--port", QString::number(base), "--robots", "2", "--instant"}, 2);
        if (ports.size() != 2) {
            p.kill();
            p.waitForFinished(2000);
            return false;
        }
        EXPECT_EQ(ports[0], base);
        EXPECT_EQ(ports[1], base + 1);
        EXPECT_EQ(stopWith(p, SIGTERM), 0);
        return true;
    });
    EXPECT_TRUE(ran) << "no free pair of consecutive ports found";
}

TEST(DeltasimProgram, ConfigFileSetsTheRobotAndItsFaults) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath("lab.json");
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(R"({"server": {"instant": true}, "geometry": {"rf": 120},
                "faults": {"replyDelayMs": 20, "stallMotor": 2}})");
    f.close();
    QProcess p;
    const auto ports = startDeltasim(p, {"--config", path, "--port", "0"}, 1);
    ASSERT_EQ(ports.size(), 1u);
    auto client = connectClient(ports[0]);
    ASSERT_TRUE(client);
    std::uint16_t rf[2];
    ASSERT_EQ(modbus_read_registers(client.get(), regs::kParGeometry + 4, 2, rf), 2);
    EXPECT_FLOAT_EQ(getFloatAbcd(rf), 120.0f);
    std::uint16_t faults[6];
    ASSERT_EQ(modbus_read_registers(client.get(), regs::kParFaultDropAfter, 6, faults), 6);
    EXPECT_EQ(faults[1], 20) << "reply delay [ms]";
    EXPECT_EQ(faults[4], 2) << "stalled motor";
    std::uint16_t factor[2];
    ASSERT_EQ(modbus_read_registers(client.get(), regs::kParTimeFactor, 2, factor), 2);
    EXPECT_FLOAT_EQ(getFloatAbcd(factor), 0.0f) << "instant";
    EXPECT_EQ(stopWith(p, SIGTERM), 0);
}

TEST(DeltasimProgram, PrintsAnObserverLineAfterEachListeningLine) {
    QProcess p;
    p.start(DELTALAB_DELTASIM_PATH,
            {"--port", "0", "--robots", "2", "--observer-port", "0", "--instant"});
    ASSERT_TRUE(p.waitForStarted(5000));
    const QStringList lines = readLines(p, 4);
    ASSERT_EQ(lines.size(), 4) << lines.join('|').toStdString();
    const std::uint16_t robot1 = portOf(lines[0], "listening");
    const std::uint16_t observer1 = portOf(lines[1], "observer");
    const std::uint16_t robot2 = portOf(lines[2], "listening");
    const std::uint16_t observer2 = portOf(lines[3], "observer");
    ASSERT_TRUE(robot1 && observer1 && robot2 && observer2) << lines.join('|').toStdString();
    // Robot 2's observer watches robot 2: a move there shows, robot 1 stays where it was.
    auto student2 = connectClient(robot2);
    auto watch1 = connectClient(observer1);
    auto watch2 = connectClient(observer2);
    ASSERT_TRUE(student2 && watch1 && watch2);
    std::uint16_t words[6];
    for (int k = 0; k < 3; ++k) {
        setFloatAbcd(15.0f, words + 2 * k);
    }
    ASSERT_EQ(modbus_write_registers(student2.get(), regs::kHoldTarget, 6, words), 6);
    std::uint16_t a[2];
    ASSERT_EQ(modbus_read_input_registers(watch2.get(), regs::kInputAngles, 2, a), 2);
    EXPECT_FLOAT_EQ(getFloatAbcd(a), 15.0f);
    ASSERT_EQ(modbus_read_input_registers(watch1.get(), regs::kInputAngles, 2, a), 2);
    EXPECT_FLOAT_EQ(getFloatAbcd(a), 0.0f);
    EXPECT_EQ(modbus_write_registers(watch2.get(), regs::kHoldTarget, 6, words), -1);
    EXPECT_EQ(errno, EMBXILFUN);
    EXPECT_EQ(stopWith(p, SIGTERM), 0);
}

TEST(DeltasimProgram, PrintsAnInstructorLineAfterTheObserverLine) {
    QProcess p;
    p.start(DELTALAB_DELTASIM_PATH, {"--port", "0", "--robots", "2", "--observer-port", "0",
                                     "--instructor-port", "0", "--instant"});
    ASSERT_TRUE(p.waitForStarted(5000));
    const QStringList lines = readLines(p, 6);
    ASSERT_EQ(lines.size(), 6) << lines.join('|').toStdString();
    const std::uint16_t robot2 = portOf(lines[3], "listening");
    const std::uint16_t instructor1 = portOf(lines[2], "instructor");
    const std::uint16_t instructor2 = portOf(lines[5], "instructor");
    ASSERT_TRUE(robot2 && instructor1 && instructor2) << lines.join('|').toStdString();
    EXPECT_NE(portOf(lines[4], "observer"), 0);
    // Robot 2's instructor port holds robot 2 and may not move it.
    auto student2 = connectClient(robot2);
    auto desk2 = connectClient(instructor2);
    auto desk1 = connectClient(instructor1);
    ASSERT_TRUE(student2 && desk2 && desk1);
    ASSERT_EQ(modbus_write_bit(desk2.get(), regs::kCoilHold, 1), 1) << modbus_strerror(errno);
    std::uint8_t held = 0;
    ASSERT_EQ(modbus_read_bits(student2.get(), regs::kCoilHold, 1, &held), 1);
    EXPECT_EQ(held, 1);
    ASSERT_EQ(modbus_read_bits(desk1.get(), regs::kCoilHold, 1, &held), 1);
    EXPECT_EQ(held, 0) << "robot 1 is not held";
    EXPECT_FALSE(writeTarget(desk2.get(), 15, 15, 15));
    EXPECT_EQ(errno, EMBXILADD);
    EXPECT_EQ(stopWith(p, SIGTERM), 0);
}

TEST(DeltasimProgram, ObserversTakeConsecutivePorts) {
    const bool ran = onAFreePairOfPorts([](quint16 base) {
        QProcess p;
        p.start(DELTALAB_DELTASIM_PATH, {"--port", "0", "--robots", "2", "--observer-port",
                                         QString::number(base), "--instant"});
        EXPECT_TRUE(p.waitForStarted(5000));
        const QStringList lines = readLines(p, 4);
        if (lines.size() != 4) {
            p.kill();
            p.waitForFinished(2000);
            return false;
        }
        EXPECT_EQ(portOf(lines[1], "observer"), base);
        EXPECT_EQ(portOf(lines[3], "observer"), base + 1);
        EXPECT_EQ(stopWith(p, SIGTERM), 0);
        return true;
    });
    EXPECT_TRUE(ran) << "no free pair of consecutive ports found";
}

TEST(DeltasimProgram, ObserverPortTakenExits3AndNeverClaimsToListen) {
    QTcpServer taken;
    ASSERT_TRUE(taken.listen(QHostAddress::LocalHost, 0));
    QProcess p;
    p.start(DELTALAB_DELTASIM_PATH,
            {"--port", "0", "--observer-port", QString::number(taken.serverPort())});
    ASSERT_TRUE(p.waitForFinished(10000));
    EXPECT_EQ(p.exitCode(), 3);
    const QString err = QString::fromLocal8Bit(p.readAllStandardError());
    EXPECT_TRUE(
        err.startsWith("error: cannot listen on 127.0.0.1:" + QString::number(taken.serverPort())))
        << err.toStdString();
    EXPECT_TRUE(p.readAllStandardOutput().isEmpty());
}

TEST(DeltasimProgram, IdleTimeoutFromTheConfigFileClosesAnIdleClient) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath("lab.json");
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(R"({"server": {"instant": true, "idleTimeoutMs": 200, "observerPort": 0}})");
    f.close();
    QProcess p;
    p.start(DELTALAB_DELTASIM_PATH, {"--config", path, "--port", "0", "--verbose"});
    ASSERT_TRUE(p.waitForStarted(5000));
    const QStringList lines = readLines(p, 2);
    ASSERT_EQ(lines.size(), 2);
    const std::uint16_t observer = portOf(lines[1], "observer");
    ASSERT_NE(observer, 0) << "the observer port from the file";
    const int fd = rawConnect(observer);
    ASSERT_GE(fd, 0);
    EXPECT_TRUE(closedByPeer(fd, 5000)) << "idle observers are closed too";
    ::close(fd);
    EXPECT_EQ(stopWith(p, SIGTERM), 0);
    const QString log = QString::fromLocal8Bit(p.readAllStandardError());
    EXPECT_TRUE(log.contains(QRegularExpression(
        R"(robot 1: 127\.0\.0\.1:\d+ \(observer\) disconnected: idle for 200 ms)")))
        << log.toStdString();
}

struct BadStart {
    const char* name;
    QStringList args;
    const char* fileContent; ///< written to the temporary config when not null
    const char* message;
};

class DeltasimProgramError : public ::testing::TestWithParam<BadStart> {};

TEST_P(DeltasimProgramError, ExitsWith2AndSaysWhy) {
    QTemporaryDir dir;
    const QString path = dir.filePath("broken.json");
    QStringList args = GetParam().args;
    if (GetParam().fileContent != nullptr) {
        QFile f(path);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(GetParam().fileContent);
        f.close();
        args << "--config" << path;
    }
    QProcess p;
    p.start(DELTALAB_DELTASIM_PATH, args);
    ASSERT_TRUE(p.waitForFinished(10000));
    EXPECT_EQ(p.exitCode(), 2);
    const QString err = QString::fromLocal8Bit(p.readAllStandardError());
    EXPECT_TRUE(err.startsWith("error: ")) << err.toStdString();
    EXPECT_TRUE(err.contains(GetParam().message)) << err.toStdString();
    if (GetParam().fileContent != nullptr) {
        EXPECT_TRUE(err.contains(path)) << "names the file: " << err.toStdString();
    }
    EXPECT_TRUE(p.readAllStandardOutput().isEmpty()) << "never claims to listen";
}

INSTANTIATE_TEST_SUITE_P(
    Cases, DeltasimProgramError,
    ::testing::Values(BadStart{"BadJson", {}, "{\"geometry\": {", "broken.json:1:"},
                      BadStart{"UnknownKey", {}, R"({"geometry": {"fx": 1}})", "geometry.fx"},
                      BadStart{"NegativeValue", {"--delay-ms", "-5"}, nullptr, "--delay-ms -5"},
                      BadStart{"UnknownFlag", {"--turbo"}, nullptr, "unknown argument"},
                      BadStart{"NegativeIdleTimeout",
                               {"--idle-timeout-ms", "-5"},
                               nullptr,
                               "--idle-timeout-ms -5: expected 0 (never)"},
                      BadStart{"ObserverOnTheMainPort",
                               {"--port", "1502", "--observer-port", "1502"},
                               nullptr,
                               "overlaps the robots' ports"},
                      BadStart{"ObserverPortInFile",
                               {},
                               R"({"server": {"observerPort": "1600"}})",
                               "server.observerPort: expected a number"},
                      BadStart{"IdleTimeoutInFile",
                               {},
                               R"({"server": {"idleTimeoutMs": -1}})",
                               "server.idleTimeoutMs"}),
    [](const ::testing::TestParamInfo<BadStart>& p) { return p.param.name; });

} // namespace
