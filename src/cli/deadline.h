#pragma once

/// Deadline: a single-shot timer of any length in 64-bit milliseconds. QTimer takes an int
/// (at most 24.8 days, and a larger value wraps negative), so Deadline re-arms it in steps
/// until a QDeadlineTimer says the time is up; a step that fires early is simply re-armed.
///
/// Threading: lives in the thread of deltactl's event loop, like the commands using it.

#include <algorithm>
#include <cstdint>
#include <functional>
#include <utility>

#include <QDeadlineTimer>
#include <QObject>
#include <QTimer>

namespace deltalab::cli {

class Deadline {
public:
    /// `expired` is called once per start(), in the event loop, when the time is up.
    explicit Deadline(std::function<void()> expired)
        : m_expired(std::move(expired)) {
        m_timer.setSingleShot(true);
        m_timer.setTimerType(Qt::PreciseTimer);
        QObject::connect(&m_timer, &QTimer::timeout, &m_timer, [this] { onStep(); });
    }

    /// (Re)starts the deadline `milliseconds` from now [ms]; a negative value counts as 0.
    void start(std::int64_t milliseconds) {
        m_deadline.setRemainingTime(std::max<std::int64_t>(milliseconds, 0), Qt::PreciseTimer);
        arm();
    }
    void stop() { m_timer.stop(); }
    bool active() const { return m_timer.isActive(); }

private:
    /// Longest single QTimer step: well inside an int [ms].
    static constexpr std::int64_t kStepMs = 24LL * 3600 * 1000;

    void arm() {
        const std::int64_t left = std::max<std::int64_t>(m_deadline.remainingTime(), 0);
        m_timer.start(static_cast<int>(std::min(left, kStepMs)));
    }
    void onStep() {
        if (m_deadline.hasExpired()) {
            m_expired();
        } else {
            arm();
        }
    }

    std::function<void()> m_expired;
    QDeadlineTimer m_deadline;
    QTimer m_timer;
};

} // namespace deltalab::cli
