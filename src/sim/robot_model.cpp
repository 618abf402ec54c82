#include <algorithm>
#include <cmath>

#include <deltalab/sim/robot_model.h>

namespace deltalab::sim {

using core::regs::RejectReason;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kRadToDeg = 180.0 / kPi;
constexpr double kGravity = 9.80665; ///< [m/s²]
constexpr int kSubsteps = 4;         ///< plant sub-steps per control step
/// Bm is given per krpm; the plant wants N·m per rad/s.
constexpr double kKrpmToRadPerS = 1000.0 * 2.0 * kPi / 60.0;

bool finite(double v) {
    return std::isfinite(v);
}

std::size_t idx(int i) {
    return static_cast<std::size_t>(i);
}

/// Signal `index1` (1-based) of a bank; false for an index the bank does not have.
template <std::size_t N>
bool signalAt(const std::array<bool, N>& bank, int index1) {
    return index1 >= 1 && idx(index1) <= N && bank[idx(index1 - 1)];
}

/// Sets signal `index1` (1-based) of a bank; an index the bank does not have is ignored.
template <std::size_t N>
void setSignal(std::array<bool, N>& bank, int index1, bool on) {
    if (index1 >= 1 && idx(index1) <= N) {
        bank[idx(index1 - 1)] = on;
    }
}

} // namespace

RobotModel::RobotModel(const RobotParameters& parameters)
    : m_p(parameters)
    , m_kin(parameters.geometry)
    , m_cell(parameters)
    , m_rng(parameters.faults.seed) {
    std::array<double, 3> home{};
    for (int k = 0; k < 3; ++k) {
        home[idx(k)] =
            std::clamp(0.0, m_p.geometry.limits[idx(k)].minDeg, m_p.geometry.limits[idx(k)].maxDeg);
    }
    resetAt(home);
}

ParameterCheck RobotModel::setParameters(const RobotParameters& parameters) {
    ParameterCheck check = validateParameters(parameters);
    if (!check.ok()) {
        return check;
    }
    const bool seedChanged = parameters.faults.seed != m_p.faults.seed;
    m_p = parameters;
    m_kin = core::DeltaKinematics(m_p.geometry);
    m_cell.setParameters(m_p);
    // New dimensions put the effector elsewhere at once, moving or not (an instant robot at
    // rest takes no further step that would recompute it).
    const core::FkResult fk =
        m_kin.forward(core::JointAngles(jointAngleDeg(0), jointAngleDeg(1), jointAngleDeg(2)));
    if (fk.ok()) {
        m_position = fk.position;
    }
    if (seedChanged) {
        m_rng = m_p.faults.seed;
    }
    if (!m_moveCompleted && !m_held) {
        planProfiles();
    }
    return {};
}

RejectReason RobotModel::checkTarget(const std::array<double, 3>& targetDeg) const {
    for (double t : targetDeg) {
        if (!finite(t)) {
            return RejectReason::NonFinite;
        }
    }
    for (int k = 0; k < 3; ++k) {
        if (!m_p.geometry.limits[idx(k)].contains(targetDeg[idx(k)])) {
            return RejectReason::OutsideLimits;
        }
    }
    const core::FkResult fk =
        m_kin.forward(core::JointAngles(targetDeg[0], targetDeg[1], targetDeg[2]));
    if (!fk.ok()) {
        return RejectReason::Unreachable;
    }
    return RejectReason::None;
}

RejectReason RobotModel::setTarget(const std::array<double, 3>& targetDeg, std::uint16_t sequence) {
    const RejectReason reason = checkTarget(targetDeg);
    if (reason != RejectReason::None) {
        return reason;
    }
    m_target = targetDeg;
    m_moveSequence = sequence;
    m_moveCompleted = false;
    m_held = false;
    m_collided = false;
    m_reached = false;
    m_settledSteps = 0;
    planProfiles();
    return RejectReason::None;
}

void RobotModel::setSpeedLimits(const std::array<double, 3>& degPerS) {
    for (int k = 0; k < 3; ++k) {
        const double v = degPerS[idx(k)];
        m_speedLimit[idx(k)] = finite(v) && v > 0 ? v : 0.0;
    }
    if (!m_moveCompleted && !m_held) {
        planProfiles();
    }
}

void RobotModel::setOverride(int percent) {
    m_override = std::clamp(percent, 1, 100);
    if (!m_moveCompleted && !m_held) {
        planProfiles();
    }
}

