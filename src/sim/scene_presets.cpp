#include <deltalab/sim/scene_presets.h>

namespace deltalab::sim {

namespace {

TableObject part(const std::string& name, double x, double y, double topZ) {
    TableObject p;
    p.name = name;
    p.x = x;
    p.y = y;
    p.z = topZ;
    p.radius = 12;
    p.height = 20;
    p.massKg = 0.2;
    return p;
}

core::CellBin bin(double x, double y, double width, double depth) {
    core::CellBin b;
    b.name = "bin";
    b.xMm = x;
    b.yMm = y;
    b.widthMm = width;
    b.depthMm = depth;
    b.floorZMm = -290;
    b.rimZMm = -275;
    b.wallMm = 3;
    return b;
}

} // namespace

std::vector<std::string> scenePresetNames() {
    return {"table", "conveyor", "empty"};
}

std::optional<ScenePreset> scenePreset(const std::string& name) {
    ScenePreset p;
    if (name == "empty") {
        return p;
    }
    if (name == "table") {
        // Low in the workspace, where it is narrow: the parts' tops at −270 are picked from
        // 5 mm above, and a held part (20 mm) clears the bin's rim at −275 from z = −250 up.
        p.scene.table.present = true;
        p.scene.table.topZMm = -290;
        p.scene.bins.push_back(bin(-45, 0, 50, 90));
        for (int i = 0; i < 3; ++i) {
            p.parts.push_back(part("part " + std::to_string(i + 1), 40, -30.0 + 30.0 * i, -270));
        }
        return p;
    }
    if (name == "conveyor") {
        core::CellBelt& belt = p.scene.belt;
        belt.present = true;
        belt.startXMm = -150;
        belt.startYMm = 30;
        belt.endXMm = 150;
        belt.endYMm = 30;
        belt.widthMm = 40;
        belt.topZMm = -290;
        belt.speedMmPerS = 40;
        belt.partIntervalS = 6;
        belt.partCount = 5;
        belt.partRadiusMm = 12;
        belt.partHeightMm = 20;
        belt.partMassKg = 0.2;
        belt.eyeAtMm = 180; // x = 30
        p.scene.bins.push_back(bin(-45, -30, 70, 40));
        return p;
    }
    return std::nullopt;
}

} // namespace deltalab::sim
