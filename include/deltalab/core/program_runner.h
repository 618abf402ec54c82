#pragma once

/// Runs a TP program (docs/design.md §7) on a ProgramRobotPort: a ruckig-style state machine with a
/// step function, no threads, no timers, no sleeping. The owner calls tick(now) periodically
/// (the GUI from a timer, deltactl from its event loop, tests in a loop) and feeds the robot's
/// events; the runner answers by calling the port and the listener.
///
/// States (anything not listed answers InvalidState):
///
///     Idle/Finished/Aborted/Failed --start()--> Running (or Paused at line 1 with startPaused)
///     Running --pause() / PAUSE----> Paused (a move in flight finishes; nothing new is sent)
///     Paused  --resume()-----------> Running        Paused --step()--> one statement, Paused
///     Running/Paused --abort() / ABORT--> Aborted (nothing more is sent)
///     Running --END of the main program or its last line, every output acknowledged--> Finished
///     Running/Paused --run-time error or onLinkLost()--> Failed; error() has the line
///
/// One tick executes statements until one has to wait (a move, a WAIT) or until
/// RunnerOptions::maxStatementsPerTick have run, so a `JMP` loop without motion still returns
/// and abort() stops it. A statement that waits is finished by a later tick or event.
///
/// Motion (see docs/program-language.md for the simplifications):
/// - J: one joint target; every joint at speed% × OVERRIDE of its max speed, scaled so that all
///   arrive together; planned duration from JointMove (trapezoid with the max accelerations).
/// - L: the straight line from the last commanded pose to the target is sampled through IK
///   every RunnerOptions::pathCheckStepMm and every sample is checked BEFORE anything is sent;
///   a sample outside the workspace is a run-time error at the line. It is then streamed as
///   joint targets every streamStepMm, each timed for the tool-tip speed (mm/sec, cm/min).
///   The next stream target is sent when the previous is reached or its planned time is over.
/// - FINE waits for the robot's reached of the last target. CNTk lets the program go on once
///   the target is reached or (1 − k/200) of the move's planned time has passed, so the next
///   motion supersedes the end of this one (a blend by early switching, no corner geometry).
///
/// Outputs (RO/DO, and the end of a PULSE) do not hold the program up: it goes on at once and
/// the robot receives them in program order with the targets (the port's contract). But the
/// program is finished only when every output it wrote was acknowledged (and every PULSE is
/// over); an output refused or lost (onOutputWritten with ok = false, or the link lost while it
/// was unanswered) is a run-time error at the output's own line.
///
/// Signals the robot does not have (ProgramRobotPort::signalProblem: the original register block
/// has only RO[1] and RI[1]) are a run-time error at the line that uses them, raised before
/// anything of the program is sent: start() looks through the whole program (a CALLed program
/// when it is loaded) and the first tick fails at the first such line.
///
/// Sequence numbers: every target carries a fresh one (1…65535, 0 skipped); events of other
/// numbers are stale and ignored. Re-entrancy: event inputs only record what happened, so the
/// port (a synchronous fake) and the listener may call them at any time; tick() called from
/// inside the listener is ignored. Do not call start() from the listener. Single-threaded.

#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <deltalab/core/delta_kinematics.h>
#include <deltalab/core/point_list.h>
#include <deltalab/core/program_robot_port.h>
#include <deltalab/core/tp_syntax.h>

namespace deltalab::core::tp {

enum class RunState { Idle, Running, Paused, Finished, Aborted, Failed };
const char* toString(RunState state); ///< "running", …

enum class RunResult {
    Ok,
    InvalidState, ///< not possible in this state
    LinkDown,     ///< start()/resume()/step() while the link is down
    Busy,         ///< start() while another source moves the robot (link::MotionControl)
};

struct RunnerOptions {
    Eigen::Vector3d maxJointSpeedDegPerS{180.0, 180.0, 180.0}; ///< 100% of a J move [deg/s]
    Eigen::Vector3d jointAccelDegPerS2{720.0, 720.0, 720.0};   ///< for J durations [deg/s²]
    double pathCheckStepMm = 1.0;                              ///< L path: IK check every … [mm]
    double streamStepMm = 5.0;  ///< L path: one joint target every … [mm]
    double waitTimeoutS = 30.0; ///< WAIT cond without TIMEOUT fails after … [s]; 0 = never
    double defaultPulseS = 0.5; ///< RO/DO = PULSE without a width [s]
    std::size_t maxStatementsPerTick = 1000;
    std::size_t maxCallDepth = 32;
    int overridePercent = 100; ///< initial OVERRIDE (1…100)
};

/// Why and where the program stopped with an error.
struct RunError {
    std::string program; ///< /PROG name ("" for a bare list)
    SourcePos pos;       ///< the statement's line (and column)
    std::string message; ///< "P[2] is not reachable: …", "wait timeout after 30 s", "link lost"
    /// "LINE:COL: message".
    std::string toString() const;
};

/// A position register: joint angles [deg] or a Cartesian position [mm] (+ W, P, R, unused).
struct PositionRegister {
    bool joint = false;
    std::array<double, 6> values{}; ///< J1..J3 or X, Y, Z, W, P, R
};

enum class RunEventType {
    LineStarted, ///< a statement begins (the line to highlight)
    TargetSent,  ///< a joint target went to the port (sequence)
    OutputSet,   ///< RO/DO written (message "RO[1]=ON")
    Message,     ///< MESSAGE[text]
    Paused,
    Resumed,
    Finished,
    Aborted,
    Failed, ///< message = error().message
};

struct RunEvent {
    RunEventType type = RunEventType::LineStarted;
    std::string program;
    SourcePos pos;
    std::uint16_t sequence = 0;
    std::string message;
};

/// Gives the parsed program called by `CALL name` (the folder's NAME.ls), or nullopt.
using ProgramLoader = std::function<std::optional<Program>(const std::string& name)>;

class ProgramRunner {
public:
    using Listener = std::function<void(const RunEvent&)>;

