#include "sim_options.h"

#include <cmath>
#include <functional>
#include <iterator>

#include <deltalab/core/command_line.h>
#include <deltalab/sim/scene_presets.h>

namespace deltalab::sim {

namespace {

bool toNumber(const QString& text, double* out) {
    bool ok = false;
    const double v = text.toDouble(&ok);
    if (!ok || !std::isfinite(v)) {
        return false;
    }
    *out = v;
    return true;
}

bool toInteger(const QString& text, long long lo, long long hi, long long* out) {
    bool ok = false;
    const long long v = text.toLongLong(&ok);
    if (!ok || v < lo || v > hi) {
        return false;
    }
    *out = v;
    return true;
}

/// A value option that is a whole number from `min` to `max`; `expected` is the error's sentence.
struct IntegerOption {
    const char* name;
    long long min;
    long long max;
    const char* expected; ///< "%1" stands for `max`
    void (*set)(SimOptions&, long long);
};

const IntegerOption* findIntegerOption(const QString& name) {
    static const IntegerOption kOptions[] = {
        {"--port", 0, 65535, "expected a port from 0 to 65535",
         [](SimOptions& o, long long n) { o.config.port = static_cast<std::uint16_t>(n); }},
        {"--observer-port", 0, 65535, "expected a port from 0 to 65535",
         [](SimOptions& o, long long n) { o.config.observerPort = static_cast<std::uint16_t>(n); }},
        {"--instructor-port", 0, 65535, "expected a port from 0 to 65535",
         [](SimOptions& o, long long n) {
             o.config.instructorPort = static_cast<std::uint16_t>(n);
         }},
        {"--unit", 1, 247, "expected a unit id from 1 to 247",
         [](SimOptions& o, long long n) { o.config.unitId = static_cast<std::uint8_t>(n); }},
        {"--robots", 1, kMaxRobots, "expected 1 to %1 robots",
         [](SimOptions& o, long long n) { o.robots = static_cast<int>(n); }},
        {"--threads", 1, kMaxThreads, "expected 1 to %1 threads",
         [](SimOptions& o, long long n) { o.threads = static_cast<int>(n); }},
        {"--max-connections", 1, 1024, "expected 1 to 1024",
         [](SimOptions& o, long long n) { o.config.maxConnections = static_cast<int>(n); }},
        {"--frame-timeout-ms", 1, kMaxStreamTimeoutMs, "expected 1 to %1 ms",
         [](SimOptions& o, long long n) { o.config.frameTimeoutMs = static_cast<int>(n); }},
        {"--first-request-timeout-ms", 0, kMaxStreamTimeoutMs, "expected 0 (never) to %1 ms",
         [](SimOptions& o, long long n) { o.config.firstRequestTimeoutMs = static_cast<int>(n); }},
        {"--unread-timeout-ms", 1, kMaxStreamTimeoutMs, "expected 1 to %1 ms",
         [](SimOptions& o, long long n) { o.config.unreadTimeoutMs = static_cast<int>(n); }},
        {"--idle-timeout-ms", 0, kMaxIdleTimeoutMs, "expected 0 (never) to %1 ms",
         [](SimOptions& o, long long n) { o.config.idleTimeoutMs = static_cast<int>(n); }},
        {"--drop-after", 0, 65535, "expected a request count from 0 to 65535",
         [](SimOptions& o, long long n) {
             o.config.transport.dropAfterRequests = static_cast<std::uint16_t>(n);
         }},
        {"--delay-ms", 0, 60000, "expected 0 to 60000 ms",
         [](SimOptions& o, long long n) {
             o.config.transport.replyDelayMs = static_cast<std::uint16_t>(n);
         }},
        {"--exception-code", 1, 255, "expected an exception code from 1 to 255",
         [](SimOptions& o, long long n) {
             o.config.transport.exceptionCode = static_cast<std::uint8_t>(n);
         }},
        {"--stall-motor", 0, 3, "expected a joint 1 to 3 (0 = none)",
         [](SimOptions& o, long long n) {
             o.config.robot.faults.stalledJoint = static_cast<int>(n);
         }},
        {"--seed", 0, 4294967295LL, "expected a seed from 0 to 4294967295",
         [](SimOptions& o, long long n) {
             o.config.robot.faults.seed = static_cast<std::uint64_t>(n);
             o.config.transport.seed = static_cast<std::uint64_t>(n);
         }},
    };
    for (const IntegerOption& option : kOptions) {
        if (name == QLatin1String(option.name)) {
            return &option;
        }
    }
    return nullptr;
}

} // namespace

QString simUsage() {
    return QStringLiteral(
        "Usage: deltasim [--bind ADDR] [--port P|0] [--robots N] [OPTION]...\n"
        "\n"
        "A virtual delta robot serving the DeltaLab register map over Modbus TCP.\n"
        "Prints \"deltasim listening on ADDR:PORT\" (one line per robot) once it accepts\n"
        "connections, each followed by \"deltasim observer on ADDR:PORT\" and \"deltasim\n"
        "instructor on ADDR:PORT\" when it has those ports; stops cleanly on SIGINT/SIGTERM.\n"
        "\n"
        "  --bind ADDR            address to listen on (default 127.0.0.1)\n"
        "  --port P               TCP port (default 1502); 0 picks a free port\n"
        "  --observer-port P      also a read-only port on the same robot, for an instructor\n"
        "                         to watch: reads work, writes get exception 01 (default:\n"
        "                         none); 0 picks a free port; robot i gets P+i\n"
        "  --instructor-port P    also an instructor's port on the same robot: faults,\n"
        "                         parameters and HOLD are writable, the student's moves and\n"
        "                         outputs get exception 02 (default: none); 0 picks a free\n"
        "                         port; robot i gets P+i\n"
        "  --unit U               Modbus unit id (default 1); 0 and 255 are answered too\n"
        "  --speed F              simulated seconds per real second (default 1)\n"
        "  --instant              no dynamics: every target is reached at once\n"
        "  --config FILE.json     robot, server and fault settings (docs/register-map.md)\n"
        "  --scene NAME           the work cell: table (three parts and a bin), conveyor\n"
        "                         (a belt on DO[1], its photo-eye on DI[1], a bin) or empty\n"
        "                         (default: one part at (0, 0, -230) and nothing to hit)\n"
        "  --robots N             N independent robots on ports P, P+1, ... (default 1,\n"
        "                         at most 1000, as the file-descriptor limit allows)\n"
        "  --threads N            serve them from N worker threads (default: one per\n"
        "                         core); each robot stays in one thread\n"
        "  --max-connections N    clients per robot and port (default 16); more are refused\n"
        "  --frame-timeout-ms N   close a client whose current incomplete frame is N ms\n"
        "                         old (default 2000)\n"
        "  --idle-timeout-ms N    close a client that sends no request for N ms\n"
        "                         (default 300000 = 5 min; 0 = never)\n"
        "  --first-request-timeout-ms N\n"
        "                         close a client that sends no whole request within N ms\n"
        "                         of connecting (default 5000; 0 = never); at the cap a\n"
        "                         newcomer replaces the longest-idle such client\n"
        "  --unread-timeout-ms N  stop reading from a client with more than 16 KiB of\n"
        "                         unread replies; close it if none leaves for N ms\n"
        "                         (default 10000)\n"
        "  --word-order ORDER     float word order: ABCD (default), CDAB, BADC, DCBA\n"
        "  --verbose              log connections to stderr\n"
        "  -h, --help             print this help; --version: the version\n"
        "fault injection (also in the config's \"faults\"; readable at holding 190-201;\n"
        "observer and instructor connections are spared the transport faults):\n"
        "  --drop-after N         close a connection instead of answering request N+1\n"
        "  --delay-ms N           send every reply N ms late\n"
        "  --exception-rate F     answer this fraction (0-1) of requests with an exception\n"
        "  --exception-code C     ...this one (default 4, server device failure)\n"
        "  --stall-motor K        joint K (1-3) is jammed\n"
        "  --encoder-noise DEG    +-DEG of noise on every measured angle\n"
        "  --stuck-sensor on|off  the effector sensor is stuck\n"
        "  --seed N               seed of the fault randomness (deterministic per seed)\n");
}

namespace {

/// "--name", or the token as typed, in deltasim's wording of a command-line problem.
QString describe(const core::CommandLine& line) {
    const QString what = QString::fromStdString(line.offender());
    switch (line.problem()) {
    case core::CommandLineProblem::None: return {};
    case core::CommandLineProblem::UnknownOption:
    case core::CommandLineProblem::UnexpectedArgument:
        return "unknown argument '" + what + "' (see --help)";
    case core::CommandLineProblem::FlagWithValue: return what + " takes no value";
    case core::CommandLineProblem::MissingValue: return what + " needs a value";
    }
    return {};
}

} // namespace

SimOptions parseSimOptions(const QStringList& arguments) {
    SimOptions o;
    core::CommandLineSpec spec;
    spec.flags = {"instant", "verbose", "help", "version"};
    spec.aliases = {{'h', "help"}};
    spec.valueOptions = {"bind",
                         "port",
                         "observer-port",
                         "instructor-port",
                         "unit",
                         "speed",
                         "config",
                         "scene",
                         "robots",
                         "threads",
                         "max-connections",
                         "frame-timeout-ms",
                         "idle-timeout-ms",
                         "first-request-timeout-ms",
                         "unread-timeout-ms",
                         "word-order",
                         "drop-after",
                         "delay-ms",
                         "exception-rate",
                         "exception-code",
                         "stall-motor",
                         "encoder-noise",
                         "stuck-sensor",
                         "seed"};
    spec.positionals = false;
    std::vector<std::string> tokens;
    tokens.reserve(static_cast<std::size_t>(arguments.size()));
    for (const QString& a : arguments) {
        tokens.push_back(a.toStdString());
    }
    const core::CommandLine line(tokens, spec);
    if (line.problem() != core::CommandLineProblem::None) {
        o.error = describe(line);
        return o;
    }
    // --help and --version win wherever they stand; --config is read before the other flags.
    std::vector<std::pair<QString, QString>> given;
    for (const core::CommandLine::Option& option : line.options()) {
        given.emplace_back("--" + QString::fromStdString(option.name),
                           QString::fromStdString(option.value));
    }
    for (const auto& [name, value] : given) {
        if (name == "--help") {
            o.help = true;
            return o;
        }
        if (name == "--version") {
            o.version = true;
            return o;
        }
        if (name == "--config") {
            const SimConfigResult loaded = loadSimConfig(value, o.config);
            if (!loaded.ok()) {
                o.error = loaded.error;
                return o;
            }
            o.config = loaded.config;
            o.robots = o.config.robots; // --robots, wherever it stands, overrides it
        }
    }
    SimConfig& c = o.config;
    for (const auto& option : given) {
        // Plain references, not a structured binding: C++17 lambdas cannot capture those.
        const QString& name = option.first;
        const QString& value = option.second;
        auto bad = [&](const QString& what) { o.error = name + " " + value + ": " + what; };
        if (const IntegerOption* integer = findIntegerOption(name)) {
            long long n = 0;
            if (!toInteger(value, integer->min, integer->max, &n)) {
                const QString expected = QString::fromLatin1(integer->expected);
                bad(expected.contains("%1") ? expected.arg(integer->max) : expected);
                return o;
            }
            integer->set(o, n);
            continue;
        }
        double x = 0;
        if (name == "--bind") {
            const QHostAddress a(value);
            if (a.isNull()) {
                bad("expected an IP address such as 127.0.0.1");
                return o;
            }
            c.bind = a;
        } else if (name == "--speed") {
            if (!toNumber(value, &x) || x <= 0 || x > 1000) {
                bad("expected a time factor above 0 and at most 1000");
                return o;
            }
            c.timeFactor = x;
        } else if (name == "--scene") {
            const std::optional<ScenePreset> preset = scenePreset(value.toStdString());
            if (!preset) {
                bad("expected table, conveyor or empty");
                return o;
            }
            c.robot.scene = preset->scene;
            c.robot.objects = preset->parts;
        } else if (name == "--instant") {
            c.timeFactor = 0;
        } else if (name == "--word-order") {
            const auto order = core::regs::wordOrderNamed(value.toUpper().toStdString());
            if (!order) {
                bad(QStringLiteral("expected %1").arg(core::regs::kWordOrderChoices));
                return o;
            }
            c.wordOrder = *order;
        } else if (name == "--verbose") {
            o.verbose = true;
        } else if (name == "--exception-rate") {
            if (!toNumber(value, &x) || x < 0 || x > 1) {
                bad("expected a fraction from 0 to 1");
                return o;
            }
            c.transport.exceptionFraction = x;
        } else if (name == "--encoder-noise") {
            if (!toNumber(value, &x) || x < 0) {
                bad("expected a noise amplitude >= 0 [deg]");
                return o;
            }
            c.robot.faults.encoderNoiseDeg = x;
        } else if (name == "--stuck-sensor") {
            if (value == "on") {
                c.robot.faults.stuckSensor = ModelFaults::StuckSensor::StuckOn;
            } else if (value == "off") {
                c.robot.faults.stuckSensor = ModelFaults::StuckSensor::StuckOff;
            } else if (value == "none") {
                c.robot.faults.stuckSensor = ModelFaults::StuckSensor::None;
            } else {
                bad("expected on, off or none");
                return o;
            }
        }
    }
    if (o.robots > 1 && c.port != 0 && c.port + o.robots - 1 > 65535) {
        o.error = "--robots: the ports would run past 65535";
    }
    // Checked here, after the file and the flags, so that both are judged together: each run
    // of ports (one per robot) must fit below 65536 and overlap no other.
    struct PortRun {
        const char* option;
        const char* what;
        std::optional<std::uint16_t> first;
    };
    const PortRun runs[] = {{"--port", "robots'", c.port},
                            {"--observer-port", "observer", c.observerPort},
                            {"--instructor-port", "instructor", c.instructorPort}};
    auto fixed = [](const PortRun& r) { return r.first && *r.first != 0; };
    for (std::size_t i = 1; i < std::size(runs) && o.ok(); ++i) {
        const PortRun& run = runs[i];
        if (!fixed(run)) {
            continue;
        }
        const int first = *run.first;
        if (first + o.robots - 1 > 65535) {
            o.error = QString("%1: the %2 ports would run past 65535").arg(run.option, run.what);
            break;
        }
        for (std::size_t j = 0; j < i; ++j) {
            const PortRun& other = runs[j];
            const int start = fixed(other) ? int{*other.first} : 0;
            if (start != 0 && first < start + o.robots && start < first + o.robots) {
                o.error = QString("%1 %2: overlaps the %3 ports %4-%5")
                              .arg(run.option)
                              .arg(first)
                              .arg(other.what)
                              .arg(start)
                              .arg(start + o.robots - 1);
                break;
            }
        }
    }
    return o;
}

} // namespace deltalab::sim
