#include <algorithm>
#include <cmath>
#include <utility>

#include <QLinearGradient>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <deltalab/app/robot_view.h>

#include "background_task.h"

namespace deltalab::app {

namespace {

/// Wheel zoom: distance factor per 1/8° of wheel rotation (one notch = 120 → ×0.89).
constexpr double kZoomPerWheelUnit = 0.999;
/// The trail is drawn in this many bands, older ones more transparent.
constexpr int kTrailBands = 8;

const QColor kBackgroundTop(0xf7, 0xf9, 0xfc);
const QColor kBackgroundBottom(0xd9, 0xdf, 0xe7);
const QColor kGrid(0xb4, 0xbd, 0xc9);
const QColor kBase(0x4f, 0x5d, 0x73);
const QColor kMotor(0x2e, 0x34, 0x3d);
const QColor kUpperArm(0xe0, 0x7a, 0x2f);
const QColor kRod(0x9a, 0xa6, 0xb4);
const QColor kJoint(0x3b, 0x42, 0x4c);
const QColor kEffectorOff(0x8a, 0x96, 0xa3);
const QColor kEffectorOn(0x2e, 0xb8, 0x5c);
const QColor kGhost(0x2f, 0x6f, 0xeb);
const QColor kTrail(0xb0, 0x3c, 0xc8);
const QColor kEnvelope(0x16, 0x8f, 0x86);
const QColor kObject(0xd9, 0xa4, 0x41);
const QColor kSensed(0xe0, 0x3a, 0x3a);
const QColor kText(0x23, 0x2a, 0x33);
const QColor kTableTop(0xc9, 0xa8, 0x7c);
const QColor kTableSide(0x9c, 0x7b, 0x52);
const QColor kBin(0x3f, 0x7f, 0xbf);
const QColor kBelt(0x3a, 0x3f, 0x46);
const QColor kBeltStripe(0x6b, 0x72, 0x7c);
const QColor kEyeLit(0xff, 0x30, 0x30);
const QColor kEyeDark(0x9a, 0x5a, 0x5a);
const QColor kCollision(0xd0, 0x10, 0x10);

/// Projects base-frame points [mm] for one viewport and converts lengths at a depth to pixels.
class Projector {
public:
    Projector(const core::OrbitCamera& camera, const QSize& size)
        : m_camera(camera)
        , m_w(size.width())
        , m_h(size.height())
        , m_ppm(camera.pixelsPerMm(m_w, m_h)) {}

    core::ScreenPoint operator()(const Eigen::Vector3d& p) const {
        return m_camera.project(p, m_w, m_h);
    }
    /// Pixels spanned by `mm` at `depth` [mm], at least 1.
    double px(double mm, double depth) const {
        const double scale = m_camera.projection() == core::Projection::Perspective
                                 ? m_ppm * m_camera.distanceMm() / std::max(depth, 1.0)
                                 : m_ppm;
        return std::clamp(mm * scale, 1.0, 200.0);
    }

private:
    const core::OrbitCamera& m_camera;
    int m_w;
    int m_h;
    double m_ppm;
};

QPointF toPoint(const core::ScreenPoint& s) {
    return {s.x, s.y};
}

/// One thing to paint, sorted back to front on its depth.
struct Part {
    enum class Kind { Tube, Line, Polygon, Disc };
    Kind kind = Kind::Line;
    double depth = 0;
    QPolygonF points;
    QColor colour;
    QColor edge;
    double widthPx = 1; ///< tube/line width; disc radius
};

/// Convex hull (Andrew's monotone chain), counter-clockwise on screen.
QPolygonF convexHull(std::vector<QPointF> p) {
    std::sort(p.begin(), p.end(), [](const QPointF& a, const QPointF& b) {
        return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
    });
    auto cross = [](const QPointF& o, const QPointF& a, const QPointF& b) {
        return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
    };
    std::vector<QPointF> h(2 * p.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) {
            --k;
        }
        h[k++] = p[i];
    }
    for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
        while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) {
            --k;
        }
        h[k++] = p[i - 1];
    }
    h.resize(k > 0 ? k - 1 : 0);
    return QPolygonF(QVector<QPointF>(h.begin(), h.end()));
}

/// Collects the parts of one pose (and the static scenery) for the painter's algorithm.
class PartList {
public:
    explicit PartList(const Projector& project)
        : m_project(project) {}

