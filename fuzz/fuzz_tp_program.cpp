/// libFuzzer target: the TP program lexer, parser, checker, printer and runner (on a dry-run
/// port, for a bounded simulated time) on arbitrary text. It must never crash; a program that
/// parses cleanly must print and re-parse to the same text. Dictionary: fuzz/tp_program.dict.

#include <cstdint>
#include <cstdlib>
#include <string_view>

#include <deltalab/core/delta_kinematics.h>
#include <deltalab/core/dry_run_port.h>
#include <deltalab/core/program_runner.h>
#include <deltalab/core/tp_checker.h>
#include <deltalab/core/tp_parser.h>
#include <deltalab/core/tp_printer.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace deltalab::core::tp;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const ParseResult parsed = TpParser::parse(text);
    (void)TpChecker::check(parsed);
    if (parsed.problems.empty()) {
        const std::string printed = TpPrinter::print(parsed.program);
        const ParseResult again = TpParser::parse(printed);
        if (!again.problems.empty() || TpPrinter::print(again.program) != printed) {
            std::abort(); // parse → print → parse must be a fixed point
        }
    }
    // The runner, as `deltactl run` would start it without the check: bounded simulated time.
    static const deltalab::core::DeltaKinematics kinematics;
    deltalab::core::DryRunPort port;
    ProgramRunner runner(port, kinematics);
    port.attach(&runner);
    if (runner.start(parsed.program, deltalab::core::PointList{}) == RunResult::Ok) {
        deltalab::core::DryRunPort::run(runner, port, 0.05, 2.0);
    }
    return 0;
}
