#include "server_fixture.h"

#include <arpa/inet.h>
#include <cerrno>
#include <chrono>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <QMetaObject>

namespace deltalab::test {

sim::SimConfig testConfig() {
    sim::SimConfig c; // no table objects, unlike deltasim's defaults
    c.port = 0;
    c.timeFactor = 0;
    return c;
}

ServerThread::ServerThread(const sim::SimConfig& config) {
    m_server = new sim::VirtualRobotServer(config);
    m_server->moveToThread(&m_thread);
    m_thread.start();
    inServerThread([this, &config](sim::VirtualRobotServer& s) {
        if (!s.listen(QHostAddress(QHostAddress::LocalHost), 0)) {
            return;
        }
        m_port = s.serverPort();
        if (config.observerPort && s.listenObserver(QHostAddress(QHostAddress::LocalHost), 0)) {
            m_observerPort = s.observerPort();
        }
        if (config.instructorPort && s.listenInstructor(QHostAddress(QHostAddress::LocalHost), 0)) {
            m_instructorPort = s.instructorPort();
        }
    });
}

ServerThread::~ServerThread() {
    sim::VirtualRobotServer* server = m_server;
    QMetaObject::invokeMethod(
        server, [server] { delete server; }, Qt::BlockingQueuedConnection);
    m_thread.quit();
    m_thread.wait();
}

void ServerThread::inServerThread(const std::function<void(sim::VirtualRobotServer&)>& f) {
    sim::VirtualRobotServer* server = m_server;
    QMetaObject::invokeMethod(
        server, [server, &f] { f(*server); }, Qt::BlockingQueuedConnection);
}

void ModbusDeleter::operator()(modbus_t* ctx) const {
    modbus_close(ctx);
    modbus_free(ctx);
}

ModbusClient connectClient(std::uint16_t port, int timeoutMs) {
    ModbusClient ctx(modbus_new_tcp("127.0.0.1", port));
    if (!ctx) {
        return nullptr;
    }
    modbus_set_response_timeout(ctx.get(), static_cast<std::uint32_t>(timeoutMs / 1000),
                                static_cast<std::uint32_t>((timeoutMs % 1000) * 1000));
    if (modbus_connect(ctx.get()) != 0) {
        return nullptr;
    }
    return ctx;
}

int rawConnect(std::uint16_t port) {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    if (fd < 0) {
        return -1;
    }
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(port);
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
        ::close(fd);
        return -1;
    }
    return fd;
}

bool rawSend(int fd, const std::vector<std::uint8_t>& bytes) {
    return ::send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL) ==
           static_cast<ssize_t>(bytes.size());
}

bool closedByPeer(int fd, int timeoutMs) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
    while (true) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                              deadline - std::chrono::steady_clock::now())
                              .count();
        if (left <= 0) {
            return false;
        }
        pollfd p{fd, POLLIN, 0};
        if (::poll(&p, 1, static_cast<int>(left)) <= 0) {
            continue;
        }
        char buf[512];
        const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
        if (n == 0 || (n < 0 && errno == ECONNRESET)) {
            return true;
        }
    }
}

std::vector<std::uint8_t> rawReceive(int fd, std::size_t size, int timeoutMs) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
    std::vector<std::uint8_t> got(size);
    std::size_t have = 0;
    while (have < size) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                              deadline - std::chrono::steady_clock::now())
                              .count();
        if (left <= 0) {
            break;
        }
        pollfd p{fd, POLLIN, 0};
        if (::poll(&p, 1, static_cast<int>(left)) <= 0) {
            continue;
        }
        const ssize_t n = ::recv(fd, got.data() + have, size - have, 0);
        if (n <= 0) {
            break;
        }
        have += static_cast<std::size_t>(n);
    }
    got.resize(have);
    return got;
}

std::vector<std::uint8_t> readInputsFrame(std::uint16_t transaction, std::uint16_t address,
                                          std::uint16_t count) {
    auto hi = [](unsigned v) { return static_cast<std::uint8_t>((v >> 8) & 0xFFu); };
    auto lo = [](unsigned v) { return static_cast<std::uint8_t>(v & 0xFFu); };
    return {hi(transaction), lo(transaction), 0,         0,        0, 6, 1, 0x04,
            hi(address),     lo(address),     hi(count), lo(count)};
}

bool writeTarget(modbus_t* ctx, float a, float b, float c) {
    std::uint16_t words[6];
    setFloatAbcd(a, words);
    setFloatAbcd(b, words + 2);
    setFloatAbcd(c, words + 4);
    return modbus_write_registers(ctx, core::regs::kHoldTarget, 6, words) == 6;
}

View viewOf(modbus_t* ctx) {
    namespace regs = core::regs;
    View v;
    v.ok = modbus_read_registers(ctx, regs::kHoldTarget, 14, v.move.data()) == 14 &&
           modbus_read_registers(ctx, regs::kHoldParameters, 18, v.parameters.data()) == 18 &&
           modbus_read_registers(ctx, regs::kParFaultDropAfter, 8, v.faults.data()) == 8 &&
           modbus_read_bits(ctx, 0, 32, v.coils.data()) == 32 &&
           modbus_read_input_bits(ctx, 0, 16, v.inputs.data()) == 16 &&
           modbus_read_input_registers(ctx, 0, 22, v.feedback.data()) == 22;
    return v;
}

int readInput(modbus_t* ctx, int address) {
    std::uint16_t v = 0;
    return modbus_read_input_registers(ctx, address, 1, &v) == 1 ? v : -1;
}

} // namespace deltalab::test