    void tube(const core::Segment3& s, double diameterMm, const QColor& colour) {
        segment(Part::Kind::Tube, s.a, s.b, diameterMm, colour);
    }
    void line(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double widthMm,
              const QColor& colour) {
        segment(Part::Kind::Line, a, b, widthMm, colour);
    }
    void polygon(const std::vector<Eigen::Vector3d>& corners, const QColor& fill,
                 const QColor& edge) {
        Part part;
        part.kind = Part::Kind::Polygon;
        part.colour = fill;
        part.edge = edge;
        double depth = 0;
        for (const Eigen::Vector3d& c : corners) {
            const core::ScreenPoint s = m_project(c);
            if (!s.visible) {
                return;
            }
            part.points << toPoint(s);
            depth += s.depth;
        }
        part.depth = depth / static_cast<double>(corners.size());
        m_parts.push_back(std::move(part));
    }
    void disc(const Eigen::Vector3d& centre, double radiusMm, const QColor& fill,
              const QColor& edge, double depthBias = 0) {
        const core::ScreenPoint s = m_project(centre);
        if (!s.visible) {
            return;
        }
        Part part;
        part.kind = Part::Kind::Disc;
        part.points << toPoint(s);
        part.depth = s.depth + depthBias;
        part.widthPx = m_project.px(radiusMm, s.depth);
        part.colour = fill;
        part.edge = edge;
        m_parts.push_back(std::move(part));
    }
    /// A standing cylinder: its silhouette (hull of both rims) and its top face.
    void cylinder(const Eigen::Vector3d& topCentre, double radiusMm, double heightMm,
                  const QColor& colour, const QColor& edge) {
        constexpr int kSides = 32;
        std::vector<QPointF> rims;
        QPolygonF top;
        for (int i = 0; i < kSides; ++i) {
            const double a = 2.0 * M_PI * i / kSides;
            const Eigen::Vector3d r(radiusMm * std::cos(a), radiusMm * std::sin(a), 0);
            const core::ScreenPoint t = m_project(topCentre + r);
            const core::ScreenPoint b = m_project(topCentre + r - Eigen::Vector3d(0, 0, heightMm));
            if (!t.visible || !b.visible) {
                return;
            }
            rims.push_back(toPoint(t));
            rims.push_back(toPoint(b));
            top << toPoint(t);
        }
        const double depth = m_project(topCentre - Eigen::Vector3d(0, 0, 0.5 * heightMm)).depth;
        Part side;
        side.kind = Part::Kind::Polygon;
        side.points = convexHull(std::move(rims));
        side.depth = depth;
        side.colour = colour.darker(125);
        side.edge = edge;
        Part lid;
        lid.kind = Part::Kind::Polygon;
        lid.points = top;
        lid.depth = depth - 1e-3; // right after its side
        lid.colour = colour.lighter(115);
        lid.edge = edge;
        m_parts.push_back(std::move(side));
        m_parts.push_back(std::move(lid));
    }

    void paint(QPainter& painter) {
        std::stable_sort(m_parts.begin(), m_parts.end(),
                         [](const Part& a, const Part& b) { return a.depth > b.depth; });
        for (const Part& part : m_parts) {
            switch (part.kind) {
            case Part::Kind::Tube: {
                // A dark body with a lighter highlight reads as a round bar.
                painter.setPen(
                    QPen(part.colour.darker(118), part.widthPx, Qt::SolidLine, Qt::RoundCap));
                painter.drawLine(part.points[0], part.points[1]);
                if (part.widthPx >= 3) {
                    painter.setPen(QPen(part.colour.lighter(128), part.widthPx * 0.38,
                                        Qt::SolidLine, Qt::RoundCap));
                    painter.drawLine(part.points[0], part.points[1]);
                }
                break;
            }
            case Part::Kind::Line:
                painter.setPen(QPen(part.colour, part.widthPx, Qt::SolidLine, Qt::RoundCap));
                painter.drawLine(part.points[0], part.points[1]);
                break;
            case Part::Kind::Polygon:
                painter.setPen(QPen(part.edge, 1.4));
                painter.setBrush(part.colour);
                painter.drawPolygon(part.points);
                painter.setBrush(Qt::NoBrush);
                break;
            case Part::Kind::Disc:
                painter.setPen(QPen(part.edge, 1.2));
                painter.setBrush(part.colour);
                painter.drawEllipse(part.points[0], part.widthPx, part.widthPx);
                painter.setBrush(Qt::NoBrush);
                break;
            }
        }
    }

private:
    void segment(Part::Kind kind, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                 double widthMm, const QColor& colour) {
        const core::ScreenPoint sa = m_project(a);
        const core::ScreenPoint sb = m_project(b);
        if (!sa.visible || !sb.visible) {
            return;
        }
        Part part;
        part.kind = kind;
        part.points << toPoint(sa) << toPoint(sb);
        part.depth = 0.5 * (sa.depth + sb.depth);
        part.widthPx = m_project.px(widthMm, part.depth);
        part.colour = colour;
        m_parts.push_back(std::move(part));
    }

