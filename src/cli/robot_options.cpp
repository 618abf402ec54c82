#include "robot_options.h"

#include <vector>

namespace deltalab::cli {

std::set<std::string> robotValueOptions() {
    return {"geometry", "limits"};
}

std::optional<core::DeltaGeometry> geometryFromArgs(const CliArgs& args, std::string* error) {
    core::DeltaGeometry g = core::DeltaGeometry::labRobot();
    std::vector<double> v;
    if (const auto text = args.value("geometry")) {
        if (!parseNumberList(*text, 4, &v, error)) {
            *error = "--geometry " + *error + " (f,e,rf,re in mm)";
            return std::nullopt;
        }
        g.f = v[0];
        g.e = v[1];
        g.rf = v[2];
        g.re = v[3];
    }
    if (const auto text = args.value("limits")) {
        if (!parseNumberList(*text, 2, &v, error)) {
            *error = "--limits " + *error + " (MIN,MAX in deg)";
            return std::nullopt;
        }
        g.setAllLimits({v[0], v[1]});
    }
    const core::GeometryCheck check = core::validateGeometry(g);
    if (!check.ok()) {
        *error = "invalid geometry: " + check.message;
        return std::nullopt;
    }
    return g;
}

std::optional<core::DeltaGeometry> commandGeometry(const CliArgs& args, std::ostream& err) {
    std::string error;
    auto geometry = geometryFromArgs(args, &error);
    if (!geometry) {
        err << "error: " << error << "\n";
    }
    return geometry;
}

} // namespace deltalab::cli
