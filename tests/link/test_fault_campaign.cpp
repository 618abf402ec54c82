/// The fault campaign for the GUI's link: RobotLink + ReplayDriver replay a point
/// list through a FaultProxy in front of the real deltasim program, all on 127.0.0.1, while a
/// scripted schedule hits them with every fault in turn — exceptions 04 and 06, truncated
/// replies (then silence, then a close), an oversized frame, trailing garbage, a slow server
/// (within and beyond the timeout), the proxy killed and restarted, and the deltasim process
/// itself killed and restarted on the same port. Outcomes only (no wall-clock speed): the
/// replay finishes, every point is reached once and in order, every target on the wire is a
/// validated point of the list in list order, and none goes out while the replay is paused on
/// a lost link. The FaultProxyLink tests pin the bugs the campaign found, one fault each.

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <vector>

#include <QSignalSpy>
#include <QTest>
#include <QTimer>
#include <gtest/gtest.h>

#include <deltalab/link/replay_driver.h>
#include <deltalab/link/robot_link.h>

#include "fault_proxy.h"
#include "link_test_support.h"
#include "peer_process.h"
#include "qt_gtest.h"

namespace deltalab::link {
namespace {

namespace regs = core::regs;
using test::FaultProxy;
using Fault = FaultProxy::Fault;

/// Generous bounds: CI runs this under ASan on a loaded 2-core machine.
constexpr int kConnectMs = 15000;
constexpr int kCampaignMs = 60000;

LinkSettings settingsFor(quint16 port) {
    LinkSettings s = test::fastLoopbackSettings(port);
    s.maxConsecutiveTimeouts = 3; // the campaign counts on three missed replies per reconnect
    return s;
}

/// N distinct reachable points (checked by the test), angles [deg].
core::PointList campaignPoints(int count) {
    core::PointList list;
    for (int r = 0; r < count; ++r) {
        const double a1 = 5.0 + (r * 7) % 35;
        const double a2 = 10.0 + (r * 11) % 30 + 0.25 * r;
        const double a3 = 15.0 + (r * 13) % 25;
        list.add({"P[" + std::to_string(r + 1) + "]", {a1, a2, a3}, {0, 0, 0}});
    }
    return list;
}

/// The joint target [deg] of a target write, as the wire carries it (ABCD floats).
std::array<float, 3> targetOf(const FaultProxy::Request& r) {
    std::array<float, 3> out{};
    for (int k = 0; k < 3; ++k) {
        out[static_cast<std::size_t>(k)] =
            regs::decodeFloat(r.registers[2 * k], r.registers[2 * k + 1]);
    }
    return out;
}

/// The row whose angles the target is (exactly, as floats), or -1 for none of the list's.
int rowOf(const std::array<float, 3>& target, const core::PointList& points) {
    for (std::size_t row = 0; row < points.size(); ++row) {
        bool same = true;
        for (int k = 0; k < 3; ++k) {
            same = same && target[static_cast<std::size_t>(k)] ==
                               static_cast<float>(points[row].anglesDeg[k]);
        }
        if (same) {
            return static_cast<int>(row);
        }
    }
    return -1;
}

/// Rows of every target write the proxy saw, in order (-1 for a target not in the list).
std::vector<int> targetRows(const FaultProxy& proxy, const core::PointList& points) {
    std::vector<int> rows;
    for (const auto& r : proxy.requests()) {
        if (FaultProxy::isTargetWrite(r)) {
            rows.push_back(rowOf(targetOf(r), points));
        }
    }
    return rows;
}

/// The list's rows in list order: starts at row 0, each write the same row again (a retry) or
/// the next one, ends at the last row, nothing outside the list.
::testing::AssertionResult inListOrder(const std::vector<int>& rows, int count) {
    if (rows.empty()) {
        return ::testing::AssertionFailure() << "no target written";
    }
    int previous = -1;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        if (rows[i] < 0) {
            return ::testing::AssertionFailure() << "write " << i << " is no point of the list";
        }
        if (rows[i] != previous && rows[i] != previous + 1) {
            return ::testing::AssertionFailure()
                   << "write " << i << " is row " << rows[i] << " after row " << previous;
        }
        previous = rows[i];
    }
    if (previous != count - 1) {
        return ::testing::AssertionFailure() << "the last write is row " << previous;
    }
    return ::testing::AssertionSuccess();
}

/// The deltasim program on a fixed port, so that it can be killed and started again there.
class Deltasim {
public:
    Deltasim()
        : m_port(test::freeLoopbackPort()) {}
    bool start() {
        m_process = std::make_unique<test::PeerProcess>();
        return m_process->start(
            QStringLiteral(DELTASIM_BINARY),
            {QStringLiteral("--port"), QString::number(m_port), QStringLiteral("--instant")});
    }
    void kill() { m_process->kill(); }
    quint16 port() const { return m_port; }
    QString log() { return m_process->log(); }

private:
    quint16 m_port;
    std::unique_ptr<test::PeerProcess> m_process;
};

// ---- the campaign ----------------------------------------------------------------------------

TEST(FaultCampaign, GuiReplayReachesEveryPointInOrderThroughEveryFault) {
    Deltasim robot;
    ASSERT_TRUE(robot.start()) << robot.log().toStdString();
    FaultProxy proxy(robot.port());
    ASSERT_TRUE(proxy.listen()) << proxy.errorString().toStdString();

    constexpr int kPoints = 26;
    const core::PointList points = campaignPoints(kPoints);
    ASSERT_FALSE(points.firstProblem(core::DeltaKinematics()).has_value());

    RobotLink link;
    QSignalSpy states(&link, &RobotLink::stateChanged);
    QSignalSpy traffic(&link, &RobotLink::trafficLogged);
    link.connectTo(settingsFor(proxy.port()));
    ASSERT_EVENTUALLY(link.state() == LinkState::Connected, kConnectMs);
    ReplayDriver driver(link);
    QSignalSpy events(&driver, &ReplayDriver::replayEvent);
    QSignalSpy ended(&driver, &ReplayDriver::replayEnded);

    // The student, as in the Position window (autoResume off): a lost link pauses the replay,
    // and Resume is pressed a moment after the link is back.
    int resumes = 0;
    QObject::connect(&driver, &ReplayDriver::replayEvent, &driver, [&](const core::ReplayEvent& e) {
        if (e.type == core::ReplayEventType::Paused) {
            QTimer::singleShot(150, &driver, [&] {
                if (driver.engine().state() == core::ReplayState::Paused &&
                    driver.resume() == core::ReplayResult::Ok) {
                    ++resumes;
                }
            });
        }
    });

    // The schedule: when a row's target is first seen on the wire, its fault is switched on.
    bool deltasimRestarted = true;
    const std::map<int, std::function<void()>> schedule = {
        {2, [&] { proxy.armFault(Fault::Exception, 1, true, 6); }},  // busy, this target
        {4, [&] { proxy.armFault(Fault::Exception, 2, true, 4); }},  // failure, and the retry
        {6, [&] { proxy.armFault(Fault::Exception, 3, false, 4); }}, // failure, reads too
        {8, [&] { proxy.armFault(Fault::Truncate, 1, true); }},      // half, then silence
        {10, [&] { proxy.armFault(Fault::TruncateAndClose, 1, true); }},
        {12, [&] { proxy.armFault(Fault::Oversized, 1, true); }},
        {14, [&] { proxy.armFault(Fault::TrailingGarbage, 1, true); }},
        {15,
         [&] { // the next request after this target (a poll read): half a reply, then silence
             QTimer::singleShot(0, &proxy, [&] { proxy.armFault(Fault::Truncate, 1, false); });
         }},
        {17,
         [&] { // slowed, within the 300 ms timeout
             proxy.setReplyDelay(150);
             QTimer::singleShot(1000, &proxy, [&] { proxy.setReplyDelay(0); });
         }},
        {19,
         [&] { // slowed beyond the timeout: timeouts, a reconnect
             proxy.setReplyDelay(700);
             QTimer::singleShot(1500, &proxy, [&] { proxy.setReplyDelay(0); });
         }},
        {21,
         [&] { // the proxy killed (connections dropped, new ones refused), then restarted
             proxy.kill();
             QTimer::singleShot(1200, &proxy, [&] { EXPECT_TRUE(proxy.restart()); });
         }},
        {23,
         [&] { // the deltasim process itself killed, and started again on the same port
             robot.kill();
             deltasimRestarted = false;
             QTimer::singleShot(800, &proxy, [&] { deltasimRestarted = robot.start(); });
         }},
    };
    std::map<int, bool> fired;
    int targetsWhilePaused = 0;
    proxy.setRequestHook([&](const FaultProxy::Request& r) {
        if (!FaultProxy::isTargetWrite(r)) {
            return;
        }
        const auto state = driver.engine().state();
        if (state == core::ReplayState::LinkLost || state == core::ReplayState::Paused) {
            ++targetsWhilePaused;
        }
        const int row = rowOf(targetOf(r), points);
        const auto it = schedule.find(row);
        if (it != schedule.end() && !fired[row]) {
            fired[row] = true;
            it->second();
        }
    });

    ASSERT_EQ(driver.start(points, core::DeltaKinematics()), core::ReplayResult::Ok);
    ASSERT_EVENTUALLY(!ended.isEmpty(), kCampaignMs);
    EXPECT_TRUE(ended.first().first().toBool()) << ended.first().at(1).toString().toStdString();

    // Every fault of the schedule happened, and the robot came back after its kill.
    EXPECT_EQ(fired.size(), schedule.size());
    EXPECT_TRUE(deltasimRestarted) << robot.log().toStdString();
    // No point skipped, none twice: the driver reached each row once, in order.
    std::vector<std::size_t> allRows(kPoints);
    for (std::size_t i = 0; i < allRows.size(); ++i) {
        allRows[i] = i;
    }
    EXPECT_EQ(test::reachedRows(events), allRows);
    EXPECT_EQ(driver.engine().pointsReached(), static_cast<std::size_t>(kPoints));
    // On the wire: only the list's points, in list order (a row may go again after a fault).
    EXPECT_TRUE(inListOrder(targetRows(proxy, points), kPoints));
    for (const auto& r : proxy.requests()) {
        EXPECT_FALSE(FaultProxy::touchesMoveBlockOtherwise(r)) << "FC" << r.functionCode;
        EXPECT_NE(r.functionCode, -1) << "a frame that is no Modbus request";
    }
    EXPECT_EQ(targetsWhilePaused, 0);

    // The faults were felt, and the link recovered from each: exceptions 04 and 06 and replies
    // abandoned by the watchdog on the traffic log, several reconnects, connected at the end.
    std::map<int, int> exceptions;
    int abandoned = 0;
    for (const auto& t : traffic) {
        const auto entry = t.first().value<TrafficEntry>();
        ++exceptions[entry.exceptionCode];
        abandoned += entry.error.contains(QStringLiteral("watchdog")) ? 1 : 0;
    }
    EXPECT_GT(exceptions[4], 0);
    EXPECT_GT(exceptions[6], 0);
    EXPECT_GT(abandoned, 0);
    int reconnects = 0;
    for (const auto& s : states) {
        reconnects += s.first().value<LinkState>() == LinkState::Reconnecting ? 1 : 0;
    }
    EXPECT_GE(reconnects, 4); // truncated ×3, slow, proxy killed, deltasim killed
    EXPECT_GE(resumes, 4);
    EXPECT_GE(proxy.connectionsAccepted(), 5);
    EXPECT_EQ(link.state(), LinkState::Connected);
    // And the restarted robot stands at the last point.
    QSignalSpy feedback(&link, &RobotLink::feedbackReceived);
    ASSERT_TRUE(feedback.wait(5000));
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(link.lastFeedback().anglesDeg[k], points[kPoints - 1].anglesDeg[k], 1e-3);
    }
}

