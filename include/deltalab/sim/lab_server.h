#pragma once

/// LabServer: a lab's robots served from a few worker threads (deltasim --robots N).
///
/// Every robot is a VirtualRobotServer of its own (its ports, clients, clock and model); the
/// LabServer spreads them round-robin over worker threads, each running an event loop, so a
/// class of robots uses every core while each robot's model still runs in one thread only —
/// stepped by its own clock, deterministic as in a single-threaded server. Nothing is shared
/// between robots, so the workers need no locks.
///
/// Threading: create, use and destroy a LabServer in one thread (deltasim's main thread).
/// addRobot() blocks that thread until the robot's ports are open in its worker; robot(i)
/// lives in its worker thread: connect to its signals (they arrive queued) and call its
/// functions only through QMetaObject::invokeMethod. The destructor stops every robot in its
/// own thread, then the workers.

#include <functional>
#include <memory>
#include <vector>

#include <QHostAddress>
#include <QString>
#include <QThread>

#include <deltalab/sim/sim_config.h>
#include <deltalab/sim/virtual_robot_server.h>

namespace deltalab::sim {

class LabServer {
public:
    /// Where a robot listens, once addRobot() has opened its ports.
    struct Ports {
        QString error; ///< empty when every port of the robot is open
        QHostAddress address;
        std::uint16_t port = 0;
        std::uint16_t observerPort = 0;   ///< 0 when the robot has none
        std::uint16_t instructorPort = 0; ///< 0 when the robot has none

        bool ok() const { return error.isEmpty(); }
    };

    /// Up to `threads` worker threads (0 = one per core, QThread::idealThreadCount()); a
    /// worker starts with the first robot it gets, so there are never more than robots.
    explicit LabServer(int threads = 0);
    ~LabServer();
    LabServer(const LabServer&) = delete;
    LabServer& operator=(const LabServer&) = delete;

    /// Creates a robot with `config`, lets `prepare` connect to its signals (in this thread,
    /// before any client can reach it), hands it to the next worker and opens its ports there:
    /// the main port, and the observer and instructor ports when the config has them. A robot whose
    /// ports cannot be opened is removed again (see Ports::error).
    Ports addRobot(const SimConfig& config,
                   const std::function<void(VirtualRobotServer&)>& prepare = {});

    int robotCount() const { return static_cast<int>(m_robots.size()); }
    /// The most workers robots are spread over.
    int threadLimit() const { return m_threadLimit; }
    /// Workers started so far.
    int threadCount() const { return static_cast<int>(m_workers.size()); }
    /// Robot `i` (in the order added); it lives in threadOf(i).
    VirtualRobotServer* robot(int i) const { return m_robots.at(static_cast<std::size_t>(i)); }
    QThread* threadOf(int i) const;

private:
    int m_threadLimit;
    std::vector<std::unique_ptr<QThread>> m_workers;
    std::vector<VirtualRobotServer*> m_robots; ///< owned; deleted in their worker threads
};

} // namespace deltalab::sim
