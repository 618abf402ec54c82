// deltasim: the virtual delta robot as a program (docs/design.md §5, §8). One process, N robots,
// each a VirtualRobotServer on its own port (and its own observer and instructor ports when asked),
// spread over worker threads by a LabServer; this thread only starts them, prints, and stops.

#include <csignal>
#include <cstdio>
#include <sys/socket.h>
#include <unistd.h>

#include <QCoreApplication>
#include <QSocketNotifier>

#include <deltalab/sim/lab_server.h>
#include <deltalab/sim/virtual_robot_server.h>
#include <deltalab/version.h>

#include "lab_setup.h"
#include "sim_options.h"

namespace {

/// Self-pipe: the signal handler only writes a byte; the event loop reads it and quits.
int g_signalPipe[2] = {-1, -1};

extern "C" void onTerminationSignal(int) {
    const char byte = 1;
    [[maybe_unused]] const ssize_t n = ::write(g_signalPipe[1], &byte, 1);
}

bool installSignalHandlers() {
    if (::socketpair(AF_UNIX, SOCK_STREAM, 0, g_signalPipe) != 0) {
        return false;
    }
    struct sigaction action = {};
    action.sa_handler = onTerminationSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    return ::sigaction(SIGINT, &action, nullptr) == 0 &&
           ::sigaction(SIGTERM, &action, nullptr) == 0;
}

} // namespace

int main(int argc, char* argv[]) {
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName("deltasim");

    const deltalab::sim::SimOptions options =
        deltalab::sim::parseSimOptions(QCoreApplication::arguments().mid(1));
    if (options.help) {
        std::fputs(deltalab::sim::simUsage().toUtf8().constData(), stdout);
        return 0;
    }
    if (options.version) {
        std::printf("deltasim %s\n", deltalab::kVersion);
        return 0;
    }
    if (!options.ok()) {
        std::fprintf(stderr, "error: %s\n", options.error.toUtf8().constData());
        return 2;
    }
    if (!installSignalHandlers()) {
        std::fprintf(stderr, "error: cannot install signal handlers\n");
        return 3;
    }
    QSocketNotifier signalNotifier(g_signalPipe[0], QSocketNotifier::Read);
    QObject::connect(&signalNotifier, &QSocketNotifier::activated, &app, [&] {
        char byte = 0;
        [[maybe_unused]] const ssize_t n = ::read(g_signalPipe[0], &byte, 1);
        QCoreApplication::quit();
    });

    QString limitError;
    if (!deltalab::sim::raiseFileLimit(options, &limitError)) {
        std::fprintf(stderr, "error: %s\n", limitError.toUtf8().constData());
        return 3;
    }
    deltalab::sim::LabServer lab(options.threads);
    for (int i = 0; i < options.robots; ++i) {
        const int number = i + 1;
        const deltalab::sim::LabServer::Ports ports = lab.addRobot(
            deltalab::sim::robotConfig(options, i), [&](deltalab::sim::VirtualRobotServer& robot) {
                deltalab::sim::logRobot(robot, number, options.verbose);
            });
        // Both ports are bound before either line is printed: a line means "connect now".
        if (!ports.ok()) {
            std::fprintf(stderr, "error: %s\n", ports.error.toUtf8().constData());
            return 3;
        }
        std::printf("deltasim listening on %s:%u\n", ports.address.toString().toUtf8().constData(),
                    unsigned{ports.port});
        for (auto [kind, port] : {std::pair{"observer", ports.observerPort},
                                  std::pair{"instructor", ports.instructorPort}}) {
            if (port != 0) {
                std::printf("deltasim %s on %s:%u\n", kind,
                            ports.address.toString().toUtf8().constData(), unsigned{port});
            }
        }
        std::fflush(stdout);
    }

    return QCoreApplication::exec(); // ~LabServer closes every connection before the app goes
}
