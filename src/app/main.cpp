/// deltalab — the pendant GUI (DESIGN.md §8): deltalab [--host H --port P | --embedded]
///                                              [--print-ready]

#include <clocale>
#include <cstdio>

#include <QApplication>
#include <QCommandLineParser>
#include <QEvent>
#include <QHostAddress>
#include <QSettings>
#include <QWidget>

#include <deltalab/app/app_settings.h>
#include <deltalab/app/main_window.h>
#include <deltalab/app/robot_session.h>

namespace {

/// --print-ready: prints "deltalab ready" on stdout, once, when the main window has painted
/// and the link is Connected, whichever comes last. The start-up benchmark
/// (scripts/bench_startup.sh) times the process up to that line.
class ReadyReporter : public QObject {
public:
    ReadyReporter(QWidget& window, deltalab::link::RobotLink& link)
        : QObject(&window)
        , m_window(window)
        , m_link(link) {
        // Application-wide: the window's children paint it, not always the window itself.
        qApp->installEventFilter(this);
        connect(&link, &deltalab::link::RobotLink::stateChanged, this, [this] { check(); });
    }

protected:
    bool eventFilter(QObject* watched, QEvent* event) override {
        if (event->type() == QEvent::Paint && watched->isWidgetType() &&
            static_cast<QWidget*>(watched)->window() == &m_window) {
            m_painted = true;
            qApp->removeEventFilter(this);
            // Queued: runs once the whole repaint of the window, of which this is a part, is done.
            QMetaObject::invokeMethod(
                this, [this] { check(); }, Qt::QueuedConnection);
        }
        return false;
    }

private:
    void check() {
        if (!m_done && m_painted && m_link.state() == deltalab::link::LinkState::Connected) {
            m_done = true;
            std::printf("deltalab ready\n");
            std::fflush(stdout);
        }
    }

    QWidget& m_window;
    deltalab::link::RobotLink& m_link;
    bool m_painted = false;
    bool m_done = false;
};

} // namespace

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    std::setlocale(LC_NUMERIC, "C"); // numbers in files and messages use '.', whatever the locale
    QApplication::setOrganizationName(deltalab::app::settings::kOrganization);
    QApplication::setApplicationName(deltalab::app::settings::kApplication);
    QApplication::setApplicationVersion(QStringLiteral("0.1.0"));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("DeltaLab teaching pendant for a delta robot"));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption host(QStringLiteral("host"),
                                  QStringLiteral("Connect to an external robot at this IP."),
                                  QStringLiteral("H"));
    const QCommandLineOption port(QStringLiteral("port"),
                                  QStringLiteral("Port of the external robot (default 502)."),
                                  QStringLiteral("P"), QStringLiteral("502"));
    const QCommandLineOption embedded(
        QStringLiteral("embedded"),
        QStringLiteral("Use the embedded virtual robot (the default)."));
    const QCommandLineOption printReady(
        QStringLiteral("print-ready"),
        QStringLiteral("Print \"deltalab ready\" once the window is shown and the robot "
                       "connected (for start-up benchmarks)."));
    parser.addOptions({host, port, embedded, printReady});
    parser.process(app);

    deltalab::app::RobotSession session;
    if (parser.isSet(host) && !parser.isSet(embedded)) {
        deltalab::link::LinkSettings s;
        s.host = parser.value(host);
        bool ok = false;
        const uint p = parser.value(port).toUInt(&ok);
        if (QHostAddress(s.host).isNull() || !ok || p < 1 || p > 65535) {
            std::fprintf(stderr, "error: --host must be an IP address and --port 1..65535\n");
            return 2;
        }
        s.port = static_cast<quint16>(p);
        session.connectExternal(s);
    } else {
        session.connectEmbedded();
    }
    deltalab::app::MainWindow window(session);
    if (parser.isSet(printReady)) {
        new ReadyReporter(window, session.link()); // owned by the window
    }
    window.show();
    return app.exec();
}