// ---- one fault each: the bugs the campaign found, and the watchdog ----------------------------

class FaultProxyLink : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(robot.start()) << robot.log().toStdString();
        proxy = std::make_unique<FaultProxy>(robot.port());
        ASSERT_TRUE(proxy->listen()) << proxy->errorString().toStdString();
        link.connectTo(settingsFor(proxy->port()));
        ASSERT_EVENTUALLY(link.state() == LinkState::Connected, kConnectMs);
    }

    /// Target writes carrying `target` that the proxy saw.
    int writesOf(const std::array<float, 3>& target) const {
        int n = 0;
        for (const auto& r : proxy->requests()) {
            n += FaultProxy::isTargetWrite(r) && targetOf(r) == target ? 1 : 0;
        }
        return n;
    }

    Deltasim robot;
    std::unique_ptr<FaultProxy> proxy;
    RobotLink link;
};

TEST_F(FaultProxyLink, TruncatedReplyIsAbandonedByTheWatchdogAndTheLinkReconnects) {
    // docs/design.md §9: QModbusTcpClient stops its own timer once a reply's header is in, so half
    // a reply leaves the request hanging. The link's watchdog must give up on it, and after the
    // silence that follows (the stream is out of step) drop the connection and open a new one.
    QSignalSpy traffic(&link, &RobotLink::trafficLogged);
    QSignalSpy states(&link, &RobotLink::stateChanged);
    proxy->armFault(Fault::Truncate, 1, true);
    link.sendJointTarget({10, 20, 30}, {0, 0, 0}, 7);
    auto watchdogOnTheTarget = [&] {
        for (const auto& t : traffic) {
            const auto entry = t.first().value<TrafficEntry>();
            if (entry.functionCode == 16 && entry.error.contains(QStringLiteral("watchdog"))) {
                return true;
            }
        }
        return false;
    };
    ASSERT_EVENTUALLY(watchdogOnTheTarget(), kConnectMs);
    auto reconnected = [&] {
        for (const auto& st : states) {
            if (st.first().value<LinkState>() == LinkState::Reconnecting) {
                return true;
            }
        }
        return false;
    };
    ASSERT_EVENTUALLY(reconnected(), kConnectMs);
    ASSERT_EVENTUALLY(link.state() == LinkState::Connected, kConnectMs);
    EXPECT_GE(writesOf({10, 20, 30}), 2); // sent again on the silent connection
    EXPECT_GE(proxy->connectionsAccepted(), 2);
    // Unacknowledged at the drop, the target was discarded (its sender decides); sent again,
    // it arrives on the new connection.
    QSignalSpy reached(&link, &RobotLink::positionReached);
    link.sendJointTarget({10, 20, 30}, {0, 0, 0}, 8);
    ASSERT_EVENTUALLY(!reached.isEmpty(), kConnectMs);
    EXPECT_EQ(reached.first().first().value<quint16>(), 8);
}

