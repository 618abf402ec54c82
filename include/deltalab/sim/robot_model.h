#pragma once

/// The virtual delta robot's physics and drive (docs/design.md §5), pure C++17, no Qt.
///
/// Per joint: a DC motor (armature circuit R, L, back-EMF Km, torque Kt, rotor inertia J,
/// viscous friction Bm) behind a gearbox, driven by a voltage-saturated PID position loop with
/// velocity feed-forward that follows a speed- and acceleration-limited setpoint. The load is
/// the upper arm, half of the forearm and a third of the platform, with gravity coupled through
/// the robot's Jacobian. Time advances in fixed 1 ms steps (the plant is integrated in four
/// sub-steps, the armature current exactly), so a given sequence of calls always produces the
/// same trajectory, bit for bit.
///
/// The robot stands in a work cell (cell.h): the effector RO[1] is a suction gripper, a held
/// part's mass loads the arms (the drive's feed-forward does not know it: the PID carries it),
/// and a step that would take the effector or a held part deeper into the table, a bin, the
/// belt or the floor does not happen: the robot stops where it touched, with a collision
/// fault, until the next accepted target.
///
/// A RobotModel is a plain value owned by one thread; it has no locks.

#include <array>
#include <cstdint>
#include <string>

#include <deltalab/core/delta_kinematics.h>
#include <deltalab/core/register_map.h>
#include <deltalab/sim/cell.h>
#include <deltalab/sim/robot_parameters.h>

namespace deltalab::sim {

/// One joint's state as the outside sees it.
struct JointState {
    double angleDeg = 0;     ///< measured angle (with encoder noise, if any) [deg]
    double trueAngleDeg = 0; ///< angle without noise [deg]
    double speedDegPerS = 0; ///< [deg/s]
    double setpointDeg = 0;  ///< where the profile is now [deg]
    double targetDeg = 0;    ///< end of the current move [deg]
    double voltage = 0;      ///< applied motor voltage [V]
    double current = 0;      ///< armature current [A]
};

class RobotModel {
public:
    static constexpr double kStepS = 0.001; ///< one step() [s]

    /// Starts at rest at θ = 0 on every joint (if valid), holding it, reached.
    explicit RobotModel(const RobotParameters& parameters = {});

    const RobotParameters& parameters() const { return m_p; }
    const core::DeltaKinematics& kinematics() const { return m_kin; }
    /// Replaces every parameter; the state (angles, speeds, move) is kept. ok() when
    /// accepted, else validateParameters()'s reason (nothing changed).
    ParameterCheck setParameters(const RobotParameters& parameters);

    /// Why `targetDeg` would be refused (None when it would be accepted).
    core::regs::RejectReason checkTarget(const std::array<double, 3>& targetDeg) const;
    /// Starts a move to `targetDeg` [deg] (refused whole if checkTarget() says so). Clears
    /// "reached" and a collision at once; `sequence` becomes completedSequence() when this move
    /// is reached.
    core::regs::RejectReason setTarget(const std::array<double, 3>& targetDeg,
                                       std::uint16_t sequence = 0);
    /// HOLD: stops the current move now. Every joint's setpoint brakes from the speed it has,
    /// the joints together (so the effector stays on its path) and the fastest-stopping one
    /// at its acceleration limit, and the robot holds where the setpoints stop: targetDeg()
    /// becomes that pose. reached() stays false, and the move's sequence number is never
    /// completed, until the next setTarget() (which also ends the hold). At rest, it holds
    /// where it stands.
    void hold();
    /// HOLD is on: hold() was called and no target has been set since.
    bool held() const { return m_held; }
    /// Per-joint speed limits [deg/s]; 0 = the parameters' default speed. Must be ≥ 0.
    void setSpeedLimits(const std::array<double, 3>& degPerS);
    /// Speed override [%], clamped to 1–100.
    void setOverride(int percent);
    int overridePercent() const { return m_override; }

    /// Places the robot at rest at `anglesDeg` (within limits), target = there, reached.
    void resetAt(const std::array<double, 3>& anglesDeg);

    /// Advances the model by kStepS.
    void step();
    /// Advances by `count` steps.
    void run(std::uint64_t count);
    /// No dynamics: the current move completes now (angles = target, at rest, reached).
    void jumpToTarget();

    // ---- I/O ----
    /// RO[1..8] (RO[1] is the effector), DO[1..16]; DI[1..16].
    void setRobotOutput(int index1, bool on);
    bool robotOutput(int index1) const;
    void setDigitalOutput(int index1, bool on);
    bool digitalOutput(int index1) const;
    bool digitalInput(int index1) const;
    bool effectorOn() const { return m_robotOutputs[0]; }
    /// The effector sensor (RI[1]): a part is just below the effector or held by it (or a
    /// stuck fault).
    bool sensor() const { return m_sensor; }

