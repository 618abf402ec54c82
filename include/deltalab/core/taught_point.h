#pragma once

/// One taught point of the Position table (docs/design.md §6): a label, three motor angles and
/// three joint speed limits. The angles are the truth; x, y, z are derived from them through
/// forward kinematics whenever they are shown (PointList::check) and are never stored, so a change
/// of geometry cannot leave a stale position behind.

#include <string>

#include <Eigen/Core>

#include <deltalab/core/kinematics_types.h>

namespace deltalab::core {

struct TaughtPoint {
    /// What the table shows in its first column: "P[3]" for a taught point, or a name such as
    /// "Perch". Any text without a line break (the CSV writer quotes commas and quotes).
    /// Programs address points by row, not by label (docs/design.md §7: P[n] is row n).
    std::string label;
    /// Motor angles θ1..θ3. [deg]
    JointAngles anglesDeg = JointAngles::Zero();
    /// Joint speed limits v1..v3 for the move to this point, ≥ 0; 0 = robot default. [deg/s]
    Eigen::Vector3d speedsDegPerS = Eigen::Vector3d::Zero();

    bool operator==(const TaughtPoint& o) const {
        return label == o.label && anglesDeg == o.anglesDeg && speedsDegPerS == o.speedsDegPerS;
    }
    bool operator!=(const TaughtPoint& o) const { return !(*this == o); }
};

} // namespace deltalab::core
