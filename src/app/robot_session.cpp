#include <memory>

#include <QCoreApplication>
#include <QMetaObject>
#include <QPointer>

#include <deltalab/app/point_table_model.h>
#include <deltalab/app/robot_session.h>
#include <deltalab/sim/scene_presets.h>
#include <deltalab/sim/virtual_robot_server.h>

namespace deltalab::app {

RobotSession::RobotSession(QObject* parent)
    : QObject(parent)
    , m_points(new PointTableModel(m_kinematics, this)) {
    m_simThread.setObjectName(QStringLiteral("VirtualRobot"));
    // mapDetected comes once per connection, after the feedback that carries the robot's pose.
    connect(&m_link, &link::RobotLink::mapDetected, this, [this] {
        if (const auto pose = m_link.lastFeedback().poseDeg()) {
            adoptPose(*pose);
        }
    });
    // After a HOLD the robot stands short of the last target: the next jog starts where it
    // stopped (the first poll that shows it held and at rest).
    connect(&m_link, &link::RobotLink::feedbackReceived, this,
            [this](const link::RobotFeedback& f) {
                if (!m_adoptAfterHold || !f.held() || (f.status & core::regs::kStatusMoving) != 0) {
                    return;
                }
                m_adoptAfterHold = false;
                if (const auto pose = f.poseDeg()) {
                    adoptPose(*pose);
                }
            });
    connect(&m_motion, &link::MotionControl::holdRequested, this,
            [this] { m_adoptAfterHold = true; });
    // Under local control the robot's own panel moves it: once that ends and the robot is at
    // rest, the next jog starts where the panel left it.
    connect(&m_link, &link::RobotLink::feedbackReceived, this,
            [this](const link::RobotFeedback& f) {
                if (f.localControl()) {
                    m_adoptAfterLocalControl = true;
                    return;
                }
                if (!m_adoptAfterLocalControl || (f.status & core::regs::kStatusMoving) != 0) {
                    return;
                }
                m_adoptAfterLocalControl = false;
                if (const auto pose = f.poseDeg()) {
                    adoptPose(*pose);
                }
            });
    // A jog target the robot refused was never its target: the last one it took is again
    // (Save as P[n] and the next jog step start from there, not from the refused pose).
    connect(&m_link, &link::RobotLink::targetAccepted, this, [this](quint16 sequence) {
        if (sequence == m_lastTargetSequence) {
            m_acceptedTarget = m_lastTarget;
        }
    });
    connect(&m_link, &link::RobotLink::targetRefused, this, [this](quint16 sequence) {
        if (sequence == m_lastTargetSequence && m_acceptedTarget) {
            adoptPose(*m_acceptedTarget);
        }
    });
    // A replay or a program leaves the robot elsewhere than the last jog: the next jog starts
    // where the robot is, not from a stale target.
    connect(&m_motion, &link::MotionControl::motionOwnerChanged, this,
            [this, previous = link::MotionSource::None](link::MotionSource owner) mutable {
                const bool handedBack = owner == link::MotionSource::None &&
                                        previous != link::MotionSource::None &&
                                        previous != link::MotionSource::Jog;
                previous = owner;
                if (handedBack) {
                    if (const auto pose = m_link.lastFeedback().poseDeg()) {
                        adoptPose(*pose);
                    }
                }
            });
}

RobotSession::~RobotSession() {
    m_replay.stop();
    m_link.disconnectFrom();
    stopEmbeddedServer();
    m_simThread.quit();
    m_simThread.wait();
}

void RobotSession::startEmbeddedServer() {
    if (m_embedded) {
        return;
    }
    if (!m_simThread.isRunning()) {
        m_simThread.start();
    }
    sim::SimConfig config = m_embeddedConfig;
    config.bind = QHostAddress(QHostAddress::LocalHost);
    config.port = 0; // a free port, reported by listening()
    m_embedded = new sim::VirtualRobotServer(config);
    m_embedded->moveToThread(&m_simThread);
    connect(&m_simThread, &QThread::finished, m_embedded, &QObject::deleteLater);
    connect(m_embedded, &sim::VirtualRobotServer::listening, this,
            [this](const QHostAddress&, quint16 port) {
                m_embeddedPort = port;
                emit embeddedListening(port);
                if (m_usingEmbedded) {
                    link::LinkSettings s = m_embeddedSettings;
                    s.host = QStringLiteral("127.0.0.1");
                    s.port = port;
                    m_link.connectTo(s);
                }
            });
    connect(m_embedded, &sim::VirtualRobotServer::errorOccurred, this,
            [this](const QString& message) {
                emit errorOccurred(tr("Embedded robot: %1").arg(message));
            });
    QMetaObject::invokeMethod(m_embedded, &sim::VirtualRobotServer::start, Qt::QueuedConnection);
}

void RobotSession::stopEmbeddedServer() {
    if (!m_embedded) {
        return;
    }
    QMetaObject::invokeMethod(m_embedded, &sim::VirtualRobotServer::stop, Qt::QueuedConnection);
    m_embedded->disconnect(this);
    QMetaObject::invokeMethod(m_embedded, &QObject::deleteLater, Qt::QueuedConnection);
    m_embedded = nullptr;
    m_embeddedPort = 0;
}

void RobotSession::connectEmbedded(const link::LinkSettings& base) {
    m_usingEmbedded = true;
    m_cell.setScene(knownCellScene());
    m_embeddedSettings = base;
    if (m_embedded && m_embeddedPort != 0) {
        link::LinkSettings s = base;
        s.host = QStringLiteral("127.0.0.1");
        s.port = m_embeddedPort;
        m_link.connectTo(s);
        return;
    }
    startEmbeddedServer();
}

void RobotSession::connectExternal(const link::LinkSettings& settings) {
    m_usingEmbedded = false;
    m_cell.setScene(knownCellScene());
    if (m_embedded) {
        // The embedded robot stops once the link has left it (its first state change on the
        // way to the new robot): stopped first, it would close the link's connection, which
        // would show as a dropped link being retried.
        auto once = std::make_shared<QMetaObject::Connection>();
        *once = connect(&m_link, &link::RobotLink::stateChanged, this, [this, once] {
            disconnect(*once);
            if (!m_usingEmbedded) {
                stopEmbeddedServer();
            }
        });
    }
    m_link.connectTo(settings);
}

void RobotSession::disconnectRobot() {
    m_link.disconnectFrom();
}

void RobotSession::setEmbeddedConfig(const sim::SimConfig& config) {
    m_embeddedConfig = config;
    m_cell.setScene(knownCellScene());
}

quint64 RobotSession::postToEmbedded(std::function<std::string(sim::VirtualRobotServer&)> task) {
    if (!m_embedded) {
        return 0;
    }
    const quint64 id = m_nextEmbeddedRequest++;
    sim::VirtualRobotServer* server = m_embedded;
    QPointer<RobotSession> self(this);
    // Runs in the robot's thread; the answer is queued back to this (GUI) thread. A call posted
    // to a server deleted meanwhile is discarded with it.
    QMetaObject::invokeMethod(
        server,
        [server, task = std::move(task), id, self] {
            const QString why = QString::fromStdString(task(*server));
            QMetaObject::invokeMethod(
                QCoreApplication::instance(),
                [self, id, why] {
                    if (self) {
                        emit self->embeddedRequestFinished(id, why);
                    }
                },
                Qt::QueuedConnection);
        },
        Qt::QueuedConnection);
    return id;
}

quint64
RobotSession::setEmbeddedValues(const std::vector<std::pair<std::uint16_t, double>>& values) {
    return postToEmbedded([values](sim::VirtualRobotServer& server) {
        return server.registers().setValues(core::regs::Writer::Instructor, values).describe();
    });
}

quint64 RobotSession::setEmbeddedScene(const QString& preset) {
    std::optional<sim::ScenePreset> cell;
    if (preset.isEmpty()) {
        const sim::RobotParameters defaults = sim::SimConfig::labDefaults().robot;
        cell = sim::ScenePreset{defaults.scene, defaults.objects};
    } else {
        cell = sim::scenePreset(preset.toStdString());
    }
    if (!cell) {
        return 0;
    }
    m_embeddedScene = preset;
    return applyEmbeddedCell(cell->scene, cell->parts);
}

quint64 RobotSession::setEmbeddedBelt(double speedMmPerS, double partIntervalS) {
    core::CellScene scene = m_embeddedConfig.robot.scene;
    if (!scene.belt.present) {
        return 0;
    }
    scene.belt.speedMmPerS = speedMmPerS;
    scene.belt.partIntervalS = partIntervalS;
    return applyEmbeddedCell(scene, m_embeddedConfig.robot.objects);
}

quint64 RobotSession::applyEmbeddedCell(const core::CellScene& scene,
                                        const std::vector<sim::TableObject>& parts) {
    m_embeddedConfig.robot.scene = scene;
    m_embeddedConfig.robot.objects = parts;
    m_cell.setScene(knownCellScene());
    emit embeddedSceneChanged();
    return postToEmbedded([scene, parts](sim::VirtualRobotServer& server) {
        sim::RobotParameters p = server.registers().model().parameters();
        p.scene = scene;
        p.objects = parts;
        return server.registers().model().setParameters(p).describe();
    });
}

core::CellScene RobotSession::knownCellScene() const {
    return m_usingEmbedded ? m_embeddedConfig.robot.scene : core::CellScene{};
}

void RobotSession::setGeometry(const core::DeltaGeometry& geometry) {
    m_kinematics = core::DeltaKinematics(geometry);
    m_points->setKinematics(m_kinematics);
    emit geometryChanged(geometry);
}

bool RobotSession::hold() {
    const link::RobotLink::HoldMethod method = m_motion.hold();
    switch (method) {
    case link::RobotLink::HoldMethod::None:
        emit holdSent(false, tr("HOLD not sent: not connected to a robot"));
        return false;
    case link::RobotLink::HoldMethod::Coil:
        emit holdSent(true, tr("HOLD: the robot stops where it is"));
        break;
    case link::RobotLink::HoldMethod::PoseTarget:
        emit holdSent(true, tr("HOLD: this robot has no HOLD coil; its pose was sent as the "
                               "target"));
        break;
    }
    return true;
}

void RobotSession::adoptPose(const core::JointAngles& anglesDeg) {
    m_lastTarget = anglesDeg;
    m_acceptedTarget = anglesDeg; // what the robot holds: a later refusal goes back to it
    emit lastTargetAdopted(m_lastTarget);
}

QString RobotSession::targetRefusal() const {
    if (const QString busy = jogRefusal(); !busy.isEmpty()) {
        return busy;
    }
    if (m_link.state() != link::LinkState::Connected) {
        const QString why = m_link.stateReason();
        return why.isEmpty() ? tr("not connected to a robot")
                             : tr("not connected to a robot (%1)").arg(why);
    }
    return {};
}

namespace {

/// Why `result` (not ok) cannot be sent, as a sentence.
template <typename Result>
std::optional<std::string> unreachable(const core::DeltaKinematics& kinematics,
                                       const Result& result) {
    return kinematics.describe(result);
}

} // namespace

core::FkResult RobotSession::sendJointTarget(const core::JointAngles& anglesDeg,
                                             const Eigen::Vector3d& speedsDegPerS) {
    const core::FkResult fk = m_kinematics.forward(anglesDeg);
    sendJog(anglesDeg, speedsDegPerS, fk.ok() ? std::nullopt : unreachable(m_kinematics, fk));
    return fk;
}

core::IkResult RobotSession::sendWorldTarget(const core::Position& positionMm,
                                             const Eigen::Vector3d& speedsDegPerS) {
    const core::IkResult ik = m_kinematics.inverse(positionMm);
    sendJog(ik.angles, speedsDegPerS, ik.ok() ? std::nullopt : unreachable(m_kinematics, ik));
    return ik;
}

void RobotSession::sendJog(const core::JointAngles& anglesDeg, const Eigen::Vector3d& speedsDegPerS,
                           const std::optional<std::string>& unreachable) {
    if (unreachable) {
        emit targetRejected(QString::fromStdString(*unreachable));
        return;
    }
    const quint16 sequence =
        m_motion.sendJointTarget(link::MotionSource::Jog, anglesDeg, speedsDegPerS);
    if (sequence == 0) {
        emit targetRejected(jogRefusal());
        return;
    }
    m_lastTarget = anglesDeg;
    m_lastTargetSequence = sequence;
    emit targetSent(anglesDeg, sequence);
}

} // namespace deltalab::app