    const Projector& m_project;
    std::vector<Part> m_parts;
};

/// Sizes of the drawn parts, scaled with the robot [mm].
struct PartSizes {
    double motor, upperArm, rod, kneeBar, joint;

    explicit PartSizes(const core::DeltaGeometry& g)
        : motor(0.07 * g.f)
        , upperArm(0.035 * g.f)
        , rod(std::max(0.05 * g.e, 0.012 * g.re))
        , kneeBar(0.06 * g.e)
        , joint(std::max(0.045 * g.e, 0.014 * g.re)) {}
};

void addPose(PartList& parts, const core::RobotPose& pose, const core::DeltaGeometry& g,
             const QColor& effectorColour) {
    const PartSizes size(g);
    parts.polygon({pose.baseCorners.begin(), pose.baseCorners.end()},
                  QColor(kBase.red(), kBase.green(), kBase.blue(), 95), kBase.darker(130));
    for (std::size_t k = 0; k < 3; ++k) {
        parts.tube(pose.motors[k], size.motor, kMotor);
        parts.tube(pose.upperArms[k], size.upperArm, kUpperArm);
        parts.tube(pose.kneeBars[k], size.kneeBar, kJoint);
        for (const core::Segment3& rod : pose.rods[k]) {
            parts.tube(rod, size.rod, kRod);
            parts.disc(rod.a, 0.5 * size.joint, kJoint, kJoint.darker(140), -0.5);
            parts.disc(rod.b, 0.5 * size.joint, kJoint, kJoint.darker(140), -0.5);
        }
    }
    parts.polygon({pose.effectorCorners.begin(), pose.effectorCorners.end()}, effectorColour,
                  effectorColour.darker(150));
    // The tool below the platform, with a lamp for the effector state.
    const Eigen::Vector3d tip = pose.effector - Eigen::Vector3d(0, 0, 0.25 * g.e);
    parts.line(pose.effector, tip, 0.12 * g.e, kMotor);
    parts.disc(tip, 0.09 * g.e, effectorColour.lighter(110), effectorColour.darker(170), -1.0);
}

/// The ghost: the pose's links as thin translucent lines, painted over the robot.
void paintGhost(QPainter& painter, const Projector& project, const core::RobotPose& pose) {
    QColor c = kGhost;
    c.setAlpha(150);
    QPen pen(c, 2.0, Qt::SolidLine, Qt::RoundCap);
    painter.setPen(pen);
    auto seg = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
        const core::ScreenPoint sa = project(a);
        const core::ScreenPoint sb = project(b);
        if (sa.visible && sb.visible) {
            painter.drawLine(toPoint(sa), toPoint(sb));
        }
    };
    for (std::size_t k = 0; k < 3; ++k) {
        pen.setWidthF(4.0);
        painter.setPen(pen);
        seg(pose.upperArms[k].a, pose.upperArms[k].b);
        pen.setWidthF(1.6);
        painter.setPen(pen);
        seg(pose.kneeBars[k].a, pose.kneeBars[k].b);
        for (const core::Segment3& rod : pose.rods[k]) {
            seg(rod.a, rod.b);
        }
    }
    QPolygonF platform;
    for (const Eigen::Vector3d& corner : pose.effectorCorners) {
        const core::ScreenPoint s = project(corner);
        if (!s.visible) {
            return;
        }
        platform << toPoint(s);
    }
    QColor fill = kGhost;
    fill.setAlpha(60);
    painter.setBrush(fill);
    painter.drawPolygon(platform);
    painter.setBrush(Qt::NoBrush);
}

QPolygonF projected(const Projector& project, const std::vector<Eigen::Vector3d>& corners) {
    QPolygonF polygon;
    for (const Eigen::Vector3d& c : corners) {
        const core::ScreenPoint s = project(c);
        if (!s.visible) {
            return {};
        }
        polygon << toPoint(s);
    }
    return polygon;
}

