#pragma once

/// A ProgramRobotPort with no robot (docs/design.md §7; `deltactl run --dry-run`, the runner
/// tests): every joint target is accepted at once and reached after the time its slowest joint
/// needs at the commanded speed (or at once with Options::instant); outputs are acknowledged at
/// once, stored and read back; inputs are set by the owner, now or at a scheduled time. Everything
/// sent is logged.
///
/// Drive it with the runner from one clock: `port.advance(t); runner.tick(t);` or use
/// DryRunPort::run(). Events go to the attached runner, from inside the port calls when due at
/// once (the runner allows that).

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <deltalab/core/program_robot_port.h>

namespace deltalab::core::tp {
class ProgramRunner;
}

namespace deltalab::core {

struct DryRunRecord {
    enum class Kind { Target, Output };
    Kind kind = Kind::Target;
    double timeS = 0;                                        ///< when it was sent [s]
    std::uint16_t sequence = 0;                              ///< Target
    JointAngles anglesDeg = JointAngles::Zero();             ///< Target [deg]
    Eigen::Vector3d speedsDegPerS = Eigen::Vector3d::Zero(); ///< Target [deg/s]
    IoSignal signal = IoSignal::RO;                          ///< Output
    int index = 0;                                           ///< Output
    bool on = false;                                         ///< Output
};

class DryRunPort : public ProgramRobotPort {
public:
    struct Options {
        bool instant = false;                   ///< reach every target at once
        JointAngles startDeg{30.0, 30.0, 30.0}; ///< the pose before the first move [deg]
        Eigen::Vector3d defaultSpeedDegPerS{90.0, 90.0, 90.0}; ///< for a speed of 0 [deg/s]
    };

    DryRunPort();
    explicit DryRunPort(Options options);

    /// The runner that receives accepted / reached (nullptr: none).
    void attach(tp::ProgramRunner* runner) { m_runner = runner; }
    /// Moves the clock to `nowS` [s]: the target in flight is reached when due, scheduled
    /// inputs change.
    void advance(double nowS);
    void setInput(IoSignal signal, int index, bool on);
    /// Sets an input at time `atS` [s] (during a later advance()).
    void scheduleInput(double atS, IoSignal signal, int index, bool on);

    void sendJointTarget(const JointAngles& targetDeg, const Eigen::Vector3d& speedsDegPerS,
                         std::uint16_t sequence) override;
    void setOutput(IoSignal signal, int index, bool on, std::uint32_t write) override;
    bool readSignal(IoSignal signal, int index) const override;
    /// Interpolated linearly along the move in flight.
    JointAngles currentAngles() const override;

    const std::vector<DryRunRecord>& log() const { return m_log; }
    /// Only the output writes, in order, as "RO[1]=ON".
    std::vector<std::string> outputLog() const;
    double now() const { return m_now; }

    /// Ticks `runner` (attached to `port`) every `stepS` [s] from `startS` until it is no
    /// longer Running (finished, aborted, failed or paused) or `limitS` is reached; returns the
    /// time it stopped at [s].
    static double run(tp::ProgramRunner& runner, DryRunPort& port, double stepS, double limitS,
                      double startS = 0);

private:
    /// Appends a record of `kind` at the current time; the caller fills in the rest.
    DryRunRecord& logRecord(DryRunRecord::Kind kind);
    struct Scheduled {
        double atS;
        IoSignal signal;
        int index;
        bool on;
    };

    Options m_options;
    tp::ProgramRunner* m_runner = nullptr;
    double m_now = 0;
    JointAngles m_from = JointAngles::Zero();
    JointAngles m_to = JointAngles::Zero();
    double m_startS = 0;
    double m_reachS = 0;
    bool m_moving = false;
    std::uint16_t m_sequence = 0;
    std::map<std::pair<IoSignal, int>, bool> m_signals;
    std::vector<Scheduled> m_scheduled;
    std::vector<DryRunRecord> m_log;
};

} // namespace deltalab::core
