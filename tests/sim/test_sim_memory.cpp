// A real deltasim process under a client that pipelines requests and never reads the replies:
// its memory stays within a few MiB of its idle size (back-pressure), and it keeps serving
// the other clients. Bounded: the flood lasts at most a few seconds. The figures it prints are
// the ones quoted in docs/benchmarks.md.

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <fcntl.h>
#include <optional>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>

#include <deltalab/core/register_map.h>

#include "peer_process.h"
#include "server_fixture.h"

namespace {

namespace regs = deltalab::core::regs;
using namespace deltalab::test;
using Clock = std::chrono::steady_clock;

/// FC03 of the parameter block 100–201 (up to the time factor): a 12-byte request for a
/// 213-byte reply, so a non-reading client piles up replies as fast as it can.
std::vector<std::uint8_t> parameterReadFrame(std::uint16_t transaction) {
    const unsigned count = regs::kParTimeFactor + 2 - regs::kHoldParameters;
    return {static_cast<std::uint8_t>(transaction >> 8),
            static_cast<std::uint8_t>(transaction & 0xFF),
            0,
            0,
            0,
            6,
            1,
            0x03,
            static_cast<std::uint8_t>(regs::kHoldParameters >> 8),
            static_cast<std::uint8_t>(regs::kHoldParameters & 0xFF),
            static_cast<std::uint8_t>(count >> 8),
            static_cast<std::uint8_t>(count & 0xFF)};
}

TEST(DeltasimMemory, StaysFlatUnderAClientThatNeverReadsItsReplies) {
    PeerProcess sim;
    sim.setEnvironment(memoryMeasuredEnvironment());
    // The unread timeout is longer than the flood: the stuck client stays connected (and
    // stuck) while memory is measured.
    ASSERT_TRUE(sim.start(DELTALAB_DELTASIM_PATH,
                          {"--port", "0", "--instant", "--unread-timeout-ms", "60000"}))
        << sim.log().toStdString();
    const qint64 pid = sim.processId();

    // Idle size: after a client has exercised the request path once.
    {
        auto warm = connectClient(sim.port());
        ASSERT_TRUE(warm);
        std::uint16_t v[102];
        for (int i = 0; i < 200; ++i) {
            ASSERT_EQ(modbus_read_registers(warm.get(), regs::kHoldParameters, 102, v), 102);
        }
    }
    const std::optional<long> idleKiB = residentKiB(pid);
    ASSERT_TRUE(idleKiB);

    const int fd = rawConnect(sim.port());
    ASSERT_GE(fd, 0);
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
    std::vector<std::uint8_t> batch;
    for (int i = 0; i < 341; ++i) { // 4092 bytes of whole frames
        const auto frame = parameterReadFrame(static_cast<std::uint16_t>(i));
        batch.insert(batch.end(), frame.begin(), frame.end());
    }
    constexpr auto kFlood = std::chrono::seconds(4);
    const Clock::time_point end = Clock::now() + kFlood;
    Clock::time_point nextSample = Clock::now();
    long peakKiB = *idleKiB;
    std::size_t sent = 0;
    std::size_t at = 0;
    bool closed = false;
    while (Clock::now() < end && !closed) {
        const ssize_t n = ::send(fd, batch.data() + at, batch.size() - at, MSG_NOSIGNAL);
        if (n > 0) {
            sent += static_cast<std::size_t>(n);
            at = (at + static_cast<std::size_t>(n)) % batch.size();
        } else if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) {
            closed = true;
        } else {
            pollfd p{fd, POLLOUT, 0};
            ::poll(&p, 1, 20);
        }
        if (Clock::now() >= nextSample) {
            if (const std::optional<long> kib = residentKiB(pid)) {
                peakKiB = std::max(peakKiB, *kib);
            }
            nextSample += std::chrono::milliseconds(50);
        }
    }
    const std::optional<long> endKiB = residentKiB(pid);
    ASSERT_TRUE(endKiB) << "deltasim is gone: " << sim.log().toStdString();
    peakKiB = std::max(peakKiB, *endKiB);

    // Meanwhile everyone else is served as usual.
    auto other = connectClient(sim.port());
    ASSERT_TRUE(other);
    std::uint16_t version = 0;
    EXPECT_EQ(modbus_read_input_registers(other.get(), regs::kInputMapVersion, 1, &version), 1);
    EXPECT_EQ(version, regs::kMapVersion);
    ::close(fd);

    std::printf("deltasim VmRSS: idle %ld KiB, peak %ld KiB (+%ld KiB) while a client sent "
                "%.1f MiB of requests in %lld s without reading a reply\n",
                *idleKiB, peakKiB, peakKiB - *idleKiB, static_cast<double>(sent) / 1048576.0,
                static_cast<long long>(kFlood.count()));
    EXPECT_FALSE(closed) << "the server is not to close it before the unread timeout";
    EXPECT_GT(sent, std::size_t{64 * 1024}) << "the flood did reach the server";
    // The replies to what was sent come to about 76 MiB: without back-pressure the process
    // holds most of them. Measured with it: +20 KiB (RelWithDebInfo), +3.1 MiB under ASan (its
    // 1 MiB quarantine and per-allocation bookkeeping).
    const long boundKiB = kAddressSanitizer ? 12 * 1024 : 4 * 1024;
    EXPECT_LT(peakKiB - *idleKiB, boundKiB)
        << "memory stays within " << boundKiB / 1024 << " MiB of the idle size";
}

} // namespace
