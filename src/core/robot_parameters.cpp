#include <cmath>
#include <sstream>

#include <deltalab/core/register_table.h>
#include <deltalab/core/robot_parameters.h>

namespace deltalab::core {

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
    }
    return check;
}

} // namespace deltalab::core
