#pragma once

/// Replays a PointList on a robot (docs/design.md §1 Position window, §8 `deltactl replay`): send a
/// point, wait until the robot reports "position reached" for that move's sequence number, send
/// the next; pause, resume, stop; N loops or forever; survives a lost link.
///
/// It is a pure state machine in the ruckig style: no threads, no timers, no sleeping. The
/// owner feeds it commands (start/pause/resume/stop) and the robot's events (onTargetAccepted,
/// onTargetRefused, onReached, onLinkLost, onLinkRestored); it answers by calling the RobotPort
/// and the listener. Timeouts are the owner's business (call stop() when one expires).
///
/// States and transitions (anything not listed is ignored or answered InvalidState):
///
///     Idle/Finished/Stopped/Failed --start(valid list, link up)--> Running (row 0 sent)
///                                  --start(invalid point)--------> Failed, nothing sent
///     Running  --reached(seq)--> Running (next row sent) | Finished after the last row/loop
///     Running  --refused(seq)--> Failed (error names the row)
///     Running  --pause()-------> Pausing (the move in flight finishes; nothing new is sent)
///     Pausing  --reached(seq)--> Paused (that row counts as reached) | Finished
///     Pausing  --resume()------> Running (same move still in flight, nothing resent)
///     Paused   --resume()------> Running (next unreached row sent)
///     Running/Pausing/Paused --onLinkLost()--> LinkLost (the move in flight is forgotten)
///     LinkLost --onLinkRestored()--> Running (row resent) when autoResume and the user had not
///                                    paused; else Paused (resume() resends it)
///     any active --stop()--> Stopped
///
/// Exactly-once rule. Every send carries a fresh sequence number (1…65535, 0 skipped); only
/// the reached / accepted / refused of the one move in flight counts, anything else is stale and
/// ignored (staleEvents() counts them). A row advances only on its own reached, and the row
/// pointer never moves back, so a confirmed row is never sent again in this loop. When the link
/// drops before a row's reached arrived, that row is unconfirmed: it is sent once more after the
/// link is back, with a new sequence number, and a late reached of the old number is ignored.
///
/// The robot has no "halt" command in the register map, so pause() and stop() never recall a
/// move already sent: pause holds before the next row, stop sends nothing more.
///
/// Re-entrancy: the port and the listener may call back into the engine (a synchronous fake
/// robot, a listener that pauses on an event). Work triggered that way is queued and run by the
/// outermost call, in order, so the engine never recurses and each listener sees a consistent
/// state. Single-threaded: use it from one thread (the GUI thread or deltactl's main).

#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <string>

#include <deltalab/core/delta_kinematics.h>
#include <deltalab/core/point_list.h>
#include <deltalab/core/robot_port.h>

namespace deltalab::core {

enum class ReplayState {
    Idle,     ///< never started
    Running,  ///< a move is in flight (sent, awaiting accepted / reached)
    Pausing,  ///< paused by the user while a move was in flight; waits for its reached
    Paused,   ///< nothing in flight; resume() sends the next unreached row
    LinkLost, ///< the link dropped; waits for onLinkRestored()
    Finished, ///< every row of every loop reached
    Stopped,  ///< stop() was called
    Failed,   ///< a row failed validation or the robot refused it: see error()
};

/// Short English name, e.g. "link lost".
const char* toString(ReplayState state);

/// Answer of a command.
enum class ReplayResult {
    Ok,
    InvalidState, ///< not possible in this state (e.g. resume() while Idle, start() while Running)
    LinkDown,     ///< start() or resume() while the link is down: nothing sent
    EmptyList,    ///< start() with no rows: nothing to replay
    InvalidPoint, ///< start() with a row that is not a usable pose: see error()
    Busy, ///< start() while another source moves the robot (link::MotionControl): nothing sent
};

const char* toString(ReplayResult result);

struct ReplayOptions {
    static constexpr unsigned kForever = 0;
    /// How many times to run the whole list; kForever (0) repeats until stop().
    unsigned loops = 1;
    /// Resend the current row by itself when the link comes back (unless the user paused).
    bool autoResume = false;
    /// Sequence number of the first move; 0 continues after the engine's last one (starting at
    /// 1). Set it when other code (jogging) also numbers moves on the same link.
    std::uint16_t firstSequence = 0;
};

enum class ReplayEventType {
    PointSent,     ///< row sent with `sequence`
    PointAccepted, ///< the robot accepted row's target
    PointReached,  ///< the robot reached row's target
    Paused,        ///< entered Paused
    Resumed,       ///< back to Running after a pause or a lost link
    LinkLost,
    LinkRestored,
    Finished,
    Stopped,
    Failed, ///< `message` says why (as error().message)
};

/// Where a replay is: the row and the loop, shared by its events and its progress.
struct ReplayPlace {
    std::size_t row = 0;      ///< 0-based row concerned (in flight or next to send)
    std::size_t rowCount = 0; ///< rows in the list
    unsigned loop = 1;        ///< 1-based loop
    unsigned loops = 1;       ///< ReplayOptions::loops (0 = forever)
};

struct ReplayEvent : ReplayPlace {
    ReplayEventType type = ReplayEventType::PointSent;
    std::uint16_t sequence = 0; ///< for PointSent / PointAccepted / PointReached, else 0
    std::string label;          ///< the row's label
    std::string message;        ///< for Failed