void RobotModel::hold() {
    // The braking time of the joint that needs longest at its own acceleration limit; every
    // joint brakes over that same time, so they stop together and the pose stays on the line
    // the move was following.
    double brakeS = 0;
    for (int k = 0; k < 3; ++k) {
        const double a = m_p.motion.accelerationDegPerS2[idx(k)];
        brakeS = std::max(brakeS, std::abs(m_joints[idx(k)].setpointSpeed) / a);
    }
    for (int k = 0; k < 3; ++k) {
        Joint& j = m_joints[idx(k)];
        const core::JointLimits& l = m_p.geometry.limits[idx(k)];
        const double v = j.setpointSpeed;
        // Braking uniformly from v to 0 over brakeS covers v·brakeS/2.
        const double stop = brakeS > 0 ? j.setpoint + 0.5 * v * brakeS : j.setpoint;
        m_target[idx(k)] = std::clamp(stop, l.minDeg, l.maxDeg);
        j.profileSpeed = std::max(1e-9, std::abs(v));
        j.profileAccel = brakeS > 0 ? std::max(1e-9, std::abs(v) / brakeS)
                                    : m_p.motion.accelerationDegPerS2[idx(k)];
    }
    m_held = true;
    m_moveCompleted = false; // the held move is never completed: no sequence number is reached
    m_reached = false;
    m_settledSteps = 0;
}

void RobotModel::resetAt(const std::array<double, 3>& anglesDeg) {
    for (int k = 0; k < 3; ++k) {
        const core::JointLimits& l = m_p.geometry.limits[idx(k)];
        const double a =
            std::clamp(finite(anglesDeg[idx(k)]) ? anglesDeg[idx(k)] : 0.0, l.minDeg, l.maxDeg);
        m_target[idx(k)] = a;
        Joint& j = m_joints[idx(k)];
        j = Joint{};
        j.motorAngle = a * kDegToRad * m_p.motors[idx(k)].gearRatio;
        j.setpoint = a;
        j.measured = a;
    }
    m_moveCompleted = true;
    m_held = false;
    holdAtRest();
    m_reached = true;
    m_settledSteps = 0;
    measure();
    updateOutputsAndReached();
    updateSensor();
    m_reached = true;
}

void RobotModel::holdAtRest() {
    // Preload each integrator with the voltage that holds the arm against gravity, so a robot
    // placed at rest stays there instead of sagging while the integrator winds up.
    const std::array<double, 3> angles = {jointAngleDeg(0), jointAngleDeg(1), jointAngleDeg(2)};
    const core::FkResult fk = m_kin.forward(core::JointAngles(angles[0], angles[1], angles[2]));
    if (fk.ok()) {
        m_position = fk.position;
    }
    const std::array<double, 3> gravity = gravityTorques(angles);
    for (int k = 0; k < 3; ++k) {
        Joint& j = m_joints[idx(k)];
        j.motorSpeed = 0;
        j.setpointSpeed = 0;
        j.setpointAccel = 0;
        j.setpoint = m_target[idx(k)];
        j.hasLastError = false;
        // The motor holds against gravity: its torque opposes the gravity torque. The drive's
        // gravity feed-forward supplies it, so the integrator starts empty.
        const MotorParameters& m = m_p.motors[idx(k)];
        m_gravityFeedForwardNm[idx(k)] = -gravity[idx(k)] / m.gearRatio;
        const double holdCurrent = m_gravityFeedForwardNm[idx(k)] / m.kt;
        const double holdVoltage = holdCurrent * m.resistance;
        j.integral = 0;
        j.current = holdCurrent;
        j.voltage = holdVoltage;
    }
}

double RobotModel::jointAngleDeg(int index) const {
    return m_joints[idx(index)].motorAngle / m_p.motors[idx(index)].gearRatio * kRadToDeg;
}

double RobotModel::jointSpeedDegPerS(int index) const {
    return m_joints[idx(index)].motorSpeed / m_p.motors[idx(index)].gearRatio * kRadToDeg;
}

double RobotModel::platformLoadKg(double payloadKg) const {
    const LinkMasses& m = m_p.masses;
    return m.platform + 0.5 * (m.forearm[0] + m.forearm[1] + m.forearm[2]) + payloadKg;
}

