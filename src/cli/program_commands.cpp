/// deltactl check: the static check of a TP program (docs/design.md §7, §8), and deltactl run: the
/// same check, then the program on the robot through link::ProgramDriver.

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iomanip>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <utility>

#include <QCoreApplication>
#include <QEventLoop>
#include <QJsonDocument>
#include <QJsonObject>

#include <deltalab/core/delta_kinematics.h>
#include <deltalab/core/register_map.h>
#include <deltalab/core/text_file.h>
#include <deltalab/core/tp_checker.h>
#include <deltalab/core/tp_parser.h>
#include <deltalab/core/tp_printer.h>
#include <deltalab/link/program_driver.h>
#include <deltalab/link/robot_link.h>

#include "app_guard.h"
#include "cli_args.h"
#include "commands.h"
#include "deadline.h"
#include "link_options.h"
#include "point_file.h"
#include "robot_options.h"

namespace deltalab::cli {

namespace {

constexpr const char* kCheckUsage =
    "deltactl check PROGRAM.ls... [--points FILE.csv] [--lenient-calls] [--summary]";
constexpr const char* kRunUsage =
    "deltactl run PROGRAM.ls [--points FILE.csv] --host H --port P [--unit U] [--timeout S] "
    "[--time-limit S] [--report [--json]] [--geometry f,e,rf,re] [--limits MIN,MAX]";

/// Program files larger than this are refused rather than read into memory. [bytes]
constexpr std::size_t kMaxProgramBytes = 16u * 1024u * 1024u;

/// The whole program file; a FIFO, device or directory is refused before it is opened.
core::TextFileRead readProgram(const std::string& path) {
    return core::readTextFile(path, kMaxProgramBytes);
}

std::optional<std::string> readFile(const std::string& path) {
    core::TextFileRead file = readProgram(path);
    if (!file.ok()) {
        return std::nullopt;
    }
    return std::move(file.text);
}

/// The file of program `name` beside `program`: NAME.ls, name.ls or any case of it.
std::optional<std::filesystem::path> findProgram(const std::filesystem::path& folder,
                                                 const std::string& name) {
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
        const std::filesystem::path& p = entry.path();
        std::string ext = p.extension().string(), stem = p.stem().string();
        if (ext.size() != 3 || stem.size() != name.size()) {
            continue;
        }
        bool same = std::tolower(static_cast<unsigned char>(ext[1])) == 'l' &&
                    std::tolower(static_cast<unsigned char>(ext[2])) == 's';
        for (std::size_t i = 0; same && i < name.size(); ++i) {
            same = std::toupper(static_cast<unsigned char>(stem[i])) ==
                   std::toupper(static_cast<unsigned char>(name[i]));
        }
        if (same) {
            return p;
        }
    }
    return std::nullopt;
}

} // namespace

namespace {

/// A program file read, parsed and statically checked (with the files its CALLs name).
struct CheckedProgram {
    core::tp::ParseResult parsed;
    std::filesystem::path folder;
    core::PointList points;
};

/// One file's check: its parse, its problems (refused features only, when it has any) and
/// notes; `read` false when it cannot be read (why in `file`).
struct FileCheck {
    bool read = false;
    core::TextFileRead file;
    core::tp::ParseResult parsed;
    std::vector<core::tp::Problem> problems;
    std::filesystem::path folder;

    /// Why the file could not be read: "FILE: not a regular file" or "error: cannot read …".
    std::string unreadable(const std::string& path) const {
        if (file.status == core::TextFileStatus::NotRegularFile) {
            return path + ": " + file.describe(kMaxProgramBytes);
        }
        return "error: cannot read '" + path + "': " + file.describe(kMaxProgramBytes);
    }
};

FileCheck checkFile(const std::string& path, const core::PointList& points, bool lenientCalls) {
    FileCheck result;
    result.file = readProgram(path);
    if (!result.file.ok()) {
        return result;
    }
    const std::string text = std::move(result.file.text);
    result.read = true;
    result.folder = std::filesystem::path(path).parent_path().empty()
                        ? std::filesystem::path(".")
                        : std::filesystem::path(path).parent_path();
    core::tp::CheckOptions options;
    options.points = &points;
    options.lenientCalls = lenientCalls;
    const std::filesystem::path folder = result.folder;
    options.programExists = [folder](const std::string& name) {
        return findProgram(folder, name).has_value();
    };
    result.parsed = core::tp::TpParser::parse(text);
    result.problems = core::tp::TpChecker::check(result.parsed, options);
    return result;
}

/// Reads the options, points and program shared by check and run; false with the messages
/// written to `err` and `*code` set when anything is wrong (problems as FILE:LINE:COL). Notes
/// (empty rows skipped) go to `log`.
bool loadAndCheck(const CliArgs& args, std::ostream& log, std::ostream& err,
                  const core::DeltaKinematics& kinematics, CheckedProgram* out, int* code) {
    *code = kExitBadInput;
    if (const auto csv = args.value("points")) {
        std::optional<core::PointList> points = readPointFile(*csv, kinematics, log, err);
        if (!points) {
            return false;
        }
        out->points = std::move(*points);
    }
    const std::string& path = args.positionals()[0];
    FileCheck checked = checkFile(path, out->points, false);
    if (!checked.read) {
        err << checked.unreadable(path) << "\n";
        return false;
    }
    out->folder = checked.folder;
    out->parsed = std::move(checked.parsed);
    for (const core::tp::Problem& p : checked.problems) {
        err << path << ":" << p.toString() << "\n";
    }
    if (!checked.problems.empty()) {
        return false;
    }
    *code = kExitOk;
    return true;
}

/// What `check --summary` counts over the files.
struct CheckSummary {
    std::size_t files = 0, accepted = 0, refused = 0, failed = 0, unreadable = 0;
    std::map<std::string, std::size_t> refusedFeatures; ///< feature → files using it
    std::map<std::string, std::size_t> ignoredOptions;  ///< option → files using it

