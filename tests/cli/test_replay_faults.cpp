/// The fault campaign for `deltactl replay`: the real deltactl binary replays a CSV
/// through a FaultProxy in front of the real deltasim program, all on 127.0.0.1, under the same
/// schedule as the GUI link's campaign (tests/link/test_fault_campaign.cpp): exceptions 04 and
/// 06, truncated replies, an oversized frame, trailing garbage, a slow server, the proxy killed
/// and restarted, deltasim killed and restarted on the same port.
///
/// What deltactl replay does when the link drops mid-run (docs/design.md §8, "a dropped link pauses
/// work instead of skipping it"): the replay pauses at the unconfirmed point, reconnects on its
/// own, sends that point again and goes on; --timeout S bounds every wait — connecting, each
/// point's "reached", and each outage (S from the drop). So it either finishes with exit 0
/// having reached every point in order, or exits 3 within about S of the last sign of life.
/// It never hangs: the test kills it after a bound and fails.

#include <functional>
#include <map>
#include <memory>

#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <gtest/gtest.h>

#include <deltalab/core/register_map.h>

#include "fault_proxy.h"
#include "peer_process.h"
#include "qt_gtest.h"

namespace {

namespace regs = deltalab::core::regs;
using deltalab::test::FaultProxy;
using Fault = FaultProxy::Fault;

/// deltactl is killed (and the test fails) when it has not exited after this long.
constexpr int kProcessBoundMs = 90000;

struct Point {
    float a1, a2, a3;
};

/// The same N distinct reachable points as the link campaign [deg].
std::vector<Point> campaignPoints(int count) {
    std::vector<Point> out;
    for (int r = 0; r < count; ++r) {
        out.push_back({static_cast<float>(5.0 + (r * 7) % 35),
                       static_cast<float>(10.0 + (r * 11) % 30 + 0.25 * r),
                       static_cast<float>(15.0 + (r * 13) % 25)});
    }
    return out;
}

QByteArray csvOf(const std::vector<Point>& points) {
    QByteArray csv = "point,a1,a2,a3,v1,v2,v3\n";
    for (std::size_t r = 0; r < points.size(); ++r) {
        csv += QStringLiteral("P[%1],%2,%3,%4,0,0,0\n")
                   .arg(r + 1)
                   .arg(static_cast<double>(points[r].a1))
                   .arg(static_cast<double>(points[r].a2))
                   .arg(static_cast<double>(points[r].a3))
                   .toUtf8();
    }
    return csv;
}

/// The row of a target write, -1 when it is none of the file's points.
int rowOf(const FaultProxy::Request& r, const std::vector<Point>& points) {
    const float a1 = regs::decodeFloat(r.registers[0], r.registers[1]);
    const float a2 = regs::decodeFloat(r.registers[2], r.registers[3]);
    const float a3 = regs::decodeFloat(r.registers[4], r.registers[5]);
    for (std::size_t row = 0; row < points.size(); ++row) {
        if (points[row].a1 == a1 && points[row].a2 == a2 && points[row].a3 == a3) {
            return static_cast<int>(row);
        }
    }
    return -1;
}

/// Rows of the target writes: from row 0, each the same row again or the next, up to `last`.
::testing::AssertionResult inFileOrder(const FaultProxy& proxy, const std::vector<Point>& points,
                                       int last) {
    int previous = -1;
    int i = 0;
    for (const auto& r : proxy.requests()) {
        if (FaultProxy::touchesMoveBlockOtherwise(r)) {
            return ::testing::AssertionFailure() << "FC" << r.functionCode << " on the move block";
        }
        if (!FaultProxy::isTargetWrite(r)) {
            continue;
        }
        const int row = rowOf(r, points);
        if (row < 0) {
            return ::testing::AssertionFailure() << "write " << i << " is no point of the file";
        }
        if (row != previous && row != previous + 1) {
            return ::testing::AssertionFailure()
                   << "write " << i << " is row " << row << " after row " << previous;
        }
        previous = row;
        ++i;
    }
    if (previous != last) {
        return ::testing::AssertionFailure() << "the last write is row " << previous;
    }
    return ::testing::AssertionSuccess();
}

/// The "row k of N reached" lines, one per line (a string, so that gtest prints it readably).
std::string reachedLines(const QString& out) {
    QStringList rows;
    for (const QString& line : out.split(QLatin1Char('\n'), Qt::SkipEmptyParts)) {
        if (line.endsWith(QStringLiteral(" reached"))) {
            rows << line;
        }
    }
    return rows.join(QLatin1Char('\n')).toStdString();
}

std::string expectedReached(int upTo, int count) {
    QStringList rows;
    for (int r = 1; r <= upTo; ++r) {
        rows << QStringLiteral("row %1 of %2 reached").arg(r).arg(count);
    }
    return rows.join(QLatin1Char('\n')).toStdString();
}

class DeltactlReplayFaults : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(startRobot()) << robotLog().toStdString();
        proxy = std::make_unique<FaultProxy>(robotPort);
        ASSERT_TRUE(proxy->listen()) << proxy->errorString().toStdString();
    }

    bool startRobot() {
        robot = std::make_unique<deltalab::test::PeerProcess>();
        return robot->start(
            QStringLiteral(DELTASIM_BINARY),
            {QStringLiteral("--port"), QString::number(robotPort), QStringLiteral("--instant")});
    }
    QString robotLog() { return robot ? robot->log() : QString(); }

    QString writeCsv(const std::vector<Point>& points) {
        const QString path = dir.filePath(QStringLiteral("campaign.csv"));
        QFile f(path);
        EXPECT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(csvOf(points));
        return path;
    }

    /// Runs `deltactl replay` against the proxy with the event loop running (the proxy and the
    /// schedule need it); exit code, or -1 after kProcessBoundMs (killed).
    int replay(const QString& csv, int timeoutS) {
        QSignalSpy finished(&process, &QProcess::finished);
        process.start(QStringLiteral(DELTACTL_BINARY),
                      {QStringLiteral("replay"), csv, QStringLiteral("--host"),
                       QStringLiteral("127.0.0.1"), QStringLiteral("--port"),
                       QString::number(proxy->port()), QStringLiteral("--timeout"),
                       QString::number(timeoutS)});
        if (!QTest::qWaitFor([&] { return !finished.isEmpty(); }, kProcessBoundMs)) {
            process.kill();
            finished.wait(5000);
            out = QString::fromUtf8(process.readAllStandardOutput());
            err = QString::fromUtf8(process.readAllStandardError());
            return -1;
        }
        out = QString::fromUtf8(process.readAllStandardOutput());
        err = QString::fromUtf8(process.readAllStandardError());
        return process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
    }

    quint16 robotPort = deltalab::test::freeLoopbackPort();
    std::unique_ptr<deltalab::test::PeerProcess> robot;
    std::unique_ptr<FaultProxy> proxy;
    QTemporaryDir dir;
    QProcess process;
    QString out;
    QString err;
};

