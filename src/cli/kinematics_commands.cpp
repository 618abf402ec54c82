/// deltactl fk / ik / workspace / demo: the kinematics core from the command line.

#include <cstdio>
#include <optional>
#include <ostream>
#include <string>

#include <deltalab/core/delta_kinematics.h>
#include <deltalab/core/workspace.h>

#include "cli_args.h"
#include "commands.h"
#include "robot_options.h"

namespace deltalab::cli {

namespace {

/// Parses the three positional numbers of fk / ik, the options, and builds the solver.
struct TripleCommand {
    bool ok = false;
    double v[3] = {0, 0, 0};
    bool json = false;
    std::optional<core::DeltaKinematics> kinematics;
};

TripleCommand parseTriple(const Tokens& tokens, const char* usage, std::ostream& err) {
    TripleCommand c;
    const CliArgs args(tokens, robotValueOptions(), {"json"});
    if (!args.error().empty()) {
        err << "error: " << args.error() << "\nusage: " << usage << "\n";
        return c;
    }
    if (args.positionals().size() != 3) {
        err << "error: expected 3 numbers, got " << args.positionals().size()
            << "\nusage: " << usage << "\n";
        return c;
    }
    for (std::size_t i = 0; i < 3; ++i) {
        if (!parseNumber(args.positionals()[i], &c.v[i])) {
            err << "error: '" << args.positionals()[i] << "' is not a number\nusage: " << usage
                << "\n";
            return c;
        }
    }
    const auto geometry = commandGeometry(args, err);
    if (!geometry) {
        return c;
    }
    c.kinematics.emplace(*geometry);
    c.json = args.flag("json");
    c.ok = true;
    return c;
}

void printTriple(std::ostream& out, bool json, const char* const names[3], const double v[3]) {
    if (json) {
        out << "{\"" << names[0] << "\": " << formatValue(v[0]) << ", \"" << names[1]
            << "\": " << formatValue(v[1]) << ", \"" << names[2] << "\": " << formatValue(v[2])
            << "}\n";
    } else {
        out << formatValue(v[0]) << ' ' << formatValue(v[1]) << ' ' << formatValue(v[2]) << '\n';
    }
}

constexpr const char* kFkUsage =
    "deltactl fk A1 A2 A3 [--geometry f,e,rf,re] [--limits MIN,MAX] [--json]";
constexpr const char* kIkUsage =
    "deltactl ik X Y Z [--geometry f,e,rf,re] [--limits MIN,MAX] [--json]";
constexpr const char* kWorkspaceUsage =
    "deltactl workspace [--geometry f,e,rf,re] [--limits MIN,MAX] [--cell MM] [--json]";

} // namespace

std::string formatValue(double v) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.3f", v);
    std::string s = buffer;
    if (s == "-0.000") {
        s = "0.000";
    }
    return s;
}

namespace {

/// fk (`forward`) or ik: three numbers in, three out.
int runTriple(const Tokens& tokens, bool forward, std::ostream& out, std::ostream& err) {
    const TripleCommand c = parseTriple(tokens, forward ? kFkUsage : kIkUsage, err);
    if (!c.ok) {
        return kExitBadInput;
    }
    const Eigen::Vector3d in(c.v[0], c.v[1], c.v[2]);
    std::optional<std::string> problem; // why it has no answer
    Eigen::Vector3d v;
    if (forward) {
        const core::FkResult r = c.kinematics->forward(in);
        problem = r.ok() ? std::nullopt : std::optional(c.kinematics->describe(r));
        v = r.position;
    } else {
        const core::IkResult r = c.kinematics->inverse(in);
        problem = r.ok() ? std::nullopt : std::optional(c.kinematics->describe(r));
        v = r.angles;
    }
    if (problem) {
        err << "error: " << *problem << "\n";
        return kExitBadInput;
    }
    static const char* const kPositionNames[3] = {"x", "y", "z"};
    static const char* const kAngleNames[3] = {"a1", "a2", "a3"};
    const double triple[3] = {v[0], v[1], v[2]};
    printTriple(out, c.json, forward ? kPositionNames : kAngleNames, triple);
    return kExitOk;
}

} // namespace

int runFk(const Tokens& tokens, std::ostream& out, std::ostream& err) {
    return runTriple(tokens, true, out, err);
}

int runIk(const Tokens& tokens, std::ostream& out, std::ostream& err) {
    return runTriple(tokens, false, out, err);
}

