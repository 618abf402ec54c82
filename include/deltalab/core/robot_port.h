#pragma once

/// What core's point-list replay needs from a robot: an abstract, non-blocking output port
/// (the program runner's wider one, ProgramRobotPort, builds on it). core knows no Modbus and
/// no Qt; the link module implements this over RobotLink, tests with a recording fake.
///
/// Contract for implementations:
/// - Calls return at once; they never wait for the robot. The outcome of a command comes back
///   later through the engine's event inputs (ReplayEngine::onTargetAccepted, onTargetRefused,
///   onReached, onLinkLost, onLinkRestored), carrying the same sequence number.
/// - Calling those inputs from inside a port call (a synchronous fake) is allowed: the engines
///   queue such re-entrant work and run it after the port call returns, never recursively.
/// - A port is used from one thread (the engine's owner); it may forward across threads itself.

#include <cstdint>

#include <Eigen/Core>

#include <deltalab/core/kinematics_types.h>

namespace deltalab::core {

class RobotPort {
public:
    virtual ~RobotPort() = default;

    /// Commands one joint move: target θ1..θ3 [deg], joint speed limits v1..v3 [deg/s] (0 = robot
    /// default), and the move's sequence number (holding registers 0–12, docs/design.md §4). The
    /// robot answers accepted or refused for this sequence, then reached when it is there.
    virtual void sendJointTarget(const JointAngles& targetDeg, const Eigen::Vector3d& speedsDegPerS,
                                 std::uint16_t sequence) = 0;

protected:
    RobotPort() = default;
    RobotPort(const RobotPort&) = default;
    RobotPort& operator=(const RobotPort&) = default;
};

} // namespace deltalab::core
