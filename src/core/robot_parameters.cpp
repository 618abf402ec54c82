#include <cmath>
#include <initializer_list>
#include <sstream>

#include <deltalab/core/register_table.h>
#include <deltalab/core/robot_parameters.h>

namespace deltalab::core {

namespace {

bool finite(std::initializer_list<double> values) {
    for (double v : values) {
        if (!std::isfinite(v)) {
            return false;
        }
    }
    return true;
}

/// What makes a scene unusable, "" when nothing does.
std::string sceneProblem(const CellScene& s) {
    const CellTable& t = s.table;
    if (!finite({s.floorZMm, t.xMinMm, t.xMaxMm, t.yMinMm, t.yMaxMm, t.topZMm})) {
        return "the floor and the table need finite numbers";
    }
    if (t.present && (t.xMinMm >= t.xMaxMm || t.yMinMm >= t.yMaxMm || t.topZMm <= s.floorZMm)) {
        return "the table needs min < max on x and y and its top above the floor";
    }
    for (const CellBin& b : s.bins) {
        if (!finite({b.xMm, b.yMm, b.widthMm, b.depthMm, b.floorZMm, b.rimZMm, b.wallMm}) ||
            b.widthMm <= 0 || b.depthMm <= 0 || b.wallMm <= 0 || b.rimZMm <= b.floorZMm) {
            return "bin '" + b.name +
                   "' needs a positive width, depth and wall, and its rim above its floor";
        }
    }
    const CellBelt& c = s.belt;
    if (!finite({c.startXMm, c.startYMm, c.endXMm, c.endYMm, c.widthMm, c.topZMm, c.speedMmPerS,
                 c.partIntervalS, c.partRadiusMm, c.partHeightMm, c.partMassKg, c.eyeAtMm})) {
        return "the belt needs finite numbers";
    }
    if (c.present) {
        const double length = std::hypot(c.endXMm - c.startXMm, c.endYMm - c.startYMm);
        if (length <= 0 || c.widthMm <= 0 || c.speedMmPerS < 0 || c.partIntervalS <= 0 ||
            c.partCount < 0 || c.partCount > 1000 || c.partRadiusMm <= 0 || c.partHeightMm <= 0 ||
            c.partMassKg < 0 || c.eyeAtMm < 0 || c.eyeAtMm > length || c.runOutput < 1 ||
            c.runOutput > 16 || c.eyeInput < 1 || c.eyeInput > 16) {
            return "the belt needs a length, a width, a speed ≥ 0, an interval > 0, 0–1000 "
                   "parts of positive size, its photo-eye on it and DO/DI numbers 1–16";
        }
    }
    return {};
}

} // namespace

std::string ParameterCheck::describe() const {
    std::ostringstream why;
    switch (error) {
    case ParameterError::None: break;
    case ParameterError::Geometry: return geometry.message;
    case ParameterError::OutOfRange:
        why << row->label() << (*row->unit ? std::string(" [") + row->unit + "]" : std::string())
            << " must be " << row->limits.describe() << " (got " << value << ")";
        break;
    case ParameterError::NotPositive:
        why << name << " must be a positive number (got " << value << ")";
        break;
    case ParameterError::Negative:
        why << name << " must be a number ≥ 0 (got " << value << ")";
        break;
    case ParameterError::BadObject:
        why << "table object '" << name << "' needs finite x, y, z and a positive radius";
        break;
    case ParameterError::BadScene: why << "scene: " << name; break;
    case ParameterError::NotAParameter:
        why << "holding " << address << " is not a parameter of the robot";
        break;
    case ParameterError::NotWritable: why << row->label() << " is not writable here"; break;
    case ParameterError::ValueRefused:
        why << row->label() << " must be " << row->limits.describe();
        break;
    }
    return why.str();
}

ParameterCheck validateParameters(const RobotParameters& p) {
    ParameterCheck check;
    check.geometry = validateGeometry(p.geometry);
    if (!check.geometry.ok()) {
        check.error = ParameterError::Geometry;
        return check;
    }
    // Every value the register map holds is checked against its row's limits, so a config
    // file, a Modbus write and the Virtual robot panel accept exactly the same values.
    for (const regs::RegisterInfo& r : regs::registerTable()) {
        if (!r.get) {
            continue;
        }
        const double v = r.get(p);
        if (!std::isfinite(v) || !r.limits.contains(v)) {
            check.error = ParameterError::OutOfRange;
            check.row = &r;
            check.value = v;
            return check;
        }
    }
    const std::pair<const char*, double> positive[] = {
        {"following error", p.motion.followingErrorDeg},
    };
    for (const auto& [name, value] : positive) {
        if (!std::isfinite(value) || value <= 0) {
            check.error = ParameterError::NotPositive;
            check.name = name;
            check.value = value;
            return check;
        }
    }
    if (!std::isfinite(p.sensorRangeMm) || p.sensorRangeMm < 0) {
        check.error = ParameterError::Negative;
        check.name = "sensor range";
        check.value = p.sensorRangeMm;
        return check;
    }
    for (const TableObject& o : p.objects) {
        if (!std::isfinite(o.x) || !std::isfinite(o.y) || !std::isfinite(o.z) ||
            !std::isfinite(o.radius) || o.radius <= 0) {
            check.error = ParameterError::BadObject;
            check.name = o.name;
            return check;
        }
        if (!std::isfinite(o.height) || o.height <= 0 || !std::isfinite(o.massKg) || o.massKg < 0) {
            check.error = ParameterError::BadScene;
            check.name = "part '" + o.name + "' needs a positive height and a mass ≥ 0";
            return check;
        }
    }
    const std::string scene = sceneProblem(p.scene);
    if (!scene.empty()) {
        check.error = ParameterError::BadScene;
        check.name = scene;
    }
    return check;
}

} // namespace deltalab::core
