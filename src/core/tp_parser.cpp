#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

#include <deltalab/core/tp_lexer.h>
#include <deltalab/core/tp_parser.h>

#include "tp_line_parser.h"

namespace deltalab::core::tp {

std::string upper(std::string s) {
    for (char& c : s) {
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    }
    return s;
}

namespace {

/// Largest `N:` line number accepted (FANUC controllers number far fewer lines).
constexpr double kMaxLineNumber = 99999;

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
    return t.kind == TokenKind::End ? "end of line" : "'" + t.text + "'";
}

} // namespace

bool LineParser::fail(SourcePos pos, std::string message) {
    if (!m_failed) {
        m_problems.push_back({pos, std::move(message)});
        m_failed = true;
    }
    return false;
}

bool LineParser::unsupported(SourcePos pos, const std::string& shown, const std::string& feature,
                             const std::string& why) {
    if (!m_failed) {
        m_problems.push_back({pos, shown + " is not supported by DeltaLab (" + why + ")",
                              Severity::Unsupported, feature});
        m_failed = true;
    }
    return false;
}

std::string LineParser::shownWithBracket(const std::string& word) {
    if (!isSymbol("[")) {
        return word;
    }
    m_lx.next();
    std::string inside = m_lx.rawUntil(']');
    acceptSymbol("]");
    return word + "[" + inside + "]";
}

bool LineParser::refuseKnown(const Token& t, const char* (*table)(std::string_view)) {
    if (t.kind != TokenKind::Identifier) {
        return true;
    }
    const std::string word = upper(t.text);
    const char* why = table(word);
    if (!why) {
        return true;
    }
    if (m_lx.peek().pos.column == t.pos.column && m_lx.peek().pos.line == t.pos.line) {
        m_lx.next(); // t is still the next token
    }
    std::string shown = t.text;
    if (m_lx.peek().kind == TokenKind::Identifier) {
        shown += " " + m_lx.peek().text; // two words: Arc Start[1], COL DETECT, RUN TASK2
        m_lx.next();
    }
    return unsupported(t.pos, shownWithBracket(shown), word, why);
}

void LineParser::note(SourcePos pos, const std::string& feature, std::string message) {
    m_notes.push_back({pos, std::move(message), Severity::Note, feature});
}

bool LineParser::failAtNext(const std::string& expected) {
    const Token& t = m_lx.peek();
    if (t.kind == TokenKind::Error) {
        return fail(t.pos, t.text);
    }
    return fail(t.pos, "expected " + expected + ", found " + describe(t));
}

bool LineParser::isSymbol(const char* s) {
    const Token& t = m_lx.peek();
    return t.kind == TokenKind::Symbol && t.text == s;
}

bool LineParser::isWord(Word w) {
    return m_lx.peek().word == w;
}

bool LineParser::isName(const char* upperText) {
    const Token& t = m_lx.peek();
    return t.kind == TokenKind::Identifier && upper(t.text) == upperText;
}

bool LineParser::acceptSymbol(const char* s) {
    if (isSymbol(s)) {
        m_lx.next();
        return true;
    }
    return false;
}

bool LineParser::acceptWord(Word w) {
    if (isWord(w)) {
        m_lx.next();
        return true;
    }
    return false;
}

bool LineParser::expectSymbol(const char* s) {
    if (acceptSymbol(s)) {
        return true;
    }
    return failAtNext(std::string("'") + s + "'");
}

bool LineParser::expectWord(Word w) {
    if (acceptWord(w)) {
        return true;
    }
    return failAtNext(std::string(spelling(w)));
}

bool LineParser::expectName(const char* upperText) {
    if (isName(upperText)) {
        m_lx.next();
        return true;
    }
    return failAtNext(upperText);
}

bool LineParser::parseInt(int* out, SourcePos* pos, const char* what) {
    const Token& t = m_lx.peek();
    if (t.kind != TokenKind::Number) {
        return failAtNext(what);
    }
    if (t.number != std::floor(t.number) || t.number > 1e6) {
        return fail(t.pos, std::string(what) + " must be a whole number, found '" + t.text + "'");
    }
    if (pos) {
        *pos = t.pos;
    }
    *out = static_cast<int>(t.number);
    m_lx.next();
    return true;
}

