#pragma once

/// Helpers for the GUI tests: a session on a fast embedded robot, and reading what that robot
/// holds (it lives in its own thread: reads go through a blocking queued call).

#include <array>

#include <QAbstractButton>
#include <QDir>
#include <QLabel>
#include <QStringList>
#include <QTest>

#include <deltalab/app/robot_session.h>
#include <deltalab/sim/virtual_robot_server.h>

namespace deltalab::test {

/// Starts the session's embedded robot `timeFactor` times faster than real time and waits
/// until the link is connected; false on timeout.
/// resources/programs of the source tree, from the test data folder's absolute path (__FILE__
/// is relative when the compiler launcher rewrites paths, as ccache's base_dir does).
inline QString programsDir() {
    return QDir(QStringLiteral(DELTALAB_TEST_DATA_DIR "/../../../resources/programs"))
        .absolutePath();
}

inline bool connectFastEmbedded(app::RobotSession& session, double timeFactor = 20.0) {
    sim::SimConfig config = sim::SimConfig::labDefaults();
    config.timeFactor = timeFactor;
    session.setEmbeddedConfig(config);
    link::LinkSettings s;
    s.pollIntervalMs = 20;
    session.connectEmbedded(s);
    return QTest::qWaitFor([&] { return session.link().state() == link::LinkState::Connected; },
                           10000);
}

/// What the embedded robot holds as its target [deg] and how many moves it accepted.
struct EmbeddedTarget {
    std::array<double, 3> targetDeg{};
    std::uint64_t acceptedMoves = 0;
};

inline EmbeddedTarget embeddedTarget(app::RobotSession& session) {
    EmbeddedTarget t;
    sim::VirtualRobotServer* server = session.embeddedServer();
    if (server) {
        QMetaObject::invokeMethod(
            server,
            [&] {
                t.targetDeg = server->registers().model().targetDeg();
                t.acceptedMoves = server->registers().acceptedMoves();
            },
            Qt::BlockingQueuedConnection);
    }
    return t;
}

/// The visible buttons, check boxes and one-line labels under `root` that are narrower or
/// lower than their text needs (a caption cut off: "Orthog"), as "objectName 'text'".
inline QStringList cutOffCaptions(const QWidget* root) {
    QStringList out;
    const auto check = [&](const QWidget* w, const QString& text) {
        if (w->isVisibleTo(root->window()) && !text.isEmpty() &&
            (w->width() < w->minimumSizeHint().width() ||
             w->height() < w->minimumSizeHint().height())) {
            out << QStringLiteral("%1 '%2' %3x%4 < %5x%6")
                       .arg(w->objectName(), text)
                       .arg(w->width())
                       .arg(w->height())
                       .arg(w->minimumSizeHint().width())
                       .arg(w->minimumSizeHint().height());
        }
    };
    for (const QAbstractButton* b : root->findChildren<QAbstractButton*>()) {
        check(b, b->text());
    }
    for (const QLabel* l : root->findChildren<QLabel*>()) {
        if (!l->wordWrap() && l->pixmap().isNull()) {
            check(l, l->text());
        }
    }
    return out;
}

} // namespace deltalab::test
