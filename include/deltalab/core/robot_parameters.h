#pragma once

/// Everything that defines one virtual delta robot (docs/register-map.md): dimensions, motors,
/// PID gains, link masses, motion limits, the objects on its table and the model-side faults.
/// Plain values with the original lab robot's defaults; no Qt. They live in core because the
/// register table (register_table.h) that the server and the pendant share is laid over them.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <deltalab/core/cell_scene.h>
#include <deltalab/core/delta_geometry.h>

namespace deltalab::core {

/// The DC motor of one joint. Defaults: the original lab robot's motor.
struct MotorParameters {
    /// Rotor inertia [kg·m²]. The original tool's UI labels this value kg·cm²; taken as
    /// kg·m² it gives a plausible mechanical time constant (≈ 9 ms) for this motor.
    double inertia = 0.00005;
    double km = 0.115;           ///< back-EMF constant [V·s/rad]
    double kt = 0.115;           ///< torque constant [N·m/A]
    double inductance = 0.00058; ///< [H]
    double resistance = 2.3;     ///< [Ω]
    double maxTorque = 1.4;      ///< motor torque limit [N·m]
    double voltage = 10.0;       ///< nominal supply voltage; the drive saturates here [V]
    double friction = 0.0004;    ///< viscous friction Bm [N·m/krpm]
    double gearRatio = 100.0;    ///< motor turns per joint turn
};

/// Position loop of one joint: error in joint degrees → motor voltage.
struct PidGains {
    double kp = 4.0;  ///< [V/deg]
    double ki = 40.0; ///< [V/(deg·s)]
    double kd = 0.02; ///< [V·s/deg]
};

/// Link masses [kg], per arm: upper arm k is LAk, forearm k is LBk. A forearm's mass is split
/// between its knee (joint k's load alone) and its wrist (on the platform, which every joint
/// carries).
struct LinkMasses {
    std::array<double, 3> upperArm{1.0, 1.0, 1.0}; ///< LA1–LA3 [kg]
    std::array<double, 3> forearm{1.0, 1.0, 1.0};  ///< LB1–LB3 [kg]
    double platform = 1.0;                         ///< moving platform with its payload [kg]
};

/// How moves are shaped and when a move counts as reached.
struct MotionParameters {
    std::array<double, 3> defaultSpeedDegPerS{40.0, 40.0, 40.0};     ///< when register = 0 [deg/s]
    std::array<double, 3> accelerationDegPerS2{400.0, 400.0, 400.0}; ///< [deg/s²]
    double toleranceDeg = 0.05;      ///< every joint this close to its target [deg]
    double settleSpeedDegPerS = 0.5; ///< …and slower than this [deg/s]
    double settleTimeS = 0.05;       ///< …for this long [s]
    /// Beyond this following error (setpoint − actual) the status shows a fault [deg].
    double followingErrorDeg = 10.0;
};

/// A part in the cell the effector sensor can see and the gripper can pick: an upright
/// cylinder, here where the scene starts.
struct TableObject {
    std::string name;
    double x = 0;        ///< centre [mm]
    double y = 0;        ///< centre [mm]
    double z = -260;     ///< top surface [mm]
    double radius = 20;  ///< [mm]
    double height = 20;  ///< [mm]
    double massKg = 0.2; ///< what it adds to the platform while held [kg]
};

/// Faults inside the robot (the transport's faults live with the server).
struct ModelFaults {
    int stalledJoint = 0;       ///< 1–3: that joint is jammed and does not move; 0 none
    double encoderNoiseDeg = 0; ///< uniform noise ± this on every measured angle [deg]
    enum class StuckSensor : std::uint8_t { None = 0, StuckOff = 1, StuckOn = 2 };
    StuckSensor stuckSensor = StuckSensor::None;
    std::uint64_t seed = 0x5eed; ///< the noise is deterministic for a given seed
};

struct RobotParameters {
    DeltaGeometry geometry = DeltaGeometry::labRobot();
    /// Joint k's motor is motors[k − 1]; all three are the lab robot's motor by default.
    std::array<MotorParameters, 3> motors{};
    std::array<PidGains, 3> pid{};
    LinkMasses masses;
    MotionParameters motion;
    std::uint16_t driveEnableMask = 0x7; ///< bit k−1: joint k's drive is powered
    bool gravity = true;
    /// The effector sensor sees an object this far above its top surface [mm].
    double sensorRangeMm = 15.0;
    std::vector<TableObject> objects;
    /// The table, bins, belt and floor the parts and the effector meet.
    CellScene scene;
    /// DI[n] follows DO[n] (a loopback plug) unless false; then DI = `digitalInputs`.
    bool inputLoopback = true;
    std::array<bool, 16> digitalInputs{};
    ModelFaults faults;
};

namespace regs {
struct RegisterInfo;
}

/// Why a set of parameters, or a change to them, cannot be used.
enum class ParameterError {
    None,
    Geometry,    ///< validateGeometry() refused the dimensions or joint limits
    OutOfRange,  ///< a value of the register table is NaN, infinite or outside its row's limits
    NotPositive, ///< a value outside the table that must be > 0 is not (following error)
    Negative,    ///< a value outside the table that must be ≥ 0 is not (sensor range)
    BadObject,   ///< a table object has a non-finite centre or a radius ≤ 0
    BadScene,    ///< a value of the cell scene (table, bins, belt) is unusable
    // Only from a change by address (sim::RobotRegisters::setValues):
    NotAParameter, ///< the holding register is no parameter of the robot
    NotWritable,   ///< the writer may not write the row
    ValueRefused,  ///< OutOfRange for a value given by address, worded without unit and value
};

/// The outcome of validateParameters() (and of the sim's calls that set parameters): `ok()`,
/// or the kind of problem with the value concerned.
struct ParameterCheck {
    ParameterError error = ParameterError::None;
    GeometryCheck geometry; ///< Geometry: what validateGeometry() said
    /// OutOfRange, NotWritable, ValueRefused: the register table's row (its label, unit,
    /// limits); rows live as long as the program.
    const regs::RegisterInfo* row = nullptr;
    std::uint16_t address = 0; ///< NotAParameter: the holding register asked for
    /// NotPositive, Negative: the value's name; BadObject: the object's; BadScene: what is wrong
    std::string name;
    double value = 0; ///< OutOfRange, NotPositive, Negative: the value refused

    bool ok() const { return error == ParameterError::None; }
    /// A sentence naming the offending value, "" when ok: "Kt torque constant [N·m/A] must be
    /// > 0 (got 0)", "Stalled motor is not writable here".
    std::string describe() const;
};

/// Whether `p` is usable. The range of every value the register table holds is the table's
/// (register_table.h); the checks that span several values (geometry, joint limits) are
/// validateGeometry()'s.
ParameterCheck validateParameters(const RobotParameters& p);

} // namespace deltalab::core
