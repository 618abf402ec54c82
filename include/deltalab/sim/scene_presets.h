#pragma once

/// The work cells deltasim offers by name (`--scene`, the config's "scene": {"preset": …}),
/// each a layout (core::CellScene) and its parts, for the default lab robot (docs/user-guide.md,
/// Lab 2). Every position is in the robot's frame [mm], where its workspace reaches. No Qt.

#include <optional>
#include <string>
#include <vector>

#include <deltalab/sim/robot_parameters.h>

namespace deltalab::sim {

/// A named cell: its layout and its parts.
struct ScenePreset {
    core::CellScene scene;
    std::vector<TableObject> parts;
};

/// The names scenePreset() knows: "table", "conveyor", "empty".
std::vector<std::string> scenePresetNames();

/// - "table": a table (top z = −290) with three parts on it in a row along y at x = 40 and
///   one bin at x = −45 (resources/programs/pick_and_place.ls picks them into it);
/// - "conveyor": a belt along x at y = 30 (DO[1] runs it, five parts 6 s apart, photo-eye on
///   DI[1] at x = 30) and a bin at (−45, −30);
/// - "empty": nothing at all.
/// nullopt for another name.
std::optional<ScenePreset> scenePreset(const std::string& name);

} // namespace deltalab::sim
