#pragma once

/// CellReport: the work cell as a robot reports it in input registers 100–183 (map version 3,
/// docs/register-map.md): the counters, the last collision and the first eight parts. Decoded
/// from the registers alone, so it describes an external deltasim as well as the embedded
/// robot; what the registers do not say (a part's size, a bin's name) comes from the layout the
/// caller knows, if any. Plain values, no Qt objects.

#include <optional>
#include <vector>

#include <QVector>

#include <deltalab/core/cell_scene.h>
#include <deltalab/core/register_map.h>
#include <deltalab/sim/cell.h>

namespace deltalab::app {

struct CellReport {
    /// One part as reported (input 120 + 8·(n − 1) …).
    struct ReportedPart {
        core::Position top = core::Position::Zero(); ///< centre of its top [mm]
        sim::PartState state = sim::PartState::Absent;
        int bin = 0; ///< Placed: the number of its bin (1…); 0 = none
    };

    int placed = 0;
    int dropped = 0;
    int missed = 0;
    int collisions = 0;
    /// The last collision: what it hit, whether the held part hit it (not the effector), and
    /// the lowest point of what hit [mm]. Which bin, the registers do not say.
    core::CollisionKind collisionKind = core::CollisionKind::None;
    bool collisionByPart = false;
    core::Position collisionPoint = core::Position::Zero();
    int partCount = 0;               ///< parts of the scene, the belt's included
    int heldPart = 0;                ///< number of the part in the gripper, 0 = none
    std::vector<ReportedPart> parts; ///< the first min(partCount, 8)

    /// The registers kInputCell…kInputCellEnd, floats in `order`; nullopt when `words` is not
    /// that block whole.
    static std::optional<CellReport> decode(const QVector<quint16>& words,
                                            core::regs::WordOrder order);
    /// "effector hit the table at z = -290.0 mm" (core::describeCollision; a bin is named when
    /// `scene` has only one); "" without a collision.
    QString collisionReason(const core::CellScene& scene = {}) const;
};

} // namespace deltalab::app
