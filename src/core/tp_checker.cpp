#include <algorithm>
#include <cctype>
#include <iterator>
#include <map>
#include <set>

#include <deltalab/core/register_map.h>
#include <deltalab/core/tp_checker.h>
#include <deltalab/core/tp_printer.h>

namespace deltalab::core::tp {

namespace {

bool sameName(const std::string& a, const std::string& b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::toupper(static_cast<unsigned char>(x)) ==
                      std::toupper(static_cast<unsigned char>(y));
           });
}

/// GI[1]/GO[1] are DI/DO[1..8], GI[2]/GO[2] DI/DO[9..16] (docs/program-language.md).
constexpr int kGroupCount = 2;

/// How many of each I/O kind the robot's register map has (docs/register-map.md); 0 for the
/// registers, which have no upper bound.
int ioCount(RefKind kind) {
    switch (kind) {
    case RefKind::RI: return 1; // the effector sensor is the only robot input
    case RefKind::DI: return regs::kDigitalInputCount;
    case RefKind::RO: return regs::kRobotOutputCount;
    case RefKind::DO: return regs::kDigitalOutputCount;
    case RefKind::GI:
    case RefKind::GO: return kGroupCount;
    case RefKind::R:
    case RefKind::PR:
    case RefKind::F:
    case RefKind::AR:
    case RefKind::TIMER: return 0;
    }
    return 0;
}

class Checker {
public:
    Checker(const Program& program, const CheckOptions& options)
        : m_program(program)
        , m_options(options) {}

    std::vector<Problem> run() {
        collectLabels();
        collectLoops();
        for (m_line = 0; m_line < m_program.lines.size(); ++m_line) {
            const Statement& s = m_program.lines[m_line].statement;
            m_statement = &s;
            std::visit(*this, s.instruction);
            if (!s.is<ins::Empty>()) {
                m_previous = &s;
            }
        }
        for (const SourcePos& pos : m_forStack) {
            report(pos, "FOR without ENDFOR");
        }
        for (const Block& b : m_ifStack) {
            report(b.pos, "IF … THEN without ENDIF");
        }
        return std::move(m_problems);
    }

