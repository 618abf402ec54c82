#pragma once

/// The register map (core/register_table.h: one row per register; docs/register-map.md is
/// generated from it) laid over a RobotModel: a modbus::DataModel the protocol engine serves.
/// The virtual robot's parameters are served through the table's rows; who may write a row is
/// the row's writer. Pure C++17, no Qt.
///
/// Who writes: the DataModel functions write as a Student (the robot's port); the overloads
/// with a Writer, and the view instructorView() returns (deltasim's instructor port), write with
/// that writer's rights. A row the writer may not write (core::regs::RegisterInfo::writable) is
/// refused with exception 02 and reason ReadOnly, as a read-only one is.
///
/// Writes are all-or-nothing: the request's registers are decoded into a copy, checked, and
/// only then applied; a refused write changes nothing except input register 19 (the reason).
/// A write that touches the target (holding 0–5) is one move command: it is checked whole
/// (NaN/Inf, limits, reachability) and, when accepted, clears "reached" before the reply.
///
/// Local control (coil 12): while it is on, the robot is driven from its own panel. A write to
/// the move block (holding 0–13) is refused as a row the writer may not write is — exception 02
/// — with reason LocalControl, and the local target (holding 14–19), read-only otherwise, is
/// the one move command: checked and applied like 0–5, which then show it as the target the
/// robot holds. HOLD and everything else stay as they are.
///
/// Owned by one thread (the server's); no locks.

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <deltalab/core/register_map.h>
#include <deltalab/core/register_table.h>
#include <deltalab/sim/modbus_protocol.h>
#include <deltalab/sim/robot_model.h>

namespace deltalab::sim {

/// The transport's fault settings, shown read-only in holding 190–195.
struct TransportFaults {
    std::uint16_t dropAfterRequests = 0; ///< close a connection instead of answering request N+1
    std::uint16_t replyDelayMs = 0;      ///< every reply leaves this much later [ms]
    double exceptionFraction = 0;        ///< this fraction of requests (0–1) gets…
    std::uint8_t exceptionCode = 0x04;   ///< …this exception instead of an answer
    std::uint64_t seed = 0x5eed;         ///< which requests: deterministic for a seed
};

class RobotRegisters final : public modbus::DataModel {
public:
    explicit RobotRegisters(const RobotParameters& parameters = {},
                            core::regs::WordOrder order = core::regs::WordOrder::ABCD);
    /// Not copied: instructorView() refers to this object.
    RobotRegisters(const RobotRegisters&) = delete;
    RobotRegisters& operator=(const RobotRegisters&) = delete;

    RobotModel& model() { return m_model; }
    const RobotModel& model() const { return m_model; }

    /// What holding 190–195 and 200 show.
    void setTransportInfo(const TransportFaults& faults, double timeFactor);
    /// The transport faults as set at the start or written since on the instructor port; the
    /// server applies them to its connections.
    const TransportFaults& transportFaults() const { return m_transport; }

    /// Sets parameters by holding-register address with `who`'s rights, as a write would but
    /// from values instead of registers (the embedded robot's own panel: the instructor's model
    /// faults, which Modbus cannot change). All or nothing: ok() when every value was taken,
    /// else why not (NotAParameter, NotWritable, ValueRefused for the first value refused, or
    /// validateParameters()'s reason for the whole), and nothing changed.
    ParameterCheck setValues(core::regs::Writer who,
                             const std::vector<std::pair<std::uint16_t, double>>& values);

    core::regs::RejectReason lastReject() const { return m_lastReject; }
    /// Local control is on (coil 12): only the local target moves the robot.
    bool localControl() const { return m_localControl; }
    /// Number of move commands accepted so far.
    std::uint64_t acceptedMoves() const { return m_acceptedMoves; }

    modbus::ExceptionCode readCoils(std::uint16_t address, std::uint16_t count,
                                    std::vector<bool>* out) override;
    modbus::ExceptionCode readDiscreteInputs(std::uint16_t address, std::uint16_t count,
                                             std::vector<bool>* out) override;
    modbus::ExceptionCode readHoldingRegisters(std::uint16_t address, std::uint16_t count,
                                               std::vector<std::uint16_t>* out) override;
    modbus::ExceptionCode readInputRegisters(std::uint16_t address, std::uint16_t count,
                                             std::vector<std::uint16_t>* out) override;
    modbus::ExceptionCode writeCoils(std::uint16_t address,
                                     const std::vector<bool>& values) override;
    modbus::ExceptionCode writeHoldingRegisters(std::uint16_t address,
                                                const std::vector<std::uint16_t>& values) override;

