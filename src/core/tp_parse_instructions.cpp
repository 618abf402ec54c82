/// The instructions of a TP line, one parse function per kind (ins:: in tp_syntax.h), chosen
/// by the statement's first word (tp_language.h).

#include <cmath>
#include <string>

#include "tp_line_parser.h"

namespace deltalab::core::tp {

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
        return fail(t.pos, "unknown instruction '" + t.text + "'");
    }
    m_lx.next();
    // Every word of the table is listed: a new word must say here whether it starts a statement.
    switch (*t.word) {
    case Word::LBL:
        return parseLabel(s);
    case Word::JMP:
        return parseJump(s);
    case Word::CALL:
        return parseCall(s);
    case Word::END:
        s->instruction = ins::End{};
        return true;
    case Word::ABORT:
        s->instruction = ins::Abort{};
        return true;
    case Word::PAUSE:
        s->instruction = ins::Pause{};
        return true;
    case Word::ENDFOR:
        s->instruction = ins::EndFor{};
        return true;
    case Word::MESSAGE:
        return parseMessage(s);
    case Word::J:
        return parseMotion(s, MotionType::Joint);
    case Word::L:
        return parseMotion(s, MotionType::Linear);
    case Word::UFRAME_NUM:
    case Word::UTOOL_NUM:
        return parseFrame(s, *t.word);
    case Word::OVERRIDE:
        return parseOverride(s);
    case Word::IF:
        return parseIf(s);
    case Word::SELECT:
        return parseSelect(s);
    case Word::ELSE:
        return parseElse(s);
    case Word::FOR:
        return parseFor(s);
    case Word::WAIT:
        return parseWait(s);
    case Word::R:
    case Word::PR:
    case Word::RI:
    case Word::DI:
    case Word::RO:
    case Word::DO:
        return parseRegisterStatement(s, *t.word, t);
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
    case Word::ON:
    case Word::OFF:
    case Word::AND:
    case Word::OR:
    case Word::NOT:
    case Word::DIV:
    case Word::MOD:
        break; // words that do not start a statement
    }
    return fail(t.pos, "unknown instruction '" + t.text + "'");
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
    return parseProgramName(&c.program, &c.programPos);
}

bool LineParser::parseMessage(Statement* s) {
    ins::Message& m = s->instruction.emplace<ins::Message>();
    if (!expectSymbol("[")) {
        return false;
    }
    m.text = m_lx.rawUntil(']');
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
    if (speed.kind != TokenKind::Number) {
        return failAtNext("a speed");
    }
    m_lx.next();
    m.speed = speed.number;
    m.speedPos = speed.pos;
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
    if (!parseTermination(&m)) {
        return false;
    }
    if (acceptWord(Word::OFFSET)) {
        m.offsetPos = m_lx.position();
        if (!expectSymbol(",") || !expectWord(Word::PR)) {
            return false;
        }
        int pr = 0;
        std::string ignored;
        if (!parseBracketIndex(&pr, &m.offsetPos, &ignored)) {
            return false;
        }
        m.offsetPr = pr;
    }
    return true;
}

/// FINE, CNTn or CNT n.
bool LineParser::parseTermination(MotionStatement* m) {
    const Token term = m_lx.peek();
    m->terminationPos = term.pos;
    if (term.word == Word::FINE) {
        m_lx.next();
        m->fine = true;
        return true;
    }
    const std::string word = term.kind == TokenKind::Identifier ? upper(term.text) : "";
    if (word.rfind(spelling(Word::CNT).data(), 0) != 0) {
        return failAtNext("FINE or CNTn");
    }
    m_lx.next();
    m->fine = false;
    const std::string digits = word.substr(spelling(Word::CNT).size());
    if (digits.empty()) {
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
    int index = 0;
    SourcePos pos;
    if (!expectSymbol("=") || !parseInt(&index, &pos, "a frame number")) {
        return false;
    }
    if (which == Word::UFRAME_NUM) {
        s->instruction = ins::UFrame{index, pos};
    } else {
        s->instruction = ins::UTool{index, pos};
    }
    return true;
}

bool LineParser::parseOverride(Statement* s) {
    ins::Override& o = s->instruction.emplace<ins::Override>();
    return expectSymbol("=") && parseInt(&o.percent, &o.percentPos, "a percentage") &&
           expectSymbol("%");
}

/// A statement that starts with a register or I/O word: an assignment.
bool LineParser::parseRegisterStatement(Statement* s, Word which, const Token& t) {
    const RefKind ref = *refKindOf(which);
    switch (ref) {
    case RefKind::RO:
    case RefKind::DO:
        return parseOutput(s, ref);
    case RefKind::RI:
    case RefKind::DI:
        return fail(t.pos, upper(t.text) + " is an input: it cannot be assigned");
    case RefKind::R:
        return parseRegisterAssign(s);
    case RefKind::PR:
        return parsePosRegAssign(s);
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
    if (t.word == Word::ON || t.word == Word::OFF) {
        m_lx.next();
        o.value = t.word == Word::ON ? OutputValue::On : OutputValue::Off;
        return true;
    }
    if (t.word == Word::PULSE) {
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

bool LineParser::parseRegisterAssign(Statement* s) {
    ins::RegisterAssign& r = s->instruction.emplace<ins::RegisterAssign>();
    return parseBracketIndex(&r.index, &r.indexPos, &r.name) && expectSymbol("=") &&
           parseExpr(&r.value);
}

bool LineParser::parsePosRegAssign(Statement* s) {
    int index = 0;
    SourcePos indexPos;
    if (!expectSymbol("[") || !parseInt(&index, &indexPos, "an index")) {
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
        return true;
    }
    if (t.word == Word::P || t.word == Word::PR) {
        m_lx.next();
        a.source = t.word == Word::P ? PosRegSource::P : PosRegSource::PR;
        std::string ignored;
        SourcePos sourceIndexPos;
        return parseBracketIndex(&a.sourceIndex, &sourceIndexPos, &ignored);
    }
    return failAtNext("LPOS, JPOS, P[n] or PR[n]");
}

bool LineParser::parseIf(Statement* s) {
    ins::If& i = s->instruction.emplace<ins::If>();
    return parseExpr(&i.condition) && expectSymbol(",") && parseBranch(&i.branch);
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

bool LineParser::parseElse(Statement* s) {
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
