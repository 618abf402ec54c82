#pragma once

/// What a drawing of the delta robot shows, as 3D points in the base frame [mm] (docs/design.md §3:
/// origin at the base centre, z up): the fixed base triangle, the three motors, the upper arms,
/// both rods of every parallelogram forearm, the effector triangle and its centre, for the
/// actual pose and optionally a "ghost" of the target pose; and the outlines of a few z slices
/// of the workspace. Pure values computed from DeltaKinematics; no Qt, no drawing — the app
/// projects these points with an OrbitCamera and paints them (app/robot_view.h).

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include <deltalab/core/cell_scene.h>
#include <deltalab/core/delta_kinematics.h>

namespace deltalab::core {

/// A straight 3D segment [mm].
struct Segment3 {
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
};

/// How the parts are drawn where the kinematics leaves them free.
struct RobotSceneOptions {
    /// Distance between the two rods of a parallelogram forearm, along the motor axis [mm];
    /// ≤ 0 picks 0.35·e (a typical ball-joint spacing for the effector size).
    double rodSpacingMm = 0;
    /// Length of a motor body along its axis [mm]; ≤ 0 picks 0.14·f.
    double motorLengthMm = 0;
    /// A target closer than this to the actual pose on every joint gets no ghost [deg].
    double ghostThresholdDeg = 0.05;
};

/// One pose of the robot, every point in the base frame [mm]. Index k is arm k+1.
struct RobotPose {
    KinematicsStatus status = KinematicsStatus::InvalidInput; ///< as DeltaKinematics::forward
    JointAngles anglesDeg = JointAngles::Zero();              ///< [deg]
    /// Corners of the base triangle (side f): corner k is opposite arm k's edge.
    std::array<Eigen::Vector3d, 3> baseCorners{};
    /// Motor bodies: a segment along each motor's axis, centred on the shoulder.
    std::array<Segment3, 3> motors{};
    std::array<Eigen::Vector3d, 3> motorAxes{}; ///< unit vector along motor k's axis
    /// Upper arms, shoulder → knee (length rf).
    std::array<Segment3, 3> upperArms{};
    /// The knee cross-bar of each forearm: the two rod ends at the knee.
    std::array<Segment3, 3> kneeBars{};
    /// Both rods of each parallelogram forearm, knee end → wrist end (length re, parallel).
    std::array<std::array<Segment3, 2>, 3> rods{};
    /// Corners of the effector triangle (side e), same orientation as the base.
    std::array<Eigen::Vector3d, 3> effectorCorners{};
    Eigen::Vector3d effector = Eigen::Vector3d::Zero(); ///< effector (platform) centre

    /// True when the pose can be drawn: the arms close (above-base poses included).
    bool drawable() const {
        return status == KinematicsStatus::Ok || status == KinematicsStatus::AboveBase;
    }
};

/// The scene at one moment: the actual pose and, when a target differs from it, the ghost.
struct RobotScene {
    RobotPose actual;
    std::optional<RobotPose> ghost;
};

/// The closed outline of the reachable region of one horizontal plane [mm].
struct WorkspaceOutline {
    double zMm = 0;                       ///< [mm]
    std::vector<Eigen::Vector3d> polygon; ///< closed (last joins first), counter-clockwise
};

/// A flat face of the work cell, corners in order [mm].
struct CellFace {
    enum class Kind {
        TableTop,   ///< the table's top surface
        TableSide,  ///< one of the table top's four edges, kCellTableEdgeMm deep
        BinFloor,   ///< a bin's inside bottom
        BinWall,    ///< one of a bin's four walls, from its floor to its rim
        Belt,       ///< the belt's surface
        BeltStripe, ///< a band across the belt that moves with it
    };
    Kind kind = Kind::TableTop;
    int bin = -1; ///< BinFloor, BinWall: index into CellScene::bins
    std::vector<Eigen::Vector3d> corners;
};

/// A part as drawn: an upright cylinder.
struct CellPartShape {
    Eigen::Vector3d top = Eigen::Vector3d::Zero(); ///< centre of its top [mm]
    double radiusMm = 12;                          ///< [mm]
    double heightMm = 20;                          ///< [mm]
    bool held = false;                             ///< in the gripper
    bool placed = false;                           ///< lying in a bin
};

/// What the cell's live state adds to its layout.
struct CellLiveState {
    std::vector<CellPartShape> parts;
    /// How far the belt has run [mm]: its stripes are drawn this far along.
    double beltTravelMm = 0;
    bool photoEyeLit = false; ///< the photo-eye sees a part
    /// Where the last collision happened (lowest point of what hit) [mm], while it stops the
    /// robot.
    std::optional<Eigen::Vector3d> collision;
};

/// The work cell at one moment, as drawn: its faces (the layout, the belt's stripes where the
/// belt has run to), the photo-eye's beam, the parts and the collision marker.
struct CellView {
    std::vector<CellFace> faces;
    /// The photo-eye's beam across the belt, at half a belt part's height above it.
    std::optional<Segment3> photoEyeBeam;
    bool photoEyeLit = false;
    std::vector<CellPartShape> parts;
    std::optional<Eigen::Vector3d> collision;
};

/// Depth of the table top's edge faces [mm].
constexpr double kCellTableEdgeMm = 20.0;
/// Distance between two stripes of the belt [mm].
constexpr double kBeltStripePitchMm = 30.0;

/// The cell `scene` with `live` on it. An absent table or belt has no faces.
CellView cellView(const CellScene& scene, const CellLiveState& live = {});

/// Computes RobotPose and RobotScene values for one geometry. Immutable, cheap to copy.
class RobotSceneBuilder {
public:
    explicit RobotSceneBuilder(const DeltaKinematics& kinematics,
                               const RobotSceneOptions& options = {});

    const DeltaKinematics& kinematics() const { return m_kinematics; }
    double rodSpacingMm() const { return m_rodSpacingMm; }
    double motorLengthMm() const { return m_motorLengthMm; }

    /// The robot at motor angles [deg]. Joint limits are not checked (the robot is drawn
    /// wherever it is); a pose where the arms do not close is not drawable().
    RobotPose pose(const JointAngles& anglesDeg) const;
    /// The actual pose, and a ghost of `targetDeg` when given, drawable and differing from
    /// the actual angles by more than the ghost threshold on some joint.
    RobotScene scene(const JointAngles& actualDeg,
                     const std::optional<JointAngles>& targetDeg = std::nullopt) const;

private:
    DeltaKinematics m_kinematics;
    RobotSceneOptions m_options;
    double m_rodSpacingMm = 0;
    double m_motorLengthMm = 0;
};

/// Outlines of `sliceCount` horizontal slices of the workspace (joint limits included), evenly
/// spread over the z range where the z axis itself is reachable and inset from its ends.
/// Each outline is found on sliceWorkspace()'s grid of `cellMm` cells by walking `rays` rays
/// out from the z axis to the last reachable cell, so it is exact to about one cell for the
/// star-shaped slices of a delta robot. Empty for an invalid geometry. Costs a few IK grids:
/// compute it once per geometry, not per frame.
std::vector<WorkspaceOutline> workspaceOutlines(const DeltaKinematics& kinematics,
                                                int sliceCount = 5, double cellMm = 4.0,
                                                int rays = 120);

} // namespace deltalab::core
