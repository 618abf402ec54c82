#include <algorithm>
#include <cstdio>
#include <thread>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <deltalab/core/delta_kinematics.h>
#include <deltalab/core/enum_names.h>

#include "closed_form.h"

namespace deltalab::core {

using detail::kDegToRad;
using detail::kRadToDeg;

namespace {

/// Batches at least this long are split over threads; below it a thread costs more than it saves.
constexpr std::size_t kParallelBatchThreshold = 4096;

/// IK angles this close to a limit [deg] are snapped onto it (rounding of a pose at the stop).
constexpr double kLimitToleranceDeg = 1e-9;

/// Arm i's swing angle about z: 0°, +120°, −120°.
constexpr double kArmCos[3] = {1.0, detail::kCos120, detail::kCos120};
constexpr double kArmSin[3] = {0.0, detail::kSin120, -detail::kSin120};

Eigen::Vector3d rotateArm(int arm, double x, double y, double z) {
    const auto i = static_cast<std::size_t>(arm);
    return {x * kArmCos[i] - y * kArmSin[i], x * kArmSin[i] + y * kArmCos[i], z};
}

bool allFinite(const Eigen::Vector3d& v) {
    return v.allFinite();
}

/// Runs `body(begin, end)` over [0, count), split over the cores for large counts.
template <typename Body>
void forChunks(std::size_t count, Body body) {
    const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
    if (count < kParallelBatchThreshold || cores == 1) {
        body(std::size_t{0}, count);
        return;
    }
    const std::size_t chunk = (count + cores - 1) / cores;
    std::vector<std::thread> workers;
    workers.reserve(cores - 1);
    for (std::size_t begin = chunk; begin < count; begin += chunk) {
        workers.emplace_back(body, begin, std::min(count, begin + chunk));
    }
    body(std::size_t{0}, std::min(count, chunk));
    for (auto& w : workers) {
        w.join();
    }
}

} // namespace

const char* toString(KinematicsStatus status) {
    static constexpr EnumName<KinematicsStatus> kNames[] = {
        {KinematicsStatus::Ok, "ok"},
        {KinematicsStatus::InvalidInput, "invalid input"},
        {KinematicsStatus::InvalidGeometry, "invalid geometry"},
        {KinematicsStatus::Unreachable, "unreachable"},
        {KinematicsStatus::JointLimit, "joint limit"},
        {KinematicsStatus::Singular, "singular"},
        {KinematicsStatus::AboveBase, "above base"}};
    return nameOf(status, kNames, "unknown");
}

DeltaKinematics::DeltaKinematics(const DeltaGeometry& geometry)
    : m_geometry(geometry)
    , m_valid(validateGeometry(geometry).ok()) {
    m_basePivotMm = geometry.f / (2.0 * detail::kSqrt3);
    m_platformJointMm = geometry.e / (2.0 * detail::kSqrt3);
    m_offsetMm = m_basePivotMm - m_platformJointMm;
    const detail::Dims d = detail::Dims::of(geometry.f, geometry.e, geometry.rf, geometry.re);
    m_fkTangentMm = d.fkTangentMm;
    m_dnmMin = d.dnmMin;
    for (std::size_t i = 0; i < 3; ++i) {
        m_minRad[i] = geometry.limits[i].minDeg * kDegToRad;
        m_maxRad[i] = geometry.limits[i].maxDeg * kDegToRad;
    }
}

detail::Dims DeltaKinematics::dims() const {
    detail::Dims d;
    d.offset = m_offsetMm;
    d.rf = m_geometry.rf;
    d.re = m_geometry.re;
    d.fkTangentMm = m_fkTangentMm;
    d.dnmMin = m_dnmMin;
    return d;
}

namespace {

/// A result that says only `status`.
template <typename Result>
Result onlyStatus(KinematicsStatus status) {
    Result r;
    r.status = status;
    return r;
}

/// Shared body of the single and batch forward calls.
inline FkResult forwardOne(const detail::Dims& dims, const DeltaGeometry& g, bool valid,
                           const JointAngles& deg) {
    if (!valid) {
        return onlyStatus<FkResult>(KinematicsStatus::InvalidGeometry);
    }
    FkResult r;
    // One range test per joint also rejects NaN and ±Inf (every comparison with NaN is false,
    // and the limits are finite): the finiteness check runs only on the failure path.
    for (int i = 0; i < 3; ++i) {
        if (!g.limits[static_cast<std::size_t>(i)].contains(deg[i])) {
            if (!deg.allFinite()) {
                r.status = KinematicsStatus::InvalidInput;
                return r;
            }
            r.status = KinematicsStatus::JointLimit;
            r.joint = i + 1;
            r.jointValue = deg[i];
            return r;
        }
    }
    r.status = detail::forwardKernel(dims, deg[0] * kDegToRad, deg[1] * kDegToRad,
                                     deg[2] * kDegToRad, &r.position);
    if (!r.ok() && r.status != KinematicsStatus::AboveBase) {
        r.position.setZero();
    }
    return r;
}

inline IkResult inverseOne(const detail::Dims& dims, const DeltaGeometry& g, bool valid,
                           const Position& p) {
    if (!valid) {
        return onlyStatus<IkResult>(KinematicsStatus::InvalidGeometry);
    }
    if (!p.allFinite()) {
        return onlyStatus<IkResult>(KinematicsStatus::InvalidInput);
    }
    if (p.z() >= 0.0) {
        return onlyStatus<IkResult>(KinematicsStatus::AboveBase);
    }
    IkResult r;
    double theta[3];
    int failed = -1;
    r.status = detail::inverseKernel(dims, p, theta, &failed);
    if (!r.ok()) {
        r.joint = failed + 1;
        return r;
    }
    r.angles = JointAngles(theta[0] * kRadToDeg, theta[1] * kRadToDeg, theta[2] * kRadToDeg);
    for (int i = 0; i < 3; ++i) {
        // A point taught at a joint's stop solves to the stop ± rounding: it is at the stop.
        const JointLimits& l = g.limits[static_cast<std::size_t>(i)];
        if (std::fabs(r.angles[i] - l.minDeg) <= kLimitToleranceDeg) {
            r.angles[i] = l.minDeg;
        } else if (std::fabs(r.angles[i] - l.maxDeg) <= kLimitToleranceDeg) {
            r.angles[i] = l.maxDeg;
        }
        if (!l.contains(r.angles[i])) {
            r.status = KinematicsStatus::JointLimit;
            r.joint = i + 1;
            r.jointValue = r.angles[i];
            r.angles.setZero();
            return r;
        }
    }
    return r;
}

} // namespace

FkResult DeltaKinematics::forward(const JointAngles& anglesDeg) const {
    return forwardOne(dims(), m_geometry, m_valid, anglesDeg);
}

IkResult DeltaKinematics::inverse(const Position& positionMm) const {
    return inverseOne(dims(), m_geometry, m_valid, positionMm);
}

void DeltaKinematics::forward(const JointAngles* anglesDeg, FkResult* out,
                              std::size_t count) const {
    const detail::Dims dims = this->dims();
    forChunks(count, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            out[i] = forwardOne(dims, m_geometry, m_valid, anglesDeg[i]);
        }
    });
}

