#include <algorithm>

#include <deltalab/core/dry_run_port.h>
#include <deltalab/core/program_runner.h>

namespace deltalab::core {

DryRunPort::DryRunPort()
    : DryRunPort(Options{}) {}

DryRunPort::DryRunPort(Options options)
    : m_options(std::move(options))
    , m_from(m_options.startDeg)
    , m_to(m_options.startDeg) {}

void DryRunPort::advance(double nowS) {
    m_now = nowS;
    for (auto it = m_scheduled.begin(); it != m_scheduled.end();) {
        if (it->atS <= nowS) {
            const Scheduled s = *it;
            it = m_scheduled.erase(it);
            setInput(s.signal, s.index, s.on);
        } else {
            ++it;
        }
    }
    if (m_moving && nowS >= m_reachS) {
        m_moving = false;
        m_from = m_to;
        if (m_runner) {
            m_runner->onReached(m_sequence);
        }
    }
}

void DryRunPort::setInput(IoSignal signal, int index, bool on) {
    m_signals[{signal, index}] = on;
    if (m_runner) {
        m_runner->onInputsChanged();
    }
}

void DryRunPort::scheduleInput(double atS, IoSignal signal, int index, bool on) {
    m_scheduled.push_back({atS, signal, index, on});
}

void DryRunPort::sendJointTarget(const JointAngles& targetDeg, const Eigen::Vector3d& speedsDegPerS,
                                 std::uint16_t sequence) {
    DryRunRecord& r = logRecord(DryRunRecord::Kind::Target);
    r.sequence = sequence;
    r.anglesDeg = targetDeg;
    r.speedsDegPerS = speedsDegPerS;
    m_from = currentAngles();
    m_to = targetDeg;
    double duration = 0;
    for (Eigen::Index i = 0; i < 3; ++i) {
        const double v = speedsDegPerS[i] > 0 ? speedsDegPerS[i] : m_options.defaultSpeedDegPerS[i];
        duration = std::max(duration, std::abs(m_to[i] - m_from[i]) / v);
    }
    m_startS = m_now;
    m_reachS = m_now + (m_options.instant ? 0.0 : duration);
    m_sequence = sequence;
    m_moving = true;
    if (m_runner) {
        m_runner->onTargetAccepted(sequence);
    }
    if (m_reachS <= m_now) {
        advance(m_now);
    }
}

DryRunRecord& DryRunPort::logRecord(DryRunRecord::Kind kind) {
    DryRunRecord& r = m_log.emplace_back();
    r.kind = kind;
    r.timeS = m_now;
    return r;
}

void DryRunPort::setOutput(IoSignal signal, int index, bool on, std::uint32_t write) {
    m_signals[{signal, index}] = on;
    DryRunRecord& r = logRecord(DryRunRecord::Kind::Output);
    r.signal = signal;
    r.index = index;
    r.on = on;
    if (m_runner) {
        m_runner->onOutputWritten(write, true, {}); // no robot: acknowledged at once
    }
}

bool DryRunPort::readSignal(IoSignal signal, int index) const {
    const auto it = m_signals.find({signal, index});
    return it != m_signals.end() && it->second;
}

JointAngles DryRunPort::currentAngles() const {
    if (!m_moving || m_reachS <= m_startS) {
        return m_moving ? m_to : m_from;
    }
    const double s = std::clamp((m_now - m_startS) / (m_reachS - m_startS), 0.0, 1.0);
    return m_from + s * (m_to - m_from);
}

std::vector<std::string> DryRunPort::outputLog() const {
    std::vector<std::string> out;
    for (const DryRunRecord& r : m_log) {
        if (r.kind == DryRunRecord::Kind::Output) {
            out.push_back(std::string(toString(r.signal)) + "[" + std::to_string(r.index) +
                          "]=" + (r.on ? "ON" : "OFF"));
        }
    }
    return out;
}

double DryRunPort::run(tp::ProgramRunner& runner, DryRunPort& port, double stepS, double limitS,
                       double startS) {
    double t = startS;
    port.advance(t);
    runner.tick(t);
    while (runner.state() == tp::RunState::Running && t < limitS) {
        t += stepS;
        port.advance(t);
        runner.tick(t);
    }
    return t;
}

} // namespace deltalab::core