std::array<double, 3> RobotModel::gravityTorques(const std::array<double, 3>& anglesDeg,
                                                 double payloadKg) const {
    std::array<double, 3> torque{};
    if (!m_p.gravity) {
        return torque;
    }
    const double rfM = m_p.geometry.rf * 1e-3;
    // Platform (with what it carries) plus the wrist halves of the forearms, through the
    // Jacobian (virtual work): τ = Jᵀ F with ẋ [mm/s] = J θ̇ [deg/s].
    const double weightN = platformLoadKg(payloadKg) * kGravity;
    const core::JacobianResult jac =
        m_kin.jacobian(core::JointAngles(anglesDeg[0], anglesDeg[1], anglesDeg[2]));
    for (int k = 0; k < 3; ++k) {
        // Upper arm k: a rod about its shoulder; half of forearm k sits at its knee.
        const double arm =
            (m_p.masses.upperArm[idx(k)] * 0.5 + m_p.masses.forearm[idx(k)] * 0.5) * kGravity * rfM;
        torque[idx(k)] = arm * std::cos(anglesDeg[idx(k)] * kDegToRad);
        if (jac.ok()) {
            m_platformDzDeg[idx(k)] = jac.jacobian(2, k);
        }
        // On a singular pose the last valid Jacobian is kept.
        torque[idx(k)] += -weightN * m_platformDzDeg[idx(k)] * 1e-3 * kRadToDeg;
    }
    return torque;
}

void RobotModel::planProfiles() {
    // Joint-interpolated move: every joint's profile is the slowest joint's profile scaled to
    // its own distance, so all three arrive together.
    std::array<double, 3> dist{};
    std::array<double, 3> vmax{};
    std::array<double, 3> amax{};
    double slowestTime = -1;
    int slowest = 0;
    for (int k = 0; k < 3; ++k) {
        const Joint& j = m_joints[idx(k)];
        dist[idx(k)] = std::abs(m_target[idx(k)] - j.setpoint);
        const double limit = m_speedLimit[idx(k)] > 0 ? m_speedLimit[idx(k)]
                                                      : m_p.motion.defaultSpeedDegPerS[idx(k)];
        vmax[idx(k)] = limit * m_override / 100.0;
        amax[idx(k)] = m_p.motion.accelerationDegPerS2[idx(k)];
        const double d = dist[idx(k)];
        const double v = vmax[idx(k)];
        const double a = amax[idx(k)];
        const double t = d * a > v * v ? d / v + v / a : 2.0 * std::sqrt(d / a);
        if (t > slowestTime) {
            slowestTime = t;
            slowest = k;
        }
    }
    const double dSlow = dist[idx(slowest)];
    for (int k = 0; k < 3; ++k) {
        Joint& j = m_joints[idx(k)];
        if (dSlow <= 0) {
            j.profileSpeed = vmax[idx(k)];
            j.profileAccel = amax[idx(k)];
            continue;
        }
        const double r = dist[idx(k)] / dSlow;
        j.profileSpeed = std::min(vmax[idx(k)], std::max(1e-9, vmax[idx(slowest)] * r));
        j.profileAccel = std::min(amax[idx(k)], std::max(1e-9, amax[idx(slowest)] * r));
    }
}

void RobotModel::advanceSetpoint(Joint& j, double target) const {
    const double remaining = target - j.setpoint;
    const double v = j.setpointSpeed;
    if (std::abs(remaining) <= std::abs(v) * kStepS * 0.5 + 1e-9 &&
        std::abs(v) <= j.profileAccel * kStepS + 1e-9) {
        j.setpoint = target;
        j.setpointAccel = -j.setpointSpeed / kStepS;
        j.setpointSpeed = 0;
        return;
    }
    const double dir = remaining > 0 ? 1.0 : -1.0;
    // Fastest speed from which the profile can still stop at the target.
    const double brake = std::sqrt(2.0 * j.profileAccel * std::abs(remaining));
    const double wanted = dir * std::min(j.profileSpeed, brake);
    const double dv = j.profileAccel * kStepS;
    const double next = std::clamp(wanted, v - dv, v + dv);
    double step = next * kStepS;
    if (std::abs(step) > std::abs(remaining)) {
        step = remaining;
    }
    j.setpoint += step;
    j.setpointAccel = (next - v) / kStepS;
    j.setpointSpeed = next;
}