TEST_F(DeltactlReplayFaults, ReachesEveryPointInOrderThroughEveryFault) {
    constexpr int kPoints = 26;
    const std::vector<Point> points = campaignPoints(kPoints);
    bool robotRestarted = true;
    // deltactl's link: 500 ms per request, 3 timeouts in a row drop the connection.
    const std::map<int, std::function<void()>> schedule = {
        {2, [&] { proxy->armFault(Fault::Exception, 1, true, 6); }},
        {4, [&] { proxy->armFault(Fault::Exception, 2, true, 4); }},
        {6, [&] { proxy->armFault(Fault::Exception, 3, false, 4); }},
        {8, [&] { proxy->armFault(Fault::Truncate, 1, true); }},
        {10, [&] { proxy->armFault(Fault::TruncateAndClose, 1, true); }},
        {12, [&] { proxy->armFault(Fault::Oversized, 1, true); }},
        {14, [&] { proxy->armFault(Fault::TrailingGarbage, 1, true); }},
        {15,
         [&] { QTimer::singleShot(0, proxy.get(), [&] { proxy->armFault(Fault::Truncate, 1); }); }},
        {17,
         [&] {
             proxy->setReplyDelay(250);
             QTimer::singleShot(1000, proxy.get(), [&] { proxy->setReplyDelay(0); });
         }},
        {19,
         [&] {
             proxy->setReplyDelay(1200);
             QTimer::singleShot(2500, proxy.get(), [&] { proxy->setReplyDelay(0); });
         }},
        {21,
         [&] {
             proxy->kill();
             QTimer::singleShot(1200, proxy.get(), [&] { EXPECT_TRUE(proxy->restart()); });
         }},
        {23,
         [&] {
             robot->kill();
             robotRestarted = false;
             QTimer::singleShot(800, proxy.get(), [&] { robotRestarted = startRobot(); });
         }},
    };
    std::map<int, bool> fired;
    proxy->setRequestHook([&](const FaultProxy::Request& r) {
        if (!FaultProxy::isTargetWrite(r)) {
            return;
        }
        const int row = rowOf(r, points);
        const auto it = schedule.find(row);
        if (it != schedule.end() && !fired[row]) {
            fired[row] = true;
            it->second();
        }
    });

    const int code = replay(writeCsv(points), 15);
    ASSERT_NE(code, -1) << "deltactl replay hung; it printed:\n"
                        << out.toStdString() << err.toStdString();
    EXPECT_EQ(code, 0) << err.toStdString();
    EXPECT_EQ(fired.size(), schedule.size());
    EXPECT_TRUE(robotRestarted) << robotLog().toStdString();
    // Every point reached once, in order; on the wire only the file's points, in file order.
    EXPECT_EQ(reachedLines(out), expectedReached(kPoints, kPoints)) << out.toStdString();
    EXPECT_TRUE(inFileOrder(*proxy, points, kPoints - 1));
    // It lost the link and went on (a line each time), more than once.
    EXPECT_GE(out.count(QStringLiteral("link reconnecting")), 3) << out.toStdString();
    EXPECT_GE(proxy->connectionsAccepted(), 4);
}

