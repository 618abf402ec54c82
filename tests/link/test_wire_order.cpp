/// The wire tells the truth, the GUI's way: ProgramDriver (what the Programming window runs
/// programs with) over a RobotLink, through a logging proxy (tests/support/fault_proxy.h) in
/// front of the virtual robot embedded in this process, all on 127.0.0.1. A program that
/// mixes RO/DO writes, waits and J/L moves puts exactly its order on the wire, every output
/// acknowledged, 50 runs out of 50; an output right before END is on the wire and acknowledged
/// when the driver says the program finished.

#include <memory>

#include <QSignalSpy>
#include <gtest/gtest.h>

#include <deltalab/core/tp_parser.h>
#include <deltalab/link/program_driver.h>
#include <deltalab/link/robot_link.h>
#include <deltalab/sim/virtual_robot_server.h>

#include "fault_proxy.h"
#include "link_test_support.h"
#include "qt_gtest.h"
#include "wire_order.h"

namespace deltalab::link {
namespace {

using test::FaultProxy;

constexpr int kRuns = 50;
constexpr int kRunLimitMs = 20000;

class ProgramDriverWireOrder : public ::testing::TestWithParam<LinkThread> {
protected:
    void SetUp() override {
        sim::SimConfig c = sim::SimConfig::labDefaults();
        c.timeFactor = 0; // instant
        server = std::make_unique<sim::VirtualRobotServer>(c);
        ASSERT_TRUE(server->listen(QHostAddress::LocalHost, 0))
            << server->errorString().toStdString();
        proxy = std::make_unique<FaultProxy>(server->serverPort());
        ASSERT_TRUE(proxy->listen()) << proxy->errorString().toStdString();
        link.connectTo(test::fastLoopbackSettings(proxy->port()));
        ASSERT_EVENTUALLY(link.state() == LinkState::Connected, 10000);
        driver = std::make_unique<ProgramDriver>(link, core::DeltaKinematics{});
        driver->setMotionTimeout(10000);
    }

    /// Runs `text` to its end; false when it did not end in time.
    bool run(const QString& text, bool* ok, QString* message) {
        const core::tp::ParseResult parsed = core::tp::TpParser::parse(text.toStdString());
        EXPECT_TRUE(parsed.ok()) << (parsed.ok() ? "" : parsed.problems.front().toString());
        QSignalSpy finished(driver.get(), &ProgramDriver::finished);
        if (driver->start(parsed.program, {}) != core::tp::RunResult::Ok) {
            return false;
        }
        if (finished.isEmpty() && !finished.wait(kRunLimitMs)) {
            return false;
        }
        *ok = finished.first().at(0).toBool();
        *message = finished.first().at(1).toString();
        return true;
    }

    std::unique_ptr<sim::VirtualRobotServer> server;
    std::unique_ptr<FaultProxy> proxy;
    RobotLink link{GetParam()};
    std::unique_ptr<ProgramDriver> driver;
};

TEST_P(ProgramDriverWireOrder, EveryRunPutsTheProgramsOrderOnTheWireEveryOutputAcknowledged) {
    std::size_t from = 0;
    for (int i = 1; i <= kRuns; ++i) {
        bool ok = false;
        QString message;
        ASSERT_TRUE(run(test::wireOrderProgram(), &ok, &message)) << "run " << i << " hung";
        ASSERT_TRUE(ok) << "run " << i << ": " << message.toStdString();
        const std::vector<FaultProxy::Request> mine(
            proxy->requests().begin() + static_cast<std::ptrdiff_t>(from), proxy->requests().end());
        from = proxy->requests().size();
        QStringList unacknowledged;
        ASSERT_EQ(test::wireOrderSeen(mine, &unacknowledged), test::wireOrderExpected())
            << "run " << i;
        ASSERT_TRUE(unacknowledged.isEmpty())
            << "run " << i << ": " << unacknowledged.join(", ").toStdString();
    }
}

TEST_P(ProgramDriverWireOrder, TheOutputBeforeEndIsAcknowledgedWhenTheProgramFinishes) {
    bool ok = false;
    QString message;
    ASSERT_TRUE(run(QStringLiteral("DO[5]=ON ;\nEND ;\n"), &ok, &message));
    ASSERT_TRUE(ok) << message.toStdString();
    // Already on the robot when `finished` came, not merely queued.
    std::vector<bool> coil;
    ASSERT_EQ(server->registers().readCoils(core::regs::kCoilDigitalOutputs + 4, 1, &coil),
              sim::modbus::ExceptionCode::None);
    EXPECT_TRUE(coil.at(0));
    QStringList unacknowledged;
    EXPECT_EQ(test::wireOrderSeen(proxy->requests(), &unacknowledged),
              QStringList{QStringLiteral("DO[5]=ON")});
    EXPECT_TRUE(unacknowledged.isEmpty());
}

INSTANTIATE_TEST_SUITE_P(Threads, ProgramDriverWireOrder,
                         ::testing::Values(LinkThread::Own, LinkThread::Caller),
                         test::linkThreadName);

} // namespace
} // namespace deltalab::link
