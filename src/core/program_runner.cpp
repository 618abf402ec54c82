#include <algorithm>
#include <cctype>
#include <cmath>

#include <deltalab/core/cartesian_path.h>
#include <deltalab/core/enum_names.h>
#include <deltalab/core/joint_move.h>
#include <deltalab/core/program_runner.h>
#include <deltalab/core/tp_printer.h>

namespace deltalab::core::tp {

namespace {

constexpr std::size_t kNone = static_cast<std::size_t>(-1);
constexpr double kMinSpeedDegPerS = 0.01;  ///< 0 means "robot default" on the wire: never send it
constexpr double kMinSpeedFraction = 0.05; ///< slowest J joint speed, of its limit

bool sameName(const std::string& a, const std::string& b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::toupper(static_cast<unsigned char>(x)) ==
                      std::toupper(static_cast<unsigned char>(y));
           });
}

IoSignal signalOf(RefKind kind) {
    switch (kind) {
    case RefKind::RI: return IoSignal::RI;
    case RefKind::DI:
    case RefKind::GI: return IoSignal::DI;
    case RefKind::DO:
    case RefKind::GO: return IoSignal::DO;
    case RefKind::RO:
    case RefKind::R:
    case RefKind::PR:
    case RefKind::F:
    case RefKind::AR:
    case RefKind::TIMER: return IoSignal::RO;
    }
    return IoSignal::RO;
}

/// Signals in one group: GI[n]/GO[n] are DI/DO[8(n−1)+1 … 8n] (docs/program-language.md).
constexpr int kGroupBits = 8;

/// The signal an I/O reference of kind `kind` reads or writes (a group: its bits'); nullopt for
/// registers, flags, arguments and timers.
std::optional<IoSignal> ioSignalOf(RefKind kind) {
    switch (kind) {
    case RefKind::RI:
    case RefKind::DI:
    case RefKind::RO:
    case RefKind::DO:
    case RefKind::GI:
    case RefKind::GO: return signalOf(kind);
    case RefKind::R:
    case RefKind::PR:
    case RefKind::F:
    case RefKind::AR:
    case RefKind::TIMER: return std::nullopt;
    }
    return std::nullopt;
}

/// The expressions a statement evaluates (conditions, values, FOR bounds, CALL arguments).
std::vector<const Expr*> expressionsOf(const Statement& s) {
    return std::visit(
        Overloaded{
            [](const ins::Call& i) {
                std::vector<const Expr*> out;
                for (const Expr& a : i.args) {
                    out.push_back(&a);
                }
                return out;
            },
            [](const ins::Output& i) { return std::vector<const Expr*>{&i.expr}; },
            [](const ins::RegisterAssign& i) { return std::vector<const Expr*>{&i.value}; },
            [](const ins::PosRegElement& i) { return std::vector<const Expr*>{&i.value}; },
            [](const ins::If& i) { return std::vector<const Expr*>{&i.condition}; },
            [](const ins::Select& i) { return std::vector<const Expr*>{&i.value}; },
            [](const ins::SelectCase& i) { return std::vector<const Expr*>{&i.value}; },
            [](const ins::For& i) {
                return std::vector<const Expr*>{&i.start, &i.end};
            },
            [](const ins::IfThen& i) { return std::vector<const Expr*>{&i.condition}; },
            [](const ins::SkipCondition& i) { return std::vector<const Expr*>{&i.condition}; },
            [](const ins::WaitCondition& i) { return std::vector<const Expr*>{&i.condition}; },
            // No expression in the others. A new kind with one that is missing here is still
            // checked when its expression is evaluated (eval asks signalProblem too).
            [](const auto&) { return std::vector<const Expr*>{}; },
        },
        s.instruction);
}

std::string mm3(const Position& p) {
    return "(" + TpPrinter::number(std::round(p.x() * 1000) / 1000) + ", " +
           TpPrinter::number(std::round(p.y() * 1000) / 1000) + ", " +
           TpPrinter::number(std::round(p.z() * 1000) / 1000) + ") mm";
}

} // namespace

const char* toString(RunState state) {
    static constexpr EnumName<RunState> kNames[] = {
        {RunState::Idle, "idle"},       {RunState::Running, "running"},
        {RunState::Paused, "paused"},   {RunState::Finished, "finished"},
        {RunState::Aborted, "aborted"}, {RunState::Failed, "failed"}};
    return nameOf(state, kNames);
}

std::string RunError::toString() const {
    return std::to_string(pos.line) + ":" + std::to_string(pos.column) + ": " + message;
}

ProgramRunner::ProgramRunner(ProgramRobotPort& port, const DeltaKinematics& kinematics,
                             RunnerOptions options)
    : m_port(port)
    , m_kin(kinematics)
    , m_options(std::move(options))
    , m_override(std::clamp(m_options.overridePercent, 1, 100)) {}

const std::string& ProgramRunner::currentProgram() const {
    static const std::string kNoName;
    return m_currentProgram < m_programs.size() ? m_programs[m_currentProgram].program.name
                                                : kNoName;
}

double ProgramRunner::registerValue(int index) const {
    const auto it = m_registers.find(index);
    return it == m_registers.end() ? 0.0 : it->second;
}

PositionRegister ProgramRunner::positionRegister(int index) const {
    const auto it = m_posRegisters.find(index);
    return it == m_posRegisters.end() ? PositionRegister{} : it->second;
}

void ProgramRunner::setOverride(int percent) {
    m_override = std::clamp(percent, 1, 100);
}

