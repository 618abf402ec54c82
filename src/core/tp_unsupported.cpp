#include "tp_unsupported.h"

#include <utility>

namespace deltalab::core::tp {

namespace {

using Row = std::pair<std::string_view, const char*>;

template <std::size_t N>
const char* find(const Row (&rows)[N], std::string_view word) {
    for (const Row& r : rows) {
        if (r.first == word) {
            return r.second;
        }
    }
    return nullptr;
}

const Row kInstructions[] = {
    {"SPOT", "a spot-welding instruction"},
    {"ARC", "an arc-welding instruction"},
    {"WEAVE", "a weaving instruction"},
    {"TRACK", "a seam-tracking instruction"},
    {"TOUCH", "a touch-sensing instruction"},
    {"SEARCH", "a touch-sensing instruction"},
    {"SET", "a setting of a controller option"},
    {"RUN", "multitasking: RUN starts another task"},
    {"COL", "collision detection"},
    {"VISION", "an iRVision instruction"},
    {"PALLETIZING", "a palletizing instruction"},
    {"TC_ONLINE", "a time-critical point-logic condition"},
    {"LOCK", "position-register locking"},
    {"UNLOCK", "position-register locking"},
    {"MONITOR", "a condition monitor"},
    {"WHEN", "a condition of a monitor's condition program"},
    {"UFRAME", "setting a user frame from a program"},
    {"UTOOL", "setting a tool frame from a program"},
    {"OFFSET", "OFFSET CONDITION, an offset for the later moves"},
    {"TOOL_OFFSET", "TOOL_OFFSET CONDITION, an offset for the later moves"},
    {"JOINT_MAX_SPEED", "a speed limit setting"},
    {"LINEAR_MAX_SPEED", "a speed limit setting"},
    {"RSR", "a robot service request"},
    {"DIAG_REC", "a diagnostic recorder"},
    {"FORCE", "a force-sensor instruction"},
    {"STOP_TRACKING", "a tracking instruction"},
    {"SOFTFLOAT", "soft float (servo softening)"},
    {"CNV", "conveyor tracking"},
    {"POS_REG", "a position-register instruction of a controller option"},
    {"PRINT", "a print instruction of a controller option"},
    {"DAQ", "data acquisition"},
};

const Row kRegisters[] = {
    {"UI", "a UOP input of the controller's remote interface"},
    {"UO", "a UOP output of the controller's remote interface"},
    {"SI", "an operator-panel input"},
    {"SO", "an operator-panel output"},
    {"AI", "an analog input"},
    {"AO", "an analog output"},
    {"WI", "a welding input"},
    {"WO", "a welding output"},
    {"WSTK", "a welding stick input"},
    {"SDI", "a safe (DCS) input"},
    {"SDO", "a safe (DCS) output"},
    {"M", "a marker of mixed logic"},
    {"SR", "a string register"},
    {"VR", "a vision register"},
    {"PL", "a palletizing register"},
    {"ER", "an error register"},
    {"CH", "a condition handler"},
    {"CSI", "a safe cell input"},
    {"CSO", "a safe cell output"},
};

const Row kFunctions[] = {
    {"SQRT", "an arithmetic function"},  {"SIN", "an arithmetic function"},
    {"COS", "an arithmetic function"},   {"TAN", "an arithmetic function"},
    {"ASIN", "an arithmetic function"},  {"ACOS", "an arithmetic function"},
    {"ATAN", "an arithmetic function"},  {"ATAN2", "an arithmetic function"},
    {"ABS", "an arithmetic function"},   {"TRUNC", "an arithmetic function"},
    {"ROUND", "an arithmetic function"}, {"LN", "an arithmetic function"},
    {"EXP", "an arithmetic function"},   {"STRLEN", "a string function"},
    {"STR_LEN", "a string function"},    {"SUBSTR", "a string function"},
    {"FINDSTR", "a string function"},    {"MOD_ON", "an arithmetic function"},
};

const Row kMotionOptions[] = {
    {"INC", "incremental motion"},
    {"WJNT", "wrist-joint motion"},
    {"MROT", "multi-rotation motion"},
    {"RTCP", "remote TCP motion"},
    {"COORD", "coordinated motion"},
    {"EV", "an extended-axis speed"},
    {"IND", "independent extended axes"},
    {"CD", "corner distance path control"},
    {"CR", "corner radius path control"},
    {"PSPD", "process speed"},
    {"VOFFSET", "a vision offset"},
    {"DB", "distance before (a triggered action)"},
    {"TA", "time after (a triggered action)"},
    {"BREAK", "a BREAK motion option"},
    {"LD", "a linear distance option"},
    {"MAXSPD", "maximum-speed motion"},
    {"ORNT_BASE", "an orientation option"},
    {"SKIP_POS", "recording the skip position"},
    {"ACCURATEPATH", "accurate path control"},
    {"CTV", "constant tool-tip speed"},
};

} // namespace

const char* refusedInstruction(std::string_view word) {
    return find(kInstructions, word);
}

const char* refusedRegister(std::string_view word) {
    return find(kRegisters, word);
}

const char* refusedFunction(std::string_view word) {
    return find(kFunctions, word);
}

const char* refusedMotionOption(std::string_view word) {
    return find(kMotionOptions, word);
}

} // namespace deltalab::core::tp