    // One check per instruction kind (std::visit): a new kind fails to compile until it has one.
    void operator()(const ins::Empty&) {}
    void operator()(const ins::Invalid&) {} // the parser reported it
    void operator()(const ins::Comment&) {}
    void operator()(const ins::Disabled&) {}
    void operator()(const ins::Label& l) { checkIndex("LBL", l.index, l.indexPos); }
    void operator()(const ins::Jump& j) { checkLabel(j.label, j.labelPos); }
    void operator()(const ins::Call& c) {
        checkCall(c.program, c.programPos);
        for (const Expr& a : c.args) {
            checkExpr(a);
        }
    }
    void operator()(const ins::End&) {}
    void operator()(const ins::Abort&) {}
    void operator()(const ins::Pause&) {}
    void operator()(const ins::Message&) {}
    void operator()(const ins::Motion& m) { checkMotion(m); }
    void operator()(const ins::UFrame&) {}
    void operator()(const ins::UTool&) {}
    void operator()(const ins::Override& o) {
        if (o.percent < 1 || o.percent > 100) {
            report(o.percentPos, "OVERRIDE must be 1..100%");
        }
    }
    void operator()(const ins::Output& o) {
        checkIo(o.io, o.index, o.indexPos);
        if (o.value == OutputValue::Expression) {
            checkExpr(o.expr);
        }
    }
    void operator()(const ins::RegisterAssign& r) {
        checkIndex("R", r.index, r.indexPos);
        checkExpr(r.value);
    }
    void operator()(const ins::PosRegAssign& a) {
        checkIndex("PR", a.index, a.indexPos);
        if (a.source == PosRegSource::P) {
            checkTaught(a.sourceIndex, a.sourcePos);
        } else if (a.source == PosRegSource::PR) {
            checkIndex("PR", a.sourceIndex, a.sourcePos);
        }
    }
    void operator()(const ins::PosRegElement& e) {
        checkIndex("PR", e.index, e.indexPos);
        if (e.element < 1 || e.element > 6) {
            report(e.indexPos, "PR element " + std::to_string(e.element) + " is outside 1..6");
        }
        checkExpr(e.value);
    }
    void operator()(const ins::If& i) {
        checkExpr(i.condition);
        if (i.assignment.empty()) {
            checkBranch(i.branch);
        } else {
            std::visit(*this, i.assignment.front().instruction);
        }
    }
    void operator()(const ins::Select& sel) {
        checkIndex("R", sel.index, sel.indexPos);
        checkExpr(sel.value);
        checkBranch(sel.branch);
    }
    void operator()(const ins::SelectCase& c) {
        checkUnderSelect("a SELECT case ('=value, …') outside a SELECT");
        checkExpr(c.value);
        checkBranch(c.branch);
    }
    void operator()(const ins::SelectElse& e) {
        checkUnderSelect("ELSE outside a SELECT");
        checkBranch(e.branch);
    }
    void operator()(const ins::For& f) {
        checkIndex("R", f.index, f.indexPos);
        checkExpr(f.start);
        checkExpr(f.end);
        m_forStack.push_back(m_statement->pos);
    }
    void operator()(const ins::EndFor&) {
        if (m_forStack.empty()) {
            report(m_statement->pos, "ENDFOR without FOR");
        } else {
            m_forStack.pop_back();
        }
    }
    void operator()(const ins::IfThen& i) {
        checkExpr(i.condition);
        m_ifStack.push_back({m_statement->pos, false});
    }
    void operator()(const ins::Else&) {
        if (m_ifStack.empty()) {
            report(m_statement->pos, "ELSE without IF … THEN");
        } else if (m_ifStack.back().sawElse) {
            report(m_statement->pos, "a second ELSE for one IF … THEN");
        } else {
            m_ifStack.back().sawElse = true;
        }
    }
    void operator()(const ins::EndIf&) {
        if (m_ifStack.empty()) {
            report(m_statement->pos, "ENDIF without IF … THEN");
        } else {
            m_ifStack.pop_back();
        }
    }
    void operator()(const ins::Payload& p) { checkIndex("PAYLOAD", p.index, p.indexPos); }
    void operator()(const ins::UserAlarm& u) { checkIndex("UALM", u.index, u.indexPos); }
    void operator()(const ins::Timer& t) { checkIndex("TIMER", t.index, t.indexPos); }
    void operator()(const ins::SkipCondition& k) { checkExpr(k.condition); }
    void operator()(const ins::WaitTime&) {}
    void operator()(const ins::WaitCondition& w) {
        checkExpr(w.condition);
        if (w.timeout) {
            checkLabel(w.timeout->label, w.timeout->pos);
        }
    }

private:
    void report(SourcePos pos, std::string message) {
        m_problems.push_back({pos, std::move(message)});
    }

    void collectLabels() {
        for (std::size_t i = 0; i < m_program.lines.size(); ++i) {
            const ins::Label* l = m_program.lines[i].statement.as<ins::Label>();
            if (!l) {
                continue;
            }
            const auto [it, inserted] = m_labels.emplace(l->index, i);
            if (!inserted) {
                report(l->indexPos,
                       "duplicate label LBL[" + std::to_string(l->index) + "] (first on line " +
                           std::to_string(m_program.lines[it->second].sourceLine) + ")");
            }
        }
    }

    /// The FOR … ENDFOR pairs, matched as the runner matches them (innermost first).
    void collectLoops() {
        std::vector<std::size_t> open;
        for (std::size_t i = 0; i < m_program.lines.size(); ++i) {
            const Statement& s = m_program.lines[i].statement;
            if (s.is<ins::For>()) {
                open.push_back(i);
            } else if (s.is<ins::EndFor>() && !open.empty()) {
                m_loops.push_back({open.back(), i});
                open.pop_back();
            }
        }
    }

