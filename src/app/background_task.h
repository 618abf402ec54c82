#pragma once

/// startInBackground: runs a computation on Qt's global thread pool and hands its result to a
/// QFutureWatcher, whose finished() arrives in the watcher's thread (the GUI thread for the
/// windows). The GUI never waits for it: a window starts the work, goes on, and takes the
/// result in its finished() slot.
///
/// Threading: `work` runs on a pool thread. It must own copies of everything it reads
/// (capture by value) and touch no QObject; the watcher may be destroyed before it ends.

#include <memory>

#include <QFutureWatcher>
#include <QPromise>
#include <QThreadPool>

namespace deltalab::app {

template <typename T, typename Work>
void startInBackground(QFutureWatcher<T>& watcher, Work work) {
    // QThreadPool::start takes a copyable function in Qt 6.4: share the move-only promise.
    auto promise = std::make_shared<QPromise<T>>();
    watcher.setFuture(promise->future());
    promise->start();
    QThreadPool::globalInstance()->start([promise, work] {
        promise->addResult(work());
        promise->finish();
    });
}

} // namespace deltalab::app
