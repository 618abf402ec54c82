/// RobotLink::readHoldingRegisters (and readInputRegisters) against the independent pymodbus robot
/// (tests/link/peers/robot_peer.py): the registers a target wrote read back as the peer holds
/// them, an address the peer lacks answers with its exception, and a read without a connection
/// still gets its answer.

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>

#include <deltalab/link/robot_link.h>

#include "peer_process.h"
#include "qt_gtest.h"

namespace deltalab::link {
namespace {

using core::regs::WordOrder;

class LinkReadRegisters : public ::testing::Test {
protected:
    bool startPeer(const QStringList& extra = {}) {
        QStringList args{test::robotPeerScript(),
                         QStringLiteral("--log"),
                         dir.filePath(QStringLiteral("writes.log")),
                         QStringLiteral("--lifetime"),
                         QStringLiteral("60"),
                         QStringLiteral("--port"),
                         QStringLiteral("0")};
        args += extra;
        return peer.start(QStringLiteral("/usr/bin/python3"), args);
    }

    bool connectLink(WordOrder order = WordOrder::ABCD) {
        LinkSettings s;
        s.host = QStringLiteral("127.0.0.1");
        s.port = peer.port();
        s.pollIntervalMs = 20;
        s.timeoutMs = 300;
        s.wordOrder = order;
        link.connectTo(s);
        return QTest::qWaitFor([this] { return link.state() == LinkState::Connected; }, 10000);
    }

    /// Waits for the answer to request `id`; its arguments, or an empty list on timeout.
    QList<QVariant> answerTo(QSignalSpy& spy, quint64 id) {
        QList<QVariant> found;
        auto look = [&] {
            for (const QList<QVariant>& args : spy) {
                if (args.at(0).value<quint64>() == id) {
                    found = args;
                    return true;
                }
            }
            return false;
        };
        return QTest::qWaitFor(look, 5000) ? found : QList<QVariant>{};
    }

    QTemporaryDir dir;
    test::PeerProcess peer;
    RobotLink link;
};

TEST_F(LinkReadRegisters, TargetRegistersReadBackAsThePeerHoldsThem) {
    ASSERT_TRUE(startPeer()) << peer.log().toStdString();
    ASSERT_TRUE(connectLink(WordOrder::CDAB));
    QSignalSpy reached(&link, &RobotLink::positionReached);
    link.sendJointTarget({123.456, -7.25, 30.0}, {0, 0, 0}, 31);
    ASSERT_TRUE(reached.wait(5000));

    QSignalSpy read(&link, &RobotLink::holdingRegistersRead);
    QSignalSpy traffic(&link, &RobotLink::trafficLogged);
    const quint64 id = link.readHoldingRegisters(core::regs::kHoldTarget, 14);
    const QList<QVariant> answer = answerTo(read, id);
    ASSERT_FALSE(answer.isEmpty());
    ASSERT_TRUE(answer.at(2).toBool()) << answer.at(3).toString().toStdString();
    const auto values = answer.at(1).value<QVector<quint16>>();
    ASSERT_EQ(values.size(), 14);
    // 123.456f = 0x42F6E979, in CDAB order on the wire: E979 42F6.
    EXPECT_EQ(values[0], 0xE979);
    EXPECT_EQ(values[1], 0x42F6);
    EXPECT_EQ(core::regs::decodeFloat(values[2], values[3], WordOrder::CDAB), -7.25f);
    EXPECT_EQ(core::regs::decodeFloat(values[4], values[5], WordOrder::CDAB), 30.0f);
    EXPECT_EQ(values[12], 31);  // sequence number
    EXPECT_EQ(values[13], 100); // override

    // The read appears in the traffic log as an FC03 of 14 registers from 0.
    bool logged = false;
    for (const QList<QVariant>& args : traffic) {
        const auto e = args.at(0).value<TrafficEntry>();
        logged = logged || (e.functionCode == 3 && e.address == 0 && e.count == 14 && e.ok);
    }
    EXPECT_TRUE(logged);
}

TEST_F(LinkReadRegisters, AddressThePeerLacksAnswersWithItsException) {
    ASSERT_TRUE(startPeer({QStringLiteral("--original")})) << peer.log().toStdString();
    ASSERT_TRUE(connectLink());
    QSignalSpy read(&link, &RobotLink::holdingRegistersRead);
    // The original block has only holding 0–5: the geometry block is not there.
    const quint64 id = link.readHoldingRegisters(core::regs::kParGeometry, 20);
    const QList<QVariant> answer = answerTo(read, id);
    ASSERT_FALSE(answer.isEmpty());
    EXPECT_FALSE(answer.at(2).toBool());
    EXPECT_TRUE(answer.at(1).value<QVector<quint16>>().isEmpty());
    EXPECT_EQ(answer.at(3).toString(), QStringLiteral("illegal data address"));
    EXPECT_EQ(link.state(), LinkState::Connected);

    // The link goes on working: the next read is answered too.
    const quint64 next = link.readHoldingRegisters(0, 6);
    const QList<QVariant> second = answerTo(read, next);
    ASSERT_FALSE(second.isEmpty());
    EXPECT_TRUE(second.at(2).toBool());
}

TEST_F(LinkReadRegisters, InputRegistersReadAsThePeerHoldsThemAndOnlyThereAnswered) {
    ASSERT_TRUE(startPeer()) << peer.log().toStdString();
    ASSERT_TRUE(connectLink());
    QSignalSpy inputs(&link, &RobotLink::inputRegistersRead);
    QSignalSpy holding(&link, &RobotLink::holdingRegistersRead);
    // The peer's map version (input 21) is 1.
    const quint64 id = link.readInputRegisters(core::regs::kInputCompletedSequence, 2);
    const QList<QVariant> answer = answerTo(inputs, id);
    ASSERT_FALSE(answer.isEmpty());
    ASSERT_TRUE(answer.at(2).toBool()) << answer.at(3).toString().toStdString();
    EXPECT_EQ(answer.at(1).value<QVector<quint16>>(), (QVector<quint16>{0, 1}));
    // It has no work cell (input 100…): its exception, and the link goes on.
    const quint64 cell = link.readInputRegisters(core::regs::kInputPlaced, 4);
    const QList<QVariant> refused = answerTo(inputs, cell);
    ASSERT_FALSE(refused.isEmpty());
    EXPECT_FALSE(refused.at(2).toBool());
    EXPECT_EQ(refused.at(3).toString(), QStringLiteral("illegal data address"));
    EXPECT_EQ(link.state(), LinkState::Connected);
    EXPECT_EQ(holding.count(), 0) << "an input read is never answered as a holding one";
}

TEST(LinkReadRegistersOffline, ReadWithoutAConnectionIsAnsweredNotConnected) {
    RobotLink link;
    QSignalSpy read(&link, &RobotLink::holdingRegistersRead);
    const quint64 first = link.readHoldingRegisters(core::regs::kParGeometry, 20);
    const quint64 second = link.readHoldingRegisters(0, 126); // more than FC03 allows
    EXPECT_NE(first, second);
    ASSERT_EVENTUALLY((read.count()) == (2), 5000);
    EXPECT_EQ(read.at(0).at(0).value<quint64>(), first);
    EXPECT_FALSE(read.at(0).at(2).toBool());
    EXPECT_EQ(read.at(0).at(3).toString(), QStringLiteral("not connected"));
    EXPECT_EQ(read.at(1).at(0).value<quint64>(), second);
    EXPECT_FALSE(read.at(1).at(2).toBool());
}

} // namespace
} // namespace deltalab::link