    /// A jump from outside a FOR body to a label inside it would reach the ENDFOR without its
    /// FOR having run, so the loop's count and end are undefined: refused, as FANUC raises an
    /// alarm at such an ENDFOR. Leaving a loop by a jump is fine.
    void checkJumpIntoLoop(std::size_t from, std::size_t label, SourcePos pos) {
        const Loop* outermost = nullptr;
        for (const Loop& loop : m_loops) {
            const bool labelInside = loop.forLine < label && label < loop.endLine;
            const bool fromInside = loop.forLine < from && from < loop.endLine;
            if (labelInside && !fromInside && (!outermost || loop.forLine < outermost->forLine)) {
                outermost = &loop;
            }
        }
        if (outermost) {
            report(pos, "jump into the FOR loop of line " +
                            std::to_string(m_program.lines[outermost->forLine].sourceLine) +
                            " from outside it: its ENDFOR would run without the FOR (jump to "
                            "a label before the FOR instead)");
        }
    }

    bool checkIndex(const char* what, int index, SourcePos pos) {
        if (index == 0) {
            report(pos, std::string("index 0: ") + what + "[0] does not exist, indices start at 1");
            return false;
        }
        return true;
    }

    void checkLabel(int label, SourcePos pos) {
        if (!checkIndex("LBL", label, pos)) {
            return;
        }
        const auto it = m_labels.find(label);
        if (it == m_labels.end()) {
            report(pos, "unknown label LBL[" + std::to_string(label) + "]");
            return;
        }
        checkJumpIntoLoop(m_line, it->second, pos);
    }

    /// The index of an I/O signal: ≥ 1 and within the register map. A signal past the map is a
    /// feature of the plant the program was written for, not a mistake in it: refused once per
    /// kind, at its first use, so a plant program that writes DO[49]..DO[60] is told once that
    /// the virtual robot has DO[1]..DO[16] only.
    void checkIo(RefKind kind, int index, SourcePos pos) {
        if (!checkIndex(toString(kind), index, pos)) {
            return;
        }
        const int count = ioCount(kind);
        if (count > 0 && index > count && m_missingIo.insert(kind).second) {
            const std::string name = toString(kind);
            const std::string last = name + "[" + std::to_string(count) + "]";
            m_problems.push_back({pos,
                                  name + "[" + std::to_string(index) +
                                      "] is not supported by DeltaLab (the virtual robot has " +
                                      (count == 1 ? last + " only" : name + "[1].." + last) + ")",
                                  Severity::Unsupported, name + "[] beyond " + last});
        }
    }

    void checkCall(const std::string& name, SourcePos pos) {
        if (sameName(name, m_program.name)) {
            return;
        }
        if (m_options.lenientCalls) {
            return; // an external program of the backup this file comes from
        }
        if (!m_options.programExists || !m_options.programExists(name)) {
            report(pos, "unknown program '" + name + "'");
        }
    }

    void checkBranch(const Branch& b) {
        if (b.call) {
            checkCall(b.program, b.pos);
            for (const Expr& a : b.args) {
                checkExpr(a);
            }
        } else {
            checkLabel(b.label, b.pos);
        }
    }

    void checkTaught(int index, SourcePos pos) {
        if (!checkIndex("P", index, pos)) {
            return;
        }
        const std::string p = "P[" + std::to_string(index) + "]";
        if (!m_program.positions.empty()) {
            const PositionEntry* entry = m_program.position(index);
            if (!entry) { // a refused entry was reported where it is
                report(pos, p + " is not taught (not in the program's /POS section)");
            } else if (!entry->taught) {
                report(pos, p + " is not taught (its /POS entry is ********)");
            }
            return;
        }
        const std::size_t rows = m_options.points ? m_options.points->size() : 0;
        if (static_cast<std::size_t>(index) > rows) {
            report(pos, p + " is not taught (no /POS section and the Position table has " +
                            std::to_string(rows) + (rows == 1 ? " row)" : " rows)"));
        }
    }

    void checkExpr(const Expr& e) {
        if (e.kind == ExprKind::Ref) {
            if (ioCount(e.ref) > 0) {
                checkIo(e.ref, e.index, e.pos);
            } else if (checkIndex(toString(e.ref), e.index, e.pos) && e.ref == RefKind::PR &&
                       (e.element < 1 || e.element > 6)) {
                report(e.pos, "PR element " + std::to_string(e.element) + " is outside 1..6");
            }
        }
        for (const Expr& o : e.operands) {
            checkExpr(o);
        }
    }

