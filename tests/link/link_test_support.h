#pragma once

/// What the link tests share: link settings for a peer on 127.0.0.1 tuned for tests, the rows
/// a replay reported reached, and names for suites run with both kinds of link thread.

#include <cstddef>
#include <string>
#include <vector>

#include <QSignalSpy>
#include <gtest/gtest.h>

#include <deltalab/core/replay_engine.h>
#include <deltalab/link/link_types.h>
#include <deltalab/link/robot_link.h>

namespace deltalab::test {

/// 127.0.0.1:`port` with 20 ms polls, 300 ms timeouts and reconnects after 50–200 ms: a test
/// sees a drop and a recovery within a second.
inline link::LinkSettings
fastLoopbackSettings(quint16 port, core::regs::WordOrder order = core::regs::WordOrder::ABCD) {
    link::LinkSettings s;
    s.host = QStringLiteral("127.0.0.1");
    s.port = port;
    s.pollIntervalMs = 20;
    s.timeoutMs = 300;
    s.reconnectMinMs = 50;
    s.reconnectMaxMs = 200;
    s.wordOrder = order;
    return s;
}

/// Rows of the PointReached events in a spy on ReplayDriver::replayEvent, in the order they came.
inline std::vector<std::size_t> reachedRows(const QSignalSpy& events) {
    std::vector<std::size_t> rows;
    for (const auto& e : events) {
        const auto event = e.first().value<core::ReplayEvent>();
        if (event.type == core::ReplayEventType::PointReached) {
            rows.push_back(event.row);
        }
    }
    return rows;
}

/// The test-name suffix of a suite instantiated over link::LinkThread.
inline std::string linkThreadName(const ::testing::TestParamInfo<link::LinkThread>& info) {
    return info.param == link::LinkThread::Own ? "OwnThread" : "CallerThread";
}

} // namespace deltalab::test