    void add(const FileCheck& c) {
        ++files;
        if (!c.read) {
            ++unreadable;
            return;
        }
        for (const core::tp::Problem& n : c.parsed.notes) {
            ++ignoredOptions[n.feature];
        }
        if (c.problems.empty()) {
            ++accepted;
            return;
        }
        const bool onlyRefused =
            std::all_of(c.problems.begin(), c.problems.end(), [](const core::tp::Problem& p) {
                return p.severity == core::tp::Severity::Unsupported;
            });
        ++(onlyRefused ? refused : failed);
        for (const core::tp::Problem& p : c.problems) {
            if (p.severity == core::tp::Severity::Unsupported) {
                ++refusedFeatures[p.feature];
            }
        }
    }

    void print(std::ostream& out) const {
        out << "summary: " << files << (files == 1 ? " file: " : " files: ") << accepted
            << " accepted, " << refused << " refused for features DeltaLab does not support, "
            << failed << " with errors";
        if (unreadable > 0) {
            out << ", " << unreadable << " unreadable";
        }
        out << "\n";
        const auto table = [&out](const char* title,
                                  const std::map<std::string, std::size_t>& counts) {
            if (counts.empty()) {
                return;
            }
            std::vector<std::pair<std::string, std::size_t>> rows(counts.begin(), counts.end());
            std::stable_sort(rows.begin(), rows.end(),
                             [](const auto& a, const auto& b) { return a.second > b.second; });
            out << title << " (files using it):\n";
            for (const auto& [name, n] : rows) {
                out << "  " << std::left << std::setw(32) << name << " " << n << "\n";
            }
        };
        table("not supported", refusedFeatures);
        table("ignored", ignoredOptions);
    }
};

/// Whether `deltactl run` prints a line when the statement starts.
bool printed(core::tp::StatementKind kind) {
    using core::tp::StatementKind;
    return kind == StatementKind::Motion || kind == StatementKind::Output ||
           kind == StatementKind::Call || kind == StatementKind::WaitCondition ||
           kind == StatementKind::WaitTime;
}

} // namespace

int runCheck(const Tokens& tokens, std::ostream& out, std::ostream& err) {
    std::set<std::string> valueOptions = robotValueOptions();
    valueOptions.insert("points");
    const CliArgs args(tokens, valueOptions, {"lenient-calls", "summary"});
    if (!args.error().empty()) {
        err << "error: " << args.error() << "\nusage: " << kCheckUsage << "\n";
        return kExitBadInput;
    }
    if (args.positionals().empty()) {
        err << "error: expected a program file\nusage: " << kCheckUsage << "\n";
        return kExitBadInput;
    }
    const auto geometry = commandGeometry(args, err);
    if (!geometry) {
        return kExitBadInput;
    }
    const core::DeltaKinematics kinematics(*geometry);
    core::PointList points;
    if (const auto csv = args.value("points")) {
        std::optional<core::PointList> read = readPointFile(*csv, kinematics, out, err);
        if (!read) {
            return kExitBadInput;
        }
        points = std::move(*read);
    }
    CheckSummary summary;
    bool allOk = true;
    for (const std::string& path : args.positionals()) {
        const FileCheck checked = checkFile(path, points, args.flag("lenient-calls"));
        summary.add(checked);
        if (!checked.read) {
            err << checked.unreadable(path) << "\n";
            allOk = false;
            continue;
        }
        for (const core::tp::Problem& n : checked.parsed.notes) {
            out << path << ":" << n.toString() << "\n";
        }
        for (const core::tp::Problem& p : checked.problems) {
            err << path << ":" << p.toString() << "\n";
        }
        if (checked.problems.empty()) {
            out << path << ": ok\n";
        }
        allOk = allOk && checked.problems.empty();
    }
    if (args.flag("summary")) {
        summary.print(out);
    }
    return allOk ? kExitOk : kExitBadInput;
}

