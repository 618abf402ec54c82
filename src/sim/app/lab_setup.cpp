#include "lab_setup.h"

#include <cstdio>
#include <sys/resource.h>

namespace deltalab::sim {

namespace {

/// Descriptors the process uses besides the robots' sockets.
constexpr long kReservedDescriptors = 64;

/// Ports per robot: the main one and the optional ones.
int portsPerRobot(const SimConfig& config) {
    return 1 + (config.observerPort ? 1 : 0) + (config.instructorPort ? 1 : 0);
}

} // namespace

SimConfig robotConfig(const SimOptions& options, int index) {
    SimConfig config = options.config;
    if (config.port != 0) {
        config.port = static_cast<std::uint16_t>(config.port + index);
    }
    for (std::optional<std::uint16_t>* extra : {&config.observerPort, &config.instructorPort}) {
        if (*extra && **extra != 0) {
            *extra = static_cast<std::uint16_t>(**extra + index);
        }
    }
    return config;
}

long fileDescriptorsNeeded(const SimOptions& options) {
    return long{options.robots} * portsPerRobot(options.config) * 2 + kReservedDescriptors;
}

bool raiseFileLimit(const SimOptions& options, QString* error) {
    rlimit files{};
    if (::getrlimit(RLIMIT_NOFILE, &files) != 0) {
        return true; // nothing known: let the sockets say it if they fail
    }
    if (files.rlim_cur < files.rlim_max) {
        files.rlim_cur = files.rlim_max;
        ::setrlimit(RLIMIT_NOFILE, &files);
        ::getrlimit(RLIMIT_NOFILE, &files);
    }
    const long needed = fileDescriptorsNeeded(options);
    if (files.rlim_cur != RLIM_INFINITY && static_cast<long>(files.rlim_cur) < needed) {
        *error = QString("--robots %1 needs at least %2 file descriptors (a listening socket "
                         "and a client per port), but the limit (RLIMIT_NOFILE, `ulimit -n`) "
                         "is %3; raise it or run fewer robots")
                     .arg(options.robots)
                     .arg(needed)
                     .arg(static_cast<long>(files.rlim_cur));
        return false;
    }
    return true;
}

void logRobot(VirtualRobotServer& robot, int number, bool verbose) {
    // Direct: printed in the robot's thread as it happens, so a line is out before the client
    // sees what it says (and none is lost in a queue when the process stops).
    QObject::connect(
        &robot, &VirtualRobotServer::warning, &robot,
        [number](const QString& message) {
            std::fprintf(stderr, "robot %d: warning: %s\n", number, message.toUtf8().constData());
        },
        Qt::DirectConnection);
    if (!verbose) {
        return;
    }
    QObject::connect(
        &robot, &VirtualRobotServer::clientConnected, &robot,
        [number](const QString& peer) {
            std::fprintf(stderr, "robot %d: %s connected\n", number, peer.toUtf8().constData());
        },
        Qt::DirectConnection);
    QObject::connect(
        &robot, &VirtualRobotServer::clientDisconnected, &robot,
        [number](const QString& peer, const QString& reason) {
            std::fprintf(stderr, "robot %d: %s disconnected: %s\n", number,
                         peer.toUtf8().constData(), reason.toUtf8().constData());
        },
        Qt::DirectConnection);
}

} // namespace deltalab::sim
