/// deltactl — DeltaLab's command-line tool (DESIGN.md §8).

#include <clocale>
#include <cstring>
#include <iostream>

#include <QCoreApplication>

#include "commands.h"

namespace {

constexpr const char* kUsage =
    "usage: deltactl COMMAND [ARGS]\n"
    "  fk A1 A2 A3 [--geometry f,e,rf,re] [--limits MIN,MAX] [--json]   angles [deg] -> X Y Z "
    "[mm]\n"
    "  ik X Y Z    [--geometry f,e,rf,re] [--limits MIN,MAX] [--json]   position [mm] -> A1 A2 A3 "
    "[deg]\n"
    "  workspace   [--geometry f,e,rf,re] [--limits MIN,MAX] [--cell MM] [--json]\n"
    "  demo        the default robot's kinematics at a glance\n"
    "  move A1 A2 A3 --host H --port P [--unit U] [--timeout S]   move and wait for reached\n"
    "  replay FILE.csv --host H --port P [--timeout S] [--loops N] validate, then replay\n"
    "  monitor --host H --port P [--count N] [--poll MS]           print live feedback\n"
    "  check PROGRAM.ls [--points FILE.csv]                        static check of a program\n"
    "  run PROGRAM.ls [--points FILE.csv] --host H --port P [--timeout S] [--time-limit S]\n"
    "                                                              check, then run it\n"
    "  (robot commands also take --geometry, --limits, --word-order ABCD|CDAB|BADC|DCBA;\n"
    "   --timeout and --time-limit are at most 86400 s)\n"
    "exit codes: 0 ok, 2 bad input (message on stderr), 3 communication failure\n";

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
    {"check", deltalab::cli::runCheck},
    {"run", deltalab::cli::runRun},
};

} // namespace

int main(int argc, char** argv) {
    if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
        (argc < 2 ? std::cerr : std::cout) << kUsage;
        return argc < 2 ? deltalab::cli::kExitBadInput : deltalab::cli::kExitOk;
    }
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
