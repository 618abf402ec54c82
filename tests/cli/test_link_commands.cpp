/// deltactl move / replay / monitor end to end (docs/design.md §8): the real deltactl binary
/// against the real deltasim program (`--instant`), both on 127.0.0.1, started from the test. What
/// the robot holds afterwards is read with a plain QModbusTcpClient, and "nothing sent" is checked
/// in deltasim's own connection log (`--verbose`): a rejected command never even connects.

#include <array>
#include <functional>
#include <optional>

#include <QElapsedTimer>
#include <QFile>
#include <QModbusReply>
#include <QModbusTcpClient>
#include <QProcess>
#include <QSignalSpy>
#include <QTcpServer>
#include <QTcpSocket>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>

#include <deltalab/core/register_map.h>

#include "deltactl_process.h"
#include "peer_process.h"

namespace {

namespace regs = deltalab::core::regs;

using deltalab::test::CommandRun;
using deltalab::test::deltactl;
using deltalab::test::lines;

class DeltactlAgainstDeltasim : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(robot.start(QStringLiteral(DELTASIM_BINARY),
                                {QStringLiteral("--port"), QStringLiteral("0"),
                                 QStringLiteral("--instant"), QStringLiteral("--verbose")}))
            << robot.log().toStdString();
    }

    QStringList at() const {
        return {QStringLiteral("--host"),    QStringLiteral("127.0.0.1"),
                QStringLiteral("--port"),    QString::number(robot.port()),
                QStringLiteral("--timeout"), QStringLiteral("10")};
    }

    /// Clients deltasim has seen connect so far (its --verbose log).
    int connections() {
        QTest::qWait(50); // let a connection line that is on its way arrive
        return static_cast<int>(robot.log().count(QStringLiteral(" connected")));
    }

    /// θ1..θ3 of holding 0–5 (the target the robot holds), read by an independent client.
    std::optional<std::array<float, 3>> heldTarget() {
        QModbusTcpClient client;
        client.setConnectionParameter(QModbusDevice::NetworkAddressParameter,
                                      QStringLiteral("127.0.0.1"));
        client.setConnectionParameter(QModbusDevice::NetworkPortParameter, robot.port());
        client.setTimeout(1000);
        if (!client.connectDevice() ||
            !QTest::qWaitFor([&] { return client.state() == QModbusDevice::ConnectedState; },
                             5000)) {
            return std::nullopt;
        }
        std::unique_ptr<QModbusReply> reply(client.sendReadRequest(
            QModbusDataUnit(QModbusDataUnit::HoldingRegisters, 0, regs::kHoldTargetCount),
            regs::kDefaultUnitId));
        if (!reply || !QTest::qWaitFor([&] { return reply->isFinished(); }, 5000) ||
            reply->error() != QModbusDevice::NoError) {
            return std::nullopt;
        }
        const QModbusDataUnit unit = reply->result();
        std::array<float, 3> out{};
        for (int k = 0; k < 3; ++k) {
            out[static_cast<std::size_t>(k)] =
                regs::decodeFloat(unit.value(2 * k), unit.value(2 * k + 1));
        }
        client.disconnectDevice();
        [[maybe_unused]] const bool closed = QTest::qWaitFor(
            [&] { return client.state() == QModbusDevice::UnconnectedState; }, 2000);
        return out;
    }

    QString writeCsv(const QString& name, const QByteArray& content) {
        return deltalab::test::writeFile(dir, name, content);
    }

    deltalab::test::PeerProcess robot;
    QTemporaryDir dir;
};

TEST_F(DeltactlAgainstDeltasim, MoveWaitsForReachedAndPrintsThePose) {
    const CommandRun run = deltactl(QStringList{"move", "10", "20", "30"} + at());
    EXPECT_EQ(run.code, 0) << run.err.toStdString();
    EXPECT_EQ(lines(run.out), QStringList{"reached 10.000 20.000 30.000"}) << run.out.toStdString();
    EXPECT_EQ(heldTarget(), (std::array<float, 3>{10, 20, 30}));
}

