#include <QString>

#include <deltalab/app/cell_report.h>

namespace deltalab::app {

std::optional<CellReport> CellReport::decode(const QVector<quint16>& words,
                                             core::regs::WordOrder order) {
    namespace regs = core::regs;
    if (words.size() != regs::kInputCellEnd - regs::kInputCell) {
        return std::nullopt;
    }
    const auto at = [&](int address) { return words[address - regs::kInputCell]; };
    const auto point = [&](int address) {
        core::Position p;
        for (int k = 0; k < 3; ++k) {
            p[k] = regs::decodeFloat(at(address + 2 * k), at(address + 2 * k + 1), order);
        }
        return p;
    };
    CellReport r;
    r.placed = at(regs::kInputPlaced);
    r.dropped = at(regs::kInputDropped);
    r.missed = at(regs::kInputMissed);
    r.collisions = at(regs::kInputCollisions);
    r.collisionKind = static_cast<core::CollisionKind>(at(regs::kInputCollisionKind));
    r.collisionByPart = at(regs::kInputCollisionByPart) != 0;
    r.collisionPoint = point(regs::kInputCollisionPoint);
    r.partCount = at(regs::kInputPartCount);
    r.heldPart = at(regs::kInputHeldPart);
    const int shown = std::min<int>(r.partCount, regs::kCellPartSlots);
    for (int n = 0; n < shown; ++n) {
        const int base = regs::kInputParts + regs::kInputPartStride * n;
        ReportedPart part;
        part.top = point(base);
        part.state = static_cast<sim::PartState>(at(base + 6));
        part.bin = at(base + 7);
        r.parts.push_back(part);
    }
    return r;
}

QString CellReport::collisionReason(const core::CellScene& scene) const {
    const std::string bin =
        scene.bins.size() == 1 ? "bin '" + scene.bins.front().name + "'" : std::string();
    return QString::fromStdString(
        core::describeCollision(collisionKind, collisionByPart, collisionPoint.z(), bin));
}

} // namespace deltalab::app