class FaultProxyLinkBusy : public FaultProxyLink, public ::testing::WithParamInterface<int> {};

TEST_P(FaultProxyLinkBusy, TargetAnsweredBusyOrFailureIsSentAgainNotRefused) {
    // Found by the campaign: 04 / 06 on a target used to come out as targetRefused, which
    // failed the whole replay (and made deltactl exit 2, "bad input") for a busy server.
    QSignalSpy refused(&link, &RobotLink::targetRefused);
    QSignalSpy accepted(&link, &RobotLink::targetAccepted);
    QSignalSpy reached(&link, &RobotLink::positionReached);
    proxy->armFault(Fault::Exception, 2, true, GetParam());
    link.sendJointTarget({12, 22, 32}, {0, 0, 0}, 9);
    ASSERT_EVENTUALLY(!reached.isEmpty(), kConnectMs);
    EXPECT_EQ(reached.first().first().value<quint16>(), 9);
    EXPECT_TRUE(refused.isEmpty());
    EXPECT_EQ(accepted.count(), 1);
    EXPECT_EQ(writesOf({12, 22, 32}), 3); // two answered with the exception, then the real one
    EXPECT_EQ(proxy->armedCount(), 0);
    // 03 is still a verdict on the target: refused, reported once, not sent again.
    proxy->armFault(Fault::Exception, 1, true, 3);
    link.sendJointTarget({13, 23, 33}, {0, 0, 0}, 10);
    ASSERT_EVENTUALLY(!refused.isEmpty(), kConnectMs);
    EXPECT_EQ(refused.first().at(1).toInt(), 3);
    QSignalSpy feedback(&link, &RobotLink::feedbackReceived);
    ASSERT_TRUE(feedback.wait(5000));
    EXPECT_EQ(writesOf({13, 23, 33}), 1);
}

