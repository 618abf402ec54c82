#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <tuple>

#include <deltalab/sim/cell.h>

namespace deltalab::sim {

using detail::Footprint;
using detail::Obstacle;

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kEpsilonMm = 1e-6;
/// How tall the suction cup is, as far as a wall it passes is concerned [mm].
constexpr double kCupHeightMm = 30;

std::size_t idx(int i) {
    return static_cast<std::size_t>(i);
}

/// Something that moves with the effector: a vertical disk column.
struct Body {
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    double radius = 0;
    double zLow = 0;
    double zHigh = 0;
};

Footprint beltFootprint(const core::CellBelt& b) {
    Footprint f;
    f.origin = {b.startXMm, b.startYMm};
    const Eigen::Vector2d line(b.endXMm - b.startXMm, b.endYMm - b.startYMm);
    f.u = line.normalized();
    f.s0 = 0;
    f.s1 = line.norm();
    f.t0 = -0.5 * b.widthMm;
    f.t1 = 0.5 * b.widthMm;
    return f;
}

Footprint binInside(const core::CellBin& b) {
    return Footprint::box(b.xMm - 0.5 * b.widthMm, b.xMm + 0.5 * b.widthMm, b.yMm - 0.5 * b.depthMm,
                          b.yMm + 0.5 * b.depthMm);
}

std::vector<Obstacle> obstaclesOf(const core::CellScene& s) {
    std::vector<Obstacle> out;
    Obstacle floor;
    floor.kind = CollisionKind::Floor;
    floor.footprint = Footprint::box(-kInfinity, kInfinity, -kInfinity, kInfinity);
    floor.zTop = s.floorZMm;
    out.push_back(floor);
    if (s.table.present) {
        Obstacle t;
        t.kind = CollisionKind::Table;
        t.footprint =
            Footprint::box(s.table.xMinMm, s.table.xMaxMm, s.table.yMinMm, s.table.yMaxMm);
        t.zTop = s.table.topZMm;
        out.push_back(t);
    }
    for (std::size_t i = 0; i < s.bins.size(); ++i) {
        const core::CellBin& b = s.bins[i];
        const double x0 = b.xMm - 0.5 * b.widthMm;
        const double x1 = b.xMm + 0.5 * b.widthMm;
        const double y0 = b.yMm - 0.5 * b.depthMm;
        const double y1 = b.yMm + 0.5 * b.depthMm;
        const double w = b.wallMm;
        Obstacle bottom;
        bottom.kind = CollisionKind::BinFloor;
        bottom.bin = static_cast<int>(i);
        bottom.footprint = binInside(b);
        bottom.zTop = b.floorZMm;
        out.push_back(bottom);
        const Footprint walls[] = {
            Footprint::box(x0 - w, x0, y0 - w, y1 + w), Footprint::box(x1, x1 + w, y0 - w, y1 + w),
            Footprint::box(x0, x1, y0 - w, y0), Footprint::box(x0, x1, y1, y1 + w)};
        for (const Footprint& f : walls) {
            Obstacle wall;
            wall.kind = CollisionKind::BinWall;
            wall.bin = static_cast<int>(i);
            wall.footprint = f;
            wall.zTop = b.rimZMm;
            out.push_back(wall);
        }
    }
    if (s.belt.present) {
        Obstacle belt;
        belt.kind = CollisionKind::Belt;
        belt.footprint = beltFootprint(s.belt);
        belt.zTop = s.belt.topZMm;
        out.push_back(belt);
    }
    return out;
}

/// How deep `body` is in `o` [mm]: the lesser of the horizontal and the vertical overlap; ≤ 0
/// when they do not touch.
double depthIn(const Body& body, const Obstacle& o) {
    const double horizontal = body.radius - o.footprint.signedDistance(body.centre);
    const double vertical = std::min(o.zTop - body.zLow, body.zHigh - o.zBottom);
    return std::min(horizontal, vertical);
}

Eigen::Vector2d xy(const core::Position& p) {
    return {p.x(), p.y()};
}

bool sameLayout(const RobotParameters& a, const core::CellScene& scene,
                const std::vector<TableObject>& objects) {
    auto object = [](const TableObject& o) {
        return std::tie(o.name, o.x, o.y, o.z, o.radius, o.height, o.massKg);
    };
    auto bin = [](const core::CellBin& b) {
        return std::tie(b.name, b.xMm, b.yMm, b.widthMm, b.depthMm, b.floorZMm, b.rimZMm, b.wallMm);
    };
    auto table = [](const core::CellTable& t) {
        return std::tie(t.present, t.xMinMm, t.xMaxMm, t.yMinMm, t.yMaxMm, t.topZMm);
    };
    auto belt = [](const core::CellBelt& b) {
        return std::tie(b.present, b.startXMm, b.startYMm, b.endXMm, b.endYMm, b.widthMm, b.topZMm,
                        b.speedMmPerS, b.runOutput, b.partIntervalS, b.partCount, b.partRadiusMm,
                        b.partHeightMm, b.partMassKg, b.eyeAtMm, b.eyeInput);
    };
    const core::CellScene& s = a.scene;
    return s.floorZMm == scene.floorZMm && table(s.table) == table(scene.table) &&
           belt(s.belt) == belt(scene.belt) &&
           std::equal(
               s.bins.begin(), s.bins.end(), scene.bins.begin(), scene.bins.end(),
               [&](const core::CellBin& x, const core::CellBin& y) { return bin(x) == bin(y); }) &&
           std::equal(
               a.objects.begin(), a.objects.end(), objects.begin(), objects.end(),
               [&](const TableObject& x, const TableObject& y) { return object(x) == object(y); });
}

} // namespace

