/// deltalab — the pendant GUI (docs/design.md §8): deltalab [--host H --port P | --embedded]
///                                              [--classroom ROSTER] [--print-ready]
/// --help and --version are answered before the GUI exists, so they work without a display
/// (the man page is made from them at build time).

#include <clocale>
#include <cstdio>
#include <cstring>
#include <optional>

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QEvent>
#include <QHostAddress>
#include <QIcon>
#include <QSettings>
#include <QWidget>

#include <deltalab/app/app_settings.h>
#include <deltalab/app/classroom_roster.h>
#include <deltalab/app/classroom_window.h>
#include <deltalab/app/data_locations.h>
#include <deltalab/app/main_window.h>
#include <deltalab/app/robot_choice.h>
#include <deltalab/app/robot_session.h>
#include <deltalab/app/translations.h>
#include <deltalab/install_dirs.h>
#include <deltalab/version.h>

namespace {

/// The command line, for the GUI and for the answers without a display alike.
struct PendantOptions {
    QCommandLineOption host{QStringLiteral("host"),
                            QStringLiteral("Connect to the external robot at this IP address "
                                           "(a deltasim, a PLC, a lab server) instead of "
                                           "starting the embedded virtual robot."),
                            QStringLiteral("H")};
    QCommandLineOption port{QStringLiteral("port"),
                            QStringLiteral("TCP port of the external robot (default 502; "
                                           "deltasim listens on 1502)."),
                            QStringLiteral("P"), QStringLiteral("502")};
    QCommandLineOption embedded{QStringLiteral("embedded"),
                                QStringLiteral("Start the embedded virtual robot (in a thread "
                                               "of its own, on 127.0.0.1 and a free port) and "
                                               "connect to it, whatever robot the last "
                                               "session used.")};
    QCommandLineOption printReady{
        QStringLiteral("print-ready"),
        QStringLiteral("Print the data folders found (\"deltalab examples DIR\", \"deltalab "
                       "user guide FILE\") at start and \"deltalab ready\" once the window "
                       "has painted and the robot is connected (for start-up benchmarks and "
                       "install checks).")};

    QCommandLineOption classroom{
        QStringLiteral("classroom"),
        QStringLiteral("Open the Classroom dashboard on the robots of this roster (a CSV file: "
                       "name,host,port per robot, or host,first port,count; see the user "
                       "guide)."),
        QStringLiteral("ROSTER")};

    QCommandLineOption help{{QStringLiteral("h"), QStringLiteral("help")},
                            QStringLiteral("Print this help and exit (needs no display).")};
    QCommandLineOption version{{QStringLiteral("v"), QStringLiteral("version")},
                               QStringLiteral("Print the version and exit (needs no display).")};

    void addTo(QCommandLineParser& parser) const {
        parser.setApplicationDescription(
            QStringLiteral("DeltaLab, a teaching pendant for a delta robot: jog it in Joint and\n"
                           "World mode, teach and replay points, write TP-style programs.\n"
                           "Without options it connects to the robot of the last session's\n"
                           "Connect (Communication window), and on the first start to its own\n"
                           "virtual robot; it reopens the last point file."));
        parser.addOptions({host, port, embedded, printReady, classroom, help, version});
    }
};

/// The --help text: Qt's, with the program's name instead of the path it was started by.
QString helpText(const QCommandLineParser& parser) {
    QString text = parser.helpText();
    const qsizetype firstLineEnd = text.indexOf(QLatin1Char('\n'));
    text.replace(
        0, firstLineEnd,
        QStringLiteral("Usage: deltalab [--host H [--port P] | --embedded] [--classroom ROSTER] "
                       "[--print-ready]"));
    return text;
}

/// --help and --version, answered with a QCoreApplication (no display needed);
/// nullopt when the command line asks for the GUI.
std::optional<int> answerWithoutDisplay(int argc, char** argv) {
    bool help = false;
    bool version = false;
    for (int i = 1; i < argc; ++i) {
        help = help || std::strcmp(argv[i], "-h") == 0 || std::strcmp(argv[i], "--help") == 0;
        version =
            version || std::strcmp(argv[i], "-v") == 0 || std::strcmp(argv[i], "--version") == 0;
    }
    if (!help && !version) {
        return std::nullopt;
    }
    QCoreApplication app(argc, argv);
    if (help) {
        QCommandLineParser parser;
        PendantOptions().addTo(parser);
        std::fputs(helpText(parser).toUtf8().constData(), stdout);
    } else {
        std::printf("deltalab %s\n", deltalab::kVersion);
    }
    return 0;
}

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
    if (const std::optional<int> answered = answerWithoutDisplay(argc, argv)) {
        return *answered;
    }
    QApplication app(argc, argv);
    std::setlocale(LC_NUMERIC, "C"); // numbers in files and messages use '.', whatever the locale
    QApplication::setOrganizationName(deltalab::app::settings::kOrganization);
    QApplication::setApplicationName(deltalab::app::settings::kApplication);
    QApplication::setApplicationVersion(QString::fromLatin1(deltalab::kVersion));
    QApplication::setDesktopFileName(QString::fromLatin1(deltalab::install::kAppId));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/deltalab.svg")));

