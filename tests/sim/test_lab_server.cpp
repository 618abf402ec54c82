// A lab of robots over worker threads: LabServer in this process, and deltasim --robots N
// --threads T as a process (up to 1000 robots, the file-descriptor limit), with libmodbus
// clients on 127.0.0.1.

#include <set>
#include <vector>

#include <QProcess>
#include <QRegularExpression>
#include <QThread>
#include <gtest/gtest.h>

#include <deltalab/core/register_map.h>
#include <deltalab/sim/lab_server.h>

#include "server_fixture.h"

namespace {

namespace regs = deltalab::core::regs;
using deltalab::sim::LabServer;
using deltalab::sim::VirtualRobotServer;
using namespace deltalab::test;

QThread* threadServing(VirtualRobotServer* robot) {
    QThread* seen = nullptr;
    QMetaObject::invokeMethod(
        robot, [&seen] { seen = QThread::currentThread(); }, Qt::BlockingQueuedConnection);
    return seen;
}

float angle1(modbus_t* ctx) {
    std::uint16_t words[2] = {};
    return modbus_read_input_registers(ctx, regs::kInputAngles, 2, words) == 2 ? getFloatAbcd(words)
                                                                               : -1000.0f;
}

TEST(LabServer, SpreadsItsRobotsRoundRobinOverItsThreadsEachServedByOne) {
    LabServer lab(2);
    EXPECT_EQ(lab.threadLimit(), 2);
    std::vector<std::uint16_t> ports;
    for (int i = 0; i < 5; ++i) {
        const LabServer::Ports p = lab.addRobot(testConfig());
        ASSERT_TRUE(p.ok()) << p.error.toStdString();
        EXPECT_EQ(p.address, QHostAddress(QHostAddress::LocalHost));
        ports.push_back(p.port);
    }
    EXPECT_EQ(lab.robotCount(), 5);
    EXPECT_EQ(lab.threadCount(), 2);
    std::set<QThread*> threads;
    for (int i = 0; i < lab.robotCount(); ++i) {
        QThread* t = threadServing(lab.robot(i));
        EXPECT_EQ(t, lab.threadOf(i)) << "robot " << i;
        EXPECT_EQ(lab.robot(i)->thread(), t);
        EXPECT_NE(t, QThread::currentThread()) << "not the caller's thread";
        threads.insert(t);
    }
    EXPECT_EQ(threads.size(), 2u);
    EXPECT_EQ(lab.threadOf(0), lab.threadOf(2));
    EXPECT_EQ(lab.threadOf(0), lab.threadOf(4));
    EXPECT_NE(lab.threadOf(0), lab.threadOf(1));

    // Independent robots: a move on one is seen on it only.
    std::vector<ModbusClient> clients;
    for (const std::uint16_t port : ports) {
        clients.push_back(connectClient(port));
        ASSERT_TRUE(clients.back());
    }
    ASSERT_TRUE(writeTarget(clients[1].get(), 30, 20, 10));
    ASSERT_TRUE(writeTarget(clients[2].get(), 12, 13, 14));
    EXPECT_NEAR(angle1(clients[1].get()), 30.0, 1e-4) << "instant: there already";
    EXPECT_NEAR(angle1(clients[2].get()), 12.0, 1e-4);
    EXPECT_NEAR(angle1(clients[0].get()), 0.0, 1e-4) << "the others did not move";
    EXPECT_NEAR(angle1(clients[3].get()), 0.0, 1e-4);
}

TEST(LabServer, NeverStartsMoreThreadsThanRobotsAndDefaultsToOnePerCore) {
    LabServer lab;
    EXPECT_EQ(lab.threadLimit(), std::max(1, QThread::idealThreadCount()));
    ASSERT_TRUE(lab.addRobot(testConfig()).ok());
    EXPECT_EQ(lab.threadCount(), 1);
}

TEST(LabServer, ARobotWhosePortIsTakenIsNotAddedAndSaysWhy) {
    LabServer lab(2);
    const LabServer::Ports first = lab.addRobot(testConfig());
    ASSERT_TRUE(first.ok());
    deltalab::sim::SimConfig taken = testConfig();
    taken.port = first.port;
    const LabServer::Ports second = lab.addRobot(taken);
    EXPECT_FALSE(second.ok());
    EXPECT_TRUE(second.error.contains(QString::number(first.port))) << second.error.toStdString();
    EXPECT_EQ(lab.robotCount(), 1);
    // The next robot takes the failed one's place in the round-robin.
    ASSERT_TRUE(lab.addRobot(testConfig()).ok());
    EXPECT_NE(lab.threadOf(1), lab.threadOf(0));
    EXPECT_EQ(threadServing(lab.robot(1)), lab.threadOf(1));
}

// ---- deltasim --robots N --threads T ----

/// The ports of the first `robots` "listening on" lines of a deltasim started with `args`
/// (through /bin/sh when `shell` is set, e.g. to lower its file limit first).
std::vector<std::uint16_t> listeningPorts(QProcess& p, int robots) {
    static const QRegularExpression line(R"(^deltasim listening on 127\.0\.0\.1:(\d+)$)");
    std::vector<std::uint16_t> ports;
    while (static_cast<int>(ports.size()) < robots) {
        if (!p.canReadLine() && !p.waitForReadyRead(20000)) {
            break;
        }
        while (p.canReadLine()) {
            const auto m = line.match(QString::fromLocal8Bit(p.readLine()).trimmed());
            if (m.hasMatch()) {
                ports.push_back(static_cast<std::uint16_t>(m.captured(1).toUInt()));
            }
        }
    }
    return ports;
}

void stop(QProcess& p) {
    p.terminate();
    if (!p.waitForFinished(10000)) {
        p.kill();
        p.waitForFinished(5000);
    }
}

TEST(DeltasimLab, AThousandRobotsOnTwoThreadsEachAnswers) {
    QProcess p;
    p.start(DELTALAB_DELTASIM_PATH,
            {"--port", "0", "--instant", "--robots", "1000", "--threads", "2"});
    ASSERT_TRUE(p.waitForStarted(5000));
    const std::vector<std::uint16_t> ports = listeningPorts(p, 1000);
    ASSERT_EQ(ports.size(), 1000u) << p.readAllStandardError().toStdString();
    EXPECT_EQ(std::set<std::uint16_t>(ports.begin(), ports.end()).size(), 1000u);
    // A few robots spread over the lab, each on its own, each serving its own state.
    for (const std::size_t i :
         {std::size_t{0}, std::size_t{1}, std::size_t{499}, std::size_t{999}}) {
        auto client = connectClient(ports[i]);
        ASSERT_TRUE(client) << "robot " << i + 1;
        const auto a = static_cast<float>(i % 40);
        ASSERT_TRUE(writeTarget(client.get(), a, 5, 5)) << "robot " << i + 1;
        EXPECT_NEAR(angle1(client.get()), a, 1e-4) << "robot " << i + 1;
    }
    stop(p);
    EXPECT_EQ(p.exitStatus(), QProcess::NormalExit);
    EXPECT_EQ(p.exitCode(), 0);
}

TEST(DeltasimLab, RaisesItsSoftFileLimitToTheHardOne) {
    QProcess p;
    // 300 robots need 664 descriptors: more than the soft limit of 256 given, less than the
    // hard one.
    p.start("/bin/sh",
            {"-c", QString("ulimit -S -n 256 && exec '%1' --port 0 --instant --robots 300")
                       .arg(DELTALAB_DELTASIM_PATH)});
    ASSERT_TRUE(p.waitForStarted(5000));
    const std::vector<std::uint16_t> ports = listeningPorts(p, 300);
    ASSERT_EQ(ports.size(), 300u) << p.readAllStandardError().toStdString();
    auto last = connectClient(ports.back());
    ASSERT_TRUE(last);
    EXPECT_NEAR(angle1(last.get()), 0.0, 1e-4);
    stop(p);
}

TEST(DeltasimLab, SaysWhichFileLimitIsTooLowForTheRobots) {
    QProcess p;
    // Soft and hard limit 128: 100 robots with observer ports need 464.
    p.start("/bin/sh", {"-c", QString("ulimit -n 128 && exec '%1' --port 0 --robots 100 "
                                      "--observer-port 0")
                                  .arg(DELTALAB_DELTASIM_PATH)});
    ASSERT_TRUE(p.waitForFinished(20000));
    EXPECT_EQ(p.exitCode(), 3);
    const QString error = QString::fromLocal8Bit(p.readAllStandardError()).trimmed();
    EXPECT_EQ(error, QString("error: --robots 100 needs at least 464 file descriptors (a "
                             "listening socket and a client per port), but the limit "
                             "(RLIMIT_NOFILE, `ulimit -n`) is 128; raise it or run fewer robots"));
    EXPECT_TRUE(p.readAllStandardOutput().isEmpty()) << "no robot was started";
}

} // namespace