// Labels and FOR/ENDFOR pairs of a loaded program.
void ProgramRunner::Loaded::index() {
    std::vector<std::size_t> open;
    match.assign(program.lines.size(), kNone);
    blockMatch.assign(program.lines.size(), kNone);
    std::vector<std::size_t> blocks; // open IF … THEN, or its ELSE
    for (std::size_t i = 0; i < program.lines.size(); ++i) {
        const Statement& s = program.lines[i].statement;
        if (s.is<ins::IfThen>()) {
            blocks.push_back(i);
        } else if (s.is<ins::Else>() && !blocks.empty()) {
            blockMatch[blocks.back()] = i;
            blocks.back() = i;
        } else if (s.is<ins::EndIf>() && !blocks.empty()) {
            blockMatch[blocks.back()] = i;
            blocks.pop_back();
        }
        if (const ins::Label* l = s.as<ins::Label>()) {
            labels.emplace(l->index, i);
        } else if (s.is<ins::For>()) {
            open.push_back(i);
        } else if (s.is<ins::EndFor>() && !open.empty()) {
            match[i] = open.back();
            match[open.back()] = i;
            open.pop_back();
        }
    }
}

RunResult ProgramRunner::start(const Program& program, const PointList& points,
                               ProgramLoader loader, bool startPaused) {
    if (active()) {
        return RunResult::InvalidState;
    }
    if (!m_linkUp) {
        return RunResult::LinkDown;
    }
    m_programs.clear();
    m_stack.clear();
    m_forEnd.clear();
    m_pulses.clear();
    m_outputs.clear();
    m_timers.clear();
    m_skipCondition.reset();
    m_wait = Wait{};
    m_points = points;
    m_loader = std::move(loader);
    m_error = RunError{};
    m_executed = 0;
    m_stepping = false;
    m_pose = m_port.currentAngles();
    Loaded main;
    main.program = program;
    m_programs.push_back(std::move(main));
    m_programs.back().index();
    m_stack.push_back({0, 0, {}});
    m_currentProgram = 0;
    m_current = program.lines.empty() ? SourcePos{} : program.lines[0].statement.pos;
    m_startProblem = missingSignal(program);
    m_state = startPaused ? RunState::Paused : RunState::Running;
    m_pausedAt = m_now;
    return RunResult::Ok;
}

RunResult ProgramRunner::pause() {
    if (m_state != RunState::Running) {
        return RunResult::InvalidState;
    }
    m_state = RunState::Paused;
    m_pausedAt = m_now;
    notify(RunEventType::Paused);
    return RunResult::Ok;
}

RunResult ProgramRunner::resume() {
    if (m_state != RunState::Paused) {
        return RunResult::InvalidState;
    }
    if (!m_linkUp) {
        return RunResult::LinkDown;
    }
    // Waits do not count paused time.
    const double pausedFor = m_now - m_pausedAt;
    m_wait.startS += pausedFor;
    m_wait.deadlineS += pausedFor;
    m_wait.sentS += pausedFor;
    m_state = RunState::Running;
    notify(RunEventType::Resumed);
    return RunResult::Ok;
}

RunResult ProgramRunner::step() {
    const RunResult r = resume();
    if (r == RunResult::Ok) {
        m_stepping = true;
    }
    return r;
}

RunResult ProgramRunner::abort() {
    if (!active()) {
        return RunResult::InvalidState;
    }
    m_state = RunState::Aborted;
    m_wait = Wait{};
    notify(RunEventType::Aborted);
    return RunResult::Ok;
}

void ProgramRunner::onTargetAccepted(std::uint16_t /*sequence*/) {
    // Acceptance needs no action: a CNT move's early switch is timed from the send.
}

void ProgramRunner::onTargetRefused(std::uint16_t sequence, const std::string& reason) {
    if (m_wait.kind == WaitKind::Motion && m_wait.inFlight && m_wait.sequence == sequence &&
        active()) {
        fail("target refused by the robot: " + reason);
    }
}

void ProgramRunner::onReached(std::uint16_t sequence) {
    if (m_wait.kind == WaitKind::Motion && m_wait.inFlight && m_wait.sequence == sequence) {
        m_wait.reached = true;
    }
}

void ProgramRunner::onOutputWritten(std::uint32_t write, bool ok, const std::string& reason) {
    const auto it = std::find_if(m_outputs.begin(), m_outputs.end(),
                                 [write](const PendingOutput& o) { return o.write == write; });
    if (it == m_outputs.end()) {
        return; // not one of this run's (an earlier run's late answer)
    }
    const PendingOutput output = *it;
    m_outputs.erase(it);
    if (!ok && active()) {
        failAt(output.program, output.pos,
               output.text + " was not acknowledged by the robot: " + reason);
    }
}

void ProgramRunner::onLinkLost() {
    m_linkUp = false;
    if (!active()) {
        return;
    }
    if (!m_outputs.empty()) {
        // The oldest thing unanswered is an output: its line is where the program failed.
        const PendingOutput& output = m_outputs.front();
        failAt(output.program, output.pos, output.text + " was not acknowledged: link lost");
        return;
    }
    fail("link lost");
}

void ProgramRunner::onLinkRestored() {
    m_linkUp = true;
}

void ProgramRunner::notify(RunEventType type, std::string message, std::uint16_t sequence) {
    if (!m_listener) {
        return;
    }
    RunEvent e;
    e.type = type;
    e.program = currentProgram();
    e.pos = m_current;
    e.sequence = sequence;
    e.message = std::move(message);
    m_listener(e);
}

void ProgramRunner::failAt(std::size_t program, SourcePos pos, const std::string& message) {
    m_currentProgram = program;
    m_current = pos;
    fail(message);
}

