#include <algorithm>
#include <cmath>

#include <deltalab/core/orbit_camera.h>

namespace deltalab::core {

namespace {

constexpr double kDegToRad = M_PI / 180.0;
constexpr double kMinDistanceMm = 1.0;
constexpr double kMaxDistanceMm = 1e6;

} // namespace

OrbitCamera::OrbitCamera() {
    applyPreset(CameraPreset::Iso);
}

void OrbitCamera::setAngles(double yawDeg, double pitchDeg) {
    if (std::isfinite(yawDeg)) {
        m_yawDeg = std::remainder(yawDeg, 360.0);
        if (m_yawDeg >= 180.0) {
            m_yawDeg -= 360.0;
        }
    }
    if (std::isfinite(pitchDeg)) {
        m_pitchDeg = std::clamp(pitchDeg, kMinPitchDeg, kMaxPitchDeg);
    }
}

void OrbitCamera::setDistance(double distanceMm) {
    if (std::isfinite(distanceMm)) {
        m_distanceMm = std::clamp(distanceMm, kMinDistanceMm, kMaxDistanceMm);
    }
}

void OrbitCamera::setFov(double fovDeg) {
    if (std::isfinite(fovDeg)) {
        m_fovDeg = std::clamp(fovDeg, 5.0, 120.0);
    }
}

void OrbitCamera::applyPreset(CameraPreset preset) {
    switch (preset) {
    case CameraPreset::Top: setAngles(0.0, 90.0); break;
    case CameraPreset::Front: setAngles(0.0, 0.0); break;
    case CameraPreset::Side: setAngles(90.0, 0.0); break;
    case CameraPreset::Iso:
        // The true isometric elevation: atan(1/√2).
        setAngles(45.0, std::atan(1.0 / std::sqrt(2.0)) / kDegToRad);
        break;
    }
}

void OrbitCamera::frame(const Eigen::Vector3d& centreMm, double radiusMm) {
    m_target = centreMm;
    setDistance(std::max(radiusMm, 1.0) / std::sin(0.5 * m_fovDeg * kDegToRad));
}

void OrbitCamera::orbit(double dxPx, double dyPx, double degPerPx) {
    // Dragging right moves the eye left around the robot, so the robot turns right.
    setAngles(m_yawDeg - dxPx * degPerPx, m_pitchDeg + dyPx * degPerPx);
}

void OrbitCamera::pan(double dxPx, double dyPx, int widthPx, int heightPx) {
    const double mmPerPx = 1.0 / pixelsPerMm(widthPx, heightPx);
    m_target += (-dxPx * right() + dyPx * up()) * mmPerPx;
}

void OrbitCamera::zoom(double factor) {
    if (std::isfinite(factor) && factor > 0) {
        setDistance(m_distanceMm * factor);
    }
}

Eigen::Vector3d OrbitCamera::eye() const {
    const double yaw = m_yawDeg * kDegToRad;
    const double pitch = m_pitchDeg * kDegToRad;
    const Eigen::Vector3d direction(std::cos(pitch) * std::sin(yaw),
                                    -std::cos(pitch) * std::cos(yaw), std::sin(pitch));
    return m_target + m_distanceMm * direction;
}

Eigen::Vector3d OrbitCamera::forward() const {
    return (m_target - eye()).normalized();
}

Eigen::Vector3d OrbitCamera::right() const {
    // forward × z, normalised; written from the yaw alone so it stays defined looking
    // straight down.
    const double yaw = m_yawDeg * kDegToRad;
    return {std::cos(yaw), std::sin(yaw), 0.0};
}

Eigen::Vector3d OrbitCamera::up() const {
    return right().cross(forward());
}

double OrbitCamera::focalPx(int widthPx, int heightPx) const {
    const double half = 0.5 * std::max(1, std::min(widthPx, heightPx));
    return half / std::tan(0.5 * m_fovDeg * kDegToRad);
}

double OrbitCamera::pixelsPerMm(int widthPx, int heightPx) const {
    return focalPx(widthPx, heightPx) / m_distanceMm;
}

ScreenPoint OrbitCamera::project(const Eigen::Vector3d& pointMm, int widthPx, int heightPx) const {
    const Eigen::Vector3d f = forward();
    const Eigen::Vector3d r = right();
    const Eigen::Vector3d u = r.cross(f);
    const Eigen::Vector3d v = pointMm - eye();
    const double xc = v.dot(r);
    const double yc = v.dot(u);
    ScreenPoint s;
    s.depth = v.dot(f);
    double scale = 0;
    if (m_projection == Projection::Perspective) {
        s.visible = s.depth >= kNearMm;
        scale = focalPx(widthPx, heightPx) / std::max(s.depth, kNearMm);
    } else {
        s.visible = true;
        scale = pixelsPerMm(widthPx, heightPx);
    }
    s.x = 0.5 * widthPx + xc * scale;
    s.y = 0.5 * heightPx - yc * scale;
    return s;
}

} // namespace deltalab::core
