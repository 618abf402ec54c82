// The Modbus TCP protocol engine as bytes in → bytes out: every function code the map needs,
// every exception, and MBAP framing. Expected bytes follow the Modbus Application Protocol
// v1.1b3 examples.

#include <array>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include <deltalab/sim/modbus_protocol.h>

namespace {

namespace mb = deltalab::sim::modbus;
using Bytes = std::vector<std::uint8_t>;

/// A plain register bank: 64 coils, 64 inputs, 64 holding and 64 input registers; coil 7 is
/// read-only, holding register 9 refuses values above 1000.
class BankModel final : public mb::DataModel {
public:
    std::array<bool, 64> coils{};
    std::array<bool, 64> inputs{};
    std::array<std::uint16_t, 64> holding{};
    std::array<std::uint16_t, 64> inputRegs{};

    mb::ExceptionCode readCoils(std::uint16_t a, std::uint16_t n, std::vector<bool>* out) override {
        return readBits(coils, a, n, out);
    }
    mb::ExceptionCode readDiscreteInputs(std::uint16_t a, std::uint16_t n,
                                         std::vector<bool>* out) override {
        return readBits(inputs, a, n, out);
    }
    mb::ExceptionCode readHoldingRegisters(std::uint16_t a, std::uint16_t n,
                                           std::vector<std::uint16_t>* out) override {
        return readRegs(holding, a, n, out);
    }
    mb::ExceptionCode readInputRegisters(std::uint16_t a, std::uint16_t n,
                                         std::vector<std::uint16_t>* out) override {
        return readRegs(inputRegs, a, n, out);
    }
    mb::ExceptionCode writeCoils(std::uint16_t a, const std::vector<bool>& v) override {
        if (a + v.size() > coils.size()) {
            return mb::ExceptionCode::IllegalDataAddress;
        }
        if (a <= 7 && a + v.size() > 7) {
            return mb::ExceptionCode::IllegalDataAddress;
        }
        for (std::size_t i = 0; i < v.size(); ++i) {
            coils[a + i] = v[i];
        }
        return mb::ExceptionCode::None;
    }
    mb::ExceptionCode writeHoldingRegisters(std::uint16_t a,
                                            const std::vector<std::uint16_t>& v) override {
        if (a + v.size() > holding.size()) {
            return mb::ExceptionCode::IllegalDataAddress;
        }
        for (std::size_t i = 0; i < v.size(); ++i) {
            if (a + i == 9 && v[i] > 1000) {
                return mb::ExceptionCode::IllegalDataValue;
            }
        }
        for (std::size_t i = 0; i < v.size(); ++i) {
            holding[a + i] = v[i];
        }
        return mb::ExceptionCode::None;
    }

private:
    template <typename A>
    static mb::ExceptionCode readBits(const A& bank, std::uint16_t a, std::uint16_t n,
                                      std::vector<bool>* out) {
        if (a + std::size_t{n} > bank.size()) {
            return mb::ExceptionCode::IllegalDataAddress;
        }
        out->assign(bank.begin() + a, bank.begin() + a + n);
        return mb::ExceptionCode::None;
    }
    template <typename A>
    static mb::ExceptionCode readRegs(const A& bank, std::uint16_t a, std::uint16_t n,
                                      std::vector<std::uint16_t>* out) {
        if (a + std::size_t{n} > bank.size()) {
            return mb::ExceptionCode::IllegalDataAddress;
        }
        out->assign(bank.begin() + a, bank.begin() + a + n);
        return mb::ExceptionCode::None;
    }
};

/// An ADU: transaction id 0x1234, protocol 0, length, unit, pdu.
Bytes adu(const Bytes& pdu, std::uint8_t unit = 1, std::uint16_t tid = 0x1234) {
    Bytes out{static_cast<std::uint8_t>(tid >> 8),
              static_cast<std::uint8_t>(tid & 0xFF),
              0,
              0,
              static_cast<std::uint8_t>((pdu.size() + 1) >> 8),
              static_cast<std::uint8_t>((pdu.size() + 1) & 0xFF),
              unit};
    out.insert(out.end(), pdu.begin(), pdu.end());
    return out;
}

Bytes answer(BankModel& bank, const Bytes& request, std::uint8_t unit = 1) {
    return mb::answerFrame(bank, unit, request.data(), request.size());
}

/// The PDU of a reply, after checking its MBAP header echoes the request's.
Bytes replyPdu(const Bytes& request, const Bytes& reply) {
    EXPECT_GE(reply.size(), 9u);
    EXPECT_EQ(Bytes(reply.begin(), reply.begin() + 4), Bytes(request.begin(), request.begin() + 4))
        << "transaction and protocol id are echoed";
    EXPECT_EQ(std::size_t(reply[4] << 8 | reply[5]), reply.size() - 6) << "MBAP length";
    EXPECT_EQ(reply[6], request[6]) << "unit id echoed";
    return Bytes(reply.begin() + 7, reply.end());
}

// ---- the function codes ----

TEST(ModbusProtocol, ReadCoilsPacksBitsLsbFirst) {
    BankModel bank;
    // Spec example: coils 20–38 (0-based 19…) = CD 6B 05.
    const bool pattern[19] = {1, 0, 1, 1, 0, 0, 1, 1, 1, 1, 0, 1, 0, 1, 1, 0, 1, 0, 1};
    for (int i = 0; i < 19; ++i) {
        bank.coils[static_cast<std::size_t>(19 + i)] = pattern[i];
    }
    const Bytes req = adu({0x01, 0x00, 0x13, 0x00, 0x13});
    EXPECT_EQ(replyPdu(req, answer(bank, req)), (Bytes{0x01, 0x03, 0xCD, 0x6B, 0x05}));
}

TEST(ModbusProtocol, ReadDiscreteInputs) {
    BankModel bank;
    bank.inputs[2] = true;
    bank.inputs[9] = true;
    const Bytes req = adu({0x02, 0x00, 0x00, 0x00, 0x0A});
    EXPECT_EQ(replyPdu(req, answer(bank, req)), (Bytes{0x02, 0x02, 0x04, 0x02}));
}

TEST(ModbusProtocol, ReadHoldingRegistersBigEndian) {
    BankModel bank;
    bank.holding[5] = 0x022B;
    bank.holding[6] = 0x0000;
    bank.holding[7] = 0x0064;
    const Bytes req = adu({0x03, 0x00, 0x05, 0x00, 0x03});
    EXPECT_EQ(replyPdu(req, answer(bank, req)),
              (Bytes{0x03, 0x06, 0x02, 0x2B, 0x00, 0x00, 0x00, 0x64}));
}

TEST(ModbusProtocol, ReadInputRegisters) {
    BankModel bank;
    bank.inputRegs[8] = 0x000A;
    const Bytes req = adu({0x04, 0x00, 0x08, 0x00, 0x01});
    EXPECT_EQ(replyPdu(req, answer(bank, req)), (Bytes{0x04, 0x02, 0x00, 0x0A}));
}

TEST(ModbusProtocol, WriteSingleCoilEchoesAndSets) {
    BankModel bank;
    const Bytes req = adu({0x05, 0x00, 0x0A, 0xFF, 0x00});
    EXPECT_EQ(replyPdu(req, answer(bank, req)), (Bytes{0x05, 0x00, 0x0A, 0xFF, 0x00}));
    EXPECT_TRUE(bank.coils[10]);
}

TEST(ModbusProtocol, WriteSingleRegisterEchoesAndSets) {
    BankModel bank;
    const Bytes req = adu({0x06, 0x00, 0x01, 0x00, 0x03});
    EXPECT_EQ(replyPdu(req, answer(bank, req)), (Bytes{0x06, 0x00, 0x01, 0x00, 0x03}));
    EXPECT_EQ(bank.holding[1], 3);
}

TEST(ModbusProtocol, WriteMultipleCoils) {
    BankModel bank;
    // Spec example: 10 coils from 19 (0-based) = CD 01.
    const Bytes req = adu({0x0F, 0x00, 0x13, 0x00, 0x0A, 0x02, 0xCD, 0x01});
    EXPECT_EQ(replyPdu(req, answer(bank, req)), (Bytes{0x0F, 0x00, 0x13, 0x00, 0x0A}));
    const bool expected[10] = {1, 0, 1, 1, 0, 0, 1, 1, 1, 0};
    for (int i = 0; i < 10; ++i) {
        EXPECT_EQ(bank.coils[static_cast<std::size_t>(19 + i)], expected[i]) << i;
    }
}

TEST(ModbusProtocol, WriteMultipleRegisters) {
    BankModel bank;
    const Bytes req = adu({0x10, 0x00, 0x01, 0x00, 0x02, 0x04, 0x00, 0x0A, 0x01, 0x02});
    EXPECT_EQ(replyPdu(req, answer(bank, req)), (Bytes{0x10, 0x00, 0x01, 0x00, 0x02}));
    EXPECT_EQ(bank.holding[1], 0x000A);
    EXPECT_EQ(bank.holding[2], 0x0102);
}

TEST(ModbusProtocol, ReadWriteMultipleRegistersWritesBeforeReading) {
    BankModel bank;
    bank.holding[4] = 0x1111;
    // Read 4–6, write 5–6 = 0x00FF 0x00FE: the read sees the new values.
    const Bytes req =
        adu({0x17, 0x00, 0x04, 0x00, 0x03, 0x00, 0x05, 0x00, 0x02, 0x04, 0x00, 0xFF, 0x00, 0xFE});
    EXPECT_EQ(replyPdu(req, answer(bank, req)),
              (Bytes{0x17, 0x06, 0x11, 0x11, 0x00, 0xFF, 0x00, 0xFE}));
}

TEST(ModbusProtocol, ReadWriteWithBadReadAddressWritesNothing) {
    BankModel bank;
    const Bytes req = adu({0x17, 0x00, 0x3F, 0x00, 0x02, 0x00, 0x05, 0x00, 0x01, 0x02, 0x00, 0x07});
    EXPECT_EQ(replyPdu(req, answer(bank, req)), (Bytes{0x97, 0x02}));
    EXPECT_EQ(bank.holding[5], 0);
}

// ---- exceptions ----

struct ExceptionCase {
    const char* name;
    Bytes pdu;
    Bytes expected;
};

class ModbusProtocolException : public ::testing::TestWithParam<ExceptionCase> {};

TEST_P(ModbusProtocolException, AnswersTheRightCode) {
    BankModel bank;
    const Bytes req = adu(GetParam().pdu);
    EXPECT_EQ(replyPdu(req, answer(bank, req)), GetParam().expected);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ModbusProtocolException,
    ::testing::Values(
        // 01: function codes outside the map, including FC08 diagnostics and FC43.
        ExceptionCase{"Fc07", {0x07}, {0x87, 0x01}},
        ExceptionCase{"Fc08Diagnostics", {0x08, 0x00, 0x01, 0x00, 0x00}, {0x88, 0x01}},
        ExceptionCase{"Fc11", {0x11}, {0x91, 0x01}},
        ExceptionCase{"Fc2B", {0x2B, 0x0E, 0x01, 0x00}, {0xAB, 0x01}},
        ExceptionCase{"Fc7F", {0x7F}, {0xFF, 0x01}},
        // 02: addresses the bank does not have.
        ExceptionCase{"CoilsPastEnd", {0x01, 0x00, 0x3F, 0x00, 0x02}, {0x81, 0x02}},
        ExceptionCase{"HoldingPastEnd", {0x03, 0x00, 0x40, 0x00, 0x01}, {0x83, 0x02}},
        ExceptionCase{"InputsWrapAround", {0x04, 0xFF, 0xFF, 0x00, 0x02}, {0x84, 0x02}},
        ExceptionCase{
            "WrittenCoilsWrapAround", {0x0F, 0xFF, 0xFF, 0x00, 0x02, 0x01, 0x03}, {0x8F, 0x02}},
        ExceptionCase{"WrittenRegistersWrapAround",
                      {0x10, 0xFF, 0xFF, 0x00, 0x02, 0x04, 0, 1, 0, 2},
                      {0x90, 0x02}},
        ExceptionCase{"ReadOnlyCoil", {0x05, 0x00, 0x07, 0xFF, 0x00}, {0x85, 0x02}},
        ExceptionCase{
            "ReadOnlyCoilInRange", {0x0F, 0x00, 0x05, 0x00, 0x04, 0x01, 0x0F}, {0x8F, 0x02}},
        // 03: quantities and values.
        ExceptionCase{"ZeroCoils", {0x01, 0x00, 0x00, 0x00, 0x00}, {0x81, 0x03}},
        ExceptionCase{"TooManyCoils", {0x01, 0x00, 0x00, 0x07, 0xD1}, {0x81, 0x03}},
        ExceptionCase{"TooManyRegisters", {0x03, 0x00, 0x00, 0x00, 0x7E}, {0x83, 0x03}},
        ExceptionCase{"CoilValueNotFF00", {0x05, 0x00, 0x01, 0x12, 0x34}, {0x85, 0x03}},
        ExceptionCase{
            "ByteCountMismatch", {0x10, 0x00, 0x00, 0x00, 0x02, 0x03, 0, 1, 0}, {0x90, 0x03}},
        ExceptionCase{"ShortPdu", {0x03, 0x00, 0x00}, {0x83, 0x03}},
        ExceptionCase{"LongRead", {0x03, 0x00, 0x00, 0x00, 0x01, 0x00}, {0x83, 0x03}},
        ExceptionCase{"ZeroWrittenCoils", {0x0F, 0x00, 0x00, 0x00, 0x00, 0x00}, {0x8F, 0x03}},
        ExceptionCase{
            "TooManyWrittenCoils", {0x0F, 0x00, 0x00, 0x07, 0xB1, 0x01, 0x00}, {0x8F, 0x03}},
        ExceptionCase{
            "CoilByteCountMismatch", {0x0F, 0x00, 0x00, 0x00, 0x09, 0x01, 0xFF}, {0x8F, 0x03}},
        ExceptionCase{"ShortMultipleWrite", {0x10, 0x00, 0x00, 0x00, 0x01}, {0x90, 0x03}},
        ExceptionCase{
            "TooManyWrittenRegisters", {0x10, 0x00, 0x00, 0x00, 0x7C, 0x02, 0, 1}, {0x90, 0x03}},
        ExceptionCase{"RegisterWriteTrailingByte",
                      {0x10, 0x00, 0x00, 0x00, 0x01, 0x02, 0, 1, 0},
                      {0x90, 0x03}},
        ExceptionCase{"ReadWriteByteCountMismatch",
                      {0x17, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x04, 0, 1, 0, 2},
                      {0x97, 0x03}},
        ExceptionCase{"RefusedValue", {0x06, 0x00, 0x09, 0x03, 0xE9}, {0x86, 0x03}}),
    [](const ::testing::TestParamInfo<ExceptionCase>& p) { return p.param.name; });

TEST(ModbusProtocol, OtherUnitIdGetsGatewayException) {
    BankModel bank;
    const Bytes req = adu({0x03, 0x00, 0x00, 0x00, 0x01}, 7);
    EXPECT_EQ(replyPdu(req, answer(bank, req, 1)), (Bytes{0x83, 0x0B}));
    for (std::uint8_t unit : {std::uint8_t{0}, std::uint8_t{255}, std::uint8_t{1}}) {
        const Bytes ok = adu({0x03, 0x00, 0x00, 0x00, 0x01}, unit);
        EXPECT_EQ(replyPdu(ok, answer(bank, ok, 1)), (Bytes{0x03, 0x02, 0x00, 0x00}))
            << "unit " << int{unit};
    }
}

// ---- read-only access (deltasim's observer port) ----

struct WriteCase {
    const char* name;
    Bytes pdu; ///< a request that a read-write connection gets accepted
};

class ModbusProtocolReadOnly : public ::testing::TestWithParam<WriteCase> {};

TEST_P(ModbusProtocolReadOnly, RefusesEveryWriteWithIllegalFunctionAndChangesNothing) {
    BankModel bank;
    bank.holding[5] = 0x1111;
    const BankModel before = bank;
    const Bytes req = adu(GetParam().pdu);
    const std::uint8_t fc = GetParam().pdu[0];
    EXPECT_TRUE(mb::writesData(fc));
    const Bytes refused =
        replyPdu(req, mb::answerFrame(bank, 1, req.data(), req.size(), mb::Access::ReadOnly));
    EXPECT_EQ(refused, (Bytes{static_cast<std::uint8_t>(fc | 0x80), 0x01}));
    EXPECT_EQ(bank.coils, before.coils);
    EXPECT_EQ(bank.holding, before.holding);
    // The same request on a read-write connection is a good one: only the access refused it.
    const Bytes accepted = replyPdu(req, answer(bank, req));
    EXPECT_EQ(accepted.at(0), fc) << "no exception on a read-write connection";
    EXPECT_TRUE(bank.coils != before.coils || bank.holding != before.holding);
}

INSTANTIATE_TEST_SUITE_P(
    Fc, ModbusProtocolReadOnly,
    ::testing::Values(WriteCase{"Fc05WriteSingleCoil", {0x05, 0x00, 0x0A, 0xFF, 0x00}},
                      WriteCase{"Fc06WriteSingleRegister", {0x06, 0x00, 0x01, 0x00, 0x03}},
                      WriteCase{"Fc15WriteMultipleCoils",
                                {0x0F, 0x00, 0x13, 0x00, 0x0A, 0x02, 0xCD, 0x01}},
                      WriteCase{"Fc16WriteMultipleRegisters",
                                {0x10, 0x00, 0x01, 0x00, 0x02, 0x04, 0x00, 0x0A, 0x01, 0x02}},
                      // FC23 is refused whole, its read half too.
                      WriteCase{"Fc23ReadWriteMultipleRegisters",
                                {0x17, 0x00, 0x04, 0x00, 0x03, 0x00, 0x05, 0x00, 0x02, 0x04, 0x00,
                                 0xFF, 0x00, 0xFE}}),
    [](const ::testing::TestParamInfo<WriteCase>& p) { return p.param.name; });

TEST(ModbusProtocol, ReadOnlyRefusesAMalformedWriteWithIllegalFunctionToo) {
    // Not 03 (bad value) nor 02 (bad address): the function itself is not offered.
    BankModel bank;
    for (const Bytes& pdu :
         {Bytes{0x05, 0x00, 0x01, 0x12, 0x34}, Bytes{0x06, 0xFF, 0xFF, 0, 1}, Bytes{0x10, 0x00}}) {
        const Bytes req = adu(pdu);
        EXPECT_EQ(
            replyPdu(req, mb::answerFrame(bank, 1, req.data(), req.size(), mb::Access::ReadOnly)),
            (Bytes{static_cast<std::uint8_t>(pdu[0] | 0x80), 0x01}));
    }
}

TEST(ModbusProtocol, ReadOnlyAnswersEveryReadLikeReadWrite) {
    BankModel bank;
    bank.coils[3] = true;
    bank.inputs[4] = true;
    bank.holding[2] = 0xBEEF;
    bank.inputRegs[6] = 0x1234;
    for (const Bytes& pdu :
         {Bytes{0x01, 0x00, 0x00, 0x00, 0x08}, Bytes{0x02, 0x00, 0x00, 0x00, 0x08},
          Bytes{0x03, 0x00, 0x00, 0x00, 0x04}, Bytes{0x04, 0x00, 0x04, 0x00, 0x04},
          Bytes{0x03, 0x00, 0x40, 0x00, 0x01} /* past the end: 02 on both */}) {
        const Bytes req = adu(pdu);
        EXPECT_FALSE(mb::writesData(pdu[0]));
        EXPECT_EQ(mb::answerFrame(bank, 1, req.data(), req.size(), mb::Access::ReadOnly),
                  answer(bank, req))
            << "FC " << int{pdu[0]};
    }
    const Bytes holding = adu({0x03, 0x00, 0x02, 0x00, 0x01});
    EXPECT_EQ(replyPdu(holding, mb::answerFrame(bank, 1, holding.data(), holding.size(),
                                                mb::Access::ReadOnly)),
              (Bytes{0x03, 0x02, 0xBE, 0xEF}));
}

TEST(ModbusSession, ReadOnlySessionReadsAndRefusesWrites) {
    BankModel bank;
    bank.holding[0] = 0x0042;
    mb::Session session(bank, 1, mb::Access::ReadOnly);
    Bytes stream = adu({0x06, 0x00, 0x00, 0x00, 0x05}, 1, 1);
    const Bytes read = adu({0x03, 0x00, 0x00, 0x00, 0x01}, 1, 2);
    stream.insert(stream.end(), read.begin(), read.end());
    const auto out = session.feed(stream.data(), stream.size());
    EXPECT_EQ(out.requests, 2u);
    EXPECT_EQ(out.replies, (Bytes{0, 1, 0, 0, 0, 3, 1, 0x86, 0x01, //
                                  0, 2, 0, 0, 0, 5, 1, 0x03, 0x02, 0x00, 0x42}));
    EXPECT_EQ(bank.holding[0], 0x0042);
}

// ---- framing ----

struct FrameCase {
    const char* name;
    Bytes bytes;
    mb::FrameScan::Status status;
    mb::FrameError error;
    std::size_t size;
};

class ModbusFrame : public ::testing::TestWithParam<FrameCase> {};

TEST_P(ModbusFrame, IsJudgedFromItsHeader) {
    const FrameCase& c = GetParam();
    const mb::FrameScan scan = mb::scanFrame(c.bytes.data(), c.bytes.size());
    EXPECT_EQ(scan.status, c.status);
    EXPECT_EQ(scan.error, c.error);
    EXPECT_EQ(scan.size, c.size);
}

Bytes withTail(Bytes b, std::size_t extra) {
    b.resize(b.size() + extra, 0);
    return b;
}

using S = mb::FrameScan::Status;
using E = mb::FrameError;
INSTANTIATE_TEST_SUITE_P(
    Cases, ModbusFrame,
    ::testing::Values(
        FrameCase{"Complete", {0, 1, 0, 0, 0, 6, 1, 3, 0, 0, 0, 1}, S::Complete, E::None, 12},
        FrameCase{
            "CompleteWithNextFrameBehind", {0, 1, 0, 0, 0, 2, 1, 7, 0, 2}, S::Complete, E::None, 8},
        FrameCase{"HeaderOnly", {0, 1, 0, 0, 0, 6}, S::Incomplete, E::None, 0},
        FrameCase{"Truncated", {0, 1, 0, 0, 0, 6, 1, 3, 0}, S::Incomplete, E::None, 0},
        FrameCase{"Empty", {}, S::Incomplete, E::None, 0},
        FrameCase{
            "ProtocolIdOne", {0, 1, 0, 1, 0, 6, 1, 3, 0, 0, 0, 1}, S::Invalid, E::BadProtocolId, 0},
        FrameCase{"ProtocolIdSeenEarly", {0, 1, 0x12, 0x34}, S::Invalid, E::BadProtocolId, 0},
        FrameCase{"LengthZero", {0, 1, 0, 0, 0, 0}, S::Invalid, E::BadLength, 0},
        FrameCase{"LengthOne", {0, 1, 0, 0, 0, 1, 1}, S::Invalid, E::BadLength, 0},
        FrameCase{"Oversized", {0, 1, 0, 0, 0, 255}, S::Invalid, E::BadLength, 0},
        FrameCase{"HugeLength", {0, 1, 0, 0, 0xFF, 0xFF}, S::Invalid, E::BadLength, 0},
        FrameCase{"LargestLegal", withTail({0, 1, 0, 0, 0, 254}, 254), S::Complete, E::None, 260}),
    [](const ::testing::TestParamInfo<FrameCase>& p) { return p.param.name; });

TEST(ModbusSession, AnswersPipelinedAndSplitFramesInOrder) {
    BankModel bank;
    bank.holding[0] = 0xAAAA;
    mb::Session session(bank, 1);
    const Bytes a = adu({0x03, 0x00, 0x00, 0x00, 0x01}, 1, 1);
    const Bytes b = adu({0x06, 0x00, 0x00, 0x00, 0x05}, 1, 2);
    Bytes stream = a;
    stream.insert(stream.end(), b.begin(), b.end());
    // Feed one and a half frames, then the rest.
    auto first = session.feed(stream.data(), a.size() + 4);
    EXPECT_EQ(first.requests, 1u);
    EXPECT_EQ(session.pendingBytes(), 4u);
    auto second = session.feed(stream.data() + a.size() + 4, stream.size() - a.size() - 4);
    EXPECT_EQ(second.requests, 1u);
    EXPECT_FALSE(second.close);
    EXPECT_EQ(first.replies, (Bytes{0, 1, 0, 0, 0, 5, 1, 0x03, 0x02, 0xAA, 0xAA}));
    EXPECT_EQ(second.replies, (Bytes{0, 2, 0, 0, 0, 6, 1, 0x06, 0x00, 0x00, 0x00, 0x05}));
    EXPECT_EQ(bank.holding[0], 5);
}

TEST(ModbusSession, GarbageClosesAfterAnsweringTheGoodFramesBeforeIt) {
    BankModel bank;
    mb::Session session(bank, 1);
    Bytes stream = adu({0x06, 0x00, 0x03, 0x00, 0x09});
    const Bytes garbage{0x00, 0x02, 0xBE, 0xEF, 0x00, 0x06};
    stream.insert(stream.end(), garbage.begin(), garbage.end());
    const auto out = session.feed(stream.data(), stream.size());
    EXPECT_TRUE(out.close);
    EXPECT_EQ(out.error, mb::FrameError::BadProtocolId);
    EXPECT_EQ(out.requests, 1u);
    EXPECT_EQ(bank.holding[3], 9);
    const auto after = session.feed(stream.data(), 12);
    EXPECT_TRUE(after.close) << "a closed session stays closed";
    EXPECT_TRUE(after.replies.empty());
}

} // namespace
