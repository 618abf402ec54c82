#pragma once

/// Closed-form forward and inverse kinematics of a three-arm delta robot, its Jacobian and a
/// distance-to-singularity measure (docs/design.md §3).
///
/// Frame: origin at the centre of the base triangle, z up, effector at z < 0. Motor 1's axis is
/// parallel to x at y = −f/(2√3) and arm 1 swings in the YZ plane; arm 2 is arm 1 rotated +120°
/// about z, arm 3 −120°. θ = 0 is a horizontal upper arm, positive θ swings it down.
/// Angles are degrees at this interface and radians inside; lengths are millimetres.
///
/// A DeltaKinematics is an immutable value: cheap to copy, safe to share between threads.

#include <array>
#include <cstddef>
#include <string>

#include <Eigen/Core>

#include <deltalab/core/delta_geometry.h>
#include <deltalab/core/kinematics_types.h>

namespace deltalab::core {

namespace detail {
struct Dims;
}

/// Joint ↔ Cartesian velocity mapping at one pose: A·ẋ = B·θ̇ (θ̇ in rad/s).
struct JacobianResult {
    KinematicsStatus status = KinematicsStatus::Ok;
    Eigen::Matrix3d a = Eigen::Matrix3d::Zero(); ///< rows: forearm vectors (P − Cᵢ)ᵀ [mm]
    Eigen::Vector3d b = Eigen::Vector3d::Zero(); ///< diagonal of B [mm²/rad]
    /// ẋ [mm/s] = jacobian · θ̇ [deg/s]; zero unless ok().
    Eigen::Matrix3d jacobian = Eigen::Matrix3d::Zero();

    bool ok() const { return status == KinematicsStatus::Ok; }
};

/// A velocity (Cartesian [mm/s] or joint [deg/s]) or the reason there is none.
struct VelocityResult {
    KinematicsStatus status = KinematicsStatus::Ok;
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();

    bool ok() const { return status == KinematicsStatus::Ok; }
};

/// How far a pose is from a singularity; every value is dimensionless in [0, 1], 0 = singular.
struct SingularityDistance {
    KinematicsStatus status = KinematicsStatus::Ok;
    /// Smallest singular value of the matrix of unit forearm directions: 0 when the forearms
    /// become coplanar and the platform gains a free motion (type II, "direct" singularity).
    double direct = 0;
    /// Smallest |cos| of the angle between a forearm and its knee's velocity: 0 when an arm is
    /// fully stretched or folded and loses a degree of freedom (type I, "inverse" singularity).
    double inverse = 0;
    /// min(direct, inverse).
    double measure = 0;
};

/// The points a drawing of the robot needs, in the base frame [mm].
struct RobotPoints {
    std::array<Eigen::Vector3d, 3> shoulders;           ///< motor axes' centres (upper-arm pivots)
    std::array<Eigen::Vector3d, 3> knees;               ///< upper-arm / forearm joints
    std::array<Eigen::Vector3d, 3> wrists;              ///< forearm / platform joints
    Eigen::Vector3d platform = Eigen::Vector3d::Zero(); ///< effector centre
};

class DeltaKinematics {
public:
    /// An invalid geometry gives a solver whose every call answers InvalidGeometry.
    explicit DeltaKinematics(const DeltaGeometry& geometry = DeltaGeometry::labRobot());

    const DeltaGeometry& geometry() const { return m_geometry; }
    bool valid() const { return m_valid; }

    /// Position of the effector for motor angles [deg]; checks the joint limits first.
    FkResult forward(const JointAngles& anglesDeg) const;
    /// Motor angles [deg] for an effector position [mm]; outer knee; checks the limits.
    IkResult inverse(const Position& positionMm) const;

    /// Batch forms over `count` contiguous inputs, same results as the single calls. Large
    /// batches are split over the machine's cores.
    void forward(const JointAngles* anglesDeg, FkResult* out, std::size_t count) const;
    void inverse(const Position* positionsMm, IkResult* out, std::size_t count) const;

    /// A·ẋ = B·θ̇ at the given motor angles [deg].
    JacobianResult jacobian(const JointAngles& anglesDeg) const;
    /// ẋ [mm/s] for joint rates [deg/s] at a pose; fails on a direct (type II) singularity.
    VelocityResult cartesianVelocity(const JointAngles& anglesDeg,
                                     const Eigen::Vector3d& jointRatesDegPerS) const;
    /// θ̇ [deg/s] for an effector velocity [mm/s] at a pose; fails on an inverse (type I) one.
    VelocityResult jointVelocity(const JointAngles& anglesDeg,
                                 const Eigen::Vector3d& velocityMmPerS) const;
    /// Distance of the pose at these motor angles [deg] from both kinds of singularity.
    SingularityDistance singularity(const JointAngles& anglesDeg) const;

    /// Shoulder, knee, wrist and platform points for drawing; status as forward().
    KinematicsStatus robotPoints(const JointAngles& anglesDeg, RobotPoints* points) const;

    /// One sentence for a failed result, e.g. "joint 2 at 95.000° is outside −20.000…89.000°".
    std::string describe(const FkResult& result) const;
    std::string describe(const IkResult& result) const;

private:
    /// The kernels' view of this geometry (src/core/closed_form.h).
    detail::Dims dims() const;
    /// jacobian(anglesDeg), or an InvalidInput result when `rates` are not all finite.
    JacobianResult jacobianFor(const JointAngles& anglesDeg, const Eigen::Vector3d& rates) const;

    DeltaGeometry m_geometry;
    bool m_valid = false;
    double m_fkTangentMm = 0; ///< FK roots closer than this are one: singular [mm]
    double m_dnmMin = 0;      ///< degenerate sphere-centre triangle below this
    double m_offsetMm = 0;    ///< (f − e)/(2√3): base pivot minus platform joint radius [mm]
    double m_basePivotMm = 0; ///< f/(2√3) [mm]
    double m_platformJointMm = 0; ///< e/(2√3) [mm]
    std::array<double, 3> m_minRad{};
    std::array<double, 3> m_maxRad{};
};

} // namespace deltalab::core
