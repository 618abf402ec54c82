/// The duration options of deltactl's robot commands (--timeout, --time-limit) and the 64-bit
/// Deadline every wait runs on.

#include <cstdint>

#include <QTest>
#include <gtest/gtest.h>

#include "cli_args.h"
#include "deadline.h"
#include "link_options.h"

namespace deltalab::cli {
namespace {

struct SecondsCase {
    const char* text;
    bool ok;
    double seconds;
};

class DeltactlSeconds : public ::testing::TestWithParam<SecondsCase> {};

TEST_P(DeltactlSeconds, ArePositiveAndAtMostOneDay) {
    const SecondsCase& c = GetParam();
    const CliArgs args({"--timeout", c.text}, {"timeout"}, {});
    ASSERT_EQ(args.error(), "");
    std::string error;
    const auto v = secondsFromArgs(args, "timeout", 30.0, &error);
    ASSERT_EQ(v.has_value(), c.ok) << c.text << ": " << error;
    if (c.ok) {
        EXPECT_EQ(*v, c.seconds);
    } else {
        EXPECT_EQ(error, std::string("--timeout '") + c.text +
                             "' must be a positive number of seconds, at most 86400 (one day)");
    }
}

INSTANTIATE_TEST_SUITE_P(
    Values, DeltactlSeconds,
    ::testing::Values(SecondsCase{"0.5", true, 0.5}, SecondsCase{"86400", true, 86400.0},
                      SecondsCase{"86400.001", false, 0}, SecondsCase{"3000000", false, 0},
                      SecondsCase{"1e300", false, 0}, SecondsCase{"0", false, 0},
                      SecondsCase{"-1", false, 0}, SecondsCase{"inf", false, 0}));

TEST(DeltactlSeconds, AbsentIsTheFallback) {
    const CliArgs args({}, {"timeout"}, {});
    std::string error;
    EXPECT_EQ(secondsFromArgs(args, "timeout", 30.0, &error), 30.0);
}

TEST(DeltactlSeconds, AreKeptAsWholeMilliseconds) {
    EXPECT_EQ(toMilliseconds(kMaxTimeoutS), 86400000);
    EXPECT_EQ(toMilliseconds(0.0015), 2);
}

TEST(Deadline, LongerThanAnIntOfMillisecondsStaysArmed) {
    // 3e9 ms as an int is negative: QTimer refuses it ("Timers cannot have negative intervals")
    // and never fires, which used to disable the deadline.
    bool expired = false;
    Deadline d([&] { expired = true; });
    d.start(3'000'000'000LL);
    EXPECT_TRUE(d.active());
    QTest::qWait(20);
    EXPECT_FALSE(expired);
    d.stop();
    EXPECT_FALSE(d.active());
}

TEST(Deadline, ExpiresOnceAfterItsTime) {
    int expired = 0;
    Deadline d([&] { ++expired; });
    d.start(5);
    EXPECT_TRUE(QTest::qWaitFor([&] { return expired > 0; }, 10000));
    QTest::qWait(20);
    EXPECT_EQ(expired, 1);
    EXPECT_FALSE(d.active());
}

TEST(Deadline, StartingAgainReplacesTheEarlierDeadline) {
    int expired = 0;
    Deadline d([&] { ++expired; });
    d.start(3'000'000'000LL);
    d.start(0);
    EXPECT_TRUE(QTest::qWaitFor([&] { return expired > 0; }, 10000));
    EXPECT_EQ(expired, 1);
}

} // namespace
} // namespace deltalab::cli
