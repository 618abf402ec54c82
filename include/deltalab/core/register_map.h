#pragma once

/// The Modbus register map of the delta robot, shared by the virtual robot's server and the
/// client link: the addresses code refers to by name, the status bits, the reason codes and the
/// float codec. What every address holds — type, unit, who may write it, default, limits,
/// meaning — is the register table (register_table.h), which uses these constants and from
/// which docs/register-map.md's tables are generated.
///
/// The first block (holding 0–5, coils 0–2) is exactly what the original lab robot used;
/// everything else is DeltaLab's extension, and a client must still work against a server that
/// only has the first block.

#include <array>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string_view>

namespace deltalab::core::regs {

constexpr std::uint8_t kDefaultUnitId = 1;
/// Version of the extension block, in input register kInputMapVersion. Version 2 added HOLD
/// (kCoilHold, kStatusHeld), version 3 the work cell (kCoilSceneReset, kStatusCollision, the
/// cell block of input registers), version 4 local control (kCoilLocalControl,
/// kHoldLocalTarget, kStatusLocalControl, RejectReason::LocalControl); every version keeps the
/// registers of the ones before it.
constexpr std::uint16_t kMapVersion = 4;
/// The oldest version a client still drives as the extension block (version 1: no HOLD).
constexpr std::uint16_t kFirstMapVersion = 1;
/// The first version with the HOLD coil.
constexpr std::uint16_t kHoldMapVersion = 2;
/// The first version with local control (coil kCoilLocalControl, holding kHoldLocalTarget).
constexpr std::uint16_t kLocalControlMapVersion = 4;

// ---- holding registers (FC03 read, FC06/FC16 write, FC23 read/write) ----
/// θ1..θ3 target [deg], float ×3. An FC16 covering 0–5 (alone or with 6–13) is one move.
constexpr std::uint16_t kHoldTarget = 0;
constexpr std::uint16_t kHoldTargetCount = 6;
/// v1..v3 joint speed limits [deg/s], float ×3; 0 = robot default.
constexpr std::uint16_t kHoldSpeed = 6;
/// Move sequence number (uint16), written with a move.
constexpr std::uint16_t kHoldSequence = 12;
/// Speed override [%], 1–100.
constexpr std::uint16_t kHoldOverride = 13;
/// One FC16 from 0 to here writes target, speeds, sequence and override at once.
constexpr std::uint16_t kHoldMoveBlockCount = 14;
/// The local target θ1..θ3 [deg], float ×3 (map version 4): the robot's own panel's "Send
/// position". Taken only while local control (kCoilLocalControl) is on, as one move; read-only
/// otherwise.
constexpr std::uint16_t kHoldLocalTarget = 14;
constexpr std::uint16_t kHoldLocalTargetCount = 6;
/// One past the local target: holding 0 up to here are the robot's commands.
constexpr std::uint16_t kHoldCommandsEnd = kHoldLocalTarget + kHoldLocalTargetCount;
/// First of the virtual robot's parameter registers (docs/register-map.md lists them).
constexpr std::uint16_t kHoldParameters = 100;

// ---- the virtual robot's parameter block (holding 100…201) ----
// Floats take two registers (word order as above); a write must cover whole floats.
// Per-joint groups repeat with the given stride for joints 1, 2, 3.
constexpr std::uint16_t kParPid = 100;     ///< Kp [V/deg], Ki [V/(deg·s)], Kd [V·s/deg]
constexpr std::uint16_t kParPidStride = 6; ///< joint k's gains at kParPid + 6·(k−1)
// 118–140: one value for every motor / arm (a write sets all three; a read shows joint 1's);
// each motor's and arm's own values are in the per-joint block from kParMotors.
constexpr std::uint16_t kParMotorInertia = 118;   ///< J rotor inertia [kg·m²]
constexpr std::uint16_t kParMotorKm = 120;        ///< back-EMF constant [V·s/rad]
constexpr std::uint16_t kParMotorKt = 122;        ///< torque constant [N·m/A]
constexpr std::uint16_t kParMotorL = 124;         ///< winding inductance [H]
constexpr std::uint16_t kParMotorR = 126;         ///< winding resistance [Ω]
constexpr std::uint16_t kParMotorMaxTorque = 128; ///< motor torque limit [N·m]
constexpr std::uint16_t kParMotorVoltage = 130;   ///< nominal (supply) voltage [V]
constexpr std::uint16_t kParMotorFriction = 132;  ///< viscous friction Bm [N·m/krpm]
constexpr std::uint16_t kParGearRatio = 134;      ///< gearbox ratio (motor turns per joint turn)
constexpr std::uint16_t kParMassUpperArm = 136;   ///< every upper arm [kg]
constexpr std::uint16_t kParMassForearm = 138;    ///< every forearm (parallelogram) [kg]
constexpr std::uint16_t kParMassPlatform = 140;   ///< platform + payload [kg]
constexpr std::uint16_t kParGeometry = 142;       ///< f, e, rf, re [mm], float ×4
constexpr std::uint16_t kParLimits = 150;         ///< min, max [deg] per joint
constexpr std::uint16_t kParLimitsStride = 4;
constexpr std::uint16_t kParTolerance = 162;     ///< reached tolerance [deg]
constexpr std::uint16_t kParSettleSpeed = 164;   ///< settled below this joint speed [deg/s]
constexpr std::uint16_t kParSettleTime = 166;    ///< …for this long [s]
constexpr std::uint16_t kParDefaultSpeed = 168;  ///< default speed [deg/s] per joint, float ×3
constexpr std::uint16_t kParAcceleration = 174;  ///< acceleration limit [deg/s²], float ×3
constexpr std::uint16_t kParDriveEnable = 180;   ///< uint16 bits 0–2: joint k's drive powered
constexpr std::uint16_t kParGravityEnable = 181; ///< uint16 0/1: gravity acts on the links
// Fault injection, read-only over Modbus (set by the instructor: flags or config file).
constexpr std::uint16_t kParFaultDropAfter = 190; ///< uint16 drop a connection after N requests
constexpr std::uint16_t kParFaultDelayMs = 191;   ///< uint16 reply delay [ms]
constexpr std::uint16_t kParFaultExceptionPermille = 192; ///< uint16 requests answered with…
constexpr std::uint16_t kParFaultExceptionCode = 193;     ///< uint16 …this exception code
constexpr std::uint16_t kParFaultStalledMotor = 194;      ///< uint16 0 none, 1–3 jammed joint
constexpr std::uint16_t kParFaultStuckSensor = 195;       ///< uint16 0 off, 1 stuck off, 2 on
constexpr std::uint16_t kParFaultEncoderNoise = 196;      ///< float noise amplitude [deg]
/// float time factor of the simulation: 1 real time, >1 faster, 0 instant. Read-only.
constexpr std::uint16_t kParTimeFactor = 200;
/// First of the read-only parameters (faults, time factor: 190–201).
constexpr std::uint16_t kParReadOnlyBegin = 190;
/// Each motor's own constants: motor k's from kParMotors + kParMotorStride·(k−1), in the order
/// of the every-motor registers 118–135 (J, Km, Kt, L, R, max torque, voltage, Bm, gear ratio).
constexpr std::uint16_t kParMotors = 210;
constexpr std::uint16_t kParMotorStride = 20;
/// Each arm's masses [kg], float ×3: upper arms LA1–LA3, forearms LB1–LB3.
constexpr std::uint16_t kParMassUpperArms = 270;
constexpr std::uint16_t kParMassForearms = 276;
/// One past the last parameter register.
constexpr std::uint16_t kHoldParametersEnd = 282;

/// Joint `joint`'s (1–3) own copy of the every-motor register `everyMotor` (118–135).
constexpr std::uint16_t motorRegister(int joint, std::uint16_t everyMotor) {
    return static_cast<std::uint16_t>(kParMotors + kParMotorStride * (joint - 1) +
                                      (everyMotor - kParMotorInertia));
}

// ---- coils (FC01 read, FC05/FC15 write) ----
constexpr std::uint16_t kCoilEffector = 0;     ///< RO[1], RW
constexpr std::uint16_t kCoilReached = 1;      ///< position reached, R
constexpr std::uint16_t kCoilSensor = 2;       ///< effector sensor, RI[1], R
constexpr std::uint16_t kCoilRobotOutputs = 3; ///< RO[2]..RO[8] at 3–9, RW
constexpr std::uint16_t kRobotOutputCount = 8; ///< RO[1]..RO[8]
/// HOLD, RW (map version 2): writing 1 stops the robot where it is (it brakes at its
/// acceleration limits and holds); it reads 1 until a new target is accepted. Writing 0 changes
/// nothing: only a new target ends a hold.
constexpr std::uint16_t kCoilHold = 10;
/// Scene reset, RW (map version 3): writing 1 puts every part back where the scene has it,
/// empties the belt, zeroes the cell's counters and ends a collision stop; reads 0.
constexpr std::uint16_t kCoilSceneReset = 11;
/// Local control, RW (map version 4): 1 drives the robot from its own panel. Motion writes
/// (holding 0–13) are then refused with exception 02 and RejectReason::LocalControl, and only
/// the local target (kHoldLocalTarget) moves the robot; HOLD still works. 0 ends it.
constexpr std::uint16_t kCoilLocalControl = 12;
constexpr std::uint16_t kCoilDigitalOutputs = 16; ///< DO[1]..DO[16] at 16–31, RW
constexpr std::uint16_t kDigitalOutputCount = 16;
constexpr std::uint16_t kCoilCount = 32;
/// The coils the original lab robot had (0–2).
constexpr std::uint16_t kOriginalCoilCount = 3;

// ---- discrete inputs (FC02) ----
constexpr std::uint16_t kDiscreteInputs = 0; ///< DI[1]..DI[16] at 0–15
constexpr std::uint16_t kDigitalInputCount = 16;

// ---- input registers (FC04) ----
constexpr std::uint16_t kInputAngles = 0;             ///< actual θ1..θ3 [deg], float ×3
constexpr std::uint16_t kInputSpeeds = 6;             ///< actual ω1..ω3 [deg/s], float ×3
constexpr std::uint16_t kInputPosition = 12;          ///< actual x, y, z [mm], float ×3
constexpr std::uint16_t kInputStatus = 18;            ///< StatusBit flags
constexpr std::uint16_t kInputReason = 19;            ///< RejectReason of the last refused write
constexpr std::uint16_t kInputCompletedSequence = 20; ///< sequence of the last completed move
constexpr std::uint16_t kInputMapVersion = 21;        ///< kMapVersion
constexpr std::uint16_t kInputCount = 22;

// ---- input registers: the work cell (map version 3) ----
constexpr std::uint16_t kInputCell = 100;            ///< first register of the cell block
constexpr std::uint16_t kInputPlaced = 100;          ///< parts in a bin (uint16)
constexpr std::uint16_t kInputDropped = 101;         ///< parts released onto table or floor
constexpr std::uint16_t kInputMissed = 102;          ///< parts that fell off the belt's end
constexpr std::uint16_t kInputCollisions = 103;      ///< collisions since the scene's reset
constexpr std::uint16_t kInputCollisionKind = 104;   ///< what the last collision hit
constexpr std::uint16_t kInputCollisionByPart = 105; ///< 1: the held part hit it, 0: effector
constexpr std::uint16_t kInputCollisionPoint = 106;  ///< where: x, y, z [mm], float ×3
constexpr std::uint16_t kInputPartCount = 112;       ///< parts of the scene (uint16)
constexpr std::uint16_t kInputHeldPart = 113;        ///< held part's number, 0 = none
/// The first kCellPartSlots parts: x, y, z of the top centre [mm] (float ×3), state, bin.
constexpr std::uint16_t kInputParts = 120;
constexpr std::uint16_t kInputPartStride = 8;
constexpr std::uint16_t kCellPartSlots = 8;
/// One past the cell block.
constexpr std::uint16_t kInputCellEnd = kInputParts + kInputPartStride * kCellPartSlots;

/// Bits of input register kInputStatus.
enum StatusBit : std::uint16_t {
    kStatusMoving = 1u << 0,
    kStatusReached = 1u << 1,
    kStatusFault = 1u << 2,
    kStatusEffectorOn = 1u << 3,
    kStatusSensor = 1u << 4,
    kStatusHeld = 1u << 5, ///< HOLD is on (coil kCoilHold); map version 2
    /// Stopped at a collision until the next accepted target (with kStatusFault); map version 3
    kStatusCollision = 1u << 6,
    /// Under local control (coil kCoilLocalControl): motion writes are refused; map version 4
    kStatusLocalControl = 1u << 7,
};

/// Why the last write was refused (input register kInputReason).
enum class RejectReason : std::uint16_t {
    None = 0,
    NonFinite = 1,     ///< a NaN or infinite float
    OutsideLimits = 2, ///< a target angle outside the joint limits
    Unreachable = 3,   ///< a target the arms cannot close on
    BadSpeed = 4,      ///< a negative or non-finite speed limit
    BadOverride = 5,   ///< override outside 1–100 %
    BadParameter = 6,  ///< a parameter register value out of its range
    ReadOnly = 7,      ///< a write to a read-only coil or register
    LocalControl = 8,  ///< a motion write while the robot is under local control
};

/// The four Modbus tables.
enum class Table { Coils, DiscreteInputs, HoldingRegisters, InputRegisters };

/// True when `address` of `table` is the first of the two registers of a float in this map
/// (targets, speed limits, actual angles, speeds and x,y,z, and the float parameters); false
/// for uint16 registers, reserved ones, the second half of a float and bit tables. Read from
/// the register table (register_table.h).
bool startsFloat(Table table, std::uint16_t address);

/// How a 32-bit float is laid out in two 16-bit registers. Bytes of the IEEE-754 value in
/// big-endian order are A B C D; ABCD (high word first) is the default.
enum class WordOrder { ABCD, CDAB, BADC, DCBA };

/// A word order's name on the command line and in files ("CDAB"), and what it means.
struct WordOrderName {
    WordOrder order;
    const char* name;
    const char* meaning;
};
inline constexpr WordOrderName kWordOrderNames[] = {{WordOrder::ABCD, "ABCD", "high word first"},
                                                    {WordOrder::CDAB, "CDAB", "low word first"},
                                                    {WordOrder::BADC, "BADC", "bytes swapped"},
                                                    {WordOrder::DCBA, "DCBA", "little endian"}};
/// What a word order that is not one of these gets told.
inline constexpr const char* kWordOrderChoices = "ABCD, CDAB, BADC or DCBA";

/// The order called exactly `name`, if any.
inline std::optional<WordOrder> wordOrderNamed(std::string_view name) {
    for (const WordOrderName& n : kWordOrderNames) {
        if (name == n.name) {
            return n.order;
        }
    }
    return std::nullopt;
}

/// Two registers, in address order, holding `value` in `order`.
inline std::array<std::uint16_t, 2> encodeFloat(float value, WordOrder order = WordOrder::ABCD) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    const auto hi = static_cast<std::uint16_t>(bits >> 16);     // A B
    const auto lo = static_cast<std::uint16_t>(bits & 0xFFFFu); // C D
    auto swap = [](std::uint16_t w) { return static_cast<std::uint16_t>((w << 8) | (w >> 8)); };
    switch (order) {
    case WordOrder::ABCD: return {hi, lo};
    case WordOrder::CDAB: return {lo, hi};
    case WordOrder::BADC: return {swap(hi), swap(lo)};
    case WordOrder::DCBA: return {swap(lo), swap(hi)};
    }
    return {hi, lo};
}

/// The float held by registers r0 (lower address) and r1 in `order`.
inline float decodeFloat(std::uint16_t r0, std::uint16_t r1, WordOrder order = WordOrder::ABCD) {
    auto swap = [](std::uint16_t w) { return static_cast<std::uint16_t>((w << 8) | (w >> 8)); };
    std::uint16_t hi = r0;
    std::uint16_t lo = r1;
    switch (order) {
    case WordOrder::ABCD: break;
    case WordOrder::CDAB:
        hi = r1;
        lo = r0;
        break;
    case WordOrder::BADC:
        hi = swap(r0);
        lo = swap(r1);
        break;
    case WordOrder::DCBA:
        hi = swap(r1);
        lo = swap(r0);
        break;
    }
    const std::uint32_t bits = (std::uint32_t{hi} << 16) | lo;
    float value = 0;
    std::memcpy(&value, &bits, sizeof value);
    return value;
}

} // namespace deltalab::core::regs
