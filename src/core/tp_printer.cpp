#include <cstdio>
#include <cstdlib>

#include <deltalab/core/tp_language.h>
#include <deltalab/core/tp_printer.h>

namespace deltalab::core::tp {

namespace {

std::string word(Word w) {
    return std::string(spelling(w));
}

std::string bracket(const std::string& what, int index, const std::string& name) {
    std::string s = what + "[" + std::to_string(index);
    if (!name.empty()) {
        s += ":" + name;
    }
    return s + "]";
}

/// `(a,b,…)` of a CALL, or nothing.
std::string callArgs(const std::vector<Expr>& args) {
    if (args.empty()) {
        return {};
    }
    std::string text = "(";
    for (std::size_t i = 0; i < args.size(); ++i) {
        text += (i ? "," : "") + TpPrinter::expression(args[i]);
    }
    return text + ")";
}

std::string branch(const Branch& b) {
    return b.call ? word(Word::CALL) + " " + b.program + callArgs(b.args)
                  : word(Word::JMP) + " " + bracket(word(Word::LBL), b.label, {});
}

} // namespace

std::string TpPrinter::number(double value) {
    // Fixed notation only (the lexer reads no exponents), with as few decimals as give back
    // exactly the same double.
    char buf[512];
    for (int decimals = 0; decimals <= 20; ++decimals) {
        std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
        if (std::strtod(buf, nullptr) == value) {
            return buf;
        }
    }
    return buf;
}

std::string TpPrinter::expression(const Expr& e) {
    switch (e.kind) {
    case ExprKind::Number: return number(e.number);
    case ExprKind::OnOff: return word(e.number != 0 ? Word::ON : Word::OFF);
    case ExprKind::Ref: {
        std::string s = std::string(toString(e.ref)) + "[" + std::to_string(e.index);
        if (e.ref == RefKind::PR) {
            s += "," + std::to_string(e.element);
        }
        if (!e.name.empty()) {
            s += ":" + e.name;
        }
        return s + "]";
    }
    case ExprKind::Paren: return "(" + expression(e.operands[0]) + ")";
    case ExprKind::Negate: return "-" + expression(e.operands[0]);
    case ExprKind::Not:
        return e.bang ? "!" + expression(e.operands[0])
                      : word(Word::NOT) + " " + expression(e.operands[0]);
    case ExprKind::Binary: {
        const bool spelled = e.op == BinaryOp::IntDiv || e.op == BinaryOp::Mod ||
                             e.op == BinaryOp::And || e.op == BinaryOp::Or;
        const std::string op = spelled ? std::string(" ") + toString(e.op) + " " : toString(e.op);
        return expression(e.operands[0]) + op + expression(e.operands[1]);
    }
    }
    return {};
}

namespace {

/// One instruction's canonical text: an overload per kind, so a new kind fails to compile
/// until it can be printed.
struct InstructionPrinter {
    std::string operator()(const ins::Empty&) const { return {}; }
    std::string operator()(const ins::Invalid&) const { return {}; }
    std::string operator()(const ins::Comment& c) const {
        return (c.multiLanguage ? "--" : "!") + c.text;
    }
    std::string operator()(const ins::Disabled& d) const { return "//" + d.text; }
    std::string operator()(const ins::Label& l) const {
        return bracket(word(Word::LBL), l.index, l.name);
    }
    std::string operator()(const ins::Jump& j) const {
        return word(Word::JMP) + " " + bracket(word(Word::LBL), j.label, {});
    }
    std::string operator()(const ins::Call& c) const {
        return word(Word::CALL) + " " + c.program + callArgs(c.args);
    }
    std::string operator()(const ins::End&) const { return word(Word::END); }
    std::string operator()(const ins::Abort&) const { return word(Word::ABORT); }
    std::string operator()(const ins::Pause&) const { return word(Word::PAUSE); }
    std::string operator()(const ins::Message& m) const {
        return word(Word::MESSAGE) + "[" + m.text + "]";
    }
    std::string operator()(const ins::Motion& m) const {
        std::string text = word(m.type == MotionType::Joint ? Word::J : Word::L) + " ";
        text += bracket(word(m.target.positionRegister ? Word::PR : Word::P), m.target.index,
                        m.target.name);
        text += " " +
                (m.speedRegister ? bracket(word(Word::R), *m.speedRegister, m.speedRegisterName)
                                 : TpPrinter::number(m.speed)) +
                toString(m.unit) + " ";
        text += m.fine ? word(Word::FINE) : word(Word::CNT) + std::to_string(m.cnt);
        if (m.offsetPr) {
            text += " Offset," + bracket(word(Word::PR), *m.offsetPr, {});
        }
        if (m.toolOffsetPr) {
            text += " Tool_Offset," + bracket(word(Word::PR), *m.toolOffsetPr, {});
        }
        if (m.skipLabel) {
            text += " Skip," + bracket(word(Word::LBL), *m.skipLabel, {});
        }
        for (const std::string& option : m.ignoredOptions) {
            text += " " + option;
        }
        return text;
    }
    std::string operator()(const ins::UFrame& f) const {
        return word(Word::UFRAME_NUM) + "=" + std::to_string(f.index);
    }
    std::string operator()(const ins::UTool& t) const {
        return word(Word::UTOOL_NUM) + "=" + std::to_string(t.index);
    }
    std::string operator()(const ins::Override& o) const {
        return word(Word::OVERRIDE) + "=" + std::to_string(o.percent) + "%";
    }
    std::string operator()(const ins::Output& o) const {
        std::string text = bracket(toString(o.io), o.index, o.name) + "=";
        switch (o.value) {
        case OutputValue::On: return text + word(Word::ON);
        case OutputValue::Off: return text + word(Word::OFF);
        case OutputValue::Pulse:
            return text + word(Word::PULSE) +
                   (o.pulseS ? "," + TpPrinter::number(*o.pulseS) + "sec" : "");
        case OutputValue::Expression: return text + TpPrinter::expression(o.expr);
        }
        return text;
    }
    std::string operator()(const ins::RegisterAssign& r) const {
        return bracket(word(Word::R), r.index, r.name) + "=" + TpPrinter::expression(r.value);
    }
    std::string operator()(const ins::PosRegAssign& a) const {
        std::string text = bracket(word(Word::PR), a.index, a.name) + "=";
        switch (a.source) {
        case PosRegSource::Lpos: return text + word(Word::LPOS);
        case PosRegSource::Jpos: return text + word(Word::JPOS);
        case PosRegSource::P: return text + bracket(word(Word::P), a.sourceIndex, {});
        case PosRegSource::PR: return text + bracket(word(Word::PR), a.sourceIndex, {});
        }
        return text;
    }
    std::string operator()(const ins::PosRegElement& e) const {
        std::string text =
            word(Word::PR) + "[" + std::to_string(e.index) + "," + std::to_string(e.element);
        if (!e.name.empty()) {
            text += ":" + e.name;
        }
        return text + "]=" + TpPrinter::expression(e.value);
    }
    std::string operator()(const ins::If& i) const {
        return word(Word::IF) + " " + TpPrinter::expression(i.condition) + "," +
               (i.assignment.empty() ? branch(i.branch)
                                     : TpPrinter::statement(i.assignment.front()));
    }
    std::string operator()(const ins::Select& s) const {
        return word(Word::SELECT) + " " + bracket(word(Word::R), s.index, s.name) + "=" +
               TpPrinter::expression(s.value) + "," + branch(s.branch);
    }
    std::string operator()(const ins::SelectCase& c) const {
        return "=" + TpPrinter::expression(c.value) + "," + branch(c.branch);
    }
    std::string operator()(const ins::SelectElse& e) const {
        return word(Word::ELSE) + "," + branch(e.branch);
    }
    std::string operator()(const ins::For& f) const {
        return word(Word::FOR) + " " + bracket(word(Word::R), f.index, f.name) + "=" +
               TpPrinter::expression(f.start) + " " + word(f.downTo ? Word::DOWNTO : Word::TO) +
               " " + TpPrinter::expression(f.end);
    }
    std::string operator()(const ins::EndFor&) const { return word(Word::ENDFOR); }
    std::string operator()(const ins::WaitTime& w) const {
        return word(Word::WAIT) + " " + TpPrinter::number(w.seconds) + "(sec)";
    }
    std::string operator()(const ins::IfThen& i) const {
        return word(Word::IF) + " " + TpPrinter::expression(i.condition) + " " + word(Word::THEN);
    }
    std::string operator()(const ins::Else&) const { return word(Word::ELSE); }
    std::string operator()(const ins::EndIf&) const { return word(Word::ENDIF); }
    std::string operator()(const ins::Payload& p) const {
        return bracket(word(Word::PAYLOAD), p.index, {});
    }
    std::string operator()(const ins::UserAlarm& u) const {
        return bracket(word(Word::UALM), u.index, {});
    }
    std::string operator()(const ins::Timer& t) const {
        const Word op = t.op == TimerOp::Start  ? Word::START
                        : t.op == TimerOp::Stop ? Word::STOP
                                                : Word::RESET;
        return bracket(word(Word::TIMER), t.index, {}) + "=" + word(op);
    }
    std::string operator()(const ins::SkipCondition& k) const {
        return word(Word::SKIP) + " " + word(Word::CONDITION) + " " +
               TpPrinter::expression(k.condition);
    }
    std::string operator()(const ins::WaitCondition& w) const {
        return word(Word::WAIT) + " " + TpPrinter::expression(w.condition) +
               (w.timeout ? " " + word(Word::TIMEOUT) + "," +
                                bracket(word(Word::LBL), w.timeout->label, {})
                          : "");
    }
};

} // namespace

std::string TpPrinter::statement(const Statement& s) {
    return std::visit(InstructionPrinter{}, s.instruction);
}

std::string TpPrinter::print(const Program& program) {
    std::string out;
    if (program.lsFile) {
        out += "/PROG  " + program.name + "\n";
        for (const std::string& h : program.headerLines) {
            out += h + "\n";
        }
        out += "/MN\n";
    }
    for (const ProgramLine& line : program.lines) {
        std::string text;
        if (line.number) {
            char buf[32];
            std::snprintf(buf, sizeof buf, program.lsFile ? "%4d:  " : "%d: ", *line.number);
            text += buf;
        }
        if (!line.statement.is<ins::Empty>()) {
            text += statement(line.statement) + " ;";
        }
        for (const std::string& note : line.notes) {
            text += " (" + note + ")";
        }
        while (!text.empty() && text.back() == ' ') {
            text.pop_back();
        }
        out += text + "\n";
    }
    if (program.lsFile) {
        out += "/POS\n";
        for (const PositionEntry& p : program.positions) {
            out += "P[" + std::to_string(p.index);
            if (!p.name.empty()) {
                // Quoted, unless the name holds a quote itself: then it was read raw (up to
                // the ']') and is written back raw, so it reads back the same (found by
                // fuzz/fuzz_tp_program).
                const bool quote = p.name.find('"') == std::string::npos;
                out += quote ? ":\"" + p.name + "\"" : ":" + p.name;
            }
            const auto frame = [](int f) {
                return f == PositionEntry::kNoFrame ? std::string("F") : std::to_string(f);
            };
            const auto value = [&p](double v) {
                return p.taught ? number(v) : std::string("********");
            };
            out += "]{\n   GP1:\n\tUF : " + frame(p.userFrame) + ", UT : " + frame(p.userTool);
            if (!p.config.empty()) {
                out += ",\tCONFIG : '" + p.config + "'";
            }
            out += ",\n";
            const char* const names[] = {p.joint ? "J1" : "X", p.joint ? "J2" : "Y",
                                         p.joint ? "J3" : "Z"};
            const char* unit = p.joint ? " deg" : " mm";
            for (Eigen::Index i = 0; i < 3; ++i) {
                out += std::string(i == 0 ? "\t" : ",\t") + names[i] + " = " + value(p.values[i]) +
                       unit;
            }
            if (!p.joint) {
                out += ",\n\tW = " + value(p.orientation[0]) +
                       " deg,\tP = " + value(p.orientation[1]) +
                       " deg,\tR = " + value(p.orientation[2]) + " deg";
            }
            out += "\n};\n";
        }
        out += "/END\n";
    }
    return out;
}

} // namespace deltalab::core::tp
