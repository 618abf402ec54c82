#include <cmath>
#include <sstream>

#include <deltalab/core/register_table.h>
#include <deltalab/core/robot_parameters.h>

namespace deltalab::core {

std::string validateParameters(const RobotParameters& p) {
    const GeometryCheck g = validateGeometry(p.geometry);
    if (!g.ok()) {
        return g.message;
    }
    std::ostringstream why;
    // Every value the register map holds is checked against its row's limits, so a config
    // file, a Modbus write and the Virtual robot panel accept exactly the same values.
    for (const regs::RegisterInfo& r : regs::registerTable()) {
        if (!r.get) {
            continue;
        }
        const double v = r.get(p);
        if (!std::isfinite(v) || !r.limits.contains(v)) {
            why << r.label() << (*r.unit ? std::string(" [") + r.unit + "]" : std::string())
                << " must be " << r.limits.describe() << " (got " << v << ")";
            return why.str();
        }
    }
    const std::pair<const char*, double> positive[] = {
        {"following error", p.motion.followingErrorDeg},
    };
    for (const auto& [name, value] : positive) {
        if (!std::isfinite(value) || value <= 0) {
            why << name << " must be a positive number (got " << value << ")";
            return why.str();
        }
    }
    if (!std::isfinite(p.sensorRangeMm) || p.sensorRangeMm < 0) {
        why << "sensor range must be a number ≥ 0 (got " << p.sensorRangeMm << ")";
        return why.str();
    }
    for (const TableObject& o : p.objects) {
        if (!std::isfinite(o.x) || !std::isfinite(o.y) || !std::isfinite(o.z) ||
            !std::isfinite(o.radius) || o.radius <= 0) {
            return "table object '" + o.name + "' needs finite x, y, z and a positive radius";
        }
    }
    return {};
}

} // namespace deltalab::core