    void checkMotion(const MotionStatement& m) {
        if (m.target.positionRegister) {
            checkIndex("PR", m.target.index, m.target.pos);
        } else {
            checkTaught(m.target.index, m.target.pos);
        }
        const bool percent = m.unit == SpeedUnit::Percent;
        if (m.speedRegister) {
            checkIndex("R", *m.speedRegister, m.speedPos); // its value is checked when it runs
        }
        if (m.type == MotionType::Joint && !percent) {
            report(m.speedPos, std::string("J speed must be in %, not ") + toString(m.unit));
        } else if (m.type == MotionType::Linear && percent) {
            report(m.speedPos, "L speed must be in mm/sec or cm/min, not %");
        } else if (m.speedRegister) {
        } else if (!(m.speed > 0)) {
            report(m.speedPos, "speed must be greater than 0");
        } else if (percent && m.speed > 100) {
            report(m.speedPos, "J speed " + TpPrinter::number(m.speed) + "% is above 100%");
        }
        if (!m.fine && m.cnt > 100) {
            report(m.terminationPos, "CNT" + std::to_string(m.cnt) + " is outside 0..100");
        }
        if (m.offsetPr) {
            checkIndex("PR", *m.offsetPr, m.offsetPos);
        }
        if (m.toolOffsetPr) {
            checkIndex("PR", *m.toolOffsetPr, m.toolOffsetPos);
        }
        if (m.skipLabel) {
            checkLabel(*m.skipLabel, m.skipPos);
        }
    }

    /// A SELECT case or ELSE continues the SELECT (or case) on the line before it.
    void checkUnderSelect(const char* message) {
        if (!m_previous || !(m_previous->is<ins::Select>() || m_previous->is<ins::SelectCase>())) {
            report(m_statement->pos, message);
        }
    }

    const Program& m_program;
    const CheckOptions& m_options;
    struct Loop {
        std::size_t forLine; ///< index in m_program.lines of the FOR
        std::size_t endLine; ///< … of its ENDFOR
    };
    std::map<int, std::size_t> m_labels; ///< label → index in m_program.lines of its LBL
    std::vector<Loop> m_loops;
    std::set<RefKind> m_missingIo;          ///< kinds with a signal outside the map, reported
    std::size_t m_line = 0;                 ///< index of the line being checked
    const Statement* m_statement = nullptr; ///< … its statement
    const Statement* m_previous = nullptr;  ///< the last non-empty statement before it
    std::vector<SourcePos> m_forStack;      ///< the FORs open at this line
    struct Block {
        SourcePos pos; ///< the IF … THEN
        bool sawElse;
    };
    std::vector<Block> m_ifStack; ///< the block IFs open at this line
    std::vector<Problem> m_problems;
};

void sortProblems(std::vector<Problem>& problems) {
    std::stable_sort(problems.begin(), problems.end(), [](const Problem& a, const Problem& b) {
        return a.pos.line != b.pos.line ? a.pos.line < b.pos.line : a.pos.column < b.pos.column;
    });
}

} // namespace

std::vector<Problem> TpChecker::check(const Program& program, const CheckOptions& options) {
    std::vector<Problem> problems = Checker(program, options).run();
    sortProblems(problems);
    return problems;
}

std::vector<Problem> TpChecker::check(const ParseResult& parsed, const CheckOptions& options) {
    std::vector<Problem> semantic = Checker(parsed.program, options).run();
    // A program that uses a refused feature is reported by those features only (the parser's
    // and the signals past the map): what DeltaLab would say about the rest follows from them
    // (a label on a refused line, a move to a refused position, …), so the student sees the
    // causes, not a cascade.
    std::vector<Problem> refused;
    for (const std::vector<Problem>* list :
         std::initializer_list<const std::vector<Problem>*>{&parsed.problems, &semantic}) {
        std::copy_if(list->begin(), list->end(), std::back_inserter(refused),
                     [](const Problem& p) { return p.severity == Severity::Unsupported; });
    }
    if (std::any_of(parsed.problems.begin(), parsed.problems.end(),
                    [](const Problem& p) { return p.severity == Severity::Unsupported; })) {
        sortProblems(refused);
        return refused;
    }
    std::vector<Problem> problems = parsed.problems;
    problems.insert(problems.end(), semantic.begin(), semantic.end());
    sortProblems(problems);
    return problems;
}

} // namespace deltalab::core::tp
