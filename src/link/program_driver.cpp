#include <deltalab/core/cell_scene.h>
#include <deltalab/core/register_map.h>
#include <deltalab/link/program_driver.h>

namespace deltalab::link {

namespace regs = core::regs;
using core::tp::RunEvent;
using core::tp::RunEventType;
using core::tp::RunResult;
using core::tp::RunState;

namespace {

constexpr int kDefaultTickMs = 10;

QString withLine(const core::tp::RunError& e) {
    QString where = QStringLiteral("line %1").arg(e.pos.line);
    if (!e.program.empty()) {
        where = QString::fromStdString(e.program) + QLatin1Char(' ') + where;
    }
    return where + QStringLiteral(": ") + QString::fromStdString(e.message);
}

} // namespace

ProgramDriver::ProgramDriver(RobotLink& link, const core::DeltaKinematics& kinematics,
                             core::tp::RunnerOptions options, QObject* parent)
    : ProgramDriver(*new MotionControl(link), kinematics, options, parent) {
    m_ownMotion.reset(&m_motion);
}

ProgramDriver::ProgramDriver(MotionControl& motion, const core::DeltaKinematics& kinematics,
                             core::tp::RunnerOptions options, QObject* parent)
    : QObject(parent)
    , m_motion(motion)
    , m_link(motion.link())
    , m_options(options)
    , m_linkUp(m_link.state() == LinkState::Connected) {
    qRegisterMetaType<core::tp::RunEvent>();
    qRegisterMetaType<core::tp::RunState>();
    makeRunner(kinematics);
    m_tick.setInterval(kDefaultTickMs);
    connect(&m_tick, &QTimer::timeout, this, &ProgramDriver::onTick);
    m_motionTimer.setSingleShot(true);
    connect(&m_motionTimer, &QTimer::timeout, this, &ProgramDriver::onMotionTimeout);
    m_clock.start();

    connect(&m_link, &RobotLink::targetAccepted, this, [this](quint16 sequence) {
        if (const std::uint16_t s = runnerSequence(sequence)) {
            m_targetAccepted = true;
            m_runner->onTargetAccepted(s);
        }
    });
    connect(&m_link, &RobotLink::targetRefused, this,
            [this](quint16 sequence, int code, const QString& reason) {
                if (const std::uint16_t s = runnerSequence(sequence)) {
                    m_runner->onTargetRefused(
                        s, QStringLiteral("exception %1 (%2)").arg(code).arg(reason).toStdString());
                }
            });
    // The link's events reach the runner at once, and the runner goes on at once (a tick), so
    // that the next statement's command follows the answer without waiting for the tick timer.
    connect(&m_link, &RobotLink::positionReached, this, [this](quint16 sequence) {
        if (sequence == m_lastLinkSequence) {
            m_moving = false;
            m_motionTimer.stop();
        }
        // lastFeedback() already holds the poll that showed the move reached (the link emits
        // that feedback first), so the next move starts from the pose read with the flag.
        if (const std::uint16_t s = runnerSequence(sequence)) {
            m_runner->onReached(s);
            tickNow();
        }
    });
    connect(&m_link, &RobotLink::feedbackReceived, this, &ProgramDriver::onFeedback);
    connect(
        &m_link, &RobotLink::inputRegistersRead, this,
        [this](quint64 requestId, const QVector<quint16>& values, bool ok, const QString& error) {
            if (requestId != 0 && requestId == m_collisionRead) {
                onCollisionRead(values, ok, error);
            }
        });
    connect(&m_link, &RobotLink::coilWritten, this,
            [this](int address, bool, bool ok, const QString& error, quint64 requestId) {
                const auto written = m_writtenCoils.find(address);
                if (written != m_writtenCoils.end() && written->second.requestId == requestId) {
                    m_writtenCoils.erase(written); // from now on the polled value is the truth
                }
                const auto write = m_outputWrites.find(requestId);
                if (write == m_outputWrites.end()) {
                    return; // not the runner's (the I/O window's, say)
                }
                const std::uint32_t runnerWrite = write->second;
                m_outputWrites.erase(write);
                m_runner->onOutputWritten(runnerWrite, ok, error.toStdString());
                tickNow();
            });
    connect(&m_link, &RobotLink::stateChanged, this,
            [this](LinkState state, const QString&) { onLinkStateChanged(state); });
    // A HOLD from anywhere (the pendant's HOLD, Esc) aborts the program.
    connect(&m_motion, &MotionControl::holdRequested, this, [this] {
        if (m_runner->active()) {
            m_runner->abort();
        }
    });
}

ProgramDriver::~ProgramDriver() = default;

void ProgramDriver::makeRunner(const core::DeltaKinematics& kinematics) {
    // R[] and PR[] are the controller's: they outlive a new geometry, as they outlive a run.
    std::map<int, double> registers;
    std::map<int, core::tp::PositionRegister> positionRegisters;
    if (m_runner) {
        registers = m_runner->registers();
        positionRegisters = m_runner->positionRegisters();
    }
    core::ProgramRobotPort& port = *this;
    m_runner = std::make_unique<core::tp::ProgramRunner>(port, kinematics, m_options);
    for (const auto& [index, value] : registers) {
        m_runner->setRegister(index, value);
    }
    for (const auto& [index, value] : positionRegisters) {
        m_runner->setPositionRegister(index, value);
    }
    if (!m_linkUp) {
        m_runner->onLinkLost();
    }
    m_runner->setListener([this](const RunEvent& e) { onRunnerEvent(e); });
}

bool ProgramDriver::setKinematics(const core::DeltaKinematics& kinematics) {
    if (m_runner->active()) {
        return false;
    }
    makeRunner(kinematics);
    return true;
}

RunResult ProgramDriver::start(const core::tp::Program& program, const core::PointList& points,
                               core::tp::ProgramLoader loader, bool startPaused) {
    if (m_runner->active()) {
        return RunResult::InvalidState;
    }
    if (!m_motion.acquire(MotionSource::Program)) {
        return RunResult::Busy;
    }
    m_sequences.clear();
    m_outputWrites.clear();
    m_moving = false;
    m_targetAccepted = false;
    m_collisionRead = 0;
    m_pendingReason = EndReason::None;
    m_pendingMessage.clear();
    // Motion starts where the robot is: its actual angles, or on the original block the target
    // it holds (read on connect and every poll), never an assumed 0°.
    if (const auto pose = m_link.lastFeedback().poseDeg()) {
        m_commanded = *pose;
    }
    const RunResult r = m_runner->start(program, points, std::move(loader), startPaused);
    if (r != RunResult::Ok) {
        m_motion.release(MotionSource::Program);
        return r;
    }
    m_endReason = EndReason::None;
    // The first tick comes from the timer, never from inside start(): a caller's event loop
    // may not be running yet when a program without motion ends.
    m_tick.start();
    emit stateChanged(m_runner->state());
    emit lineChanged(currentLine());
    return r;
}

RunResult ProgramDriver::resume() {
    const RunResult r = m_runner->resume();
    if (r == RunResult::Ok) {
        emit stateChanged(m_runner->state());
    }
    return r;
}

RunResult ProgramDriver::step() {
    const RunResult r = m_runner->step();
    if (r == RunResult::Ok) {
        emit stateChanged(m_runner->state());
    }
    return r;
}

RunResult ProgramDriver::abort() {
    return m_runner->abort(); // the Aborted event ends the run
}

void ProgramDriver::tickNow() {
    if (m_tick.isActive()) {
        onTick();
    }
}

void ProgramDriver::onTick() {
    m_runner->tick(static_cast<double>(m_clock.nsecsElapsed()) * 1e-9);
    if (!m_runner->active()) {
        m_tick.stop();
    }
}

void ProgramDriver::sendJointTarget(const core::JointAngles& targetDeg,
                                    const Eigen::Vector3d& speedsDegPerS, std::uint16_t sequence) {
    const quint16 linkSequence = sendOwnTarget(m_motion, MotionSource::Program, m_sequences,
                                               targetDeg, speedsDegPerS, sequence);
    if (linkSequence == 0) {
        return; // the program owns the robot while it runs: cannot happen
    }
    m_lastLinkSequence = linkSequence;
    m_commanded = targetDeg;
    m_moving = true;
    if (m_motionTimeoutMs > 0) {
        m_motionTimer.start(m_motionTimeoutMs);
    }
}

std::uint16_t ProgramDriver::runnerSequence(quint16 linkSequence) const {
    return m_sequences.own(linkSequence);
}

int ProgramDriver::coilAddress(core::IoSignal signal, int index) {
    if (signal == core::IoSignal::RO && index >= 1 && index <= regs::kRobotOutputCount) {
        return index == 1 ? regs::kCoilEffector : regs::kCoilRobotOutputs + (index - 2);
    }
    if (signal == core::IoSignal::DO && index >= 1 && index <= regs::kDigitalOutputCount) {
        return regs::kCoilDigitalOutputs + (index - 1);
    }
    return -1;
}

void ProgramDriver::setOutput(core::IoSignal signal, int index, bool on, std::uint32_t write) {
    const int address = coilAddress(signal, index);
    if (address < 0) {
        // The runner asks signalProblem() first, so this is not reached; answered all the same.
        m_runner->onOutputWritten(write, false, "not an output of the register map");
        return;
    }
    const quint64 requestId = m_link.writeCoil(address, on);
    m_writtenCoils[address] = WrittenCoil{on, requestId};
    m_outputWrites[requestId] = write;
}

std::optional<std::string> ProgramDriver::signalProblem(core::IoSignal signal, int index) const {
    if (m_link.mapSupport() != MapSupport::Original) {
        return ProgramRobotPort::signalProblem(signal, index);
    }
    // The original lab robot's block: the effector (coil 0) and its sensor (coil 2) only.
    const bool present =
        index == 1 && (signal == core::IoSignal::RO || signal == core::IoSignal::RI);
    if (present) {
        return std::nullopt;
    }
    return std::string(core::toString(signal)) + "[" + std::to_string(index) +
           "]: the robot has only the original register block, whose only signals are RO[1] "
           "(the effector) and RI[1] (its sensor)";
}

bool ProgramDriver::readSignal(core::IoSignal signal, int index) const {
    const RobotFeedback& f = m_link.lastFeedback();
    if (index < 1) {
        return false;
    }
    const auto i = static_cast<std::size_t>(index - 1);
    switch (signal) {
    case core::IoSignal::RI: return index == 1 && f.sensor;
    case core::IoSignal::DI: return i < f.digitalInputs.size() && f.digitalInputs[i];
    case core::IoSignal::RO:
    case core::IoSignal::DO: {
        const auto written = m_writtenCoils.find(coilAddress(signal, index));
        if (written != m_writtenCoils.end()) {
            return written->second.on;
        }
        if (signal == core::IoSignal::RO) {
            return i < f.robotOutputs.size() && f.robotOutputs[i];
        }
        return i < f.digitalOutputs.size() && f.digitalOutputs[i];
    }
    }
    return false;
}

core::JointAngles ProgramDriver::currentAngles() const {
    const RobotFeedback& f = m_link.lastFeedback();
    return f.hasActuals ? f.anglesDeg : m_commanded;
}

void ProgramDriver::onLinkStateChanged(LinkState state) {
    if (!linkUpChanged(state, m_linkUp)) {
        return;
    }
    if (!m_linkUp) {
        m_moving = false;
        m_motionTimer.stop();
        m_runner->onLinkLost(); // an active program fails at its line
    } else {
        m_runner->onLinkRestored();
    }
}

void ProgramDriver::onMotionTimeout() {
    if (!m_runner->active() || !m_moving) {
        return;
    }
    m_pendingReason = EndReason::Timeout;
    m_pendingMessage = QStringLiteral("line %1: the target was not reached within %2 s")
                           .arg(currentLine())
                           .arg(m_motionTimeoutMs / 1000.0);
    m_runner->abort();
}

void ProgramDriver::onFeedback(const RobotFeedback& feedback) {
    const bool collided = (feedback.status & regs::kStatusCollision) != 0;
    if (collided && m_targetAccepted && m_collisionRead == 0 && m_runner->active()) {
        // What was hit is in the cell block: read it, then end the program with it.
        m_moving = false;
        m_motionTimer.stop();
        m_collisionRead = m_link.readInputRegisters(
            regs::kInputCollisionKind, regs::kInputCollisionPoint + 6 - regs::kInputCollisionKind);
        return;
    }
    tickNow(); // a WAIT on an input goes on at once
}

void ProgramDriver::onCollisionRead(const QVector<quint16>& values, bool ok, const QString& error) {
    if (!m_runner->active()) {
        return;
    }
    QString message =
        QStringLiteral("line %1: the robot stopped at a collision (what it hit could not be "
                       "read: %2)")
            .arg(currentLine())
            .arg(error);
    constexpr int kZ = regs::kInputCollisionPoint + 4 - regs::kInputCollisionKind;
    if (ok && values.size() > kZ + 1) {
        const auto kind = static_cast<core::CollisionKind>(values[0]);
        const double z = regs::decodeFloat(values[kZ], values[kZ + 1], m_link.settings().wordOrder);
        message =
            QStringLiteral("line %1: the robot stopped: %2")
                .arg(currentLine())
                .arg(QString::fromStdString(core::describeCollision(kind, values[1] != 0, z)));
    }
    m_pendingReason = EndReason::Collision;
    m_pendingMessage = message;
    m_runner->abort();
}

void ProgramDriver::holdRobot() {
    if (!m_moving || !m_linkUp) {
        return;
    }
    m_moving = false;
    m_motionTimer.stop();
    m_lastLinkSequence = 0;
    m_motion.hold(); // HOLD: the robot stops where it is (nothing when a HOLD is under way)
}

void ProgramDriver::onRunnerEvent(const RunEvent& e) {
    switch (e.type) {
    case RunEventType::LineStarted:
        emit programEvent(e);
        emit lineChanged(static_cast<int>(e.pos.line));
        return;
    case RunEventType::Paused:
    case RunEventType::Resumed:
        emit programEvent(e);
        emit stateChanged(m_runner->state());
        return;
    case RunEventType::Finished:
        emit programEvent(e);
        end(EndReason::Finished, true, QStringLiteral("END reached"));
        return;
    case RunEventType::Aborted:
        emit programEvent(e);
        holdRobot();
        if (m_pendingReason != EndReason::None) {
            end(m_pendingReason, false, m_pendingMessage);
        } else {
            end(EndReason::Aborted, false,
                QStringLiteral("aborted at line %1").arg(static_cast<int>(e.pos.line)));
        }
        return;
    case RunEventType::Failed: {
        emit programEvent(e);
        const bool lost = !m_linkUp;
        if (!lost) {
            holdRobot();
        }
        end(lost ? EndReason::LinkLost : EndReason::ProgramError, false,
            withLine(m_runner->error()));
        return;
    }
    default: emit programEvent(e); return;
    }
}

void ProgramDriver::end(EndReason reason, bool ok, const QString& message) {
    m_endReason = reason;
    m_motionTimer.stop();
    m_tick.stop();
    m_motion.release(MotionSource::Program); // before `finished`: its slots may move the robot
    emit finished(ok, message);
    emit stateChanged(m_runner->state());
}

} // namespace deltalab::link