std::string Contact::describe(const core::CellScene& scene) const {
    if (!hit()) {
        return {};
    }
    const std::string binName = bin >= 0 && idx(bin) < scene.bins.size()
                                    ? "bin '" + scene.bins[idx(bin)].name + "'"
                                    : std::string();
    return core::describeCollision(kind, byPart, where.z(), binName);
}

Cell::Cell(const RobotParameters& parameters)
    : m_scene(parameters.scene)
    , m_obstacles(obstaclesOf(parameters.scene))
    , m_objects(parameters.objects)
    , m_sensorRangeMm(parameters.sensorRangeMm) {
    reset();
}

void Cell::setParameters(const RobotParameters& parameters) {
    m_sensorRangeMm = parameters.sensorRangeMm;
    if (sameLayout(parameters, m_scene, m_objects)) {
        return;
    }
    m_scene = parameters.scene;
    m_objects = parameters.objects;
    m_obstacles = obstaclesOf(m_scene);
    reset();
}

void Cell::reset() {
    m_parts.clear();
    for (const TableObject& o : m_objects) {
        Part p;
        p.name = o.name;
        p.top = core::Position(o.x, o.y, o.z);
        p.radiusMm = o.radius;
        p.heightMm = o.height;
        p.massKg = o.massKg;
        m_parts.push_back(p);
    }
    const core::CellBelt& b = m_scene.belt;
    if (b.present) {
        for (int i = 0; i < b.partCount; ++i) {
            Part p;
            p.name = "belt part " + std::to_string(i + 1);
            p.radiusMm = b.partRadiusMm;
            p.heightMm = b.partHeightMm;
            p.massKg = b.partMassKg;
            p.state = PartState::Absent;
            m_parts.push_back(p);
        }
    }
    m_held = -1;
    m_heldOffset = core::Position::Zero();
    m_beltSteps = 0;
    m_arrived = 0;
    m_collisions = 0;
    m_lastCollision = Contact{};
}

void Cell::step(double dtS, const core::Position& effector, bool effectorOn, bool beltOutputOn) {
    if (m_scene.belt.present && beltOutputOn) {
        moveBelt(dtS);
    }
    grip(effector, effectorOn);
}

void Cell::grip(const core::Position& effector, bool effectorOn) {
    if (m_held >= 0 && !effectorOn) {
        release();
    } else if (m_held < 0 && effectorOn) {
        m_held = partSeenFrom(effector);
        if (m_held >= 0) {
            Part& p = m_parts[idx(m_held)];
            p.state = PartState::Held;
            p.bin = -1;
            // Suction lifts it to the cup; where it sits across the cup stays.
            m_heldOffset = core::Position(p.top.x() - effector.x(), p.top.y() - effector.y(), 0);
        }
    }
    if (m_held >= 0) {
        m_parts[idx(m_held)].top = effector + m_heldOffset;
    }
}

void Cell::moveBelt(double dtS) {
    const core::CellBelt& b = m_scene.belt;
    const Footprint f = beltFootprint(b);
    const Eigen::Vector2d start(b.startXMm, b.startYMm);
    const double runS = static_cast<double>(m_beltSteps) * dtS;
    if (m_arrived < b.partCount && runS + 1e-9 >= m_arrived * b.partIntervalS) {
        Part& p = m_parts[m_objects.size() + idx(m_arrived)];
        p.state = PartState::OnBelt;
        p.beltSMm = 0;
        p.top = core::Position(start.x(), start.y(), b.topZMm + p.heightMm);
        ++m_arrived;
    }
    ++m_beltSteps;
    for (Part& p : m_parts) {
        if (p.state != PartState::OnBelt) {
            continue;
        }
        p.beltSMm += b.speedMmPerS * dtS;
        const Eigen::Vector2d across = f.local(xy(p.top));
        const Eigen::Vector2d at =
            start + f.u * p.beltSMm + Eigen::Vector2d(-f.u.y(), f.u.x()) * across.y();
        p.top.x() = at.x();
        p.top.y() = at.y();
        if (p.beltSMm > f.s1) {
            // Off the end: it falls to the floor just past it.
            const Eigen::Vector2d past = at + f.u * p.radiusMm;
            p.top = core::Position(past.x(), past.y(), m_scene.floorZMm + p.heightMm);
            p.state = PartState::Missed;
        }
    }
}