void ProgramRunner::writeOutput(IoSignal signal, int index, bool on, std::size_t program,
                                SourcePos pos, std::string text) {
    const std::uint32_t write = m_nextWrite;
    m_nextWrite = m_nextWrite == UINT32_MAX ? 1 : m_nextWrite + 1;
    m_outputs.push_back({write, program, pos, std::move(text)});
    m_port.setOutput(signal, index, on, write); // may answer at once (onOutputWritten)
}

std::optional<std::pair<SourcePos, std::string>>
ProgramRunner::missingSignal(const Program& program) const {
    for (const ProgramLine& line : program.lines) {
        const Statement& s = line.statement;
        if (const auto* o = s.as<ins::Output>()) {
            if (auto problem = refProblem(o->io, o->index)) {
                return std::make_pair(s.pos, std::move(*problem));
            }
        }
        // Every expression of the statement, without recursion (expressions may nest deeply).
        std::vector<const Expr*> todo = expressionsOf(s);
        while (!todo.empty()) {
            const Expr* e = todo.back();
            todo.pop_back();
            if (e->kind == ExprKind::Ref) {
                if (auto problem = refProblem(e->ref, e->index)) {
                    return std::make_pair(e->pos.line != 0 ? e->pos : s.pos, std::move(*problem));
                }
            }
            for (const Expr& operand : e->operands) {
                todo.push_back(&operand);
            }
        }
    }
    return std::nullopt;
}

void ProgramRunner::fail(const std::string& message) {
    m_failed = true;
    m_error.program = currentProgram();
    m_error.pos = m_current;
    m_error.message = message;
    m_state = RunState::Failed;
    m_wait = Wait{};
    notify(RunEventType::Failed, message);
}

std::uint16_t ProgramRunner::takeSequence() {
    const std::uint16_t s = m_nextSequence;
    m_nextSequence = static_cast<std::uint16_t>(m_nextSequence == 65535 ? 1 : m_nextSequence + 1);
    return s;
}

void ProgramRunner::tick(double nowS) {
    if (m_inTick) {
        return;
    }
    m_inTick = true;
    m_now = nowS;
    // Pulses end on time whatever the state.
    for (auto it = m_pulses.begin(); it != m_pulses.end();) {
        if (nowS >= it->offS) {
            const Pulse pulse = *it;
            it = m_pulses.erase(it);
            writeOutput(pulse.signal, pulse.index, false, pulse.program, pulse.pos,
                        std::string(toString(pulse.signal)) + "[" + std::to_string(pulse.index) +
                            "]=OFF (end of PULSE)");
        } else {
            ++it;
        }
    }
    if (m_state == RunState::Running) {
        run();
    }
    m_inTick = false;
}

void ProgramRunner::finishStatement() {
    ++m_executed;
    if (m_stepping && m_state == RunState::Running) {
        m_stepping = false;
        m_state = RunState::Paused;
        m_pausedAt = m_now;
        notify(RunEventType::Paused);
    }
}

void ProgramRunner::run() {
    if (m_startProblem) {
        // Nothing has been sent yet: the program fails at the first line it could not run.
        const auto [pos, message] = *m_startProblem;
        m_startProblem.reset();
        failAt(0, pos, message);
        return;
    }
    std::size_t budget = m_options.maxStatementsPerTick;
    while (m_state == RunState::Running) {
        if (m_wait.kind != WaitKind::None) {
            if (!pollWait()) {
                return;
            }
            if (m_state != RunState::Running) {
                return;
            }
            m_wait = Wait{};
            finishStatement();
            continue;
        }
        if (m_stack.empty()) {
            if (!m_outputs.empty() || !m_pulses.empty()) {
                return; // finished only once the robot has every output (and pulses are over)
            }
            m_state = RunState::Finished;
            notify(RunEventType::Finished);
            return;
        }
        Frame& frame = m_stack.back();
        const Loaded& loaded = m_programs[frame.program];
        if (frame.pc >= loaded.program.lines.size()) {
            m_stack.pop_back(); // falling off the end is END
            continue;
        }
        const Statement& s = loaded.program.lines[frame.pc].statement;
        if (s.is<ins::Empty>()) {
            ++frame.pc;
            continue;
        }
        if (budget == 0) {
            return; // yield: the next tick goes on
        }
        --budget;
        m_currentProgram = frame.program;
        m_current = s.pos;
        m_failed = false;
        notify(RunEventType::LineStarted);
        if (m_state != RunState::Running) {
            return; // the listener paused or aborted
        }
        execute(s);
        if (m_wait.kind == WaitKind::None && !m_failed && m_state != RunState::Aborted) {
            finishStatement();
        }
    }
}

bool ProgramRunner::jumpTo(int label) {
    Frame& frame = m_stack.back();
    const Loaded& loaded = m_programs[frame.program];
    const auto it = loaded.labels.find(label);
    if (it == loaded.labels.end()) {
        fail("unknown label LBL[" + std::to_string(label) + "]");
        return false;
    }
    frame.pc = it->second;
    return true;
}

