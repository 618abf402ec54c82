#pragma once

/// AppGuard: a QCoreApplication for a robot command's lifetime when the caller (deltactl's
/// main, a unit test calling the command) has none — the link needs an event loop.

#include <memory>

#include <QCoreApplication>

namespace deltalab::cli {

struct AppGuard {
    AppGuard() {
        if (!QCoreApplication::instance()) {
            static int argc = 1;
            static char name[] = "deltactl";
            static char* argv[] = {name, nullptr};
            m_app = std::make_unique<QCoreApplication>(argc, argv);
        }
    }
    std::unique_ptr<QCoreApplication> m_app;
};

} // namespace deltalab::cli
