/// libFuzzer target: the virtual robot's Modbus TCP session on an arbitrary byte stream, fed in
/// pieces as a socket would deliver it. It must never crash or desync: every reply is a whole
/// MBAP frame, and once garbage closes the session nothing more is answered. The same stream is
/// then fed to a read-only (observer) session, which must leave every writable register and
/// coil as it was and accept no move.

#include <cstdint>
#include <cstdlib>
#include <vector>

#include <deltalab/core/register_map.h>
#include <deltalab/sim/modbus_protocol.h>
#include <deltalab/sim/robot_registers.h>

namespace {

using namespace deltalab::sim;
namespace regs = deltalab::core::regs;

/// What a client can write: holding 0–13 and 100–189, the writable coils.
struct Writable {
    std::vector<std::uint16_t> move, parameters;
    std::vector<bool> coils;

    bool operator==(const Writable& o) const {
        return move == o.move && parameters == o.parameters && coils == o.coils;
    }
};

Writable writable(RobotRegisters& registers) {
    Writable w;
    registers.readHoldingRegisters(regs::kHoldTarget, regs::kHoldMoveBlockCount, &w.move);
    registers.readHoldingRegisters(regs::kHoldParameters,
                                   regs::kParReadOnlyBegin - regs::kHoldParameters, &w.parameters);
    std::vector<bool> coils;
    registers.readCoils(0, regs::kCoilCount, &coils);
    for (std::uint16_t c = 0; c < regs::kCoilCount; ++c) {
        if (c != regs::kCoilReached && c != regs::kCoilSensor) { // the robot's, not a client's
            w.coils.push_back(coils[c]);
        }
    }
    return w;
}

void feedStream(const std::uint8_t* data, std::size_t size, RobotRegisters& registers,
                modbus::Access access) {
    modbus::Session session(registers, 1, access);
    bool closed = false;
    std::size_t at = 0;
    // The first byte, if any, chooses how the stream is cut into reads.
    const std::size_t chunk = size > 0 ? 1 + data[0] % 64 : 1;
    while (at < size) {
        const std::size_t n = std::min(chunk, size - at);
        const modbus::Session::Output out = session.feed(data + at, n);
        at += n;
        if (closed && !out.replies.empty()) {
            std::abort(); // answered after closing
        }
        // Replies are back-to-back MBAP frames: length field + 6 header bytes each.
        std::size_t r = 0;
        while (r < out.replies.size()) {
            if (out.replies.size() - r < 7) {
                std::abort();
            }
            const std::size_t length = (std::size_t{out.replies[r + 4]} << 8) | out.replies[r + 5];
            if (length < 2 || r + 6 + length > out.replies.size()) {
                std::abort();
            }
            r += 6 + length;
        }
        closed = closed || out.close;
        registers.model().step(); // time passes between reads
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    RobotRegisters readWrite;
    feedStream(data, size, readWrite, modbus::Access::ReadWrite);

    RobotRegisters observed;
    const Writable before = writable(observed);
    if (before.move.size() != regs::kHoldMoveBlockCount || before.coils.empty()) {
        std::abort(); // the snapshot itself failed: the check below would prove nothing
    }
    feedStream(data, size, observed, modbus::Access::ReadOnly);
    if (!(writable(observed) == before) || observed.acceptedMoves() != 0) {
        std::abort(); // an observer changed the robot
    }
    return 0;
}