    const deltalab::app::DataLocations data = deltalab::app::DataLocations::forApplication();
    const deltalab::app::Translations translations(QLocale(), data.translationsDir());

    QCommandLineParser parser;
    const PendantOptions options;
    options.addTo(parser);
    parser.process(app);

    // A bad roster is a bad command line: said before any window opens.
    std::optional<deltalab::app::RosterResult> roster;
    if (parser.isSet(options.classroom)) {
        roster = deltalab::app::loadRoster(parser.value(options.classroom));
        if (!roster->ok()) {
            std::fprintf(stderr, "error: %s\n", roster->error.toUtf8().constData());
            return 2;
        }
    }

    deltalab::app::RobotSession session;
    std::optional<deltalab::app::RobotChoice> startedOn;
    if (parser.isSet(options.host) && !parser.isSet(options.embedded)) {
        deltalab::link::LinkSettings s;
        s.host = parser.value(options.host);
        bool ok = false;
        const uint p = parser.value(options.port).toUInt(&ok);
        if (QHostAddress(s.host).isNull() || !ok || p < 1 || p > 65535) {
            std::fprintf(stderr, "error: --host must be an IP address and --port 1..65535\n");
            return 2;
        }
        s.port = static_cast<quint16>(p);
        session.connectExternal(s);
    } else if (parser.isSet(options.embedded)) {
        deltalab::app::RobotChoice choice = deltalab::app::RobotChoice::load();
        choice.embedded = true; // the saved external robot stays in the form, for Connect
        choice.connect(session);
    } else {
        startedOn = deltalab::app::RobotChoice::load(); // the robot of the last Connect
        startedOn->connect(session);
    }
    deltalab::app::MainWindow window(session, nullptr, data);
    if (startedOn && !startedOn->embedded) {
        window.showNote(QApplication::translate("main", "Connecting to %1, the robot of the last "
                                                        "session (Communication to change it)")
                            .arg(startedOn->describe()));
    }
    window.reopenLastPointFile();
    if (roster) {
        auto* classroom = window.window<deltalab::app::ClassroomWindow>();
        classroom->setRoster(roster->robots,
                             QDir::toNativeSeparators(parser.value(options.classroom)));
        // Queued: after the first arrangement, which the window queues for itself.
        QMetaObject::invokeMethod(
            &window, [&window, classroom] { window.showMaximizedAlone(classroom); },
            Qt::QueuedConnection);
    }
    if (parser.isSet(options.printReady)) {
        std::printf("deltalab examples %s\ndeltalab user guide %s\n",
                    QDir::toNativeSeparators(data.examplesDir()).toUtf8().constData(),
                    QDir::toNativeSeparators(data.userGuide()).toUtf8().constData());
        std::fflush(stdout);
        new ReadyReporter(window, session.link()); // owned by the window
    }
    window.show();
    return app.exec();
}
