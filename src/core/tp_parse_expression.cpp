/// Expressions of a TP line: precedence climbing with the nesting and length bounds.

#include "tp_line_parser.h"
#include "tp_unsupported.h"

namespace deltalab::core::tp {

namespace {

/// Deepest nesting of parentheses and unary operators (`-`, `NOT`) in one expression. Every
/// later stage (checker, printer, runner, the tree's destructor) walks an expression
/// recursively, so the parser bounds its depth rather than let a hostile file exhaust the stack.
constexpr int kMaxExprNesting = 32;
/// Most binary operators in one line's expressions: a chain `1+1+…` is a tree as deep as it is
/// long. Real programs use a handful; FANUC's editor limits a line far below this.
constexpr int kMaxExprOperators = 256;

} // namespace

std::optional<RefKind> refKindOf(const std::optional<Word>& word) {
    static const std::pair<Word, RefKind> kRefs[] = {
        {Word::R, RefKind::R},   {Word::PR, RefKind::PR},      {Word::RI, RefKind::RI},
        {Word::DI, RefKind::DI}, {Word::RO, RefKind::RO},      {Word::DO, RefKind::DO},
        {Word::F, RefKind::F},   {Word::GI, RefKind::GI},      {Word::GO, RefKind::GO},
        {Word::AR, RefKind::AR}, {Word::TIMER, RefKind::TIMER}};
    for (const auto& [w, kind] : kRefs) {
        if (word == w) {
            return kind;
        }
    }
    return std::nullopt; // not a register word (P names a position, not a value)
}

bool LineParser::parseExpr(Expr* e) {
    return parseOr(e);
}

bool LineParser::parseBinaryLevel(Expr* e, bool (LineParser::*operand)(Expr*),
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

bool LineParser::matchOr(BinaryOp* op) {
    if (acceptWord(Word::OR)) {
        *op = BinaryOp::Or;
        return true;
    }
    return false;
}

bool LineParser::matchAnd(BinaryOp* op) {
    if (acceptWord(Word::AND)) {
        *op = BinaryOp::And;
        return true;
    }
    return false;
}

bool LineParser::matchCompare(BinaryOp* op) {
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

bool LineParser::matchAdd(BinaryOp* op) {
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

bool LineParser::matchMul(BinaryOp* op) {
    if (acceptSymbol("*")) {
        *op = BinaryOp::Mul;
    } else if (acceptSymbol("/")) {
        *op = BinaryOp::Div;
    } else if (acceptWord(Word::DIV)) {
        *op = BinaryOp::IntDiv;
    } else if (acceptWord(Word::MOD)) {
        *op = BinaryOp::Mod;
    } else {
        return false;
    }
    return true;
}

bool LineParser::parseOr(Expr* e) {
    return parseBinaryLevel(e, &LineParser::parseAnd, &LineParser::matchOr, true);
}

bool LineParser::parseAnd(Expr* e) {
    return parseBinaryLevel(e, &LineParser::parseCompare, &LineParser::matchAnd, true);
}

bool LineParser::parseCompare(Expr* e) {
    return parseBinaryLevel(e, &LineParser::parseAdd, &LineParser::matchCompare, false);
}

bool LineParser::parseAdd(Expr* e) {
    return parseBinaryLevel(e, &LineParser::parseMul, &LineParser::matchAdd, true);
}

bool LineParser::parseMul(Expr* e) {
    return parseBinaryLevel(e, &LineParser::parseUnary, &LineParser::matchMul, true);
}

bool LineParser::parseUnary(Expr* e) {
    const SourcePos pos = m_lx.position();
    const bool negate = isSymbol("-");
    const bool bang = isSymbol("!"); // FANUC's mixed logic writes NOT as `!`
    if (negate || bang || isWord(Word::NOT)) {
        if (!enterNesting(pos)) {
            return false;
        }
        m_lx.next();
        e->kind = negate ? ExprKind::Negate : ExprKind::Not;
        e->bang = bang;
        e->pos = pos;
        e->operands.resize(1);
        const bool ok = parseUnary(&e->operands[0]);
        --m_nesting;
        return ok;
    }
    return parsePrimary(e);
}

bool LineParser::enterNesting(SourcePos pos) {
    if (m_nesting >= kMaxExprNesting) {
        return fail(pos, "expression nested too deeply: more than " +
                             std::to_string(kMaxExprNesting) +
                             " levels of parentheses and unary operators");
    }
    ++m_nesting;
    return true;
}

bool LineParser::parsePrimary(Expr* e) {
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
    if (t.word == Word::ON || t.word == Word::OFF) {
        m_lx.next();
        // ON+ / OFF-: a WAIT for the signal's rising or falling edge, not for its state.
        if (isSymbol("+") || isSymbol("-")) {
            return unsupported(t.pos, upper(t.text) + m_lx.peek().text, "ON+/OFF- edge",
                               "waiting for a signal's edge");
        }
        e->kind = ExprKind::OnOff;
        e->number = t.word == Word::ON ? 1 : 0;
        return true;
    }
    if (const std::optional<RefKind> ref = refKindOf(t.word)) {
        m_lx.next();
        e->kind = ExprKind::Ref;
        e->ref = *ref;
        if (!expectSymbol("[")) {
            return false;
        }
        if (const Token inner = m_lx.peek();
            inner.kind == TokenKind::Identifier && upper(inner.text).rfind("GP", 0) == 0) {
            return unsupported(inner.pos, upper(t.text) + "[" + inner.text + ":…]", "PR[GPk:]",
                               "a position register of one motion group");
        }
        if (!parseIndex(&e->index, nullptr)) {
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
    if (t.kind == TokenKind::String) {
        return unsupported(t.pos, "'" + t.text + "'", "string value", "a string value");
    }
    if (t.kind == TokenKind::Identifier) {
        if (t.text[0] == '$') {
            return unsupported(t.pos, t.text, "$ system variable", "a system variable");
        }
        const std::string word = upper(t.text);
        if (const char* why = refusedRegister(word)) {
            m_lx.next();
            return unsupported(t.pos, shownWithBracket(word), word + "[]", why);
        }
        if (const char* why = refusedFunction(word)) {
            return unsupported(t.pos, word, word + "()", why);
        }
    }
    return failAtNext("a value");
}

} // namespace deltalab::core::tp
