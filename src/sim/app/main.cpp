// deltasim: the virtual delta robot as a program (DESIGN.md §5, §8). One process, N robots,
// each a VirtualRobotServer on its own port (and its own read-only observer port when asked),
// all driven by this thread's event loop.

#include <csignal>
#include <cstdio>
#include <memory>
#include <sys/socket.h>
#include <unistd.h>
#include <vector>

#include <QCoreApplication>
#include <QSocketNotifier>

#include <deltalab/sim/virtual_robot_server.h>
#include <deltalab/version.h>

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

    std::vector<std::unique_ptr<deltalab::sim::VirtualRobotServer>> robots;
    for (int i = 0; i < options.robots; ++i) {
        deltalab::sim::SimConfig config = options.config;
        if (config.port != 0) {
            config.port = static_cast<std::uint16_t>(config.port + i);
        }
        if (config.observerPort && *config.observerPort != 0) {
            config.observerPort = static_cast<std::uint16_t>(*config.observerPort + i);
        }
        auto robot = std::make_unique<deltalab::sim::VirtualRobotServer>(config);
        if (options.verbose) {
            const int number = i + 1;
            QObject::connect(robot.get(), &deltalab::sim::VirtualRobotServer::clientConnected, &app,
                             [number](const QString& peer) {
                                 std::fprintf(stderr, "robot %d: %s connected\n", number,
                                              peer.toUtf8().constData());
                             });
            QObject::connect(robot.get(), &deltalab::sim::VirtualRobotServer::clientDisconnected,
                             &app, [number](const QString& peer, const QString& reason) {
                                 std::fprintf(stderr, "robot %d: %s disconnected: %s\n", number,
                                              peer.toUtf8().constData(),
                                              reason.toUtf8().constData());
                             });
        }
        // Both ports are bound before either line is printed: a line means "connect now".
        if (!robot->listen(config.bind, config.port) ||
            (config.observerPort && !robot->listenObserver(config.bind, *config.observerPort))) {
            std::fprintf(stderr, "error: %s\n", robot->errorString().toUtf8().constData());
            return 3;
        }
        std::printf("deltasim listening on %s:%u\n",
                    robot->serverAddress().toString().toUtf8().constData(),
                    unsigned{robot->serverPort()});
        if (robot->isObserving()) {
            std::printf("deltasim observer on %s:%u\n",
                        robot->observerAddress().toString().toUtf8().constData(),
                        unsigned{robot->observerPort()});
        }
        std::fflush(stdout);
        robots.push_back(std::move(robot));
    }

    const int rc = QCoreApplication::exec();
    robots.clear(); // closes every connection before the application goes
    return rc;
}