void RobotModel::control(int index) {
    Joint& j = m_joints[idx(index)];
    const MotorParameters& m = m_p.motors[idx(index)];
    const bool powered = (m_p.driveEnableMask & (1u << static_cast<unsigned>(index))) != 0;
    if (!powered) {
        j.voltage = 0;
        j.integral = 0;
        j.hasLastError = false;
        return;
    }
    const PidGains& g = m_p.pid[idx(index)];
    const double error = j.setpoint - j.measured;
    const double derivative = j.hasLastError ? (error - j.lastError) / kStepS : 0.0;
    j.lastError = error;
    j.hasLastError = true;
    // Feed-forward of the drive: the back-EMF the setpoint speed will need, the voltage whose
    // current accelerates the rotor and load as the setpoint does, and the current that holds
    // the arm against gravity at its present angle (as industrial drives compensate gravity).
    // What is left — friction, model error, disturbances — is the trainee's PID to handle.
    // (The back-EMF term uses the setpoint's mean speed over the coming step.)
    const double meanSpeed = j.setpointSpeed - 0.5 * j.setpointAccel * kStepS;
    const double motorSpeed = meanSpeed * kDegToRad * m.gearRatio;
    const double motorAccel = j.setpointAccel * kDegToRad * m.gearRatio;
    const double feedForward = m.km * motorSpeed +
                               m.resistance * totalInertia(index) * motorAccel / m.kt +
                               m.resistance * m_gravityFeedForwardNm[idx(index)] / m.kt;
    const double newIntegral = j.integral + error * kStepS;
    const double unclamped = g.kp * error + g.ki * newIntegral + g.kd * derivative + feedForward;
    const double v = std::clamp(unclamped, -m.voltage, m.voltage);
    // Anti-windup: integrate only while the drive is not saturated in the error's direction.
    if (v == unclamped || (unclamped > m.voltage) != (error > 0)) {
        j.integral = newIntegral;
    }
    j.voltage = v;
}

double RobotModel::totalInertia(int index, double payloadKg) const {
    const MotorParameters& m = m_p.motors[idx(index)];
    const double rfM = m_p.geometry.rf * 1e-3;
    // Load inertia about the shoulder: rod upper arm, forearm half at the knee, a third of the
    // platform and the wrist halves at the knee radius (the platform moves about as fast).
    const double load = (m_p.masses.upperArm[idx(index)] / 3.0 +
                         m_p.masses.forearm[idx(index)] * 0.5 + platformLoadKg(payloadKg) / 3.0) *
                        rfM * rfM;
    return m.inertia + load / (m.gearRatio * m.gearRatio);
}

void RobotModel::integratePlant(const std::array<double, 3>& gravityNm) {
    const double h = kStepS / kSubsteps;
    for (int k = 0; k < 3; ++k) {
        const MotorParameters& m = m_p.motors[idx(k)];
        const double decay = std::exp(-m.resistance * h / m.inductance);
        const double friction = m.friction / kKrpmToRadPerS;
        // The plant carries the held part; the drive's feed-forward (control()) does not know it.
        const double inertia = totalInertia(k, m_cell.payloadKg());
        Joint& j = m_joints[idx(k)];
        const bool powered = (m_p.driveEnableMask & (1u << static_cast<unsigned>(k))) != 0;
        const bool stalled = m_p.faults.stalledJoint == k + 1;
        const core::JointLimits& lim = m_p.geometry.limits[idx(k)];
        const double minMotor = lim.minDeg * kDegToRad * m.gearRatio;
        const double maxMotor = lim.maxDeg * kDegToRad * m.gearRatio;
        for (int s = 0; s < kSubsteps; ++s) {
            if (powered) {
                // Exact solution of L di/dt = V − Km ω − R i over the sub-step (ω held).
                const double steady = (j.voltage - m.km * j.motorSpeed) / m.resistance;
                j.current = steady + (j.current - steady) * decay;
            } else {
                j.current = 0; // drive off: open armature circuit
            }
            if (stalled) {
                j.motorSpeed = 0;
                continue;
            }
            const double torque = std::clamp(m.kt * j.current, -m.maxTorque, m.maxTorque);
            const double accel =
                (torque + gravityNm[idx(k)] / m.gearRatio - friction * j.motorSpeed) / inertia;
            j.motorSpeed += accel * h;
            j.motorAngle += j.motorSpeed * h;
            // Mechanical end stops at the joint limits.
            if (j.motorAngle > maxMotor) {
                j.motorAngle = maxMotor;
                j.motorSpeed = std::min(0.0, j.motorSpeed);
            } else if (j.motorAngle < minMotor) {
                j.motorAngle = minMotor;
                j.motorSpeed = std::max(0.0, j.motorSpeed);
            }
        }
    }
}

