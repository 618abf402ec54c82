#include <algorithm>
#include <cmath>
#include <cstddef>

#include <deltalab/core/register_table.h>
#include <deltalab/sim/robot_registers.h>

namespace deltalab::sim {

namespace regs = core::regs;
using modbus::ExceptionCode;
using regs::RejectReason;

namespace {

constexpr std::size_t kParamCount = regs::kHoldParametersEnd - regs::kHoldParameters;

std::size_t idx(int i) {
    return static_cast<std::size_t>(i);
}

void putFloat(std::uint16_t* out, double value, regs::WordOrder order) {
    const auto words = regs::encodeFloat(static_cast<float>(value), order);
    out[0] = words[0];
    out[1] = words[1];
}

std::uint16_t toU16(double v) {
    if (!(v > 0)) {
        return 0;
    }
    return v >= 65535.0 ? 65535 : static_cast<std::uint16_t>(std::lround(v));
}

bool inRange(std::uint16_t address, std::size_t count, unsigned begin, unsigned end) {
    return address >= begin && address + count <= end;
}

/// `count` words of `image` from its word `first` (the request's address less the image's
/// base), into `out`; the caller has checked the span.
template <std::size_t N>
ExceptionCode servedFrom(const std::array<std::uint16_t, N>& image, std::size_t first,
                         std::uint16_t count, std::vector<std::uint16_t>* out) {
    out->assign(image.begin() + static_cast<std::ptrdiff_t>(first),
                image.begin() + static_cast<std::ptrdiff_t>(first + count));
    return ExceptionCode::None;
}

/// Three floats from `words` (θ1..θ3 of a target, v1..v3 of the speed limits).
std::array<double, 3> floatsAt(const std::uint16_t* words, regs::WordOrder order) {
    std::array<double, 3> out{};
    for (std::size_t k = 0; k < 3; ++k) {
        out[k] = static_cast<double>(regs::decodeFloat(words[2 * k], words[2 * k + 1], order));
    }
    return out;
}

} // namespace

RobotRegisters::RobotRegisters(const RobotParameters& parameters, regs::WordOrder order)
    : m_model(parameters)
    , m_order(order) {
    const std::array<double, 3> target = m_model.targetDeg();
    for (int k = 0; k < 3; ++k) {
        putFloat(&m_commands[regs::kHoldTarget + idx(2 * k)], target[idx(k)], m_order);
        putFloat(&m_commands[regs::kHoldLocalTarget + idx(2 * k)], target[idx(k)], m_order);
    }
    m_commands[regs::kHoldOverride] = static_cast<std::uint16_t>(m_model.overridePercent());
}

void RobotRegisters::setTransportInfo(const TransportFaults& faults, double timeFactor) {
    m_transport = faults;
    m_timeFactor = timeFactor;
}

ExceptionCode RobotRegisters::reject(RejectReason reason, ExceptionCode code) {
    m_lastReject = reason;
    return code;
}

ExceptionCode RobotRegisters::readCoils(std::uint16_t address, std::uint16_t count,
                                        std::vector<bool>* out) {
    if (!inRange(address, count, 0, regs::kCoilCount)) {
        return ExceptionCode::IllegalDataAddress;
    }
    out->assign(count, false);
    for (unsigned i = 0; i < count; ++i) {
        const unsigned a = address + i;

        bool v = false;
        if (a == regs::kCoilEffector) {
            v = m_model.effectorOn();
        } else if (a == regs::kCoilReached) {
            v = m_model.reached();
        } else if (a == regs::kCoilSensor) {
            v = m_model.sensor();
        } else if (a == regs::kCoilHold) {
            v = m_model.held();
        } else if (a == regs::kCoilLocalControl) {
            v = m_localControl;
        } else if (a >= regs::kCoilRobotOutputs &&
                   a < regs::kCoilRobotOutputs + regs::kRobotOutputCount - 1u) {
            v = m_model.robotOutput(static_cast<int>(a - regs::kCoilRobotOutputs) + 2);
        } else if (a >= regs::kCoilDigitalOutputs &&
                   a < regs::kCoilDigitalOutputs + regs::kDigitalOutputCount) {
            v = m_model.digitalOutput(static_cast<int>(a - regs::kCoilDigitalOutputs) + 1);
        }
        (*out)[i] = v;
    }
    return ExceptionCode::None;
}

ExceptionCode RobotRegisters::readDiscreteInputs(std::uint16_t address, std::uint16_t count,
                                                 std::vector<bool>* out) {
    if (!inRange(address, count, regs::kDiscreteInputs,
                 regs::kDiscreteInputs + regs::kDigitalInputCount)) {
        return ExceptionCode::IllegalDataAddress;
    }
    out->assign(count, false);
    for (std::size_t i = 0; i < count; ++i) {
        (*out)[i] = m_model.digitalInput(static_cast<int>(address + i - regs::kDiscreteInputs) + 1);
    }
    return ExceptionCode::None;
}

double RobotRegisters::serverValue(std::uint16_t address) const {
    switch (address) {
    case regs::kParFaultDropAfter: return m_transport.dropAfterRequests;
    case regs::kParFaultDelayMs: return m_transport.replyDelayMs;
    case regs::kParFaultExceptionPermille: return m_transport.exceptionFraction * 1000.0;
    case regs::kParFaultExceptionCode: return m_transport.exceptionCode;
    case regs::kParTimeFactor: return m_timeFactor;
    default: return 0;
    }
}

std::array<std::uint16_t, kParamCount> RobotRegisters::parameterImage() const {
    std::array<std::uint16_t, kParamCount> image{};
    const RobotParameters& p = m_model.parameters();
    for (const regs::RegisterInfo* f : regs::rowsOf(regs::Table::HoldingRegisters)) {
        if (f->address < regs::kHoldParameters || f->end() > regs::kHoldParametersEnd) {
            continue;
        }
        const double v = f->get ? f->get(p) : serverValue(f->address);
        std::uint16_t* at = &image[f->address - regs::kHoldParameters];
        if (f->type == regs::Type::Float) {
            putFloat(at, v, m_order);
        } else {
            *at = toU16(v);
        }
    }
    return image;
}

ExceptionCode RobotRegisters::readHoldingRegisters(std::uint16_t address, std::uint16_t count,
                                                   std::vector<std::uint16_t>* out) {
    if (inRange(address, count, 0, regs::kHoldCommandsEnd)) {
        return servedFrom(m_commands, address, count, out);
    }
    if (inRange(address, count, regs::kHoldParameters, regs::kHoldParametersEnd)) {
        return servedFrom(parameterImage(), address - regs::kHoldParameters, count, out);
    }
    return ExceptionCode::IllegalDataAddress;
}

ExceptionCode RobotRegisters::readInputRegisters(std::uint16_t address, std::uint16_t count,
                                                 std::vector<std::uint16_t>* out) {
    if (inRange(address, count, regs::kInputCell, regs::kInputCellEnd)) {
        return servedFrom(cellImage(), address - regs::kInputCell, count, out);
    }
    if (!inRange(address, count, 0, regs::kInputCount)) {
        return ExceptionCode::IllegalDataAddress;
    }
    std::array<std::uint16_t, regs::kInputCount> image{};
    const std::array<double, 3> angles = m_model.anglesDeg();
    const std::array<double, 3> speeds = m_model.speedsDegPerS();
    const core::Position& xyz = m_model.position();
    for (int k = 0; k < 3; ++k) {
        putFloat(&image[regs::kInputAngles + idx(2 * k)], angles[idx(k)], m_order);
        putFloat(&image[regs::kInputSpeeds + idx(2 * k)], speeds[idx(k)], m_order);
        putFloat(&image[regs::kInputPosition + idx(2 * k)], xyz[k], m_order);
    }
    image[regs::kInputStatus] = static_cast<std::uint16_t>(
        m_model.statusBits() | (m_localControl ? unsigned{regs::kStatusLocalControl} : 0u));
    image[regs::kInputReason] = static_cast<std::uint16_t>(m_lastReject);
    image[regs::kInputCompletedSequence] = m_model.completedSequence();
    image[regs::kInputMapVersion] = regs::kMapVersion;
    out->assign(image.begin() + address, image.begin() + address + count);
    return ExceptionCode::None;
}

ExceptionCode RobotRegisters::checkWriter(regs::Writer who, regs::Table table,
                                          std::uint16_t address, std::size_t count) {
    const unsigned end = address + static_cast<unsigned>(count);
    for (unsigned a = address; a < end; ++a) {
        const regs::RegisterInfo* row = regs::findCovering(table, static_cast<std::uint16_t>(a));
        if (row == nullptr) {
            return ExceptionCode::IllegalDataAddress; // a gap in the map
        }
        if (!row->writable(who)) {
            return reject(RejectReason::ReadOnly, ExceptionCode::IllegalDataAddress);
        }
        // Refused like a row the writer may not write, with the reason of its own.
        if (const RejectReason why = localControlRefusal(table, a); why != RejectReason::None) {
            return reject(why, ExceptionCode::IllegalDataAddress);
        }
    }
    return ExceptionCode::None;
}

RejectReason RobotRegisters::localControlRefusal(regs::Table table, unsigned address) const {
    if (table != regs::Table::HoldingRegisters) {
        return RejectReason::None;
    }
    if (address < regs::kHoldMoveBlockCount) {
        return m_localControl ? RejectReason::LocalControl : RejectReason::None;
    }
    if (address >= regs::kHoldLocalTarget && address < regs::kHoldCommandsEnd) {
        return m_localControl ? RejectReason::None : RejectReason::ReadOnly;
    }
    return RejectReason::None;
}

void RobotRegisters::setLocalControl(bool on) {
    if (on && !m_localControl) {
        // The panel starts from the target the robot has.
        const std::array<double, 3> target = m_model.targetDeg();
        for (int k = 0; k < 3; ++k) {
            putFloat(&m_commands[regs::kHoldLocalTarget + idx(2 * k)], target[idx(k)], m_order);
        }
    }
    m_localControl = on;
}

std::array<std::uint16_t, regs::kInputCellEnd - regs::kInputCell>
RobotRegisters::cellImage() const {
    std::array<std::uint16_t, regs::kInputCellEnd - regs::kInputCell> image{};
    auto at = [&image](unsigned address) { return &image[address - regs::kInputCell]; };
    const Cell& cell = m_model.cell();
    *at(regs::kInputPlaced) = toU16(cell.placed());
    *at(regs::kInputDropped) = toU16(cell.dropped());
    *at(regs::kInputMissed) = toU16(cell.missed());
    *at(regs::kInputCollisions) = toU16(cell.collisions());
    const Contact& hit = cell.lastCollision();
    *at(regs::kInputCollisionKind) = static_cast<std::uint16_t>(hit.kind);
    *at(regs::kInputCollisionByPart) = hit.byPart ? 1 : 0;
    for (int k = 0; k < 3; ++k) {
        putFloat(at(regs::kInputCollisionPoint + 2u * static_cast<unsigned>(k)), hit.where[k],
                 m_order);
    }
    *at(regs::kInputPartCount) = toU16(static_cast<double>(cell.parts().size()));
    *at(regs::kInputHeldPart) = toU16(cell.held() + 1);
    for (std::size_t n = 0; n < regs::kCellPartSlots && n < cell.parts().size(); ++n) {
        const Part& part = cell.parts()[n];
        const unsigned base = regs::kInputParts + regs::kInputPartStride * static_cast<unsigned>(n);
        for (int k = 0; k < 3; ++k) {
            putFloat(at(base + 2u * static_cast<unsigned>(k)), part.top[k], m_order);
        }
        *at(base + 6) = static_cast<std::uint16_t>(part.state);
        *at(base + 7) = part.state == PartState::Placed ? toU16(part.bin + 1) : 0;
    }
    return image;
}

ExceptionCode RobotRegisters::writeCoils(std::uint16_t address, const std::vector<bool>& values) {
    return writeCoils(regs::Writer::Student, address, values);
}

ExceptionCode RobotRegisters::writeCoils(regs::Writer who, std::uint16_t address,
                                         const std::vector<bool>& values) {
    if (!inRange(address, values.size(), 0, regs::kCoilCount)) {
        return ExceptionCode::IllegalDataAddress;
    }
    const ExceptionCode refused = checkWriter(who, regs::Table::Coils, address, values.size());
    if (refused != ExceptionCode::None) {
        return refused;
    }
    const unsigned end = address + static_cast<unsigned>(values.size());
    for (unsigned a = address; a < end; ++a) {
        const bool v = values[a - address];
        if (a == regs::kCoilEffector) {
            m_model.setRobotOutput(1, v);
        } else if (a == regs::kCoilHold) {
            if (v) { // 0 changes nothing: only a new target ends a hold
                m_model.hold();
            }
        } else if (a == regs::kCoilSceneReset) {
            if (v) {
                m_model.resetScene();
            }
        } else if (a == regs::kCoilLocalControl) {
            setLocalControl(v);
        } else if (a < regs::kCoilDigitalOutputs) {
            m_model.setRobotOutput(static_cast<int>(a - regs::kCoilRobotOutputs) + 2, v);
        } else {
            m_model.setDigitalOutput(static_cast<int>(a - regs::kCoilDigitalOutputs) + 1, v);
        }
    }
    return ExceptionCode::None;
}

ExceptionCode RobotRegisters::writeHoldingRegisters(std::uint16_t address,
                                                    const std::vector<std::uint16_t>& values) {
    return writeHoldingRegisters(regs::Writer::Student, address, values);
}

ExceptionCode RobotRegisters::writeHoldingRegisters(regs::Writer who, std::uint16_t address,
                                                    const std::vector<std::uint16_t>& values) {
    if (inRange(address, values.size(), 0, regs::kHoldMoveBlockCount)) {
        return writeMoveBlock(who, address, values);
    }
    if (inRange(address, values.size(), regs::kHoldLocalTarget, regs::kHoldCommandsEnd)) {
        return writeLocalTarget(who, address, values);
    }
    if (inRange(address, values.size(), regs::kHoldParameters, regs::kHoldParametersEnd)) {
        return writeParameters(who, address, values);
    }
    return ExceptionCode::IllegalDataAddress;
}

ExceptionCode RobotRegisters::commandsAfter(regs::Writer who, std::uint16_t address,
                                            const std::vector<std::uint16_t>& values,
                                            unsigned floatEnd, Commands* image) {
    const unsigned begin = address;
    const unsigned end = address + static_cast<unsigned>(values.size());
    if ((begin < floatEnd && begin % 2 != 0) || (end < floatEnd && end % 2 != 0)) {
        return ExceptionCode::IllegalDataAddress;
    }
    const ExceptionCode refused =
        checkWriter(who, regs::Table::HoldingRegisters, address, values.size());
    if (refused != ExceptionCode::None) {
        return refused;
    }
    *image = m_commands;
    std::copy(values.begin(), values.end(), image->begin() + static_cast<std::ptrdiff_t>(begin));
    return ExceptionCode::None;
}

ExceptionCode RobotRegisters::writeMoveBlock(regs::Writer who, std::uint16_t address,
                                             const std::vector<std::uint16_t>& values) {
    const unsigned begin = address;
    const unsigned end = address + static_cast<unsigned>(values.size());
    Commands image{};
    // Floats live at 0–11: a write must not cut one in half.
    if (const ExceptionCode refused =
            commandsAfter(who, address, values, regs::kHoldSequence, &image);
        refused != ExceptionCode::None) {
        return refused;
    }
    auto touches = [&](unsigned from, unsigned to) { return begin < to && end > from; };
    const std::array<double, 3> target = floatsAt(&image[regs::kHoldTarget], m_order);
    const std::array<double, 3> speeds = floatsAt(&image[regs::kHoldSpeed], m_order);
    const bool moves = touches(regs::kHoldTarget, regs::kHoldTarget + regs::kHoldTargetCount);
    if (moves) {
        const RejectReason why = m_model.checkTarget(target);
        if (why != RejectReason::None) {
            return reject(why, ExceptionCode::IllegalDataValue);
        }
    }
    if (touches(regs::kHoldSpeed, regs::kHoldSpeed + 6)) {
        for (double v : speeds) {
            if (!std::isfinite(v) || v < 0) {
                return reject(RejectReason::BadSpeed, ExceptionCode::IllegalDataValue);
            }
        }
    }
    const std::uint16_t override = image[regs::kHoldOverride];
    if (touches(regs::kHoldOverride, regs::kHoldOverride + 1) && (override < 1 || override > 100)) {
        return reject(RejectReason::BadOverride, ExceptionCode::IllegalDataValue);
    }
    m_commands = image;
    m_model.setSpeedLimits(speeds);
    m_model.setOverride(override);
    if (moves) {
        m_model.setTarget(target, image[regs::kHoldSequence]);
        ++m_acceptedMoves;
    }
    return ExceptionCode::None;
}

ExceptionCode RobotRegisters::writeLocalTarget(regs::Writer who, std::uint16_t address,
                                               const std::vector<std::uint16_t>& values) {
    Commands image{};
    // Floats only: none may be cut in half.
    if (const ExceptionCode refused =
            commandsAfter(who, address, values, regs::kHoldCommandsEnd, &image);
        refused != ExceptionCode::None) {
        return refused;
    }
    const std::array<double, 3> target = floatsAt(&image[regs::kHoldLocalTarget], m_order);
    const RejectReason why = m_model.checkTarget(target);
    if (why != RejectReason::None) {
        return reject(why, ExceptionCode::IllegalDataValue);
    }
    // Holding 0–5 say what the robot is moving to, whoever sent it.
    std::copy_n(&image[regs::kHoldLocalTarget], regs::kHoldTargetCount, &image[regs::kHoldTarget]);
    m_commands = image;
    m_model.setTarget(target, image[regs::kHoldSequence]);
    ++m_acceptedMoves;
    return ExceptionCode::None;
}

ParameterCheck
RobotRegisters::setValues(regs::Writer who,
                          const std::vector<std::pair<std::uint16_t, double>>& values) {
    RobotParameters p = m_model.parameters();
    for (const auto& [address, value] : values) {
        const regs::RegisterInfo* f = regs::find(regs::Table::HoldingRegisters, address);
        ParameterCheck refused;
        refused.address = address;
        if (f == nullptr || !f->set) {
            refused.error = ParameterError::NotAParameter;
            return refused;
        }
        refused.row = f;
        refused.value = value;
        if (!f->writable(who)) {
            refused.error = ParameterError::NotWritable;
            return refused;
        }
        if (!std::isfinite(value) || !f->limits.contains(value)) {
            refused.error = ParameterError::ValueRefused;
            return refused;
        }
        f->set(p, value);
    }
    return m_model.setParameters(p);
}

void RobotRegisters::setServerValue(TransportFaults* faults, std::uint16_t address, double value) {
    switch (address) {
    case regs::kParFaultDropAfter: faults->dropAfterRequests = toU16(value); break;
    case regs::kParFaultDelayMs: faults->replyDelayMs = toU16(value); break;
    case regs::kParFaultExceptionPermille: faults->exceptionFraction = value / 1000.0; break;
    case regs::kParFaultExceptionCode:
        faults->exceptionCode = static_cast<std::uint8_t>(toU16(value));
        break;
    default: break;
    }
}

ExceptionCode RobotRegisters::writeParameters(regs::Writer who, std::uint16_t address,
                                              const std::vector<std::uint16_t>& values) {
    const unsigned begin = address;
    const unsigned end = address + static_cast<unsigned>(values.size());
    auto image = parameterImage();
    // Every register written must belong to a row this connection may write (the register
    // table says who may), and floats must be whole.
    std::vector<const regs::RegisterInfo*> touched;
    for (unsigned a = begin; a < end;) {
        const regs::RegisterInfo* f =
            regs::find(regs::Table::HoldingRegisters, static_cast<std::uint16_t>(a));
        if (f == nullptr) {
            const regs::RegisterInfo* half =
                regs::findCovering(regs::Table::HoldingRegisters, static_cast<std::uint16_t>(a));
            if (half != nullptr && !half->writable(who)) {
                return reject(RejectReason::ReadOnly, ExceptionCode::IllegalDataAddress);
            }
            return ExceptionCode::IllegalDataAddress; // reserved, or the second half of a float
        }
        // A row is stored in RobotParameters (set) or, for the transport faults, by us.
        if (!f->writable(who)) {
            return reject(RejectReason::ReadOnly, ExceptionCode::IllegalDataAddress);
        }
        const unsigned width = f->width();
        if (a + width > end) {
            return ExceptionCode::IllegalDataAddress;
        }
        touched.push_back(f);
        a += width;
    }
    for (unsigned a = begin; a < end; ++a) {
        image[a - regs::kHoldParameters] = values[a - begin];
    }
    RobotParameters p = m_model.parameters();
    TransportFaults transport = m_transport;
    for (const regs::RegisterInfo* f : touched) {
        const std::uint16_t* at = &image[f->address - regs::kHoldParameters];
        const double v = f->type == regs::Type::Float
                             ? static_cast<double>(regs::decodeFloat(at[0], at[1], m_order))
                             : at[0];
        if (!std::isfinite(v) || !f->limits.contains(v)) {
            return reject(RejectReason::BadParameter, ExceptionCode::IllegalDataValue);
        }
        if (f->set) {
            f->set(p, v);
        } else {
            setServerValue(&transport, f->address, v);
        }
    }
    if (!m_model.setParameters(p).ok()) {
        return reject(RejectReason::BadParameter, ExceptionCode::IllegalDataValue);
    }
    m_transport = transport;
    return ExceptionCode::None;
}

} // namespace deltalab::sim
