#pragma once

/// The virtual robot's configuration: the robot (deltalab::sim::RobotParameters), the server
/// (address, port, observer port, unit, clock, connection cap, timeouts) and the injected faults,
/// read from a JSON file (docs/register-map.md shows a complete one). Unknown keys are errors, so a
/// typo is not silently ignored.

#include <cstdint>
#include <optional>

#include <QByteArray>
#include <QHostAddress>
#include <QString>

#include <deltalab/core/register_map.h>
#include <deltalab/sim/robot_parameters.h>
#include <deltalab/sim/robot_registers.h>

namespace deltalab::sim {

/// The longest idle timeout a config or flag may ask for [ms] (one day).
constexpr int kMaxIdleTimeoutMs = 86400000;
/// The longest frame, first-request and unread timeouts a config or flag may ask for [ms].
constexpr int kMaxStreamTimeoutMs = 600000;
/// The most robots one deltasim process hosts (the config's server.robots, --robots); each
/// needs file descriptors, so the lab setup also checks the process's limit (lab_setup.h).
constexpr int kMaxRobots = 1000;

struct SimConfig {
    RobotParameters robot;
    TransportFaults transport;
    QHostAddress bind = QHostAddress(QHostAddress::LocalHost);
    std::uint16_t port = 1502; ///< 0 = any free port (the server reports the one it got)
    /// A second, read-only port on the same robot (an instructor watching): every read works,
    /// every write is answered with exception 01. None = no observer port; 0 = any free port.
    std::optional<std::uint16_t> observerPort;
    /// A third port on the same robot for the instructor's desk: it writes the faults, the
    /// parameters and HOLD, and is refused the student's commands (the move block, the
    /// outputs) with exception 02. None = no instructor port; 0 = any free port.
    std::optional<std::uint16_t> instructorPort;
    std::uint8_t unitId = core::regs::kDefaultUnitId;
    /// Simulated seconds per wall-clock second; 0 = instant (targets reached at once).
    double timeFactor = 1.0;
    /// Clients per port: the main, observer and instructor ports have a cap each, so watchers
    /// cannot lock the students out nor the other way round.
    int maxConnections = 16;
    /// A connection whose current incomplete frame is this old is closed [ms]: the age of the
    /// frame being received, not of the connection, so a client whose writes end mid-frame is
    /// never closed while its frames keep completing.
    int frameTimeoutMs = 2000;
    /// A connection that sends no request this long is closed [ms]; 0 = never. The pendant
    /// polls continuously, so only forgotten or stuck clients are idle this long.
    int idleTimeoutMs = 300000;
    /// A connection that has not sent one complete request this long after connecting is
    /// closed [ms]; 0 = never. At the connection cap a newcomer takes the place of the
    /// longest-idle connection that has sent no request yet or none for this long, so silent
    /// sockets cannot lock a real client out.
    int firstRequestTimeoutMs = 5000;
    /// A connection that does not read its replies is no longer read from once more than
    /// VirtualRobotServer::kMaxUnsentBytes wait for it; if none of them leaves for this long,
    /// it is closed [ms].
    int unreadTimeoutMs = 10000;
    core::regs::WordOrder wordOrder = core::regs::WordOrder::ABCD;
    /// Robots of a deltasim lab server, on ports port, port+1, … (each robot's own server
    /// ignores it; deltasim starts this many).
    int robots = 1;

    /// deltasim's defaults: the lab robot with one part on its table.
    static SimConfig labDefaults();
};

struct SimConfigResult {
    SimConfig config;
    QString error; ///< empty when ok, else "FILE: what is wrong"

    bool ok() const { return error.isEmpty(); }
};

/// Reads `path` over `base`: keys present in the file replace base's values.
SimConfigResult loadSimConfig(const QString& path,
                              const SimConfig& base = SimConfig::labDefaults());
/// Same from bytes; `name` prefixes error messages.
SimConfigResult parseSimConfig(const QByteArray& json, const QString& name,
                               const SimConfig& base = SimConfig::labDefaults());

} // namespace deltalab::sim
