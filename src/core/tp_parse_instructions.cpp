/// The instructions of a TP line, one parse function per kind (ins:: in tp_syntax.h), chosen
/// by the statement's first word (tp_language.h).

#include <cmath>
#include <string>

#include "tp_line_parser.h"
#include "tp_unsupported.h"

namespace deltalab::core::tp {

namespace {

/// Two instructions of one number, PAYLOAD[n] / UALM[n] and UFRAME_NUM / UTOOL_NUM: `s` holds
/// `First{index, pos}` when `first`, else `Second{index, pos}`. True, for the parser to return.
template <typename First, typename Second>
bool setIndexed(Statement* s, bool first, int index, const SourcePos& pos) {
    if (first) {
        s->instruction = First{index, pos};
    } else {
        s->instruction = Second{index, pos};
    }
    return true;
}

} // namespace

bool LineParser::parseStatement(Statement* s) {
    const Token t = m_lx.peek();
    s->pos = t.pos;
    if (t.kind == TokenKind::Symbol && t.text == "!") {
        m_lx.next();
        s->instruction = ins::Comment{m_lx.rawUntil(';')};
        return true;
    }
    if (t.kind == TokenKind::Symbol && t.text == "/") {
        m_lx.next();
        const Token second = m_lx.peek();
        if (second.kind == TokenKind::Symbol && second.text == "/" &&
            second.pos.column == t.pos.column + 1) {
            m_lx.next();
            s->instruction = ins::Disabled{m_lx.rawUntil(';')};
            return true;
        }
        return fail(t.pos, "expected an instruction, found '/'");
    }
    if (t.kind == TokenKind::Symbol && t.text == "=") {
        m_lx.next();
        return parseSelectCase(s);
    }
    if (t.kind != TokenKind::Identifier) {
        return failAtNext("an instruction");
    }
    if (!t.word) {
        return parseUnknownWord(t);
    }
    m_lx.next();
    // Every word of the table is listed: a new word must say here whether it starts a statement.
    switch (*t.word) {
    case Word::LBL: return parseLabel(s);
    case Word::JMP: return parseJump(s);
    case Word::CALL: return parseCall(s);
    case Word::END: s->instruction = ins::End{}; return true;
    case Word::ABORT: s->instruction = ins::Abort{}; return true;
    case Word::PAUSE: s->instruction = ins::Pause{}; return true;
    case Word::ENDFOR: s->instruction = ins::EndFor{}; return true;
    case Word::ENDIF: s->instruction = ins::EndIf{}; return true;
    case Word::PAYLOAD:
    case Word::UALM: return parseIndexStatement(s, *t.word);
    case Word::SKIP: return parseSkip(s);
    case Word::MESSAGE: return parseMessage(s);
    case Word::J: return parseMotion(s, MotionType::Joint);
    case Word::L: return parseMotion(s, MotionType::Linear);
    case Word::UFRAME_NUM:
    case Word::UTOOL_NUM: return parseFrame(s, *t.word);
    case Word::OVERRIDE: return parseOverride(s);
    case Word::IF: return parseIfAction(s);
    case Word::SELECT: return parseSelect(s);
    case Word::ELSE: return parseElse(s);
    case Word::FOR: return parseFor(s);
    case Word::WAIT: return parseWait(s);
    case Word::R:
    case Word::PR:
    case Word::RI:
    case Word::DI:
    case Word::RO:
    case Word::DO:
    case Word::F:
    case Word::GI:
    case Word::GO:
    case Word::AR:
    case Word::TIMER: return parseRegisterStatement(s, *t.word, t);
    case Word::P:
    case Word::TO:
    case Word::DOWNTO:
    case Word::TIMEOUT:
    case Word::FINE:
    case Word::CNT:
    case Word::OFFSET:
    case Word::LPOS:
    case Word::JPOS:
    case Word::PULSE:
    case Word::SEC:
    case Word::MM:
    case Word::CM:
    case Word::MIN:
    case Word::THEN:
    case Word::CONDITION:
    case Word::TOOL_OFFSET:
    case Word::ACC:
    case Word::TB:
    case Word::RT_LD:
    case Word::AP_LD:
    case Word::PTH:
    case Word::ON:
    case Word::OFF:
    case Word::START:
    case Word::STOP:
    case Word::RESET:
    case Word::AND:
    case Word::OR:
    case Word::NOT:
    case Word::DIV:
    case Word::MOD:
        break; // words that do not start a statement (OFFSET CONDITION is refused below)
    }
    if (!refuseKnown(t, &refusedInstruction)) {
        return false;
    }
    return fail(t.pos, "unknown instruction '" + t.text + "'");
}

/// A first word the language does not know: a refused feature, a site macro, or a typo.
bool LineParser::parseUnknownWord(const Token& t) {
    if (t.text[0] == '$') {
        return unsupported(t.pos, t.text, "$ system variable", "a system variable");
    }
    if (!refuseKnown(t, &refusedInstruction) || !refuseKnown(t, &refusedRegister)) {
        return false;
    }
    const std::string word = upper(t.text);
    if (word == "C" || word == "A") {
        return unsupported(t.pos, word + " motion", "C/A motion", "circular motion");
    }
    if (m_lsFile) {
        // An LS file was written by a controller: a word it knows and DeltaLab does not is a
        // macro of that site or an instruction of one of its options. A macro's name may have
        // spaces (`Open hand 2 ;`, `Grip Part(5) ;`): named up to its arguments or the ';'.
        std::string shown = t.text;
        m_lx.next();
        while (m_lx.peek().kind == TokenKind::Identifier || m_lx.peek().kind == TokenKind::Number) {
            shown += " " + m_lx.next().text;
        }
        return unsupported(t.pos, shown, "macro or option instruction",
                           "a macro or an instruction of a controller option");
    }
    return fail(t.pos, "unknown instruction '" + t.text + "'");
}

/// PAYLOAD[n], UALM[n].
bool LineParser::parseIndexStatement(Statement* s, Word which) {
    int index = 0;
    SourcePos pos;
    std::string ignored;
    if (!parseBracketIndex(&index, &pos, &ignored)) {
        return false;
    }
    return setIndexed<ins::Payload, ins::UserAlarm>(s, which == Word::PAYLOAD, index, pos);
}

/// SKIP CONDITION condition
bool LineParser::parseSkip(Statement* s) {
    ins::SkipCondition& k = s->instruction.emplace<ins::SkipCondition>();
    return expectWord(Word::CONDITION) && parseExpr(&k.condition);
}

/// `(arg, arg, …)` after a CALL's program name, when written.
bool LineParser::parseCallArgs(std::vector<Expr>* args) {
    if (!acceptSymbol("(")) {
        return true;
    }
    if (acceptSymbol(")")) {
        return true;
    }
    do {
        if (isWord(Word::P)) { // CALL PICK(P[1],…): the callee takes a taught position
            const Token p = m_lx.next();
            return unsupported(p.pos, shownWithBracket(p.text) + " as an argument",
                               "position argument", "a position passed to a program");
        }
        Expr& a = args->emplace_back();
        if (!parseExpr(&a)) {
            return false;
        }
    } while (acceptSymbol(","));
    return expectSymbol(")");
}

bool LineParser::parseLabel(Statement* s) {
    ins::Label& l = s->instruction.emplace<ins::Label>();
    return parseBracketIndex(&l.index, &l.indexPos, &l.name);
}

bool LineParser::parseJump(Statement* s) {
    ins::Jump& j = s->instruction.emplace<ins::Jump>();
    std::string ignored;
    return expectWord(Word::LBL) && parseBracketIndex(&j.label, &j.labelPos, &ignored);
}

bool LineParser::parseCall(Statement* s) {
    ins::Call& c = s->instruction.emplace<ins::Call>();
    return parseProgramName(&c.program, &c.programPos) && parseCallArgs(&c.args);
}

bool LineParser::parseMessage(Statement* s) {
    ins::Message& m = s->instruction.emplace<ins::Message>();
    if (!expectSymbol("[")) {
        return false;
    }
    m.text = m_lx.rawUntilLast(']', ';'); // the text may hold spaces, words and ']'
    return expectSymbol("]");
}

bool LineParser::parseMotion(Statement* s, MotionType type) {
    ins::Motion& m = s->instruction.emplace<ins::Motion>();
    m.type = type;
    const Token t = m_lx.peek();
    if (t.word != Word::P && t.word != Word::PR) {
        return failAtNext("P[n] or PR[n]");
    }
    m_lx.next();
    m.target.positionRegister = t.word == Word::PR;
    SourcePos indexPos;
    if (!parseBracketIndex(&m.target.index, &indexPos, &m.target.name)) {
        return false;
    }
    m.target.pos = t.pos;
    const Token speed = m_lx.peek();
    m.speedPos = speed.pos;
    if (speed.word == Word::R) {
        m_lx.next();
        int index = 0;
        SourcePos pos;
        if (!parseBracketIndex(&index, &pos, &m.speedRegisterName)) {
            return false;
        }
        m.speedRegister = index;
    } else if (speed.kind == TokenKind::Identifier && upper(speed.text) == "MAX_SPEED") {
        return unsupported(speed.pos, "max_speed", "max_speed", "the fastest speed of a robot");
    } else if (speed.kind != TokenKind::Number) {
        return failAtNext("a speed");
    } else {
        m_lx.next();
        m.speed = speed.number;
    }
    if (isWord(Word::SEC)) {
        return unsupported(m_lx.peek().pos, "a speed in sec", "speed in sec",
                           "a move given by its time");
    }
    if (isName("DEG")) {
        return unsupported(m_lx.peek().pos, "deg/sec", "deg/sec", "a rotation speed");
    }
    if (acceptSymbol("%")) {
        m.unit = SpeedUnit::Percent;
    } else if (isWord(Word::MM) || isWord(Word::CM)) {
        const bool mm = isWord(Word::MM);
        m_lx.next();
        if (!expectSymbol("/") || !expectWord(mm ? Word::SEC : Word::MIN)) {
            return false;
        }
        m.unit = mm ? SpeedUnit::MmPerSec : SpeedUnit::CmPerMin;
    } else {
        return failAtNext("a speed unit (%, mm/sec or cm/min)");
    }
    return parseTermination(&m) && parseMotionOptions(&m);
}

/// What follows the termination: `Offset,PR[m]`, `Tool_Offset,PR[m]`, `Skip,LBL[n]`, the
/// ignored path-planner options, or a refused option.
bool LineParser::parseMotionOptions(MotionStatement* m) {
    while (!isSymbol(";") && m_lx.peek().kind != TokenKind::End) {
        const Token t = m_lx.peek();
        if (t.word == Word::OFFSET || t.word == Word::TOOL_OFFSET) {
            m_lx.next();
            const bool tool = t.word == Word::TOOL_OFFSET;
            SourcePos& pos = tool ? m->toolOffsetPos : m->offsetPos;
            pos = m_lx.position();
            if (!isSymbol(",")) {
                return unsupported(t.pos, t.text + " without PR[]", t.text + " CONDITION",
                                   "an offset set by OFFSET CONDITION");
            }
            m_lx.next();
            if (!expectWord(Word::PR)) {
                return false;
            }
            int pr = 0;
            std::string ignored;
            if (!parseBracketIndex(&pr, &pos, &ignored)) {
                return false;
            }
            (tool ? m->toolOffsetPr : m->offsetPr) = pr;
            continue;
        }
        if (t.word == Word::SKIP) {
            m_lx.next();
            int label = 0;
            std::string ignored;
            if (!expectSymbol(",") || !expectWord(Word::LBL) ||
                !parseBracketIndex(&label, &m->skipPos, &ignored)) {
                return false;
            }
            if (isSymbol(",")) {
                return unsupported(m_lx.peek().pos, "Skip,LBL[n],PR[m]=LPOS", "skip position",
                                   "recording the position where the skip happened");
            }
            m->skipLabel = label;
            continue;
        }
        if (!parseIgnoredOption(m, t)) {
            return false;
        }
    }
    return true;
}

/// ACCn, TB t sec,P-SPS, RT_LDn, AP_LDn, PTH: read, kept as written for the printer, noted.
bool LineParser::parseIgnoredOption(MotionStatement* m, const Token& t) {
    const std::string word = t.kind == TokenKind::Identifier ? upper(t.text) : "";
    const auto prefixed = [&](Word w) {
        const std::string_view spelled = spelling(w);
        if (word.compare(0, spelled.size(), spelled) != 0 || word.size() == spelled.size()) {
            return false;
        }
        return word.find_first_not_of("0123456789", spelled.size()) == std::string::npos;
    };
    std::string option;
    if (prefixed(Word::ACC) || prefixed(Word::RT_LD) || prefixed(Word::AP_LD) ||
        t.word == Word::PTH) {
        m_lx.next();
        option = word;
    } else if (t.word == Word::TB) {
        m_lx.next();
        const Token time = m_lx.peek();
        if (time.kind != TokenKind::Number) {
            return failAtNext("a time before");
        }
        m_lx.next();
        if (!expectWord(Word::SEC)) {
            return false;
        }
        option = "TB " + time.text + "sec";
        if (acceptSymbol(",")) {
            const Token action = m_lx.peek();
            const bool pointLogic = acceptWord(Word::P) && acceptSymbol("-") && isName("SPS");
            if (pointLogic) {
                m_lx.next();
                option += ",P-SPS"; // the point logic under the motion line runs then
            } else {
                return unsupported(action.pos, "TB with an action", "TB action",
                                   "an action triggered before the end of a move");
            }
        }
    } else if (t.kind == TokenKind::Identifier) {
        const std::string base = word.substr(0, word.find_first_of("0123456789"));
        const char* why = refusedMotionOption(base);
        return unsupported(t.pos, "motion option " + t.text, base.empty() ? word : base,
                           why ? why : "a motion option of a controller package");
    } else {
        return failAtNext("';' or a motion option");
    }
    const std::string feature = option.substr(0, option.find_first_of("0123456789 "));
    note(t.pos, feature,
         option + " is ignored: DeltaLab's path planner has no such option (the robot goes to "
                  "the same place)");
    m->ignoredOptions.push_back(std::move(option));
    return true;
}

/// FINE, CNTn or CNT n.
bool LineParser::parseTermination(MotionStatement* m) {
    m->terminationPos = m_lx.peek().pos;
    if (acceptWord(Word::FINE)) {
        m->fine = true;
        return true;
    }
    const Token term = m_lx.peek();
    const std::string word = term.kind == TokenKind::Identifier ? upper(term.text) : "";
    if (word.rfind(spelling(Word::CNT).data(), 0) != 0) {
        return failAtNext("FINE or CNTn");
    }
    m_lx.next();
    m->fine = false;
    const std::string digits = word.substr(spelling(Word::CNT).size());
    if (digits.empty()) {
        if (isWord(Word::R)) { // CNT R[n]: the smoothing a plant tunes in a register
            m_lx.next();
            return unsupported(term.pos, "CNT " + shownWithBracket("R"), "CNT R[]",
                               "a termination from a register");
        }
        SourcePos ignored;
        return parseInt(&m->cnt, &ignored, "a CNT value");
    }
    for (char c : digits) {
        if (c < '0' || c > '9') {
            return fail(term.pos, "expected CNT followed by 0..100, found '" + term.text + "'");
        }
    }
    if (digits.size() > 6) {
        return fail(term.pos, "CNT value too large");
    }
    m->cnt = std::stoi(digits);
    return true;
}

bool LineParser::parseFrame(Statement* s, Word which) {
    const std::string shown = which == Word::UFRAME_NUM ? "UFRAME_NUM" : "UTOOL_NUM";
    if (acceptSymbol("[")) { // UFRAME_NUM[GP1]=…: the frame of one motion group
        const Token group = m_lx.peek();
        if (group.kind == TokenKind::Identifier && upper(group.text) != "GP1" &&
            upper(group.text).rfind("GP", 0) == 0) {
            return unsupported(group.pos, shown + "[" + group.text + "]", "GP2..GP5",
                               "a frame of another motion group");
        }
        if (!expectName("GP1") || !expectSymbol("]")) {
            return false;
        }
    }
    if (!expectSymbol("=")) {
        return false;
    }
    if (isWord(Word::R)) { // UFRAME_NUM=R[n]: plant programs keep the cell's frames in registers
        const Token r = m_lx.peek();
        m_lx.next();
        return unsupported(r.pos, shown + "=" + shownWithBracket("R"), "UFRAME_NUM/UTOOL_NUM=R[]",
                           "a frame number from a register");
    }
    int index = 0;
    SourcePos pos;
    if (!parseInt(&index, &pos, "a frame number")) {
        return false;
    }
    return setIndexed<ins::UFrame, ins::UTool>(s, which == Word::UFRAME_NUM, index, pos);
}

bool LineParser::parseOverride(Statement* s) {
    ins::Override& o = s->instruction.emplace<ins::Override>();
    if (!expectSymbol("=")) {
        return false;
    }
    if (isWord(Word::R)) { // OVERRIDE=R[n]: plant programs keep the cell's speed in a register
        const Token r = m_lx.peek();
        m_lx.next();
        return unsupported(r.pos, "OVERRIDE=" + shownWithBracket("R"), "OVERRIDE=R[]",
                           "an override from a register");
    }
    return parseInt(&o.percent, &o.percentPos, "a percentage") && expectSymbol("%");
}

/// A statement that starts with a register or I/O word: an assignment.
bool LineParser::parseRegisterStatement(Statement* s, Word which, const Token& t) {
    const RefKind ref = *refKindOf(which);
    switch (ref) {
    case RefKind::RO:
    case RefKind::DO:
    case RefKind::F:
    case RefKind::GO: return parseOutput(s, ref);
    case RefKind::RI:
    case RefKind::DI:
    case RefKind::GI: return fail(t.pos, upper(t.text) + " is an input: it cannot be assigned");
    case RefKind::AR: return fail(t.pos, "AR is an argument of the CALL: it cannot be assigned");
    case RefKind::TIMER: return parseTimer(s);
    case RefKind::R: return parseRegisterAssign(s);
    case RefKind::PR: return parsePosRegAssign(s);
    }
    return false;
}

bool LineParser::parseOutput(Statement* s, RefKind io) {
    ins::Output& o = s->instruction.emplace<ins::Output>();
    o.io = io;
    if (!parseBracketIndex(&o.index, &o.indexPos, &o.name) || !expectSymbol("=")) {
        return false;
    }
    const Token t = m_lx.peek();
    if (io == RefKind::GO || isSymbol("(")) {
        // GO takes a number; `=(logic)` sets an output or a flag to a condition's value.
        o.value = OutputValue::Expression;
        return parseExpr(&o.expr);
    }
    if (t.word == Word::ON || t.word == Word::OFF) {
        m_lx.next();
        o.value = t.word == Word::ON ? OutputValue::On : OutputValue::Off;
        return true;
    }
    if (t.word == Word::PULSE && io != RefKind::F) {
        m_lx.next();
        o.value = OutputValue::Pulse;
        if (acceptSymbol(",")) {
            const Token w = m_lx.peek();
            if (w.kind != TokenKind::Number) {
                return failAtNext("a pulse width");
            }
            m_lx.next();
            o.pulseS = w.number;
            return expectWord(Word::SEC);
        }
        return true;
    }
    return failAtNext("ON, OFF or PULSE");
}

/// `PR[i]=LPOS-LPOS`, `PR[i]=PR[j]+PR[k]`: whole positions added or subtracted.
bool LineParser::refusePositionArithmetic() {
    if (isSymbol("+") || isSymbol("-")) {
        return unsupported(m_lx.peek().pos,
                           "position arithmetic (PR[i]=… " + m_lx.peek().text + " …)",
                           "position arithmetic", "adding or subtracting whole positions");
    }
    return true;
}

/// TIMER[n] = START | STOP | RESET
bool LineParser::parseTimer(Statement* s) {
    ins::Timer& timer = s->instruction.emplace<ins::Timer>();
    std::string ignored;
    if (!parseBracketIndex(&timer.index, &timer.indexPos, &ignored) || !expectSymbol("=")) {
        return false;
    }
    if (acceptWord(Word::START)) {
        timer.op = TimerOp::Start;
    } else if (acceptWord(Word::STOP)) {
        timer.op = TimerOp::Stop;
    } else if (acceptWord(Word::RESET)) {
        timer.op = TimerOp::Reset;
    } else {
        return failAtNext("START, STOP or RESET");
    }
    return true;
}

bool LineParser::parseRegisterAssign(Statement* s) {
    ins::RegisterAssign& r = s->instruction.emplace<ins::RegisterAssign>();
    return parseBracketIndex(&r.index, &r.indexPos, &r.name) && expectSymbol("=") &&
           parseExpr(&r.value);
}

bool LineParser::parsePosRegAssign(Statement* s) {
    int index = 0;
    SourcePos indexPos;
    if (!expectSymbol("[") || !parseIndex(&index, &indexPos)) {
        return false;
    }
    int element = 0;
    const bool isElement = acceptSymbol(",");
    if (isElement && !parseInt(&element, nullptr, "an element number")) {
        return false;
    }
    std::string name;
    if (acceptSymbol(":")) {
        name = m_lx.rawUntil(']');
    }
    if (!expectSymbol("]") || !expectSymbol("=")) {
        return false;
    }
    if (isElement) {
        ins::PosRegElement& e = s->instruction.emplace<ins::PosRegElement>();
        e.index = index;
        e.indexPos = indexPos;
        e.name = std::move(name);
        e.element = element;
        return parseExpr(&e.value);
    }
    ins::PosRegAssign& a = s->instruction.emplace<ins::PosRegAssign>();
    a.index = index;
    a.indexPos = indexPos;
    a.name = std::move(name);
    const Token t = m_lx.peek();
    a.sourcePos = t.pos;
    if (t.word == Word::LPOS || t.word == Word::JPOS) {
        m_lx.next();
        a.source = t.word == Word::LPOS ? PosRegSource::Lpos : PosRegSource::Jpos;
        return refusePositionArithmetic();
    }
    if (t.word == Word::P || t.word == Word::PR) {
        m_lx.next();
        a.source = t.word == Word::P ? PosRegSource::P : PosRegSource::PR;
        std::string ignored;
        SourcePos sourceIndexPos;
        return parseBracketIndex(&a.sourceIndex, &sourceIndexPos, &ignored) &&
               refusePositionArithmetic();
    }
    return failAtNext("LPOS, JPOS, P[n] or PR[n]");
}

/// IF condition, JMP LBL[n] | CALL NAME   or the block form   IF condition THEN
bool LineParser::parseIfAction(Statement* s) {
    Expr condition;
    if (!parseExpr(&condition)) {
        return false;
    }
    if (acceptWord(Word::THEN)) {
        s->instruction = ins::IfThen{std::move(condition)};
        return true;
    }
    ins::If& i = s->instruction.emplace<ins::If>();
    i.condition = std::move(condition);
    if (!expectSymbol(",")) {
        return false;
    }
    const Token action = m_lx.peek();
    const std::optional<RefKind> ref = refKindOf(action.word);
    if (ref && *ref != RefKind::TIMER) {
        // Mixed logic: `IF (cond),F[1]=(ON)`, `IF (cond),R[2]=(R[2]+1)`.
        m_lx.next();
        Statement& a = i.assignment.emplace_back();
        a.pos = action.pos;
        return parseRegisterStatement(&a, *action.word, action) &&
               (a.is<ins::RegisterAssign>() || a.is<ins::PosRegElement>() || a.is<ins::Output>() ||
                unsupported(action.pos, "IF …," + action.text + "[…]=…", "IF with this action",
                            "an IF whose action is this assignment"));
    }
    return parseBranch(&i.branch);
}

bool LineParser::parseSelect(Statement* s) {
    ins::Select& sel = s->instruction.emplace<ins::Select>();
    return expectWord(Word::R) && parseBracketIndex(&sel.index, &sel.indexPos, &sel.name) &&
           expectSymbol("=") && parseExpr(&sel.value) && expectSymbol(",") &&
           parseBranch(&sel.branch);
}

bool LineParser::parseSelectCase(Statement* s) {
    ins::SelectCase& c = s->instruction.emplace<ins::SelectCase>();
    return parseExpr(&c.value) && expectSymbol(",") && parseBranch(&c.branch);
}

/// `ELSE,branch` of a SELECT, or `ELSE` of a block IF.
bool LineParser::parseElse(Statement* s) {
    if (!isSymbol(",")) {
        s->instruction = ins::Else{};
        return true;
    }
    ins::SelectElse& e = s->instruction.emplace<ins::SelectElse>();
    return expectSymbol(",") && parseBranch(&e.branch);
}

bool LineParser::parseFor(Statement* s) {
    ins::For& f = s->instruction.emplace<ins::For>();
    if (!expectWord(Word::R) || !parseBracketIndex(&f.index, &f.indexPos, &f.name) ||
        !expectSymbol("=") || !parseExpr(&f.start)) {
        return false;
    }
    if (isWord(Word::DOWNTO)) {
        f.downTo = true;
    } else if (!isWord(Word::TO)) {
        return failAtNext("TO or DOWNTO");
    }
    m_lx.next();
    return parseExpr(&f.end);
}

bool LineParser::parseWait(Statement* s) {
    const Token v = m_lx.peek();
    if (v.kind == TokenKind::Number) {
        m_lx.next();
        s->instruction = ins::WaitTime{v.number};
        if (acceptSymbol("(")) {
            return expectWord(Word::SEC) && expectSymbol(")");
        }
        return expectWord(Word::SEC);
    }
    ins::WaitCondition& w = s->instruction.emplace<ins::WaitCondition>();
    if (!parseExpr(&w.condition)) {
        return false;
    }
    if (acceptWord(Word::TIMEOUT)) {
        Branch& b = w.timeout.emplace();
        std::string ignored;
        return expectSymbol(",") && expectWord(Word::LBL) &&
               parseBracketIndex(&b.label, &b.pos, &ignored);
    }
    return true;
}

} // namespace deltalab::core::tp
