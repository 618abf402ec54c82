#pragma once

/// The work cell's state (docs/design.md §5.4): where every part is and what became of it, the
/// suction gripper, the conveyor belt and its photo-eye, and what the effector would hit. The
/// layout is a core::CellScene and the parts' starting places RobotParameters::objects; the
/// RobotModel that owns a Cell calls it once per 1 ms step. Pure C++17, no Qt.
///
/// Rules (docs/user-guide.md, Lab 2):
/// - **Pick.** While the effector is on and holds nothing, the first part the sensor sees
///   (the effector centre within the part's radius horizontally and 0…sensor range above its
///   top) is held: suction lifts it to the cup (its top at the effector, its x, y offset from
///   the effector kept), and from then on it moves with the effector.
/// - **Release.** Turning the effector off lets the held part fall straight down, at once,
///   onto the highest thing under its centre: a part already there, a bin's floor, the belt,
///   the table, or the floor. Its centre decides where it is: inside a bin → placed in that bin;
///   on the belt → carried on; on the table (or a bin's rim) → dropped; else on the floor →
///   dropped.
/// - **Counters** say what the parts are now, not how often something happened: placed = parts
///   in a bin, dropped = parts released onto the table or the floor, missed = parts that fell
///   off the belt's end. Collisions count events.
/// - **Collisions.** The effector's suction cup (a disk of kCupRadiusMm at the effector) and a
///   held part are solid; so are the table, each bin's walls and floor, the belt and the
///   floor. penetration() says how deep a pose is in the deepest of them; the robot does not
///   let a step go deeper (RobotModel).
///
/// A Cell is a plain value owned by one thread; it has no locks.

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <deltalab/core/kinematics_types.h>
#include <deltalab/sim/robot_parameters.h>

namespace deltalab::sim {

/// What a part is doing (input registers of the cell block: docs/register-map.md).
enum class PartState : std::uint16_t {
    Absent = 0,  ///< not (yet) in the cell: a belt part that has not arrived
    Waiting = 1, ///< where the scene put it, untouched
    Held = 2,    ///< in the gripper
    Placed = 3,  ///< released into a bin
    Dropped = 4, ///< released onto the table (or a bin's rim)
    OnFloor = 5, ///< released off the table: on the floor
    OnBelt = 6,  ///< carried by the belt
    Missed = 7,  ///< fell off the belt's end
};

/// One part now: an upright cylinder.
struct Part {
    std::string name;
    core::Position top = core::Position::Zero(); ///< centre of its top surface [mm]
    double radiusMm = 20;                        ///< [mm]
    double heightMm = 20;                        ///< [mm]
    double massKg = 0.2;                         ///< [kg]
    PartState state = PartState::Waiting;
    int bin = -1;       ///< Placed: index into CellScene::bins
    double beltSMm = 0; ///< OnBelt: distance from the belt's start along it [mm]
};

using core::CollisionKind;

/// The cell's solids, as Cell keeps them (not part of its interface).
namespace detail {

/// A rectangle in the xy plane: [s0, s1] along `u` and [t0, t1] along u's left normal, from
/// `origin` [mm].
struct Footprint {
    Eigen::Vector2d origin = Eigen::Vector2d::Zero();
    Eigen::Vector2d u = Eigen::Vector2d::UnitX();
    double s0 = 0;
    double s1 = 0;
    double t0 = 0;
    double t1 = 0;

    static Footprint box(double xMin, double xMax, double yMin, double yMax) {
        Footprint f;
        f.s0 = xMin;
        f.s1 = xMax;
        f.t0 = yMin;
        f.t1 = yMax;
        return f;
    }

    Eigen::Vector2d local(const Eigen::Vector2d& p) const {
        const Eigen::Vector2d d = p - origin;
        return {d.dot(u), d.dot(Eigen::Vector2d(-u.y(), u.x()))};
    }

    bool contains(const Eigen::Vector2d& p) const {
        const Eigen::Vector2d l = local(p);
        return l.x() >= s0 && l.x() <= s1 && l.y() >= t0 && l.y() <= t1;
    }

