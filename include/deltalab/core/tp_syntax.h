#pragma once

/// The syntax tree of a TP-style program (docs/design.md §7): what TpParser builds, TpPrinter
/// prints, TpChecker checks and ProgramRunner executes. Plain values: copy a Program freely.
///
/// Map of the program-language code (all in deltalab::core::tp, no Qt):
///
///     text --TpLexer--> tokens --TpParser--> ParseResult{Program, problems}
///     Program --TpPrinter--> canonical text (parse → print → parse gives the same tree)
///     Program --TpChecker--> static problems "LINE:COL: message"
///     Program --ProgramRunner(tick, events)--> ProgramRobotPort (DryRunPort, or the link)
///
/// Positions: SourcePos::line is the 1-based line in the file (what an editor jumps to, not the
/// TP line number `N:`), column the 1-based byte column in that line.

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <Eigen/Core>

namespace deltalab::core::tp {

struct SourcePos {
    std::size_t line = 0;   ///< 1-based line in the file; 0 = unknown
    std::size_t column = 0; ///< 1-based byte column in that line
};

/// What a Problem is: an error in the program, a feature of real FANUC programs that DeltaLab
/// refuses (docs/program-language.md, "Refused"), or a note that does not stop the program.
enum class Severity { Error, Unsupported, Note };

/// A message tied to a place in the source: a syntax error, a static check, a run-time error.
struct Problem {
    Problem() = default;
    Problem(SourcePos p, std::string m, Severity s = Severity::Error, std::string f = {})
        : pos(p)
        , message(std::move(m))
        , severity(s)
        , feature(std::move(f)) {}

