#pragma once

/// The Modbus TCP protocol engine of the virtual robot, pure C++17 (no Qt, no sockets), so it
/// is unit-tested and fuzzed as bytes in → bytes out.
///
/// - scanFrame() looks at the start of a connection's byte stream and says whether it holds a
///   complete MBAP frame, needs more bytes, or is garbage (protocol id ≠ 0, length outside
///   2…254): garbage means the connection must be closed, since the stream cannot be
///   resynchronised.
/// - answerFrame() answers one complete frame against a DataModel (FC 01, 02, 03, 04, 05, 06,
///   15, 16, 23; every other function code → exception 01). With Access::ReadOnly (an
///   observer's connection) the writing function codes 05, 06, 15, 16 and 23 are answered with
///   exception 01 too, before the model is asked anything.
/// - Session strings both together for one connection (tests and the fuzzer use it; the
///   server uses the two steps directly so that it can inject faults between them).

#include <cstddef>
#include <cstdint>
#include <vector>

namespace deltalab::sim::modbus {

constexpr std::size_t kMbapHeaderSize = 7; ///< transaction, protocol, length, unit id
constexpr std::size_t kMaxPduSize = 253;   ///< function code + data
constexpr std::size_t kMaxAduSize = kMbapHeaderSize - 1 + 1 + kMaxPduSize; ///< 260
/// Valid values of the MBAP length field (unit id + PDU).
constexpr std::uint16_t kMinMbapLength = 2;
constexpr std::uint16_t kMaxMbapLength = 1 + kMaxPduSize; // 254

enum class FunctionCode : std::uint8_t {
    ReadCoils = 0x01,
    ReadDiscreteInputs = 0x02,
    ReadHoldingRegisters = 0x03,
    ReadInputRegisters = 0x04,
    WriteSingleCoil = 0x05,
    WriteSingleRegister = 0x06,
    WriteMultipleCoils = 0x0F,
    WriteMultipleRegisters = 0x10,
    ReadWriteMultipleRegisters = 0x17,
};

enum class ExceptionCode : std::uint8_t {
    None = 0x00,
    IllegalFunction = 0x01,
    IllegalDataAddress = 0x02,
    IllegalDataValue = 0x03,
    ServerDeviceFailure = 0x04,
    ServerDeviceBusy = 0x06,
    GatewayTargetFailed = 0x0B, ///< answered for a unit id this server does not serve
};

/// What a server holds. Implementations validate the whole request before changing anything:
/// a refused write leaves every value as it was. Counts are within the Modbus limits when
/// called (the engine checks them).
class DataModel {
public:
    virtual ~DataModel() = default;
    virtual ExceptionCode readCoils(std::uint16_t address, std::uint16_t count,
                                    std::vector<bool>* out) = 0;
    virtual ExceptionCode readDiscreteInputs(std::uint16_t address, std::uint16_t count,
                                             std::vector<bool>* out) = 0;
    virtual ExceptionCode readHoldingRegisters(std::uint16_t address, std::uint16_t count,
                                               std::vector<std::uint16_t>* out) = 0;
    virtual ExceptionCode readInputRegisters(std::uint16_t address, std::uint16_t count,
                                             std::vector<std::uint16_t>* out) = 0;
    virtual ExceptionCode writeCoils(std::uint16_t address, const std::vector<bool>& values) = 0;
    virtual ExceptionCode writeHoldingRegisters(std::uint16_t address,
                                                const std::vector<std::uint16_t>& values) = 0;
};

/// What a connection may do. A read-only connection (deltasim's observer port) reads every
/// table; every function code that writes — 05, 06, 15, 16, and 23 as a whole, though half of
/// it reads — gets exception 01 (illegal function) and changes nothing.
enum class Access : std::uint8_t { ReadWrite, ReadOnly };

/// True for the function codes that write (05, 06, 15, 16, 23).
bool writesData(std::uint8_t functionCode);

/// Why a byte stream cannot be read as Modbus TCP.
enum class FrameError : std::uint8_t {
    None,
    BadProtocolId, ///< MBAP protocol id ≠ 0
    BadLength,     ///< MBAP length outside 2…254
};

const char* toString(FrameError error);

struct FrameScan {
    enum class Status : std::uint8_t { Complete, Incomplete, Invalid };
    Status status = Status::Incomplete;
    std::size_t size = 0; ///< bytes of the complete frame at the start of the buffer
    FrameError error = FrameError::None;
};

/// Looks at the first bytes of `data`. A header is judged as soon as its 6 first bytes are
/// there, so garbage is refused without waiting for a body that may never come.
FrameScan scanFrame(const std::uint8_t* data, std::size_t size);

/// Unit ids a server answers: its own, and 0 and 255 (the TCP "don't care" values).
bool servesUnit(std::uint8_t requested, std::uint8_t own);

/// The response ADU to one complete frame of `size` bytes (as scanFrame() delimited it).
/// Frames for another unit get exception 0x0B, so a client never waits for a silent server.
std::vector<std::uint8_t> answerFrame(DataModel& model, std::uint8_t unitId,
                                      const std::uint8_t* frame, std::size_t size,
                                      Access access = Access::ReadWrite);

/// The response ADU that answers `frame` with exception `code` (for injected faults).
std::vector<std::uint8_t> exceptionReply(const std::uint8_t* frame, std::size_t size,
                                         ExceptionCode code);

/// The response PDU (function code + data) to one request PDU.
std::vector<std::uint8_t> answerPdu(DataModel& model, const std::uint8_t* pdu, std::size_t size,
                                    Access access = Access::ReadWrite);

/// One connection's byte stream: feed it bytes, get the replies out.
class Session {
public:
    struct Output {
        std::vector<std::uint8_t> replies; ///< response ADUs, back to back, in request order
        std::size_t requests = 0;          ///< complete frames answered by this feed
        bool close = false;                ///< garbage seen: close the connection
        FrameError error = FrameError::None;
    };

    Session(DataModel& model, std::uint8_t unitId, Access access = Access::ReadWrite)
        : m_model(model)
        , m_unitId(unitId)
        , m_access(access) {}

    Output feed(const std::uint8_t* data, std::size_t size);
    /// Bytes of an incomplete frame waiting for the rest.
    std::size_t pendingBytes() const { return m_buffer.size(); }

private:
    DataModel& m_model;
    std::uint8_t m_unitId;
    Access m_access;
    std::vector<std::uint8_t> m_buffer;
    bool m_closed = false;
};

} // namespace deltalab::sim::modbus