TEST_F(DeltactlReplayFaults, LinkThatNeverComesBackExits3AfterTheTimeout) {
    const std::vector<Point> points = campaignPoints(6);
    proxy->setRequestHook([&](const FaultProxy::Request& r) {
        if (FaultProxy::isTargetWrite(r) && rowOf(r, points) == 3) {
            proxy->kill(); // and never restarted
        }
    });
    const int code = replay(writeCsv(points), 3);
    ASSERT_NE(code, -1) << "deltactl replay hung";
    EXPECT_EQ(code, 3) << out.toStdString() << err.toStdString();
    EXPECT_EQ(reachedLines(out), expectedReached(3, 6)) << out.toStdString();
    EXPECT_TRUE(err.contains(QStringLiteral("error: link lost at row 4 and not back in 3000 ms")))
        << err.toStdString();
    EXPECT_TRUE(inFileOrder(*proxy, points, 3));
}

TEST_F(DeltactlReplayFaults, EveryReplyTruncatedExits3NeverHangs) {
    // Half of every reply, forever: no request ever completes, so the link never even gets
    // connected (the map detection hangs each time); the watchdog and the timeout end it.
    const std::vector<Point> points = campaignPoints(3);
    proxy->armFault(Fault::Truncate, 1000000);
    const int code = replay(writeCsv(points), 3);
    ASSERT_NE(code, -1) << "deltactl replay hung";
    EXPECT_EQ(code, 3) << out.toStdString() << err.toStdString();
    EXPECT_TRUE(err.startsWith(QStringLiteral("error: no connection within 3.000 s")))
        << err.toStdString();
    EXPECT_TRUE(reachedLines(out).empty()) << out.toStdString();
    // Nothing but the map detection was ever sent.
    for (const auto& r : proxy->requests()) {
        EXPECT_EQ(r.functionCode, 4);
    }
    EXPECT_GE(proxy->connectionsAccepted(), 2); // it reconnected rather than wait forever
}