TEST_F(DeltactlAgainstDeltasim, MoveBeyondAJointLimitExits2AndSendsNothing) {
    ASSERT_EQ(deltactl(QStringList{"move", "10", "20", "30"} + at()).code, 0);
    const int before = connections();
    const CommandRun run = deltactl(QStringList{"move", "10", "95", "30"} + at());
    EXPECT_EQ(run.code, 2);
    EXPECT_TRUE(run.err.contains(QStringLiteral("joint 2"))) << run.err.toStdString();
    EXPECT_TRUE(run.out.isEmpty()) << run.out.toStdString();
    EXPECT_EQ(connections(), before) << "deltactl connected: " << robot.log().toStdString();
    EXPECT_EQ(heldTarget(), (std::array<float, 3>{10, 20, 30})); // the previous target
}

TEST_F(DeltactlAgainstDeltasim, ReplayPrintsOneProgressLinePerPointAndEndsAtTheLast) {
    // The original tool's headerless format next to the new one: both replay.
    const QString original = writeCsv(QStringLiteral("original.csv"),
                                      "P[1],10,20,30,0,0,0,\nP[2],-5.5,12.25,40,15,15,15,\n"
                                      "P[3],5,5,5,0,0,0,\n");
    const QString header = writeCsv(QStringLiteral("header.csv"),
                                    "point,a1,a2,a3,v1,v2,v3\nA,1,2,3,0,0,0\nB,4,5,6,0,0,0\n"
                                    "C,7,8,9,0,0,0\n");
    const CommandRun first = deltactl(QStringList{"replay", original} + at());
    EXPECT_EQ(first.code, 0) << first.err.toStdString();
    EXPECT_EQ(lines(first.out),
              (QStringList{"row 1 of 3 reached", "row 2 of 3 reached", "row 3 of 3 reached"}))
        << first.out.toStdString();
    EXPECT_EQ(heldTarget(), (std::array<float, 3>{5, 5, 5}));
    const CommandRun second = deltactl(QStringList{"replay", header} + at());
    EXPECT_EQ(second.code, 0) << second.err.toStdString();
    EXPECT_EQ(lines(second.out).size(), 3) << second.out.toStdString();
    EXPECT_EQ(heldTarget(), (std::array<float, 3>{7, 8, 9}));
}

struct BadFile {
    const char* name;
    const char* content;
    int line;          ///< the line the message must name
    const char* words; ///< part of the reason
};

void PrintTo(const BadFile& b, std::ostream* os) {
    *os << b.name;
}

class DeltactlBadCsv : public DeltactlAgainstDeltasim,
                       public ::testing::WithParamInterface<BadFile> {};

TEST_P(DeltactlBadCsv, Exits2WithFileLineReasonAndSendsNothing) {
    const BadFile& bad = GetParam();
    const QString path = writeCsv(QString::fromLatin1(bad.name) + ".csv", bad.content);
    const int before = connections();
    const CommandRun run = deltactl(QStringList{"replay", path} + at());
    EXPECT_EQ(run.code, 2);
    const QString prefix = path + ':' + QString::number(bad.line) + ": ";
    ASSERT_FALSE(lines(run.err).isEmpty());
    EXPECT_TRUE(lines(run.err).first().startsWith(prefix))
        << run.err.toStdString() << " (expected " << prefix.toStdString() << "…)";
    EXPECT_TRUE(run.err.contains(QString::fromLatin1(bad.words), Qt::CaseInsensitive))
        << run.err.toStdString();
    EXPECT_TRUE(run.out.isEmpty()) << run.out.toStdString();
    EXPECT_EQ(connections(), before) << "deltactl connected: " << robot.log().toStdString();
    EXPECT_EQ(heldTarget(), (std::array<float, 3>{0, 0, 0})); // untouched since start
}