    SourcePos pos;
    std::string message;
    Severity severity = Severity::Error;
    std::string feature; ///< Unsupported/Note: the feature's short name ("SPOT[]", "ACC")
    /// "LINE:COL: message" ("LINE:COL: note: message" for a note).
    std::string toString() const;
};

/// The register and I/O kinds an index refers to.
enum class RefKind {
    R,     ///< numeric register R[n]
    PR,    ///< position register PR[n] (or its element PR[i,j])
    RI,    ///< robot input
    DI,    ///< digital input
    RO,    ///< robot output
    DO,    ///< digital output
    F,     ///< flag F[n] (an internal on/off, 0/1)
    GI,    ///< group input GI[n]: 8 digital inputs as a number (docs/program-language.md)
    GO,    ///< group output GO[n]: 8 digital outputs as a number
    AR,    ///< argument AR[n] of the CALL that started this program
    TIMER, ///< program timer TIMER[n] [s]
};

const char* toString(RefKind kind); ///< "R", "PR", …

enum class ExprKind {
    Number, ///< `number`
    OnOff,  ///< ON (number 1) or OFF (number 0)
    Ref,    ///< R[i], RI/DI/RO/DO[i] (0/1), PR[i,j] (element j of PR[i])
    Paren,  ///< ( operands[0] ) — kept so that printing gives back the source's parentheses
    Negate, ///< - operands[0]
    Not,    ///< NOT operands[0]
    Binary, ///< operands[0] op operands[1]
};

enum class BinaryOp { Add, Sub, Mul, Div, IntDiv, Mod, Eq, Ne, Lt, Le, Gt, Ge, And, Or };

const char* toString(BinaryOp op); ///< "+", "DIV", "<>", "AND", …

/// An expression: a number, a register or I/O value, or an operation. Conditions are expressions
/// whose value is true when non-zero.
struct Expr {
    ExprKind kind = ExprKind::Number;
    SourcePos pos;
    double number = 0;           ///< Number; OnOff: 1 or 0
    RefKind ref = RefKind::R;    ///< Ref
    int index = 0;               ///< Ref: the register / I/O index
    int element = 0;             ///< Ref with PR: element j of PR[i,j]
    std::string name;            ///< Ref: optional comment of R[n:name]
    BinaryOp op = BinaryOp::Add; ///< Binary
    std::vector<Expr> operands;  ///< Paren/Negate/Not: 1; Binary: 2
    bool bang = false;           ///< Not written as `!` (FANUC's mixed logic) instead of NOT
};

/// Where a motion goes: P[n] or PR[n].
struct MotionTarget {
    bool positionRegister = false; ///< PR[n] instead of P[n]
    int index = 0;
    std::string name; ///< the comment of P[n:name]
    SourcePos pos;
};

enum class MotionType { Joint, Linear }; ///< J, L
enum class SpeedUnit { Percent, MmPerSec, CmPerMin };

const char* toString(SpeedUnit unit); ///< "%", "mm/sec", "cm/min"

/// The instruction kinds, in the order of Instruction's alternatives (checked at compile time:
/// each ins:: struct names its kind). A switch over them has no `default:`, so the compiler
/// names every switch a new kind still needs.
enum class StatementKind {
    Empty,
    Invalid,
    Comment,
    Disabled,
    Label,
    Jump,
    Call,
    End,
    Abort,
    Pause,
    Message,
    Motion,
    UFrame,
    UTool,
    Override,
    Output,
    RegisterAssign,
    PosRegAssign,
    PosRegElement,
    If,
    Select,
    SelectCase,
    SelectElse,
    For,
    EndFor,
    WaitTime,
    WaitCondition,
    IfThen,
    Else,
    EndIf,
    Payload,
    UserAlarm,
    Timer,
    SkipCondition,
};

struct MotionStatement {
    static constexpr StatementKind kind = StatementKind::Motion;
    MotionType type = MotionType::Joint;
    MotionTarget target;
    double speed = 0;
    SpeedUnit unit = SpeedUnit::Percent;
    SourcePos speedPos; ///< the speed value (the unit follows it)
    bool fine = true;   ///< FINE, else CNT `cnt`
    int cnt = 0;        ///< 0…100 (the checker reports more)
    SourcePos terminationPos;
    std::optional<int> offsetPr; ///< `Offset,PR[m]`: added to the target's x, y, z
    SourcePos offsetPos;
    std::optional<int> speedRegister; ///< `R[n]mm/sec`: the speed is R[n] when the move starts
    std::string speedRegisterName;    ///< the comment of R[n:name]
    std::optional<int> toolOffsetPr;  ///< `Tool_Offset,PR[m]`: in the tool frame (= base, docs)
    SourcePos toolOffsetPos;
    std::optional<int> skipLabel; ///< `Skip,LBL[n]`: jump there when SKIP CONDITION never held
    SourcePos skipPos;
    /// Path-planner options that do not change where the robot goes (ACC100, TB 0.10sec,P-SPS,
    /// RT_LD10, AP_LD20, PTH), as written: read, printed back, not used.
    std::vector<std::string> ignoredOptions;
};

/// The action of IF, of a SELECT case and of a WAIT's TIMEOUT: JMP LBL[n] or CALL NAME.
struct Branch {
    bool call = false; ///< CALL `program` instead of JMP LBL[`label`]
    int label = 0;
    std::string program;
    std::vector<Expr> args; ///< CALL NAME(args): AR[1], AR[2], … of the called program
    SourcePos pos;          ///< the label number or the program name
};

enum class OutputValue {
    On,
    Off,
    Pulse,
    Expression, ///< `=(logic)`, or a number for GO: Output::expr (for RO/DO/F non-zero is ON)
};
enum class TimerOp { Start, Stop, Reset };

enum class PosRegSource { Lpos, Jpos, P, PR }; ///< what `PR[n] = …` copies

/// The instructions, one small struct per kind. A statement holds exactly one of them
/// (Instruction); code that handles every kind visits it (std::visit), so a new kind that is
/// not handled somewhere fails to compile there. docs/architecture.md: "Add a TP instruction".
struct Statement;

namespace ins {

struct Empty { ///< blank line (or a line holding only a line number)
    static constexpr StatementKind kind = StatementKind::Empty;
};
struct Invalid { ///< a syntax error was reported for this line
    static constexpr StatementKind kind = StatementKind::Invalid;
};
struct Comment { ///< ! text, or --eg:text (a multi-language comment: eg, jp, …)
    static constexpr StatementKind kind = StatementKind::Comment;
    std::string text;
    bool multiLanguage = false; ///< written as --text
};
struct Disabled { ///< // text (not executed)
    static constexpr StatementKind kind = StatementKind::Disabled;
    std::string text;
};
struct Label { ///< LBL[index] or LBL[index:name]
    static constexpr StatementKind kind = StatementKind::Label;
    int index = 0;
    SourcePos indexPos;
    std::string name;
};
struct Jump { ///< JMP LBL[label]
    static constexpr StatementKind kind = StatementKind::Jump;
    int label = 0;
    SourcePos labelPos;
};
struct Call { ///< CALL program[(args)]
    static constexpr StatementKind kind = StatementKind::Call;
    std::string program;
    SourcePos programPos;
    std::vector<Expr> args; ///< AR[1], AR[2], … of the called program
};
struct End { ///< END
    static constexpr StatementKind kind = StatementKind::End;
};
struct Abort { ///< ABORT
    static constexpr StatementKind kind = StatementKind::Abort;
};
struct Pause { ///< PAUSE
    static constexpr StatementKind kind = StatementKind::Pause;
};
struct Message { ///< MESSAGE[text]
    static constexpr StatementKind kind = StatementKind::Message;
    std::string text;
};
using Motion = MotionStatement; ///< J/L target speed termination [Offset,PR[m]]
struct UFrame {                 ///< UFRAME_NUM = index
    static constexpr StatementKind kind = StatementKind::UFrame;
    int index = 0;
    SourcePos indexPos;
};
struct UTool { ///< UTOOL_NUM = index
    static constexpr StatementKind kind = StatementKind::UTool;
    int index = 0;
    SourcePos indexPos;
};
struct Override { ///< OVERRIDE = percent %
    static constexpr StatementKind kind = StatementKind::Override;
    int percent = 0;
    SourcePos percentPos;
};
struct Output { ///< RO/DO/F[index] = ON | OFF | PULSE[,width sec] | (logic); GO[index] = value
    static constexpr StatementKind kind = StatementKind::Output;
    RefKind io = RefKind::RO;
    int index = 0;
    SourcePos indexPos;
    std::string name; ///< comment of RO[n:name]
    OutputValue value = OutputValue::On;
    std::optional<double> pulseS; ///< PULSE width [s]; nullopt = default width
    Expr expr;                    ///< OutputValue::Expression
};
struct RegisterAssign { ///< R[index] = value
    static constexpr StatementKind kind = StatementKind::RegisterAssign;
    int index = 0;
    SourcePos indexPos;
    std::string name;
    Expr value;
};
struct PosRegAssign { ///< PR[index] = LPOS | JPOS | P[sourceIndex] | PR[sourceIndex]
    static constexpr StatementKind kind = StatementKind::PosRegAssign;
    int index = 0;
    SourcePos indexPos;
    std::string name;
    PosRegSource source = PosRegSource::Lpos;
    int sourceIndex = 0;
    SourcePos sourcePos;
};
struct PosRegElement { ///< PR[index, element] = value
    static constexpr StatementKind kind = StatementKind::PosRegElement;
    int index = 0;
    SourcePos indexPos;
    std::string name;
    int element = 0;
    Expr value;
};
struct If { ///< IF condition, branch   or   IF condition, assignment (mixed logic)
    static constexpr StatementKind kind = StatementKind::If;
    Expr condition;
    Branch branch; ///< when `assignment` is empty
    /// `IF (cond),R[1]=(R[1]+1)`: one RegisterAssign, PosRegElement or Output (RO/DO/F/GO)
    /// run when the condition holds; empty for a JMP/CALL branch.
    std::vector<Statement> assignment;
};
struct Select { ///< SELECT R[index] = value, branch
    static constexpr StatementKind kind = StatementKind::Select;
    int index = 0;
    SourcePos indexPos;
    std::string name;
    Expr value;
    Branch branch;
};
struct SelectCase { ///< = value, branch (a following case of the SELECT above)
    static constexpr StatementKind kind = StatementKind::SelectCase;
    Expr value;
    Branch branch;
};
struct SelectElse { ///< ELSE, branch
    static constexpr StatementKind kind = StatementKind::SelectElse;
    Branch branch;
};
struct For { ///< FOR R[index] = start TO|DOWNTO end
    static constexpr StatementKind kind = StatementKind::For;
    int index = 0;
    SourcePos indexPos;
    std::string name;
    Expr start;
    Expr end;
    bool downTo = false;
};
struct EndFor { ///< ENDFOR
    static constexpr StatementKind kind = StatementKind::EndFor;
};
struct WaitTime { ///< WAIT seconds (sec)
    static constexpr StatementKind kind = StatementKind::WaitTime;
    double seconds = 0; ///< [s]
};
struct IfThen { ///< IF condition THEN (a block up to ELSE / ENDIF)
    static constexpr StatementKind kind = StatementKind::IfThen;
    Expr condition;
};
struct Else { ///< ELSE of a block IF
    static constexpr StatementKind kind = StatementKind::Else;
};
struct EndIf { ///< ENDIF
    static constexpr StatementKind kind = StatementKind::EndIf;
};
struct Payload { ///< PAYLOAD[index] (recorded, like UFRAME_NUM)
    static constexpr StatementKind kind = StatementKind::Payload;
    int index = 0;
    SourcePos indexPos;
};
struct UserAlarm { ///< UALM[index]: stops the program with that user alarm
    static constexpr StatementKind kind = StatementKind::UserAlarm;
    int index = 0;
    SourcePos indexPos;
};
struct Timer { ///< TIMER[index] = START | STOP | RESET
    static constexpr StatementKind kind = StatementKind::Timer;
    int index = 0;
    SourcePos indexPos;
    TimerOp op = TimerOp::Start;
};
struct SkipCondition { ///< SKIP CONDITION condition (for the next moves with Skip,LBL[n])
    static constexpr StatementKind kind = StatementKind::SkipCondition;
    Expr condition;
};
struct WaitCondition { ///< WAIT condition [TIMEOUT, LBL[timeout->label]]
    static constexpr StatementKind kind = StatementKind::WaitCondition;
    Expr condition;
    std::optional<Branch> timeout; ///< a JMP branch
};

} // namespace ins

using Instruction =
    std::variant<ins::Empty, ins::Invalid, ins::Comment, ins::Disabled, ins::Label, ins::Jump,
                 ins::Call, ins::End, ins::Abort, ins::Pause, ins::Message, ins::Motion,
                 ins::UFrame, ins::UTool, ins::Override, ins::Output, ins::RegisterAssign,
                 ins::PosRegAssign, ins::PosRegElement, ins::If, ins::Select, ins::SelectCase,
                 ins::SelectElse, ins::For, ins::EndFor, ins::WaitTime, ins::WaitCondition,
                 ins::IfThen, ins::Else, ins::EndIf, ins::Payload, ins::UserAlarm, ins::Timer,
                 ins::SkipCondition>;

namespace detail {
template <std::size_t... I>
constexpr bool kindsInOrder(std::index_sequence<I...>) {
    return ((std::variant_alternative_t<I, Instruction>::kind == static_cast<StatementKind>(I)) &&
            ...);
}
} // namespace detail
static_assert(detail::kindsInOrder(std::make_index_sequence<std::variant_size_v<Instruction>>()),
              "Instruction's alternatives must follow StatementKind's order");

/// One statement: where it starts and which instruction it is.
struct Statement {
    SourcePos pos; ///< first token
    Instruction instruction;