INSTANTIATE_TEST_SUITE_P(Codes, FaultProxyLinkBusy, ::testing::Values(4, 6),
                         [](const auto& p) { return p.param == 4 ? "Failure04" : "Busy06"; });

TEST_F(FaultProxyLink, TargetSentWhileTheLinkIsDownIsNeverSentAfterTheReconnect) {
    // Found by the campaign: a target that reached the worker after the drop (the signals
    // cross: the replay saw "reached", sent the next row, then heard of the drop) stayed
    // pending and went out right after the reconnect — while the replay was paused, and before
    // the replay re-sent the row itself.
    proxy->kill();
    ASSERT_EVENTUALLY(link.state() != LinkState::Connected, kConnectMs);
    link.sendJointTarget({14, 24, 34}, {0, 0, 0}, 11);
    QSignalSpy feedback(&link, &RobotLink::feedbackReceived);
    ASSERT_TRUE(proxy->restart()) << proxy->errorString().toStdString();
    ASSERT_EVENTUALLY(link.state() == LinkState::Connected, kConnectMs);
    ASSERT_EVENTUALLY(feedback.count() >= 5, kConnectMs); // a few polls after the reconnect
    EXPECT_EQ(writesOf({14, 24, 34}), 0);
    // Sent once the link is back, it goes.
    QSignalSpy reached(&link, &RobotLink::positionReached);
    link.sendJointTarget({14, 24, 34}, {0, 0, 0}, 12);
    ASSERT_EVENTUALLY(!reached.isEmpty(), kConnectMs);
    EXPECT_EQ(writesOf({14, 24, 34}), 1);
}

TEST_F(FaultProxyLink, ReplayDriverWaitsTheWholeTimeoutForALostLinkThenSaysSo) {
    ReplayDriver driver(link);
    driver.setPointTimeout(2000);
    QSignalSpy ended(&driver, &ReplayDriver::replayEnded);
    proxy->setRequestHook([&](const FaultProxy::Request& r) {
        if (FaultProxy::isTargetWrite(r) && rowOf(targetOf(r), campaignPoints(4)) == 2) {
            proxy->kill(); // for good: the robot never comes back
        }
    });
    core::ReplayOptions options;
    options.autoResume = true;
    ASSERT_EQ(driver.start(campaignPoints(4), core::DeltaKinematics(), options),
              core::ReplayResult::Ok);
    ASSERT_EVENTUALLY(!ended.isEmpty(), kConnectMs);
    EXPECT_FALSE(ended.first().first().toBool());
    EXPECT_EQ(ended.first().at(1).toString(),
              QStringLiteral("link lost at row 3 and not back in 2000 ms"));
    EXPECT_EQ(driver.engine().pointsReached(), 2u);
}

} // namespace
} // namespace deltalab::link