INSTANTIATE_TEST_SUITE_P(
    Files, DeltactlBadCsv,
    ::testing::Values(
        BadFile{"NonNumeric",
                "point,a1,a2,a3,v1,v2,v3\nP[1],10,20,30,0,0,0\nP[2],10,abc,30,0,0,0\n", 3, "abc"},
        BadFile{"NaN", "P[1],10,20,30,0,0,0,\nP[2],nan,20,30,0,0,0,\n", 2, "a1"},
        BadFile{"BeyondLimit", "point,a1,a2,a3\nP[1],10,20,30\nP[2],0,0,0\nP[3],10,95,30\n", 4,
                "joint 2"},
        BadFile{"WrongColumnCount", "point,a1,a2,a3,v1,v2,v3\nP[1],10,20\n", 2, "column"}),
    [](const auto& p) { return std::string(p.param.name); });

TEST_F(DeltactlAgainstDeltasim, MonitorCountPrintsThatManyLines) {
    ASSERT_EQ(deltactl(QStringList{"move", "10", "20", "30"} + at()).code, 0);
    const CommandRun run = deltactl(QStringList{"monitor", "--count", "3"} + at());
    EXPECT_EQ(run.code, 0) << run.err.toStdString();
    const QStringList printed = lines(run.out);
    ASSERT_EQ(printed.size(), 3) << run.out.toStdString();
    for (const QString& line : printed) {
        // θ1 θ2 θ3 x y z, then the flags: the robot rests at the last move's target.
        EXPECT_TRUE(line.startsWith(QStringLiteral("10.000 20.000 30.000 "))) << line.toStdString();
        EXPECT_TRUE(line.contains(QStringLiteral("reached=1"))) << line.toStdString();
    }
}

/// deltasim serves ABCD; deltactl told another word order reads garbled floats. The link sees
/// that the robot's x, y, z are not the FK of its angles (deltactl's --geometry) and gives up:
/// exit 3 with the reason, never "reached".
class DeltactlWrongWordOrder : public DeltactlAgainstDeltasim,
                               public ::testing::WithParamInterface<const char*> {};

TEST_P(DeltactlWrongWordOrder, MoveExits3AndNeverSaysReached) {
    const CommandRun run = deltactl(
        QStringList{"move", "10", "20", "30", "--word-order", QString::fromLatin1(GetParam())} +
        at());
    EXPECT_EQ(run.code, 3) << run.err.toStdString();
    EXPECT_TRUE(run.err.startsWith(
        QStringLiteral("error: the robot's values do not match: wrong float word order?")))
        << run.err.toStdString();
    EXPECT_FALSE(run.out.contains(QStringLiteral("reached"))) << run.out.toStdString();
    EXPECT_EQ(heldTarget(), (std::array<float, 3>{0, 0, 0})); // nothing was sent
}

TEST_P(DeltactlWrongWordOrder, ReplayExits3AndReachesNoPoint) {
    const QString csv = writeCsv(QStringLiteral("points.csv"), "P[1],10,20,30,0,0,0,\n");
    const CommandRun run = deltactl(
        QStringList{"replay", csv, "--word-order", QString::fromLatin1(GetParam())} + at());
    EXPECT_EQ(run.code, 3) << run.err.toStdString();
    EXPECT_TRUE(run.err.contains(QStringLiteral("wrong float word order?")))
        << run.err.toStdString();
    EXPECT_FALSE(run.out.contains(QStringLiteral("reached"))) << run.out.toStdString();
}

// BADC is left out: the x, y, z of the robot's start pose read almost right in it (−97.05 mm
// is 0xC2C2…, a palindrome in its first word), so see BadcIsNeverReached.
INSTANTIATE_TEST_SUITE_P(Orders, DeltactlWrongWordOrder, ::testing::Values("CDAB", "DCBA"),
                         [](const auto& p) { return std::string(p.param); });

TEST_F(DeltactlAgainstDeltasim, BadcIsNeverReached) {
    // The target's floats arrive garbled, and the robot refuses them (or the link sees the
    // mismatch): either way an error, never "reached".
    const CommandRun run =
        deltactl(QStringList{"move", "10", "20", "30", "--word-order", "BADC"} + at());
    EXPECT_TRUE(run.code == 2 || run.code == 3) << run.code << ": " << run.err.toStdString();
    EXPECT_TRUE(run.err.startsWith(QStringLiteral("error: "))) << run.err.toStdString();
    EXPECT_FALSE(run.out.contains(QStringLiteral("reached"))) << run.out.toStdString();
}

