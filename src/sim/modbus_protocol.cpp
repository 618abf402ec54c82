#include <algorithm>

#include <deltalab/core/enum_names.h>
#include <deltalab/sim/modbus_protocol.h>

namespace deltalab::sim::modbus {

namespace {

std::uint16_t be16(const std::uint8_t* p) {
    return static_cast<std::uint16_t>((unsigned{p[0]} << 8) | unsigned{p[1]});
}

void put16(std::vector<std::uint8_t>* out, unsigned value) {
    out->push_back(static_cast<std::uint8_t>((value >> 8) & 0xFFu));
    out->push_back(static_cast<std::uint8_t>(value & 0xFFu));
}

std::vector<std::uint8_t> exceptionPdu(std::uint8_t function, ExceptionCode code) {
    return {static_cast<std::uint8_t>(function | 0x80u), static_cast<std::uint8_t>(code)};
}

bool rangeFits(unsigned address, unsigned count) {
    return address + count <= 0x10000u;
}

std::vector<std::uint8_t> packBits(std::uint8_t function, const std::vector<bool>& bits) {
    std::vector<std::uint8_t> out{function, static_cast<std::uint8_t>((bits.size() + 7) / 8)};
    out.resize(2 + (bits.size() + 7) / 8, 0);
    for (std::size_t i = 0; i < bits.size(); ++i) {
        if (bits[i]) {
            out[2 + i / 8] = static_cast<std::uint8_t>(out[2 + i / 8] | (1u << (i % 8)));
        }
    }
    return out;
}

std::vector<std::uint8_t> packRegisters(std::uint8_t function,
                                        const std::vector<std::uint16_t>& regs) {
    std::vector<std::uint8_t> out{function, static_cast<std::uint8_t>(regs.size() * 2)};
    for (std::uint16_t r : regs) {
        put16(&out, r);
    }
    return out;
}

/// The address and count of a request for a range (FC 01–04, 15, 16), and the exception that
/// refuses it before the data model is asked: 03 for a count outside 1…maxCount or a wrong
/// length, 02 for a range past 0xFFFF.
struct RangeRequest {
    std::uint16_t address = 0;
    std::uint16_t count = 0;
    ExceptionCode refusal = ExceptionCode::None;
};

/// A read (FC 01–04) is exactly function, address, count.
RangeRequest readRequest(const std::uint8_t* pdu, std::size_t size, unsigned maxCount) {
    RangeRequest r;
    if (size != 5) {
        r.refusal = ExceptionCode::IllegalDataValue;
        return r;
    }
    r.address = be16(pdu + 1);
    r.count = be16(pdu + 3);
    if (r.count < 1 || r.count > maxCount) {
        r.refusal = ExceptionCode::IllegalDataValue;
    } else if (!rangeFits(r.address, r.count)) {
        r.refusal = ExceptionCode::IllegalDataAddress;
    }
    return r;
}

/// A multiple write (FC 15, 16) is function, address, count, byte count, then the bytes; the
/// byte count must be what `count` items of `itemBits` bits take, and the frame must end there.
RangeRequest multipleWriteRequest(const std::uint8_t* pdu, std::size_t size, unsigned maxCount,
                                  unsigned itemBits) {
    RangeRequest r;
    if (size < 6) {
        r.refusal = ExceptionCode::IllegalDataValue;
        return r;
    }
    r.address = be16(pdu + 1);
    r.count = be16(pdu + 3);
    const std::size_t bytes = pdu[5];
    if (r.count < 1 || r.count > maxCount || bytes != (std::size_t{r.count} * itemBits + 7) / 8 ||
        size != 6 + bytes) {
        r.refusal = ExceptionCode::IllegalDataValue;
    } else if (!rangeFits(r.address, r.count)) {
        r.refusal = ExceptionCode::IllegalDataAddress;
    }
    return r;
}

std::vector<std::uint8_t> readBits(DataModel& model, const std::uint8_t* pdu, std::size_t size) {
    const std::uint8_t fc = pdu[0];
    const RangeRequest r = readRequest(pdu, size, 2000);
    if (r.refusal != ExceptionCode::None) {
        return exceptionPdu(fc, r.refusal);
    }
    std::vector<bool> bits;
    const ExceptionCode ex = fc == static_cast<std::uint8_t>(FunctionCode::ReadCoils)
                                 ? model.readCoils(r.address, r.count, &bits)
                                 : model.readDiscreteInputs(r.address, r.count, &bits);
    if (ex != ExceptionCode::None) {
        return exceptionPdu(fc, ex);
    }
    bits.resize(r.count, false);
    return packBits(fc, bits);
}

std::vector<std::uint8_t> readRegisters(DataModel& model, const std::uint8_t* pdu,
                                        std::size_t size) {
    const std::uint8_t fc = pdu[0];
    const RangeRequest r = readRequest(pdu, size, 125);
    if (r.refusal != ExceptionCode::None) {
        return exceptionPdu(fc, r.refusal);
    }
    std::vector<std::uint16_t> regs;
    const ExceptionCode ex = fc == static_cast<std::uint8_t>(FunctionCode::ReadHoldingRegisters)
                                 ? model.readHoldingRegisters(r.address, r.count, &regs)
                                 : model.readInputRegisters(r.address, r.count, &regs);
    if (ex != ExceptionCode::None) {
        return exceptionPdu(fc, ex);
    }
    regs.resize(r.count, 0);
    return packRegisters(fc, regs);
}

/// A write's reply: the first `n` bytes of its request again, or the exception `ex` when the
/// model refused it.
std::vector<std::uint8_t> echoUnless(ExceptionCode ex, const std::uint8_t* pdu, std::size_t n) {
    if (ex != ExceptionCode::None) {
        return exceptionPdu(pdu[0], ex);
    }
    return {pdu, pdu + n};
}

std::vector<std::uint8_t> writeSingleCoil(DataModel& model, const std::uint8_t* pdu,
                                          std::size_t size) {
    const std::uint8_t fc = pdu[0];
    if (size != 5) {
        return exceptionPdu(fc, ExceptionCode::IllegalDataValue);
    }
    const std::uint16_t value = be16(pdu + 3);
    if (value != 0xFF00u && value != 0x0000u) {
        return exceptionPdu(fc, ExceptionCode::IllegalDataValue);
    }
    return echoUnless(model.writeCoils(be16(pdu + 1), {value == 0xFF00u}), pdu, size);
}

std::vector<std::uint8_t> writeSingleRegister(DataModel& model, const std::uint8_t* pdu,
                                              std::size_t size) {
    const std::uint8_t fc = pdu[0];
    if (size != 5) {
        return exceptionPdu(fc, ExceptionCode::IllegalDataValue);
    }
    return echoUnless(model.writeHoldingRegisters(be16(pdu + 1), {be16(pdu + 3)}), pdu, size);
}

std::vector<std::uint16_t> registersFrom(const std::uint8_t* data, std::size_t count) {
    std::vector<std::uint16_t> regs(count);
    for (std::size_t i = 0; i < count; ++i) {
        regs[i] = be16(data + 2 * i);
    }
    return regs;
}

/// FC15 and FC16: many coils (packed bits) or many registers from one request.
std::vector<std::uint8_t> writeMultiple(DataModel& model, const std::uint8_t* pdu,
                                        std::size_t size) {
    const std::uint8_t fc = pdu[0];
    const bool coils = fc == static_cast<std::uint8_t>(FunctionCode::WriteMultipleCoils);
    const RangeRequest r =
        coils ? multipleWriteRequest(pdu, size, 1968, 1) : multipleWriteRequest(pdu, size, 123, 16);
    if (r.refusal != ExceptionCode::None) {
        return exceptionPdu(fc, r.refusal);
    }
    if (!coils) {
        return echoUnless(model.writeHoldingRegisters(r.address, registersFrom(pdu + 6, r.count)),
                          pdu, 5);
    }
    std::vector<bool> values(r.count);
    for (std::size_t i = 0; i < r.count; ++i) {
        values[i] = ((unsigned{pdu[6 + i / 8]} >> (i % 8)) & 1u) != 0;
    }
    return echoUnless(model.writeCoils(r.address, values), pdu, 5);
}

std::vector<std::uint8_t> readWriteRegisters(DataModel& model, const std::uint8_t* pdu,
                                             std::size_t size) {
    const std::uint8_t fc = pdu[0];
    if (size < 10) {
        return exceptionPdu(fc, ExceptionCode::IllegalDataValue);
    }
    const std::uint16_t readAddress = be16(pdu + 1);
    const std::uint16_t readCount = be16(pdu + 3);
    const std::uint16_t writeAddress = be16(pdu + 5);
    const std::uint16_t writeCount = be16(pdu + 7);
    const std::size_t bytes = pdu[9];
    if (readCount < 1 || readCount > 125 || writeCount < 1 || writeCount > 121 ||
        bytes != 2u * writeCount || size != 10 + bytes) {
        return exceptionPdu(fc, ExceptionCode::IllegalDataValue);
    }
    if (!rangeFits(readAddress, readCount) || !rangeFits(writeAddress, writeCount)) {
        return exceptionPdu(fc, ExceptionCode::IllegalDataAddress);
    }
    // The read range is checked before the write is done, so a bad read address refuses the
    // whole request without side effects; the write happens before the read (Modbus spec).
    std::vector<std::uint16_t> regs;
    ExceptionCode ex = model.readHoldingRegisters(readAddress, readCount, &regs);
    if (ex == ExceptionCode::None) {
        ex = model.writeHoldingRegisters(writeAddress, registersFrom(pdu + 10, writeCount));
    }
    if (ex == ExceptionCode::None) {
        regs.clear();
        ex = model.readHoldingRegisters(readAddress, readCount, &regs);
    }
    if (ex != ExceptionCode::None) {
        return exceptionPdu(fc, ex);
    }
    regs.resize(readCount, 0);
    return packRegisters(fc, regs);
}

std::vector<std::uint8_t> wrapAdu(const std::uint8_t* frame, const std::vector<std::uint8_t>& pdu) {
    std::vector<std::uint8_t> out;
    out.reserve(kMbapHeaderSize + pdu.size());
    out.insert(out.end(), frame, frame + 4); // transaction id, protocol id
    put16(&out, static_cast<unsigned>(pdu.size() + 1));
    out.push_back(frame[6]);
    out.insert(out.end(), pdu.begin(), pdu.end());
    return out;
}

} // namespace

const char* toString(FrameError error) {
    static constexpr core::EnumName<FrameError> kNames[] = {
        {FrameError::None, "none"},
        {FrameError::BadProtocolId, "MBAP protocol id is not 0"},
        {FrameError::BadLength, "MBAP length outside 2…254"}};
    return core::nameOf(error, kNames, "unknown");
}

FrameScan scanFrame(const std::uint8_t* data, std::size_t size) {
    FrameScan scan;
    if (size >= 4 && be16(data + 2) != 0) {
        scan.status = FrameScan::Status::Invalid;
        scan.error = FrameError::BadProtocolId;
        return scan;
    }
    if (size < 6) {
        return scan;
    }
    const std::uint16_t length = be16(data + 4);
    if (length < kMinMbapLength || length > kMaxMbapLength) {
        scan.status = FrameScan::Status::Invalid;
        scan.error = FrameError::BadLength;
        return scan;
    }
    const std::size_t total = 6 + std::size_t{length};
    if (size < total) {
        return scan;
    }
    scan.status = FrameScan::Status::Complete;
    scan.size = total;
    return scan;
}

bool servesUnit(std::uint8_t requested, std::uint8_t own) {
    return requested == own || requested == 0 || requested == 0xFF;
}

bool writesData(std::uint8_t functionCode) {
    switch (static_cast<FunctionCode>(functionCode)) {
    case FunctionCode::WriteSingleCoil:
    case FunctionCode::WriteSingleRegister:
    case FunctionCode::WriteMultipleCoils:
    case FunctionCode::WriteMultipleRegisters:
    case FunctionCode::ReadWriteMultipleRegisters: return true;
    case FunctionCode::ReadCoils:
    case FunctionCode::ReadDiscreteInputs:
    case FunctionCode::ReadHoldingRegisters:
    case FunctionCode::ReadInputRegisters: return false;
    }
    return false;
}

std::vector<std::uint8_t> answerPdu(DataModel& model, const std::uint8_t* pdu, std::size_t size,
                                    Access access) {
    if (size == 0) {
        return exceptionPdu(0, ExceptionCode::IllegalFunction);
    }
    if (access == Access::ReadOnly && writesData(pdu[0])) {
        // Refused before anything is parsed or read: the same answer whatever the payload.
        return exceptionPdu(pdu[0], ExceptionCode::IllegalFunction);
    }
    switch (static_cast<FunctionCode>(pdu[0])) {
    case FunctionCode::ReadCoils:
    case FunctionCode::ReadDiscreteInputs: return readBits(model, pdu, size);
    case FunctionCode::ReadHoldingRegisters:
    case FunctionCode::ReadInputRegisters: return readRegisters(model, pdu, size);
    case FunctionCode::WriteSingleCoil: return writeSingleCoil(model, pdu, size);
    case FunctionCode::WriteSingleRegister: return writeSingleRegister(model, pdu, size);
    case FunctionCode::WriteMultipleCoils:
    case FunctionCode::WriteMultipleRegisters: return writeMultiple(model, pdu, size);
    case FunctionCode::ReadWriteMultipleRegisters: return readWriteRegisters(model, pdu, size);
    }
    // Everything else — including FC08 diagnostics, which could restart a server — is refused.
    return exceptionPdu(pdu[0], ExceptionCode::IllegalFunction);
}

std::vector<std::uint8_t> answerFrame(DataModel& model, std::uint8_t unitId,
                                      const std::uint8_t* frame, std::size_t size, Access access) {
    if (size < kMbapHeaderSize + 1) {
        return exceptionReply(frame, size, ExceptionCode::IllegalFunction);
    }
    if (!servesUnit(frame[6], unitId)) {
        return exceptionReply(frame, size, ExceptionCode::GatewayTargetFailed);
    }
    return wrapAdu(frame,
                   answerPdu(model, frame + kMbapHeaderSize, size - kMbapHeaderSize, access));
}

std::vector<std::uint8_t> exceptionReply(const std::uint8_t* frame, std::size_t size,
                                         ExceptionCode code) {
    const std::uint8_t fc = size > kMbapHeaderSize ? frame[kMbapHeaderSize] : 0;
    return wrapAdu(frame, exceptionPdu(fc, code));
}

Session::Output Session::feed(const std::uint8_t* data, std::size_t size) {
    Output out;
    if (m_closed) {
        out.close = true;
        return out;
    }
    m_buffer.insert(m_buffer.end(), data, data + size);
    std::size_t offset = 0;
    while (true) {
        const FrameScan scan = scanFrame(m_buffer.data() + offset, m_buffer.size() - offset);
        if (scan.status == FrameScan::Status::Invalid) {
            out.close = true;
            out.error = scan.error;
            m_closed = true;
            m_buffer.clear();
            return out;
        }
        if (scan.status == FrameScan::Status::Incomplete) {
            break;
        }
        const std::vector<std::uint8_t> reply =
            answerFrame(m_model, m_unitId, m_buffer.data() + offset, scan.size, m_access);
        out.replies.insert(out.replies.end(), reply.begin(), reply.end());
        ++out.requests;
        offset += scan.size;
    }
    m_buffer.erase(m_buffer.begin(), m_buffer.begin() + static_cast<std::ptrdiff_t>(offset));
    return out;
}

} // namespace deltalab::sim::modbus