/// The cell's surfaces that everything else stands on (table, belt, bin floors), in the
/// order core::cellView lists them: behind whatever is on them, as the floor grid is.
void paintCellSurfaces(QPainter& painter, const Projector& project, const core::CellView& cell) {
    using Kind = core::CellFace::Kind;
    for (const core::CellFace& face : cell.faces) {
        QColor fill;
        switch (face.kind) {
        case Kind::TableTop: fill = kTableTop; break;
        case Kind::TableSide: fill = kTableSide; break;
        case Kind::Belt: fill = kBelt; break;
        case Kind::BeltStripe: fill = kBeltStripe; break;
        case Kind::BinFloor: fill = kBin.lighter(150); break;
        case Kind::BinWall: continue; // among the parts
        }
        const QPolygonF polygon = projected(project, face.corners);
        painter.setPen(face.kind == Kind::BeltStripe ? Qt::NoPen : QPen(fill.darker(130), 1.0));
        painter.setBrush(fill);
        painter.drawPolygon(polygon);
    }
    painter.setBrush(Qt::NoBrush);
}

/// Over everything: the photo-eye's beam (bright while it sees a part) and the collision.
void paintCellMarks(QPainter& painter, const Projector& project, const core::CellView& cell) {
    if (cell.photoEyeBeam) {
        const core::ScreenPoint a = project(cell.photoEyeBeam->a);
        const core::ScreenPoint b = project(cell.photoEyeBeam->b);
        if (a.visible && b.visible) {
            const QColor beam = cell.photoEyeLit ? kEyeLit : kEyeDark;
            painter.setPen(QPen(beam, cell.photoEyeLit ? 3.0 : 1.5,
                                cell.photoEyeLit ? Qt::SolidLine : Qt::DashLine, Qt::RoundCap));
            painter.drawLine(toPoint(a), toPoint(b));
            painter.setPen(QPen(kMotor, 1.0));
            painter.setBrush(beam);
            painter.drawRect(QRectF(toPoint(a) - QPointF(4, 4), QSizeF(8, 8)));
            painter.drawRect(QRectF(toPoint(b) - QPointF(4, 4), QSizeF(8, 8)));
            painter.setBrush(Qt::NoBrush);
        }
    }
    if (cell.collision) {
        const core::ScreenPoint s = project(*cell.collision);
        if (s.visible) {
            const QPointF c = toPoint(s);
            painter.setPen(QPen(kCollision, 2.5, Qt::SolidLine, Qt::RoundCap));
            painter.drawEllipse(c, 11, 11);
            painter.drawLine(c + QPointF(-7, -7), c + QPointF(7, 7));
            painter.drawLine(c + QPointF(-7, 7), c + QPointF(7, -7));
            painter.drawText(c + QPointF(14, -8), RobotView::tr("collision"));
        }
    }
}

QString angleText(const core::JointAngles& a) {
    return QStringLiteral("θ %1°  %2°  %3°")
        .arg(a[0], 0, 'f', 1)
        .arg(a[1], 0, 'f', 1)
        .arg(a[2], 0, 'f', 1);
}

QString positionText(const Eigen::Vector3d& p) {
    return QStringLiteral("x %1  y %2  z %3 mm")
        .arg(p.x(), 0, 'f', 1)
        .arg(p.y(), 0, 'f', 1)
        .arg(p.z(), 0, 'f', 1);
}

} // namespace

RobotView::RobotView(QWidget* parent)
    : QWidget(parent) {
    setObjectName(QStringLiteral("RobotView"));
    setWindowTitle(tr("Robot view"));
    setAttribute(Qt::WA_OpaquePaintEvent); // the background gradient covers every pixel
    setMouseTracking(false);
    setCursor(Qt::OpenHandCursor);
    setToolTip(tr("Left-drag: orbit · right/middle-drag: pan · wheel: zoom · double click: "
                  "reset the view"));
    m_repaintTimer.setSingleShot(true);
    connect(&m_repaintTimer, &QTimer::timeout, this, [this] { update(); });
    connect(&m_envelopeWatcher, &QFutureWatcher<EnvelopeResult>::finished, this,
            &RobotView::onEnvelopeFinished);
    m_sincePaint.start();
    rebuildScene();
    applyPreset(m_preset);
}

void RobotView::setKinematics(const core::DeltaKinematics& kinematics) {
    m_builder = core::RobotSceneBuilder(kinematics);
    m_envelopeValid = false;
    m_envelope.clear();
    m_trail.clear();
    rebuildScene();
    if (m_showEnvelope) {
        requestEnvelope();
    }
    applyPreset(m_preset);
}

