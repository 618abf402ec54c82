#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

#include <deltalab/core/tp_lexer.h>
#include <deltalab/core/tp_parser.h>

namespace deltalab::core::tp {

namespace {

/// Largest `N:` line number accepted (FANUC controllers number far fewer lines).
constexpr double kMaxLineNumber = 99999;
/// Deepest nesting of parentheses and unary operators (`-`, `NOT`) in one expression. Every
/// later stage (checker, printer, runner, the tree's destructor) walks an expression
/// recursively, so the parser bounds its depth rather than let a hostile file exhaust the stack.
constexpr int kMaxExprNesting = 32;
/// Most binary operators in one line's expressions: a chain `1+1+…` is a tree as deep as it is
/// long. Real programs use a handful; FANUC's editor limits a line far below this.
constexpr int kMaxExprOperators = 256;

std::string upper(std::string s) {
    for (char& c : s) {
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    }
    return s;
}

std::string_view trimView(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) {
        s.remove_prefix(1);
    }
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
        s.remove_suffix(1);
    }
    return s;
}

/// How a token reads in a message: 'x', or "end of line".
std::string describe(const Token& t) {
    switch (t.kind) {
    case TokenKind::End:
        return "end of line";
    case TokenKind::String:
        return "'" + t.text + "'";
    default:
        return "'" + t.text + "'";
    }
}

/// Thrown nowhere: parse functions return false after recording the line's first error.
class LineParser {
public:
    LineParser(TpLexer& lexer, std::vector<Problem>& problems)
        : m_lx(lexer)
        , m_problems(problems) {}

    bool fail(SourcePos pos, std::string message) {
        if (!m_failed) {
            m_problems.push_back({pos, std::move(message)});
            m_failed = true;
        }
        return false;
    }
    bool failAtNext(const std::string& expected) {
        const Token& t = m_lx.peek();
        if (t.kind == TokenKind::Error) {
            return fail(t.pos, t.text);
        }
        return fail(t.pos, "expected " + expected + ", found " + describe(t));
    }

    bool isSymbol(const char* s) {
        const Token& t = m_lx.peek();
        return t.kind == TokenKind::Symbol && t.text == s;
    }
    bool isKeyword(const char* s) {
        const Token& t = m_lx.peek();
        return t.kind == TokenKind::Identifier && upper(t.text) == s;
    }
    bool acceptSymbol(const char* s) {
        if (isSymbol(s)) {
            m_lx.next();
            return true;
        }
        return false;
    }
    bool expectSymbol(const char* s) {
        if (acceptSymbol(s)) {
            return true;
        }
        return failAtNext(std::string("'") + s + "'");
    }
    bool expectKeyword(const char* s) {
        if (isKeyword(s)) {
            m_lx.next();
            return true;
        }
        return failAtNext(s);
    }

    /// A whole non-negative number.
    bool parseInt(int* out, SourcePos* pos, const char* what) {
        const Token& t = m_lx.peek();
        if (t.kind != TokenKind::Number) {
            return failAtNext(what);
        }
        if (t.number != std::floor(t.number) || t.number > 1e6) {
            return fail(t.pos,
                        std::string(what) + " must be a whole number, found '" + t.text + "'");
        }
        if (pos) {
            *pos = t.pos;
        }
        *out = static_cast<int>(t.number);
        m_lx.next();
        return true;
    }

    /// `[n]` or `[n:name]`; the '[' is next.
    bool parseBracketIndex(int* index, SourcePos* pos, std::string* name) {
        if (!expectSymbol("[") || !parseInt(index, pos, "an index")) {
            return false;
        }
        if (acceptSymbol(":")) {
            const std::string text = m_lx.rawUntil(']');
            if (name) {
                *name = text;
            }
        }
        return expectSymbol("]");
    }

    bool parseBranch(Branch* b) {
        if (isKeyword("JMP")) {
            m_lx.next();
            b->call = false;
            if (!expectKeyword("LBL")) {
                return false;
            }
            std::string ignored;
            return parseBracketIndex(&b->label, &b->pos, &ignored);
        }
        if (isKeyword("CALL")) {
            m_lx.next();
            b->call = true;
            return parseProgramName(&b->program, &b->pos);
        }
        return failAtNext("JMP LBL[n] or CALL program");
    }