bool ProgramRunner::call(const std::string& name, std::size_t returnLine,
                         const std::vector<Expr>& args) {
    if (m_stack.size() >= m_options.maxCallDepth) {
        fail("CALL " + name + ": call stack deeper than " + std::to_string(m_options.maxCallDepth));
        return false;
    }
    std::vector<double> values; // evaluated in the caller, before its frame changes
    for (const Expr& a : args) {
        const auto v = eval(a);
        if (!v) {
            return false;
        }
        values.push_back(*v);
    }
    std::size_t found = kNone;
    for (std::size_t i = 0; i < m_programs.size(); ++i) {
        if (sameName(m_programs[i].program.name, name)) {
            found = i;
        }
    }
    if (found == kNone) {
        std::optional<Program> program = m_loader ? m_loader(name) : std::nullopt;
        if (!program) {
            fail("unknown program '" + name + "'");
            return false;
        }
        Loaded l;
        l.program = std::move(*program);
        if (l.program.name.empty()) {
            l.program.name = name;
        }
        l.index();
        m_programs.push_back(std::move(l));
        found = m_programs.size() - 1;
        if (const auto problem = missingSignal(m_programs[found].program)) {
            failAt(found, problem->first, problem->second);
            return false;
        }
    }
    m_stack.back().pc = returnLine;
    m_stack.push_back({found, 0, std::move(values)});
    return true;
}

std::optional<double> ProgramRunner::argument(int index) {
    const std::vector<double>& args = m_stack.back().args;
    if (index < 1 || static_cast<std::size_t>(index) > args.size()) {
        fail("AR[" + std::to_string(index) + "] was not passed: the CALL gave " +
             std::to_string(args.size()) + (args.size() == 1 ? " argument" : " arguments"));
        return std::nullopt;
    }
    return args[static_cast<std::size_t>(index - 1)];
}

std::optional<double> ProgramRunner::groupValue(RefKind kind, int index) {
    if (const auto problem = groupProblem(kind, index)) {
        fail(*problem);
        return std::nullopt;
    }
    double value = 0;
    for (int bit = 0; bit < kGroupBits; ++bit) {
        if (m_port.readSignal(signalOf(kind), (index - 1) * kGroupBits + bit + 1)) {
            value += std::ldexp(1.0, bit);
        }
    }
    return value;
}

std::optional<std::string> ProgramRunner::groupProblem(RefKind kind, int index) const {
    for (int bit = 0; bit < kGroupBits; ++bit) {
        if (auto problem =
                m_port.signalProblem(signalOf(kind), (index - 1) * kGroupBits + bit + 1)) {
            return std::string(toString(kind)) + "[" + std::to_string(index) + "]: " + *problem;
        }
    }
    return std::nullopt;
}

std::optional<std::string> ProgramRunner::refProblem(RefKind kind, int index) const {
    if (kind == RefKind::GI || kind == RefKind::GO) {
        return groupProblem(kind, index);
    }
    if (const auto signal = ioSignalOf(kind)) {
        return m_port.signalProblem(*signal, index);
    }
    return std::nullopt;
}

void ProgramRunner::setOutputs(const ins::Output& o) {
    if (const auto problem = refProblem(o.io, o.index)) {
        fail(*problem);
        return;
    }
    const std::string text = TpPrinter::statement(Statement{{}, o});
    if (o.value == OutputValue::Expression) {
        const auto v = eval(o.expr);
        if (!v) {
            return;
        }
        if (o.io == RefKind::GO) {
            if (*v < 0 || *v > 255 || *v != std::floor(*v)) {
                fail("GO[" + std::to_string(o.index) + "]=" + TpPrinter::number(*v) +
                     ": a group output takes a whole number 0..255");
                return;
            }
            const auto bits = static_cast<unsigned>(*v);
            for (int bit = 0; bit < kGroupBits && !m_failed; ++bit) {
                writeOutput(IoSignal::DO, (o.index - 1) * kGroupBits + bit + 1,
                            ((bits >> bit) & 1u) != 0, m_currentProgram, m_current, text);
            }
        } else if (o.io == RefKind::F) {
            m_flags[o.index] = *v != 0;
        } else {
            writeOutput(signalOf(o.io), o.index, *v != 0, m_currentProgram, m_current, text);
        }
        if (!m_failed) {
            notify(RunEventType::OutputSet, text);
        }
        return;
    }
    const bool on = o.value != OutputValue::Off;
    if (o.io == RefKind::F) {
        m_flags[o.index] = on;
        return;
    }
    const IoSignal signal = signalOf(o.io);
    writeOutput(signal, o.index, on, m_currentProgram, m_current, text);
    if (m_failed) {
        return; // refused at once
    }
    if (o.value == OutputValue::Pulse) {
        m_pulses.push_back({signal, o.index, m_now + o.pulseS.value_or(m_options.defaultPulseS),
                            m_currentProgram, m_current});
    }
    notify(RunEventType::OutputSet, text);
}

void ProgramRunner::executeTimer(const ins::Timer& t) {
    Timer& timer = m_timers[t.index];
    switch (t.op) {
    case TimerOp::Start:
        if (!timer.sinceS) {
            timer.sinceS = m_now;
        }
        break;
    case TimerOp::Stop:
        if (timer.sinceS) {
            timer.accumulatedS += m_now - *timer.sinceS;
            timer.sinceS.reset();
        }
        break;
    case TimerOp::Reset: timer = Timer{}; break;
    }
}

void ProgramRunner::takeBranch(const Branch& b, std::size_t returnLine) {
    if (b.call) {
        call(b.program, returnLine, b.args);
    } else {
        jumpTo(b.label);
    }
}

