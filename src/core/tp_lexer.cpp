#include <cmath>

#include <deltalab/core/tp_lexer.h>

namespace deltalab::core::tp {

namespace {

bool isLetter(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool isDigit(char c) {
    return c >= '0' && c <= '9';
}

std::string trim(std::string_view s) {
    std::size_t b = 0, e = s.size();
    while (b < e && (s[b] == ' ' || s[b] == '\t' || s[b] == '\r')) {
        ++b;
    }
    while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\r')) {
        --e;
    }
    return std::string(s.substr(b, e - b));
}

} // namespace

TpLexer::TpLexer(std::string_view text, std::size_t firstLine)
    : m_text(text)
    , m_line(firstLine) {}

void TpLexer::skipSpaces(bool acrossLines) {
    while (m_offset < m_text.size()) {
        const char c = m_text[m_offset];
        if (c == ' ' || c == '\t' || c == '\r') {
            ++m_offset;
        } else if (c == '\n' && acrossLines) {
            ++m_offset;
            ++m_line;
            m_lineStart = m_offset;
        } else {
            break;
        }
    }
}

SourcePos TpLexer::position() {
    if (m_havePeek) {
        return m_peek.pos;
    }
    skipSpaces(true);
    return {m_line, m_offset - m_lineStart + 1};
}

bool TpLexer::atLineEnd() {
    if (m_havePeek) {
        return m_peek.kind == TokenKind::End;
    }
    skipSpaces(false);
    return m_offset >= m_text.size() || m_text[m_offset] == '\n';
}

const Token& TpLexer::peek() {
    if (!m_havePeek) {
        m_peek = scan();
        m_havePeek = true;
    }
    return m_peek;
}

Token TpLexer::next() {
    if (m_havePeek) {
        m_havePeek = false;
        return m_peek;
    }
    return scan();
}

std::string TpLexer::rawUntil(char delimiter) {
    if (m_havePeek) {
        // Raw text starts where the peeked token started.
        m_offset = m_lineStart + m_peek.pos.column - 1;
        m_havePeek = false;
    }
    const std::size_t start = m_offset;
    while (m_offset < m_text.size() && m_text[m_offset] != delimiter && m_text[m_offset] != '\n') {
        ++m_offset;
    }
    return trim(m_text.substr(start, m_offset - start));
}

std::string TpLexer::rawUntilLast(char delimiter, char stop) {
    if (m_havePeek) {
        m_offset = m_lineStart + m_peek.pos.column - 1;
        m_havePeek = false;
    }
    const std::size_t start = m_offset;
    std::size_t end = m_text.find('\n', start);
    if (end == std::string_view::npos) {
        end = m_text.size();
    }
    const std::string_view line = m_text.substr(start, end - start);
    const std::size_t stopAt = line.rfind(stop);
    const std::size_t last =
        line.substr(0, stopAt == std::string_view::npos ? line.size() : stopAt).rfind(delimiter);
    if (last == std::string_view::npos) {
        return rawUntil(delimiter);
    }
    m_offset = start + last;
    return trim(line.substr(0, last));
}

Token TpLexer::scan() {
    skipSpaces(true);
    Token t;
    t.pos = {m_line, m_offset - m_lineStart + 1};
    if (m_offset >= m_text.size()) {
        t.kind = TokenKind::End;
        return t;
    }
    const char c = m_text[m_offset];
    if (c == '$') {
        // A FANUC system variable ($SPEED, $SCR.$RUNOVLIM): one identifier, refused by the
        // parser by name rather than as an unexpected character.
        const std::size_t start = m_offset++;
        while (m_offset < m_text.size() &&
               (isLetter(m_text[m_offset]) || isDigit(m_text[m_offset]) ||
                m_text[m_offset] == '.' || m_text[m_offset] == '$')) {
            ++m_offset;
        }
        t.kind = TokenKind::Identifier;
        t.text = std::string(m_text.substr(start, m_offset - start));
        return t;
    }
    if (isLetter(c)) {
        const std::size_t start = m_offset;
        while (m_offset < m_text.size() &&
               (isLetter(m_text[m_offset]) || isDigit(m_text[m_offset]))) {
            ++m_offset;
        }
        t.kind = TokenKind::Identifier;
        t.text = std::string(m_text.substr(start, m_offset - start));
        t.word = findWord(t.text);
        return t;
    }
    if (isDigit(c) || (c == '.' && m_offset + 1 < m_text.size() && isDigit(m_text[m_offset + 1]))) {
        // Decimal digits, optional fraction; computed digit by digit (no locale involved), then
        // rounded once through the exact integer mantissa and a power of ten.
        const std::size_t start = m_offset;
        double mantissa = 0;
        int fractionDigits = 0;
        bool inFraction = false;
        while (m_offset < m_text.size()) {
            const char d = m_text[m_offset];
            if (isDigit(d)) {
                mantissa = mantissa * 10 + (d - '0');
                if (inFraction) {
                    ++fractionDigits;
                }
            } else if (d == '.' && !inFraction) {
                inFraction = true;
            } else {
                break;
            }
            ++m_offset;
        }
        t.kind = TokenKind::Number;
        t.number = mantissa / std::pow(10.0, fractionDigits);
        t.text = std::string(m_text.substr(start, m_offset - start));
        return t;
    }
    if (c == '\'' || c == '"') {
        const std::size_t start = ++m_offset;
        while (m_offset < m_text.size() && m_text[m_offset] != c && m_text[m_offset] != '\n') {
            ++m_offset;
        }
        if (m_offset >= m_text.size() || m_text[m_offset] != c) {
            t.kind = TokenKind::Error;
            t.text = "unterminated string";
            return t;
        }
        t.kind = TokenKind::String;
        t.text = std::string(m_text.substr(start, m_offset - start));
        ++m_offset;
        return t;
    }
    static constexpr std::string_view kSymbols = "[](){}:;,=+-*/%!<>";
    if (kSymbols.find(c) != std::string_view::npos) {
        ++m_offset;
        t.kind = TokenKind::Symbol;
        t.text = std::string(1, c);
        if (m_offset < m_text.size()) {
            const char n = m_text[m_offset];
            if ((c == '<' && (n == '=' || n == '>')) || (c == '>' && n == '=')) {
                t.text += n;
                ++m_offset;
            }
        }
        return t;
    }
    t.kind = TokenKind::Error;
    t.text = std::string("unexpected character '") + c + "'";
    ++m_offset;
    return t;
}

} // namespace deltalab::core::tp
