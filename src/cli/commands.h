#pragma once

/// deltactl's subcommands. Each takes the tokens after its name, writes results to `out` and
/// messages to `err`, and returns the process exit code (docs/design.md §8).

#include <iosfwd>
#include <string>
#include <vector>

namespace deltalab::cli {

enum ExitCode : int {
    kExitOk = 0,
    kExitBadInput = 2,      ///< unreachable, outside limits, bad file or usage; nothing sent
    kExitCommunication = 3, ///< link failure or timeout
};

using Tokens = std::vector<std::string>;

int runFk(const Tokens& args, std::ostream& out, std::ostream& err);
int runIk(const Tokens& args, std::ostream& out, std::ostream& err);
int runWorkspace(const Tokens& args, std::ostream& out, std::ostream& err);
int runDemo(const Tokens& args, std::ostream& out, std::ostream& err);
int runMove(const Tokens& args, std::ostream& out, std::ostream& err);
int runReplay(const Tokens& args, std::ostream& out, std::ostream& err);
int runMonitor(const Tokens& args, std::ostream& out, std::ostream& err);
/// deltactl stop --host H --port P: HOLD (RobotLink::hold()): the HOLD coil on map version 2,
/// else the pose the robot reports sent as its target. Exit 0 once the robot acknowledged it,
/// 3 when it could not be sent or was refused.
int runStop(const Tokens& args, std::ostream& out, std::ostream& err);
/// deltactl check PROGRAM.ls [--points FILE.csv]: problems as FILE:LINE:COL: message, exit 2.
int runCheck(const Tokens& args, std::ostream& out, std::ostream& err);
/// deltactl run PROGRAM.ls [--points FILE.csv] --host H --port P [--timeout S]: the check, then
/// the program on the robot; one line per motion / I/O / wait statement started. Exit 0 at END,
/// 2 for a problem or a run-time error of the program (FILE:LINE: message), 3 for a link lost
/// or a target not reached within the timeout.
int runRun(const Tokens& args, std::ostream& out, std::ostream& err);

/// "%.3f" without a negative zero: the format every value is printed in.
std::string formatValue(double v);

} // namespace deltalab::cli