std::optional<double> ProgramRunner::eval(const Expr& e) {
    switch (e.kind) {
    case ExprKind::Number:
    case ExprKind::OnOff: return e.number;
    case ExprKind::Ref:
        switch (e.ref) {
        case RefKind::R: return registerValue(e.index);
        case RefKind::PR: {
            if (e.element < 1 || e.element > 6) {
                fail("PR element " + std::to_string(e.element) + " is outside 1..6");
                return std::nullopt;
            }
            return positionRegister(e.index).values[static_cast<std::size_t>(e.element - 1)];
        }
        case RefKind::F: {
            const auto it = m_flags.find(e.index);
            return it != m_flags.end() && it->second ? 1.0 : 0.0;
        }
        case RefKind::GI:
        case RefKind::GO: return groupValue(e.ref, e.index);
        case RefKind::AR: return argument(e.index);
        case RefKind::TIMER: {
            const auto it = m_timers.find(e.index);
            if (it == m_timers.end()) {
                return 0.0;
            }
            return it->second.accumulatedS + (it->second.sinceS ? m_now - *it->second.sinceS : 0);
        }
        case RefKind::RI:
        case RefKind::DI:
        case RefKind::RO:
        case RefKind::DO:
            if (const auto problem = m_port.signalProblem(signalOf(e.ref), e.index)) {
                fail(*problem);
                return std::nullopt;
            }
            return m_port.readSignal(signalOf(e.ref), e.index) ? 1.0 : 0.0;
        }
        return std::nullopt;
    case ExprKind::Paren: return eval(e.operands[0]);
    case ExprKind::Negate: {
        const auto v = eval(e.operands[0]);
        return v ? std::optional<double>(-*v) : std::nullopt;
    }
    case ExprKind::Not: {
        const auto v = eval(e.operands[0]);
        return v ? std::optional<double>(*v == 0 ? 1.0 : 0.0) : std::nullopt;
    }
    case ExprKind::Binary: {
        const auto a = eval(e.operands[0]);
        if (!a) {
            return std::nullopt;
        }
        const auto b = eval(e.operands[1]);
        if (!b) {
            return std::nullopt;
        }
        const double x = *a, y = *b;
        switch (e.op) {
        case BinaryOp::Add: return x + y;
        case BinaryOp::Sub: return x - y;
        case BinaryOp::Mul: return x * y;
        case BinaryOp::Div:
        case BinaryOp::IntDiv:
        case BinaryOp::Mod:
            if (y == 0) {
                fail("division by zero");
                return std::nullopt;
            }
            if (e.op == BinaryOp::Div) {
                return x / y;
            }
            if (e.op == BinaryOp::IntDiv) {
                return std::trunc(x / y);
            }
            return std::fmod(std::trunc(x), std::trunc(y));
        case BinaryOp::Eq: return x == y ? 1.0 : 0.0;
        case BinaryOp::Ne: return x != y ? 1.0 : 0.0;
        case BinaryOp::Lt: return x < y ? 1.0 : 0.0;
        case BinaryOp::Le: return x <= y ? 1.0 : 0.0;
        case BinaryOp::Gt: return x > y ? 1.0 : 0.0;
        case BinaryOp::Ge: return x >= y ? 1.0 : 0.0;
        case BinaryOp::And: return x != 0 && y != 0 ? 1.0 : 0.0;
        case BinaryOp::Or: return x != 0 || y != 0 ? 1.0 : 0.0;
        }
        return std::nullopt;
    }
    }
    return std::nullopt;
}

bool ProgramRunner::resolvePose(const std::string& name, bool joint, const Eigen::Vector3d& values,
                                JointAngles* angles) {
    if (joint) {
        const FkResult fk = m_kin.forward(values);
        if (!fk.ok()) {
            fail(name + " is not reachable: " + m_kin.describe(fk));
            return false;
        }
        *angles = values;
        return true;
    }
    const IkResult ik = m_kin.inverse(values);
    if (!ik.ok()) {
        fail(name + " is not reachable: " + m_kin.describe(ik));
        return false;
    }
    *angles = ik.angles;
    return true;
}

bool ProgramRunner::resolveP(int index, JointAngles* angles) {
    const std::string name = "P[" + std::to_string(index) + "]";
    const Program& program = m_programs[m_stack.back().program].program;
    if (!program.positions.empty()) {
        const PositionEntry* p = program.position(index);
        if (!p || !p->taught) {
            fail(name + " is not taught");
            return false;
        }
        return resolvePose(name, p->joint, p->values, angles);
    }
    const TaughtPoint* row =
        index >= 1 ? m_points.at(static_cast<std::size_t>(index - 1)) : nullptr;
    if (!row) {
        fail(name + " is not taught");
        return false;
    }
    return resolvePose(name, true, row->anglesDeg, angles);
}

bool ProgramRunner::resolveTarget(const MotionStatement& m, JointAngles* angles) {
    if (!m.target.positionRegister) {
        if (!resolveP(m.target.index, angles)) {
            return false;
        }
    } else {
        const PositionRegister pr = positionRegister(m.target.index);
        if (!resolvePose("PR[" + std::to_string(m.target.index) + "]", pr.joint,
                         Eigen::Vector3d(pr.values[0], pr.values[1], pr.values[2]), angles)) {
            return false;
        }
    }
    // Tool_Offset is in the tool frame, which on the delta's effector has the base frame's
    // axes (UTOOL is recorded, not applied): both offsets add x, y, z.
    for (const auto& [pr, what] :
         {std::pair{m.offsetPr, "Offset"}, std::pair{m.toolOffsetPr, "Tool_Offset"}}) {
        if (!pr) {
            continue;
        }
        const PositionRegister offset = positionRegister(*pr);
        if (offset.joint) {
            fail(std::string(what) + ",PR[" + std::to_string(*pr) +
                 "] holds joint angles, not x, y, z");
            return false;
        }
        const Position p = m_kin.forward(*angles).position +
                           Position(offset.values[0], offset.values[1], offset.values[2]);
        const IkResult ik = m_kin.inverse(p);
        if (!ik.ok()) {
            fail("the offset target " + mm3(p) + " is not reachable: " + m_kin.describe(ik));
            return false;
        }
        *angles = ik.angles;
    }
    return true;
}