int runWorkspace(const Tokens& tokens, std::ostream& out, std::ostream& err) {
    auto names = robotValueOptions();
    names.insert("cell");
    const CliArgs args(tokens, names, {"json"});
    if (!args.error().empty() || !args.positionals().empty()) {
        err << "error: "
            << (args.error().empty() ? "workspace takes no positional arguments" : args.error())
            << "\nusage: " << kWorkspaceUsage << "\n";
        return kExitBadInput;
    }
    const auto geometry = commandGeometry(args, err);
    if (!geometry) {
        return kExitBadInput;
    }
    core::WorkspaceOptions options;
    if (const auto cell = args.value("cell")) {
        if (!parseNumber(*cell, &options.cellMm) || options.cellMm < 0.5) {
            err << "error: --cell must be a number of mm >= 0.5, got '" << *cell << "'\n";
            return kExitBadInput;
        }
    }
    const core::WorkspaceSample w =
        core::sampleWorkspace(core::DeltaKinematics(*geometry), options);
    if (w.status == core::WorkspaceStatus::TooManyCells) {
        err << "error: the workspace needs " << w.cellsNeeded << " cells of "
            << formatValue(options.cellMm) << " mm, more than the limit of "
            << core::kMaxWorkspaceCells << " cells";
        if (w.suggestedCellMm > 0.0) {
            err << "; use --cell " << formatValue(w.suggestedCellMm) << " or more";
        }
        err << "\n";
        return kExitBadInput;
    }
    if (!w.ok) {
        err << "error: " << w.describe() << "\n";
        return kExitBadInput;
    }
    if (args.flag("json")) {
        out << "{\"volume_mm3\": " << formatValue(w.volumeMm3)
            << ", \"z_min_mm\": " << formatValue(w.zMinMm)
            << ", \"z_max_mm\": " << formatValue(w.zMaxMm)
            << ", \"cell_mm\": " << formatValue(w.cellMm) << "}\n";
    } else {
        out << "volume " << formatValue(w.volumeMm3) << " mm^3 (" << formatValue(w.volumeMm3 / 1e6)
            << " L, " << w.reachableCells << " cells of " << formatValue(w.cellMm) << " mm)\n"
            << "z " << formatValue(w.zMinMm) << " " << formatValue(w.zMaxMm) << " mm\n";
    }
    return kExitOk;
}

int runDemo(const Tokens& tokens, std::ostream& out, std::ostream& err) {
    if (!tokens.empty()) {
        err << "error: demo takes no arguments\n";
        return kExitBadInput;
    }
    const core::DeltaGeometry g = core::DeltaGeometry::labRobot();
    const core::DeltaKinematics kin(g);
    out << "DeltaLab kinematics demo: the original lab robot\n"
        << "  f " << formatValue(g.f) << "  e " << formatValue(g.e) << "  rf " << formatValue(g.rf)
        << "  re " << formatValue(g.re) << " mm, joints " << formatValue(g.limits[0].minDeg)
        << " .. " << formatValue(g.limits[0].maxDeg)
        << " deg\n\n  forward kinematics (deg -> mm):\n";
    const core::JointAngles samples[] = {{0, 0, 0}, {38, -19, 64}, {45, 45, 45}, {10, 20, 30}};
    for (const auto& a : samples) {
        const core::FkResult r = kin.forward(a);
        out << "    " << formatValue(a[0]) << ' ' << formatValue(a[1]) << ' ' << formatValue(a[2])
            << "  ->  ";
        if (r.ok()) {
            out << formatValue(r.position.x()) << ' ' << formatValue(r.position.y()) << ' '
                << formatValue(r.position.z()) << '\n';
        } else {
            out << kin.describe(r) << '\n';
        }
    }
    out << "\n  inverse kinematics (mm -> deg):\n";
    const core::Position points[] = {{0, 0, -250}, {0, -50, -200}, {80, 40, -280}, {0, 0, -400}};
    for (const auto& p : points) {
        const core::IkResult r = kin.inverse(p);
        out << "    " << formatValue(p.x()) << ' ' << formatValue(p.y()) << ' '
            << formatValue(p.z()) << "  ->  ";
        if (r.ok()) {
            out << formatValue(r.angles[0]) << ' ' << formatValue(r.angles[1]) << ' '
                << formatValue(r.angles[2]) << '\n';
        } else {
            out << kin.describe(r) << '\n';
        }
    }
    const core::WorkspaceSample w = core::sampleWorkspace(kin);
    out << "\n  workspace: " << formatValue(w.volumeMm3 / 1e6) << " L, z " << formatValue(w.zMinMm)
        << " .. " << formatValue(w.zMaxMm) << " mm\n\n"
        << "The pendant GUI is not built yet; try `deltactl fk 38 -19 64` or "
           "`deltactl ik 0 -50 -200`.\n";
    return kExitOk;
}

} // namespace deltalab::cli