void Cell::release() {
    Part& part = m_parts[idx(m_held)];
    const int self = m_held;
    m_held = -1;
    const Eigen::Vector2d c = xy(part.top);
    const double bottom = part.top.z() - part.heightMm;
    // The highest surface under the centre, no higher than the part's bottom.
    double landZ = m_scene.floorZMm;
    PartState state = PartState::OnFloor;
    int bin = -1;
    auto consider = [&](double z, PartState s, int b) {
        if (z <= bottom + kEpsilonMm && z > landZ) {
            landZ = z;
            state = s;
            bin = b;
        }
    };
    for (std::size_t i = 0; i < m_scene.bins.size(); ++i) {
        const core::CellBin& b = m_scene.bins[i];
        const Footprint inside = binInside(b);
        if (inside.contains(c)) {
            consider(b.floorZMm, PartState::Placed, static_cast<int>(i));
        } else if (inside.signedDistance(c) <= b.wallMm) {
            consider(b.rimZMm, PartState::Dropped, -1); // balanced on the rim
        }
    }
    // A bin standing on the table: its floor, at the table's height, wins (considered first).
    const core::CellTable& t = m_scene.table;
    if (t.present && Footprint::box(t.xMinMm, t.xMaxMm, t.yMinMm, t.yMaxMm).contains(c)) {
        consider(t.topZMm, PartState::Dropped, -1);
    }
    if (m_scene.belt.present && beltFootprint(m_scene.belt).contains(c)) {
        consider(m_scene.belt.topZMm, PartState::OnBelt, -1);
    }
    for (std::size_t i = 0; i < m_parts.size(); ++i) {
        const Part& other = m_parts[i];
        if (static_cast<int>(i) == self || other.state == PartState::Absent ||
            (xy(other.top) - c).norm() > other.radiusMm) {
            continue;
        }
        // On top of another part: it is where that part is.
        const PartState s = other.state == PartState::Waiting ? PartState::Dropped : other.state;
        consider(other.top.z(), s, other.bin);
    }
    part.top.z() = landZ + part.heightMm;
    part.state = state;
    part.bin = bin;
    if (state == PartState::OnBelt) {
        part.beltSMm = beltFootprint(m_scene.belt).local(c).x();
    }
}

int Cell::partSeenFrom(const core::Position& effector) const {
    for (std::size_t i = 0; i < m_parts.size(); ++i) {
        const Part& p = m_parts[i];
        if (p.state == PartState::Absent || p.state == PartState::Held) {
            continue;
        }
        const double above = effector.z() - p.top.z();
        if ((xy(effector) - xy(p.top)).squaredNorm() <= p.radiusMm * p.radiusMm && above >= 0 &&
            above <= m_sensorRangeMm) {
            return static_cast<int>(i);
        }
    }
    return -1;
}

bool Cell::sensorSees(const core::Position& effector) const {
    return m_held >= 0 || partSeenFrom(effector) >= 0;
}

bool Cell::photoEye() const {
    if (!m_scene.belt.present) {
        return false;
    }
    for (const Part& p : m_parts) {
        if (p.state == PartState::OnBelt &&
            std::abs(p.beltSMm - m_scene.belt.eyeAtMm) <= p.radiusMm) {
            return true;
        }
    }
    return false;
}

Contact Cell::penetration(const core::Position& effector) const {
    std::array<Body, 2> bodies;
    std::size_t count = 1;
    Body& cup = bodies[0];
    cup.centre = xy(effector);
    cup.radius = kCupRadiusMm;
    cup.zLow = effector.z();
    cup.zHigh = effector.z() + kCupHeightMm;
    if (m_held >= 0) {
        const Part& p = m_parts[idx(m_held)];
        const core::Position top = effector + m_heldOffset;
        Body& part = bodies[count++];
        part.centre = xy(top);
        part.radius = p.radiusMm;
        part.zLow = top.z() - p.heightMm;
        part.zHigh = top.z();
    }
    Contact deepest;
    for (const Obstacle& o : m_obstacles) {
        for (std::size_t b = 0; b < count; ++b) {
            const double depth = depthIn(bodies[b], o);
            if (depth > deepest.depthMm) {
                deepest.kind = o.kind;
                deepest.bin = o.bin;
                deepest.byPart = b == 1;
                deepest.depthMm = depth;
                deepest.where =
                    core::Position(bodies[b].centre.x(), bodies[b].centre.y(), bodies[b].zLow);
            }
        }
    }
    return deepest;
}

void Cell::noteCollision(const Contact& contact) {
    ++m_collisions;
    m_lastCollision = contact;
}

double Cell::payloadKg() const {
    return m_held >= 0 ? m_parts[idx(m_held)].massKg : 0.0;
}

int Cell::placed() const {
    return static_cast<int>(std::count_if(m_parts.begin(), m_parts.end(), [](const Part& p) {
        return p.state == PartState::Placed;
    }));
}

int Cell::dropped() const {
    return static_cast<int>(std::count_if(m_parts.begin(), m_parts.end(), [](const Part& p) {
        return p.state == PartState::Dropped || p.state == PartState::OnFloor;
    }));
}

int Cell::missed() const {
    return static_cast<int>(std::count_if(m_parts.begin(), m_parts.end(), [](const Part& p) {
        return p.state == PartState::Missed;
    }));
}

} // namespace deltalab::sim
