#include <iomanip>
#include <sstream>

#include <deltalab/core/cell_scene.h>

namespace deltalab::core {

std::string describeCollision(CollisionKind kind, bool byPart, double zMm, const std::string& bin) {
    const std::string binName = bin.empty() ? std::string("a bin") : bin;
    std::string what;
    switch (kind) {
    case CollisionKind::None: return {};
    case CollisionKind::Table: what = "the table"; break;
    case CollisionKind::BinWall: what = "the wall of " + binName; break;
    case CollisionKind::BinFloor: what = "the floor of " + binName; break;
    case CollisionKind::Belt: what = "the belt"; break;
    case CollisionKind::Floor: what = "the floor"; break;
    }
    std::ostringstream out;
    out << (byPart ? "held part" : "effector") << " hit " << what << " at z = " << std::fixed
        << std::setprecision(1) << (zMm == 0 ? 0.0 : zMm) << " mm";
    return out.str();
}

} // namespace deltalab::core