    modbus::ExceptionCode writeCoils(core::regs::Writer who, std::uint16_t address,
                                     const std::vector<bool>& values);
    modbus::ExceptionCode writeHoldingRegisters(core::regs::Writer who, std::uint16_t address,
                                                const std::vector<std::uint16_t>& values);
    /// These registers as the instructor port serves them: the same reads, writes with the
    /// instructor's rights.
    modbus::DataModel& instructorView() { return m_instructorView; }

private:
    /// Reads through to the registers, writes with a writer's rights.
    class WriterView final : public modbus::DataModel {
    public:
        WriterView(RobotRegisters& registers, core::regs::Writer who)
            : m_registers(registers)
            , m_who(who) {}
        modbus::ExceptionCode readCoils(std::uint16_t address, std::uint16_t count,
                                        std::vector<bool>* out) override {
            return m_registers.readCoils(address, count, out);
        }
        modbus::ExceptionCode readDiscreteInputs(std::uint16_t address, std::uint16_t count,
                                                 std::vector<bool>* out) override {
            return m_registers.readDiscreteInputs(address, count, out);
        }
        modbus::ExceptionCode readHoldingRegisters(std::uint16_t address, std::uint16_t count,
                                                   std::vector<std::uint16_t>* out) override {
            return m_registers.readHoldingRegisters(address, count, out);
        }
        modbus::ExceptionCode readInputRegisters(std::uint16_t address, std::uint16_t count,
                                                 std::vector<std::uint16_t>* out) override {
            return m_registers.readInputRegisters(address, count, out);
        }
        modbus::ExceptionCode writeCoils(std::uint16_t address,
                                         const std::vector<bool>& values) override {
            return m_registers.writeCoils(m_who, address, values);
        }
        modbus::ExceptionCode
        writeHoldingRegisters(std::uint16_t address,
                              const std::vector<std::uint16_t>& values) override {
            return m_registers.writeHoldingRegisters(m_who, address, values);
        }

    private:
        RobotRegisters& m_registers;
        core::regs::Writer m_who;
    };

    modbus::ExceptionCode reject(core::regs::RejectReason reason, modbus::ExceptionCode code);
    /// Refuses (02, ReadOnly) a write of `count` items from `address` of `table` that touches
    /// a row `who` may not write; 02 alone for an address no row has.
    modbus::ExceptionCode checkWriter(core::regs::Writer who, core::regs::Table table,
                                      std::uint16_t address, std::size_t count);
    /// Why a write of `address` of `table`, a row `who` may write, is refused because of local
    /// control (the move block while it is on, the local target while it is off), or None.
    core::regs::RejectReason localControlRefusal(core::regs::Table table, unsigned address) const;
    /// Holding 0–19: the move block and the local target.
    using Commands = std::array<std::uint16_t, core::regs::kHoldCommandsEnd>;
    /// The commands as a write of `values` at `address` by `who` would leave them, in `*image`;
    /// or the exception when `who` may not write them (checkWriter()) or the write cuts a
    /// float below `floatEnd` in half.
    modbus::ExceptionCode commandsAfter(core::regs::Writer who, std::uint16_t address,
                                        const std::vector<std::uint16_t>& values, unsigned floatEnd,
                                        Commands* image);
    modbus::ExceptionCode writeMoveBlock(core::regs::Writer who, std::uint16_t address,
                                         const std::vector<std::uint16_t>& values);
    /// Holding 14–19 while local control is on: one move, checked whole like 0–5.
    modbus::ExceptionCode writeLocalTarget(core::regs::Writer who, std::uint16_t address,
                                           const std::vector<std::uint16_t>& values);
    void setLocalControl(bool on);
    modbus::ExceptionCode writeParameters(core::regs::Writer who, std::uint16_t address,
                                          const std::vector<std::uint16_t>& values);
    std::array<std::uint16_t, core::regs::kHoldParametersEnd - core::regs::kHoldParameters>
    parameterImage() const;
    /// Input registers kInputCell… (the work cell's counters, last collision and parts).
    std::array<std::uint16_t, core::regs::kInputCellEnd - core::regs::kInputCell> cellImage() const;
    /// A parameter register the server holds outside RobotParameters (transport faults, time
    /// factor), by address.
    double serverValue(std::uint16_t address) const;
    /// Sets one of those in `faults` (only the transport faults are writable).
    static void setServerValue(TransportFaults* faults, std::uint16_t address, double value);

    RobotModel m_model;
    core::regs::WordOrder m_order;
    /// Holding 0–19 as last accepted: the move block and the local target.
    Commands m_commands{};
    bool m_localControl = false;
    TransportFaults m_transport;
    double m_timeFactor = 1.0;
    core::regs::RejectReason m_lastReject = core::regs::RejectReason::None;
    std::uint64_t m_acceptedMoves = 0;
    WriterView m_instructorView{*this, core::regs::Writer::Instructor};
};

} // namespace deltalab::sim
