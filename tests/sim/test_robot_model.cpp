// The virtual robot's physics (docs/design.md §5): step response, limits, gravity, determinism,
// and when "reached" may rise.

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <deltalab/core/delta_kinematics.h>
#include <deltalab/sim/robot_model.h>

namespace {

using deltalab::core::regs::RejectReason;
using deltalab::sim::RobotModel;
using deltalab::sim::RobotParameters;

constexpr double kStepsPerSecond = 1000.0;

std::uint64_t steps(double seconds) {
    return static_cast<std::uint64_t>(seconds * kStepsPerSecond);
}

// ---- step response of one joint with the default PID ----

struct StepCase {
    int joint; ///< 0-based
    double targetDeg;
};

class RobotModelStep : public ::testing::TestWithParam<StepCase> {};

TEST_P(RobotModelStep, SettlesAtTargetWithDefaultPid) {
    const StepCase c = GetParam();
    RobotModel model;
    std::array<double, 3> target{0, 0, 0};
    target[static_cast<std::size_t>(c.joint)] = c.targetDeg;
    ASSERT_EQ(model.setTarget(target), RejectReason::None);
    double overshoot = 0;
    for (std::uint64_t i = 0; i < steps(4.0); ++i) {
        model.step();
        const double a = model.joint(c.joint).trueAngleDeg;
        overshoot = std::max(overshoot, c.targetDeg > 0 ? a - c.targetDeg : c.targetDeg - a);
    }
    EXPECT_NEAR(model.joint(c.joint).angleDeg, c.targetDeg, model.parameters().motion.toleranceDeg);
    EXPECT_LT(std::abs(model.joint(c.joint).speedDegPerS), 0.01);
    EXPECT_LT(overshoot, 0.5) << "the default loop is well damped";
    EXPECT_TRUE(model.reached());
    // The joints that were not commanded held their place against gravity.
    for (int k = 0; k < 3; ++k) {
        if (k != c.joint) {
            EXPECT_NEAR(model.joint(k).angleDeg, 0.0, 0.05) << "joint " << k + 1;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Joints, RobotModelStep,
                         ::testing::Values(StepCase{0, 30.0}, StepCase{1, -15.0}, StepCase{2, 60.0},
                                           StepCase{0, 5.0}));

// ---- speed limits and override ----

struct SpeedCase {
    double limitDegPerS;
    int overridePercent;
};

class RobotModelSpeed : public ::testing::TestWithParam<SpeedCase> {};

TEST_P(RobotModelSpeed, JointSpeedStaysWithinLimitTimesOverride) {
    const SpeedCase c = GetParam();
    RobotModel model;
    model.setSpeedLimits({c.limitDegPerS, c.limitDegPerS, c.limitDegPerS});
    model.setOverride(c.overridePercent);
    ASSERT_EQ(model.setTarget({60, 20, 40}), RejectReason::None);
    const double allowed = c.limitDegPerS * c.overridePercent / 100.0;
    double peak = 0;
    for (std::uint64_t i = 0; i < steps(12.0) && !model.reached(); ++i) {
        model.step();
        peak = std::max(peak, std::abs(model.joint(0).speedDegPerS));
    }
    EXPECT_TRUE(model.reached());
    // Joint 1 travels farthest, so it runs at the limit. The loop may lag the profile by about
    // one control step of acceleration (a·dt = 400 °/s² · 1 ms = 0.4 °/s) plus 2 %.
    const double accelStep = model.parameters().motion.accelerationDegPerS2[0] * 0.001;
    EXPECT_LE(peak, allowed * 1.02 + accelStep);
    EXPECT_GE(peak, allowed * 0.97) << "the move should actually use the speed it is allowed";
}

INSTANTIATE_TEST_SUITE_P(Limits, RobotModelSpeed,
                         ::testing::Values(SpeedCase{10, 100}, SpeedCase{25, 100},
                                           SpeedCase{40, 100}, SpeedCase{40, 50}));

TEST(RobotModel, JointsOfOneMoveArriveTogether) {
    RobotModel model;
    ASSERT_EQ(model.setTarget({40, 10, -10}), RejectReason::None);
    // Halfway through the slowest joint's travel, every joint is halfway through its own.
    std::uint64_t n = 0;
    while (model.joint(0).setpointDeg < 20.0 && n++ < steps(5)) {
        model.step();
    }
    EXPECT_NEAR(model.joint(1).setpointDeg, 5.0, 0.1);
    EXPECT_NEAR(model.joint(2).setpointDeg, -5.0, 0.1);
}

// ---- gravity ----

/// Gravity torque on joint k [N·m] by differentiating the potential energy of the links
/// computed from forward kinematics, independently of the model's Jacobian.
double gravityTorqueFromEnergy(const RobotParameters& p, const std::array<double, 3>& deg, int k) {
    const deltalab::core::DeltaKinematics kin(p.geometry);
    const double g = 9.80665;
    auto energy = [&](std::array<double, 3> a) {
        const auto fk = kin.forward({a[0], a[1], a[2]});
        EXPECT_TRUE(fk.ok());
        const auto& la = p.masses.upperArm;
        const auto& lb = p.masses.forearm;
        double u = (p.masses.platform + (lb[0] + lb[1] + lb[2]) / 2) * g * fk.position.z() * 1e-3;
        for (std::size_t j = 0; j < 3; ++j) {
            const double drop = std::sin(a[j] * M_PI / 180.0) * p.geometry.rf * 1e-3; // knee
            u -= la[j] * g * drop / 2 + lb[j] / 2 * g * drop;
        }
        return u;
    };
    const double h = 1e-4; // [deg]
    auto plus = deg;
    auto minus = deg;
    plus[static_cast<std::size_t>(k)] += h;
    minus[static_cast<std::size_t>(k)] -= h;
    return -(energy(plus) - energy(minus)) / (2 * h * M_PI / 180.0);
}

TEST(RobotModel, GravityPullsAnUnpoweredArmDown) {
    RobotParameters p;
    p.driveEnableMask = 0; // every drive off
    RobotModel model(p);
    model.run(steps(0.2));
    for (int k = 0; k < 3; ++k) {
        EXPECT_GT(model.joint(k).trueAngleDeg, 1.0) << "joint " << k + 1 << " fell (θ > 0 is down)";
        EXPECT_GT(model.joint(k).speedDegPerS, 5.0);
    }
    EXPECT_LT(model.position().z(), -97.5) << "the platform went down from its start at z≈−97";

    p.gravity = false; // same robot without gravity: nothing moves it
    RobotModel weightless(p);
    weightless.run(steps(0.2));
    EXPECT_NEAR(weightless.joint(0).trueAngleDeg, 0.0, 1e-9);
}

TEST(RobotModel, HoldingCurrentBalancesGravityFromEnergy) {
    RobotModel model;
    ASSERT_EQ(model.setTarget({20, 35, 50}), RejectReason::None);
    model.run(steps(4.0));
    ASSERT_TRUE(model.reached());
    const RobotParameters& p = model.parameters();
    for (int k = 0; k < 3; ++k) {
        const double tau = gravityTorqueFromEnergy(p, {20, 35, 50}, k);
        const auto& m = p.motors[static_cast<std::size_t>(k)];
        const double expectedCurrent = -tau / m.gearRatio / m.kt;
        EXPECT_NEAR(model.joint(k).current, expectedCurrent, std::abs(expectedCurrent) * 0.01)
            << "joint " << k + 1;
    }
}

// ---- determinism ----

std::vector<std::array<double, 3>> trajectory(std::uint64_t seed) {
    RobotParameters p;
    p.faults.encoderNoiseDeg = 0.02;
    p.faults.seed = seed;
    RobotModel model(p);
    std::vector<std::array<double, 3>> out;
    for (int i = 0; i < 2500; ++i) {
        if (i == 0) {
            model.setTarget({30, -10, 45}, 1);
        } else if (i == 700) {
            model.setTarget({-5, 60, 10}, 2); // a new target in mid-move
        } else if (i == 900) {
            model.setOverride(40);
        }
        model.step();
        out.push_back(model.anglesDeg());
    }
    return out;
}

TEST(RobotModel, SameInputsGiveTheSameTrajectoryBitForBit) {
    const auto first = trajectory(42);
    const auto second = trajectory(42);
    ASSERT_EQ(first.size(), second.size());
    for (std::size_t i = 0; i < first.size(); ++i) {
        ASSERT_EQ(first[i], second[i]) << "step " << i;
    }
    EXPECT_NE(trajectory(43)[100], first[100]) << "the seed drives the encoder noise";
}

// ---- reached ----

TEST(RobotModel, ReachedRisesOnlyAfterSettling) {
    RobotModel model;
    ASSERT_TRUE(model.reached());
    ASSERT_EQ(model.setTarget({25, 25, 25}, 9), RejectReason::None);
    EXPECT_FALSE(model.reached()) << "cleared by the very call that accepts the target";
    const auto& motion = model.parameters().motion;
    const auto settleSteps = static_cast<std::size_t>(std::ceil(motion.settleTimeS * 1000.0));
    std::vector<bool> calm; // within tolerance and slow, per step
    std::size_t risenAt = 0;
    for (std::size_t i = 0; i < steps(5) && risenAt == 0; ++i) {
        model.step();
        bool ok = true;
        for (int k = 0; k < 3; ++k) {
            ok = ok && std::abs(model.joint(k).angleDeg - 25.0) <= motion.toleranceDeg &&
                 std::abs(model.joint(k).speedDegPerS) < motion.settleSpeedDegPerS;
        }
        calm.push_back(ok);
        if (model.reached()) {
            risenAt = i;
        }
    }
    ASSERT_GT(risenAt, settleSteps);
    for (std::size_t i = risenAt + 1 - settleSteps; i <= risenAt; ++i) {
        EXPECT_TRUE(calm[i]) << "step " << i << " was not settled yet reached rose at " << risenAt;
    }
    EXPECT_FALSE(calm[risenAt - settleSteps]) << "reached rose as soon as it could, not later";
    EXPECT_EQ(model.completedSequence(), 9);
}

// ---- HOLD ----

struct HoldCase {
    const char* name;
    std::array<double, 3> targetDeg;
    double holdAfterS; ///< simulated time into the move when HOLD comes [s]
};

class RobotModelHold : public ::testing::TestWithParam<HoldCase> {};

TEST_P(RobotModelHold, StopsWithinTheBrakingDistanceOnThePathAndNeverReportsReached) {
    const HoldCase c = GetParam();
    RobotModel model;
    ASSERT_EQ(model.setTarget(c.targetDeg, 7), RejectReason::None);
    model.run(steps(c.holdAfterS) - 1);
    std::array<double, 3> before{};
    for (int k = 0; k < 3; ++k) {
        before[static_cast<std::size_t>(k)] = model.joint(k).setpointDeg;
    }
    model.step();
    ASSERT_FALSE(model.reached()) << "HOLD must come mid-move";
    // The setpoints' speeds at HOLD [deg/s], from their last step, and the longest braking
    // distance among the joints at their acceleration limits: v²/(2a) [deg].
    const auto& motion = model.parameters().motion;
    std::array<double, 3> atHold{};
    double brakingDeg = 0;
    for (int k = 0; k < 3; ++k) {
        const auto i = static_cast<std::size_t>(k);
        atHold[i] = model.joint(k).setpointDeg;
        const double v = (atHold[i] - before[i]) * kStepsPerSecond;
        brakingDeg = std::max(brakingDeg, v * v / (2 * motion.accelerationDegPerS2[i]));
    }
    ASSERT_GT(brakingDeg, 0.0);

    model.hold();
    EXPECT_TRUE(model.held());
    EXPECT_FALSE(model.reached());
    bool everReached = false;
    bool heldBitAlways = true;
    for (std::uint64_t n = 0; n < steps(3.0); ++n) {
        model.step();
        everReached = everReached || model.reached();
        heldBitAlways = heldBitAlways && (model.statusBits() & deltalab::core::regs::kStatusHeld);
    }
    EXPECT_FALSE(everReached) << "a held robot is not where its move was sent";
    EXPECT_TRUE(heldBitAlways);
    EXPECT_NE(model.completedSequence(), 7) << "the held move never completes";
    EXPECT_FALSE(model.moving()) << "it stands still";
    std::array<double, 3> fraction{};
    for (int k = 0; k < 3; ++k) {
        const auto i = static_cast<std::size_t>(k);
        const double travelled = model.joint(k).angleDeg - atHold[i];
        const double direction = c.targetDeg[i] >= 0 ? 1.0 : -1.0;
        // Onward from where the setpoint was, never back, and no further than braking allows
        // (plus the tolerance of the position loop and one step at the joint's speed).
        EXPECT_GE(travelled * direction, -motion.toleranceDeg) << "joint " << k + 1;
        EXPECT_LE(std::abs(travelled), brakingDeg + motion.toleranceDeg + 0.05)
            << "joint " << k + 1;
        EXPECT_NEAR(model.joint(k).angleDeg, model.targetDeg()[i], motion.toleranceDeg)
            << "it holds the pose it stopped at";
        fraction[i] = model.targetDeg()[i] / c.targetDeg[i];
    }
    // Braking together keeps the joint-interpolated line: every joint stopped at the same
    // fraction of its move.
    EXPECT_NEAR(fraction[1], fraction[0], 1e-3);
    EXPECT_NEAR(fraction[2], fraction[0], 1e-3);

    // A new target ends the hold and is reached as usual.
    ASSERT_EQ(model.setTarget({10, 10, 10}, 8), RejectReason::None);
    EXPECT_FALSE(model.held());
    model.run(steps(5.0));
    EXPECT_TRUE(model.reached());
    EXPECT_EQ(model.completedSequence(), 8);
}

INSTANTIATE_TEST_SUITE_P(Moments, RobotModelHold,
                         ::testing::Values(HoldCase{"accelerating", {60, 60, 60}, 0.06},
                                           HoldCase{"cruising", {60, 60, 60}, 0.8},
                                           HoldCase{"braking", {60, 60, 60}, 1.56},
                                           HoldCase{"unequal joints", {60, 20, -15}, 0.7}),
                         [](const ::testing::TestParamInfo<HoldCase>& p) {
                             std::string name = p.param.name;
                             std::replace(name.begin(), name.end(), ' ', '_');
                             return name;
                         });

TEST(RobotModel, HoldAtRestStaysWhereItStandsAndIsNotReached) {
    RobotModel model;
    ASSERT_EQ(model.setTarget({20, 30, 40}, 3), RejectReason::None);
    model.run(steps(4.0));
    ASSERT_TRUE(model.reached());
    model.hold();
    EXPECT_FALSE(model.reached());
    model.run(steps(1.0));
    EXPECT_FALSE(model.reached());
    EXPECT_TRUE(model.held());
    EXPECT_NEAR(model.joint(0).angleDeg, 20.0, 0.05);
    EXPECT_NEAR(model.joint(2).angleDeg, 40.0, 0.05);
    EXPECT_EQ(model.completedSequence(), 3) << "the completed move stays completed";
}

TEST(RobotModel, NewDimensionsMoveTheReportedPositionAtOnce) {
    // An instant robot at rest takes no step that would recompute its x, y, z.
    RobotModel model;
    model.resetAt({20, 30, 40});
    RobotParameters longer = model.parameters();
    longer.geometry.re += 40.0;
    const deltalab::sim::ParameterCheck set = model.setParameters(longer);
    ASSERT_TRUE(set.ok()) << set.describe();
    const deltalab::core::FkResult fk =
        deltalab::core::DeltaKinematics(longer.geometry).forward({20, 30, 40});
    ASSERT_TRUE(fk.ok());
    EXPECT_LT((model.position() - fk.position).norm(), 1e-9);
}

// ---- targets refused whole ----

struct BadTarget {
    const char* name;
    std::array<double, 3> deg;
    RejectReason reason;
};

class RobotModelTarget : public ::testing::TestWithParam<BadTarget> {};

TEST_P(RobotModelTarget, IsRefusedAndThePreviousTargetKept) {
    RobotModel model;
    ASSERT_EQ(model.setTarget({10, 10, 10}), RejectReason::None);
    EXPECT_EQ(model.setTarget(GetParam().deg), GetParam().reason);
    EXPECT_EQ(model.targetDeg(), (std::array<double, 3>{10, 10, 10}));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, RobotModelTarget,
    ::testing::Values(BadTarget{"NaN", {std::nan(""), 0, 0}, RejectReason::NonFinite},
                      BadTarget{"Inf", {0, 0, HUGE_VAL}, RejectReason::NonFinite},
                      BadTarget{"AboveMax", {0, 89.5, 0}, RejectReason::OutsideLimits},
                      BadTarget{"BelowMin", {-20.01, 0, 0}, RejectReason::OutsideLimits}),
    [](const ::testing::TestParamInfo<BadTarget>& p) { return p.param.name; });

// ---- faults and the sensor ----

TEST(RobotModel, StalledMotorNeverReachesAndRaisesAFollowingErrorFault) {
    RobotParameters p;
    p.faults.stalledJoint = 2;
    RobotModel model(p);
    ASSERT_EQ(model.setTarget({30, 30, 30}), RejectReason::None);
    model.run(steps(3));
    EXPECT_NEAR(model.joint(1).trueAngleDeg, 0.0, 1e-9);
    EXPECT_NEAR(model.joint(0).angleDeg, 30.0, 0.05);
    EXPECT_FALSE(model.reached());
    EXPECT_TRUE(model.fault());
}

TEST(RobotModel, SensorSeesAnObjectJustBelowTheEffector) {
    RobotParameters p;
    const deltalab::core::DeltaKinematics kin(p.geometry);
    const auto above = kin.forward({40, 40, 40}).position;
    deltalab::sim::TableObject part;
    part.x = above.x() + 5;
    part.y = above.y();
    part.z = above.z() - 10; // its top 10 mm under the effector (range 15)
    part.radius = 20;
    p.objects = {part};
    RobotModel model(p);
    EXPECT_FALSE(model.sensor());
    model.setTarget({40, 40, 40});
    model.jumpToTarget();
    EXPECT_TRUE(model.sensor());
    EXPECT_TRUE(model.reached());

    p.faults.stuckSensor = deltalab::sim::ModelFaults::StuckSensor::StuckOff;
    RobotModel stuck(p);
    stuck.setTarget({40, 40, 40});
    stuck.jumpToTarget();
    EXPECT_FALSE(stuck.sensor());
}

TEST(RobotModel, DigitalInputsLoopBackFromOutputs) {
    RobotModel model;
    model.setDigitalOutput(5, true);
    EXPECT_TRUE(model.digitalInput(5));
    EXPECT_FALSE(model.digitalInput(6));
}

} // namespace