void RobotView::setActualAngles(const core::JointAngles& anglesDeg) {
    if (anglesDeg == m_actualDeg && m_scene.actual.drawable() && !m_trail.empty()) {
        return; // an idle robot's feedback repaints nothing
    }
    m_actualDeg = anglesDeg;
    rebuildScene();
    if (m_scene.actual.drawable()) {
        const Eigen::Vector3d& p = m_scene.actual.effector;
        if (m_trail.empty() || (p - m_trail.back()).norm() >= kTrailStepMm) {
            m_trail.push_back(p);
            while (static_cast<int>(m_trail.size()) > kMaxTrailPoints) {
                m_trail.pop_front();
            }
        }
    }
    scheduleRepaint();
}

void RobotView::setTargetAngles(const std::optional<core::JointAngles>& anglesDeg) {
    m_targetDeg = anglesDeg;
    rebuildScene();
    scheduleRepaint();
}

void RobotView::setEffectorOn(bool on) {
    if (on != m_effectorOn) {
        m_effectorOn = on;
        scheduleRepaint();
    }
}

void RobotView::setSensor(bool on) {
    if (on != m_sensor) {
        m_sensor = on;
        scheduleRepaint();
    }
}

void RobotView::setTableObjects(const std::vector<sim::TableObject>& objects) {
    const auto same = [](const sim::TableObject& a, const sim::TableObject& b) {
        return a.name == b.name && a.x == b.x && a.y == b.y && a.z == b.z && a.radius == b.radius &&
               a.height == b.height;
    };
    if (std::equal(objects.begin(), objects.end(), m_objects.begin(), m_objects.end(), same)) {
        return; // the link reports its state often; keep the user's camera
    }
    m_objects = objects;
    core::CellLiveState state = m_cellState;
    state.parts.clear();
    for (const sim::TableObject& o : objects) {
        state.parts.push_back({{o.x, o.y, o.z}, o.radius, o.height, false, false});
    }
    setCellState(state);
    applyPreset(m_preset); // the floor moved: frame the robot and its table again
}

void RobotView::setCellScene(const core::CellScene& scene) {
    const double before = floorZ();
    m_cellScene = scene;
    if (floorZ() != before) {
        applyPreset(m_preset);
    } else {
        scheduleRepaint();
    }
}

void RobotView::setCellState(const core::CellLiveState& state) {
    // The belt's run and the photo-eye come with the feedback, not with the cell's report.
    const double travel = m_cellState.beltTravelMm;
    const bool eye = m_cellState.photoEyeLit;
    m_cellState = state;
    m_cellState.beltTravelMm = travel;
    m_cellState.photoEyeLit = eye;
    m_heldOffsets.assign(state.parts.size(), Eigen::Vector3d::Zero());
    for (std::size_t i = 0; i < state.parts.size(); ++i) {
        const core::CellPartShape& part = state.parts[i];
        if (part.held && m_scene.actual.drawable()) {
            // The gripper keeps the part where it took it: within its radius of the cup.
            Eigen::Vector3d d = part.top - m_scene.actual.effector;
            d.z() = 0;
            if (d.norm() > part.radiusMm) {
                d *= part.radiusMm / d.norm();
            }
            m_heldOffsets[i] = d;
        }
    }
    scheduleRepaint();
}

void RobotView::setBeltTravel(double mm) {
    if (mm != m_cellState.beltTravelMm) {
        m_cellState.beltTravelMm = mm;
        scheduleRepaint();
    }
}

void RobotView::setPhotoEyeLit(bool lit) {
    if (lit != m_cellState.photoEyeLit) {
        m_cellState.photoEyeLit = lit;
        scheduleRepaint();
    }
}

core::CellView RobotView::cellView() const {
    core::CellLiveState state = m_cellState;
    for (std::size_t i = 0; i < state.parts.size(); ++i) {
        if (state.parts[i].held && m_scene.actual.drawable()) {
            state.parts[i].top = m_scene.actual.effector + m_heldOffsets[i];
        }
    }
    return core::cellView(m_cellScene, state);
}

void RobotView::setShowEnvelope(bool show) {
    m_showEnvelope = show;
    if (show) {
        requestEnvelope();
    }
    update();
}

void RobotView::requestEnvelope() {
    if (m_envelopeValid) {
        return;
    }
    if (m_envelopeWatcher.isRunning()) {
        m_envelopeAgain = true; // outlines of the latest geometry when this run is done
        return;
    }
    // A few IK grids, tens of milliseconds: not on the GUI thread.
    startInBackground(m_envelopeWatcher, [kinematics = m_builder.kinematics()] {
        return EnvelopeResult{kinematics.geometry(), core::workspaceOutlines(kinematics)};
    });
}

