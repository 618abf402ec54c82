/// deltactl stop end to end (docs/design.md §4.3, §8): the real binary against the real deltasim
/// program in real time, where HOLD (coil 10) halts a move under way; against independent
/// pymodbus robots without the coil (map version 1, the original block), where the pose the
/// robot reports goes as its target; and on a read-only observer port, which refuses it. What
/// the robot does afterwards is read with a plain QModbusTcpClient.

#include <array>
#include <memory>
#include <optional>

#include <QFile>
#include <QModbusReply>
#include <QModbusTcpClient>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>

#include <deltalab/core/register_map.h>

#include "deltactl_process.h"
#include "peer_process.h"
#include "qt_gtest.h"

namespace {

namespace regs = deltalab::core::regs;

using deltalab::test::CommandRun;
using deltalab::test::deltactl;
using deltalab::test::lines;

/// A plain Modbus client on 127.0.0.1:port, every call bounded.
class Probe {
public:
    explicit Probe(quint16 port) {
        m_client.setConnectionParameter(QModbusDevice::NetworkAddressParameter,
                                        QStringLiteral("127.0.0.1"));
        m_client.setConnectionParameter(QModbusDevice::NetworkPortParameter, port);
        m_client.setTimeout(1000);
        m_connected = m_client.connectDevice() &&
                      QTest::qWaitFor(
                          [&] { return m_client.state() == QModbusDevice::ConnectedState; }, 5000);
    }
    bool connected() const { return m_connected; }

    bool writeTarget(float a1, float a2, float a3) {
        QModbusDataUnit unit(QModbusDataUnit::HoldingRegisters, regs::kHoldTarget,
                             regs::kHoldTargetCount);
        const float angles[] = {a1, a2, a3};
        for (int k = 0; k < 3; ++k) {
            const auto w = regs::encodeFloat(angles[k]);
            unit.setValue(2 * k, w[0]);
            unit.setValue(2 * k + 1, w[1]);
        }
        return finished(m_client.sendWriteRequest(unit, regs::kDefaultUnitId)).has_value();
    }

    std::optional<QModbusDataUnit> read(QModbusDataUnit::RegisterType type, int address,
                                        quint16 count) {
        return finished(
            m_client.sendReadRequest(QModbusDataUnit(type, address, count), regs::kDefaultUnitId));
    }

    /// θ1 actual [deg], the status bits, and coils 1 (reached) and 10 (HOLD).
    struct State {
        float theta1 = 0;
        float theta2 = 0;
        quint16 status = 0;
        bool reached = false;
        bool hold = false;
    };
    std::optional<State> state() {
        const auto inputs = read(QModbusDataUnit::InputRegisters, 0, regs::kInputCount);
        const auto coils = read(QModbusDataUnit::Coils, 0, regs::kCoilHold + 1);
        if (!inputs || !coils) {
            return std::nullopt;
        }
        State s;
        s.theta1 = regs::decodeFloat(inputs->value(regs::kInputAngles),
                                     inputs->value(regs::kInputAngles + 1));
        s.theta2 = regs::decodeFloat(inputs->value(regs::kInputAngles + 2),
                                     inputs->value(regs::kInputAngles + 3));
        s.status = inputs->value(regs::kInputStatus);
        s.reached = coils->value(regs::kCoilReached) != 0;
        s.hold = coils->value(regs::kCoilHold) != 0;
        return s;
    }

private:
    std::optional<QModbusDataUnit> finished(QModbusReply* raw) {
        std::unique_ptr<QModbusReply> reply(raw);
        if (!reply || !QTest::qWaitFor([&] { return reply->isFinished(); }, 5000) ||
            reply->error() != QModbusDevice::NoError) {
            return std::nullopt;
        }
        return reply->result();
    }

