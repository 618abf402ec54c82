#pragma once

/// Value types that cross the RobotLink thread boundary (queued signals): settings, state,
/// feedback and traffic-log entries. All are plain copyable values.

#include <array>
#include <cstdint>
#include <optional>

#include <QMetaType>
#include <QString>
#include <QVector>

#include <deltalab/core/delta_geometry.h>
#include <deltalab/core/kinematics_types.h>
#include <deltalab/core/register_map.h>

namespace deltalab::link {

/// Where the robot is and how to talk to it.
struct LinkSettings {
    QString host = QStringLiteral("127.0.0.1");
    quint16 port = 502;
    quint8 unitId = core::regs::kDefaultUnitId;
    int pollIntervalMs = 50; ///< feedback poll period [ms] (20 Hz)
    int timeoutMs = 500;     ///< per-request response timeout [ms]
    int retries = 0;         ///< QModbusClient retries per request
    core::regs::WordOrder wordOrder = core::regs::WordOrder::ABCD;
    /// Against a server without the extension block, "reached" is trusted only from a read
    /// sent this long after the target was acknowledged [ms].
    int settleDelayMs = 500;
    int reconnectMinMs = 250;  ///< first reconnect delay [ms]; doubles per failure
    int reconnectMaxMs = 4000; ///< reconnect delay cap [ms]
    /// Consecutive request timeouts after which the connection is dropped and re-opened.
    int maxConsecutiveTimeouts = 3;
    bool autoReconnect = true;
    /// The robot's geometry, when the caller knows it (deltactl's --geometry): on the extended
    /// map every reported x, y, z is then checked against the forward kinematics of the
    /// reported angles, within kPoseCheckToleranceMm. A mismatch (a wrong float word order
    /// garbles both) is a link error. Unset: not checked.
    std::optional<core::DeltaGeometry> geometry;
};

/// How far the robot's reported x, y, z may lie from the forward kinematics of its reported
/// angles [mm]: far above float rounding and encoder noise, far below what a wrong word order
/// makes of them.
constexpr double kPoseCheckToleranceMm = 5.0;

enum class LinkState {
    Disconnected, ///< not connected, and not trying
    Connecting,   ///< first connection attempt in progress
    Connected,    ///< connected and polling
    Reconnecting, ///< lost the robot; retrying with backoff
    /// Gave up, see the reason: autoReconnect off, or the robot's values cannot be trusted
    /// (they do not match: a wrong float word order; or non-finite feedback). Not retried.
    Error,
};

const char* toString(LinkState state);

/// The reason of the Connecting or Reconnecting state at the start of each attempt: the
/// address tried ("127.0.0.1:1502"), no failure. A failed attempt's reason says what failed.
QString attemptReason(const LinkSettings& settings);

/// The Modbus name of an exception code ("illegal data value" for 3); empty for an unknown code.
QString modbusExceptionName(int code);
/// "exception 02 (illegal data address)"; "exception 7F (exception 127)" for an unknown code.
QString modbusExceptionSentence(int code);

/// What the server offers, detected on connect.
enum class MapSupport {
    Unknown,
    /// Only holding 0–5 and coils 0–2 (the original lab robot): what the link assumes of a
    /// server whose input register 21 does not hold core::regs::kMapVersion, or that has no
    /// input registers at all.
    Original,
    /// The DeltaLab map (input registers, sequence numbers, I/O): input register 21 holds a
    /// version from core::regs::kFirstMapVersion to kMapVersion (RobotFeedback::mapVersion).
    Extended,
};

/// One poll's view of the robot. Fields the server does not offer stay zero/false.
struct RobotFeedback {
    MapSupport support = MapSupport::Unknown;
    core::JointAngles anglesDeg = core::JointAngles::Zero(); ///< actual θ [deg]
    Eigen::Vector3d speedsDegPerS = Eigen::Vector3d::Zero(); ///< actual ω [deg/s]
    core::Position positionMm = core::Position::Zero();      ///< actual x, y, z [mm]
    bool hasActuals = false; ///< the three above are from the robot (extension block)
    /// The target the robot holds (holding 0–5 as read back) [deg]: on the original block the
    /// only pose it tells, since it has no actual angles.
    core::JointAngles heldTargetDeg = core::JointAngles::Zero();
    bool hasHeldTarget = false;          ///< heldTargetDeg was read from the robot
    std::uint16_t status = 0;            ///< core::regs::StatusBit flags
    std::uint16_t rejectReason = 0;      ///< core::regs::RejectReason of the last refusal
    std::uint16_t completedSequence = 0; ///< sequence of the last completed move
    /// Input register 21 on the extended map (version 2 has HOLD); 0 on the original block.
    std::uint16_t mapVersion = 0;
    bool effectorOn = false; ///< coil 0
    bool reached = false;    ///< coil 1 as read (not yet trusted for any move)
    bool sensor = false;     ///< coil 2
    std::array<bool, core::regs::kRobotOutputCount> robotOutputs{};     ///< RO[1..8]
    std::array<bool, core::regs::kDigitalOutputCount> digitalOutputs{}; ///< DO[1..16]
    std::array<bool, core::regs::kDigitalInputCount> digitalInputs{};   ///< DI[1..16]
    qint64 timestampMs = 0; ///< when the poll completed (ms since the link started)

    /// The robot has the HOLD coil (core::regs::kCoilHold): map version 2 or later.
    bool hasHoldCoil() const {
        return support == MapSupport::Extended && mapVersion >= core::regs::kHoldMapVersion;
    }
    /// HOLD is on (status bit 5): the robot stands where a HOLD stopped it.
    bool held() const { return (status & core::regs::kStatusHeld) != 0; }
    /// The robot has local control (core::regs::kCoilLocalControl): map version 4 or later.
    bool hasLocalControl() const {
        return support == MapSupport::Extended && mapVersion >= core::regs::kLocalControlMapVersion;
    }
    /// Under local control (status bit 7): the robot's own panel drives it and refuses motion
    /// writes (exception 02).
    bool localControl() const { return (status & core::regs::kStatusLocalControl) != 0; }

    /// Where the robot is, as far as it says [deg]: its actual angles (extension block), else
    /// the target it holds (original block); nullopt before either was read. Motion starts
    /// from here, never from an assumed 0°.
    std::optional<core::JointAngles> poseDeg() const {
        if (hasActuals) {
            return anglesDeg;
        }
        if (hasHeldTarget) {
            return heldTargetDeg;
        }
        return std::nullopt;
    }
};

/// One Modbus request and its outcome, for the traffic log.
struct TrafficEntry {
    qint64 timestampMs = 0; ///< when the request was sent (ms since the link started)
    int functionCode = 0;   ///< 1, 2, 3, 4, 5, 15, 16
    int address = 0;
    int count = 0;
    QVector<quint16> values; ///< registers / coils written (refused or not) or read
    bool ok = false;
    int exceptionCode = 0;  ///< Modbus exception, 0 when none
    QString error;          ///< empty when ok
    double roundTripMs = 0; ///< send → reply [ms]
};

} // namespace deltalab::link

Q_DECLARE_METATYPE(deltalab::link::LinkSettings)
Q_DECLARE_METATYPE(deltalab::link::LinkState)
Q_DECLARE_METATYPE(deltalab::link::MapSupport)
Q_DECLARE_METATYPE(deltalab::link::RobotFeedback)
Q_DECLARE_METATYPE(deltalab::link::TrafficEntry)