void RobotView::onEnvelopeFinished() {
    const QFuture<EnvelopeResult> future = m_envelopeWatcher.future();
    if (future.resultCount() > 0) {
        EnvelopeResult result = future.result();
        if (result.geometry == kinematics().geometry()) {
            m_envelope = std::move(result.outlines);
            m_envelopeValid = true;
            update();
            emit envelopeChanged();
        }
    }
    if (m_envelopeAgain) {
        m_envelopeAgain = false;
        requestEnvelope();
    }
}

void RobotView::setShowTrail(bool show) {
    m_showTrail = show;
    update();
}

void RobotView::clearTrail() {
    m_trail.clear();
    update();
}

void RobotView::setCamera(const core::OrbitCamera& camera) {
    m_camera = camera;
    update();
    emit cameraChanged();
}

void RobotView::applyPreset(core::CameraPreset preset) {
    m_preset = preset;
    m_camera.applyPreset(preset);
    frameRobot();
    update();
    emit cameraChanged();
}

void RobotView::setProjection(core::Projection projection) {
    m_camera.setProjection(projection);
    update();
    emit cameraChanged();
}

void RobotView::rebuildScene() {
    m_scene = m_builder.scene(m_actualDeg, m_targetDeg);
}

void RobotView::scheduleRepaint() {
    if (m_repaintTimer.isActive()) {
        return; // a repaint is already due; it will show the latest state
    }
    const qint64 since = m_sincePaint.elapsed();
    if (since >= kMinFramePeriodMs) {
        update();
    } else {
        m_repaintTimer.start(static_cast<int>(kMinFramePeriodMs - since));
    }
}

double RobotView::floorZ() const {
    // Below the lowest thing of the cell: its surfaces and the parts where the scene has them.
    double z = 0;
    for (const sim::TableObject& o : m_objects) {
        z = std::min(z, o.z - o.height);
    }
    for (const core::CellFace& face : core::cellView(m_cellScene).faces) {
        for (const Eigen::Vector3d& c : face.corners) {
            z = std::min(z, c.z());
        }
    }
    if (z < 0) {
        return z;
    }
    // No table: a floor a little below the lowest pose (every joint at its upper limit).
    const core::DeltaGeometry& g = kinematics().geometry();
    const core::FkResult low =
        kinematics().forward({g.limits[0].maxDeg, g.limits[1].maxDeg, g.limits[2].maxDeg});
    return (low.ok() ? low.position.z() : -(g.rf + g.re)) - 0.1 * g.re;
}

void RobotView::frameRobot() {
    const core::DeltaGeometry& g = kinematics().geometry();
    const double radius = std::max(g.f / std::sqrt(3.0), g.f / (2.0 * std::sqrt(3.0)) + g.rf);
    const double height = -floorZ();
    m_camera.frame({0, 0, -0.45 * height}, 1.05 * std::hypot(radius, 0.5 * height));
}

