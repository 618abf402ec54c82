#include <utility>

#include <deltalab/core/enum_names.h>
#include <deltalab/core/replay_engine.h>

namespace deltalab::core {

const char* toString(ReplayState state) {
    static constexpr EnumName<ReplayState> kNames[] = {
        {ReplayState::Idle, "idle"},          {ReplayState::Running, "running"},
        {ReplayState::Pausing, "pausing"},    {ReplayState::Paused, "paused"},
        {ReplayState::LinkLost, "link lost"}, {ReplayState::Finished, "finished"},
        {ReplayState::Stopped, "stopped"},    {ReplayState::Failed, "failed"}};
    return nameOf(state, kNames);
}

const char* toString(ReplayResult result) {
    // Sentences rather than names: a switch, so that the compiler names a result left out.
    switch (result) {
    case ReplayResult::Ok: return "ok";
    case ReplayResult::InvalidState: return "not possible in this state";
    case ReplayResult::LinkDown: return "the link is down";
    case ReplayResult::EmptyList: return "the point list is empty";
    case ReplayResult::InvalidPoint: return "a point is not usable";
    case ReplayResult::Busy: return "another source moves the robot";
    }
    return "?";
}

std::string ReplayEvent::describe() const {
    std::string prefix;
    if (loops != 1) {
        prefix =
            "loop " + std::to_string(loop) +
            (loops == ReplayOptions::kForever ? std::string() : " of " + std::to_string(loops)) +
            ": ";
    }
    const std::string rowText =
        "row " + std::to_string(row + 1) + " of " + std::to_string(rowCount);
    switch (type) {
    case ReplayEventType::PointSent: return prefix + rowText + " sent";
    case ReplayEventType::PointAccepted: return prefix + rowText + " accepted";
    case ReplayEventType::PointReached: return prefix + rowText + " reached";
    case ReplayEventType::Paused: return prefix + "paused at " + rowText;
    case ReplayEventType::Resumed: return prefix + "resumed at " + rowText;
    case ReplayEventType::LinkLost: return prefix + "link lost at " + rowText;
    case ReplayEventType::LinkRestored: return prefix + "link restored at " + rowText;
    case ReplayEventType::Finished: return "replay finished";
    case ReplayEventType::Stopped: return prefix + "stopped at " + rowText;
    case ReplayEventType::Failed: return "replay failed: " + message;
    }
    return {};
}

bool ReplayEngine::active() const {
    return m_state == ReplayState::Running || m_state == ReplayState::Pausing ||
           m_state == ReplayState::Paused || m_state == ReplayState::LinkLost;
}

ReplayPlace ReplayEngine::place() const {
    ReplayPlace p;
    p.row = m_row;
    p.rowCount = m_points.size();
    p.loop = m_loop;
    p.loops = m_options.loops;
    return p;
}

ReplayProgress ReplayEngine::progress() const {
    ReplayProgress p;
    static_cast<ReplayPlace&>(p) = place();
    p.state = m_state;
    p.pointsReached = m_pointsReached;
    return p;
}

ReplayResult ReplayEngine::start(const PointList& points, const DeltaKinematics& kinematics,
                                 const ReplayOptions& options) {
    if (active()) {
        return ReplayResult::InvalidState;
    }
    if (!m_linkUp) {
        return ReplayResult::LinkDown;
    }
    if (points.empty()) {
        return ReplayResult::EmptyList;
    }
    m_points = points;
    m_options = options;
    m_row = 0;
    m_loop = 1;
    m_pointsReached = 0;
    m_staleEvents = 0;
    m_userPaused = false;
    m_flight = {};
    m_error = {};
    if (options.firstSequence != 0) {
        m_nextSequence = options.firstSequence;
    }
    if (const auto problem = m_points.firstProblem(kinematics)) {
        m_row = problem->row;
        fail(ReplayErrorKind::InvalidPoint, problem->message);
        settle();
        return ReplayResult::InvalidPoint;
    }
    m_state = ReplayState::Running;
    scheduleCurrentRow();
    settle();
    return ReplayResult::Ok;
}

ReplayResult ReplayEngine::pause() {
    switch (m_state) {
    case ReplayState::Running:
        m_userPaused = true;
        if (m_flight.sent) {
            m_state = ReplayState::Pausing; // the robot finishes the move already sent
        } else {
            m_flight = {}; // not sent yet: hold right here
            m_state = ReplayState::Paused;
            notify(ReplayEventType::Paused);
            settle();
        }
        return ReplayResult::Ok;
    case ReplayState::Pausing:
    case ReplayState::Paused:
    case ReplayState::LinkLost:
        m_userPaused = true; // no automatic resume once the link is back
        return ReplayResult::Ok;
    default: return ReplayResult::InvalidState;
    }
}

ReplayResult ReplayEngine::resume() {
    switch (m_state) {
    case ReplayState::Running: return ReplayResult::Ok;
    case ReplayState::Pausing:
        m_userPaused = false;
        m_state = ReplayState::Running;
        notify(ReplayEventType::Resumed);
        settle();
        return ReplayResult::Ok;
    case ReplayState::Paused:
        if (!m_linkUp) {
            return ReplayResult::LinkDown;
        }
        m_userPaused = false;
        m_state = ReplayState::Running;
        notify(ReplayEventType::Resumed);
        scheduleCurrentRow();
        settle();
        return ReplayResult::Ok;
    case ReplayState::LinkLost: return ReplayResult::LinkDown;
    default: return ReplayResult::InvalidState;
    }
}

ReplayResult ReplayEngine::stop() {
    if (!active()) {
        return ReplayResult::InvalidState;
    }
    m_flight = {};
    m_state = ReplayState::Stopped;
    notify(ReplayEventType::Stopped);
    settle();
    return ReplayResult::Ok;
}

bool ReplayEngine::isInFlight(std::uint16_t sequence) const {
    return (m_state == ReplayState::Running || m_state == ReplayState::Pausing) && m_flight.sent &&
           m_flight.sequence == sequence;
}

void ReplayEngine::onTargetAccepted(std::uint16_t sequence) {
    if (!isInFlight(sequence) || m_flight.accepted) {
        ++m_staleEvents;
        return;
    }
    m_flight.accepted = true;
    notify(ReplayEventType::PointAccepted, sequence);
    settle();
}

void ReplayEngine::onTargetRefused(std::uint16_t sequence, const std::string& reason) {
    if (!isInFlight(sequence)) {
        ++m_staleEvents;
        return;
    }
    fail(ReplayErrorKind::TargetRefused, "target refused by the robot: " + reason);
    settle();
}

void ReplayEngine::onReached(std::uint16_t sequence) {
    if (!isInFlight(sequence)) {
        ++m_staleEvents;
        return;
    }
    // A reached for the move in flight also means it was accepted (the replies may cross).
    confirmCurrentRow();
    settle();
}

void ReplayEngine::onLinkLost() {
    m_linkUp = false;
    switch (m_state) {
    case ReplayState::Running:
    case ReplayState::Pausing:
    case ReplayState::Paused:
        // Whatever was in flight is unconfirmed now: it will be sent again, once, later.
        m_flight = {};
        m_state = ReplayState::LinkLost;
        notify(ReplayEventType::LinkLost);
        settle();
        break;
    default: break;
    }
}

void ReplayEngine::onLinkRestored() {
    m_linkUp = true;
    if (m_state != ReplayState::LinkLost) {
        return;
    }
    notify(ReplayEventType::LinkRestored);
    if (m_options.autoResume && !m_userPaused) {
        m_state = ReplayState::Running;
        notify(ReplayEventType::Resumed);
        scheduleCurrentRow();
    } else {
        m_state = ReplayState::Paused;
        notify(ReplayEventType::Paused);
    }
    settle();
}

void ReplayEngine::scheduleCurrentRow() {
    m_flight = {};
    m_flight.pending = true;
}

void ReplayEngine::confirmCurrentRow() {
    const std::uint16_t sequence = m_flight.sequence;
    m_flight = {};
    ++m_pointsReached;
    notify(ReplayEventType::PointReached, sequence);
    if (m_row + 1 < m_points.size()) {
        ++m_row;
    } else if (m_options.loops == ReplayOptions::kForever || m_loop < m_options.loops) {
        ++m_loop;
        m_row = 0;
    } else {
        m_state = ReplayState::Finished;
        notify(ReplayEventType::Finished);
        return;
    }
    if (m_state == ReplayState::Pausing) {
        m_state = ReplayState::Paused;
        notify(ReplayEventType::Paused);
    } else {
        scheduleCurrentRow();
    }
}

void ReplayEngine::fail(ReplayErrorKind kind, const std::string& why) {
    m_flight = {};
    m_state = ReplayState::Failed;
    m_error.kind = kind;
    m_error.row = m_row;
    m_error.label = m_row < m_points.size() ? m_points[m_row].label : std::string();
    m_error.message = "row " + std::to_string(m_row + 1) + " (" + m_error.label + "): " + why;
    notify(ReplayEventType::Failed, 0, m_error.message);
}

void ReplayEngine::notify(ReplayEventType type, std::uint16_t sequence, std::string message) {
    ReplayEvent event;
    static_cast<ReplayPlace&>(event) = place();
    event.type = type;
    event.sequence = sequence;
    event.label = m_row < m_points.size() ? m_points[m_row].label : std::string();
    event.message = std::move(message);
    m_events.push_back(std::move(event));
}

std::uint16_t ReplayEngine::takeSequence() {
    if (m_nextSequence == 0) {
        m_nextSequence = 1; // 0 means "no move" in the completed-sequence register
    }
    const std::uint16_t sequence = m_nextSequence;
    m_nextSequence = static_cast<std::uint16_t>(sequence + 1u);
    return sequence;
}

void ReplayEngine::settle() {
    if (m_settling) {
        return; // a re-entrant call: the outermost settle() picks the work up
    }
    m_settling = true;
    struct Reset {
        bool& flag;
        ~Reset() { flag = false; }
    } reset{m_settling};
    for (;;) {
        // Listeners first, so one that pauses or stops on an event does so before the next send.
        if (!m_events.empty()) {
            const ReplayEvent event = std::move(m_events.front());
            m_events.pop_front();
            if (m_listener) {
                m_listener(event);
            }
            continue;
        }
        if (m_state == ReplayState::Running && m_flight.pending) {
            m_flight.pending = false;
            m_flight.sent = true;
            m_flight.sequence = takeSequence();
            const TaughtPoint point = m_points[m_row]; // copy: the port may re-enter
            notify(ReplayEventType::PointSent, m_flight.sequence);
            m_port.sendJointTarget(point.anglesDeg, point.speedsDegPerS, m_flight.sequence);
            continue;
        }
        break;
    }
}

} // namespace deltalab::core