    QModbusTcpClient m_client;
    bool m_connected = false;
};

QStringList at(quint16 port) {
    return {QStringLiteral("--host"), QStringLiteral("127.0.0.1"), QStringLiteral("--port"),
            QString::number(port),    QStringLiteral("--timeout"), QStringLiteral("10")};
}

TEST(DeltactlStop, HoldsDeltasimMidMoveShortOfItsTargetAndItNeverReportsReached) {
    deltalab::test::PeerProcess robot;
    ASSERT_TRUE(robot.start(QStringLiteral(DELTASIM_BINARY),
                            {QStringLiteral("--port"), QStringLiteral("0")})) // real time
        << robot.log().toStdString();
    Probe probe(robot.port());
    ASSERT_TRUE(probe.connected());
    ASSERT_TRUE(probe.writeTarget(85, 85, 85)); // 2.2 s at 40 °/s
    const CommandRun run = deltactl(QStringList{"stop"} + at(robot.port()));
    EXPECT_EQ(run.code, 0) << run.err.toStdString();
    EXPECT_EQ(lines(run.out), QStringList{"held (HOLD coil 10)"}) << run.out.toStdString();
    // It comes to rest, held, not reached, short of 85°.
    std::optional<Probe::State> s;
    ASSERT_EVENTUALLY((s = probe.state()) && (s->status & regs::kStatusMoving) == 0, 10000);
    EXPECT_TRUE(s->hold);
    EXPECT_NE(s->status & regs::kStatusHeld, 0);
    EXPECT_FALSE(s->reached);
    EXPECT_LT(s->theta1, 75.f) << "deltactl took most of the move to stop it";
    EXPECT_NEAR(s->theta2, s->theta1, 0.05) << "all joints stopped alike, on the path";
    // Still not reached a while later (a few polls): the robot stands where HOLD left it.
    for (int i = 0; i < 5; ++i) {
        ASSERT_TRUE((s = probe.state()));
        EXPECT_FALSE(s->reached);
    }
}

/// An independent pymodbus robot: map version 1 (no HOLD coil), or the original block.
struct PeerCase {
    const char* name;
    QStringList peerArgs;
    const char* printed;
};

class DeltactlStopWithoutHoldCoil : public ::testing::TestWithParam<PeerCase> {};

TEST_P(DeltactlStopWithoutHoldCoil, SendsThePoseTheRobotReportsAsItsTarget) {
    QTemporaryDir dir;
    const QString log = dir.filePath(QStringLiteral("writes.log"));
    deltalab::test::PeerProcess peer;
    ASSERT_TRUE(peer.start(QStringLiteral("/usr/bin/python3"),
                           QStringList{deltalab::test::robotPeerScript(), QStringLiteral("--log"),
                                       log, QStringLiteral("--lifetime"), QStringLiteral("60")} +
                               GetParam().peerArgs))
        << peer.log().toStdString();
    const CommandRun run = deltactl(QStringList{"stop"} + at(peer.port()));
    EXPECT_EQ(run.code, 0) << run.err.toStdString();
    EXPECT_EQ(lines(run.out), QStringList{QString::fromUtf8(GetParam().printed)})
        << run.out.toStdString();
    QFile f(log);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QStringList written = QString::fromLatin1(f.readAll()).split('\n', Qt::SkipEmptyParts);
    ASSERT_EQ(written.size(), 1) << f.fileName().toStdString();
    EXPECT_TRUE(written[0].startsWith(QStringLiteral("hr 0 "))) << written[0].toStdString();
}

INSTANTIATE_TEST_SUITE_P(
    Peers, DeltactlStopWithoutHoldCoil,
    ::testing::Values(
        // Version 1 reports its actual angles (0, 0, 0 here): they are the target.
        PeerCase{"MapVersion1",
                 {},
                 "held at 0.000 0.000 0.000 (sent as the target: the robot has no HOLD coil)"},
        // The original block reports no actual angles: the target it holds is all there is.
        PeerCase{
            "OriginalBlock",
            {QStringLiteral("--original"), QStringLiteral("--hold"), QStringLiteral("40,-5,30")},
            "held at 40.000 -5.000 30.000 (sent as the target: the robot has no HOLD "
            "coil)"}),
    [](const auto& p) { return std::string(p.param.name); });

TEST(DeltactlStop, AnObserverPortRefusesTheHoldAndExits3) {
    deltalab::test::PeerProcess robot;
    const quint16 observer = deltalab::test::freeLoopbackPort();
    ASSERT_TRUE(
        robot.start(QStringLiteral(DELTASIM_BINARY),
                    {QStringLiteral("--port"), QStringLiteral("0"), QStringLiteral("--instant"),
                     QStringLiteral("--observer-port"), QString::number(observer)}))
        << robot.log().toStdString();
    const CommandRun run = deltactl(QStringList{"stop"} + at(observer));
    EXPECT_EQ(run.code, 3) << run.err.toStdString();
    EXPECT_TRUE(run.err.startsWith(QStringLiteral("error: the robot did not take the HOLD: ")))
        << run.err.toStdString();
    EXPECT_TRUE(run.out.isEmpty()) << run.out.toStdString();
}

} // namespace
