#pragma once

/// The connection options shared by deltactl's robot commands: --host, --port, --unit,
/// --timeout, --word-order (docs/design.md §8).

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <ostream>
#include <set>
#include <string>

#include <deltalab/core/delta_geometry.h>
#include <deltalab/link/link_types.h>

#include "cli_args.h"

namespace deltalab::cli {

std::set<std::string> linkValueOptions();

/// The value options of a robot command: the link's, the geometry's, and `extra`.
std::set<std::string> robotCommandValueOptions(std::initializer_list<const char*> extra);

/// Longest --timeout (and run's --time-limit) accepted: one day [s]. Every deadline is kept in
/// 64-bit milliseconds (deadline.h); the bound is what keeps a typo (3000000, 1e300) from
/// meaning "never".
constexpr double kMaxTimeoutS = 86400.0;

/// The value of the duration option `--name` [s]: a positive number of seconds up to
/// kMaxTimeoutS; nullopt with `error` set when it is not. `fallbackS` when the option is absent.
std::optional<double> secondsFromArgs(const CliArgs& args, const std::string& name,
                                      double fallbackS, std::string* error);

/// `seconds` as whole milliseconds [ms], 64-bit.
std::int64_t toMilliseconds(double seconds);

struct LinkOptions {
    link::LinkSettings settings;
    double timeoutS = 30.0; ///< [s], at most kMaxTimeoutS

    std::int64_t timeoutMs() const { return toMilliseconds(timeoutS); } ///< [ms]
};

/// --host and --port are required; nullopt with `error` set when something is missing or bad.
std::optional<LinkOptions> linkOptionsFromArgs(const CliArgs& args, double defaultTimeoutS,
                                               std::string* error);

/// What every robot command needs: the geometry (--geometry, --limits) and the link options.
struct RobotCommandOptions {
    core::DeltaGeometry geometry;
    LinkOptions link;
};

/// Both of the above, with a 30 s default timeout: nullopt after writing "error: …" to `err`
/// at the first bad option (the command then exits 2).
std::optional<RobotCommandOptions> robotCommandOptions(const CliArgs& args, std::ostream& err);

/// The same, after checking that `args` parsed and holds `positionals` positional arguments:
/// nullopt after writing "error: …" (`expected` when only the count is wrong) and the usage.
std::optional<RobotCommandOptions> robotCommandOptions(const CliArgs& args, std::size_t positionals,
                                                       const char* expected, const char* usage,
                                                       std::ostream& err);

} // namespace deltalab::cli
