#pragma once

/// What real FANUC programs use and DeltaLab refuses, with the reason a student reads
/// (docs/program-language.md, "Refused"). Internal to deltalab::core; the parser asks by the
/// upper-case word it met, where it met it.

#include <string_view>

namespace deltalab::core::tp {

/// Why `word` (upper case), starting a statement, is refused; nullptr when it is not in the
/// table. Two-word instructions (`SET SEGMENT`, `COL DETECT`) are found by their first word.
const char* refusedInstruction(std::string_view word);
/// Why the register or signal kind `word` (before '[': UI, SR, M, …) is refused, or nullptr.
const char* refusedRegister(std::string_view word);
/// Why the function `word` (before '(' in an expression: SQRT, SIN, …) is refused, or nullptr.
const char* refusedFunction(std::string_view word);
/// Why the motion option `word` (after the termination: INC, Wjnt, RTCP, …) is refused, or
/// nullptr.
const char* refusedMotionOption(std::string_view word);

} // namespace deltalab::core::tp