bool ProgramRunner::startMotion(const MotionStatement& m) {
    JointAngles target;
    if (!resolveTarget(m, &target)) {
        return false;
    }
    // Moves start where the robot is (after a CNT move, part-way along it), not at the last
    // target: joint speeds are synchronised over the real distances.
    const JointAngles start = m_port.currentAngles();
    double speed = m.speed;
    if (m.speedRegister) {
        speed = registerValue(*m.speedRegister);
        const std::string r = "R[" + std::to_string(*m.speedRegister) + "]";
        if (!(speed > 0)) {
            fail("the speed " + r + " = " + TpPrinter::number(speed) + " must be greater than 0");
            return false;
        }
        if (m.type == MotionType::Joint && speed > 100) {
            fail("the J speed " + r + " = " + TpPrinter::number(speed) + "% is above 100%");
            return false;
        }
    }
    if (m.skipLabel && !m_skipCondition) {
        fail("Skip,LBL[" + std::to_string(*m.skipLabel) + "] without a SKIP CONDITION before it");
        return false;
    }
    Wait w;
    w.kind = WaitKind::Motion;
    w.skipLabel = m.skipLabel;
    w.fine = m.fine;
    w.cnt = m.cnt;
    w.startS = m_now;
    if (m.type == MotionType::Joint) {
        JointMoveLimits limits;
        limits.speedDegPerS = m_options.maxJointSpeedDegPerS * (speed / 100.0) * m_override / 100.0;
        limits.accelDegPerS2 = m_options.jointAccelDegPerS2;
        const Eigen::Vector3d delta = (target - start).cwiseAbs();
        // Synchronised: the slowest joint at its limit, the others slower so all arrive together.
        double slowest = 0;
        for (Eigen::Index i = 0; i < 3; ++i) {
            slowest = std::max(slowest, delta[i] / limits.speedDegPerS[i]);
        }
        Segment seg;
        seg.angles = target;
        for (Eigen::Index i = 0; i < 3; ++i) {
            // A floor of 5% of the limit: a joint that hardly moves never crawls if the
            // robot's reported pose lags a little.
            seg.speeds[i] = slowest > 0 ? std::max(delta[i] / slowest,
                                                   kMinSpeedFraction * limits.speedDegPerS[i])
                                        : limits.speedDegPerS[i];
        }
        const auto plan = JointMove::plan(start, target, limits);
        seg.durationS = plan ? plan->durationS() : slowest;
        w.segments.push_back(seg);
    } else {
        const double mmPerS =
            (m.unit == SpeedUnit::CmPerMin ? speed * 10.0 / 60.0 : speed) * m_override / 100.0;
        const FkResult from = m_kin.forward(start);
        if (!from.ok()) {
            fail("the robot's pose is not a valid start for a linear move: " +
                 m_kin.describe(from));
            return false;
        }
        const Position to = m_kin.forward(target).position;
        const PathResult path =
            sampleLinearPath(m_kin, from.position, to, m_options.pathCheckStepMm);
        if (!path.ok()) {
            fail("position not reachable: the straight path leaves the workspace at " +
                 mm3(path.failedPosition) + ": " + m_kin.describe(path.failure));
            return false;
        }
        // Stream targets every streamStepMm along the checked samples (the last one included).
        Position last = from.position;
        JointAngles lastAngles = start;
        for (std::size_t i = 1; i < path.samples.size(); ++i) {
            const PathSample& s = path.samples[i];
            const double d = (s.position - last).norm();
            if (d + 1e-9 < m_options.streamStepMm && i + 1 < path.samples.size()) {
                continue;
            }
            Segment seg;
            seg.angles = s.angles;
            seg.durationS = d / mmPerS;
            for (Eigen::Index k = 0; k < 3; ++k) {
                const double dq = std::abs(s.angles[k] - lastAngles[k]);
                seg.speeds[k] = seg.durationS > 0 ? std::max(dq / seg.durationS, kMinSpeedDegPerS)
                                                  : m_options.maxJointSpeedDegPerS[k];
            }
            w.segments.push_back(seg);
            last = s.position;
            lastAngles = s.angles;
        }
    }
    m_wait = std::move(w);
    m_pose = target;
    sendSegment();
    return true;
}

void ProgramRunner::sendSegment() {
    if (m_wait.next >= m_wait.segments.size()) {
        return;
    }
    const Segment& seg = m_wait.segments[m_wait.next++];
    m_wait.sequence = takeSequence();
    m_wait.inFlight = true;
    m_wait.reached = false;
    m_wait.sentS = m_now;
    const std::uint16_t seq = m_wait.sequence;
    notify(RunEventType::TargetSent, {}, seq);
    m_port.sendJointTarget(seg.angles, seg.speeds, seq);
}

