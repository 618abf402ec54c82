#pragma once

/// What deltasim's main does with its options before serving (docs/design.md §8): each robot's
/// config (its ports), the process's file-descriptor limit, and logging to stderr.

#include <QString>

#include <deltalab/sim/sim_config.h>
#include <deltalab/sim/virtual_robot_server.h>

#include "sim_options.h"

namespace deltalab::sim {

/// Robot `index`'s config: the common one, with its ports moved up by `index` (port 0, a free
/// port, stays 0).
SimConfig robotConfig(const SimOptions& options, int index);

/// File descriptors the robots need at the least: per port a listening socket and one client,
/// plus a reserve for the process itself (its event loops, pipes, stdio).
long fileDescriptorsNeeded(const SimOptions& options);

/// Raises the soft RLIMIT_NOFILE to the hard limit (a lab of robots needs many sockets); false
/// with `error` naming the limit when even the hard limit is below fileDescriptorsNeeded().
bool raiseFileLimit(const SimOptions& options, QString* error);

/// Logs robot `number`'s warnings to stderr, and with `verbose` its clients coming and going,
/// from the robot's own thread (stdio is thread-safe; each line is one write).
void logRobot(VirtualRobotServer& robot, int number, bool verbose);

} // namespace deltalab::sim
