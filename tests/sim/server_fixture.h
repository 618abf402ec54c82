#pragma once

/// Helpers for the server tests: a VirtualRobotServer in its own QThread (as the GUI embeds
/// it) on 127.0.0.1 and a free port (and free observer and instructor ports when the config has
/// them), libmodbus clients, and raw sockets for malformed frames. Every wait here is bounded.

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include <QThread>
#include <modbus.h>

#include <deltalab/core/register_map.h>
#include <deltalab/sim/sim_config.h>
#include <deltalab/sim/virtual_robot_server.h>

namespace deltalab::test {

/// A deltasim config for tests: instant, loopback, port 0, no table objects.
sim::SimConfig testConfig();

class ServerThread {
public:
    explicit ServerThread(const sim::SimConfig& config = testConfig());
    ~ServerThread();
    ServerThread(const ServerThread&) = delete;
    ServerThread& operator=(const ServerThread&) = delete;

    /// Listening port (0 if listening failed).
    std::uint16_t port() const { return m_port; }
    /// The read-only observer port, when the config asked for one (0 otherwise or on failure).
    std::uint16_t observerPort() const { return m_observerPort; }
    /// The instructor port, when the config asked for one (0 otherwise or on failure).
    std::uint16_t instructorPort() const { return m_instructorPort; }
    /// Runs `f` in the server's thread and waits for it.
    void inServerThread(const std::function<void(sim::VirtualRobotServer&)>& f);

private:
    QThread m_thread;
    sim::VirtualRobotServer* m_server = nullptr;
    std::uint16_t m_port = 0;
    std::uint16_t m_observerPort = 0;
    std::uint16_t m_instructorPort = 0;
};

struct ModbusDeleter {
    void operator()(modbus_t* ctx) const;
};
using ModbusClient = std::unique_ptr<modbus_t, ModbusDeleter>;

/// A connected libmodbus client on 127.0.0.1:port (null if it could not connect).
ModbusClient connectClient(std::uint16_t port, int timeoutMs = 2000);

/// A raw TCP socket to 127.0.0.1:port; -1 on failure.
int rawConnect(std::uint16_t port);
bool rawSend(int fd, const std::vector<std::uint8_t>& bytes);
/// True when the peer closes (EOF or reset) within `timeoutMs`; data read meanwhile is dropped.
bool closedByPeer(int fd, int timeoutMs);
/// Reads exactly `size` bytes within `timeoutMs`; fewer when the peer closes or time runs out.
std::vector<std::uint8_t> rawReceive(int fd, std::size_t size, int timeoutMs);
/// An FC04 request (MBAP + PDU, unit 1) for `count` input registers from `address`.
std::vector<std::uint8_t> readInputsFrame(std::uint16_t transaction, std::uint16_t address,
                                          std::uint16_t count);

/// Floats in two registers, high word first (ABCD), with the project's codec. (libmodbus
/// 3.1.6's modbus_set_float_abcd swaps the bytes inside each word, so it is not used.)
inline void setFloatAbcd(float value, std::uint16_t* words) {
    const auto w = deltalab::core::regs::encodeFloat(value);
    words[0] = w[0];
    words[1] = w[1];
}
inline float getFloatAbcd(const std::uint16_t* words) {
    return deltalab::core::regs::decodeFloat(words[0], words[1]);
}

/// What the robot shows a client: the move block, the parameters (100–117 and the faults
/// 190–197), the coils, the discrete inputs and the input registers, read with libmodbus.
struct View {
    std::vector<std::uint16_t> move = std::vector<std::uint16_t>(14);
    std::vector<std::uint16_t> parameters = std::vector<std::uint16_t>(18);
    std::vector<std::uint16_t> faults = std::vector<std::uint16_t>(8);
    std::vector<std::uint8_t> coils = std::vector<std::uint8_t>(32);
    std::vector<std::uint8_t> inputs = std::vector<std::uint8_t>(16);
    std::vector<std::uint16_t> feedback = std::vector<std::uint16_t>(22);
    bool ok = false;

    bool operator==(const View& o) const {
        return ok && o.ok && move == o.move && parameters == o.parameters && faults == o.faults &&
               coils == o.coils && inputs == o.inputs && feedback == o.feedback;
    }
};
View viewOf(modbus_t* ctx);

/// Writes the target θ1..θ3 [deg] (holding 0–5, ABCD) in one FC16; true when acknowledged.
bool writeTarget(modbus_t* ctx, float a, float b, float c);
/// One input register, -1 when the read failed.
int readInput(modbus_t* ctx, int address);

} // namespace deltalab::test
