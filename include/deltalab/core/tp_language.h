#pragma once

/// The words of the TP language in one table (docs/program-language.md), shared by the lexer
/// (which marks an identifier with its Word), the parser (which dispatches on it), the printer
/// (which spells it) and the editor's highlighter (which colours it by role).
///
/// A word is matched case-insensitively and whole: `CNT100` is not CNT, `mm` is MM.

#include <cstddef>
#include <optional>
#include <string_view>

namespace deltalab::core::tp {

/// Every word the language knows.
enum class Word {
    // instructions (the first word of a statement)
    LBL,
    JMP,
    CALL,
    END,
    ABORT,
    PAUSE,
    MESSAGE,
    J,
    L,
    UFRAME_NUM,
    UTOOL_NUM,
    OVERRIDE,
    IF,
    SELECT,
    ELSE,
    FOR,
    ENDFOR,
    WAIT,
    ENDIF,
    PAYLOAD,
    UALM,
    SKIP,
    // registers and I/O (before a '[')
    R,
    PR,
    P,
    RI,
    DI,
    RO,
    DO,
    F,
    GI,
    GO,
    AR,
    TIMER,
    // words inside instructions
    TO,
    DOWNTO,
    TIMEOUT,
    FINE,
    CNT,
    OFFSET,
    LPOS,
    JPOS,
    PULSE,
    SEC,
    MM,
    CM,
    MIN,
    THEN,
    CONDITION,
    TOOL_OFFSET,
    // path-planner options that are read and ignored (docs/program-language.md)
    ACC,
    TB,
    RT_LD,
    AP_LD,
    PTH,
    // values and operators
    ON,
    OFF,
    START,
    STOP,
    RESET,
    AND,
    OR,
    NOT,
    DIV,
    MOD,
};

/// What a word is, for the highlighter's colours.
enum class WordRole {
    Command,  ///< starts a statement (LBL, J, WAIT, …)
    Register, ///< names a register or a position before '[' (R, PR, P)
    Io,       ///< names an input or output before '[' (RI, DI, RO, DO)
    Clause,   ///< a word inside an instruction (TO, FINE, CNT, TIMEOUT, …)
    Unit,     ///< a speed or time unit (SEC, MM, CM, MIN)
    Value,    ///< ON, OFF
    Operator, ///< AND, OR, NOT, DIV, MOD
};

struct WordInfo {
    Word word;
    std::string_view text; ///< upper-case spelling
    WordRole role;
    bool takesDigits = false; ///< written with its number attached: CNT100, ACC80, RT_LD10
};

/// The whole table, one row per Word, in Word order.
inline constexpr WordInfo kWords[] = {
    {Word::LBL, "LBL", WordRole::Command},
    {Word::JMP, "JMP", WordRole::Command},
    {Word::CALL, "CALL", WordRole::Command},
    {Word::END, "END", WordRole::Command},
    {Word::ABORT, "ABORT", WordRole::Command},
    {Word::PAUSE, "PAUSE", WordRole::Command},
    {Word::MESSAGE, "MESSAGE", WordRole::Command},
    {Word::J, "J", WordRole::Command},
    {Word::L, "L", WordRole::Command},
    {Word::UFRAME_NUM, "UFRAME_NUM", WordRole::Command},
    {Word::UTOOL_NUM, "UTOOL_NUM", WordRole::Command},
    {Word::OVERRIDE, "OVERRIDE", WordRole::Command},
    {Word::IF, "IF", WordRole::Command},
    {Word::SELECT, "SELECT", WordRole::Command},
    {Word::ELSE, "ELSE", WordRole::Command},
    {Word::FOR, "FOR", WordRole::Command},
    {Word::ENDFOR, "ENDFOR", WordRole::Command},
    {Word::WAIT, "WAIT", WordRole::Command},
    {Word::ENDIF, "ENDIF", WordRole::Command},
    {Word::PAYLOAD, "PAYLOAD", WordRole::Command},
    {Word::UALM, "UALM", WordRole::Command},
    {Word::SKIP, "SKIP", WordRole::Command},
    {Word::R, "R", WordRole::Register},
    {Word::PR, "PR", WordRole::Register},
    {Word::P, "P", WordRole::Register},
    {Word::RI, "RI", WordRole::Io},
    {Word::DI, "DI", WordRole::Io},
    {Word::RO, "RO", WordRole::Io},
    {Word::DO, "DO", WordRole::Io},
    {Word::F, "F", WordRole::Register},
    {Word::GI, "GI", WordRole::Io},
    {Word::GO, "GO", WordRole::Io},
    {Word::AR, "AR", WordRole::Register},
    {Word::TIMER, "TIMER", WordRole::Register},
    {Word::TO, "TO", WordRole::Clause},
    {Word::DOWNTO, "DOWNTO", WordRole::Clause},
    {Word::TIMEOUT, "TIMEOUT", WordRole::Clause},
    {Word::FINE, "FINE", WordRole::Clause},
    {Word::CNT, "CNT", WordRole::Clause, true},
    {Word::OFFSET, "OFFSET", WordRole::Clause},
    {Word::LPOS, "LPOS", WordRole::Clause},
    {Word::JPOS, "JPOS", WordRole::Clause},
    {Word::PULSE, "PULSE", WordRole::Clause},
    {Word::SEC, "SEC", WordRole::Unit},
    {Word::MM, "MM", WordRole::Unit},
    {Word::CM, "CM", WordRole::Unit},
    {Word::MIN, "MIN", WordRole::Unit},
    {Word::THEN, "THEN", WordRole::Clause},
    {Word::CONDITION, "CONDITION", WordRole::Clause},
    {Word::TOOL_OFFSET, "TOOL_OFFSET", WordRole::Clause},
    {Word::ACC, "ACC", WordRole::Clause, true},
    {Word::TB, "TB", WordRole::Clause},
    {Word::RT_LD, "RT_LD", WordRole::Clause, true},
    {Word::AP_LD, "AP_LD", WordRole::Clause, true},
    {Word::PTH, "PTH", WordRole::Clause},
    {Word::ON, "ON", WordRole::Value},
    {Word::OFF, "OFF", WordRole::Value},
    {Word::START, "START", WordRole::Value},
    {Word::STOP, "STOP", WordRole::Value},
    {Word::RESET, "RESET", WordRole::Value},
    {Word::AND, "AND", WordRole::Operator},
    {Word::OR, "OR", WordRole::Operator},
    {Word::NOT, "NOT", WordRole::Operator},
    {Word::DIV, "DIV", WordRole::Operator},
    {Word::MOD, "MOD", WordRole::Operator},
};

constexpr bool wordsInOrder() {
    std::size_t i = 0;
    for (const WordInfo& w : kWords) {
        if (static_cast<std::size_t>(w.word) != i++) {
            return false;
        }
    }
    return i == static_cast<std::size_t>(Word::MOD) + 1;
}
static_assert(wordsInOrder(), "kWords needs one row per Word, in the enum's order");

/// The word spelled `text` (any case), or nullopt.
std::optional<Word> findWord(std::string_view text);
/// The table row of `word`.
const WordInfo& wordInfo(Word word);
/// Its upper-case spelling ("UFRAME_NUM").
inline std::string_view spelling(Word word) {
    return wordInfo(word).text;
}

} // namespace deltalab::core::tp