    bool parseProgramName(std::string* name, SourcePos* pos) {
        const Token& t = m_lx.peek();
        if (t.kind != TokenKind::Identifier) {
            return failAtNext("a program name");
        }
        *name = t.text;
        *pos = t.pos;
        m_lx.next();
        return true;
    }

    // Expressions: OR < AND < comparison < + - < * / DIV MOD < unary < primary.
    bool parseExpr(Expr* e) { return parseOr(e); }

    bool parseBinaryLevel(Expr* e, bool (LineParser::*operand)(Expr*),
                          bool (LineParser::*matchOp)(BinaryOp*), bool chain) {
        if (!(this->*operand)(e)) {
            return false;
        }
        BinaryOp op{};
        while (true) {
            const SourcePos opPos = m_lx.position();
            if (!(this->*matchOp)(&op)) {
                break;
            }
            if (++m_operators > kMaxExprOperators) {
                return fail(opPos, "expression too long: more than " +
                                       std::to_string(kMaxExprOperators) + " operators in a line");
            }
            Expr bin;
            bin.kind = ExprKind::Binary;
            bin.op = op;
            bin.pos = e->pos;
            Expr rhs;
            if (!(this->*operand)(&rhs)) {
                return false;
            }
            bin.operands.push_back(std::move(*e));
            bin.operands.push_back(std::move(rhs));
            *e = std::move(bin);
            if (!chain) {
                break;
            }
        }
        return true;
    }
    bool matchOr(BinaryOp* op) {
        if (isKeyword("OR")) {
            m_lx.next();
            *op = BinaryOp::Or;
            return true;
        }
        return false;
    }
    bool matchAnd(BinaryOp* op) {
        if (isKeyword("AND")) {
            m_lx.next();
            *op = BinaryOp::And;
            return true;
        }
        return false;
    }
    bool matchCompare(BinaryOp* op) {
        static const std::pair<const char*, BinaryOp> kOps[] = {
            {"=", BinaryOp::Eq},  {"<>", BinaryOp::Ne}, {"<", BinaryOp::Lt},
            {"<=", BinaryOp::Le}, {">", BinaryOp::Gt},  {">=", BinaryOp::Ge}};
        for (const auto& [text, value] : kOps) {
            if (acceptSymbol(text)) {
                *op = value;
                return true;
            }
        }
        return false;
    }
    bool matchAdd(BinaryOp* op) {
        if (acceptSymbol("+")) {
            *op = BinaryOp::Add;
            return true;
        }
        if (acceptSymbol("-")) {
            *op = BinaryOp::Sub;
            return true;
        }
        return false;
    }
    bool matchMul(BinaryOp* op) {
        if (acceptSymbol("*")) {
            *op = BinaryOp::Mul;
        } else if (acceptSymbol("/")) {
            *op = BinaryOp::Div;
        } else if (isKeyword("DIV")) {
            m_lx.next();
            *op = BinaryOp::IntDiv;
        } else if (isKeyword("MOD")) {
            m_lx.next();
            *op = BinaryOp::Mod;
        } else {
            return false;
        }
        return true;
    }
    bool parseOr(Expr* e) {
        return parseBinaryLevel(e, &LineParser::parseAnd, &LineParser::matchOr, true);
    }
    bool parseAnd(Expr* e) {
        return parseBinaryLevel(e, &LineParser::parseCompare, &LineParser::matchAnd, true);
    }
    bool parseCompare(Expr* e) {
        return parseBinaryLevel(e, &LineParser::parseAdd, &LineParser::matchCompare, false);
    }
    bool parseAdd(Expr* e) {
        return parseBinaryLevel(e, &LineParser::parseMul, &LineParser::matchAdd, true);
    }
    bool parseMul(Expr* e) {
        return parseBinaryLevel(e, &LineParser::parseUnary, &LineParser::matchMul, true);
    }
    bool parseUnary(Expr* e) {
        const SourcePos pos = m_lx.position();
        const bool negate = isSymbol("-");
        if (negate || isKeyword("NOT")) {
            if (!enterNesting(pos)) {
                return false;
            }
            m_lx.next();
            e->kind = negate ? ExprKind::Negate : ExprKind::Not;
            e->pos = pos;
            e->operands.resize(1);
            const bool ok = parseUnary(&e->operands[0]);
            --m_nesting;
            return ok;
        }
        return parsePrimary(e);
    }

