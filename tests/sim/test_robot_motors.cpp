// Each joint's own motor and masses (docs/design.md §5): a weaker motor slows its joint only,
// an arm's mass loads its own joint, and the defaults move exactly as the shared motor did.

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <gtest/gtest.h>

#include <deltalab/sim/robot_model.h>

namespace {

using deltalab::core::regs::RejectReason;
using deltalab::sim::JointState;
using deltalab::sim::RobotModel;
using deltalab::sim::RobotParameters;

constexpr std::array<double, 3> kTarget{25.0, -10.0, 40.0}; ///< [deg]

/// FNV-1a over the bits of every joint's angle, speed, voltage and current, step by step.
struct TrajectoryHash {
    std::uint64_t value = 1469598103934665603ull;
    void add(const RobotModel& model) {
        for (int k = 0; k < 3; ++k) {
            const JointState s = model.joint(k);
            for (double v : {s.trueAngleDeg, s.speedDegPerS, s.voltage, s.current}) {
                std::uint64_t bits = 0;
                std::memcpy(&bits, &v, sizeof bits);
                value = (value ^ bits) * 1099511628211ull;
            }
        }
    }
};

TEST(RobotMotors, DefaultsMoveBitForBitAsTheSharedMotorDid) {
    // Recorded from the model with one motor shared by the joints and three masses, before
    // each joint had its own: the same move must give the same numbers to the last bit.
    RobotModel model;
    ASSERT_EQ(model.setTarget(kTarget, 1), RejectReason::None);
    TrajectoryHash hash;
    for (int i = 0; i < 1500; ++i) {
        model.step();
        hash.add(model);
        if (i == 299) {
            EXPECT_EQ(model.joint(0).trueAngleDeg, 0x1.92a1586195fd6p+2);
            EXPECT_EQ(model.joint(1).speedDegPerS, -0x1.3f6c94649299p+3);
            EXPECT_EQ(model.joint(2).voltage, 0x1.e579c1e831fd7p+2);
        }
    }
    EXPECT_EQ(model.joint(0).trueAngleDeg, 0x1.900242a1324dap+4);
    EXPECT_EQ(model.joint(1).trueAngleDeg, -0x1.4001cec5d7c12p+3);
    EXPECT_EQ(model.joint(2).trueAngleDeg, 0x1.4001ced7587c3p+5);
    EXPECT_EQ(hash.value, 0x1d47484cae2d7cbaull);
}

// ---- a weaker motor 2 ----

/// A weaker motor 2: a lower supply voltage caps its speed. (A much lower Kt alone makes the
/// joint ring about its target rather than lag: the PID gains are volts per degree.)
struct WeakMotor {
    const char* name;
    void (*weaken)(RobotParameters&); ///< makes motor 2 weaker
};

class RobotMotorsWeak : public ::testing::TestWithParam<WeakMotor> {};

/// First step [1 ms] from which the joint stays within 0.5° of its target, of 3 s.
std::array<int, 3> arrivalSteps(RobotParameters p, std::array<std::array<double, 3000>, 3>* path) {
    RobotModel model(p);
    EXPECT_EQ(model.setTarget({30, 30, 30}, 1), RejectReason::None);
    std::array<int, 3> arrival{-1, -1, -1};
    for (int i = 0; i < 3000; ++i) {
        model.step();
        for (int k = 0; k < 3; ++k) {
            const double a = model.joint(k).trueAngleDeg;
            (*path)[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)] = a;
            const bool near = std::abs(a - 30.0) <= 0.5;
            auto& at = arrival[static_cast<std::size_t>(k)];
            at = near ? (at < 0 ? i : at) : -1;
        }
    }
    return arrival;
}

