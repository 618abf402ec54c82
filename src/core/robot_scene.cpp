#include <algorithm>
#include <cmath>

#include <deltalab/core/robot_scene.h>
#include <deltalab/core/workspace.h>

namespace deltalab::core {

namespace {

/// Steps (of this size) when looking for the reachable part of the z axis [mm].
constexpr double kAxisScanStepMm = 1.0;
/// Bisection steps refining each outline ray's end between two grid samples.
constexpr int kRayBisections = 12;

} // namespace

RobotSceneBuilder::RobotSceneBuilder(const DeltaKinematics& kinematics,
                                     const RobotSceneOptions& options)
    : m_kinematics(kinematics)
    , m_options(options) {
    const DeltaGeometry& g = m_kinematics.geometry();
    m_rodSpacingMm = options.rodSpacingMm > 0 ? options.rodSpacingMm : 0.35 * g.e;
    m_motorLengthMm = options.motorLengthMm > 0 ? options.motorLengthMm : 0.14 * g.f;
}

RobotPose RobotSceneBuilder::pose(const JointAngles& anglesDeg) const {
    RobotPose pose;
    pose.anglesDeg = anglesDeg;
    RobotPoints pts;
    pose.status = m_kinematics.robotPoints(anglesDeg, &pts);
    if (!pose.drawable()) {
        return pose;
    }
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
    pose.effector = pts.platform;
    for (std::size_t k = 0; k < 3; ++k) {
        const Eigen::Vector3d& shoulder = pts.shoulders[k];
        // The shoulder is the midpoint of the base edge the motor sits on (at the in-radius
        // f/(2√3)); the corner opposite that edge is at twice that radius on the other side.
        // The effector triangle has the same orientation around its centre.
        pose.baseCorners[k] = -2.0 * shoulder;
        pose.effectorCorners[k] = pts.platform - 2.0 * (pts.wrists[k] - pts.platform);
        const Eigen::Vector3d axis = z.cross(shoulder).normalized(); // arm 1: +x
        pose.motorAxes[k] = axis;
        const Eigen::Vector3d halfMotor = 0.5 * m_motorLengthMm * axis;
        pose.motors[k] = {shoulder - halfMotor, shoulder + halfMotor};
        pose.upperArms[k] = {shoulder, pts.knees[k]};
        // The platform only translates, so two rods offset by the same vector along the motor
        // axis at both ends are parallel and as long as knee → wrist (re).
        const Eigen::Vector3d halfRod = 0.5 * m_rodSpacingMm * axis;
        pose.kneeBars[k] = {pts.knees[k] - halfRod, pts.knees[k] + halfRod};
        pose.rods[k][0] = {pts.knees[k] - halfRod, pts.wrists[k] - halfRod};
        pose.rods[k][1] = {pts.knees[k] + halfRod, pts.wrists[k] + halfRod};
    }
    return pose;
}

RobotScene RobotSceneBuilder::scene(const JointAngles& actualDeg,
                                    const std::optional<JointAngles>& targetDeg) const {
    RobotScene s;
    s.actual = pose(actualDeg);
    if (targetDeg && targetDeg->allFinite() &&
        (!actualDeg.allFinite() ||
         (*targetDeg - actualDeg).cwiseAbs().maxCoeff() > m_options.ghostThresholdDeg)) {
        RobotPose ghost = pose(*targetDeg);
        if (ghost.drawable()) {
            s.ghost = std::move(ghost);
        }
    }
    return s;
}

namespace {

using Face = CellFace::Kind;

/// The four vertical faces of a box's edge between z0 and z1 [mm].
void addSides(std::vector<CellFace>* faces, Face kind, int bin, double x0, double x1, double y0,
              double y1, double z0, double z1) {
    const Eigen::Vector2d c[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    for (int k = 0; k < 4; ++k) {
        const Eigen::Vector2d& a = c[k];
        const Eigen::Vector2d& b = c[(k + 1) % 4];
        faces->push_back(
            {kind,
             bin,
             {{a.x(), a.y(), z0}, {b.x(), b.y(), z0}, {b.x(), b.y(), z1}, {a.x(), a.y(), z1}}});
    }
}

} // namespace

CellView cellView(const CellScene& scene, const CellLiveState& live) {
    CellView view;
    const CellTable& t = scene.table;
    if (t.present) {
        addSides(&view.faces, Face::TableSide, -1, t.xMinMm, t.xMaxMm, t.yMinMm, t.yMaxMm,
                 t.topZMm - kCellTableEdgeMm, t.topZMm);
        view.faces.push_back({Face::TableTop,
                              -1,
                              {{t.xMinMm, t.yMinMm, t.topZMm},
                               {t.xMaxMm, t.yMinMm, t.topZMm},
                               {t.xMaxMm, t.yMaxMm, t.topZMm},
                               {t.xMinMm, t.yMaxMm, t.topZMm}}});
    }
    const CellBelt& belt = scene.belt;
    const Eigen::Vector3d start(belt.startXMm, belt.startYMm, belt.topZMm);
    const Eigen::Vector3d end(belt.endXMm, belt.endYMm, belt.topZMm);
    const double length = (end - start).norm();
    if (belt.present && length > 0) {
        const Eigen::Vector3d u = (end - start) / length;
        const Eigen::Vector3d across = 0.5 * belt.widthMm * Eigen::Vector3d(-u.y(), u.x(), 0);
        view.faces.push_back(
            {Face::Belt, -1, {start - across, end - across, end + across, start + across}});
        // Bands a third of the pitch wide, where the belt's run has carried them.
        const double band = kBeltStripePitchMm / 3.0;
        double s = std::fmod(live.beltTravelMm, kBeltStripePitchMm);
        if (s < 0) {
            s += kBeltStripePitchMm;
        }
        const Eigen::Vector3d lift(0, 0, 0.2);
        for (; s < length; s += kBeltStripePitchMm) {
            const Eigen::Vector3d a = start + s * u + lift;
            const Eigen::Vector3d b = start + std::min(s + band, length) * u + lift;
            view.faces.push_back(
                {Face::BeltStripe, -1, {a - across, b - across, b + across, a + across}});
        }
        const Eigen::Vector3d eye = start + std::clamp(belt.eyeAtMm, 0.0, length) * u +
                                    Eigen::Vector3d(0, 0, 0.5 * belt.partHeightMm);
        view.photoEyeBeam = Segment3{eye - 1.2 * across, eye + 1.2 * across};
        view.photoEyeLit = live.photoEyeLit;
    }
    for (std::size_t i = 0; i < scene.bins.size(); ++i) {
        const CellBin& b = scene.bins[i];
        const double hx = 0.5 * b.widthMm + 0.5 * b.wallMm;
        const double hy = 0.5 * b.depthMm + 0.5 * b.wallMm;
        const int bin = static_cast<int>(i);
        view.faces.push_back({Face::BinFloor,
                              bin,
                              {{b.xMm - hx, b.yMm - hy, b.floorZMm},
                               {b.xMm + hx, b.yMm - hy, b.floorZMm},
                               {b.xMm + hx, b.yMm + hy, b.floorZMm},
                               {b.xMm - hx, b.yMm + hy, b.floorZMm}}});
        addSides(&view.faces, Face::BinWall, bin, b.xMm - hx, b.xMm + hx, b.yMm - hy, b.yMm + hy,
                 b.floorZMm, b.rimZMm);
    }
    view.parts = live.parts;
    view.collision = live.collision;
    return view;
}

std::vector<WorkspaceOutline> workspaceOutlines(const DeltaKinematics& kinematics, int sliceCount,
                                                double cellMm, int rays) {
    std::vector<WorkspaceOutline> out;
    if (!kinematics.valid() || sliceCount <= 0 || !(cellMm > 0) || rays < 3) {
        return out;
    }
    const DeltaGeometry& g = kinematics.geometry();
    auto reachable = [&](double x, double y, double z) {
        return kinematics.inverse(Position(x, y, z)).ok();
    };
    // The longest run of the z axis inside the workspace: the slices are star-shaped around it.
    const double zLowest = -(g.rf + g.re) - 1.0;
    double bestTop = 0, bestBottom = 0, runTop = 0;
    bool inRun = false;
    for (double z = -kAxisScanStepMm; z >= zLowest; z -= kAxisScanStepMm) {
        const bool ok = reachable(0, 0, z);
        if (ok && !inRun) {
            runTop = z;
            inRun = true;
        }
        if (inRun && (!ok || z - kAxisScanStepMm < zLowest)) {
            const double runBottom = ok ? z : z + kAxisScanStepMm;
            if (runTop - runBottom > bestTop - bestBottom) {
                bestTop = runTop;
                bestBottom = runBottom;
            }
            inRun = false;
        }
    }
    if (!(bestTop - bestBottom > 0)) {
        return out;
    }
    for (int i = 0; i < sliceCount; ++i) {
        const double zMm = bestTop + (bestBottom - bestTop) * (i + 0.5) / sliceCount;
        const WorkspaceSlice slice = sliceWorkspace(kinematics, zMm, cellMm);
        if (slice.columns <= 0) {
            continue;
        }
        auto onGrid = [&](double x, double y) {
            const long col = std::lround((x - slice.x0Mm) / cellMm);
            const long row = std::lround((y - slice.y0Mm) / cellMm);
            if (col < 0 || row < 0 || col >= slice.columns || row >= slice.rows) {
                return false;
            }
            return slice.at(static_cast<int>(col), static_cast<int>(row));
        };
        WorkspaceOutline outline;
        outline.zMm = zMm;
        outline.polygon.reserve(static_cast<std::size_t>(rays));
        const double step = 0.5 * cellMm;
        const double maxR = 0.5 * slice.columns * cellMm;
        for (int k = 0; k < rays; ++k) {
            const double phi = 2.0 * M_PI * k / rays;
            const double c = std::cos(phi), s = std::sin(phi);
            // Walk the grid out to the first unreachable cell…
            double r = 0;
            while (r + step < maxR && onGrid((r + step) * c, (r + step) * s)) {
                r += step;
            }
            // …then find the edge with the kinematics itself: the grid only says which cell
            // centre is reachable, so step on to the first unreachable point of the ray and
            // bisect between it and the last reachable one.
            double lo = reachable(r * c, r * s, zMm) ? r : 0.0;
            double hi = lo + 0.25 * step;
            while (hi < maxR && reachable(hi * c, hi * s, zMm)) {
                lo = hi;
                hi += 0.25 * step;
            }
            for (int b = 0; b < kRayBisections; ++b) {
                const double mid = 0.5 * (lo + hi);
                (reachable(mid * c, mid * s, zMm) ? lo : hi) = mid;
            }
            outline.polygon.emplace_back(lo * c, lo * s, zMm);
        }
        out.push_back(std::move(outline));
    }
    return out;
}

} // namespace deltalab::core
