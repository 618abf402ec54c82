// The register map of docs/design.md §4 over the robot, driven through the protocol engine like a
// client would: moves accepted or refused whole, read-only coils, the parameter block.

#include <cmath>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <deltalab/core/delta_kinematics.h>
#include <deltalab/core/register_map.h>
#include <deltalab/sim/modbus_protocol.h>
#include <deltalab/sim/robot_registers.h>

namespace {

namespace mb = deltalab::sim::modbus;
namespace regs = deltalab::core::regs;
using Bytes = std::vector<std::uint8_t>;
using deltalab::sim::RobotRegisters;

Bytes pduFor(std::initializer_list<unsigned> values) {
    Bytes out;
    for (unsigned v : values) {
        out.push_back(static_cast<std::uint8_t>(v));
    }
    return out;
}

/// Sends one PDU through the engine and returns the reply PDU.
Bytes call(RobotRegisters& robot, const Bytes& pdu) {
    Bytes adu{0,
              9,
              0,
              0,
              static_cast<std::uint8_t>((pdu.size() + 1) >> 8),
              static_cast<std::uint8_t>((pdu.size() + 1) & 0xFF),
              1};
    adu.insert(adu.end(), pdu.begin(), pdu.end());
    const Bytes reply = mb::answerFrame(robot, 1, adu.data(), adu.size());
    return Bytes(reply.begin() + 7, reply.end());
}

/// FC16 of floats at `address`, ABCD.
Bytes writeFloats(std::uint16_t address, std::initializer_list<float> values) {
    Bytes pdu{0x10,
              static_cast<std::uint8_t>(address >> 8),
              static_cast<std::uint8_t>(address & 0xFF),
              0,
              static_cast<std::uint8_t>(values.size() * 2),
              static_cast<std::uint8_t>(values.size() * 4)};
    for (float v : values) {
        for (std::uint16_t w : regs::encodeFloat(v)) {
            pdu.push_back(static_cast<std::uint8_t>(w >> 8));
            pdu.push_back(static_cast<std::uint8_t>(w & 0xFF));
        }
    }
    return pdu;
}

std::vector<std::uint16_t> readRegs(RobotRegisters& robot, std::uint8_t fc, std::uint16_t a,
                                    std::uint16_t n) {
    const Bytes r = call(robot, pduFor({fc, unsigned{a} >> 8u, unsigned{a} & 0xFFu, 0, n}));
    EXPECT_EQ(r[0], fc);
    std::vector<std::uint16_t> out;
    for (std::size_t i = 2; i + 1 < r.size(); i += 2) {
        out.push_back(static_cast<std::uint16_t>(r[i] << 8 | r[i + 1]));
    }
    return out;
}

float floatAt(const std::vector<std::uint16_t>& r, std::size_t i) {
    return regs::decodeFloat(r[i], r[i + 1]);
}

bool coil(RobotRegisters& robot, std::uint16_t address) {
    const Bytes r = call(robot, pduFor({0x01, 0, address, 0, 1}));
    return (r.at(2) & 1u) != 0;
}

TEST(RobotRegisters, AcceptedTargetClearsReachedInTheSameTransaction) {
    RobotRegisters robot;
    ASSERT_TRUE(coil(robot, regs::kCoilReached));
    const Bytes reply = call(robot, writeFloats(regs::kHoldTarget, {20.f, 30.f, 40.f}));
    EXPECT_EQ(reply, (Bytes{0x10, 0x00, 0x00, 0x00, 0x06}));
    // No model step in between: the very next read already sees "not reached".
    EXPECT_FALSE(coil(robot, regs::kCoilReached));
    EXPECT_EQ(robot.model().targetDeg(), (std::array<double, 3>{20, 30, 40}));
    robot.model().jumpToTarget();
    EXPECT_TRUE(coil(robot, regs::kCoilReached));
}

TEST(RobotRegisters, MoveBlockCarriesSpeedsSequenceAndOverride) {
    RobotRegisters robot;
    Bytes pdu = writeFloats(regs::kHoldTarget, {10.f, 10.f, 10.f, 12.f, 0.f, 30.f});
    pdu[4] = regs::kHoldMoveBlockCount;
    pdu[5] = 2 * regs::kHoldMoveBlockCount;
    for (unsigned v : {0u, 77u, 0u, 50u}) { // sequence 77, override 50 %
        pdu.push_back(static_cast<std::uint8_t>(v));
    }
    EXPECT_EQ(call(robot, pdu), (Bytes{0x10, 0, 0, 0, regs::kHoldMoveBlockCount}));
    EXPECT_EQ(robot.model().overridePercent(), 50);
    robot.model().run(20000);
    const auto inputs = readRegs(robot, 0x04, 0, regs::kInputCount);
    EXPECT_EQ(inputs[regs::kInputCompletedSequence], 77);
    EXPECT_NEAR(floatAt(inputs, regs::kInputAngles), 10.0, 0.05);
}

struct Refused {
    const char* name;
    float t1, t2, t3;
    regs::RejectReason reason;
};

class RobotRegistersRefused : public ::testing::TestWithParam<Refused> {};

TEST_P(RobotRegistersRefused, TargetGetsException03ThePreviousKeptAndReasonInInput19) {
    const Refused c = GetParam();
    RobotRegisters robot;
    ASSERT_EQ(call(robot, writeFloats(0, {5.f, 6.f, 7.f}))[0], 0x10);
    robot.model().jumpToTarget();
    EXPECT_EQ(call(robot, writeFloats(0, {c.t1, c.t2, c.t3})), (Bytes{0x90, 0x03}));
    const auto held = readRegs(robot, 0x03, 0, 6);
    EXPECT_EQ(floatAt(held, 0), 5.f);
    EXPECT_EQ(floatAt(held, 2), 6.f);
    EXPECT_EQ(floatAt(held, 4), 7.f);
    EXPECT_EQ(robot.model().targetDeg(), (std::array<double, 3>{5, 6, 7}));
    EXPECT_TRUE(coil(robot, regs::kCoilReached)) << "a refused move does not clear reached";
    EXPECT_EQ(readRegs(robot, 0x04, regs::kInputReason, 1)[0],
              static_cast<std::uint16_t>(c.reason));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, RobotRegistersRefused,
    ::testing::Values(Refused{"NaN", std::nanf(""), 0.f, 0.f, regs::RejectReason::NonFinite},
                      Refused{"Inf", 0.f, 0.f, -HUGE_VALF, regs::RejectReason::NonFinite},
                      Refused{"AboveLimit", 0.f, 95.f, 0.f, regs::RejectReason::OutsideLimits},
                      Refused{"BelowLimit", -25.f, 0.f, 0.f, regs::RejectReason::OutsideLimits}),
    [](const ::testing::TestParamInfo<Refused>& p) { return p.param.name; });

TEST(RobotRegisters, BadOverrideAndSpeedAreRefused) {
    RobotRegisters robot;
    EXPECT_EQ(call(robot, pduFor({0x06, 0, regs::kHoldOverride, 0, 0})), (Bytes{0x86, 0x03}));
    EXPECT_EQ(readRegs(robot, 0x04, regs::kInputReason, 1)[0],
              static_cast<std::uint16_t>(regs::RejectReason::BadOverride));
    EXPECT_EQ(call(robot, writeFloats(regs::kHoldSpeed, {-1.f})), (Bytes{0x90, 0x03}));
    EXPECT_EQ(readRegs(robot, 0x04, regs::kInputReason, 1)[0],
              static_cast<std::uint16_t>(regs::RejectReason::BadSpeed));
    EXPECT_EQ(readRegs(robot, 0x03, regs::kHoldOverride, 1)[0], 100);
}

TEST(RobotRegisters, ReadOnlyCoilsAndUnknownAddressesGetException02) {
    RobotRegisters robot;
    EXPECT_EQ(call(robot, pduFor({0x05, 0, regs::kCoilReached, 0xFF, 0})), (Bytes{0x85, 0x02}));
    EXPECT_EQ(readRegs(robot, 0x04, regs::kInputReason, 1)[0],
              static_cast<std::uint16_t>(regs::RejectReason::ReadOnly));
    EXPECT_EQ(call(robot, pduFor({0x05, 0, regs::kCoilSensor, 0xFF, 0})), (Bytes{0x85, 0x02}));
    // Holding 20–99 do not exist, nor input 22+, coil 32+, discrete 16+.
    EXPECT_EQ(call(robot, pduFor({0x03, 0, 20, 0, 1})), (Bytes{0x83, 0x02}));
    EXPECT_EQ(call(robot, pduFor({0x03, 0, 16, 0, 6})), (Bytes{0x83, 0x02}));
    EXPECT_EQ(call(robot, pduFor({0x04, 0, 20, 0, 3})), (Bytes{0x84, 0x02}));
    EXPECT_EQ(call(robot, pduFor({0x01, 0, 31, 0, 2})), (Bytes{0x81, 0x02}));
    EXPECT_EQ(call(robot, pduFor({0x02, 0, 16, 0, 1})), (Bytes{0x82, 0x02}));
    // Half a float is not an address a write may start at.
    EXPECT_EQ(call(robot, pduFor({0x06, 0, 1, 0, 0})), (Bytes{0x86, 0x02}));
}

TEST(RobotRegisters, OutputCoilsWriteAndReadBack) {
    RobotRegisters robot;
    // FC15: RO[1..8] at 0 and 3–9 can't be one range because of 1–2; write 3–9 and 16–31.
    EXPECT_EQ(call(robot, pduFor({0x0F, 0, 3, 0, 7, 1, 0x55}))[0], 0x0F);
    EXPECT_EQ(call(robot, pduFor({0x0F, 0, 16, 0, 16, 2, 0x01, 0x80}))[0], 0x0F);
    EXPECT_EQ(call(robot, pduFor({0x05, 0, 0, 0xFF, 0}))[0], 0x05);
    EXPECT_TRUE(robot.model().effectorOn());
    EXPECT_TRUE(robot.model().robotOutput(2));  // coil 3
    EXPECT_FALSE(robot.model().robotOutput(3)); // coil 4
    EXPECT_TRUE(robot.model().digitalOutput(1));
    EXPECT_TRUE(robot.model().digitalOutput(16));
    // All 32 coils in one read: effector, not-moving reached, sensor, RO pattern, DO.
    const Bytes r = call(robot, pduFor({0x01, 0, 0, 0, 32}));
    EXPECT_EQ(r, (Bytes{0x01, 4, 0x01 | 0x02 | (0x55 << 3 & 0xF8), 0x55 >> 5, 0x01, 0x80}));
    // DI loop back from DO.
    EXPECT_EQ(call(robot, pduFor({0x02, 0, 0, 0, 16})), (Bytes{0x02, 2, 0x01, 0x80}));
    const auto status = readRegs(robot, 0x04, regs::kInputStatus, 1)[0];
    EXPECT_EQ(status, regs::kStatusReached | regs::kStatusEffectorOn);
}

TEST(RobotRegisters, HoldCoilStopsTheMoveAndOnlyANewTargetEndsIt) {
    RobotRegisters robot;
    ASSERT_EQ(call(robot, writeFloats(0, {50.f, 50.f, 50.f}))[0], 0x10);
    robot.model().run(500); // 0.5 s into a 1.35 s move
    EXPECT_FALSE(coil(robot, regs::kCoilHold));
    EXPECT_EQ(call(robot, pduFor({0x05, 0, regs::kCoilHold, 0xFF, 0})),
              (Bytes{0x05, 0, regs::kCoilHold, 0xFF, 0}));
    EXPECT_TRUE(robot.model().held());
    EXPECT_TRUE(coil(robot, regs::kCoilHold));
    robot.model().run(2000);
    EXPECT_FALSE(coil(robot, regs::kCoilReached));
    const auto status = readRegs(robot, 0x04, regs::kInputStatus, 1)[0];
    EXPECT_EQ(status & (regs::kStatusHeld | regs::kStatusReached | regs::kStatusMoving),
              regs::kStatusHeld);
    EXPECT_LT(robot.model().anglesDeg()[0], 30.0) << "it stopped well short of the target";
    // Writing 0 changes nothing; an FC15 over the outputs and HOLD is taken, 13–15 are not.
    EXPECT_EQ(call(robot, pduFor({0x05, 0, regs::kCoilHold, 0, 0}))[0], 0x05);
    EXPECT_TRUE(robot.model().held());
    EXPECT_EQ(call(robot, pduFor({0x0F, 0, 3, 0, 8, 1, 0x80}))[0], 0x0F);
    EXPECT_EQ(call(robot, pduFor({0x0F, 0, 3, 0, 11, 2, 0x80, 0})), (Bytes{0x8F, 0x02}));
    EXPECT_EQ(call(robot, pduFor({0x05, 0, 13, 0xFF, 0})), (Bytes{0x85, 0x02}));
    // A new target ends the hold.
    ASSERT_EQ(call(robot, writeFloats(0, {10.f, 10.f, 10.f}))[0], 0x10);
    EXPECT_FALSE(coil(robot, regs::kCoilHold));
    robot.model().jumpToTarget();
    EXPECT_TRUE(coil(robot, regs::kCoilReached));
}

TEST(RobotRegisters, InputRegistersShowForwardKinematicsOfTheActualAngles) {
    RobotRegisters robot;
    call(robot, writeFloats(0, {15.f, 40.f, 25.f}));
    robot.model().jumpToTarget();
    const auto in = readRegs(robot, 0x04, 0, regs::kInputCount);
    const auto fk = deltalab::core::DeltaKinematics().forward({15, 40, 25});
    ASSERT_TRUE(fk.ok());
    EXPECT_NEAR(floatAt(in, regs::kInputPosition + 0), fk.position.x(), 1e-3);
    EXPECT_NEAR(floatAt(in, regs::kInputPosition + 2), fk.position.y(), 1e-3);
    EXPECT_NEAR(floatAt(in, regs::kInputPosition + 4), fk.position.z(), 1e-3);
    EXPECT_NEAR(floatAt(in, regs::kInputAngles + 2), 40.0, 1e-5);
    EXPECT_EQ(in[regs::kInputMapVersion], regs::kMapVersion);
}

TEST(RobotRegisters, ParameterBlockReadsDefaultsAndTakesNewGains) {
    RobotRegisters robot;
    const auto p = readRegs(robot, 0x03, regs::kHoldParameters, 102);
    auto at = [&](std::uint16_t a) { return floatAt(p, a - regs::kHoldParameters); };
    EXPECT_FLOAT_EQ(at(regs::kParMotorKm), 0.115f);
    EXPECT_FLOAT_EQ(at(regs::kParMotorR), 2.3f);
    EXPECT_FLOAT_EQ(at(regs::kParGearRatio), 100.f);
    EXPECT_FLOAT_EQ(at(regs::kParGeometry + 0), 457.f);
    EXPECT_FLOAT_EQ(at(regs::kParGeometry + 6), 232.f);
    EXPECT_FLOAT_EQ(at(regs::kParLimits + 2), 89.f);
    EXPECT_FLOAT_EQ(at(regs::kParTimeFactor), 1.f);

    EXPECT_EQ(call(robot, writeFloats(regs::kParPid + 6, {2.5f, 10.f, 0.f}))[0], 0x10);
    EXPECT_FLOAT_EQ(static_cast<float>(robot.model().parameters().pid[1].kp), 2.5f);
    EXPECT_FLOAT_EQ(static_cast<float>(robot.model().parameters().pid[1].ki), 10.f);
    EXPECT_FLOAT_EQ(static_cast<float>(robot.model().parameters().pid[0].kp), 4.f);

    // A negative gain, a zero resistance, an impossible geometry: 03, nothing changes.
    EXPECT_EQ(call(robot, writeFloats(regs::kParPid, {-1.f})), (Bytes{0x90, 0x03}));
    EXPECT_EQ(call(robot, writeFloats(regs::kParMotorR, {0.f})), (Bytes{0x90, 0x03}));
    EXPECT_EQ(call(robot, writeFloats(regs::kParGeometry, {-5.f})), (Bytes{0x90, 0x03}));
    EXPECT_EQ(readRegs(robot, 0x04, regs::kInputReason, 1)[0],
              static_cast<std::uint16_t>(regs::RejectReason::BadParameter));
    EXPECT_DOUBLE_EQ(robot.model().parameters().motors[0].resistance, 2.3);
    // Found by fuzz/fuzz_modbus_frames: a settle time of 1.8e28 s overflowed the step count.
    EXPECT_EQ(call(robot, writeFloats(regs::kParSettleTime, {1.8e28f})), (Bytes{0x90, 0x03}));
    EXPECT_EQ(call(robot, writeFloats(regs::kParSettleTime, {61.f})), (Bytes{0x90, 0x03}));
    EXPECT_EQ(call(robot, writeFloats(regs::kParSettleTime, {0.5f}))[0], 0x10);
    robot.model().step(); // the reached logic runs with the new settle time
    // The fault switches are read-only over Modbus.
    EXPECT_EQ(call(robot, pduFor({0x06, 0, regs::kParFaultDelayMs, 0, 5})), (Bytes{0x86, 0x02}));
    // The drive-enable mask is a plain register.
    EXPECT_EQ(call(robot, pduFor({0x06, 0, regs::kParDriveEnable, 0, 5}))[0], 0x06);
    EXPECT_EQ(robot.model().parameters().driveEnableMask, 5);
}

struct RefusedValues {
    const char* name;
    regs::Writer who;
    std::vector<std::pair<std::uint16_t, double>> values;
    deltalab::sim::ParameterError error;
    const char* message; ///< describe(), whole
};

class RobotRegistersSetValues : public ::testing::TestWithParam<RefusedValues> {};

TEST_P(RobotRegistersSetValues, RefusesAllOrNothingAndSaysWhy) {
    RobotRegisters robot;
    const deltalab::sim::RobotParameters before = robot.model().parameters();
    const deltalab::sim::ParameterCheck check = robot.setValues(GetParam().who, GetParam().values);
    EXPECT_FALSE(check.ok());
    EXPECT_EQ(check.error, GetParam().error);
    EXPECT_EQ(check.describe(), GetParam().message);
    EXPECT_EQ(robot.model().parameters().faults.stalledJoint, before.faults.stalledJoint);
    EXPECT_DOUBLE_EQ(robot.model().parameters().pid[0].kp, before.pid[0].kp);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, RobotRegistersSetValues,
    ::testing::Values(
        RefusedValues{"Reserved",
                      regs::Writer::Instructor,
                      {{regs::kParFaultStalledMotor, 2}, {14, 1}},
                      deltalab::sim::ParameterError::NotAParameter,
                      "holding 14 is not a parameter of the robot"},
        RefusedValues{"HeldByTheServer",
                      regs::Writer::Instructor,
                      {{regs::kParFaultDelayMs, 50}},
                      deltalab::sim::ParameterError::NotAParameter,
                      "holding 191 is not a parameter of the robot"},
        RefusedValues{"InstructorsOnly",
                      regs::Writer::Student,
                      {{regs::kParFaultStalledMotor, 2}},
                      deltalab::sim::ParameterError::NotWritable,
                      "Stalled motor is not writable here"},
        RefusedValues{"OutsideTheRow",
                      regs::Writer::Instructor,
                      {{regs::kParFaultStalledMotor, 2}, {regs::kParPid, -1}},
                      deltalab::sim::ParameterError::ValueRefused,
                      "Kp, joint 1 must be ≥ 0"},
        RefusedValues{"ForTheWholeRobot",
                      regs::Writer::Instructor,
                      {{regs::kParFaultStalledMotor, 2}, {regs::kParLimits, 95}},
                      deltalab::sim::ParameterError::Geometry,
                      "joint 1 limits [95.000, 89.000] deg must satisfy -180 <= min < max <= 180"}),
    [](const ::testing::TestParamInfo<RefusedValues>& p) { return p.param.name; });

TEST(RobotRegisters, SetValuesTakesAnInstructorsFaults) {
    RobotRegisters robot;
    const deltalab::sim::ParameterCheck check =
        robot.setValues(regs::Writer::Instructor, {{regs::kParFaultStalledMotor, 2}});
    EXPECT_TRUE(check.ok()) << check.describe();
    EXPECT_EQ(check.describe(), "");
    EXPECT_EQ(robot.model().parameters().faults.stalledJoint, 2);
}

TEST(RobotRegisters, FloatWordOrderFollowsTheConfiguration) {
    RobotRegisters robot({}, regs::WordOrder::CDAB);
    const auto p = readRegs(robot, 0x03, regs::kParGearRatio, 2);
    EXPECT_EQ(regs::decodeFloat(p[0], p[1], regs::WordOrder::CDAB), 100.f);
    EXPECT_NE(regs::decodeFloat(p[0], p[1], regs::WordOrder::ABCD), 100.f);
}

TEST(RobotRegisters, TheCellBlockShowsThePartsAndCoil11ResetsThem) {
    deltalab::sim::RobotParameters p;
    p.scene.table.present = true;
    p.scene.table.topZMm = -290;
    deltalab::sim::TableObject part;
    part.name = "part";
    part.x = 40;
    part.y = 0;
    part.z = -270;
    part.radius = 12;
    p.objects = {part};
    RobotRegisters robot(p);
    auto cell = [&] { return readRegs(robot, 0x04, regs::kInputCell, 14); };
    auto slot = [&] { return readRegs(robot, 0x04, regs::kInputParts, regs::kInputPartStride); };
    EXPECT_EQ(cell()[regs::kInputPartCount - regs::kInputCell], 1);
    EXPECT_EQ(slot()[6], 1) << "waiting";
    EXPECT_FLOAT_EQ(floatAt(slot(), 0), 40.f);
    EXPECT_FLOAT_EQ(floatAt(slot(), 4), -270.f);
    // Over the part, suction on: held, and it moves with the effector.
    const deltalab::core::DeltaKinematics kin;
    const auto over = kin.inverse({40, 0, -265}).angles;
    ASSERT_EQ(call(robot, writeFloats(0, {float(over[0]), float(over[1]), float(over[2])}))[0],
              0x10);
    robot.model().jumpToTarget();
    EXPECT_EQ(call(robot, pduFor({0x05, 0, regs::kCoilEffector, 0xFF, 0}))[0], 0x05);
    EXPECT_EQ(cell()[regs::kInputHeldPart - regs::kInputCell], 1);
    EXPECT_EQ(slot()[6], 2) << "held";
    EXPECT_NEAR(floatAt(slot(), 4), -265.f, 1e-3f);
    // Let go over the table: dropped.
    EXPECT_EQ(call(robot, pduFor({0x05, 0, regs::kCoilEffector, 0, 0}))[0], 0x05);
    EXPECT_EQ(cell()[regs::kInputDropped - regs::kInputCell], 1);
    EXPECT_EQ(slot()[6], 4) << "dropped";
    // Into the table: a collision, in the status and the cell block.
    const auto inside = kin.inverse({0, 0, -300}).angles;
    ASSERT_EQ(
        call(robot, writeFloats(0, {float(inside[0]), float(inside[1]), float(inside[2])}))[0],
        0x10);
    robot.model().run(3000);
    const auto status = readRegs(robot, 0x04, regs::kInputStatus, 1)[0];
    EXPECT_EQ(status & (regs::kStatusCollision | regs::kStatusFault | regs::kStatusReached),
              regs::kStatusCollision | regs::kStatusFault);
    EXPECT_EQ(cell()[regs::kInputCollisions - regs::kInputCell], 1);
    EXPECT_EQ(cell()[regs::kInputCollisionKind - regs::kInputCell], 1) << "the table";
    EXPECT_NEAR(floatAt(cell(), regs::kInputCollisionPoint + 4 - regs::kInputCell), -290.f, 0.1f);
    // The gap between the blocks does not exist; coil 11 resets the scene.
    EXPECT_EQ(call(robot, pduFor({0x04, 0, 21, 0, 2})), (Bytes{0x84, 0x02}));
    EXPECT_EQ(call(robot, pduFor({0x05, 0, regs::kCoilSceneReset, 0xFF, 0}))[0], 0x05);
    EXPECT_FALSE(coil(robot, regs::kCoilSceneReset));
    EXPECT_EQ(cell()[regs::kInputCollisions - regs::kInputCell], 0);
    EXPECT_EQ(cell()[regs::kInputDropped - regs::kInputCell], 0);
    EXPECT_EQ(slot()[6], 1) << "waiting again";
    EXPECT_EQ(readRegs(robot, 0x04, regs::kInputStatus, 1)[0] & regs::kStatusCollision, 0);
}

// ---- each motor's and arm's own registers ----

TEST(RobotRegisters, EachMotorsConstantsRoundTrip) {
    RobotRegisters robot;
    const std::uint16_t kt2 = regs::motorRegister(2, regs::kParMotorKt);
    EXPECT_EQ(kt2, 234); // 210 + 20 + 4
    ASSERT_EQ(call(robot, writeFloats(kt2, {0.05f}))[0], 0x10);
    const auto& p = robot.model().parameters();
    EXPECT_FLOAT_EQ(static_cast<float>(p.motors[1].kt), 0.05f);
    EXPECT_DOUBLE_EQ(p.motors[0].kt, 0.115) << "motor 1 untouched";
    EXPECT_DOUBLE_EQ(p.motors[2].kt, 0.115) << "motor 3 untouched";
    EXPECT_FLOAT_EQ(floatAt(readRegs(robot, 0x03, kt2, 2), 0), 0.05f);
    // Motor 3's whole block in one write: J … gear ratio.
    const std::uint16_t m3 = regs::motorRegister(3, regs::kParMotorInertia);
    ASSERT_EQ(
        call(robot, writeFloats(m3, {1e-4f, 0.2f, 0.2f, 1e-3f, 3.f, 2.f, 12.f, 0.001f, 50.f}))[0],
        0x10);
    EXPECT_FLOAT_EQ(static_cast<float>(p.motors[2].voltage), 12.f);
    EXPECT_FLOAT_EQ(static_cast<float>(p.motors[2].gearRatio), 50.f);
    const auto block = readRegs(robot, 0x03, m3, 18);
    EXPECT_FLOAT_EQ(floatAt(block, 12), 12.f);
    // A value out of range is refused whole, as for every parameter.
    EXPECT_EQ(call(robot, writeFloats(regs::motorRegister(1, regs::kParMotorR), {0.f})),
              (Bytes{0x90, 0x03}));
    EXPECT_DOUBLE_EQ(p.motors[0].resistance, 2.3);
}

TEST(RobotRegisters, TheSharedMotorRegisterSetsEveryMotor) {
    RobotRegisters robot;
    ASSERT_EQ(call(robot, writeFloats(regs::kParMotorVoltage, {8.f}))[0], 0x10);
    for (const auto& m : robot.model().parameters().motors) {
        EXPECT_FLOAT_EQ(static_cast<float>(m.voltage), 8.f);
    }
    ASSERT_EQ(call(robot, writeFloats(regs::motorRegister(1, regs::kParMotorVoltage), {7.f}))[0],
              0x10);
    EXPECT_FLOAT_EQ(floatAt(readRegs(robot, 0x03, regs::kParMotorVoltage, 2), 0), 7.f)
        << "the shared register shows motor 1's";
    EXPECT_FLOAT_EQ(
        floatAt(readRegs(robot, 0x03, regs::motorRegister(2, regs::kParMotorVoltage), 2), 0), 8.f);
}

TEST(RobotRegisters, SevenMassesRoundTrip) {
    RobotRegisters robot;
    ASSERT_EQ(
        call(robot, writeFloats(regs::kParMassUpperArms, {1.f, 2.f, 3.f, 0.4f, 0.5f, 0.6f}))[0],
        0x10);
    const auto& m = robot.model().parameters().masses;
    EXPECT_FLOAT_EQ(static_cast<float>(m.upperArm[1]), 2.f);
    EXPECT_FLOAT_EQ(static_cast<float>(m.forearm[2]), 0.6f);
    EXPECT_DOUBLE_EQ(m.platform, 1.0);
    const auto back = readRegs(robot, 0x03, regs::kParMassUpperArms, 12);
    EXPECT_FLOAT_EQ(floatAt(back, 4), 3.f);
    EXPECT_FLOAT_EQ(floatAt(back, 6), 0.4f);
    ASSERT_EQ(call(robot, writeFloats(regs::kParMassForearm, {1.25f}))[0], 0x10);
    EXPECT_DOUBLE_EQ(m.forearm[0], 1.25);
    EXPECT_DOUBLE_EQ(m.forearm[2], 1.25);
}

// ---- local control (coil 12, holding 14–19) ----

Bytes writeCoil(std::uint16_t address, bool on) {
    return pduFor({0x05, 0, address, on ? 0xFFu : 0u, 0});
}

std::uint16_t reason(RobotRegisters& robot) {
    return readRegs(robot, 0x04, regs::kInputReason, 1)[0];
}

struct MotionWrite {
    const char* name;
    Bytes pdu; ///< accepted while local control is off
};

class RobotRegistersLocalControl : public ::testing::TestWithParam<MotionWrite> {};

TEST_P(RobotRegistersLocalControl, RefusesAMotionWriteWithException02AndReason8) {
    RobotRegisters robot;
    ASSERT_EQ(call(robot, writeFloats(0, {5.f, 6.f, 7.f}))[0], 0x10);
    robot.model().jumpToTarget();
    ASSERT_EQ(call(robot, writeCoil(regs::kCoilLocalControl, true))[0], 0x05);
    EXPECT_TRUE(coil(robot, regs::kCoilLocalControl));
    EXPECT_TRUE(robot.localControl());
    const auto heldBefore = readRegs(robot, 0x03, 0, regs::kHoldCommandsEnd);

    const Bytes& pdu = GetParam().pdu;
    EXPECT_EQ(call(robot, pdu), (Bytes{static_cast<std::uint8_t>(pdu[0] | 0x80), 0x02}));
    EXPECT_EQ(reason(robot), static_cast<std::uint16_t>(regs::RejectReason::LocalControl));
    EXPECT_EQ(readRegs(robot, 0x03, 0, regs::kHoldCommandsEnd), heldBefore) << "nothing changed";
    EXPECT_EQ(robot.model().targetDeg(), (std::array<double, 3>{5, 6, 7}));
    EXPECT_EQ(robot.model().overridePercent(), 100);
    EXPECT_TRUE(coil(robot, regs::kCoilReached));

    // Local control off: the same write is taken again.
    ASSERT_EQ(call(robot, writeCoil(regs::kCoilLocalControl, false))[0], 0x05);
    EXPECT_EQ(call(robot, pdu)[0], pdu[0]);
}

Bytes moveBlock() {
    Bytes pdu = writeFloats(regs::kHoldTarget, {10.f, 20.f, 30.f, 0.f, 0.f, 0.f});
    pdu[4] = regs::kHoldMoveBlockCount;
    pdu[5] = 2 * regs::kHoldMoveBlockCount;
    for (unsigned v : {0u, 9u, 0u, 80u}) {
        pdu.push_back(static_cast<std::uint8_t>(v));
    }
    return pdu;
}

Bytes targetWithRead() {
    Bytes pdu{0x17, 0, 0, 0, 6, 0, 0, 0, 6, 12};
    for (float v : {10.f, 20.f, 30.f}) {
        for (std::uint16_t w : regs::encodeFloat(v)) {
            pdu.push_back(static_cast<std::uint8_t>(w >> 8));
            pdu.push_back(static_cast<std::uint8_t>(w & 0xFF));
        }
    }
    return pdu;
}

INSTANTIATE_TEST_SUITE_P(
    Writes, RobotRegistersLocalControl,
    ::testing::Values(MotionWrite{"Target", writeFloats(regs::kHoldTarget, {10.f, 20.f, 30.f})},
                      MotionWrite{"OneJoint", writeFloats(regs::kHoldTarget + 2, {20.f})},
                      MotionWrite{"SpeedLimits", writeFloats(regs::kHoldSpeed, {12.f})},
                      MotionWrite{"Override", pduFor({0x06, 0, regs::kHoldOverride, 0, 50})},
                      MotionWrite{"MoveBlock", moveBlock()},
                      MotionWrite{"TargetWithRead", targetWithRead()}),
    [](const ::testing::TestParamInfo<MotionWrite>& p) { return p.param.name; });

TEST(RobotRegisters, TheLocalTargetMovesTheRobotOnlyUnderLocalControl) {
    RobotRegisters robot;
    ASSERT_EQ(call(robot, writeFloats(0, {5.f, 6.f, 7.f}))[0], 0x10);
    robot.model().jumpToTarget();
    // Off: the local target is read-only (02, reason 7) and shows the target the robot has.
    EXPECT_EQ(call(robot, writeFloats(regs::kHoldLocalTarget, {20.f, 30.f, 40.f})),
              (Bytes{0x90, 0x02}));
    EXPECT_EQ(reason(robot), static_cast<std::uint16_t>(regs::RejectReason::ReadOnly));
    EXPECT_EQ(robot.model().targetDeg(), (std::array<double, 3>{5, 6, 7}));

    ASSERT_EQ(call(robot, writeCoil(regs::kCoilLocalControl, true))[0], 0x05);
    EXPECT_EQ(readRegs(robot, 0x04, regs::kInputStatus, 1)[0] & regs::kStatusLocalControl,
              regs::kStatusLocalControl);
    const auto local = readRegs(robot, 0x03, regs::kHoldLocalTarget, regs::kHoldLocalTargetCount);
    EXPECT_EQ(floatAt(local, 0), 5.f) << "the local target starts where the robot is going";
    EXPECT_EQ(floatAt(local, 4), 7.f);

    // Send position: one move, checked whole like 0–5, that clears reached at once.
    EXPECT_EQ(call(robot, writeFloats(regs::kHoldLocalTarget, {20.f, 95.f, 40.f})),
              (Bytes{0x90, 0x03}));
    EXPECT_EQ(reason(robot), static_cast<std::uint16_t>(regs::RejectReason::OutsideLimits));
    EXPECT_EQ(call(robot, writeFloats(regs::kHoldLocalTarget, {20.f, 30.f, 40.f})),
              (Bytes{0x10, 0, regs::kHoldLocalTarget, 0, 6}));
    EXPECT_FALSE(coil(robot, regs::kCoilReached));
    EXPECT_EQ(robot.model().targetDeg(), (std::array<double, 3>{20, 30, 40}));
    const auto held = readRegs(robot, 0x03, regs::kHoldTarget, regs::kHoldTargetCount);
    EXPECT_EQ(floatAt(held, 2), 30.f) << "holding 0–5 show the target the robot holds";
    robot.model().run(5000);
    const auto in = readRegs(robot, 0x04, 0, regs::kInputCount);
    EXPECT_NEAR(floatAt(in, regs::kInputAngles + 4), 40.0, 0.05);
    EXPECT_TRUE(coil(robot, regs::kCoilReached));

    // Off again: a Modbus target is taken, the local target is refused.
    ASSERT_EQ(call(robot, writeCoil(regs::kCoilLocalControl, false))[0], 0x05);
    EXPECT_EQ(readRegs(robot, 0x04, regs::kInputStatus, 1)[0] & regs::kStatusLocalControl, 0);
    EXPECT_EQ(call(robot, writeFloats(0, {1.f, 2.f, 3.f}))[0], 0x10);
    EXPECT_EQ(robot.model().targetDeg(), (std::array<double, 3>{1, 2, 3}));
    EXPECT_EQ(call(robot, writeFloats(regs::kHoldLocalTarget + 2, {9.f})), (Bytes{0x90, 0x02}));
}

TEST(RobotRegisters, HoldStopsALocalMoveAndTheInstructorPortMayTakeLocalControl) {
    RobotRegisters robot;
    auto& instructor = robot.instructorView();
    ASSERT_EQ(instructor.writeCoils(regs::kCoilLocalControl, {true}), mb::ExceptionCode::None);
    std::vector<std::uint16_t> words;
    for (float v : {50.f, 50.f, 50.f}) {
        const auto w = regs::encodeFloat(v);
        words.insert(words.end(), w.begin(), w.end());
    }
    ASSERT_EQ(instructor.writeHoldingRegisters(regs::kHoldLocalTarget, words),
              mb::ExceptionCode::None);
    robot.model().run(500);
    ASSERT_EQ(call(robot, writeCoil(regs::kCoilHold, true))[0], 0x05) << "HOLD still works";
    robot.model().run(2000);
    EXPECT_TRUE(robot.model().held());
    EXPECT_LT(robot.model().anglesDeg()[0], 30.0);
    EXPECT_FALSE(coil(robot, regs::kCoilReached));
    // The instructor port is refused the student's move block as ever (reason 7, not 8).
    EXPECT_EQ(instructor.writeHoldingRegisters(regs::kHoldTarget, words),
              mb::ExceptionCode::IllegalDataAddress);
    EXPECT_EQ(reason(robot), static_cast<std::uint16_t>(regs::RejectReason::ReadOnly));
}

} // namespace
