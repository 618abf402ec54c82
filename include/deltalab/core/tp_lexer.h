#pragma once

/// Splits TP program text into tokens with their source positions (docs/design.md §7).
///
/// Tokens: identifiers (letters, digits, `_`, starting with a letter: `UFRAME_NUM`, `CNT100`,
/// `mm`; or a system variable `$NAME.$FIELD`), unsigned numbers (`12`, `0.5`, `.5`), strings ('…'
/// or "…"), and symbols
/// `[ ] ( ) { } : ; , = + - * / % ! < > <= >= <>`. Spaces and tabs separate tokens; line
/// breaks are skipped but tracked. Numbers are read independently of the C locale.
///
/// The lexer is pulled by the parser one token at a time; the parser can also take raw text
/// (a comment's or a MESSAGE's) up to a delimiter with rawUntil().

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include <deltalab/core/tp_language.h>
#include <deltalab/core/tp_syntax.h>

namespace deltalab::core::tp {

enum class TokenKind { Identifier, Number, String, Symbol, End, Error };

struct Token {
    TokenKind kind = TokenKind::End;
    std::string text;  ///< as written (Identifier, Symbol), contents (String), message (Error)
    double number = 0; ///< Number
    std::optional<Word> word; ///< Identifier: the language's word it spells (tp_language.h)
    SourcePos pos;
};

class TpLexer {
public:
    /// `text` starts at line `firstLine`, column 1. The text must outlive the lexer.
    explicit TpLexer(std::string_view text, std::size_t firstLine = 1);

    /// The next token without consuming it.
    const Token& peek();
    /// Consumes and returns the next token.
    Token next();
    /// Position of the next character (after spaces).
    SourcePos position();
    /// Consumes the raw text up to (not including) the first `delimiter` on the current line,
    /// or to the end of the line; surrounding spaces are trimmed.
    std::string rawUntil(char delimiter);
    /// Consumes the raw text up to the last `delimiter` before the last `stop` on the current
    /// line (MESSAGE[text with ] in it] ;), or as rawUntil(delimiter) when there is none.
    std::string rawUntilLast(char delimiter, char stop);
    /// True when nothing but spaces and tabs remains on the current line.
    bool atLineEnd();

private:
    void skipSpaces(bool acrossLines);
    Token scan();

    std::string_view m_text;
    std::size_t m_offset = 0;
    std::size_t m_line = 1;
    std::size_t m_lineStart = 0; ///< offset of the current line's first character
    bool m_havePeek = false;
    Token m_peek;
};

} // namespace deltalab::core::tp