    /// Distance from `p` to the rectangle, negative inside (minus the distance to its edge).
    double signedDistance(const Eigen::Vector2d& p) const {
        const Eigen::Vector2d l = local(p);
        const double dx = std::max({s0 - l.x(), 0.0, l.x() - s1});
        const double dy = std::max({t0 - l.y(), 0.0, l.y() - t1});
        if (dx > 0 || dy > 0) {
            return std::hypot(dx, dy);
        }
        return -std::min({l.x() - s0, s1 - l.x(), l.y() - t0, t1 - l.y()});
    }
};

/// A solid of the cell: a footprint extruded from zBottom to zTop [mm].
struct Obstacle {
    CollisionKind kind = CollisionKind::None;
    int bin = -1;
    Footprint footprint;
    double zBottom = -std::numeric_limits<double>::infinity();
    double zTop = 0;
};

} // namespace detail

/// The deepest penetration of a pose into the cell.
struct Contact {
    CollisionKind kind = CollisionKind::None;
    bool byPart = false;                           ///< the held part hit it, not the effector
    int bin = -1;                                  ///< BinWall, BinFloor: which bin
    double depthMm = 0;                            ///< how deep [mm]; 0 = no contact
    core::Position where = core::Position::Zero(); ///< lowest point of what hit [mm]

    bool hit() const { return depthMm > 0; }
    /// "effector hit the table at z = -300.4 mm", "held part hit the wall of bin 'bin' at
    /// z = -268.0 mm"; "" without a contact.
    std::string describe(const core::CellScene& scene) const;
};

class Cell {
public:
    /// Radius of the effector's suction cup, the part of the effector that meets things [mm].
    static constexpr double kCupRadiusMm = 8;

    /// The parts of `parameters.objects` waiting where they are, then the belt's parts (absent
    /// until they arrive).
    explicit Cell(const RobotParameters& parameters = {});

    /// Takes a new layout; the parts are reset when the layout or the parts' places differ.
    void setParameters(const RobotParameters& parameters);
    /// Every part back where the scene puts it, the belt empty, the counters 0.
    void reset();

    /// One step of `dtS` [s]: the belt (when `beltOutputOn`) moves its parts and lets the next
    /// one arrive, then the gripper picks or releases at `effector` [mm] and the held part
    /// follows it.
    void step(double dtS, const core::Position& effector, bool effectorOn, bool beltOutputOn);
    /// The gripper alone: picks (`effectorOn`, nothing held, a part in view) or releases
    /// (`!effectorOn`, a part held), and the held part goes to the effector [mm].
    void grip(const core::Position& effector, bool effectorOn);

    /// A part not held is within the sensor's view from `effector` [mm] (sensor range above
    /// its top), or the gripper holds one (its vacuum switch).
    bool sensorSees(const core::Position& effector) const;
    /// The photo-eye's beam is broken (false without a belt).
    bool photoEye() const;
    /// The deepest contact the effector and the held part would have at `effector` [mm].
    Contact penetration(const core::Position& effector) const;
    /// Counts a collision (RobotModel calls it when it stops the robot at one).
    void noteCollision(const Contact& contact);

    const std::vector<Part>& parts() const { return m_parts; }
    /// Index of the held part, -1 when none.
    int held() const { return m_held; }
    /// Mass the gripper carries [kg].
    double payloadKg() const;
    int placed() const;
    int dropped() const;
    int missed() const;
    int collisions() const { return m_collisions; }
    const Contact& lastCollision() const { return m_lastCollision; }
    const core::CellScene& scene() const { return m_scene; }

private:
    int partSeenFrom(const core::Position& effector) const;
    void moveBelt(double dtS);
    void release();

    core::CellScene m_scene;
    std::vector<detail::Obstacle> m_obstacles; ///< the solids of m_scene
    std::vector<TableObject> m_objects;
    double m_sensorRangeMm = 15;
    std::vector<Part> m_parts;
    int m_held = -1;
    core::Position m_heldOffset = core::Position::Zero(); ///< part top − effector [mm]
    std::uint64_t m_beltSteps = 0; ///< steps the belt has run since the reset
    int m_arrived = 0;             ///< belt parts that have arrived
    int m_collisions = 0;
    Contact m_lastCollision;
};

} // namespace deltalab::sim
