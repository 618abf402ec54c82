#include <deltalab/core/tp_syntax.h>

namespace deltalab::core::tp {

std::string Problem::toString() const {
    return std::to_string(pos.line) + ":" + std::to_string(pos.column) + ": " +
           (severity == Severity::Note ? "note: " : "") + message;
}

const char* toString(RefKind kind) {
    switch (kind) {
    case RefKind::R: return "R";
    case RefKind::PR: return "PR";
    case RefKind::RI: return "RI";
    case RefKind::DI: return "DI";
    case RefKind::RO: return "RO";
    case RefKind::DO: return "DO";
    case RefKind::F: return "F";
    case RefKind::GI: return "GI";
    case RefKind::GO: return "GO";
    case RefKind::AR: return "AR";
    case RefKind::TIMER: return "TIMER";
    }
    return "?";
}

const char* toString(BinaryOp op) {
    switch (op) {
    case BinaryOp::Add: return "+";
    case BinaryOp::Sub: return "-";
    case BinaryOp::Mul: return "*";
    case BinaryOp::Div: return "/";
    case BinaryOp::IntDiv: return "DIV";
    case BinaryOp::Mod: return "MOD";
    case BinaryOp::Eq: return "=";
    case BinaryOp::Ne: return "<>";
    case BinaryOp::Lt: return "<";
    case BinaryOp::Le: return "<=";
    case BinaryOp::Gt: return ">";
    case BinaryOp::Ge: return ">=";
    case BinaryOp::And: return "AND";
    case BinaryOp::Or: return "OR";
    }
    return "?";
}

const char* toString(SpeedUnit unit) {
    switch (unit) {
    case SpeedUnit::Percent: return "%";
    case SpeedUnit::MmPerSec: return "mm/sec";
    case SpeedUnit::CmPerMin: return "cm/min";
    }
    return "?";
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
