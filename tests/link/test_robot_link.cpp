/// RobotLink against an independent Modbus server (pymodbus, tests/link/peers/robot_peer.py)
/// and against broken servers, all on 127.0.0.1.

#include <QFile>
#include <QSignalSpy>
#include <QTcpServer>
#include <QTcpSocket>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>

#include <deltalab/link/robot_link.h>

#include "link_test_support.h"
#include "peer_process.h"
#include "qt_gtest.h"

namespace deltalab::link {
namespace {

using core::regs::WordOrder;

/// A pymodbus robot and a RobotLink connected to it.
class LinkAgainstPeer : public ::testing::Test {
protected:
    bool startPeer(const QStringList& extra = {}, quint16 port = 0) {
        logPath = dir.filePath(QStringLiteral("writes.log"));
        QStringList args{
            test::robotPeerScript(),      QStringLiteral("--log"), logPath,
            QStringLiteral("--lifetime"), QStringLiteral("60"),    QStringLiteral("--port"),
            QString::number(port)};
        args += extra;
        return peer.start(QStringLiteral("/usr/bin/python3"), args);
    }

    static LinkSettings settingsFor(quint16 port) { return test::fastLoopbackSettings(port); }

    bool connectLink(const LinkSettings& s) {
        QSignalSpy mapSpy(&link, &RobotLink::mapDetected);
        link.connectTo(s);
        return mapSpy.wait(10000) || link.state() == LinkState::Connected;
    }

    /// Lines of the peer's write log that start with `prefix`.
    QStringList logLines(const QString& prefix = QStringLiteral("hr 0 ")) const {
        QFile f(logPath);
        QStringList out;
        if (f.open(QIODevice::ReadOnly)) {
            for (const QString& line : QString::fromLatin1(f.readAll()).split('\n')) {
                if (line.startsWith(prefix)) {
                    out << line;
                }
            }
        }
        return out;
    }

