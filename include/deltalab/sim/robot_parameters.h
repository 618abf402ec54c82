#pragma once

/// The virtual robot's parameters are core values (core/robot_parameters.h), because the
/// register table that the server and the pendant share is laid over them; the simulation
/// names them as its own.

#include <deltalab/core/robot_parameters.h>

namespace deltalab::sim {

using core::LinkMasses;
using core::ModelFaults;
using core::MotionParameters;
using core::MotorParameters;
using core::ParameterCheck;
using core::ParameterError;
using core::PidGains;
using core::RobotParameters;
using core::TableObject;
using core::validateParameters;

} // namespace deltalab::sim