    /// One more level of parentheses or unary operator at `pos`; false past kMaxExprNesting.
    bool enterNesting(SourcePos pos) {
        if (m_nesting >= kMaxExprNesting) {
            return fail(pos, "expression nested too deeply: more than " +
                                 std::to_string(kMaxExprNesting) +
                                 " levels of parentheses and unary operators");
        }
        ++m_nesting;
        return true;
    }

    /// R, PR, RI, DI, RO, DO for an identifier's upper-case text.
    static bool refKind(const std::string& word, RefKind* kind) {
        static const std::pair<const char*, RefKind> kRefs[] = {
            {"R", RefKind::R},   {"PR", RefKind::PR}, {"RI", RefKind::RI},
            {"DI", RefKind::DI}, {"RO", RefKind::RO}, {"DO", RefKind::DO}};
        for (const auto& [text, value] : kRefs) {
            if (word == text) {
                *kind = value;
                return true;
            }
        }
        return false;
    }

    bool parsePrimary(Expr* e) {
        const Token t = m_lx.peek();
        e->pos = t.pos;
        if (t.kind == TokenKind::Number) {
            m_lx.next();
            e->kind = ExprKind::Number;
            e->number = t.number;
            return true;
        }
        if (isSymbol("(")) {
            if (!enterNesting(t.pos)) {
                return false;
            }
            m_lx.next();
            e->kind = ExprKind::Paren;
            e->operands.resize(1);
            const bool ok = parseExpr(&e->operands[0]) && expectSymbol(")");
            --m_nesting;
            return ok;
        }
        if (t.kind == TokenKind::Identifier) {
            const std::string word = upper(t.text);
            if (word == "ON" || word == "OFF") {
                m_lx.next();
                e->kind = ExprKind::OnOff;
                e->number = word == "ON" ? 1 : 0;
                return true;
            }
            if (refKind(word, &e->ref)) {
                m_lx.next();
                e->kind = ExprKind::Ref;
                if (!expectSymbol("[") || !parseInt(&e->index, nullptr, "an index")) {
                    return false;
                }
                if (e->ref == RefKind::PR) {
                    if (!acceptSymbol(",")) {
                        return fail(t.pos, "PR[" + std::to_string(e->index) +
                                               "] in an expression needs an element: PR[i,j]");
                    }
                    if (!parseInt(&e->element, nullptr, "an element number")) {
                        return false;
                    }
                }
                if (acceptSymbol(":")) {
                    e->name = m_lx.rawUntil(']');
                }
                return expectSymbol("]");
            }
        }
        return failAtNext("a value");
    }