TEST(DeltactlUntrustworthyRobot, NonFiniteFeedbackExits3AndNeverSaysReached) {
    // An independent pymodbus robot whose actual θ1 reads NaN.
    QTemporaryDir dir;
    deltalab::test::PeerProcess peer;
    ASSERT_TRUE(peer.start(QStringLiteral("/usr/bin/python3"),
                           {deltalab::test::robotPeerScript(), QStringLiteral("--nan-feedback"),
                            QStringLiteral("--log"), dir.filePath(QStringLiteral("w.log")),
                            QStringLiteral("--lifetime"), QStringLiteral("60")}))
        << peer.log().toStdString();
    const CommandRun run = deltactl({"move", "10", "20", "30", "--host", "127.0.0.1", "--port",
                                     QString::number(peer.port()), "--timeout", "10"});
    EXPECT_EQ(run.code, 3) << run.err.toStdString();
    EXPECT_TRUE(run.err.contains(QStringLiteral("non-finite value"))) << run.err.toStdString();
    EXPECT_FALSE(run.out.contains(QStringLiteral("reached"))) << run.out.toStdString();
}

TEST_F(DeltactlAgainstDeltasim, AUnitTheRobotDoesNotServeIsNamedNotNoConnection) {
    // deltasim answers other unit ids with exception 0B: TCP connected, but not this unit.
    const CommandRun run = deltactl({"move", "10", "20", "30", "--unit", "7", "--host", "127.0.0.1",
                                     "--port", QString::number(robot.port()), "--timeout", "1"});
    EXPECT_EQ(run.code, 3) << run.err.toStdString();
    EXPECT_TRUE(run.err.contains(
        QStringLiteral("unit 7 does not answer (exception 0B, gateway target failed")))
        << run.err.toStdString();
}

/// A raw-socket server on 127.0.0.1 that answers every request with `reply(request)`.
class RawServer {
public:
    explicit RawServer(std::function<QByteArray(const QByteArray&)> reply)
        : m_reply(std::move(reply)) {
        QObject::connect(&m_server, &QTcpServer::newConnection, &m_server, [this] {
            while (QTcpSocket* s = m_server.nextPendingConnection()) {
                QObject::connect(s, &QTcpSocket::readyRead, s, [this, s] {
                    m_buffer += s->readAll();
                    while (m_buffer.size() >= 7) {
                        const int length = (static_cast<unsigned char>(m_buffer[4]) << 8) |
                                           static_cast<unsigned char>(m_buffer[5]);
                        if (m_buffer.size() < 6 + length) {
                            break;
                        }
                        s->write(m_reply(m_buffer.left(6 + length)));
                        m_buffer.remove(0, 6 + length);
                    }
                });
            }
        });
        EXPECT_TRUE(m_server.listen(QHostAddress::LocalHost, 0));
    }
    quint16 port() const { return m_server.serverPort(); }

private:
    QTcpServer m_server;
    QByteArray m_buffer;
    std::function<QByteArray(const QByteArray&)> m_reply;
};

TEST(DeltactlMalformedReplies, AWrongTransactionIdIsAMalformedReplyNotNoConnection) {
    // Answers every request with exception 04, but under another transaction id.
    RawServer server([](const QByteArray& request) {
        QByteArray r = request.left(7);
        r[0] = static_cast<char>(request[0] ^ 0x5A);
        r[4] = 0;
        r[5] = 3;
        r += static_cast<char>(request[7] | 0x80);
        r += static_cast<char>(4);
        return r;
    });
    const CommandRun run = deltactl({"move", "10", "20", "30", "--host", "127.0.0.1", "--port",
                                     QString::number(server.port()), "--timeout", "2"});
    EXPECT_EQ(run.code, 3) << run.err.toStdString();
    EXPECT_TRUE(run.err.contains(QStringLiteral("malformed reply to the map detection")))
        << run.err.toStdString();
    EXPECT_TRUE(run.err.contains(QStringLiteral("wrong transaction id"))) << run.err.toStdString();
}