bool ProgramRunner::pollMotion() {
    if (m_wait.segments.empty()) {
        return true;
    }
    if (m_wait.skipLabel) {
        // Skip,LBL[n]: the move ends where the robot is once the condition holds (the next
        // line runs); a move that ends without it jumps to LBL[n].
        const auto v = eval(*m_skipCondition);
        if (!v) {
            return false;
        }
        if (*v != 0) {
            const JointAngles here = m_port.currentAngles();
            m_wait.segments.resize(m_wait.next);
            m_pose = here;
            m_wait.sequence = takeSequence();
            notify(RunEventType::TargetSent, {}, m_wait.sequence);
            m_port.sendJointTarget(here, m_options.maxJointSpeedDegPerS, m_wait.sequence);
            return true;
        }
        if (m_wait.next == m_wait.segments.size() && m_wait.reached) {
            const int label = *m_wait.skipLabel;
            m_wait.skipLabel.reset();
            jumpTo(label);
            return true;
        }
    }
    const Segment& seg = m_wait.segments[m_wait.next - 1];
    const bool last = m_wait.next == m_wait.segments.size();
    const double elapsed = m_now - m_wait.sentS;
    if (!last) {
        if (m_wait.reached || elapsed >= seg.durationS) {
            sendSegment();
        }
        return false;
    }
    if (m_wait.reached) {
        return true;
    }
    return !m_wait.fine && elapsed >= seg.durationS * (1.0 - m_wait.cnt / 200.0);
}

bool ProgramRunner::pollWait() {
    switch (m_wait.kind) {
    case WaitKind::None: return true;
    case WaitKind::Motion: return pollMotion();
    case WaitKind::Time: return m_now >= m_wait.deadlineS;
    case WaitKind::Condition: {
        const ins::WaitCondition& w = m_wait.statement->get<ins::WaitCondition>();
        const auto v = eval(w.condition);
        if (!v) {
            return false;
        }
        if (*v != 0) {
            return true;
        }
        const double timeout = m_options.waitTimeoutS;
        if (timeout > 0 && m_now - m_wait.startS >= timeout) {
            if (w.timeout) {
                jumpTo(w.timeout->label);
                return true;
            }
            fail("wait timeout after " + TpPrinter::number(timeout) + " s");
        }
        return false;
    }
    }
    return true;
}

void ProgramRunner::enterFor(const ins::For& f, std::size_t forLine, std::size_t endForLine) {
    const auto from = eval(f.start);
    const auto to = from ? eval(f.end) : std::nullopt;
    if (!to) {
        return;
    }
    Frame& frame = m_stack.back();
    m_registers[f.index] = *from;
    m_forEnd[{frame.program, forLine}] = *to;
    if (f.downTo ? *from < *to : *from > *to) {
        frame.pc = endForLine + 1;
    }
}

void ProgramRunner::repeatFor(const ins::For& f, std::size_t forLine) {
    Frame& frame = m_stack.back();
    const double end = m_forEnd[{frame.program, forLine}];
    const double next = registerValue(f.index) + (f.downTo ? -1 : 1);
    m_registers[f.index] = next;
    if (f.downTo ? next >= end : next <= end) {
        frame.pc = forLine + 1;
    }
}