    bool parseMotion(Statement* s, MotionType type) {
        MotionStatement& m = s->motion;
        m.type = type;
        const Token t = m_lx.peek();
        if (t.kind != TokenKind::Identifier || (upper(t.text) != "P" && upper(t.text) != "PR")) {
            return failAtNext("P[n] or PR[n]");
        }
        m_lx.next();
        m.target.positionRegister = upper(t.text) == "PR";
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
        } else if (isKeyword("MM") || isKeyword("CM")) {
            const bool mm = isKeyword("MM");
            m_lx.next();
            if (!expectSymbol("/") || !expectKeyword(mm ? "SEC" : "MIN")) {
                return false;
            }
            m.unit = mm ? SpeedUnit::MmPerSec : SpeedUnit::CmPerMin;
        } else {
            return failAtNext("a speed unit (%, mm/sec or cm/min)");
        }
        const Token term = m_lx.peek();
        m.terminationPos = term.pos;
        const std::string word = term.kind == TokenKind::Identifier ? upper(term.text) : "";
        if (word == "FINE") {
            m_lx.next();
            m.fine = true;
        } else if (word.rfind("CNT", 0) == 0) {
            m_lx.next();
            m.fine = false;
            std::string digits = word.substr(3);
            if (digits.empty()) {
                SourcePos ignored;
                if (!parseInt(&m.cnt, &ignored, "a CNT value")) {
                    return false;
                }
            } else {
                for (char c : digits) {
                    if (c < '0' || c > '9') {
                        return fail(term.pos,
                                    "expected CNT followed by 0..100, found '" + term.text + "'");
                    }
                }
                if (digits.size() > 6) {
                    return fail(term.pos, "CNT value too large");
                }
                m.cnt = std::stoi(digits);
            }
        } else {
            return failAtNext("FINE or CNTn");
        }
        if (isKeyword("OFFSET")) {
            m_lx.next();
            m.offsetPos = m_lx.position();
            if (!expectSymbol(",") || !expectKeyword("PR")) {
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

    bool parseOutput(Statement* s) {
        if (!expectSymbol("=")) {
            return false;
        }
        const Token t = m_lx.peek();
        const std::string word = t.kind == TokenKind::Identifier ? upper(t.text) : "";
        if (word == "ON" || word == "OFF") {
            m_lx.next();
            s->output = word == "ON" ? OutputValue::On : OutputValue::Off;
            return true;
        }
        if (word == "PULSE") {
            m_lx.next();
            s->output = OutputValue::Pulse;
            if (acceptSymbol(",")) {
                const Token w = m_lx.peek();
                if (w.kind != TokenKind::Number) {
                    return failAtNext("a pulse width");
                }
                m_lx.next();
                s->pulseS = w.number;
                return expectKeyword("SEC");
            }
            return true;
        }
        return failAtNext("ON, OFF or PULSE");
    }

    bool parseStatement(Statement* s) {
        const Token t = m_lx.peek();
        s->pos = t.pos;
        if (t.kind == TokenKind::Symbol && t.text == "!") {
            m_lx.next();
            s->kind = StatementKind::Comment;
            s->text = m_lx.rawUntil(';');
            return true;
        }
        if (t.kind == TokenKind::Symbol && t.text == "/") {
            m_lx.next();
            const Token second = m_lx.peek();
            if (second.kind == TokenKind::Symbol && second.text == "/" &&
                second.pos.column == t.pos.column + 1) {
                m_lx.next();
                s->kind = StatementKind::Disabled;
                s->text = m_lx.rawUntil(';');
                return true;
            }
            return fail(t.pos, "expected an instruction, found '/'");
        }
        if (t.kind == TokenKind::Symbol && t.text == "=") {
            m_lx.next();
            s->kind = StatementKind::SelectCase;
            return parseExpr(&s->expr) && expectSymbol(",") && parseBranch(&s->branch);
        }
        if (t.kind != TokenKind::Identifier) {
            return failAtNext("an instruction");
        }
        const std::string word = upper(t.text);
        m_lx.next();
        if (word == "LBL") {
            s->kind = StatementKind::Label;
            return parseBracketIndex(&s->index, &s->indexPos, &s->text);
        }
        if (word == "JMP") {
            s->kind = StatementKind::Jump;
            std::string ignored;
            return expectKeyword("LBL") && parseBracketIndex(&s->index, &s->indexPos, &ignored);
        }
        if (word == "CALL") {
            s->kind = StatementKind::Call;
            return parseProgramName(&s->text, &s->indexPos);
        }
        if (word == "END" || word == "ABORT" || word == "PAUSE" || word == "ENDFOR") {
            s->kind = word == "END"     ? StatementKind::End
                      : word == "ABORT" ? StatementKind::Abort
                      : word == "PAUSE" ? StatementKind::Pause
                                        : StatementKind::EndFor;
            return true;
        }
        if (word == "MESSAGE") {
            s->kind = StatementKind::Message;
            if (!expectSymbol("[")) {
                return false;
            }
            s->text = m_lx.rawUntil(']');
            return expectSymbol("]");
        }
        if (word == "J" || word == "L") {
            s->kind = StatementKind::Motion;
            return parseMotion(s, word == "J" ? MotionType::Joint : MotionType::Linear);
        }
        if (word == "UFRAME_NUM" || word == "UTOOL_NUM") {
            s->kind = word == "UFRAME_NUM" ? StatementKind::UFrame : StatementKind::UTool;
            return expectSymbol("=") && parseInt(&s->index, &s->indexPos, "a frame number");
        }
        if (word == "OVERRIDE") {
            s->kind = StatementKind::Override;
            return expectSymbol("=") && parseInt(&s->index, &s->indexPos, "a percentage") &&
                   expectSymbol("%");
        }
        RefKind ref{};
        if (refKind(word, &ref)) {
            switch (ref) {
            case RefKind::RO:
            case RefKind::DO:
                s->kind = StatementKind::Output;
                s->io = ref;
                return parseBracketIndex(&s->index, &s->indexPos, &s->name) && parseOutput(s);
            case RefKind::RI:
            case RefKind::DI:
                return fail(t.pos, word + " is an input: it cannot be assigned");
            case RefKind::R:
                s->kind = StatementKind::RegisterAssign;
                return parseBracketIndex(&s->index, &s->indexPos, &s->name) && expectSymbol("=") &&
                       parseExpr(&s->expr);
            case RefKind::PR:
                return parsePosRegAssign(s);
            }
        }
        if (word == "IF") {
            s->kind = StatementKind::If;
            return parseExpr(&s->expr) && expectSymbol(",") && parseBranch(&s->branch);
        }
        if (word == "SELECT") {
            s->kind = StatementKind::Select;
            return expectKeyword("R") && parseBracketIndex(&s->index, &s->indexPos, &s->name) &&
                   expectSymbol("=") && parseExpr(&s->expr) && expectSymbol(",") &&
                   parseBranch(&s->branch);
        }
        if (word == "ELSE") {
            s->kind = StatementKind::SelectElse;
            return expectSymbol(",") && parseBranch(&s->branch);
        }
        if (word == "FOR") {
            s->kind = StatementKind::For;
            if (!expectKeyword("R") || !parseBracketIndex(&s->index, &s->indexPos, &s->name) ||
                !expectSymbol("=") || !parseExpr(&s->expr)) {
                return false;
            }
            if (isKeyword("DOWNTO")) {
                s->downTo = true;
            } else if (!isKeyword("TO")) {
                return failAtNext("TO or DOWNTO");
            }
            m_lx.next();
            return parseExpr(&s->expr2);
        }
        if (word == "WAIT") {
            const Token v = m_lx.peek();
            if (v.kind == TokenKind::Number) {
                m_lx.next();
                s->kind = StatementKind::WaitTime;
                s->seconds = v.number;
                if (acceptSymbol("(")) {
                    return expectKeyword("SEC") && expectSymbol(")");
                }
                return expectKeyword("SEC");
            }
            s->kind = StatementKind::WaitCondition;
            if (!parseExpr(&s->expr)) {
                return false;
            }
            if (isKeyword("TIMEOUT")) {
                m_lx.next();
                s->hasBranch = true;
                std::string ignored;
                return expectSymbol(",") && expectKeyword("LBL") &&
                       parseBracketIndex(&s->branch.label, &s->branch.pos, &ignored);
            }
            return true;
        }
        return fail(t.pos, "unknown instruction '" + t.text + "'");
    }

    bool parsePosRegAssign(Statement* s) {
        if (!expectSymbol("[") || !parseInt(&s->index, &s->indexPos, "an index")) {
            return false;
        }
        const bool element = acceptSymbol(",");
        if (element && !parseInt(&s->element, nullptr, "an element number")) {
            return false;
        }
        if (acceptSymbol(":")) {
            s->name = m_lx.rawUntil(']');
        }
        if (!expectSymbol("]") || !expectSymbol("=")) {
            return false;
        }
        if (element) {
            s->kind = StatementKind::PosRegElement;
            return parseExpr(&s->expr);
        }
        s->kind = StatementKind::PosRegAssign;
        const Token t = m_lx.peek();
        const std::string word = t.kind == TokenKind::Identifier ? upper(t.text) : "";
        s->sourcePos = t.pos;
        if (word == "LPOS" || word == "JPOS") {
            m_lx.next();
            s->source = word == "LPOS" ? PosRegSource::Lpos : PosRegSource::Jpos;
            return true;
        }
        if (word == "P" || word == "PR") {
            m_lx.next();
            s->source = word == "P" ? PosRegSource::P : PosRegSource::PR;
            std::string ignored;
            SourcePos indexPos;
            return parseBracketIndex(&s->sourceIndex, &indexPos, &ignored);
        }
        return failAtNext("LPOS, JPOS, P[n] or PR[n]");
    }

    /// `[N:] statement ; [(note)]…`
    void parseLine(ProgramLine* line) {
        Statement& s = line->statement;
        if (m_lx.atLineEnd()) {
            return;
        }
        if (m_lx.peek().kind == TokenKind::Number) {
            const Token n = m_lx.next();
            if (!isSymbol(":") || n.number != std::floor(n.number)) {
                invalidate(s, n.pos);
                fail(n.pos, "expected an instruction, found '" + n.text + "'");
                return;
            }
            if (n.number > kMaxLineNumber) {
                // Found by fuzzing: a huge number does not fit the int it is stored in.
                invalidate(s, n.pos);
                fail(n.pos, "line number " + n.text + " is larger than " +
                                std::to_string(static_cast<int>(kMaxLineNumber)));
                return;
            }
            m_lx.next();
            line->number = static_cast<int>(n.number);
            if (m_lx.atLineEnd()) {
                return;
            }
        }
        if (!parseStatement(&s) || !expectSymbol(";")) {
            invalidate(s, s.pos);
            return;
        }
        while (!m_lx.atLineEnd()) {
            if (!isSymbol("(")) {
                invalidate(s, s.pos);
                fail(m_lx.peek().pos,
                     "only (notes) may follow the ';', found " + describe(m_lx.peek()));
                return;
            }
            const SourcePos open = m_lx.peek().pos;
            m_lx.next();
            std::string note = m_lx.rawUntil(')');
            if (!acceptSymbol(")")) {
                invalidate(s, s.pos);
                fail(open, "unclosed '(' in a note");
                return;
            }
            line->notes.push_back(std::move(note));
        }
    }

    static void invalidate(Statement& s, SourcePos pos) {
        s = Statement{};
        s.kind = StatementKind::Invalid;
        s.pos = pos;
    }

    /// One `P[n]{ … };` of /POS.
    bool parsePosition(PositionEntry* p) {
        p->pos = m_lx.peek().pos;
        SourcePos indexPos;
        if (!expectKeyword("P") || !expectSymbol("[") ||
            !parseInt(&p->index, &indexPos, "an index")) {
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
        if (!expectSymbol("]") || !expectSymbol("{") || !expectKeyword("GP1") ||
            !expectSymbol(":")) {
            return false;
        }
        bool seen[6] = {false, false, false, false, false, false}; // J1 J2 J3 X Y Z
        while (!isSymbol("}")) {
            const Token key = m_lx.peek();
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
            } else {
                const bool negative = acceptSymbol("-");
                const Token v = m_lx.peek();
                if (v.kind != TokenKind::Number) {
                    return failAtNext("a number");
                }
                m_lx.next();
                const double value = negative ? -v.number : v.number;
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
                } else if (!known) {
                    return fail(key.pos, "unknown position field '" + key.text + "'");
                }
                if (isKeyword("DEG") || isKeyword("MM")) {
                    m_lx.next();
                }
            }
            acceptSymbol(",");
        }
        m_lx.next(); // '}'
        const bool joint = seen[0] && seen[1] && seen[2];
        const bool cartesian = seen[3] && seen[4] && seen[5];
        if (joint == cartesian) {
            return fail(p->pos, "P[" + std::to_string(p->index) +
                                    "] needs J1, J2, J3 or X, Y, Z (not both)");
        }
        p->joint = joint;
        return expectSymbol(";");
    }

private:
    TpLexer& m_lx;
    std::vector<Problem>& m_problems;
    bool m_failed = false;
    int m_nesting = 0;   ///< open parentheses and unary operators of the expression being parsed
    int m_operators = 0; ///< binary operators parsed so far on this line
};

struct SourceLine {
    std::size_t number; ///< 1-based
    std::string_view text;
};

std::vector<SourceLine> splitLines(std::string_view text) {
    if (text.substr(0, 3) == "\xEF\xBB\xBF") {
        text.remove_prefix(3);
    }
    std::vector<SourceLine> lines;
    std::size_t start = 0, number = 1;
    while (start <= text.size()) {
        const std::size_t end = text.find('\n', start);
        const std::size_t stop = end == std::string_view::npos ? text.size() : end;
        std::string_view line = text.substr(start, stop - start);
        if (!line.empty() && line.back() == '\r') {
            line.remove_suffix(1);
        }
        if (end == std::string_view::npos) {
            if (!line.empty()) {
                lines.push_back({number, line});
            }
            break;
        }
        lines.push_back({number++, line});
        start = end + 1;
    }
    return lines;
}

void parseBodyLine(const SourceLine& src, Program& program, std::vector<Problem>& problems) {
    TpLexer lexer(src.text, src.number);
    LineParser parser(lexer, problems);
    ProgramLine line;
    line.sourceLine = src.number;
    line.statement.pos = {src.number, 1};
    parser.parseLine(&line);
    program.lines.push_back(std::move(line));
}

/// "/MN" for a section line ("/" and a letter), else empty.
std::string sectionName(std::string_view line) {
    line = trimView(line);
    if (line.size() < 2 || line[0] != '/' || !std::isalpha(static_cast<unsigned char>(line[1]))) {
        return {};
    }
    std::size_t end = 1;
    while (end < line.size() && std::isalpha(static_cast<unsigned char>(line[end]))) {
        ++end;
    }
    return upper(std::string(line.substr(0, end)));
}

} // namespace