void DeltaKinematics::inverse(const Position* positionsMm, IkResult* out, std::size_t count) const {
    const detail::Dims dims = this->dims();
    forChunks(count, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            out[i] = inverseOne(dims, m_geometry, m_valid, positionsMm[i]);
        }
    });
}

KinematicsStatus DeltaKinematics::robotPoints(const JointAngles& anglesDeg,
                                              RobotPoints* points) const {
    if (!m_valid) {
        return KinematicsStatus::InvalidGeometry;
    }
    if (!allFinite(anglesDeg)) {
        return KinematicsStatus::InvalidInput;
    }
    Position p;
    const KinematicsStatus s = detail::forwardKernel(
        dims(), anglesDeg[0] * kDegToRad, anglesDeg[1] * kDegToRad, anglesDeg[2] * kDegToRad, &p);
    if (s != KinematicsStatus::Ok && s != KinematicsStatus::AboveBase) {
        return s;
    }
    points->platform = p;
    for (int i = 0; i < 3; ++i) {
        const double t = anglesDeg[i] * kDegToRad;
        const auto k = static_cast<std::size_t>(i);
        points->shoulders[k] = rotateArm(i, 0.0, -m_basePivotMm, 0.0);
        points->knees[k] = rotateArm(i, 0.0, -m_basePivotMm - m_geometry.rf * std::cos(t),
                                     -m_geometry.rf * std::sin(t));
        points->wrists[k] = p + rotateArm(i, 0.0, -m_platformJointMm, 0.0);
    }
    return s;
}

JacobianResult DeltaKinematics::jacobian(const JointAngles& anglesDeg) const {
    JacobianResult r;
    RobotPoints pts;
    r.status = robotPoints(anglesDeg, &pts);
    if (r.status != KinematicsStatus::Ok) {
        return r;
    }
    for (int i = 0; i < 3; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const double t = anglesDeg[i] * kDegToRad;
        const Eigen::Vector3d forearm = pts.wrists[k] - pts.knees[k]; // = P − Cᵢ
        const Eigen::Vector3d kneeRate =
            rotateArm(i, 0.0, m_geometry.rf * std::sin(t), -m_geometry.rf * std::cos(t));
        r.a.row(i) = forearm.transpose();
        r.b[i] = forearm.dot(kneeRate);
    }
    const double det = r.a.determinant();
    const double scale = m_geometry.re * m_geometry.re * m_geometry.re;
    if (std::fabs(det) <= 1e-12 * scale) {
        r.status = KinematicsStatus::Singular;
        return r;
    }
    r.jacobian = r.a.inverse() * r.b.asDiagonal() * kDegToRad;
    return r;
}

