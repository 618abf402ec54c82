#pragma once

/// LabWatch: a light watch over a whole class of robots, for the instructor's dashboard.
///
/// Each robot is read through its observer port with one request — input registers 0–21 (the
/// angles, the position, the status bits, the last completed move, the map version) — on a
/// round-robin schedule: one robot every pollIntervalFor(count) / count ms; on every
/// kCountersEvery-th of its polls a robot with a work cell (map version 3) is also read its
/// parts counters (input 100–103). The whole class costs the lab server at most
/// kMaxRequestsPerSecond requests a second however large it is.
/// The instructor's writes (a fault, HOLD) go to a robot's instructor port, on a connection
/// opened on the first one and kept for the next.
///
/// Threading: a LabWatch lives in the thread that creates it (the GUI thread) and never blocks
/// it. It owns a QThread running a worker that owns every QModbusTcpClient (created in that
/// thread); the public functions post queued calls to it and return at once, and its results
/// come back as this object's signals, emitted in this object's thread. Floats are decoded in
/// the map's default word order (ABCD).

#include <array>
#include <cstdint>
#include <vector>

#include <QObject>
#include <QString>
#include <QThread>
#include <QVector>

namespace deltalab::link {

/// Where one robot of the class answers.
struct WatchedRobot {
    QString host;
    std::uint16_t observerPort = 0;   ///< read-only, polled
    std::uint16_t instructorPort = 0; ///< the instructor's writes; 0 = none
};

/// What one poll of a robot read (input registers 0–21).
struct WatchReading {
    std::array<double, 3> anglesDeg{}; ///< actual θ1..θ3 [deg]
    std::array<double, 3> positionMm{};
    std::uint16_t status = 0; ///< core::regs::StatusBit flags
    std::uint16_t completedSequence = 0;
    std::uint16_t mapVersion = 0;
    /// The work cell's counters (input 100–103: placed, dropped, missed, collisions), read on
    /// every kCountersEvery-th poll of a robot with map version 3 or later; the last ones read
    /// come with every reading. False for a robot without a work cell.
    bool hasCounters = false;
    std::array<std::uint16_t, 4> counters{};
};

/// The watch connection to one robot.
enum class WatchState {
    Connecting,  ///< not answered yet
    Connected,   ///< polled
    Unreachable, ///< the last attempt failed (reason given); tried again kRetryMs later
};

class LabWatchWorker;

class LabWatch : public QObject {
    Q_OBJECT
public:
    /// The most requests a second the polls of a class send together.
    static constexpr int kMaxRequestsPerSecond = 50;
    /// A robot is polled at least this often [ms] (a class of up to 8 robots).
    static constexpr int kFastestPollMs = 200;
    /// A robot's parts counters are read on every this-many-th poll of it.
    static constexpr int kCountersEvery = 5;
    /// …and at most this seldom, for a very large class [ms].
    static constexpr int kSlowestPollMs = 5000;
    /// A robot that cannot be reached is tried again this much later [ms].
    static constexpr int kRetryMs = 2000;
    /// A connection attempt or a request not answered this long fails [ms].
    static constexpr int kTimeoutMs = 1500;

    explicit LabWatch(QObject* parent = nullptr);
    ~LabWatch() override;

    /// How often each robot of a class of `robots` is polled [ms]: kFastestPollMs up to 8
    /// robots, then rising with the count so that the class, counters reads included, stays
    /// within kMaxRequestsPerSecond; at most kSlowestPollMs.
    static int pollIntervalFor(int robots);

    /// Watches `robots` (index i in the signals is robots[i]), instead of any before.
    void watch(const std::vector<WatchedRobot>& robots);
    /// Writes `values` to holding registers from `address` on robot `robot`'s instructor port
    /// (FC16; FC06 for one register). Answered by instructorWriteDone.
    void writeInstructorRegisters(int robot, int address, const QVector<quint16>& values);
    /// Writes one coil on robot `robot`'s instructor port (FC05). Answered by
    /// instructorWriteDone.
    void writeInstructorCoil(int robot, int address, bool on);

signals:
    void readingReceived(int robot, const deltalab::link::WatchReading& reading);
    void stateChanged(int robot, deltalab::link::WatchState state, const QString& reason);
    /// The answer to a write: ok, or why not in one line ("exception 02 …", "no instructor
    /// port", "connection refused").
    void instructorWriteDone(int robot, bool ok, const QString& error);

private:
    QThread m_thread;
    LabWatchWorker* m_worker = nullptr; ///< lives in m_thread; deleted when it finishes
};

} // namespace deltalab::link