ParseResult TpParser::parse(std::string_view text) {
    ParseResult result;
    Program& program = result.program;
    const std::vector<SourceLine> lines = splitLines(text);
    std::size_t first = 0;
    while (first < lines.size() && trimView(lines[first].text).empty()) {
        ++first;
    }
    if (first == lines.size() || sectionName(lines[first].text) != "/PROG") {
        for (const SourceLine& l : lines) {
            parseBodyLine(l, program, result.problems);
        }
        return result;
    }

    program.lsFile = true;
    enum class Section { Header, Mn, Pos, End } section = Section::Header;
    bool sawMn = false;
    std::string posText;
    std::size_t posFirstLine = 0;
    for (std::size_t i = first; i < lines.size(); ++i) {
        const SourceLine& l = lines[i];
        const std::string name = sectionName(l.text);
        if (section == Section::End) {
            if (!trimView(l.text).empty()) {
                result.problems.push_back({{l.number, 1}, "text after /END"});
                break;
            }
            continue;
        }
        if (name == "/PROG" && i == first) {
            std::string_view rest = trimView(trimView(l.text).substr(5));
            const std::size_t space = rest.find_first_of(" \t");
            program.name = std::string(rest.substr(0, space));
            if (program.name.empty()) {
                result.problems.push_back({{l.number, 1}, "expected a program name after /PROG"});
            }
            continue;
        }
        if (name == "/MN") {
            section = Section::Mn;
            sawMn = true;
            continue;
        }
        if (name == "/POS") {
            section = Section::Pos;
            posFirstLine = l.number + 1;
            continue;
        }
        if (name == "/END") {
            section = Section::End;
            continue;
        }
        if (section == Section::Pos) {
            posText.append(l.text);
            posText.push_back('\n');
            continue;
        }
        if (!name.empty() || section == Section::Header) {
            if (section == Section::Mn) {
                result.problems.push_back(
                    {{l.number, 1}, "section " + name + " is not allowed after /MN"});
                continue;
            }
            program.headerLines.emplace_back(l.text);
            continue;
        }
        parseBodyLine(l, program, result.problems);
    }
    if (!sawMn) {
        result.problems.push_back({{lines[first].number, 1}, "missing /MN section"});
    }
    if (!posText.empty()) {
        TpLexer lexer(posText, posFirstLine);
        LineParser parser(lexer, result.problems);
        while (lexer.peek().kind != TokenKind::End) {
            PositionEntry entry;
            if (!parser.parsePosition(&entry)) {
                break;
            }
            if (program.position(entry.index)) {
                result.problems.push_back(
                    {entry.pos, "duplicate P[" + std::to_string(entry.index) + "] in /POS"});
                break;
            }
            program.positions.push_back(std::move(entry));
        }
    }
    std::stable_sort(
        result.problems.begin(), result.problems.end(), [](const Problem& a, const Problem& b) {
            return a.pos.line != b.pos.line ? a.pos.line < b.pos.line : a.pos.column < b.pos.column;
        });
    return result;
}

} // namespace deltalab::core::tp