JacobianResult DeltaKinematics::jacobianFor(const JointAngles& anglesDeg,
                                            const Eigen::Vector3d& rates) const {
    if (!allFinite(rates)) {
        return onlyStatus<JacobianResult>(KinematicsStatus::InvalidInput);
    }
    return jacobian(anglesDeg);
}

VelocityResult DeltaKinematics::cartesianVelocity(const JointAngles& anglesDeg,
                                                  const Eigen::Vector3d& jointRatesDegPerS) const {
    VelocityResult v;
    const JacobianResult j = jacobianFor(anglesDeg, jointRatesDegPerS);
    v.status = j.status;
    if (j.ok()) {
        v.velocity = j.jacobian * jointRatesDegPerS;
    }
    return v;
}

VelocityResult DeltaKinematics::jointVelocity(const JointAngles& anglesDeg,
                                              const Eigen::Vector3d& velocityMmPerS) const {
    VelocityResult v;
    const JacobianResult j = jacobianFor(anglesDeg, velocityMmPerS);
    if (j.status != KinematicsStatus::Ok && j.status != KinematicsStatus::Singular) {
        v.status = j.status;
        return v;
    }
    // θ̇ = B⁻¹·A·ẋ needs every bᵢ ≠ 0; A may be singular (the platform then moves freely, but
    // a given ẋ still has a unique θ̇).
    const double bScale = m_geometry.re * m_geometry.rf;
    const Eigen::Vector3d ax = j.a * velocityMmPerS;
    for (int i = 0; i < 3; ++i) {
        if (std::fabs(j.b[i]) <= 1e-9 * bScale) {
            v.status = KinematicsStatus::Singular;
            return v;
        }
        v.velocity[i] = ax[i] / j.b[i] * kRadToDeg;
    }
    v.status = KinematicsStatus::Ok;
    return v;
}

SingularityDistance DeltaKinematics::singularity(const JointAngles& anglesDeg) const {
    SingularityDistance s;
    const JacobianResult j = jacobian(anglesDeg);
    if (j.status != KinematicsStatus::Ok && j.status != KinematicsStatus::Singular) {
        s.status = j.status;
        return s;
    }
    // σ_min(U) = √λ_min(UᵀU) for the rows U of unit forearm directions.
    const Eigen::Matrix3d unit = j.a / m_geometry.re;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
    eigen.computeDirect(unit.transpose() * unit, Eigen::EigenvaluesOnly);
    s.direct = std::sqrt(std::max(0.0, eigen.eigenvalues()[0]));
    s.inverse = j.b.cwiseAbs().minCoeff() / (m_geometry.re * m_geometry.rf);
    s.measure = std::min(s.direct, s.inverse);
    s.status = KinematicsStatus::Ok;
    return s;
}

namespace {

std::string describeCommon(KinematicsStatus status, int joint, double value,
                           const DeltaGeometry& g) {
    switch (status) {
    case KinematicsStatus::Ok: return "ok";
    case KinematicsStatus::InvalidInput: return "input is not a finite number";
    case KinematicsStatus::InvalidGeometry:
        return "the robot geometry is invalid: " + validateGeometry(g).message;
    case KinematicsStatus::JointLimit: {
        const JointLimits& l = g.limits[static_cast<std::size_t>(std::clamp(joint, 1, 3) - 1)];
        char buffer[160];
        std::snprintf(buffer, sizeof buffer,
                      "joint %d at %.3f deg is outside its limits [%.3f, %.3f] deg", joint, value,
                      l.minDeg, l.maxDeg);
        return buffer;
    }
    default: return {};
    }
}

} // namespace

std::string DeltaKinematics::describe(const FkResult& r) const {
    char buffer[160];
    switch (r.status) {
    case KinematicsStatus::Unreachable:
        return "unreachable: the forearms cannot close on these angles (no real solution)";
    case KinematicsStatus::Singular: return "singular: the forearms meet in a single tangent point";
    case KinematicsStatus::AboveBase:
        std::snprintf(buffer, sizeof buffer,
                      "above base: the effector would be at z = %.3f mm (z must be < 0)",
                      r.position.z());
        return buffer;
    default: return describeCommon(r.status, r.joint, r.jointValue, m_geometry);
    }
}

std::string DeltaKinematics::describe(const IkResult& r) const {
    char buffer[160];
    switch (r.status) {
    case KinematicsStatus::Unreachable:
        std::snprintf(buffer, sizeof buffer,
                      "unreachable: the point is outside the workspace (arm %d cannot reach it)",
                      r.joint);
        return buffer;
    case KinematicsStatus::Singular:
        std::snprintf(buffer, sizeof buffer, "singular: arm %d would be fully stretched or folded",
                      r.joint);
        return buffer;
    case KinematicsStatus::AboveBase:
        return "above base: z must be < 0 (the effector hangs below the base)";
    default: return describeCommon(r.status, r.joint, r.jointValue, m_geometry);
    }
}

} // namespace deltalab::core
