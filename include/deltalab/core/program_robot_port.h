#pragma once

/// What the program runner (tp::ProgramRunner) needs from a robot beyond RobotPort's joint
/// targets: digital outputs, signal reads, the current pose and which signals the robot has. A
/// separate interface so that ReplayEngine and its RobotPort implementations stay as they are;
/// the link module implements it over RobotLink (coils and discrete inputs, docs/register-map.md),
/// DryRunPort with no robot.
///
/// Same contract as RobotPort: calls return at once and never wait; outcomes of joint targets
/// and output writes come back through the runner's event inputs (onTargetAccepted…,
/// onOutputWritten), which may be called from inside a port call.

#include <optional>
#include <string>

#include <deltalab/core/kinematics_types.h>
#include <deltalab/core/robot_port.h>

namespace deltalab::core {

/// The robot's digital signals a program reads and writes (docs/program-language.md).
enum class IoSignal {
    RI, ///< robot input (end-effector sensor)
    DI, ///< digital input
    RO, ///< robot output (end effector)
    DO, ///< digital output
};

/// "RI", "DI", "RO", "DO".
const char* toString(IoSignal signal);

/// How many of each signal the full DeltaLab register map has: RI[1], DI[1..16], RO[1..8],
/// DO[1..16] (docs/register-map.md).
int signalCountInMap(IoSignal signal);

class ProgramRobotPort : public RobotPort {
public:
    /// Sets output RO[index] or DO[index] (a signal signalProblem() accepts). `write` numbers
    /// the write (1, 2, … in the order of the calls): the port answers every write exactly once
    /// with ProgramRunner::onOutputWritten(write, ok, reason) when the robot acknowledged it
    /// (ok) or refused it or it was lost (the reason says which). The robot receives outputs
    /// and targets in the order the calls were made.
    virtual void setOutput(IoSignal signal, int index, bool on, std::uint32_t write) = 0;
    /// The latest known value of any signal (an output reads back as last set or polled);
    /// false when unknown.
    virtual bool readSignal(IoSignal signal, int index) const = 0;
    /// The robot's latest known joint angles [deg] (LPOS/JPOS and the start of the first move).
    virtual JointAngles currentAngles() const = 0;
    /// Why the robot cannot read or write `signal`[index] ("the robot has only RO[1] …"), or
    /// nullopt when it has that signal. The default allows the full DeltaLab map.
    virtual std::optional<std::string> signalProblem(IoSignal signal, int index) const;

protected:
    ProgramRobotPort() = default;
};

} // namespace deltalab::core
