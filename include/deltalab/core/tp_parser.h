#pragma once

/// Recursive-descent parser for TP-style programs (docs/design.md §7; grammar in
/// docs/program-language.md). Builds a Program with source positions from either form:
///
/// - a bare instruction list: every line of the file is a body line;
/// - a full LS file: `/PROG NAME`, `/ATTR` (kept verbatim), `/MN` (body lines), `/POS`
///   (`P[n]{ GP1: UF : 0, UT : 0, J1 = 10.000 deg, J2 = …, J3 = … };` or X, Y, Z [mm]), `/END`.
///
/// A body line is `[N:] statement ; [(note)]…` or blank. Parsing never stops at an error: a
/// line with a syntax error becomes a StatementKind::Invalid line and its first problem is
/// reported ("expected ';' at the end of the statement"), then the next line is parsed, so an
/// editor can show every broken line at once. No function throws. Expressions are bounded (32
/// levels of parentheses and unary operators, 256 binary operators a line) so that no input can
/// make a later, recursive stage exhaust the stack.

#include <string_view>
#include <vector>

#include <deltalab/core/tp_syntax.h>

namespace deltalab::core::tp {

struct ParseResult {
    Program program;
    /// Syntax errors and refused features (Severity::Unsupported, one per feature: its first
    /// use), in source order.
    std::vector<Problem> problems;
    /// Options read and ignored (ACC, TB, …; Severity::Note, one per option), in source order.
    std::vector<Problem> notes;
    bool ok() const { return problems.empty(); }
};

class TpParser {
public:
    /// Parses a whole file's text (LF or CRLF, optional UTF-8 BOM).
    static ParseResult parse(std::string_view text);
};

} // namespace deltalab::core::tp