double RobotModel::nextNoise() {
    // splitmix64: portable and deterministic, unlike the standard distributions.
    m_rng += 0x9e3779b97f4a7c15ull;
    std::uint64_t z = m_rng;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    const double unit = static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0); // [0, 1)
    return (2.0 * unit - 1.0) * m_p.faults.encoderNoiseDeg;
}

void RobotModel::measure() {
    for (int k = 0; k < 3; ++k) {
        Joint& j = m_joints[idx(k)];
        j.measured = jointAngleDeg(k);
        if (m_p.faults.encoderNoiseDeg > 0) {
            j.measured += nextNoise();
        }
    }
}

void RobotModel::step() {
    const std::array<Joint, 3> before = m_joints;
    const core::Position beforePosition = m_position;
    const std::array<double, 3> angles = {jointAngleDeg(0), jointAngleDeg(1), jointAngleDeg(2)};
    const std::array<double, 3> gravity = gravityTorques(angles, m_cell.payloadKg());
    // The drive's gravity model works from what the encoders say, and knows no payload.
    const std::array<double, 3> sensed = m_p.faults.encoderNoiseDeg > 0 || m_cell.payloadKg() > 0
                                             ? gravityTorques(anglesDeg())
                                             : gravity;
    for (int k = 0; k < 3; ++k) {
        m_gravityFeedForwardNm[idx(k)] = -sensed[idx(k)] / m_p.motors[idx(k)].gearRatio;
        advanceSetpoint(m_joints[idx(k)], m_target[idx(k)]);
        control(k);
    }
    integratePlant(gravity);
    ++m_steps;
    measure();
    stopAtContact(before, beforePosition);
    updateOutputsAndReached();
    m_cell.step(kStepS, m_position, effectorOn(), digitalOutput(beltOutput()));
    updateSensor();
}

void RobotModel::stopAtContact(const std::array<Joint, 3>& before,
                               const core::Position& beforePosition) {
    const core::FkResult fk =
        m_kin.forward(core::JointAngles(jointAngleDeg(0), jointAngleDeg(1), jointAngleDeg(2)));
    if (!fk.ok()) {
        return;
    }
    const Contact contact = m_cell.penetration(fk.position);
    if (!contact.hit()) {
        return;
    }
    const double depthBefore = m_cell.penetration(beforePosition).depthMm;
    if (contact.depthMm <= depthBefore) {
        return; // already touching and not going deeper: backing out is allowed
    }
    // Nothing passes through: the step is undone and the robot stops where it touched. The
    // move is never completed; the next accepted target ends the stop.
    m_joints = before;
    for (int k = 0; k < 3; ++k) {
        m_target[idx(k)] = jointAngleDeg(k);
    }
    if (depthBefore <= 0) {
        m_cell.noteCollision(contact);
    }
    m_collided = true;
    m_moveCompleted = false;
    m_held = false;
    holdAtRest();
    measure();
}

int RobotModel::beltOutput() const {
    return m_p.scene.belt.present ? m_p.scene.belt.runOutput : 0;
}

void RobotModel::run(std::uint64_t count) {
    for (std::uint64_t i = 0; i < count; ++i) {
        step();
    }
}

void RobotModel::jumpToTarget() {
    const std::array<Joint, 3> before = m_joints;
    const core::Position beforePosition = m_position;
    for (int k = 0; k < 3; ++k) {
        if (m_p.faults.stalledJoint != k + 1) { // a jammed joint stays where it is
            m_joints[idx(k)].motorAngle =
                m_target[idx(k)] * kDegToRad * m_p.motors[idx(k)].gearRatio;
        }
    }
    holdAtRest();
    measure();
    // Without dynamics only the end of the move is judged: a target inside something is not
    // reached, the robot stays where it was.
    stopAtContact(before, beforePosition);
    const std::uint64_t settle =
        static_cast<std::uint64_t>(std::ceil(m_p.motion.settleTimeS / kStepS));
    m_settledSteps = settle;
    updateOutputsAndReached();
    m_cell.grip(m_position, effectorOn());
    updateSensor();
}

