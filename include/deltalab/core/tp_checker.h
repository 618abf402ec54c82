#pragma once

/// Static checks of a TP program before it runs (docs/design.md §7, §8 `deltactl check`): every
/// problem with its line and column, so a student sees them all at once.
///
/// Reported (messages as in docs/program-language.md):
/// - syntax errors (TpParser's problems, when checking a ParseResult);
/// - "unknown label LBL[n]", "duplicate label LBL[n] (first on line L)";
/// - "P[n] is not taught (…)": P comes from /POS when the program has one, else from row n of
///   the Position table (CheckOptions::points);
/// - wrong speed unit ("J speed must be in %, not mm/sec", "L speed must be in mm/sec or
///   cm/min, not %"), speed ≤ 0 or a J speed above 100%, "CNT120 is outside 0..100",
///   OVERRIDE outside 1..100%, PR element outside 1..6;
/// - "index 0: R[0] does not exist, indices start at 1" (P, PR, R, LBL, RI, DI, RO, DO);
/// - I/O outside the register map, refused (Severity::Unsupported) once per kind: "DO[17] is not
///   supported by DeltaLab (the virtual robot has DO[1]..DO[16])";
/// - "FOR without ENDFOR", "ENDFOR without FOR", a SELECT case or ELSE not under a SELECT;
/// - a jump from outside a FOR loop to a label inside it ("jump into the FOR loop of line L …");
/// - "unknown program 'NAME'" for a CALL that is neither this program nor one the resolver
///   knows (unless CheckOptions::lenientCalls);
/// - block IF structure: "ELSE without IF … THEN", "ENDIF without IF … THEN", "IF … THEN
///   without ENDIF".
///
/// A program with refused features (the parser's, and signals past the map) is reported by those
/// only.
///
/// Pure function of its inputs; no I/O (the resolver does any).

#include <functional>
#include <string>
#include <vector>

#include <deltalab/core/point_list.h>
#include <deltalab/core/tp_parser.h>
#include <deltalab/core/tp_syntax.h>

namespace deltalab::core::tp {

struct CheckOptions {
    /// The Position table for P[n] when the program has no /POS section; nullptr = empty.
    const PointList* points = nullptr;
    /// True when a program of that name exists (the other .ls files of the folder). Unset: only
    /// the program itself may be called.
    std::function<bool(const std::string& name)> programExists;
    /// Programs not found are external (one file of a backup checked alone): no "unknown
    /// program" ( `deltactl check --lenient-calls`).
    bool lenientCalls = false;
};

class TpChecker {
public:
    /// The program's static problems, in source order.
    static std::vector<Problem> check(const Program& program, const CheckOptions& options = {});
    /// The parser's problems and check(program)'s, merged in source order.
    static std::vector<Problem> check(const ParseResult& parsed, const CheckOptions& options = {});
};

} // namespace deltalab::core::tp
