#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include <deltalab/core/enum_names.h>
#include <deltalab/core/register_table.h>

namespace deltalab::core::regs {

namespace {

constexpr double kNoDefault = std::numeric_limits<double>::quiet_NaN();

// ---- how a parameter row reaches its value in RobotParameters ----

void assign(double& field, double v) {
    field = v;
}
void assign(bool& field, double v) {
    field = v != 0;
}
void assign(std::uint16_t& field, double v) {
    field = static_cast<std::uint16_t>(v);
}
void assign(int& field, double v) {
    field = static_cast<int>(v);
}
void assign(ModelFaults::StuckSensor& field, double v) {
    field = static_cast<ModelFaults::StuckSensor>(static_cast<int>(v));
}

/// The getter and the setter of `p.expr`, for a row.
#define DELTALAB_VALUE(expr)                                                                       \
    [](const RobotParameters& p) -> double { return static_cast<double>(p.expr); },                \
        [](RobotParameters& p, double v) { assign(p.expr, v); }

using Getter = double (*)(const RobotParameters&);
using Setter = void (*)(RobotParameters&, double);
using JointFields = std::array<std::pair<Getter, Setter>, 3>;

/// Joint k's getter and setter of `p.array[k] member`, k = 0, 1, 2 (`member` may be empty).
// clang-format off
#define DELTALAB_PER_JOINT(array, member)                                                          \
    JointFields{{{DELTALAB_VALUE(array[0] member)},                                                \
                 {DELTALAB_VALUE(array[1] member)},                                                \
                 {DELTALAB_VALUE(array[2] member)}}}
// clang-format on

std::size_t idx(int i) {
    return static_cast<std::size_t>(i);
}

// ---- values kept once per joint: a motor's constant, an arm's mass ----

template <typename P>
auto& slot(P& p, double MotorParameters::*field, std::size_t k) {
    return p.motors[k].*field;
}
template <typename P>
auto& slot(P& p, std::array<double, 3> LinkMasses::*field, std::size_t k) {
    return (p.masses.*field)[k];
}

template <auto Field, std::size_t K>
double jointGet(const RobotParameters& p) {
    return slot(p, Field, K);
}
template <auto Field, std::size_t K>
void jointSet(RobotParameters& p, double v) {
    slot(p, Field, K) = v;
}
/// The every-joint register shows joint 1's value and sets all three.
template <auto Field>
void everySet(RobotParameters& p, double v) {
    for (std::size_t k = 0; k < 3; ++k) {
        slot(p, Field, k) = v;
    }
}

/// The getters and setters of one per-joint value: each joint's, and the every-joint pair.
struct JointSlots {
    JointFields joint;
    std::pair<Getter, Setter> every;
};

template <auto Field>
JointSlots slots() {
    return {{{{&jointGet<Field, 0>, &jointSet<Field, 0>},
              {&jointGet<Field, 1>, &jointSet<Field, 1>},
              {&jointGet<Field, 2>, &jointSet<Field, 2>}}},
            {&jointGet<Field, 0>, &everySet<Field>}};
}

/// A value each joint has its own of, with its every-joint register.
struct JointValue {
    std::uint16_t everyJoint; ///< the register that sets all three
    std::uint16_t firstJoint; ///< joint 1's register; joint k's is `stride` further per joint
    int stride;
    const char* name;
    const char* unit;
    Limits limits;
    Page page;
    int decimals;
    const char* meaning;
    JointSlots slots;
};

/// The fields every row has; the helpers below fill in the rest.
RegisterInfo row(Table table, std::uint16_t address, Type type, int joint, const char* name,
                 const char* unit, Writer writer, const char* meaning) {
    // RegisterInfo's fields in their order, up to the meaning; the rest keep their defaults.
    return {table, address, type, 1, joint, name, unit, writer, Limits{}, kNoDefault, meaning};
}

/// A register that is part of a command (the move block): written by the student, served by
/// the server's own code.
RegisterInfo command(std::uint16_t address, Type type, int joint, const char* name,
                     const char* unit, Limits limits, double defaultValue, const char* meaning) {
    RegisterInfo r =
        row(Table::HoldingRegisters, address, type, joint, name, unit, Writer::Student, meaning);
    r.limits = limits;
    r.defaultValue = defaultValue;
    return r;
}

/// A virtual-robot parameter stored in RobotParameters.
RegisterInfo parameter(std::uint16_t address, Type type, int joint, const char* name,
                       const char* unit, Writer writer, Limits limits, Page page, int decimals,
                       const char* meaning, Getter get, Setter set) {
    RegisterInfo r =
        row(Table::HoldingRegisters, address, type, joint, name, unit, writer, meaning);
    r.limits = limits;
    r.page = page;
    r.decimals = decimals;
    r.get = get;
    r.set = set;
    return r;
}

/// A float parameter a student (and the instructor) may change.
RegisterInfo tunable(std::uint16_t address, int joint, const char* name, const char* unit,
                     Limits limits, Page page, int decimals, const char* meaning, Getter get,
                     Setter set) {
    return parameter(address, Type::Float, joint, name, unit, Writer::Anyone, limits, page,
                     decimals, meaning, get, set);
}

/// A value the server reports and nobody writes (a reading, a coil, an input).
RegisterInfo reading(Table table, std::uint16_t address, Type type, std::uint16_t count, int joint,
                     const char* name, const char* unit, const char* meaning) {
    RegisterInfo r = row(table, address, type, joint, name, unit, Writer::Nobody, meaning);
    r.count = count;
    return r;
}

RegisterInfo withChoices(RegisterInfo r, const char* choices, const char* zeroMeans = nullptr) {
    r.choices = choices;
    r.zeroMeans = zeroMeans;
    return r;
}

RegisterInfo withDefault(RegisterInfo r, double value) {
    r.defaultValue = value;
    return r;
}

RegisterInfo writableBy(RegisterInfo r, Writer writer) {
    r.writer = writer;
    return r;
}

std::uint16_t at(std::uint16_t base, int index, int stride) {
    return static_cast<std::uint16_t>(base + index * stride);
}

std::vector<RegisterInfo> buildTable() {
    using T = Table;
    std::vector<RegisterInfo> rows;
    auto add = [&rows](const RegisterInfo& r) { rows.push_back(r); };
    // A float row per joint, joint k's at base + k·stride.
    auto addPerJoint = [&add](std::uint16_t base, int stride, const char* name, const char* unit,
                              Limits limits, Page page, int decimals, const char* meaning,
                              const JointFields& fields) {
        for (int k = 0; k < 3; ++k) {
            add(tunable(at(base, k, stride), k + 1, name, unit, limits, page, decimals, meaning,
                        fields[idx(k)].first, fields[idx(k)].second));
        }
    };

    // ---- holding: the move block 0–13 ----
    const char* const targetName[] = {"θ1 target", "θ2 target", "θ3 target"};
    for (int k = 0; k < 3; ++k) {
        add(command(at(kHoldTarget, k, 2), Type::Float, 0, targetName[k], "deg", Limits::any(), 0,
                    k == 0 ? "target angle of joint 1, within its limits (150–161); a write "
                             "covering 0–5 is one move"
                           : "target angle of the joint, within its limits"));
    }
    const char* const speedName[] = {"v1 speed limit", "v2 speed limit", "v3 speed limit"};
    for (int k = 0; k < 3; ++k) {
        add(command(at(kHoldSpeed, k, 2), Type::Float, 0, speedName[k], "deg/s", Limits::atLeast(0),
                    0, "joint speed limit of the next move; 0 = the default speed (168–173)"));
    }
    add(command(kHoldSequence, Type::UInt16, 0, "move sequence number", "",
                Limits::between(0, 65535), 0,
                "written with a move; input 20 takes it when the move is reached"));
    add(command(kHoldOverride, Type::UInt16, 0, "speed override", "%", Limits::between(1, 100), 100,
                "scales the speed of every move"));

    // ---- holding: the local target 14–19, the robot's own panel's (map version 4) ----
    const char* const localName[] = {"θ1 local target", "θ2 local target", "θ3 local target"};
    for (int k = 0; k < 3; ++k) {
        add(writableBy(
            command(at(kHoldLocalTarget, k, 2), Type::Float, 0, localName[k], "deg", Limits::any(),
                    0,
                    k == 0 ? "the robot's own panel's target (Send position): taken only while "
                             "local control (coil 12) is on, checked and moved to like 0–5; "
                             "read-only otherwise"
                           : "the local target of the joint, while local control is on"),
            Writer::Anyone));
    }

    // ---- holding: the virtual robot's parameters 100–201 ----
    struct Gain {
        const char* name;
        const char* unit;
        int decimals;
        const char* meaning;
    };
    const Gain gains[] = {
        {"Kp", "V/deg", 3, "proportional gain of the joint's position loop"},
        {"Ki", "V/(deg·s)", 3, "integral gain of the joint's position loop"},
        {"Kd", "V·s/deg", 4, "derivative gain of the joint's position loop"},
    };
    const JointFields gainFields[3] = {DELTALAB_PER_JOINT(pid, .kp), DELTALAB_PER_JOINT(pid, .ki),
                                       DELTALAB_PER_JOINT(pid, .kd)};
    for (int k = 0; k < 3; ++k) {
        for (int g = 0; g < 3; ++g) {
            const auto& [get, set] = gainFields[g][idx(k)];
            add(tunable(at(kParPid, k * 3 + g, 2), k + 1, gains[g].name, gains[g].unit,
                        Limits::atLeast(0), Page::Pid, gains[g].decimals, gains[g].meaning, get,
                        set));
        }
    }
    // The motors and the arms' masses: one value per joint (each motor its own constants, each
    // arm its own masses), and for each an every-joint register (the original single motor and
    // three masses) that sets all three at once.
    const JointValue jointValues[] = {
        {kParMotorInertia, motorRegister(1, kParMotorInertia), kParMotorStride, "J rotor inertia",
         "kg·m²", Limits::positive(), Page::Motor, 7,
         "inertia of the motor's rotor (the original UI labels it kg·cm²)",
         slots<&MotorParameters::inertia>()},
        {kParMotorKm, motorRegister(1, kParMotorKm), kParMotorStride, "Km back-EMF constant",
         "V·s/rad", Limits::positive(), Page::Motor, 4, "motor voltage per motor speed",
         slots<&MotorParameters::km>()},
        {kParMotorKt, motorRegister(1, kParMotorKt), kParMotorStride, "Kt torque constant", "N·m/A",
         Limits::positive(), Page::Motor, 4, "motor torque per armature current",
         slots<&MotorParameters::kt>()},
        {kParMotorL, motorRegister(1, kParMotorL), kParMotorStride, "L inductance", "H",
         Limits::positive(), Page::Motor, 6, "winding inductance",
         slots<&MotorParameters::inductance>()},
        {kParMotorR, motorRegister(1, kParMotorR), kParMotorStride, "R resistance", "Ω",
         Limits::positive(), Page::Motor, 3, "winding resistance",
         slots<&MotorParameters::resistance>()},
        {kParMotorMaxTorque, motorRegister(1, kParMotorMaxTorque), kParMotorStride, "Max torque",
         "N·m", Limits::positive(), Page::Motor, 3, "motor torque limit",
         slots<&MotorParameters::maxTorque>()},
        {kParMotorVoltage, motorRegister(1, kParMotorVoltage), kParMotorStride, "Voltage", "V",
         Limits::positive(), Page::Motor, 2,
         "nominal supply voltage: the drive saturates at ± this",
         slots<&MotorParameters::voltage>()},
        {kParMotorFriction, motorRegister(1, kParMotorFriction), kParMotorStride,
         "Bm viscous friction", "N·m/krpm", Limits::atLeast(0), Page::Motor, 5,
         "viscous friction per motor speed", slots<&MotorParameters::friction>()},
        {kParGearRatio, motorRegister(1, kParGearRatio), kParMotorStride, "Gear ratio", "",
         Limits::positive(), Page::Motor, 1, "gearbox ratio: motor turns per joint turn",
         slots<&MotorParameters::gearRatio>()},
        {kParMassUpperArm, kParMassUpperArms, 2, "LA upper arm", "kg", Limits::atLeast(0),
         Page::Mass, 3, "mass of the joint's upper arm", slots<&LinkMasses::upperArm>()},
        {kParMassForearm, kParMassForearms, 2, "LB forearm", "kg", Limits::atLeast(0), Page::Mass,
         3, "mass of the joint's forearm, half at its knee and half at the wrist (the platform)",
         slots<&LinkMasses::forearm>()},
    };
    for (const JointValue& v : jointValues) {
        add(tunable(v.everyJoint, 0, v.name, v.unit, v.limits, Page::None, v.decimals,
                    v.page == Page::Motor
                        ? "the same value for the three motors: a write sets every motor's, a "
                          "read shows motor 1's (each motor's own: holding 210–267)"
                        : "the same value for the three arms: a write sets every arm's, a read "
                          "shows arm 1's (each arm's own: holding 270–281)",
                    v.slots.every.first, v.slots.every.second));
        addPerJoint(v.firstJoint, v.stride, v.name, v.unit, v.limits, v.page, v.decimals, v.meaning,
                    v.slots.joint);
    }
    add(tunable(kParMassPlatform, 0, "Platform", "kg", Limits::atLeast(0), Page::Mass, 3,
                "mass of the moving platform with its payload", DELTALAB_VALUE(masses.platform)));
    add(tunable(at(kParGeometry, 0, 2), 0, "f", "mm", Limits::positive(), Page::Geometry, 3,
                "side of the base triangle", DELTALAB_VALUE(geometry.f)));
    add(tunable(at(kParGeometry, 1, 2), 0, "e", "mm", Limits::positive(), Page::Geometry, 3,
                "side of the effector triangle", DELTALAB_VALUE(geometry.e)));
    add(tunable(at(kParGeometry, 2, 2), 0, "rf", "mm", Limits::positive(), Page::Geometry, 3,
                "upper-arm length", DELTALAB_VALUE(geometry.rf)));
    add(tunable(at(kParGeometry, 3, 2), 0, "re", "mm", Limits::positive(), Page::Geometry, 3,
                "forearm length", DELTALAB_VALUE(geometry.re)));
    const JointFields limitMin = DELTALAB_PER_JOINT(geometry.limits, .minDeg);
    const JointFields limitMax = DELTALAB_PER_JOINT(geometry.limits, .maxDeg);
    for (int k = 0; k < 3; ++k) {
        add(tunable(at(kParLimits, k, kParLimitsStride), k + 1, "min", "deg",
                    Limits::between(-180, 180), Page::Geometry, 3,
                    "lower limit of the joint (below the max)", limitMin[idx(k)].first,
                    limitMin[idx(k)].second));
        add(tunable(at(kParLimits, k, kParLimitsStride) + 2, k + 1, "max", "deg",
                    Limits::between(-180, 180), Page::Geometry, 3, "upper limit of the joint",
                    limitMax[idx(k)].first, limitMax[idx(k)].second));
    }
    add(tunable(kParTolerance, 0, "Reached tolerance", "deg", Limits::positive(), Page::Status, 3,
                "every joint this close to its target counts as reached",
                DELTALAB_VALUE(motion.toleranceDeg)));
    add(tunable(kParSettleSpeed, 0, "Settled below", "deg/s", Limits::positive(), Page::Status, 3,
                "…and slower than this, for the settle time",
                DELTALAB_VALUE(motion.settleSpeedDegPerS)));
    add(tunable(kParSettleTime, 0, "Settle time", "s", Limits::between(0, 60), Page::Status, 3,
                "…for this long", DELTALAB_VALUE(motion.settleTimeS)));
    addPerJoint(kParDefaultSpeed, 2, "Default speed", "deg/s", Limits::positive(), Page::Status, 2,
                "joint speed of a move sent with speed 0 (holding 6–11)",
                DELTALAB_PER_JOINT(motion.defaultSpeedDegPerS, ));
    addPerJoint(kParAcceleration, 2, "Acceleration", "deg/s²", Limits::positive(), Page::Status, 1,
                "acceleration limit of the move profile",
                DELTALAB_PER_JOINT(motion.accelerationDegPerS2, ));
    add(parameter(kParDriveEnable, Type::Bits, 0, "Drive powered", "", Writer::Anyone,
                  Limits::between(0, 7), Page::Status, 0,
                  "bit k−1 = joint k's drive powered; an unpowered arm falls",
                  DELTALAB_VALUE(driveEnableMask)));
    add(withChoices(parameter(kParGravityEnable, Type::UInt16, 0, "Gravity", "", Writer::Anyone,
                              Limits::between(0, 1), Page::Status, 0, "gravity acts on the links",
                              DELTALAB_VALUE(gravity)),
                    "off|on"));

    // Faults: the instructor's. deltasim's flags and config file set them, and so does a write
    // on the instructor port; on the robot's port they are read-only, so that a trainee's
    // pendant cannot switch an exercise off.
    // The connection's faults, kept by the server rather than the model.
    struct TransportFault {
        std::uint16_t address;
        const char* name;
        const char* unit;
        Limits limits;
        double defaultValue;
        const char* meaning;
        const char* zeroMeans; ///< what 0 means, if it is not a number (nullptr: a number)
    };
    const TransportFault transportFaults[] = {
        {kParFaultDropAfter, "Drop the connection", "requests", Limits::between(0, 65535), 0,
         "the robot closes a connection instead of answering request N+1", "never"},
        {kParFaultDelayMs, "Reply delay", "ms", Limits::between(0, 60000), 0,
         "every reply leaves this much later", nullptr},
        {kParFaultExceptionPermille, "Exceptions", "‰", Limits::between(0, 1000), 0,
         "this share of requests is answered with an exception", "none"},
        {kParFaultExceptionCode, "Exception code", "", Limits::between(1, 255), 4,
         "the exception sent instead of an answer", nullptr},
    };
    for (const TransportFault& f : transportFaults) {
        RegisterInfo r =
            reading(T::HoldingRegisters, f.address, Type::UInt16, 1, 0, f.name, f.unit, f.meaning);
        r.writer = Writer::Instructor;
        r.limits = f.limits;
        r.defaultValue = f.defaultValue;
        r.page = Page::Faults;
        r.decimals = 0;
        add(withChoices(r, nullptr, f.zeroMeans));
    }
    add(withChoices(parameter(kParFaultStalledMotor, Type::UInt16, 0, "Stalled motor", "",
                              Writer::Instructor, Limits::between(0, 3), Page::Faults, 0,
                              "a jammed joint does not move", DELTALAB_VALUE(faults.stalledJoint)),
                    "none|joint 1 jammed|joint 2 jammed|joint 3 jammed"));
    add(withChoices(parameter(kParFaultStuckSensor, Type::UInt16, 0, "Stuck sensor", "",
                              Writer::Instructor, Limits::between(0, 2), Page::Faults, 0,
                              "the effector sensor ignores the objects on the table",
                              DELTALAB_VALUE(faults.stuckSensor)),
                    "no|stuck off|stuck on"));
    add(withChoices(parameter(kParFaultEncoderNoise, Type::Float, 0, "Encoder noise", "deg",
                              Writer::Instructor, Limits::atLeast(0), Page::Faults, 3,
                              "uniform noise ± this on every measured angle",
                              DELTALAB_VALUE(faults.encoderNoiseDeg)),
                    nullptr, "none"));
    {
        RegisterInfo r = reading(T::HoldingRegisters, kParTimeFactor, Type::Float, 1, 0,
                                 "Time factor", "× real time",
                                 "simulated seconds per real second: 1 real time, more is "
                                 "faster (deltasim --speed F or --instant)");
        r.defaultValue = 1;
        r.page = Page::Status;
        r.decimals = 4;
        r.zeroMeans = "instant (no dynamics)";
        add(r);
    }

    // ---- coils ----
    add(writableBy(withDefault(reading(T::Coils, kCoilEffector, Type::Bit, 1, 0, "effector on", "",
                                       "gripper / vacuum = RO[1]"),
                               0),
                   Writer::Student));
    add(reading(T::Coils, kCoilReached, Type::Bit, 1, 0, "position reached", "",
                "cleared by an accepted move, set when every joint has settled"));
    add(reading(T::Coils, kCoilSensor, Type::Bit, 1, 0, "effector sensor", "",
                "an object just below the effector = RI[1]"));
    add(writableBy(
        withDefault(reading(T::Coils, kCoilRobotOutputs, Type::Bit, kRobotOutputCount - 1, 0,
                            "RO[2]…RO[8]", "", "robot outputs 2–8"),
                    0),
        Writer::Student));
    add(writableBy(withDefault(reading(T::Coils, kCoilHold, Type::Bit, 1, 0, "HOLD", "",
                                       "1 stops the robot where it is and holds it; reads 1 "
                                       "until a new target is accepted (0 changes nothing)"),
                               0),
                   Writer::Anyone));
    add(writableBy(
        withDefault(reading(T::Coils, kCoilSceneReset, Type::Bit, 1, 0, "scene reset", "",
                            "1 puts every part back where the scene has it, empties "
                            "the belt, zeroes the cell's counters (input 100–103) and "
                            "ends a collision stop; reads 0"),
                    0),
        Writer::Anyone));
    add(writableBy(
        withDefault(reading(T::Coils, kCoilLocalControl, Type::Bit, 1, 0, "local control", "",
                            "1 drives the robot from its own panel: motion writes "
                            "(holding 0–13) get 02, reason 8, and only the local "
                            "target (14–19) moves it; HOLD still works; 0 ends it"),
                    0),
        Writer::Anyone));
    add(writableBy(
        withDefault(reading(T::Coils, kCoilDigitalOutputs, Type::Bit, kDigitalOutputCount, 0,
                            "DO[1]…DO[16]", "", "digital outputs"),
                    0),
        Writer::Student));

    // ---- discrete inputs ----
    add(reading(T::DiscreteInputs, kDiscreteInputs, Type::Bit, kDigitalInputCount, 0,
                "DI[1]…DI[16]", "", "digital inputs"));

    // ---- input registers ----
    const char* const angleName[] = {"θ1 actual", "θ2 actual", "θ3 actual"};
    for (int k = 0; k < 3; ++k) {
        add(reading(T::InputRegisters, at(kInputAngles, k, 2), Type::Float, 1, 0, angleName[k],
                    "deg", "measured angle (with encoder noise, if injected)"));
    }
    const char* const omegaName[] = {"ω1 actual", "ω2 actual", "ω3 actual"};
    for (int k = 0; k < 3; ++k) {
        add(reading(T::InputRegisters, at(kInputSpeeds, k, 2), Type::Float, 1, 0, omegaName[k],
                    "deg/s", "joint speed"));
    }
    const char* const axisName[] = {"x actual", "y actual", "z actual"};
    for (int k = 0; k < 3; ++k) {
        add(reading(T::InputRegisters, at(kInputPosition, k, 2), Type::Float, 1, 0, axisName[k],
                    "mm", "forward kinematics of the actual angles"));
    }
    add(reading(T::InputRegisters, kInputStatus, Type::Bits, 1, 0, "status", "",
                "bit 0 moving, 1 reached, 2 fault (following error above its limit, or a "
                "collision), 3 effector on, 4 sensor, 5 held (HOLD), 6 collision (stopped "
                "where it touched until the next accepted target), 7 local control (coil 12)"));
    add(withChoices(reading(T::InputRegisters, kInputReason, Type::UInt16, 1, 0, "refusal reason",
                            "", "why the last write was refused"),
                    "none|NaN/Inf|outside limits|unreachable|bad speed|bad override|bad "
                    "parameter|read-only|local control"));
    add(reading(T::InputRegisters, kInputCompletedSequence, Type::UInt16, 1, 0,
                "completed sequence", "", "sequence number of the last completed move"));
    add(withDefault(reading(T::InputRegisters, kInputMapVersion, Type::UInt16, 1, 0, "map version",
                            "", "version of the extension block"),
                    kMapVersion));

    // ---- input registers: the work cell ----
    const std::pair<std::uint16_t, const char*> counters[] = {
        {kInputPlaced, "parts in a bin now"},
        {kInputDropped, "parts released onto the table or the floor, lying there now"},
        {kInputMissed, "parts that fell off the belt's end"},
        {kInputCollisions, "collisions since the scene's reset"},
    };
    const char* const counterName[] = {"placed", "dropped", "missed", "collisions"};
    for (std::size_t i = 0; i < 4; ++i) {
        add(reading(T::InputRegisters, counters[i].first, Type::UInt16, 1, 0, counterName[i], "",
                    counters[i].second));
    }
    add(withChoices(reading(T::InputRegisters, kInputCollisionKind, Type::UInt16, 1, 0, "collision",
                            "", "what the last collision hit"),
                    "none|table|bin wall|bin floor|belt|floor"));
    add(reading(T::InputRegisters, kInputCollisionByPart, Type::UInt16, 1, 0, "collision by part",
                "", "1: the held part hit it, 0: the effector"));
    const char* const hitName[] = {"collision x", "collision y", "collision z"};
    for (int k = 0; k < 3; ++k) {
        add(reading(T::InputRegisters, at(kInputCollisionPoint, k, 2), Type::Float, 1, 0,
                    hitName[k], "mm", "lowest point of what hit, at the last collision"));
    }
    add(reading(T::InputRegisters, kInputPartCount, Type::UInt16, 1, 0, "parts", "",
                "parts of the scene, the belt's included (absent until they arrive)"));
    add(withChoices(reading(T::InputRegisters, kInputHeldPart, Type::UInt16, 1, 0, "held part", "",
                            "number of the part in the gripper"),
                    nullptr, "none"));
    // Names live as long as the table: one per slot and field.
    static const std::vector<std::string> slotNames = [] {
        std::vector<std::string> names;
        for (int n = 1; n <= kCellPartSlots; ++n) {
            for (const char* field : {" x", " y", " z", " state", " bin"}) {
                names.push_back("part " + std::to_string(n) + field);
            }
        }
        return names;
    }();
    for (int n = 0; n < kCellPartSlots; ++n) {
        const std::uint16_t base = at(kInputParts, n, kInputPartStride);
        for (int k = 0; k < 3; ++k) {
            add(reading(T::InputRegisters, at(base, k, 2), Type::Float, 1, 0,
                        slotNames[static_cast<std::size_t>(5 * n + k)].c_str(), "mm",
                        "centre of the part's top"));
        }
        add(withChoices(reading(T::InputRegisters, static_cast<std::uint16_t>(base + 6),
                                Type::UInt16, 1, 0,
                                slotNames[static_cast<std::size_t>(5 * n + 3)].c_str(), "",
                                "what the part is doing"),
                        "absent|waiting|held|placed|dropped|on the floor|on the belt|missed"));
        add(withChoices(reading(T::InputRegisters, static_cast<std::uint16_t>(base + 7),
                                Type::UInt16, 1, 0,
                                slotNames[static_cast<std::size_t>(5 * n + 4)].c_str(), "",
                                "placed: the number of its bin"),
                        nullptr, "none"));
    }
    return rows;
}

#undef DELTALAB_PER_JOINT
#undef DELTALAB_VALUE

const char* tableKey(Table table) {
    static constexpr EnumName<Table> kNames[] = {{Table::Coils, "coils"},
                                                 {Table::DiscreteInputs, "discrete"},
                                                 {Table::HoldingRegisters, "holding"},
                                                 {Table::InputRegisters, "input"}};
    return nameOf(table, kNames, "");
}

std::string number(double v) {
    std::ostringstream out;
    out << std::setprecision(9) << v;
    return out.str();
}

std::string typeText(const RegisterInfo& r) {
    static constexpr EnumName<Type> kNames[] = {
        {Type::Bit, "bit"}, {Type::Float, "float"}, {Type::UInt16, "uint16"}, {Type::Bits, "bits"}};
    return nameOf(r.type, kNames, "");
}

std::string accessText(Writer writer) {
    static constexpr EnumName<Writer> kNames[] = {{Writer::Nobody, "R"},
                                                  {Writer::Student, "RW (student)"},
                                                  {Writer::Instructor, "RW (instructor)"},
                                                  {Writer::Anyone, "RW"}};
    return nameOf(writer, kNames, "");
}

std::string addressText(const RegisterInfo& r) {
    const std::uint32_t last = r.end() - 1;
    return last == r.address ? std::to_string(r.address)
                             : std::to_string(r.address) + "–" + std::to_string(last);
}

std::string meaningText(const RegisterInfo& r) {
    std::string text = r.meaning;
    if (r.choices) {
        text += ": ";
        std::string c = r.choices;
        int value = 0;
        std::size_t start = 0;
        while (start <= c.size()) {
            const std::size_t bar = std::min(c.find('|', start), c.size());
            text += (value == 0 ? "" : ", ") + std::to_string(value) + " " +
                    c.substr(start, bar - start);
            start = bar + 1;
            ++value;
        }
    } else if (r.zeroMeans) {
        text += std::string("; 0 = ") + r.zeroMeans;
    }
    return text;
}

} // namespace

std::string Limits::describe() const {
    const bool lower = std::isfinite(lo);
    const bool upper = std::isfinite(hi);
    if (lower && upper) {
        return number(lo) + "–" + number(hi);
    }
    if (lower) {
        return (loOpen ? "> " : "≥ ") + number(lo);
    }
    if (upper) {
        return "≤ " + number(hi);
    }
    return "";
}

bool RegisterInfo::writable(Writer who) const {
    switch (writer) {
    case Writer::Nobody: return false;
    case Writer::Student: return who == Writer::Student;
    case Writer::Instructor: return who == Writer::Instructor;
    case Writer::Anyone: return who == Writer::Student || who == Writer::Instructor;
    }
    return false;
}

double RegisterInfo::defaultOf() const {
    return get ? get(RobotParameters{}) : defaultValue;
}

std::string RegisterInfo::label() const {
    std::string text = name;
    if (joint != 0) {
        text += ", joint " + std::to_string(joint);
    }
    return text;
}

std::string RegisterInfo::choice(int value) const {
    if (value == 0 && zeroMeans) {
        return zeroMeans;
    }
    if (!choices || value < 0) {
        return {};
    }
    const std::string c = choices;
    std::size_t start = 0;
    for (int i = 0; i < value; ++i) {
        start = c.find('|', start);
        if (start == std::string::npos) {
            return {};
        }
        ++start;
    }
    return c.substr(start, c.find('|', start) - start);
}

const std::vector<RegisterInfo>& registerTable() {
    static const std::vector<RegisterInfo> table = buildTable();
    return table;
}

namespace {

/// The rows `keep` says yes to, in the table's order.
template <typename Keep>
std::vector<const RegisterInfo*> rowsWhere(Keep keep) {
    std::vector<const RegisterInfo*> rows;
    for (const RegisterInfo& r : registerTable()) {
        if (keep(r)) {
            rows.push_back(&r);
        }
    }
    return rows;
}

} // namespace

std::vector<const RegisterInfo*> rowsOf(Table table) {
    std::vector<const RegisterInfo*> rows =
        rowsWhere([table](const RegisterInfo& r) { return r.table == table; });
    std::stable_sort(rows.begin(), rows.end(), [](const RegisterInfo* a, const RegisterInfo* b) {
        return a->address < b->address;
    });
    return rows;
}

std::vector<const RegisterInfo*> rowsOf(Page page) {
    return rowsWhere([page](const RegisterInfo& r) { return r.page == page; });
}

const RegisterInfo* find(Table table, std::uint16_t address) {
    for (const RegisterInfo& r : registerTable()) {
        if (r.table == table && r.address == address) {
            return &r;
        }
    }
    return nullptr;
}

const RegisterInfo* findCovering(Table table, std::uint16_t address) {
    for (const RegisterInfo& r : registerTable()) {
        if (r.table == table && address >= r.address && address < r.end()) {
            return &r;
        }
    }
    return nullptr;
}

bool startsFloat(Table table, std::uint16_t address) {
    const RegisterInfo* r = find(table, address);
    return r != nullptr && r->type == Type::Float;
}

std::vector<Span> spansOf(const std::vector<const RegisterInfo*>& rows, int maxGap, int maxCount) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> ranges; // [first, end)
    for (const RegisterInfo* r : rows) {
        ranges.emplace_back(r->address, r->end());
    }
    std::sort(ranges.begin(), ranges.end());
    std::vector<Span> spans;
    std::uint32_t first = 0;
    std::uint32_t end = 0;
    auto flush = [&] {
        if (end > first) {
            spans.push_back(
                {static_cast<std::uint16_t>(first), static_cast<std::uint16_t>(end - first)});
        }
    };
    for (const auto& [a, b] : ranges) {
        const bool joins = end > first && a <= end + static_cast<std::uint32_t>(maxGap) &&
                           b - first <= static_cast<std::uint32_t>(maxCount);
        if (joins) {
            end = std::max(end, b);
            continue;
        }
        flush();
        first = a;
        end = b;
    }
    flush();
    return spans;
}