    QTemporaryDir dir;
    QString logPath;
    test::PeerProcess peer;
    RobotLink link;
};

TEST_F(LinkAgainstPeer, DetectsTheExtendedMapAndPollsFeedback) {
    ASSERT_TRUE(startPeer()) << peer.log().toStdString();
    ASSERT_TRUE(connectLink(settingsFor(peer.port())));
    EXPECT_EQ(link.mapSupport(), MapSupport::Extended);
    QSignalSpy feedback(&link, &RobotLink::feedbackReceived);
    ASSERT_TRUE(feedback.wait(5000));
    EXPECT_TRUE(link.lastFeedback().hasActuals);
    EXPECT_EQ(link.state(), LinkState::Connected);
}

struct OrderCase {
    const char* name;
    WordOrder order;
    /// 123.456f is 0x42F6E979: the two registers each order must put on the wire.
    const char* expectedFirstFloat;
};

void PrintTo(const OrderCase& c, std::ostream* os) {
    *os << c.name;
}

class LinkWordOrder : public LinkAgainstPeer, public ::testing::WithParamInterface<OrderCase> {};

TEST_P(LinkWordOrder, PeerReceivesExactlyTheFloatsSent) {
    ASSERT_TRUE(startPeer()) << peer.log().toStdString();
    LinkSettings s = settingsFor(peer.port());
    s.wordOrder = GetParam().order;
    ASSERT_TRUE(connectLink(s));
    QSignalSpy reached(&link, &RobotLink::positionReached);
    link.sendJointTarget({123.456, -7.25, 0.0}, {30.0, 0.0, 0.0}, 4242);
    ASSERT_TRUE(reached.wait(5000));
    EXPECT_EQ(reached.first().first().value<quint16>(), 4242);
    const QStringList writes = logLines();
    ASSERT_EQ(writes.size(), 1);
    const QStringList words = writes.first().split(' ').mid(2);
    ASSERT_EQ(words.size(), 14); // target, speeds, sequence, override in one FC16
    const QString first = words[0] + ' ' + words[1];
    EXPECT_EQ(first, QString::fromLatin1(GetParam().expectedFirstFloat));
    // −7.25f = 0xC0E80000 and 30.0f = 0x41F00000 decode back exactly in the chosen order.
    EXPECT_EQ(core::regs::decodeFloat(words[2].toUShort(), words[3].toUShort(), GetParam().order),
              -7.25f);
    EXPECT_EQ(core::regs::decodeFloat(words[6].toUShort(), words[7].toUShort(), GetParam().order),
              30.0f);
    EXPECT_EQ(words[12].toInt(), 4242);
    EXPECT_EQ(words[13].toInt(), 100);
}

INSTANTIATE_TEST_SUITE_P(Orders, LinkWordOrder,
                         ::testing::Values(OrderCase{"ABCD", WordOrder::ABCD, "17142 59769"},
                                           OrderCase{"CDAB", WordOrder::CDAB, "59769 17142"},
                                           OrderCase{"BADC", WordOrder::BADC, "63042 31209"},
                                           OrderCase{"DCBA", WordOrder::DCBA, "31209 63042"}),
                         [](const auto& p) { return std::string(p.param.name); });

TEST_F(LinkAgainstPeer, OriginalBlockOnlyPeerIsDrivenInReducedMode) {
    ASSERT_TRUE(startPeer({QStringLiteral("--original")})) << peer.log().toStdString();
    LinkSettings s = settingsFor(peer.port());
    s.settleDelayMs = 300;
    ASSERT_TRUE(connectLink(s));
    EXPECT_EQ(link.mapSupport(), MapSupport::Original);
    QSignalSpy accepted(&link, &RobotLink::targetAccepted);
    QSignalSpy reached(&link, &RobotLink::positionReached);
    QElapsedTimer clock;
    clock.start();
    link.sendJointTarget({10.0, 20.0, 30.0}, {0, 0, 0}, 7);
    ASSERT_TRUE(accepted.wait(5000));
    const qint64 acceptedAt = clock.elapsed();
    ASSERT_TRUE(reached.wait(5000));
    // The peer sets reached at once, but the flag is trusted only after the settle delay.
    EXPECT_GE(clock.elapsed() - acceptedAt, 250);
    const QStringList writes = logLines();
    ASSERT_EQ(writes.size(), 1);
    EXPECT_EQ(writes.first().split(' ').size(), 2 + 6); // only holding 0–5
    EXPECT_FALSE(link.lastFeedback().hasActuals);
}

TEST_F(LinkAgainstPeer, RefusedTargetReportsTheServersException) {
    ASSERT_TRUE(startPeer({QStringLiteral("--refuse-targets")})) << peer.log().toStdString();
    ASSERT_TRUE(connectLink(settingsFor(peer.port())));
    QSignalSpy refused(&link, &RobotLink::targetRefused);
    QSignalSpy reached(&link, &RobotLink::positionReached);
    link.sendJointTarget({10.0, 20.0, 30.0}, {0, 0, 0}, 9);
    ASSERT_TRUE(refused.wait(5000));
    EXPECT_EQ(refused.first().at(0).value<quint16>(), 9);
    EXPECT_EQ(refused.first().at(1).toInt(), 2); // pymodbus: illegal data address
    EXPECT_EQ(reached.count(), 0);
    EXPECT_EQ(link.state(), LinkState::Connected);
}

TEST_F(LinkAgainstPeer, CoilWriteReachesThePeer) {
    ASSERT_TRUE(startPeer()) << peer.log().toStdString();
    ASSERT_TRUE(connectLink(settingsFor(peer.port())));
    QSignalSpy written(&link, &RobotLink::coilWritten);
    link.writeCoil(core::regs::kCoilDigitalOutputs + 2, true); // DO[3]
    ASSERT_TRUE(written.wait(5000));
    EXPECT_TRUE(written.first().at(2).toBool());
    EXPECT_EQ(logLines(QStringLiteral("co ")), QStringList{QStringLiteral("co 18 1")});
}

TEST_F(LinkAgainstPeer, JogTargetsCoalesceAndTheLatestWins) {
    ASSERT_TRUE(startPeer()) << peer.log().toStdString();
    ASSERT_TRUE(connectLink(settingsFor(peer.port())));
    QSignalSpy reached(&link, &RobotLink::positionReached);
    for (int i = 1; i <= 50; ++i) {
        link.sendJointTarget({static_cast<double>(i), 0, 0}, {0, 0, 0}, static_cast<quint16>(i),
                             true);
    }
    ASSERT_EVENTUALLY(!reached.isEmpty() && reached.last().first().value<quint16>() == 50, 5000);
    const QStringList writes = logLines();
    EXPECT_LT(writes.size(), 50);
    ASSERT_FALSE(writes.isEmpty());
    const QStringList last = writes.last().split(' ').mid(2);
    EXPECT_EQ(core::regs::decodeFloat(last[0].toUShort(), last[1].toUShort()), 50.0f);
}

TEST_F(LinkAgainstPeer, TargetsThatAreNoJogStepsAreNeverDropped) {
    // A program's CNT moves issued faster than the wire carries them: every one goes out, in
    // order (dropping one would skip a point of the path).
    ASSERT_TRUE(startPeer()) << peer.log().toStdString();
    ASSERT_TRUE(connectLink(settingsFor(peer.port())));
    QSignalSpy reached(&link, &RobotLink::positionReached);
    for (int i = 1; i <= 50; ++i) {
        link.sendJointTarget({static_cast<double>(i), 0, 0}, {0, 0, 0}, static_cast<quint16>(i));
    }
    ASSERT_EVENTUALLY(!reached.isEmpty() && reached.last().first().value<quint16>() == 50, 5000);
    const QStringList writes = logLines();
    ASSERT_EQ(writes.size(), 50);
    for (int i = 1; i <= 50; ++i) {
        const QStringList w = writes[i - 1].split(' ').mid(2);
        EXPECT_EQ(core::regs::decodeFloat(w[0].toUShort(), w[1].toUShort()), static_cast<float>(i));
    }
}

TEST_F(LinkAgainstPeer, CoilWritesAndTargetsReachTheWireInTheOrderIssued) {
    // RO[1]=ON; RO[2]=OFF; RO[3]=ON; J …; DO[1]=ON; J …; J …: the robot must see the writes
    // in that order. Only the last two targets, issued back to back, may coalesce.
    ASSERT_TRUE(startPeer()) << peer.log().toStdString();
    ASSERT_TRUE(connectLink(settingsFor(peer.port())));
    QSignalSpy written(&link, &RobotLink::coilWritten);
    QSignalSpy reached(&link, &RobotLink::positionReached);
    link.writeCoil(core::regs::kCoilEffector, true);
    link.writeCoil(core::regs::kCoilRobotOutputs, false);
    link.writeCoil(core::regs::kCoilRobotOutputs + 1, true);
    link.sendJointTarget({10, 0, 0}, {0, 0, 0}, 1);
    link.writeCoil(core::regs::kCoilDigitalOutputs, true);
    link.sendJointTarget({20, 0, 0}, {0, 0, 0}, 2);
    link.sendJointTarget({30, 0, 0}, {0, 0, 0}, 3);
    ASSERT_EVENTUALLY(written.count() == 4 && !reached.isEmpty() &&
                          reached.last().first().value<quint16>() == 3,
                      5000);
    for (const auto& w : written) {
        EXPECT_TRUE(w.at(2).toBool()) << w.at(3).toString().toStdString();
    }
    QStringList order;
    for (const QString& line : logLines(QString())) {
        if (line.startsWith(QStringLiteral("co "))) {
            order << line;
        } else if (line.startsWith(QStringLiteral("hr 0 "))) {
            const QStringList words = line.split(' ').mid(2);
            order << QStringLiteral("target %1")
                         .arg(static_cast<double>(
                             core::regs::decodeFloat(words[0].toUShort(), words[1].toUShort())));
        }
    }
    order.removeAll(QStringLiteral("target 20")); // it may or may not have gone before 30
    EXPECT_EQ(order,
              (QStringList{"co 0 1", "co 3 0", "co 4 1", "target 10", "co 16 1", "target 30"}))
        << order.join(QStringLiteral(", ")).toStdString();
}

TEST_F(LinkAgainstPeer, ServerAbsentAtConnectIsRetriedUntilItAppears) {
    const quint16 port = test::freeLoopbackPort();
    QSignalSpy states(&link, &RobotLink::stateChanged);
    link.connectTo(settingsFor(port));
    // connecting, refused + retry, connecting again, ...: the state at any moment may be either,
    // so look for the retry among the changes seen, not in the current one.
    const auto sawRetry = [&] {
        for (const QList<QVariant>& change : states) {
            if (change.at(1).toString().contains(QStringLiteral("retrying"))) {
                return true;
            }
        }
        return false;
    };
    ASSERT_EVENTUALLY(states.count() >= 3 && sawRetry(), 5000);
    EXPECT_NE(link.state(), LinkState::Connected);
    ASSERT_TRUE(startPeer({}, port)) << peer.log().toStdString();
    ASSERT_EVENTUALLY((link.state()) == (LinkState::Connected), 10000);
}

TEST(LinkFault, ServerThatNeverAnswersTimesOutAndReconnects) {
    // Accepts connections and reads requests, but never replies.
    QTcpServer silent;
    ASSERT_TRUE(silent.listen(QHostAddress::LocalHost, 0));
    int connections = 0;
    QObject::connect(&silent, &QTcpServer::newConnection, &silent, [&] {
        while (QTcpSocket* s = silent.nextPendingConnection()) {
            ++connections;
            QObject::connect(s, &QTcpSocket::readyRead, s, [s] { s->readAll(); });
        }
    });
    RobotLink link;
    LinkSettings s;
    s.host = QStringLiteral("127.0.0.1");
    s.port = silent.serverPort();
    s.timeoutMs = 150;
    s.maxConsecutiveTimeouts = 2;
    s.reconnectMinMs = 50;
    link.connectTo(s);
    // Detection never completes; after two timeouts the link drops and reconnects.
    ASSERT_EVENTUALLY(connections >= 2, 10000);
    EXPECT_NE(link.state(), LinkState::Connected);
    link.disconnectFrom();
    ASSERT_EVENTUALLY((link.state()) == (LinkState::Disconnected), 5000);
}

TEST(LinkFault, DisconnectStopsReconnecting) {
    RobotLink link;
    LinkSettings s;
    s.host = QStringLiteral("127.0.0.1");
    s.port = test::freeLoopbackPort();
    s.reconnectMinMs = 20;
    link.connectTo(s);
    ASSERT_EVENTUALLY(link.state() == LinkState::Connecting, 5000);
    link.disconnectFrom();
    ASSERT_EVENTUALLY((link.state()) == (LinkState::Disconnected), 5000);
    QSignalSpy states(&link, &RobotLink::stateChanged);
    EXPECT_FALSE(states.wait(300)); // no further attempts
}

} // namespace
} // namespace deltalab::link