TEST(DeltactlMalformedReplies, ExceptionFourOnEverythingIsNamed) {
    RawServer server([](const QByteArray& request) {
        QByteArray r = request.left(7);
        r[4] = 0;
        r[5] = 3;
        r += static_cast<char>(request[7] | 0x80);
        r += static_cast<char>(4);
        return r;
    });
    const CommandRun run = deltactl({"move", "10", "20", "30", "--host", "127.0.0.1", "--port",
                                     QString::number(server.port()), "--timeout", "1"});
    EXPECT_EQ(run.code, 3) << run.err.toStdString();
    EXPECT_TRUE(run.err.contains(QStringLiteral(
        "the robot answered exception 04 (server device failure) to the map detection")))
        << run.err.toStdString();
}

TEST(DeltactlMalformedReplies, AShortReplyIsAMalformedReply) {
    // FC04 of 22 registers answered with a byte count of 44 but only 4 bytes of them.
    RawServer server([](const QByteArray& request) {
        QByteArray r = request.left(7);
        r[4] = 0;
        r[5] = 7;
        r += request[7];
        r += static_cast<char>(44);
        r += QByteArray(4, '\0');
        return r;
    });
    const CommandRun run = deltactl({"move", "10", "20", "30", "--host", "127.0.0.1", "--port",
                                     QString::number(server.port()), "--timeout", "2"});
    EXPECT_EQ(run.code, 3) << run.err.toStdString();
    EXPECT_TRUE(run.err.contains(QStringLiteral("malformed reply to the map detection")))
        << run.err.toStdString();
}

TEST(DeltactlIpv6, MoveReachesDeltasimOnTheIpv6Loopback) {
    {
        QTcpServer probe;
        if (!probe.listen(QHostAddress::LocalHostIPv6, 0)) {
            GTEST_SKIP() << "no ::1 on this machine";
        }
    }
    deltalab::test::PeerProcess robot;
    ASSERT_TRUE(
        robot.start(QStringLiteral(DELTASIM_BINARY),
                    {QStringLiteral("--bind"), QStringLiteral("::1"), QStringLiteral("--port"),
                     QStringLiteral("0"), QStringLiteral("--instant")}))
        << robot.log().toStdString();
    for (const char* host : {"::1", "[::1]"}) {
        const CommandRun run = deltactl({"move", "10", "20", "30", "--host", host, "--port",
                                         QString::number(robot.port()), "--timeout", "10"});
        EXPECT_EQ(run.code, 0) << host << ": " << run.err.toStdString();
        EXPECT_EQ(lines(run.out), QStringList{"reached 10.000 20.000 30.000"})
            << host << ": " << run.out.toStdString();
    }
}

class DeltactlNoServer : public ::testing::TestWithParam<const char*> {};

TEST_P(DeltactlNoServer, Exits3AfterItsTimeoutAndSaysWhy) {
    QTemporaryDir dir;
    const QString csv = dir.filePath(QStringLiteral("points.csv"));
    QFile f(csv);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("P[1],10,20,30,0,0,0,\n");
    f.close();
    const QString command = QString::fromLatin1(GetParam());
    QStringList args{command};
    if (command == QLatin1String("move")) {
        args << "10"
             << "20"
             << "30";
    } else if (command == QLatin1String("replay")) {
        args << csv;
    }
    args << "--host"
         << "127.0.0.1"
         << "--port" << QString::number(deltalab::test::freeLoopbackPort()) << "--timeout"
         << "1";
    const CommandRun run = deltactl(args);
    EXPECT_EQ(run.code, 3) << run.err.toStdString();
    EXPECT_TRUE(run.err.startsWith(QStringLiteral("error: "))) << run.err.toStdString();
    EXPECT_TRUE(run.out.isEmpty()) << run.out.toStdString();
    // It waited out its timeout (no wall clock asserted: the message says which limit ended
    // it) and says why: one sentence, the socket's reason as a clause of it.
    EXPECT_TRUE(run.err.contains(QStringLiteral("1.000 s"))) << run.err.toStdString();
    EXPECT_TRUE(run.err.contains(QStringLiteral("Connection refused"))) << run.err.toStdString();
    EXPECT_FALSE(run.err.contains(QStringLiteral(".;"))) << run.err.toStdString();
}

