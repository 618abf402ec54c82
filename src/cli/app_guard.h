#pragma once

/// AppGuard: a QCoreApplication for a robot command's lifetime when the caller (deltactl's
/// main, a unit test calling the command) has none — the link needs an event loop.

#include <memory>

#include <QCoreApplication>

namespace deltalab::cli {

/// Called before deltactl creates its QCoreApplication: its event loop is to be Qt's own
/// (QT_NO_GLIB), not the GLib one Qt picks by default on Linux. deltactl needs nothing from
/// GLib, and the GLib loop wakes itself with a system call for every queued signal, several
/// per replayed point (docs/benchmarks.md, "Replay pace"). A QT_NO_GLIB the user set is kept.
inline void useQtEventLoop() {
    if (!qEnvironmentVariableIsSet("QT_NO_GLIB")) {
        qputenv("QT_NO_GLIB", "1");
    }
}

struct AppGuard {
    AppGuard() {
        if (!QCoreApplication::instance()) {
            useQtEventLoop();
            static int argc = 1;
            static char name[] = "deltactl";
            static char* argv[] = {name, nullptr};
            m_app = std::make_unique<QCoreApplication>(argc, argv);
        }
    }
    std::unique_ptr<QCoreApplication> m_app;
};

} // namespace deltalab::cli