namespace {

/// The registers `run --report` reads: placed, dropped, missed, collisions.
constexpr int kReportRegisters = core::regs::kInputCollisions - core::regs::kInputPlaced + 1;

/// `run --report`'s last line: "parts: placed N, dropped N, missed N, collisions N", or why
/// the robot could not say (a robot without the work cell answers exception 02). With `json`
/// one object: {"parts":{"placed":N,"dropped":N,"missed":N,"collisions":N}}, or
/// {"parts":null,"error":"…"}.
void printPartsReport(std::ostream& out, bool json, const QVector<quint16>& values, bool ok,
                      const std::string& why) {
    const bool known = ok && values.size() == kReportRegisters;
    const std::string error = why.empty() ? "no answer" : why;
    if (json) {
        QJsonObject line;
        if (known) {
            line[QStringLiteral("parts")] = QJsonObject{{QStringLiteral("placed"), values[0]},
                                                        {QStringLiteral("dropped"), values[1]},
                                                        {QStringLiteral("missed"), values[2]},
                                                        {QStringLiteral("collisions"), values[3]}};
        } else {
            line[QStringLiteral("parts")] = QJsonValue::Null;
            line[QStringLiteral("error")] = QString::fromStdString(error);
        }
        out << QJsonDocument(line).toJson(QJsonDocument::Compact).toStdString() << "\n";
        return;
    }
    if (!known) {
        out << "parts: unknown (" << error << ")\n";
        return;
    }
    out << "parts: placed " << values[0] << ", dropped " << values[1] << ", missed " << values[2]
        << ", collisions " << values[3] << "\n";
}

} // namespace

