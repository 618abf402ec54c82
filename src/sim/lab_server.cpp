#include <algorithm>

#include <QMetaObject>

#include <deltalab/sim/lab_server.h>

namespace deltalab::sim {

LabServer::LabServer(int threads)
    : m_threadLimit(threads > 0 ? threads : std::max(1, QThread::idealThreadCount())) {}

LabServer::~LabServer() {
    // Each worker deletes its own robots (their sockets and timers belong to it), then stops.
    for (std::size_t w = 0; w < m_workers.size(); ++w) {
        std::vector<VirtualRobotServer*> mine;
        for (std::size_t i = w; i < m_robots.size(); i += m_workers.size()) {
            mine.push_back(m_robots[i]);
        }
        if (!mine.empty()) {
            QMetaObject::invokeMethod(
                mine.front(),
                [&mine] {
                    for (VirtualRobotServer* robot : mine) {
                        delete robot;
                    }
                },
                Qt::BlockingQueuedConnection);
        }
        m_workers[w]->quit();
        m_workers[w]->wait();
    }
}

QThread* LabServer::threadOf(int i) const {
    return m_workers.at(static_cast<std::size_t>(i) % m_workers.size()).get();
}

LabServer::Ports LabServer::addRobot(const SimConfig& config,
                                     const std::function<void(VirtualRobotServer&)>& prepare) {
    const std::size_t index = m_robots.size();
    const std::size_t worker = index % static_cast<std::size_t>(m_threadLimit);
    if (worker >= m_workers.size()) {
        m_workers.push_back(std::make_unique<QThread>());
        m_workers.back()->setObjectName(QString("robots-%1").arg(worker + 1));
        m_workers.back()->start();
    }
    auto* robot = new VirtualRobotServer(config);
    if (prepare) {
        prepare(*robot);
    }
    robot->moveToThread(m_workers[worker].get());
    Ports ports;
    QMetaObject::invokeMethod(
        robot,
        [robot, &config, &ports] {
            const bool ok = robot->listen(config.bind, config.port) && robot->listenExtraPorts();
            if (!ok) {
                ports.error = robot->errorString();
                delete robot;
                return;
            }
            ports.address = robot->serverAddress();
            ports.port = robot->serverPort();
            ports.observerPort = robot->observerPort();
            ports.instructorPort = robot->instructorPort();
        },
        Qt::BlockingQueuedConnection);
    if (ports.ok()) {
        // Round-robin stays true only if a failed robot takes no place: it is deleted above.
        m_robots.push_back(robot);
    }
    return ports;
}

} // namespace deltalab::sim
