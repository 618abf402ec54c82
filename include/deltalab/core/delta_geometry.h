#pragma once

/// The dimensions and joint limits of a delta robot, and their validation.
///
/// Convention (docs/design.md §3, mzavatsky 2009 / R. L. Williams II): origin at the centre of the
/// base triangle, z up, the effector below the base (z < 0). In Williams' notation
/// f = sB, e = 2·sP, rf = L, re = l.

#include <array>
#include <string>

namespace deltalab::core {

/// Travel of one motor. [deg]; θ = 0 is a horizontal upper arm, positive swings it down.
struct JointLimits {
    double minDeg = -20.0; ///< [deg]
    double maxDeg = 89.0;  ///< [deg]

    bool contains(double angleDeg) const { return angleDeg >= minDeg && angleDeg <= maxDeg; }
};

/// Why a geometry cannot be used.
enum class GeometryError {
    None,
    NonFinite,   ///< a dimension or limit is NaN or infinite
    NonPositive, ///< a length is zero or negative
    BadLimits,   ///< min ≥ max, or a limit outside −180…180°
    NoWorkspace, ///< the arms cannot close on any pose inside the limits
};

/// The outcome of validateGeometry(): `ok()` or an error with a sentence saying what is wrong.
struct GeometryCheck {
    GeometryError error = GeometryError::None;
    std::string message;

    bool ok() const { return error == GeometryError::None; }
};

/// Dimensions [mm] and joint limits [deg] of a three-arm delta robot.
struct DeltaGeometry {
    double f = 457.0;                    ///< side of the base (fixed) triangle [mm]
    double e = 115.0;                    ///< side of the effector triangle [mm]
    double rf = 112.0;                   ///< upper-arm length [mm]
    double re = 232.0;                   ///< forearm (parallelogram) length [mm]
    std::array<JointLimits, 3> limits{}; ///< per joint [deg]

    /// The original lab robot: f 457, e 115, rf 112, re 232 mm, −20…89° on every joint.
    static DeltaGeometry labRobot() { return {}; }

    /// Same limits on all three joints.
    void setAllLimits(JointLimits l) { limits = {l, l, l}; }

    bool operator==(const DeltaGeometry& o) const;
    bool operator!=(const DeltaGeometry& o) const { return !(*this == o); }
};

/// Checks dimensions and limits; the message names the offending value.
GeometryCheck validateGeometry(const DeltaGeometry& geometry);

} // namespace deltalab::core