    // ---- the work cell ----
    const Cell& cell() const { return m_cell; }
    /// Every part back where the scene puts it, the belt empty, the counters 0, no collision.
    void resetScene();
    /// The robot stopped at a collision and no target has been accepted since
    /// (cell().lastCollision() says what it hit).
    bool collided() const { return m_collided; }

    // ---- state ----
    JointState joint(int index0) const;
    std::array<double, 3> anglesDeg() const;     ///< measured [deg]
    std::array<double, 3> speedsDegPerS() const; ///< [deg/s]
    std::array<double, 3> targetDeg() const { return m_target; }
    /// Forward kinematics of the actual angles [mm]; the last valid pose if FK fails.
    const core::Position& position() const { return m_position; }
    bool reached() const { return m_reached; }
    bool moving() const;
    /// A joint lags its setpoint by more than the following-error limit.
    bool fault() const { return m_fault; }
    /// StatusBit flags of input register 18.
    std::uint16_t statusBits() const;
    std::uint16_t completedSequence() const { return m_completedSequence; }
    std::uint64_t stepCount() const { return m_steps; }
    double timeS() const { return static_cast<double>(m_steps) * kStepS; }

private:
    struct Joint {
        double motorAngle = 0;    ///< [rad] at the motor shaft
        double motorSpeed = 0;    ///< [rad/s]
        double current = 0;       ///< [A]
        double voltage = 0;       ///< [V]
        double setpoint = 0;      ///< [deg]
        double setpointSpeed = 0; ///< [deg/s]
        double setpointAccel = 0; ///< [deg/s²]
        double integral = 0;      ///< ∫e dt [deg·s]
        double lastError = 0;     ///< [deg]
        bool hasLastError = false;
        double measured = 0;     ///< [deg]
        double profileSpeed = 0; ///< this move's speed limit [deg/s]
        double profileAccel = 0; ///< this move's acceleration limit [deg/s²]
    };

    /// Joint `index` (0-based) from its motor's shaft, through its own gear [deg], [deg/s].
    double jointAngleDeg(int index) const;
    double jointSpeedDegPerS(int index) const;
    /// What the platform carries: itself, the wrist halves of the three forearms and
    /// `payloadKg` [kg].
    double platformLoadKg(double payloadKg) const;
    /// Gravity torque on each joint at these angles [N·m], positive pulling the arm down, with
    /// `payloadKg` [kg] on the platform.
    std::array<double, 3> gravityTorques(const std::array<double, 3>& anglesDeg,
                                         double payloadKg = 0) const;
    void planProfiles();
    void advanceSetpoint(Joint& j, double target) const;
    void control(int index);
    /// Rotor + load seen at joint `index`'s motor, with `payloadKg` [kg] on the platform
    /// [kg·m²].
    double totalInertia(int index, double payloadKg = 0) const;
    /// After a step from `before`: when it took the effector or the held part deeper into the
    /// cell, the step is undone and the robot stops there (a collision).
    void stopAtContact(const std::array<Joint, 3>& before, const core::Position& beforePosition);
    void updateSensor();
    int beltOutput() const;
    void integratePlant(const std::array<double, 3>& gravityNm);
    void measure();
    void updateOutputsAndReached();
    double nextNoise();
    void holdAtRest();

    RobotParameters m_p;
    core::DeltaKinematics m_kin;
    std::array<Joint, 3> m_joints{};
    std::array<double, 3> m_target{};
    std::array<double, 3> m_speedLimit{}; ///< 0 = default [deg/s]
    int m_override = 100;
    std::uint16_t m_moveSequence = 0;
    std::uint16_t m_completedSequence = 0;
    bool m_moveCompleted = true;
    bool m_held = false; ///< HOLD is on (see hold())
    bool m_reached = true;
    bool m_fault = false;
    bool m_sensor = false;
    bool m_collided = false; ///< stopped at a collision (see collided())
    Cell m_cell;
    std::uint64_t m_settledSteps = 0;
    std::uint64_t m_steps = 0;
    std::uint64_t m_rng = 0;
    core::Position m_position = core::Position::Zero();
    /// Last valid ∂z/∂θk of the Jacobian [mm/deg], for the platform's share of the gravity
    /// torque on a singular pose (a cache, hence mutable).
    mutable std::array<double, 3> m_platformDzDeg{};
    /// Motor torque the drive feeds forward against gravity this step [N·m].
    std::array<double, 3> m_gravityFeedForwardNm{};
    std::array<bool, core::regs::kRobotOutputCount> m_robotOutputs{};
    std::array<bool, core::regs::kDigitalOutputCount> m_digitalOutputs{};
};

} // namespace deltalab::sim
