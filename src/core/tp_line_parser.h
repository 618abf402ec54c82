#pragma once

/// The parser of one body line (or the /POS section) of a TP program: token helpers shared by
/// the parts that read expressions (tp_parse_expression.cpp), instructions, one function per
/// instruction kind (tp_parse_instructions.cpp), and /POS entries (tp_parse_position.cpp).
/// Internal to deltalab::core; TpParser (tp_parser.cpp) is the public entry.
///
/// Parse functions record the line's first error and return false; nothing throws.

#include <optional>
#include <string>
#include <vector>

#include <deltalab/core/tp_lexer.h>
#include <deltalab/core/tp_syntax.h>

namespace deltalab::core::tp {

std::string upper(std::string s);
/// The register or I/O kind a word names before '[' (R, PR, RI, DI, RO, DO; not P).
std::optional<RefKind> refKindOf(const std::optional<Word>& word);

class LineParser {
public:
    /// Problems (errors and refused features) go to `problems`, notes (ignored options) to
    /// `notes`. `lsFile`: the line is in the /MN of an LS file, where an unknown word is a macro
    /// or an option instruction of the controller that wrote it.
    LineParser(TpLexer& lexer, std::vector<Problem>& problems, std::vector<Problem>& notes,
               bool lsFile)
        : m_lx(lexer)
        , m_problems(problems)
        , m_notes(notes)
        , m_lsFile(lsFile) {}

    /// `[N:] statement ; [(note)]…`
    void parseLine(ProgramLine* line);
    /// One `P[n]{ … };` of /POS.
    bool parsePosition(PositionEntry* p);

private:
    // ---- tokens (tp_parser.cpp) ----
    bool fail(SourcePos pos, std::string message);
    /// Records "`shown` is not supported by DeltaLab (`why`)" as the line's problem, counted
    /// under `feature`; returns false like fail().
    bool unsupported(SourcePos pos, const std::string& shown, const std::string& feature,
                     const std::string& why);
    /// `word[…]` as written (the bracket's raw text, when '[' is next), for a refusal.
    std::string shownWithBracket(const std::string& word);
    /// Refuses the identifier `t` when a table of tp_unsupported.h names it; false either way
    /// when it did (the line failed), true when it is not a refused word.
    bool refuseKnown(const Token& t, const char* (*table)(std::string_view));
    void note(SourcePos pos, const std::string& feature, std::string message);
    bool failAtNext(const std::string& expected);
    bool isSymbol(const char* s);
    bool isWord(Word w);
    bool acceptSymbol(const char* s);
    bool acceptWord(Word w);
    bool expectSymbol(const char* s);
    bool expectWord(Word w);
    /// An identifier outside the language's table (the /POS fields GP1, DEG, …), any case.
    bool isName(const char* upperText);
    bool expectName(const char* upperText);
    /// A whole non-negative number.
    bool parseInt(int* out, SourcePos* pos, const char* what);
    /// The index inside `[`: a whole number; an index from a register (`R[R[1]]`) is refused.
    bool parseIndex(int* index, SourcePos* pos);
    /// `[n]` or `[n:name]`; the '[' is next.
    bool parseBracketIndex(int* index, SourcePos* pos, std::string* name);
    bool parseProgramName(std::string* name, SourcePos* pos);
    /// JMP LBL[n] or CALL NAME (the action of IF and SELECT).
    bool parseBranch(Branch* b);
    static void invalidate(Statement& s, SourcePos pos);

    // ---- expressions (tp_parse_expression.cpp) ----
    // OR < AND < comparison < + - < * / DIV MOD < unary < primary.
    bool parseExpr(Expr* e);
    bool parseBinaryLevel(Expr* e, bool (LineParser::*operand)(Expr*),
                          bool (LineParser::*matchOp)(BinaryOp*), bool chain);
    bool matchOr(BinaryOp* op);
    bool matchAnd(BinaryOp* op);
    bool matchCompare(BinaryOp* op);
    bool matchAdd(BinaryOp* op);
    bool matchMul(BinaryOp* op);
    bool parseOr(Expr* e);
    bool parseAnd(Expr* e);
    bool parseCompare(Expr* e);
    bool parseAdd(Expr* e);
    bool parseMul(Expr* e);
    bool parseUnary(Expr* e);
    bool parsePrimary(Expr* e);
    /// One more level of parentheses or unary operator at `pos`; false past the limit.
    bool enterNesting(SourcePos pos);

    // ---- instructions, one per kind (tp_parse_instructions.cpp) ----
    bool parseStatement(Statement* s);
    bool parseLabel(Statement* s);
    bool parseJump(Statement* s);
    bool parseCall(Statement* s);
    bool parseMessage(Statement* s);
    bool parseMotion(Statement* s, MotionType type);
    bool parseTermination(MotionStatement* m);
    bool parseFrame(Statement* s, Word which);
    bool parseOverride(Statement* s);
    bool parseRegisterStatement(Statement* s, Word which, const Token& t);
    bool parseOutput(Statement* s, RefKind io);
    bool parseRegisterAssign(Statement* s);
    bool parsePosRegAssign(Statement* s);
    bool parseSelect(Statement* s);
    bool parseSelectCase(Statement* s);
    bool parseElse(Statement* s);
    bool parseFor(Statement* s);
    bool parseWait(Statement* s);
    bool parseCallArgs(std::vector<Expr>* args);
    bool parseIfAction(Statement* s);
    bool parseMotionOptions(MotionStatement* m);
    bool parseIgnoredOption(MotionStatement* m, const Token& t);
    bool parseTimer(Statement* s);
    bool refusePositionArithmetic();
    bool parseFlagOrGroup(Statement* s, RefKind ref);
    bool parseSkip(Statement* s);
    bool parseIndexStatement(Statement* s, Word which);
    bool parseUnknownWord(const Token& t);

    TpLexer& m_lx;
    std::vector<Problem>& m_problems;
    std::vector<Problem>& m_notes;
    bool m_lsFile = false;
    bool m_failed = false;
    int m_nesting = 0;   ///< open parentheses and unary operators of the expression being parsed
    int m_operators = 0; ///< binary operators parsed so far on this line
};

} // namespace deltalab::core::tp