void RobotModel::updateOutputsAndReached() {
    const std::array<double, 3> angles = {jointAngleDeg(0), jointAngleDeg(1), jointAngleDeg(2)};
    const core::JointAngles a(angles[0], angles[1], angles[2]);
    const core::FkResult fk = m_kin.forward(a);
    if (fk.ok()) {
        m_position = fk.position;
    }

    bool settled = true;
    bool lagging = false;
    for (int k = 0; k < 3; ++k) {
        const Joint& j = m_joints[idx(k)];
        const double speed = jointSpeedDegPerS(k);
        settled = settled && j.setpoint == m_target[idx(k)] &&
                  std::abs(j.measured - m_target[idx(k)]) <= m_p.motion.toleranceDeg &&
                  std::abs(speed) < m_p.motion.settleSpeedDegPerS;
        lagging = lagging || std::abs(j.setpoint - j.measured) > m_p.motion.followingErrorDeg;
    }
    m_fault = lagging;
    const auto settleSteps = static_cast<std::uint64_t>(std::ceil(m_p.motion.settleTimeS / kStepS));
    m_settledSteps = settled ? m_settledSteps + 1 : 0;
    // "In position": within tolerance and slow for the whole settle time. A held robot is
    // never "reached": it stands where HOLD stopped it, not where a move was sent.
    m_reached = !m_held && !m_collided && settled && m_settledSteps >= settleSteps;
    if (m_reached && !m_moveCompleted) {
        m_moveCompleted = true;
        m_completedSequence = m_moveSequence;
    }
}

void RobotModel::updateSensor() {
    switch (m_p.faults.stuckSensor) {
    case ModelFaults::StuckSensor::None: m_sensor = m_cell.sensorSees(m_position); break;
    case ModelFaults::StuckSensor::StuckOff: m_sensor = false; break;
    case ModelFaults::StuckSensor::StuckOn: m_sensor = true; break;
    }
}

void RobotModel::resetScene() {
    m_cell.reset();
    m_collided = false;
    updateSensor();
}

bool RobotModel::moving() const {
    for (int k = 0; k < 3; ++k) {
        const Joint& j = m_joints[idx(k)];
        const double speed = jointSpeedDegPerS(k);
        if (j.setpoint != m_target[idx(k)] || std::abs(speed) >= m_p.motion.settleSpeedDegPerS) {
            return true;
        }
    }
    return false;
}

std::uint16_t RobotModel::statusBits() const {
    unsigned bits = 0;
    if (moving()) {
        bits |= core::regs::kStatusMoving;
    }
    if (m_reached) {
        bits |= core::regs::kStatusReached;
    }
    if (m_fault || m_collided) {
        bits |= core::regs::kStatusFault;
    }
    if (m_collided) {
        bits |= core::regs::kStatusCollision;
    }
    if (effectorOn()) {
        bits |= core::regs::kStatusEffectorOn;
    }
    if (m_sensor) {
        bits |= core::regs::kStatusSensor;
    }
    if (m_held) {
        bits |= core::regs::kStatusHeld;
    }
    return static_cast<std::uint16_t>(bits);
}

void RobotModel::setRobotOutput(int index1, bool on) {
    setSignal(m_robotOutputs, index1, on);
    if (index1 == 1) { // the gripper acts at once, also on a robot without dynamics
        m_cell.grip(m_position, on);
        updateSensor();
    }
}

bool RobotModel::robotOutput(int index1) const {
    return signalAt(m_robotOutputs, index1);
}

void RobotModel::setDigitalOutput(int index1, bool on) {
    setSignal(m_digitalOutputs, index1, on);
}

bool RobotModel::digitalOutput(int index1) const {
    return signalAt(m_digitalOutputs, index1);
}

bool RobotModel::digitalInput(int index1) const {
    if (index1 < 1 || index1 > core::regs::kDigitalInputCount) {
        return false;
    }
    if (m_p.scene.belt.present && index1 == m_p.scene.belt.eyeInput) {
        return m_cell.photoEye();
    }
    return m_p.inputLoopback ? digitalOutput(index1) : m_p.digitalInputs[idx(index1 - 1)];
}

JointState RobotModel::joint(int index0) const {
    const int k = std::clamp(index0, 0, 2);
    const Joint& j = m_joints[idx(k)];
    JointState s;
    s.angleDeg = j.measured;
    s.trueAngleDeg = jointAngleDeg(k);
    s.speedDegPerS = jointSpeedDegPerS(k);
    s.setpointDeg = j.setpoint;
    s.targetDeg = m_target[idx(k)];
    s.voltage = j.voltage;
    s.current = j.current;
    return s;
}

std::array<double, 3> RobotModel::anglesDeg() const {
    return {m_joints[0].measured, m_joints[1].measured, m_joints[2].measured};
}

std::array<double, 3> RobotModel::speedsDegPerS() const {
    return {joint(0).speedDegPerS, joint(1).speedDegPerS, joint(2).speedDegPerS};
}

} // namespace deltalab::sim
