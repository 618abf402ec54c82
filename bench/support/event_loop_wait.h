#pragma once

/// For benchmarks that talk to Qt objects from their main thread: run the event loop until a
/// condition holds, bounded. (Benchmarks only; production code never waits like this.)

#include <functional>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>

namespace deltalab::bench {

/// Runs this thread's event loop until `done` or `limitMs`; false on the limit.
inline bool waitFor(const std::function<bool()>& done, int limitMs) {
    QElapsedTimer clock;
    clock.start();
    // Queued signals wake the loop; this timer only bounds a wait for one that never comes.
    QTimer wake;
    wake.start(20);
    while (!done()) {
        if (clock.elapsed() > limitMs) {
            return false;
        }
        QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents);
    }
    return true;
}

} // namespace deltalab::bench