    /// The port must outlive the runner.
    ProgramRunner(ProgramRobotPort& port, const DeltaKinematics& kinematics,
                  RunnerOptions options = {});
    ProgramRunner(const ProgramRunner&) = delete;
    ProgramRunner& operator=(const ProgramRunner&) = delete;

    void setListener(Listener listener) { m_listener = std::move(listener); }

    /// Runs `program` from its first line; P[n] come from its /POS, else from `points` (copied).
    /// Registers are kept from the previous run (as on a controller). Check the program first
    /// (TpChecker): errors the checker reports are found here only when reached.
    RunResult start(const Program& program, const PointList& points, ProgramLoader loader = {},
                    bool startPaused = false);
    RunResult pause();
    RunResult resume();
    /// Paused: executes the next statement (a move until it completes), then Paused again.
    RunResult step();
    RunResult abort();
    /// 1…100 [%]; applies to moves started afterwards.
    void setOverride(int percent);

    /// The step function: time `nowS` [s] from any monotonic clock.
    void tick(double nowS);

    // The robot's events.
    void onTargetAccepted(std::uint16_t sequence);
    void onTargetRefused(std::uint16_t sequence, const std::string& reason);
    void onReached(std::uint16_t sequence);
    /// The answer to ProgramRobotPort::setOutput's `write`: acknowledged (ok), or refused or
    /// lost (`reason` says why), which fails the program at the output's line.
    void onOutputWritten(std::uint32_t write, bool ok, const std::string& reason);
    void onLinkLost();
    void onLinkRestored();
    /// Inputs changed: nothing to do now, the next tick re-evaluates a WAIT (kept for symmetry).
    void onInputsChanged() {}

    RunState state() const { return m_state; }
    /// Running or Paused.
    bool active() const { return m_state == RunState::Running || m_state == RunState::Paused; }
    const RunError& error() const { return m_error; }
    /// The program and position of the statement running or next to run.
    const std::string& currentProgram() const;
    SourcePos currentPosition() const { return m_current; }
    std::size_t callDepth() const { return m_stack.size(); }
    double registerValue(int index) const;
    void setRegister(int index, double value) { m_registers[index] = value; }
    void setPositionRegister(int index, const PositionRegister& value) {
        m_posRegisters[index] = value;
    }
    PositionRegister positionRegister(int index) const;
    const std::map<int, double>& registers() const { return m_registers; }
    const std::map<int, PositionRegister>& positionRegisters() const { return m_posRegisters; }
    int overridePercent() const { return m_override; }
    int userFrame() const { return m_userFrame; }
    int userTool() const { return m_userTool; }
    /// Statements completed since start().
    std::size_t statementsExecuted() const { return m_executed; }
    /// Outputs written and not yet acknowledged by the robot.
    std::size_t outputsUnacknowledged() const { return m_outputs.size(); }

private:
    /// A program with its labels and FOR/ENDFOR pairs resolved.
    struct Loaded {
        Program program;
        std::map<int, std::size_t> labels; ///< label → line index
        std::vector<std::size_t> match;    ///< FOR ↔ ENDFOR line index; npos when unmatched
        /// IF … THEN → its ELSE (or ENDIF), ELSE → its ENDIF; npos when unmatched
        std::vector<std::size_t> blockMatch;

        /// Fills labels and match from program.
        void index();
    };
    struct Segment {
        JointAngles angles = JointAngles::Zero();
        Eigen::Vector3d speeds = Eigen::Vector3d::Zero();
        double durationS = 0;
    };
    enum class WaitKind { None, Motion, Time, Condition };
    struct Wait {
        WaitKind kind = WaitKind::None;
        double startS = 0;
        double deadlineS = 0;
        // Motion
        std::vector<Segment> segments;
        std::size_t next = 0; ///< next segment to send
        bool fine = true;
        int cnt = 0;
        std::uint16_t sequence = 0;
        bool inFlight = false;
        bool reached = false;
        double sentS = 0;
        // Condition
        const Statement* statement = nullptr;
        // Motion with Skip,LBL[n]: ends early when the SKIP CONDITION holds, else jumps there
        std::optional<int> skipLabel;
    };
    struct Timer {
        double accumulatedS = 0;
        std::optional<double> sinceS; ///< running since
    };
    struct Pulse {
        IoSignal signal;
        int index;
        double offS;
        std::size_t program; ///< where the PULSE was written (for an error of its end)
        SourcePos pos;
    };
    /// An output written and not yet acknowledged.
    struct PendingOutput {
        std::uint32_t write = 0;
        std::size_t program = 0;
        SourcePos pos;
        std::string text; ///< "RO[1]=ON"
    };

