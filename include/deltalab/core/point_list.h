#pragma once

/// The Position table as a plain value (docs/design.md §1, §6): an ordered list of TaughtPoint with
/// the edits the Position window offers, and the check of every row against a robot.
///
/// Rows are 0-based in this API; what people see (and what a program's P[n] means when it has
/// no /POS section, docs/design.md §7) is row n = index n − 1. Labels are names only: moving a row
/// does not renumber them.
///
/// A PointList is a value: copy it to hand a snapshot to a replay while the table is edited.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <deltalab/core/delta_kinematics.h>
#include <deltalab/core/kinematics_types.h>
#include <deltalab/core/taught_point.h>

namespace deltalab::core {

/// What is wrong with one row, if anything.
enum class PointIssue {
    None,
    Kinematics, ///< the angles are not a usable pose: see PointCheck::fk.status (limits, reach…)
    BadSpeed,   ///< a speed limit is negative or not finite
    BadLabel,   ///< the label holds a line break (a CSV row cannot hold it)
};

/// The outcome of checking one row against a DeltaKinematics.
struct PointCheck {
    std::size_t row = 0; ///< 0-based
    PointIssue issue = PointIssue::None;
    /// Forward kinematics of the row's angles: the x, y, z [mm] to display when fk.ok(), else
    /// why not (InvalidInput for NaN/Inf, JointLimit, Unreachable, Singular, AboveBase…).
    FkResult fk;
    /// One sentence for a failed check, e.g. "joint 2 at 95.000 deg is outside its limits
    /// [-20.000, 89.000] deg"; empty when ok().
    std::string message;

    bool ok() const { return issue == PointIssue::None; }
};

class PointList {
public:
    PointList() = default;
    explicit PointList(std::vector<TaughtPoint> points)
        : m_points(std::move(points)) {}

    std::size_t size() const { return m_points.size(); }
    bool empty() const { return m_points.empty(); }
    const std::vector<TaughtPoint>& points() const { return m_points; }
    /// Row `index`; precondition: index < size().
    const TaughtPoint& operator[](std::size_t index) const { return m_points[index]; }
    /// Row `index`, or nullptr when out of range.
    const TaughtPoint* at(std::size_t index) const {
        return index < m_points.size() ? &m_points[index] : nullptr;
    }

    // Edits. Each returns false and changes nothing when an index is out of range.

    /// Appends a row.
    void add(TaughtPoint point) { m_points.push_back(std::move(point)); }
    /// Inserts before row `index`; index == size() appends.
    bool insert(std::size_t index, TaughtPoint point);
    bool remove(std::size_t index);
    /// Swaps row `index` with the one above it; false for row 0.
    bool moveUp(std::size_t index);
    /// Swaps row `index` with the one below it; false for the last row.
    bool moveDown(std::size_t index);
    /// Replaces the whole row.
    bool replace(std::size_t index, TaughtPoint point);
    /// Touch-up: the row takes new angles [deg] (usually the robot's current pose) and keeps its
    /// label and speeds.
    bool touchUp(std::size_t index, const JointAngles& anglesDeg);
    void clear() { m_points.clear(); }

    /// Label for a newly taught point: "P[k]" with k one more than both the row count and the
    /// largest k of any "P[k]" label already present, so it never repeats a label.
    std::string nextLabel() const;

    /// Checks one point: label, finite non-negative speeds, and the angles through forward
    /// kinematics (joint limits, reachability). `row` is copied into the result.
    static PointCheck checkPoint(const TaughtPoint& point, const DeltaKinematics& kinematics,
                                 std::size_t row = 0);
    /// One PointCheck per row, in row order (also the x, y, z to display).
    std::vector<PointCheck> check(const DeltaKinematics& kinematics) const;
    /// The first failing row's check, or nullopt when every row is usable.
    std::optional<PointCheck> firstProblem(const DeltaKinematics& kinematics) const;

    bool operator==(const PointList& o) const { return m_points == o.m_points; }
    bool operator!=(const PointList& o) const { return !(*this == o); }

private:
    std::vector<TaughtPoint> m_points;
};

} // namespace deltalab::core
