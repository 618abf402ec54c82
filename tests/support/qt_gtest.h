#pragma once

/// Waiting for Qt events inside GoogleTest tests.
///
/// Do not use QTRY_* here: they report a timeout to QTest, and outside QTest::qExec that
/// failure never reaches GoogleTest — the test just returns and passes. These macros run the
/// event loop (QTest::qWaitFor, no sleeping) until the condition holds, and fail through
/// GoogleTest when it does not within the timeout.
///
/// For a signal emitted from another thread, wait with ASSERT_EVENTUALLY(spy.count() > 0, ms)
/// rather than spy.wait(ms): the spy records the emission directly in the emitting thread, and
/// wait() only counts emissions that happen after it was called.

#include <QTest>
#include <gtest/gtest.h>

#define ASSERT_EVENTUALLY(condition, timeoutMs)                                                    \
    ASSERT_TRUE(QTest::qWaitFor([&] { return static_cast<bool>(condition); }, (timeoutMs)))        \
        << "not true within " << (timeoutMs) << " ms: " #condition

#define EXPECT_EVENTUALLY(condition, timeoutMs)                                                    \
    EXPECT_TRUE(QTest::qWaitFor([&] { return static_cast<bool>(condition); }, (timeoutMs)))        \
        << "not true within " << (timeoutMs) << " ms: " #condition