Span geometrySpan() {
    const std::vector<Span> spans = spansOf(rowsOf(Page::Geometry), 0);
    return spans.size() == 1 ? spans.front() : Span{};
}

DeltaGeometry decodeGeometry(const std::uint16_t* words, std::size_t count, WordOrder order) {
    const Span span = geometrySpan();
    RobotParameters robot;
    robot.geometry = DeltaGeometry{0.0, 0.0, 0.0, 0.0, {}};
    if (count < span.count) {
        return robot.geometry;
    }
    for (const RegisterInfo* row : rowsOf(Page::Geometry)) {
        const std::size_t i = row->address - span.first;
        row->set(robot, static_cast<double>(decodeFloat(words[i], words[i + 1], order)));
    }
    return robot.geometry;
}

std::string markdownTable(Table table, std::uint32_t from, std::uint32_t to) {
    std::ostringstream out;
    out << "| address | type | name | unit | access | default | range | meaning |\n"
        << "|---|---|---|---|---|---|---|---|\n";
    for (const RegisterInfo* r : rowsOf(table)) {
        if (r->address < from || r->address >= to) {
            continue;
        }
        const double d = r->defaultOf();
        out << "| " << addressText(*r) << " | " << typeText(*r) << " | " << r->label() << " | "
            << (*r->unit ? r->unit : "–") << " | " << accessText(r->writer) << " | "
            << (std::isnan(d) ? "–" : number(d)) << " | "
            << (r->limits.describe().empty() ? "–" : r->limits.describe()) << " | "
            << meaningText(*r) << " |\n";
    }
    return out.str();
}

