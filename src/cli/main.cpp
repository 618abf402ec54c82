/// deltactl — DeltaLab's command-line tool (docs/design.md §8).

#include <clocale>
#include <cstring>
#include <iostream>

#include <QCoreApplication>

#include <deltalab/version.h>

#include "app_guard.h"
#include "commands.h"

namespace {

// The --help text, also the man page (help2man): "  ITEM  description" rows, a long ITEM
// with its description on the next line.
constexpr const char* kUsage =
    "Usage: deltactl COMMAND [ARGS] [OPTIONS]\n"
    "DeltaLab's command line: delta-robot kinematics, and moves, replays and programs on any\n"
    "robot that speaks the DeltaLab Modbus TCP register map (deltasim, the pendant's robot).\n"
    "Angles are in degrees, positions in mm; negative numbers are values, not options.\n"
    "\n"
    "Commands:\n"
    "  fk A1 A2 A3            angles [deg] -> X Y Z [mm]\n"
    "  ik X Y Z               position [mm] -> A1 A2 A3 [deg]\n"
    "  workspace [--cell MM]  the reachable volume and z range, sampled in cells of MM\n"
    "  demo                   the default robot's kinematics at a glance\n"
    "  move A1 A2 A3 --host H --port P [--unit U] [--timeout S]\n"
    "                         move the robot and wait for \"position reached\"\n"
    "  replay FILE.csv --host H --port P [--timeout S] [--loops N]\n"
    "                         check a point list, then move to each point in turn\n"
    "  monitor --host H --port P [--count N] [--poll MS]\n"
    "                         print the robot's angles, position and flags live\n"
    "  stop --host H --port P [--unit U] [--timeout S]\n"
    "                         HOLD: halt the robot where it is (the HOLD coil; on a robot\n"
    "                         without one, its pose sent as the target)\n"
    "  check PROGRAM.ls [--points FILE.csv]\n"
    "                         static check of a program: FILE:LINE:COL: problem\n"
    "  run PROGRAM.ls [--points FILE.csv] --host H --port P [--timeout S] [--time-limit S]\n"
    "      [--report [--json]] check a program, then run it on the robot (--time-limit:\n"
    "                         stop it after S s; 0 = no limit; --report: end with\n"
    "                         \"parts: placed N, dropped N, missed N, collisions N\";\n"
    "                         --json: that line as one JSON object)\n"
    "\n"
    "Options:\n"
    "  --geometry f,e,rf,re   the robot's dimensions [mm] (default 457,115,112,232)\n"
    "  --limits MIN,MAX       joint limits [deg] (default -20,89)\n"
    "  --json                 print the result as JSON (fk, ik, workspace)\n"
    "  --host H, --port P     the robot's IP address and TCP port\n"
    "  --unit U               Modbus unit id (default 1)\n"
    "  --timeout S            how long to wait for the robot [s] (default 30; monitor:\n"
    "                         10 s of silence); --timeout and --time-limit: 86400 s at most\n"
    "  --word-order ORDER     float word order: ABCD (default), CDAB, BADC, DCBA\n"
    "  -h, --help             print this help\n"
    "  --version              print the version\n"
    "\n"
    "Exit codes: 0 ok, 2 bad input (unreachable, outside the limits, bad file or option:\n"
    "message on stderr, nothing sent), 3 communication failure or timeout.\n";

struct Command {
    const char* name;
    int (*run)(const deltalab::cli::Tokens&, std::ostream&, std::ostream&);
};

constexpr Command kCommands[] = {
    {"fk", deltalab::cli::runFk},
    {"ik", deltalab::cli::runIk},
    {"workspace", deltalab::cli::runWorkspace},
    {"demo", deltalab::cli::runDemo},
    {"move", deltalab::cli::runMove},
    {"replay", deltalab::cli::runReplay},
    {"monitor", deltalab::cli::runMonitor},
    {"stop", deltalab::cli::runStop},
    {"check", deltalab::cli::runCheck},
    {"run", deltalab::cli::runRun},
};

} // namespace

int main(int argc, char** argv) {
    if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
        (argc < 2 ? std::cerr : std::cout) << kUsage;
        return argc < 2 ? deltalab::cli::kExitBadInput : deltalab::cli::kExitOk;
    }
    if (std::strcmp(argv[1], "--version") == 0) {
        std::cout << "deltactl " << deltalab::kVersion << '\n';
        return deltalab::cli::kExitOk;
    }
    deltalab::cli::useQtEventLoop();
    QCoreApplication app(argc, argv); // the robot commands run an event loop
    // QCoreApplication adopts the user's locale; numbers are printed and parsed the C way.
    std::setlocale(LC_NUMERIC, "C");
    const deltalab::cli::Tokens tokens(argv + 2, argv + argc);
    for (const Command& c : kCommands) {
        if (std::strcmp(argv[1], c.name) == 0) {
            return c.run(tokens, std::cout, std::cerr);
        }
    }
    std::cerr << "error: unknown command '" << argv[1] << "'\n" << kUsage;
    return deltalab::cli::kExitBadInput;
}
