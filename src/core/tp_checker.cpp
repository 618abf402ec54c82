#include <algorithm>
#include <cctype>
#include <map>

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

/// How many of each I/O kind the robot's register map has (docs/register-map.md); 0 for the
/// registers, which have no upper bound.
int ioCount(RefKind kind) {
    switch (kind) {
    case RefKind::RI:
        return 1; // the effector sensor is the only robot input
    case RefKind::DI:
        return regs::kDigitalInputCount;
    case RefKind::RO:
        return regs::kRobotOutputCount;
    case RefKind::DO:
        return regs::kDigitalOutputCount;
    case RefKind::R:
    case RefKind::PR:
        return 0;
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
        std::vector<SourcePos> forStack;
        StatementKind previous = StatementKind::Empty;
        for (m_line = 0; m_line < m_program.lines.size(); ++m_line) {
            const Statement& s = m_program.lines[m_line].statement;
            checkStatement(s, previous);
            if (s.kind == StatementKind::For) {
                forStack.push_back(s.pos);
            } else if (s.kind == StatementKind::EndFor) {
                if (forStack.empty()) {
                    report(s.pos, "ENDFOR without FOR");
                } else {
                    forStack.pop_back();
                }
            }
            if (s.kind != StatementKind::Empty) {
                previous = s.kind;
            }
        }
        for (const SourcePos& pos : forStack) {
            report(pos, "FOR without ENDFOR");
        }
        return std::move(m_problems);
    }

private:
    void report(SourcePos pos, std::string message) {
        m_problems.push_back({pos, std::move(message)});
    }

    void collectLabels() {
        for (std::size_t i = 0; i < m_program.lines.size(); ++i) {
            const Statement& s = m_program.lines[i].statement;
            if (s.kind != StatementKind::Label) {
                continue;
            }
            const auto [it, inserted] = m_labels.emplace(s.index, i);
            if (!inserted) {
                report(s.indexPos,
                       "duplicate label LBL[" + std::to_string(s.index) + "] (first on line " +
                           std::to_string(m_program.lines[it->second].sourceLine) + ")");
            }
        }
    }

    /// The FOR … ENDFOR pairs, matched as the runner matches them (innermost first).
    void collectLoops() {
        std::vector<std::size_t> open;
        for (std::size_t i = 0; i < m_program.lines.size(); ++i) {
            const StatementKind kind = m_program.lines[i].statement.kind;
            if (kind == StatementKind::For) {
                open.push_back(i);
            } else if (kind == StatementKind::EndFor && !open.empty()) {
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

    /// The index of an I/O signal: ≥ 1 and within the register map.
    void checkIo(RefKind kind, int index, SourcePos pos) {
        if (!checkIndex(toString(kind), index, pos)) {
            return;
        }
        const int count = ioCount(kind);
        if (count > 0 && index > count) {
            const std::string name = toString(kind);
            report(pos,
                   name + "[" + std::to_string(index) + "] does not exist: the robot has " +
                       (count == 1 ? name + "[1] only"
                                   : name + "[1].." + name + "[" + std::to_string(count) + "]"));
        }
    }

    void checkCall(const std::string& name, SourcePos pos) {
        if (sameName(name, m_program.name)) {
            return;
        }
        if (!m_options.programExists || !m_options.programExists(name)) {
            report(pos, "unknown program '" + name + "'");
        }
    }

    void checkBranch(const Branch& b) {
        if (b.call) {
            checkCall(b.program, b.pos);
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
            if (!m_program.position(index)) {
                report(pos, p + " is not taught (not in the program's /POS section)");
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
        if (m.type == MotionType::Joint && !percent) {
            report(m.speedPos, std::string("J speed must be in %, not ") + toString(m.unit));
        } else if (m.type == MotionType::Linear && percent) {
            report(m.speedPos, "L speed must be in mm/sec or cm/min, not %");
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
    }

    void checkStatement(const Statement& s, StatementKind previous) {
        switch (s.kind) {
        case StatementKind::Label:
            checkIndex("LBL", s.index, s.indexPos);
            break;
        case StatementKind::Jump:
            checkLabel(s.index, s.indexPos);
            break;
        case StatementKind::Call:
            checkCall(s.text, s.indexPos);
            break;
        case StatementKind::Motion:
            checkMotion(s.motion);
            break;
        case StatementKind::Override:
            if (s.index < 1 || s.index > 100) {
                report(s.indexPos, "OVERRIDE must be 1..100%");
            }
            break;
        case StatementKind::Output:
            checkIo(s.io, s.index, s.indexPos);
            break;
        case StatementKind::RegisterAssign:
            checkIndex("R", s.index, s.indexPos);
            checkExpr(s.expr);
            break;
        case StatementKind::PosRegAssign:
            checkIndex("PR", s.index, s.indexPos);
            if (s.source == PosRegSource::P) {
                checkTaught(s.sourceIndex, s.sourcePos);
            } else if (s.source == PosRegSource::PR) {
                checkIndex("PR", s.sourceIndex, s.sourcePos);
            }
            break;
        case StatementKind::PosRegElement:
            checkIndex("PR", s.index, s.indexPos);
            if (s.element < 1 || s.element > 6) {
                report(s.indexPos, "PR element " + std::to_string(s.element) + " is outside 1..6");
            }
            checkExpr(s.expr);
            break;
        case StatementKind::If:
            checkExpr(s.expr);
            checkBranch(s.branch);
            break;
        case StatementKind::Select:
            checkIndex("R", s.index, s.indexPos);
            checkExpr(s.expr);
            checkBranch(s.branch);
            break;
        case StatementKind::SelectCase:
        case StatementKind::SelectElse:
            if (previous != StatementKind::Select && previous != StatementKind::SelectCase) {
                report(s.pos, s.kind == StatementKind::SelectElse
                                  ? "ELSE outside a SELECT"
                                  : "a SELECT case ('=value, …') outside a SELECT");
            }
            checkExpr(s.expr);
            checkBranch(s.branch);
            break;
        case StatementKind::For:
            checkIndex("R", s.index, s.indexPos);
            checkExpr(s.expr);
            checkExpr(s.expr2);
            break;
        case StatementKind::WaitCondition:
            checkExpr(s.expr);
            if (s.hasBranch) {
                checkLabel(s.branch.label, s.branch.pos);
            }
            break;
        default:
            break;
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
    std::size_t m_line = 0; ///< index of the line being checked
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
    std::vector<Problem> problems = parsed.problems;
    std::vector<Problem> semantic = Checker(parsed.program, options).run();
    problems.insert(problems.end(), semantic.begin(), semantic.end());
    sortProblems(problems);
    return problems;
}

} // namespace deltalab::core::tp