TEST_P(RobotMotorsWeak, JointTwoArrivesLaterAndTheOthersAsBefore) {
    RobotParameters p;
    p.gravity = false; // no coupling through the platform: joints 1 and 3 exactly as before
    std::array<std::array<double, 3000>, 3> before{};
    std::array<std::array<double, 3000>, 3> after{};
    const std::array<int, 3> normal = arrivalSteps(p, &before);
    GetParam().weaken(p);
    const std::array<int, 3> weak = arrivalSteps(p, &after);
    for (int k : {0, 2}) {
        EXPECT_EQ(weak[static_cast<std::size_t>(k)], normal[static_cast<std::size_t>(k)])
            << "joint " << k + 1;
        EXPECT_EQ(after[static_cast<std::size_t>(k)], before[static_cast<std::size_t>(k)])
            << "joint " << k + 1 << " follows the same path to the last bit";
    }
    ASSERT_GT(normal[1], 0);
    ASSERT_GT(weak[1], 0) << "the weaker joint still gets there within 3 s";
    EXPECT_GT(weak[1], normal[1] + 100) << "joint 2 arrives more than 0.1 s later";
    // …because it lags behind the others on the way.
    EXPECT_LT(after[1][400], before[1][400] - 1.0);
}

INSTANTIATE_TEST_SUITE_P(
    Motor2, RobotMotorsWeak,
    ::testing::Values(
        // The drive saturates below the back-EMF the 40 °/s default speed needs (≈ 8 V).
        WeakMotor{"SixVolts", [](RobotParameters& p) { p.motors[1].voltage = 6.0; }},
        WeakMotor{"FourVolts", [](RobotParameters& p) { p.motors[1].voltage = 4.0; }}),
    [](const ::testing::TestParamInfo<WeakMotor>& param) { return std::string(param.param.name); });

// ---- an arm's masses ----

/// The holding current of each joint at a pose reached with these parameters [A].
std::array<double, 3> holdingCurrents(const RobotParameters& p) {
    RobotModel model(p);
    EXPECT_EQ(model.setTarget({20, 35, 50}), RejectReason::None);
    model.run(4000);
    EXPECT_TRUE(model.reached());
    return {model.joint(0).current, model.joint(1).current, model.joint(2).current};
}

class RobotMotorsUpperArm : public ::testing::TestWithParam<int> {};

TEST_P(RobotMotorsUpperArm, LoadsOnlyItsOwnJoint) {
    const int heavy = GetParam();
    RobotParameters p;
    const std::array<double, 3> normal = holdingCurrents(p);
    p.masses.upperArm[static_cast<std::size_t>(heavy)] = 3.0; // LA: 1 kg → 3 kg
    const std::array<double, 3> loaded = holdingCurrents(p);
    for (int k = 0; k < 3; ++k) {
        const double a = normal[static_cast<std::size_t>(k)];
        const double b = loaded[static_cast<std::size_t>(k)];
        if (k == heavy) {
            // The extra 2 kg at half the upper arm's length: 2 kg · g · rf/2 · cos θ more torque
            // at the shoulder, through the gear and Kt.
            const double angle = std::array<double, 3>{20, 35, 50}[static_cast<std::size_t>(k)];
            const double extraNm =
                2.0 * 9.80665 * p.geometry.rf * 1e-3 / 2 * std::cos(angle * M_PI / 180.0);
            const auto& m = p.motors[static_cast<std::size_t>(k)];
            EXPECT_NEAR(b - a, -extraNm / m.gearRatio / m.kt, 0.01 * extraNm / m.gearRatio / m.kt)
                << "joint " << k + 1;
        } else {
            EXPECT_NEAR(b, a, 1e-6) << "joint " << k + 1 << " carries no more";
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Arms, RobotMotorsUpperArm, ::testing::Values(0, 1, 2));

TEST(RobotMotors, GearRatioIsEachJointsOwn) {
    // A joint's angle is its motor's shaft angle through its own gear: a different ratio on
    // motor 3 changes nothing of where the joints end up.
    RobotParameters p;
    p.motors[2].gearRatio = 50.0;
    RobotModel model(p);
    ASSERT_EQ(model.setTarget(kTarget, 1), RejectReason::None);
    model.run(3000);
    EXPECT_TRUE(model.reached());
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(model.joint(k).angleDeg, kTarget[static_cast<std::size_t>(k)], 0.05);
    }
}

} // namespace