    StatementKind kind() const { return static_cast<StatementKind>(instruction.index()); }
    template <class T>
    bool is() const {
        return std::holds_alternative<T>(instruction);
    }
    /// The instruction, which must be a T (check kind() or is<T>() first).
    template <class T>
    const T& get() const {
        return std::get<T>(instruction);
    }
    /// The instruction as T, or nullptr when it is another kind.
    template <class T>
    const T* as() const {
        return std::get_if<T>(&instruction);
    }
    template <class T>
    T* as() {
        return std::get_if<T>(&instruction);
    }
};

/// Builds an overload set from lambdas, for std::visit over an Instruction.
template <class... F>
struct Overloaded : F... {
    using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

/// One line of the program's body (/MN section, or the whole file for a bare list).
struct ProgramLine {
    std::size_t sourceLine = 0; ///< 1-based line in the file
    std::optional<int> number;  ///< the TP line number `N:` when written
    Statement statement;
    std::vector<std::string> notes; ///< the `(notes)` after the `;`, without the parentheses
};

/// One P[n] of a /POS section: joint angles or a Cartesian position.
struct PositionEntry {
    int index = 0;
    std::string name; ///< P[n:"name"]
    SourcePos pos;
    static constexpr int kNoFrame = -1;                    ///< UF : F / UT : F (no frame recorded)
    int userFrame = 0;                                     ///< UF
    int userTool = 0;                                      ///< UT
    bool joint = true;                                     ///< J1..J3 [deg] (else X, Y, Z [mm])
    Eigen::Vector3d values = Eigen::Vector3d::Zero();      ///< [deg] or [mm]
    Eigen::Vector3d orientation = Eigen::Vector3d::Zero(); ///< W, P, R [deg] (unused by a delta)
    std::string config; ///< CONFIG : '…' as written (unused by a delta)
    /// Read but refused (a six-axis or second-group position): reported once where it is, and
    /// not reported again as "not taught" where a move names it.
    bool refused = false;
    /// False for an entry whose values are `********`: recorded but never taught, so a move to
    /// it is reported as not taught.
    bool taught = true;
};

struct Program {
    bool lsFile = false;                  ///< written as a full LS file (/PROG … /END)
    std::string name;                     ///< /PROG NAME (empty for a bare list)
    std::vector<std::string> headerLines; ///< /ATTR (and other sections') lines, kept verbatim
    std::vector<ProgramLine> lines;
    std::vector<PositionEntry> positions; ///< /POS; empty for a bare list

    /// The /POS entry P[index], or nullptr.
    const PositionEntry* position(int index) const;
};

} // namespace deltalab::core::tp
