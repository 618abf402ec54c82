#pragma once

/// The `--geometry f,e,rf,re` and `--limits MIN,MAX` options shared by deltactl's commands.

#include <optional>
#include <ostream>
#include <set>
#include <string>

#include <deltalab/core/delta_geometry.h>

#include "cli_args.h"

namespace deltalab::cli {

/// The value options every robot-aware command accepts.
std::set<std::string> robotValueOptions();

/// The lab robot, changed by --geometry and --limits, then validated. nullopt with `error`
/// set when an option is malformed or the resulting geometry is invalid.
std::optional<core::DeltaGeometry> geometryFromArgs(const CliArgs& args, std::string* error);

/// geometryFromArgs() for a command: nullopt after writing "error: …" to `err`.
std::optional<core::DeltaGeometry> commandGeometry(const CliArgs& args, std::ostream& err);

} // namespace deltalab::cli