std::string updateGeneratedTables(const std::string& doc, std::string* error) {
    static const std::string kBegin = "<!-- register-table ";
    static const std::string kEnd = "<!-- end register-table -->";
    std::string result;
    std::size_t pos = 0;
    while (true) {
        const std::size_t begin = doc.find(kBegin, pos);
        if (begin == std::string::npos) {
            result += doc.substr(pos);
            return result;
        }
        const std::size_t lineEnd = doc.find("-->", begin);
        const std::size_t end = doc.find(kEnd, begin);
        if (lineEnd == std::string::npos || end == std::string::npos || end < lineEnd) {
            if (error) {
                *error = "a register-table marker without its end";
            }
            return doc;
        }
        std::istringstream marker(
            doc.substr(begin + kBegin.size(), lineEnd - begin - kBegin.size()));
        std::string key;
        long from = -1;
        long to = -1;
        marker >> key >> from >> to;
        Table table = Table::HoldingRegisters;
        bool known = false;
        for (Table t : {Table::Coils, Table::DiscreteInputs, Table::HoldingRegisters,
                        Table::InputRegisters}) {
            if (key == tableKey(t)) {
                table = t;
                known = true;
            }
        }
        if (!known || from < 0 || to <= from || to > 65536) {
            if (error) {
                *error = "bad register-table marker '" + key + "'";
            }
            return doc;
        }
        const std::size_t afterMarker = lineEnd + 3;
        result += doc.substr(pos, afterMarker - pos);
        result += "\n";
        result +=
            markdownTable(table, static_cast<std::uint32_t>(from), static_cast<std::uint32_t>(to));
        pos = end;
        result += doc.substr(pos, kEnd.size());
        pos += kEnd.size();
    }
}

} // namespace deltalab::core::regs