void ProgramRunner::execute(const Statement& s) {
    Frame& frame = m_stack.back();
    const std::size_t here = frame.pc;
    const Loaded& loaded = m_programs[frame.program];
    frame.pc = here + 1;
    // The line this block statement pairs with in `pairs` (loaded.match or loaded.blockMatch);
    // nullopt after failing with `unpaired` when it has none.
    const auto pairedLine = [&](const std::vector<std::size_t>& pairs,
                                const char* unpaired) -> std::optional<std::size_t> {
        if (pairs[here] == kNone) {
            fail(unpaired);
            return std::nullopt;
        }
        return pairs[here];
    };
    switch (s.kind()) {
    case StatementKind::Empty:
    case StatementKind::Comment:
    case StatementKind::Disabled:
    case StatementKind::Label: break;
    case StatementKind::Invalid: fail("syntax error"); break;
    case StatementKind::Jump: jumpTo(s.get<ins::Jump>().label); break;
    case StatementKind::Call:
        call(s.get<ins::Call>().program, here + 1, s.get<ins::Call>().args);
        break;
    case StatementKind::End: m_stack.pop_back(); break;
    case StatementKind::Abort:
        m_state = RunState::Aborted;
        notify(RunEventType::Aborted);
        break;
    case StatementKind::Pause:
        m_state = RunState::Paused;
        m_pausedAt = m_now;
        m_stepping = false;
        notify(RunEventType::Paused);
        break;
    case StatementKind::Message: notify(RunEventType::Message, s.get<ins::Message>().text); break;
    case StatementKind::Motion: startMotion(s.get<ins::Motion>()); break;
    case StatementKind::UFrame: m_userFrame = s.get<ins::UFrame>().index; break;
    case StatementKind::UTool: m_userTool = s.get<ins::UTool>().index; break;
    case StatementKind::Override: setOverride(s.get<ins::Override>().percent); break;
    case StatementKind::Output: setOutputs(s.get<ins::Output>()); break;
    case StatementKind::RegisterAssign: {
        const ins::RegisterAssign& r = s.get<ins::RegisterAssign>();
        if (const auto v = eval(r.value)) {
            m_registers[r.index] = *v;
        }
        break;
    }
    case StatementKind::PosRegAssign: {
        const ins::PosRegAssign& a = s.get<ins::PosRegAssign>();
        PositionRegister pr;
        switch (a.source) {
        case PosRegSource::Jpos:
        case PosRegSource::Lpos: {
            const JointAngles angles = m_port.currentAngles();
            pr.joint = a.source == PosRegSource::Jpos;
            const Eigen::Vector3d v = pr.joint ? angles : m_kin.forward(angles).position;
            pr.values = {v.x(), v.y(), v.z(), 0, 0, 0};
            break;
        }
        case PosRegSource::P: {
            const Program& program = loaded.program;
            const PositionEntry* p =
                program.positions.empty() ? nullptr : program.position(a.sourceIndex);
            if (p && !p->joint) {
                pr.values = {p->values.x(),      p->values.y(),      p->values.z(),
                             p->orientation.x(), p->orientation.y(), p->orientation.z()};
            } else {
                JointAngles angles;
                if (!resolveP(a.sourceIndex, &angles)) {
                    return;
                }
                pr.joint = true;
                pr.values = {angles.x(), angles.y(), angles.z(), 0, 0, 0};
            }
            break;
        }
        case PosRegSource::PR: pr = positionRegister(a.sourceIndex); break;
        }
        m_posRegisters[a.index] = pr;
        break;
    }
    case StatementKind::PosRegElement: {
        const ins::PosRegElement& e = s.get<ins::PosRegElement>();
        if (const auto v = eval(e.value)) {
            if (e.element < 1 || e.element > 6) {
                fail("PR element " + std::to_string(e.element) + " is outside 1..6");
                return;
            }
            m_posRegisters[e.index].values[static_cast<std::size_t>(e.element - 1)] = *v;
        }
        break;
    }
    case StatementKind::If: {
        const ins::If& i = s.get<ins::If>();
        const auto v = eval(i.condition);
        if (!v || *v == 0) {
            break;
        }
        if (i.assignment.empty()) {
            takeBranch(i.branch, here + 1);
        } else if (const auto* r = i.assignment.front().as<ins::RegisterAssign>()) {
            if (const auto value = eval(r->value)) {
                m_registers[r->index] = *value;
            }
        } else if (const auto* e = i.assignment.front().as<ins::PosRegElement>()) {
            if (const auto value = eval(e->value); value && e->element >= 1 && e->element <= 6) {
                m_posRegisters[e->index].values[static_cast<std::size_t>(e->element - 1)] = *value;
            }
        } else if (const auto* o = i.assignment.front().as<ins::Output>()) {
            setOutputs(*o);
        }
        break;
    }
    case StatementKind::Select: {
        const double value = registerValue(s.get<ins::Select>().index);
        std::size_t end = here + 1;
        const auto& lines = loaded.program.lines;
        while (end < lines.size() && (lines[end].statement.is<ins::SelectCase>() ||
                                      lines[end].statement.is<ins::SelectElse>() ||
                                      lines[end].statement.is<ins::Empty>())) {
            ++end;
        }
        frame.pc = end;
        for (std::size_t i = here; i < end; ++i) {
            const Statement& c = lines[i].statement;
            // The SELECT's own case, then each `=value,` case, then ELSE.
            const Expr* caseValue = nullptr;
            const Branch* branch = nullptr;
            if (const ins::Select* sel = c.as<ins::Select>()) {
                caseValue = &sel->value;
                branch = &sel->branch;
            } else if (const ins::SelectCase* sc = c.as<ins::SelectCase>()) {
                caseValue = &sc->value;
                branch = &sc->branch;
            } else if (const ins::SelectElse* se = c.as<ins::SelectElse>()) {
                branch = &se->branch;
            } else {
                continue; // a blank line inside the block
            }
            bool match = caseValue == nullptr;
            if (!match) {
                const auto v = eval(*caseValue);
                if (!v) {
                    return;
                }
                match = *v == value;
            }
            if (match) {
                takeBranch(*branch, end);
                break;
            }
        }
        break;
    }
    case StatementKind::SelectCase:
    case StatementKind::SelectElse:
        break; // only reached by falling through a SELECT block: its cases were tried there
    case StatementKind::For:
        if (const auto endFor = pairedLine(loaded.match, "FOR without ENDFOR")) {
            enterFor(s.get<ins::For>(), here, *endFor);
        }
        break;
    case StatementKind::EndFor:
        if (const auto forLine = pairedLine(loaded.match, "ENDFOR without FOR")) {
            repeatFor(loaded.program.lines[*forLine].statement.get<ins::For>(), *forLine);
        }
        break;
    case StatementKind::IfThen: {
        const auto other = pairedLine(loaded.blockMatch, "IF … THEN without ENDIF");
        if (!other) {
            return;
        }
        const auto v = eval(s.get<ins::IfThen>().condition);
        if (v && *v == 0) {
            frame.pc = *other + 1; // past the ELSE (its block runs) or the ENDIF
        }
        break;
    }
    case StatementKind::Else: {
        // Reached at the end of the THEN block: skip the ELSE block.
        if (const auto endIf = pairedLine(loaded.blockMatch, "ELSE without ENDIF")) {
            frame.pc = *endIf + 1;
        }
        break;
    }
    case StatementKind::EndIf: break;
    case StatementKind::Payload: m_payload = s.get<ins::Payload>().index; break;
    case StatementKind::UserAlarm:
        fail("UALM[" + std::to_string(s.get<ins::UserAlarm>().index) + "]: user alarm");
        break;
    case StatementKind::Timer: executeTimer(s.get<ins::Timer>()); break;
    case StatementKind::SkipCondition:
        m_skipCondition = s.get<ins::SkipCondition>().condition;
        break;
    case StatementKind::WaitTime:
        m_wait = Wait{};
        m_wait.kind = WaitKind::Time;
        m_wait.startS = m_now;
        m_wait.deadlineS = m_now + s.get<ins::WaitTime>().seconds;
        break;
    case StatementKind::WaitCondition: {
        const auto v = eval(s.get<ins::WaitCondition>().condition);
        if (!v || *v != 0) {
            break;
        }
        m_wait = Wait{};
        m_wait.kind = WaitKind::Condition;
        m_wait.startS = m_now;
        m_wait.statement = &s;
        break;
    }
    }
}

} // namespace deltalab::core::tp
