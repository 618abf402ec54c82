#pragma once

/// The reachable workspace of a delta robot, sampled: volume, z range and horizontal slices.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include <deltalab/core/delta_kinematics.h>

namespace deltalab::core {

struct WorkspaceOptions {
    double cellMm = 4.0; ///< edge of the cubic cells tested for the volume [mm]
    int jointSteps = 90; ///< samples per joint range for the bounding box and z range
};

/// Why a sample has no volume, or Ok.
enum class WorkspaceStatus {
    Ok,
    InvalidGeometry,  ///< the dimensions make no robot, or the cell is not > 0
    NothingReachable, ///< no cell centre passes inverse kinematics
    TooManyCells,     ///< the grid would exceed kMaxWorkspaceCells; nothing was sampled
};

/// Most cells sampleWorkspace() tests: bounds its time (and keeps huge dimensions from asking
/// for an impossible grid). The lab robot at the default 4 mm needs about 1 % of it.
constexpr std::uint64_t kMaxWorkspaceCells = 20'000'000;

/// A sampled workspace. The z range and bounds come from forward kinematics over a joint grid
/// (every combination of `jointSteps + 1` angles per joint, the limits included); the volume
/// counts the Cartesian cells whose centre passes inverse kinematics with the limits.
struct WorkspaceSample {
    WorkspaceStatus status = WorkspaceStatus::InvalidGeometry;
    bool ok = false;            ///< status == Ok: something is reachable
    double volumeMm3 = 0;       ///< [mm³]
    double zMinMm = 0;          ///< [mm]
    double zMaxMm = 0;          ///< [mm]
    Eigen::AlignedBox3d bounds; ///< [mm]
    std::size_t reachableCells = 0;
    std::size_t testedCells = 0;
    double cellMm = 0; ///< [mm]
    /// With TooManyCells: the cells the grid of `cellMm` would have, and the finest cell edge
    /// (a multiple of 0.1 mm) whose grid stays within kMaxWorkspaceCells [mm]; 0 when none.
    std::uint64_t cellsNeeded = 0;
    double suggestedCellMm = 0;

    /// One sentence for a sample that is not ok ("" when ok), e.g. "the workspace needs
    /// 2.41e+15 cells of 4.000 mm, more than the limit of 20000000; cells of 2150.3 mm or more
    /// fit".
    std::string describe() const;
};

/// The reachable region of the plane z = const, on a square grid.
struct WorkspaceSlice {
    double zMm = 0;    ///< [mm]
    double cellMm = 0; ///< [mm]
    double x0Mm = 0;   ///< x of column 0's centre [mm]
    double y0Mm = 0;   ///< y of row 0's centre [mm]
    int columns = 0;
    int rows = 0;
    std::vector<std::uint8_t> reachable; ///< row-major, 1 = reachable
    double areaMm2 = 0;                  ///< [mm²]

    bool at(int column, int row) const {
        return reachable[static_cast<std::size_t>(row) * static_cast<std::size_t>(columns) +
                         static_cast<std::size_t>(column)] != 0;
    }
};

WorkspaceSample sampleWorkspace(const DeltaKinematics& kinematics,
                                const WorkspaceOptions& options = {});

/// Grid of `cellMm` cells covering the robot's reach around the z axis at height `zMm`. Empty
/// (no columns) for an invalid robot, or when the grid would exceed kMaxWorkspaceCells.
WorkspaceSlice sliceWorkspace(const DeltaKinematics& kinematics, double zMm, double cellMm = 2.0);

} // namespace deltalab::core
