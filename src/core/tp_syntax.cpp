#include <deltalab/core/enum_names.h>
#include <deltalab/core/tp_syntax.h>

namespace deltalab::core::tp {

std::string Problem::toString() const {
    return std::to_string(pos.line) + ":" + std::to_string(pos.column) + ": " +
           (severity == Severity::Note ? "note: " : "") + message;
}

const char* toString(RefKind kind) {
    static constexpr EnumName<RefKind> kNames[] = {
        {RefKind::R, "R"},   {RefKind::PR, "PR"}, {RefKind::RI, "RI"},      {RefKind::DI, "DI"},
        {RefKind::RO, "RO"}, {RefKind::DO, "DO"}, {RefKind::F, "F"},        {RefKind::GI, "GI"},
        {RefKind::GO, "GO"}, {RefKind::AR, "AR"}, {RefKind::TIMER, "TIMER"}};
    return nameOf(kind, kNames);
}

const char* toString(BinaryOp op) {
    static constexpr EnumName<BinaryOp> kNames[] = {
        {BinaryOp::Add, "+"},   {BinaryOp::Sub, "-"},      {BinaryOp::Mul, "*"},
        {BinaryOp::Div, "/"},   {BinaryOp::IntDiv, "DIV"}, {BinaryOp::Mod, "MOD"},
        {BinaryOp::Eq, "="},    {BinaryOp::Ne, "<>"},      {BinaryOp::Lt, "<"},
        {BinaryOp::Le, "<="},   {BinaryOp::Gt, ">"},       {BinaryOp::Ge, ">="},
        {BinaryOp::And, "AND"}, {BinaryOp::Or, "OR"}};
    return nameOf(op, kNames);
}

const char* toString(SpeedUnit unit) {
    static constexpr EnumName<SpeedUnit> kNames[] = {{SpeedUnit::Percent, "%"},
                                                     {SpeedUnit::MmPerSec, "mm/sec"},
                                                     {SpeedUnit::CmPerMin, "cm/min"}};
    return nameOf(unit, kNames);
}

const PositionEntry* Program::position(int index) const {
    for (const PositionEntry& p : positions) {
        if (p.index == index) {
            return &p;
        }
    }
    return nullptr;
}

} // namespace deltalab::core::tp