TEST_F(DeltactlReplayFaults, ServerBusyOnEveryTargetForAWhileStillReplaysEveryPoint) {
    // Found by the campaign: 06 (busy) on a target failed the replay with exit 2, "bad input".
    const std::vector<Point> points = campaignPoints(5);
    bool armed = false;
    proxy->setRequestHook([&](const FaultProxy::Request& r) {
        if (!armed && FaultProxy::isTargetWrite(r) && rowOf(r, points) == 1) {
            armed = true;
            proxy->armFault(Fault::Exception, 5, true, 6);
        }
    });
    const int code = replay(writeCsv(points), 10);
    ASSERT_NE(code, -1) << "deltactl replay hung";
    EXPECT_EQ(code, 0) << err.toStdString();
    EXPECT_EQ(reachedLines(out), expectedReached(5, 5)) << out.toStdString();
    EXPECT_TRUE(inFileOrder(*proxy, points, 4));
    int busy = 0;
    for (const auto& r : proxy->requests()) {
        busy += r.fault == Fault::Exception ? 1 : 0;
    }
    EXPECT_EQ(busy, 5);
}

TEST_F(DeltactlReplayFaults, ManyOutagesDoNotEndAReplayThatIsStillReachingPoints) {
    // Each point is sent, the link drops, comes back, the point is sent again… five times before
    // it is let through. A replay has no overall deadline (it used to have --timeout × (points
    // + 1), here 6 s, which these ten outages of ~0.75 s each outlast); each outage is well
    // within --timeout and the outages per point within the bound.
    const std::vector<Point> points = campaignPoints(2);
    constexpr int kOutagesPerPoint = 5;
    std::map<int, int> writes;
    proxy->setRequestHook([&](const FaultProxy::Request& r) {
        if (!FaultProxy::isTargetWrite(r) || proxy->killed()) {
            return;
        }
        if (++writes[rowOf(r, points)] <= kOutagesPerPoint) {
            proxy->kill(); // refused for 0.5 s: the link's backoff gets back in at ~0.75 s
            QTimer::singleShot(500, proxy.get(), [&] { EXPECT_TRUE(proxy->restart()); });
        }
    });
    const int code = replay(writeCsv(points), 2);
    ASSERT_NE(code, -1) << "deltactl replay hung";
    EXPECT_EQ(code, 0) << out.toStdString() << err.toStdString();
    EXPECT_EQ(reachedLines(out), expectedReached(2, 2)) << out.toStdString();
    EXPECT_EQ(writes[0], kOutagesPerPoint + 1);
    EXPECT_EQ(writes[1], kOutagesPerPoint + 1);
    EXPECT_EQ(out.count(QStringLiteral("resumed at row")), 2 * kOutagesPerPoint)
        << out.toStdString();
    EXPECT_TRUE(inFileOrder(*proxy, points, 1));
}

TEST_F(DeltactlReplayFaults, ALinkDroppingOnEveryResendEndsAfterTenOutagesAtItsRow) {
    // Row 2's target always gets half a reply and a closed connection: the link comes straight
    // back and the point is resent, forever — unless the outages per point are bounded.
    const std::vector<Point> points = campaignPoints(3);
    proxy->setRequestHook([&](const FaultProxy::Request& r) {
        if (FaultProxy::isTargetWrite(r) && rowOf(r, points) == 1 && proxy->armedCount() == 0) {
            proxy->armFault(Fault::TruncateAndClose, 1, true);
        }
    });
    const int code = replay(writeCsv(points), 10);
    ASSERT_NE(code, -1) << "deltactl replay hung";
    EXPECT_EQ(code, 3) << out.toStdString() << err.toStdString();
    EXPECT_EQ(reachedLines(out), expectedReached(1, 3)) << out.toStdString();
    EXPECT_TRUE(err.startsWith(
        QStringLiteral("error: the link dropped 11 times before row 2 was reached; link ")))
        << err.toStdString();
    EXPECT_TRUE(inFileOrder(*proxy, points, 1));
}

} // namespace