INSTANTIATE_TEST_SUITE_P(Commands, DeltactlNoServer, ::testing::Values("move", "replay", "monitor"),
                         [](const auto& p) { return std::string(p.param); });

/// A robot that refuses what deltactl validated: its own limits are narrower (exception 03,
/// exit 2 as for any target outside the limits), or it is a read-only observer port
/// (exception 01: not the user's input, exit 3).
class DeltactlRefused : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(dir.isValid());
        QFile config(dir.filePath(QStringLiteral("narrow.json")));
        ASSERT_TRUE(config.open(QIODevice::WriteOnly));
        config.write(R"({"limits": {"min": -10, "max": 60}})");
        config.close();
        observerPort = deltalab::test::freeLoopbackPort();
        ASSERT_TRUE(
            robot.start(QStringLiteral(DELTASIM_BINARY),
                        {QStringLiteral("--port"), QStringLiteral("0"), QStringLiteral("--instant"),
                         QStringLiteral("--config"), config.fileName(),
                         QStringLiteral("--observer-port"), QString::number(observerPort)}))
            << robot.log().toStdString();
    }

    QStringList at(quint16 port) const {
        return {QStringLiteral("--host"), QStringLiteral("127.0.0.1"), QStringLiteral("--port"),
                QString::number(port),    QStringLiteral("--timeout"), QStringLiteral("10")};
    }

    QString csv() {
        const QString path = dir.filePath(QStringLiteral("points.csv"));
        QFile f(path);
        EXPECT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("point,a1,a2,a3,v1,v2,v3\n"
                "P[1],10,20,30,0,0,0\n"
                "P[2],10,70,30,0,0,0\n" // inside deltactl's -20…89, outside the robot's -10…60
                "P[3],0,0,0,0,0,0\n");
        return path;
    }

    deltalab::test::PeerProcess robot;
    quint16 observerPort = 0;
    QTemporaryDir dir;
};

TEST_F(DeltactlRefused, MoveOutsideTheRobotsOwnLimitsExits2WithException3) {
    const CommandRun run = deltactl(QStringList{"move", "10", "70", "30"} + at(robot.port()));
    EXPECT_EQ(run.code, 2) << run.err.toStdString();
    EXPECT_TRUE(run.err.contains(QStringLiteral("refused the target: exception 3")))
        << run.err.toStdString();
}

TEST_F(DeltactlRefused, ReplayStopsAtTheRefusedRowAndExits2) {
    const CommandRun run = deltactl(QStringList{"replay", csv()} + at(robot.port()));
    EXPECT_EQ(run.code, 2) << run.err.toStdString();
    EXPECT_EQ(lines(run.out), QStringList{"row 1 of 3 reached"}) << run.out.toStdString();
    EXPECT_TRUE(run.err.contains(QStringLiteral("row 2"))) << run.err.toStdString();
}

TEST_F(DeltactlRefused, MoveOnAnObserverPortExits3WithException1) {
    const CommandRun run = deltactl(QStringList{"move", "10", "20", "30"} + at(observerPort));
    EXPECT_EQ(run.code, 3) << run.err.toStdString();
    EXPECT_TRUE(run.err.contains(QStringLiteral("exception 1 (illegal function)")))
        << run.err.toStdString();
}

TEST_F(DeltactlRefused, ReplayOnAnObserverPortExits3AndMonitorWorks) {
    const CommandRun replay = deltactl(QStringList{"replay", csv()} + at(observerPort));
    EXPECT_EQ(replay.code, 3) << replay.err.toStdString();
    EXPECT_TRUE(lines(replay.out).filter(QStringLiteral("reached")).isEmpty())
        << replay.out.toStdString();
    const CommandRun monitor = deltactl(QStringList{"monitor", "--count", "1"} + at(observerPort));
    EXPECT_EQ(monitor.code, 0) << monitor.err.toStdString();
    EXPECT_EQ(lines(monitor.out).size(), 1) << monitor.out.toStdString();
}

} // namespace