bool LineParser::parseIndex(int* index, SourcePos* pos) {
    if (m_lx.peek().kind == TokenKind::Identifier) {
        const Token inner = m_lx.peek();
        return unsupported(inner.pos, "an index from " + inner.text + "[…]", "indirect index",
                           "indirect addressing");
    }
    return parseInt(index, pos, "an index");
}

bool LineParser::parseBracketIndex(int* index, SourcePos* pos, std::string* name) {
    if (!expectSymbol("[") || !parseIndex(index, pos)) {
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

bool LineParser::parseBranch(Branch* b) {
    if (acceptWord(Word::JMP)) {
        b->call = false;
        if (!expectWord(Word::LBL)) {
            return false;
        }
        std::string ignored;
        return parseBracketIndex(&b->label, &b->pos, &ignored);
    }
    if (acceptWord(Word::CALL)) {
        b->call = true;
        return parseProgramName(&b->program, &b->pos) && parseCallArgs(&b->args);
    }
    return failAtNext("JMP LBL[n] or CALL program");
}

bool LineParser::parseProgramName(std::string* name, SourcePos* pos) {
    // A name may have dashes (`-BCKEDT-`, the CRX's `-INST_PAUSE_CTSTP`): the adjacent
    // identifiers and '-' as one word.
    const SourcePos start = m_lx.peek().pos;
    std::string text;
    bool letters = false;
    for (std::size_t column = start.column;;) {
        const Token& t = m_lx.peek();
        const bool part =
            t.kind == TokenKind::Identifier || (t.kind == TokenKind::Symbol && t.text == "-");
        if (!part || t.pos.line != start.line || t.pos.column != column) {
            break;
        }
        letters = letters || t.kind == TokenKind::Identifier;
        text += t.text;
        column += t.text.size();
        m_lx.next();
    }
    if (!letters) {
        return text.empty() ? failAtNext("a program name")
                            : fail(start, "expected a program name, found '" + text + "'");
    }
    *name = text;
    *pos = start;
    return true;
}

void LineParser::parseLine(ProgramLine* line) {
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
    } else if (isSymbol(":")) {
        m_lx.next(); // an unnumbered line ` : INSTR ;`, as some exports write them
    }
    if (isSymbol("-")) {
        // `------ ;` closes the point logic written under a motion line; `--eg:text ;` is the
        // multi-language comment FANUC writes (eg English, jp Japanese, …), often continued
        // over several lines: kept as one.
        const SourcePos first = m_lx.peek().pos;
        int dashes = 0;
        while (acceptSymbol("-")) {
            ++dashes;
        }
        if (dashes == 2 && !isSymbol(";") && !m_lx.atLineEnd()) {
            std::string text = m_lx.rawUntil(';');
            while (!isSymbol(";") && m_lx.peek().kind != TokenKind::End) {
                text += " " + m_lx.rawUntil(';'); // the next continued line
            }
            s.pos = first;
            s.instruction = ins::Comment{text, true};
        }
        if (!expectSymbol(";")) {
            invalidate(s, s.pos);
            return;
        }
    } else if (!acceptSymbol(";")) { // `N:  ;` is a blank numbered line
        if (!parseStatement(&s) || !expectSymbol(";")) {
            invalidate(s, s.pos);
            return;
        }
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

void LineParser::invalidate(Statement& s, SourcePos pos) {
    s = Statement{};
    s.instruction = ins::Invalid{};
    s.pos = pos;
}

namespace {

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

/// Whether body line `text` is continued on the next line: FANUC wraps a long instruction, and
/// the continuation starts with `:` (no line number).
bool continues(std::string_view text, std::string_view next) {
    next = trimView(next);
    return text.find(';') == std::string_view::npos && !trimView(text).empty() && !next.empty() &&
           next.front() == ':';
}

/// The body lines `lines[*i]…` that make one statement, as one text whose line breaks are kept
/// (so positions stay those of the file) and whose continuation colons are spaces.
std::string joinContinued(const std::vector<SourceLine>& lines, std::size_t* i, std::size_t end) {
    std::string text(lines[*i].text);
    while (*i + 1 < end && continues(text, lines[*i + 1].text)) {
        ++*i;
        std::string next(lines[*i].text);
        next[next.find(':')] = ' ';
        text += "\n" + next;
    }
    return text;
}

void parseBodyLine(const SourceLine& src, std::string_view text, Program& program,
                   std::vector<Problem>& problems, std::vector<Problem>& notes) {
    TpLexer lexer(text, src.number);
    LineParser parser(lexer, problems, notes, program.lsFile);
    ProgramLine line;
    line.sourceLine = src.number;
    line.statement.pos = {src.number, 1};
    parser.parseLine(&line);
    program.lines.push_back(std::move(line));
}

/// The /POS entries, each `P[n]{ … };` parsed on its own, so that an entry DeltaLab refuses or
/// cannot read is reported there and the later entries are still read.
void parsePositions(const std::vector<SourceLine>& lines, Program& program,
                    std::vector<Problem>& problems, std::vector<Problem>& notes) {
    std::size_t i = 0;
    while (i < lines.size()) {
        if (trimView(lines[i].text).empty()) {
            ++i;
            continue;
        }
        const std::size_t firstLine = lines[i].number;
        std::string entryText;
        while (i < lines.size()) {
            entryText.append(lines[i].text);
            entryText.push_back('\n');
            const bool closed = lines[i].text.find("};") != std::string_view::npos;
            ++i;
            if (closed) {
                break;
            }
        }
        TpLexer lexer(entryText, firstLine);
        LineParser parser(lexer, problems, notes, true);
        PositionEntry entry;
        if (!parser.parsePosition(&entry)) {
            if (!entry.refused) {
                continue;
            }
        } else if (lexer.peek().kind != TokenKind::End) {
            problems.push_back({lexer.peek().pos, "expected the next P[n] of /POS, found '" +
                                                      lexer.peek().text + "'"});
        }
        if (program.position(entry.index)) {
            problems.push_back(
                {entry.pos, "duplicate P[" + std::to_string(entry.index) + "] in /POS"});
            continue;
        }
        program.positions.push_back(std::move(entry));
    }
}

/// Source order, and one problem per refused feature (its first use): a program that uses
/// SPOT forty times is refused once, not forty times.
void finish(ParseResult& result) {
    const auto bySource = [](const Problem& a, const Problem& b) {
        return a.pos.line != b.pos.line ? a.pos.line < b.pos.line : a.pos.column < b.pos.column;
    };
    std::stable_sort(result.problems.begin(), result.problems.end(), bySource);
    std::stable_sort(result.notes.begin(), result.notes.end(), bySource);
    const auto firstOfFeature = [](std::vector<Problem>& list, Severity severity) {
        std::vector<std::string> seen;
        std::vector<Problem> kept;
        for (Problem& p : list) {
            if (p.severity == severity) {
                if (std::find(seen.begin(), seen.end(), p.feature) != seen.end()) {
                    continue;
                }
                seen.push_back(p.feature);
            }
            kept.push_back(std::move(p));
        }
        list = std::move(kept);
    };
    firstOfFeature(result.problems, Severity::Unsupported);
    firstOfFeature(result.notes, Severity::Note);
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
        for (std::size_t i = 0; i < lines.size(); ++i) {
            const SourceLine& l = lines[i];
            const std::string joined = joinContinued(lines, &i, lines.size());
            parseBodyLine(l, joined, program, result.problems, result.notes);
        }
        finish(result);
        return result;
    }

    program.lsFile = true;
    enum class Section { Header, Mn, Pos, End } section = Section::Header;
    bool sawMn = false;
    std::vector<SourceLine> posLines;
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
            continue;
        }
        if (name == "/END") {
            section = Section::End;
            continue;
        }
        if (section == Section::Pos) {
            posLines.push_back(l);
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
        const std::string joined = joinContinued(lines, &i, lines.size());
        parseBodyLine(l, joined, program, result.problems, result.notes);
    }
    if (!sawMn) {
        result.problems.push_back({{lines[first].number, 1}, "missing /MN section"});
    }
    parsePositions(posLines, program, result.problems, result.notes);
    finish(result);
    return result;
}

} // namespace deltalab::core::tp