int runRun(const Tokens& tokens, std::ostream& out, std::ostream& err) {
    const CliArgs args(tokens, robotCommandValueOptions({"points", "time-limit"}),
                       {"report", "json"});
    const auto options = robotCommandOptions(args, 1, "expected one program file", kRunUsage, err);
    if (!options) {
        return kExitBadInput;
    }
    if (args.flag("json") && !args.flag("report")) {
        err << "error: --json formats the --report line; give both\n" << kRunUsage << "\n";
        return kExitBadInput;
    }
    const LinkOptions* link = &options->link;
    // --time-limit: the longest the program may run, from its start [s]; 0 = no limit.
    std::string error;
    const auto timeLimitS = secondsFromArgs(args, "time-limit", 0.0, &error);
    if (!timeLimitS) {
        err << "error: " << error << "\n";
        return kExitBadInput;
    }
    const core::DeltaKinematics kinematics(options->geometry);
    CheckedProgram checked;
    int code = kExitOk;
    if (!loadAndCheck(args, out, err, kinematics, &checked, &code)) {
        return code; // nothing sent: the robot was not even connected to
    }

    // Every program the run may show a line of: its file and its statements by line.
    struct Known {
        std::string path;
        core::tp::Program program;
    };
    std::map<std::string, Known> known;
    const std::string& mainPath = args.positionals()[0];
    const std::string mainName = checked.parsed.program.name;
    known[mainName] = {mainPath, checked.parsed.program};
    const std::filesystem::path folder = checked.folder;
    auto loader = [&known, folder](const std::string& name) -> std::optional<core::tp::Program> {
        const auto file = findProgram(folder, name);
        const std::optional<std::string> text = file ? readFile(file->string()) : std::nullopt;
        if (!text) {
            return std::nullopt;
        }
        core::tp::ParseResult parsed = core::tp::TpParser::parse(*text);
        if (!parsed.ok()) {
            return std::nullopt;
        }
        known[parsed.program.name.empty() ? name : parsed.program.name] = {file->string(),
                                                                           parsed.program};
        return parsed.program;
    };
    auto fileOf = [&](const std::string& program) {
        const auto it = known.find(program);
        return it == known.end() ? mainPath : it->second.path;
    };
    auto statementAt = [&](const std::string& program,
                           std::size_t line) -> const core::tp::Statement* {
        const auto it = known.find(program);
        if (it == known.end()) {
            return nullptr;
        }
        for (const core::tp::ProgramLine& l : it->second.program.lines) {
            if (l.statement.pos.line == line) {
                return &l.statement;
            }
        }
        return nullptr;
    };

    AppGuard app;
    link::RobotLink robot(link::LinkThread::Caller);
    link::ProgramDriver driver(robot, kinematics);
    driver.setMotionTimeout(static_cast<int>(link->timeoutMs())); // fits: --timeout is bounded
    QEventLoop loop;
    bool started = false;
    // --report: once the program has ended, what it did to the work cell's parts (input
    // registers kInputPlaced…kInputCollisions), then the exit code it ended with.
    const bool report = args.flag("report");
    quint64 reportRead = 0;
    int endCode = kExitOk;
    auto end = [&](int exitCode) {
        if (!report) {
            loop.exit(exitCode);
            return;
        }
        endCode = exitCode;
        reportRead = robot.readInputRegisters(core::regs::kInputPlaced, kReportRegisters);
    };
    QObject::connect(&robot, &link::RobotLink::inputRegistersRead, &loop,
                     [&](quint64 id, const QVector<quint16>& values, bool ok, const QString& why) {
                         if (id != reportRead || reportRead == 0) {
                             return;
                         }
                         printPartsReport(out, args.flag("json"), values, ok, why.toStdString());
                         loop.exit(endCode);
                     });
    // A program that never ends (a JMP loop, a WAIT for a signal that never comes) is aborted
    // at the limit — which also holds the robot where it is — and reported at its line.
    bool timeLimitReached = false;
    Deadline timeLimit([&] {
        timeLimitReached = true;
        driver.abort(); // ends the run through `finished`, synchronously
    });
    QObject::connect(&robot, &link::RobotLink::stateChanged, &loop,
                     [&](link::LinkState state, const QString& reason) {
                         if (state == link::LinkState::Error && !started) {
                             // The link gave up before the program began (the robot's
                             // values cannot be trusted): nothing ran.
                             err << "error: " << reason.toStdString() << "\n";
                             loop.exit(kExitCommunication);
                             return;
                         }
                         if (state != link::LinkState::Connected || started) {
                             return;
                         }
                         started = true;
                         if (driver.start(checked.parsed.program, checked.points, loader) !=
                             core::tp::RunResult::Ok) {
                             err << "error: the program could not start\n";
                             loop.exit(kExitCommunication);
                         } else if (*timeLimitS > 0) {
                             timeLimit.start(toMilliseconds(*timeLimitS));
                         }
                     });
    QObject::connect(&driver, &link::ProgramDriver::programEvent, &loop,
                     [&](const core::tp::RunEvent& e) {
                         if (e.type == core::tp::RunEventType::Message) {
                             out << e.pos.line << ": MESSAGE: " << e.message << "\n" << std::flush;
                             return;
                         }
                         if (e.type != core::tp::RunEventType::LineStarted) {
                             return;
                         }
                         const core::tp::Statement* s = statementAt(e.program, e.pos.line);
                         if (s && printed(s->kind())) {
                             out << (e.program == mainName ? "" : e.program + " ") << e.pos.line
                                 << ": " << core::tp::TpPrinter::statement(*s) << "\n"
                                 << std::flush;
                         }
                     });
    QObject::connect(
        &driver, &link::ProgramDriver::finished, &loop, [&](bool ok, const QString& message) {
            using Reason = link::ProgramDriver::EndReason;
            timeLimit.stop();
            if (ok) {
                out << "END: " << driver.runner().statementsExecuted() << " statements\n";
                end(kExitOk);
                return;
            }
            const core::tp::ProgramRunner& runner = driver.runner();
            const std::string where = fileOf(runner.currentProgram()) + ":" +
                                      std::to_string(runner.currentPosition().line) + ": ";
            if (timeLimitReached) {
                err << where << "the time limit of " << formatValue(*timeLimitS)
                    << " s was reached; the program was aborted\n";
                end(kExitCommunication);
                return;
            }
            switch (driver.endReason()) {
            case Reason::ProgramError: err << where << runner.error().message << "\n"; break;
            case Reason::LinkLost:
                err << where << runner.error().message;
                if (robot.state() == link::LinkState::Error) {
                    err << ": " << robot.stateReason().toStdString(); // why the link gave up
                }
                err << "\n";
                break;
            default: err << where << message.toStdString() << "\n"; break;
            }
            const bool communication =
                driver.endReason() == Reason::LinkLost || driver.endReason() == Reason::Timeout;
            end(communication ? kExitCommunication : kExitBadInput);
        });
    Deadline connectDeadline([&] {
        if (!started) {
            err << "error: no connection within " << formatValue(link->timeoutS) << " s; link "
                << link::toString(robot.state()) << " (" << robot.stateReason().toStdString()
                << ")";
            if (!robot.lastError().isEmpty() && !robot.stateReason().contains(robot.lastError())) {
                err << "; last error: " << robot.lastError().toStdString();
            }
            err << "\n";
            loop.exit(kExitCommunication);
        }
    });
    connectDeadline.start(link->timeoutMs());
    robot.connectTo(link->settings);
    return loop.exec();
}

} // namespace deltalab::cli
