/// The /POS section of an LS file: `P[n:"name"]{ GP1: UF : 0, UT : 0, J1 = … deg, … };`.

#include <algorithm>
#include <string>

#include "tp_line_parser.h"

namespace deltalab::core::tp {

bool LineParser::parsePosition(PositionEntry* p) {
    p->pos = m_lx.peek().pos;
    SourcePos indexPos;
    if (!expectWord(Word::P) || !expectSymbol("[") || !parseInt(&p->index, &indexPos, "an index")) {
        return false;
    }
    if (acceptSymbol(":")) {
        const Token n = m_lx.peek();
        if (n.kind == TokenKind::String) {
            m_lx.next();
            p->name = n.text;
        } else {
            p->name = m_lx.rawUntil(']');
        }
    }
    if (!expectSymbol("]") || !expectSymbol("{")) {
        return false;
    }
    const std::string name = "P[" + std::to_string(p->index) + "]";
    const Token group = m_lx.peek();
    if (group.kind == TokenKind::Identifier && upper(group.text) != "GP1" &&
        upper(group.text).rfind("GP", 0) == 0) {
        p->refused = true;
        return unsupported(group.pos, name + " (" + group.text + ")", "GP2..GP5",
                           "a position of another motion group");
    }
    if (!expectName("GP1") || !expectSymbol(":")) {
        return false;
    }
    bool seen[6] = {false, false, false, false, false, false}; // J1 J2 J3 X Y Z
    while (!isSymbol("}")) {
        const Token key = m_lx.peek();
        if (key.kind == TokenKind::Identifier && upper(key.text).rfind("GP", 0) == 0) {
            p->refused = true;
            return unsupported(key.pos, name + " (" + key.text + ")", "GP2..GP5",
                               "a position of another motion group");
        }
        if (key.kind != TokenKind::Identifier) {
            return failAtNext("a position field (UF, UT, J1..J3, X, Y, Z, …) or '}'");
        }
        m_lx.next();
        const std::string k = upper(key.text);
        if (!acceptSymbol(":") && !expectSymbol("=")) {
            return false;
        }
        if (k == "CONFIG") {
            const Token v = m_lx.peek();
            if (v.kind != TokenKind::String) {
                return failAtNext("a quoted CONFIG");
            }
            m_lx.next();
            p->config = v.text;
        } else if ((k == "UF" || k == "UT") && isName("F")) {
            // UF : F: FANUC records no frame (a joint position, or one never taught).
            m_lx.next();
            (k == "UF" ? p->userFrame : p->userTool) = PositionEntry::kNoFrame;
        } else {
            double value = 0.0;
            if (isSymbol("*")) {
                // ********: the field of a position that was never taught (FANUC writes the
                // entry when a move is recorded with no position yet).
                while (isSymbol("*")) {
                    m_lx.next();
                }
                p->taught = false;
            } else {
                const bool negative = acceptSymbol("-");
                const Token v = m_lx.peek();
                if (v.kind != TokenKind::Number) {
                    return failAtNext("a number");
                }
                m_lx.next();
                value = negative ? -v.number : v.number;
            }
            static const char* const kAxes[] = {"J1", "J2", "J3", "X", "Y", "Z"};
            bool known = false;
            for (std::size_t i = 0; i < 6; ++i) {
                if (k == kAxes[i]) {
                    seen[i] = true;
                    p->values[static_cast<Eigen::Index>(i % 3)] = value;
                    known = true;
                }
            }
            if (k == "UF" || k == "UT") {
                // Clamped before the cast: a float outside int's range is undefined.
                (k == "UF" ? p->userFrame : p->userTool) =
                    static_cast<int>(std::clamp(value, -1e6, 1e6));
            } else if (k == "W" || k == "P" || k == "R") {
                p->orientation[k == "W" ? 0 : k == "P" ? 1 : 2] = value;
            } else if (k == "J4" || k == "J5" || k == "J6" || k == "J7" || k == "J8" || k == "J9") {
                p->refused = true;
                return unsupported(key.pos, name + " (J4..J6)", "J4..J6",
                                   "a six-axis position: the delta robot has three joints");
            } else if (k.size() == 2 && k[0] == 'E' && k[1] >= '1' && k[1] <= '9') {
                p->refused = true;
                return unsupported(key.pos, name + " (" + key.text + ")", "E1..E3",
                                   "an extended axis");
            } else if (!known) {
                return fail(key.pos, "unknown position field '" + key.text + "'");
            }
            if (isName("DEG") || isName("MM")) {
                m_lx.next();
            }
        }
        acceptSymbol(",");
    }
    m_lx.next(); // '}'
    const bool joint = seen[0] && seen[1] && seen[2];
    const bool cartesian = seen[3] && seen[4] && seen[5];
    if (joint == cartesian) {
        return fail(p->pos,
                    "P[" + std::to_string(p->index) + "] needs J1, J2, J3 or X, Y, Z (not both)");
    }
    p->joint = joint;
    return expectSymbol(";");
}

} // namespace deltalab::core::tp