    void run();
    void execute(const Statement& s);
    bool pollWait();
    bool pollMotion();
    void sendSegment();
    void finishStatement();
    void fail(const std::string& message);
    /// fail() at another statement than the current one (an output answered late).
    void failAt(std::size_t program, SourcePos pos, const std::string& message);
    /// Writes an output the robot has: the port call, remembered until it is acknowledged as
    /// written at `program`/`pos`.
    void writeOutput(IoSignal signal, int index, bool on, std::size_t program, SourcePos pos,
                     std::string text);
    /// The first statement of `program` that uses a signal the robot does not have, with the
    /// reason; nullopt when every signal it uses exists.
    std::optional<std::pair<SourcePos, std::string>> missingSignal(const Program& program) const;
    void notify(RunEventType type, std::string message = {}, std::uint16_t sequence = 0);
    std::optional<double> eval(const Expr& e);
    void takeBranch(const Branch& b, std::size_t returnLine);
    bool jumpTo(int label);
    bool call(const std::string& name, std::size_t returnLine, const std::vector<Expr>& args);
    std::optional<double> argument(int index);
    std::optional<double> groupValue(RefKind kind, int index);
    /// Why the robot cannot read or write GI/GO[index] (one of its 8 bits is missing), or nullopt.
    std::optional<std::string> groupProblem(RefKind kind, int index) const;
    /// The same for any I/O reference (RI/DI/RO/DO/GI/GO); nullopt for registers, flags, …
    std::optional<std::string> refProblem(RefKind kind, int index) const;
    void setOutputs(const ins::Output& o);
    void executeTimer(const ins::Timer& t);
    /// FOR at `forLine`: sets its register, or skips past `endForLine` when it would not run.
    void enterFor(const ins::For& f, std::size_t forLine, std::size_t endForLine);
    /// ENDFOR of the FOR at `forLine`: steps the register and loops back while within the end.
    void repeatFor(const ins::For& f, std::size_t forLine);
    bool resolveTarget(const MotionStatement& m, JointAngles* angles);
    bool resolveP(int index, JointAngles* angles);
    /// The joint angles of pose `name`: `values` themselves when `joint` [deg], else x, y, z
    /// [mm] through IK; fails "NAME is not reachable: …" when the robot cannot take them.
    bool resolvePose(const std::string& name, bool joint, const Eigen::Vector3d& values,
                     JointAngles* angles);
    bool startMotion(const MotionStatement& m);
    std::uint16_t takeSequence();

    ProgramRobotPort& m_port;
    DeltaKinematics m_kin;
    RunnerOptions m_options;
    Listener m_listener;
    RunState m_state = RunState::Idle;
    bool m_linkUp = true;
    bool m_inTick = false;
    bool m_stepping = false;
    double m_now = 0;
    double m_pausedAt = 0;
    std::vector<Loaded> m_programs;
    PointList m_points;
    ProgramLoader m_loader;
    struct Frame {
        std::size_t program;
        std::size_t pc;
        std::vector<double> args; ///< AR[1], AR[2], … of the CALL that started it
    };
    std::vector<Frame> m_stack;
    std::map<std::pair<std::size_t, std::size_t>, double> m_forEnd; ///< (program, FOR line) → end
    std::map<int, double> m_registers;
    std::map<int, bool> m_flags;         ///< F[n]
    std::map<int, Timer> m_timers;       ///< TIMER[n]
    std::optional<Expr> m_skipCondition; ///< the last SKIP CONDITION
    int m_payload = 0;
    std::map<int, PositionRegister> m_posRegisters;
    Wait m_wait;
    std::vector<Pulse> m_pulses;
    std::deque<PendingOutput> m_outputs; ///< written, not yet acknowledged, oldest first
    std::uint32_t m_nextWrite = 1;
    /// A signal the robot does not have, found by start(): the first tick fails there.
    std::optional<std::pair<SourcePos, std::string>> m_startProblem;
    JointAngles m_pose = JointAngles::Zero(); ///< last commanded target [deg]
    int m_override = 100;
    int m_userFrame = 0;
    int m_userTool = 0;
    std::uint16_t m_nextSequence = 1;
    std::size_t m_executed = 0;
    SourcePos m_current;
    std::size_t m_currentProgram = 0;
    RunError m_error;
    bool m_failed = false; ///< an error was raised while executing the current statement
};

} // namespace deltalab::core::tp