    /// One progress line for people, 1-based: "row 3 of 5 reached", with "loop 2 of 3: " in
    /// front when looping ("loop 2: " when forever).
    std::string describe() const;
};

enum class ReplayErrorKind {
    None,
    InvalidPoint,  ///< validation before sending anything
    TargetRefused, ///< the robot refused a row's target
};

struct ReplayError {
    ReplayErrorKind kind = ReplayErrorKind::None;
    std::size_t row = 0; ///< 0-based
    std::string label;
    /// "row 3 (P[3]): target refused by the robot: outside limits"
    std::string message;
};

/// A snapshot for a progress bar or a status line.
struct ReplayProgress : ReplayPlace {
    ReplayState state = ReplayState::Idle;
    std::size_t pointsReached = 0; ///< reached rows over all loops so far
};

class ReplayEngine {
public:
    using Listener = std::function<void(const ReplayEvent&)>;

    /// The port must outlive the engine. The link is assumed up until onLinkLost().
    explicit ReplayEngine(RobotPort& port)
        : m_port(port) {}
    ReplayEngine(const ReplayEngine&) = delete;
    ReplayEngine& operator=(const ReplayEngine&) = delete;

    /// Called for every event, after the engine's state has changed.
    void setListener(Listener listener) { m_listener = std::move(listener); }

    /// Checks every row against `kinematics` (PointList::checkPoint) and, only if all pass,
    /// sends row 0. The list is copied: editing the table afterwards does not change the replay.
    ReplayResult start(const PointList& points, const DeltaKinematics& kinematics,
                       const ReplayOptions& options = {});
    ReplayResult pause();
    ReplayResult resume();
    ReplayResult stop();

    // The robot's events, with the sequence number of the move they concern.
    void onTargetAccepted(std::uint16_t sequence);
    void onTargetRefused(std::uint16_t sequence, const std::string& reason);
    void onReached(std::uint16_t sequence);
    void onLinkLost();
    void onLinkRestored();

    ReplayState state() const { return m_state; }
    /// Running, Pausing, Paused or LinkLost: start() is refused, stop() ends it.
    bool active() const;
    bool linkUp() const { return m_linkUp; }
    /// 0-based row in flight or next to send (the last row once Finished).
    std::size_t currentRow() const { return m_row; }
    /// 1-based loop in progress.
    unsigned currentLoop() const { return m_loop; }
    std::size_t pointsReached() const { return m_pointsReached; }
    /// The sequence number of the move in flight, or 0 when none is.
    std::uint16_t sequenceInFlight() const { return m_flight.sent ? m_flight.sequence : 0; }
    /// Events ignored because they did not concern the move in flight (old sequence numbers).
    std::size_t staleEvents() const { return m_staleEvents; }
    ReplayProgress progress() const;
    const ReplayError& error() const { return m_error; }
    const PointList& points() const { return m_points; }
    const ReplayOptions& options() const { return m_options; }

private:
    ReplayPlace place() const;
    /// The one move the engine waits for.
    struct Flight {
        bool pending = false; ///< the current row must be sent
        bool sent = false;    ///< sent as `sequence`; awaiting accepted / reached
        bool accepted = false;
        std::uint16_t sequence = 0;
    };

    bool isInFlight(std::uint16_t sequence) const;
    void scheduleCurrentRow();
    void confirmCurrentRow();
    void fail(ReplayErrorKind kind, const std::string& why);
    /// Named notify, not emit: this header is included by Qt code, where emit is a macro.
    void notify(ReplayEventType type, std::uint16_t sequence = 0, std::string message = {});
    std::uint16_t takeSequence();
    /// Runs queued listener calls and the pending send until nothing is left (outermost only).
    void settle();

    RobotPort& m_port;
    Listener m_listener;
    PointList m_points;
    ReplayOptions m_options;
    ReplayState m_state = ReplayState::Idle;
    bool m_linkUp = true;
    bool m_userPaused = false; ///< pause() was called and not yet undone by resume()
    std::size_t m_row = 0;
    unsigned m_loop = 1;
    std::size_t m_pointsReached = 0;
    std::size_t m_staleEvents = 0;
    Flight m_flight;
    std::uint16_t m_nextSequence = 1;
    ReplayError m_error;
    std::deque<ReplayEvent> m_events;
    bool m_settling = false;
};

} // namespace deltalab::core