void RobotView::paintScene(QPainter& painter, const QSize& size) const {
    painter.setRenderHint(QPainter::Antialiasing, true);
    QLinearGradient background(0, 0, 0, size.height());
    background.setColorAt(0, kBackgroundTop);
    background.setColorAt(1, kBackgroundBottom);
    painter.fillRect(QRect(QPoint(0, 0), size), background);

    const Projector project(m_camera, size);
    const core::DeltaGeometry& g = kinematics().geometry();

    // Floor grid: always behind the robot, which stands above it.
    {
        const double z = floorZ();
        const double half = std::ceil((g.f / std::sqrt(3.0) + g.rf) / 50.0) * 50.0;
        QPen pen(kGrid, 1.0);
        painter.setPen(pen);
        for (double t = -half; t <= half + 1e-9; t += 50.0) {
            for (const auto& [a, b] :
                 {std::pair{Eigen::Vector3d(t, -half, z), Eigen::Vector3d(t, half, z)},
                  std::pair{Eigen::Vector3d(-half, t, z), Eigen::Vector3d(half, t, z)}}) {
                const core::ScreenPoint sa = project(a);
                const core::ScreenPoint sb = project(b);
                if (sa.visible && sb.visible) {
                    painter.drawLine(toPoint(sa), toPoint(sb));
                }
            }
        }
    }

    // Workspace envelope: slice outlines joined by a few vertical lines.
    if (m_showEnvelope && m_envelopeValid && !m_envelope.empty()) {
        QColor c = kEnvelope;
        c.setAlpha(170);
        QPen pen(c, 1.3, Qt::DashLine);
        painter.setPen(pen);
        std::vector<QPolygonF> outlines;
        for (const core::WorkspaceOutline& o : m_envelope) {
            QPolygonF poly;
            for (const Eigen::Vector3d& v : o.polygon) {
                poly << toPoint(project(v));
            }
            painter.drawPolygon(poly);
            outlines.push_back(std::move(poly));
        }
        c.setAlpha(90);
        painter.setPen(QPen(c, 1.0));
        const qsizetype n = outlines.front().size();
        for (qsizetype k = 0; k < n; k += std::max<qsizetype>(1, n / 12)) {
            QPolygonF column;
            for (const QPolygonF& poly : outlines) {
                if (k < poly.size()) {
                    column << poly[k];
                }
            }
            painter.drawPolyline(column);
        }
    }

    const core::CellView cell = cellView();
    paintCellSurfaces(painter, project, cell);

    PartList parts(project);
    // Axes at the base centre: x red, y green, z blue.
    const double axis = 0.15 * g.f;
    parts.line({0, 0, 0}, {axis, 0, 0}, 0.006 * g.f, QColor(0xd6, 0x3a, 0x3a));
    parts.line({0, 0, 0}, {0, axis, 0}, 0.006 * g.f, QColor(0x2f, 0xa3, 0x4a));
    parts.line({0, 0, 0}, {0, 0, axis}, 0.006 * g.f, QColor(0x2f, 0x5f, 0xd6));
    // The cell: parts (the one the sensor sees highlighted) and bin walls among the robot's
    // parts; its surfaces were painted before.
    std::size_t sensed = cell.parts.size();
    if (m_sensor && m_scene.actual.drawable()) {
        double best = 1e300;
        for (std::size_t i = 0; i < cell.parts.size(); ++i) {
            const Eigen::Vector3d d = cell.parts[i].top - m_scene.actual.effector;
            const double distance = cell.parts[i].held ? 0.0 : std::hypot(d.x(), d.y());
            if (distance < best) {
                best = distance;
                sensed = i;
            }
        }
    }
    for (std::size_t i = 0; i < cell.parts.size(); ++i) {
        const core::CellPartShape& part = cell.parts[i];
        const QColor colour = i == sensed ? kSensed : kObject;
        parts.cylinder(part.top, part.radiusMm, part.heightMm, colour, colour.darker(160));
    }
    for (const core::CellFace& face : cell.faces) {
        if (face.kind == core::CellFace::Kind::BinWall) {
            QColor wall = kBin;
            wall.setAlpha(150);
            parts.polygon(face.corners, wall, kBin.darker(140));
        }
    }
    if (m_scene.actual.drawable()) {
        addPose(parts, m_scene.actual, g, m_effectorOn ? kEffectorOn : kEffectorOff);
    }
    parts.paint(painter);
    paintCellMarks(painter, project, cell);

    // Motor numbers, outside each motor.
    if (m_scene.actual.drawable()) {
        QFont font = painter.font();
        font.setBold(true);
        painter.setFont(font);
        painter.setPen(kText);
        for (std::size_t k = 0; k < 3; ++k) {
            const Eigen::Vector3d& shoulder = m_scene.actual.upperArms[k].a;
            const core::ScreenPoint s =
                project(shoulder * 1.45 + Eigen::Vector3d(0, 0, 0.06 * g.f));
            if (s.visible) {
                painter.drawText(QRectF(s.x - 10, s.y - 10, 20, 20), Qt::AlignCenter,
                                 QString::number(k + 1));
            }
        }
        font.setBold(false);
        painter.setFont(font);
    }

    // Trail: older parts fade out.
    if (m_showTrail && m_trail.size() >= 2) {
        const std::size_t n = m_trail.size();
        const std::size_t band = (n + kTrailBands - 1) / kTrailBands;
        for (std::size_t start = 0; start + 1 < n; start += band) {
            QPolygonF line;
            for (std::size_t i = start; i <= std::min(n - 1, start + band); ++i) {
                const core::ScreenPoint s = project(m_trail[i]);
                if (s.visible) {
                    line << toPoint(s);
                }
            }
            QColor c = kTrail;
            const double age = std::min(1.0, static_cast<double>(start + band) /
                                                 static_cast<double>(n)); // 1 = newest
            c.setAlpha(static_cast<int>(std::lround(50.0 + 205.0 * age)));
            painter.setPen(QPen(c, 2.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
            painter.drawPolyline(line);
        }
    }

    // Ghost of the target, with a dotted line from the effector to it.
    if (m_scene.ghost) {
        paintGhost(painter, project, *m_scene.ghost);
        if (m_scene.actual.drawable()) {
            const core::ScreenPoint a = project(m_scene.actual.effector);
            const core::ScreenPoint b = project(m_scene.ghost->effector);
            if (a.visible && b.visible) {
                painter.setPen(QPen(kGhost, 1.2, Qt::DotLine));
                painter.drawLine(toPoint(a), toPoint(b));
            }
        }
    }

    // Read-out, top left.
    const QFontMetrics fm = painter.fontMetrics();
    const int line = fm.height() + 2;
    int y = 8 + fm.ascent();
    painter.setPen(kText);
    if (m_scene.actual.drawable()) {
        painter.drawText(10, y, tr("Actual  ") + angleText(m_scene.actual.anglesDeg));
        y += line;
        painter.drawText(10, y, QStringLiteral("        ") + positionText(m_scene.actual.effector));
    } else {
        painter.setPen(kSensed);
        painter.drawText(10, y,
                         tr("Actual pose cannot be drawn: %1")
                             .arg(QString::fromUtf8(toString(m_scene.actual.status))));
    }
    y += line;
    painter.setPen(m_effectorOn ? kEffectorOn.darker(120) : kText);
    painter.drawText(10, y, m_effectorOn ? tr("Effector ON") : tr("Effector off"));
    if (m_sensor) {
        painter.setPen(kSensed);
        painter.drawText(10 + fm.horizontalAdvance(tr("Effector off")) + 16, y,
                         tr("Sensor: object"));
    }
    if (m_scene.ghost) {
        y += line;
        painter.setPen(kGhost);
        painter.drawText(10, y, tr("Target  ") + angleText(m_scene.ghost->anglesDeg));
    }
    // Legend, bottom right: what the coloured lines are.
    {
        struct Entry {
            QString text;
            QColor colour;
            Qt::PenStyle style;
        };
        std::vector<Entry> entries;
        if (m_scene.ghost) {
            entries.push_back({tr("target"), kGhost, Qt::SolidLine});
        }
        if (m_showTrail && m_trail.size() >= 2) {
            entries.push_back({tr("effector path"), kTrail, Qt::SolidLine});
        }
        if (m_showEnvelope && !m_envelope.empty()) {
            entries.push_back({tr("workspace slices"), kEnvelope, Qt::DashLine});
        }
        int ly = size.height() - 8 - line * (static_cast<int>(entries.size()) - 1);
        for (const Entry& e : entries) {
            const int textWidth = fm.horizontalAdvance(e.text);
            const int x = size.width() - 10 - textWidth;
            painter.setPen(QPen(e.colour, 2.0, e.style));
            painter.drawLine(x - 30, ly - fm.ascent() / 2 + 1, x - 6, ly - fm.ascent() / 2 + 1);
            painter.setPen(kText);
            painter.drawText(x, ly, e.text);
            ly += line;
        }
    }
    // Camera, bottom left.
    painter.setPen(QColor(0x5a, 0x64, 0x70));
    painter.drawText(10, size.height() - 8,
                     tr("yaw %1°  pitch %2°  %3")
                         .arg(m_camera.yawDeg(), 0, 'f', 0)
                         .arg(m_camera.pitchDeg(), 0, 'f', 0)
                         .arg(m_camera.projection() == core::Projection::Perspective
                                  ? tr("perspective")
                                  : tr("orthographic")));
}

void RobotView::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    paintScene(painter, size());
    ++m_paintCount;
    m_sincePaint.restart();
}

void RobotView::mousePressEvent(QMouseEvent* event) {
    m_dragButton = event->button();
    m_lastMouse = event->position().toPoint();
    setCursor(m_dragButton == Qt::LeftButton ? Qt::ClosedHandCursor : Qt::SizeAllCursor);
    event->accept();
}

void RobotView::mouseMoveEvent(QMouseEvent* event) {
    if (m_dragButton == Qt::NoButton) {
        return;
    }
    const QPoint p = event->position().toPoint();
    const QPoint d = p - m_lastMouse;
    m_lastMouse = p;
    if (m_dragButton == Qt::LeftButton) {
        m_camera.orbit(d.x(), d.y());
    } else {
        m_camera.pan(d.x(), d.y(), width(), height());
    }
    update();
    emit cameraChanged();
}

void RobotView::mouseReleaseEvent(QMouseEvent* event) {
    m_dragButton = Qt::NoButton;
    setCursor(Qt::OpenHandCursor);
    event->accept();
}

void RobotView::mouseDoubleClickEvent(QMouseEvent* event) {
    applyPreset(m_preset);
    event->accept();
}

void RobotView::wheelEvent(QWheelEvent* event) {
    m_camera.zoom(std::pow(kZoomPerWheelUnit, event->angleDelta().y()));
    update();
    emit cameraChanged();
    event->accept();
}

} // namespace deltalab::app
