/// The wire tells the truth: `deltactl run` of a program that mixes RO/DO writes, waits and
/// J/L moves puts exactly the program's order on the wire, every output acknowledged by the
/// robot — including the one right before END — 50 runs out of 50. The real deltactl and
/// deltasim programs, with a logging proxy (tests/support/fault_proxy.h) between them, all on
/// 127.0.0.1.

#include <QFile>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include "deltactl_process.h"
#include "fault_proxy.h"
#include "peer_process.h"
#include "wire_order.h"

namespace {

using deltalab::test::FaultProxy;

constexpr int kRuns = 50;

class DeltactlWireOrder : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(robot.start(
            QStringLiteral(DELTASIM_BINARY),
            {QStringLiteral("--port"), QStringLiteral("0"), QStringLiteral("--instant")}))
            << robot.log().toStdString();
        proxy = std::make_unique<FaultProxy>(robot.port());
        ASSERT_TRUE(proxy->listen()) << proxy->errorString().toStdString();
        ASSERT_TRUE(dir.isValid());
    }

    QString write(const QString& name, const QString& text) {
        const QString path = dir.filePath(name);
        QFile f(path);
        EXPECT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(text.toUtf8());
        return path;
    }

    QStringList at() const {
        return {QStringLiteral("--host"),    QStringLiteral("127.0.0.1"),
                QStringLiteral("--port"),    QString::number(proxy->port()),
                QStringLiteral("--timeout"), QStringLiteral("20")};
    }

    deltalab::test::PeerProcess robot;
    std::unique_ptr<FaultProxy> proxy;
    QTemporaryDir dir;
};

TEST_F(DeltactlWireOrder, EveryRunPutsTheProgramsOrderOnTheWireEveryOutputAcknowledged) {
    const QString program =
        write(QStringLiteral("wireorder.ls"), deltalab::test::wireOrderProgram());
    std::size_t from = 0;
    for (int run = 1; run <= kRuns; ++run) {
        const deltalab::test::CommandRun r =
            deltalab::test::deltactl(QStringList{QStringLiteral("run"), program} + at(), 60000);
        ASSERT_EQ(r.code, 0) << "run " << run << ": " << r.err.toStdString();
        EXPECT_TRUE(r.out.endsWith(QStringLiteral("END: 14 statements\n"))) << r.out.toStdString();
        // This run's requests only.
        QStringList unacknowledged;
        std::vector<FaultProxy::Request> mine(
            proxy->requests().begin() + static_cast<std::ptrdiff_t>(from), proxy->requests().end());
        from = proxy->requests().size();
        const QStringList seen = deltalab::test::wireOrderSeen(mine, &unacknowledged);
        ASSERT_EQ(seen, deltalab::test::wireOrderExpected()) << "run " << run;
        ASSERT_TRUE(unacknowledged.isEmpty())
            << "run " << run << ": " << unacknowledged.join(", ").toStdString();
    }
}

TEST_F(DeltactlWireOrder, AnOutputRightBeforeEndReachesTheRobotBeforeDeltactlExits) {
    // Replies held back: a deltactl that ended at END without waiting for the acknowledgement
    // would be gone (or not even have sent the write) before the reply could be handed to it.
    proxy->setReplyDelay(300);
    const QString program = write(QStringLiteral("last.ls"), QStringLiteral("RO[1]=ON ;\nEND ;\n"));
    const deltalab::test::CommandRun r =
        deltalab::test::deltactl(QStringList{QStringLiteral("run"), program} + at());
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    QStringList unacknowledged;
    const QStringList seen = deltalab::test::wireOrderSeen(proxy->requests(), &unacknowledged);
    EXPECT_EQ(seen, QStringList{QStringLiteral("RO[1]=ON")});
    EXPECT_TRUE(unacknowledged.isEmpty()) << unacknowledged.join(", ").toStdString();
}

TEST_F(DeltactlWireOrder, AnOutputTheRobotRefusesIsAnErrorAtItsLine) {
    // The proxy answers RO[2]'s write with exception 02, as a robot without that coil would.
    proxy->setRequestHook([this](const FaultProxy::Request& request) {
        if (request.functionCode == 5 && request.address == 3) {
            proxy->armFault(FaultProxy::Fault::Exception, 1, false, 2);
        }
    });
    const QString program =
        write(QStringLiteral("refused.ls"), QStringLiteral("RO[1]=ON ;\nRO[2]=ON ;\nEND ;\n"));
    const deltalab::test::CommandRun r =
        deltalab::test::deltactl(QStringList{QStringLiteral("run"), program} + at());
    EXPECT_NE(r.code, 0) << r.out.toStdString();
    EXPECT_TRUE(
        r.err.contains(program + QStringLiteral(":2: RO[2]=ON was not acknowledged by "
                                                "the robot: exception 02 (illegal data address)")))
        << r.err.toStdString();
    EXPECT_FALSE(r.out.contains(QStringLiteral("END:"))) << r.out.toStdString();
}

} // namespace
