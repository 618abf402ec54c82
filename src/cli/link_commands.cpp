/// deltactl move / replay / monitor: the robot over Modbus TCP through RobotLink.
/// Each command validates everything first (exit 2, nothing sent), then runs an event loop
/// until the robot answers or the timeout expires (exit 3).

#include <ostream>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>

#include <deltalab/link/replay_driver.h>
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

/// Exit code for a target the robot refused. Exception 03 means the robot's own limits are
/// narrower than ours: bad input, as if we had caught it. Any other code (01 from a read-only
/// observer port, 02, 0B…) is the robot or the path to it failing us, not the user's input.
int exitForRefusal(int exceptionCode) {
    return exceptionCode == 3 ? kExitBadInput : kExitCommunication;
}

constexpr const char* kMoveUsage =
    "deltactl move A1 A2 A3 --host H --port P [--unit U] [--timeout S] [--geometry f,e,rf,re] "
    "[--limits MIN,MAX] [--word-order ABCD|CDAB|BADC|DCBA]";
constexpr const char* kReplayUsage =
    "deltactl replay FILE.csv --host H --port P [--unit U] [--timeout S] [--loops N] "
    "[--geometry f,e,rf,re] [--limits MIN,MAX]";
constexpr const char* kStopUsage =
    "deltactl stop --host H --port P [--unit U] [--timeout S] [--word-order ABCD|CDAB|BADC|DCBA]";
constexpr const char* kMonitorUsage =
    "deltactl monitor --host H --port P [--unit U] [--count N] [--poll MS] [--timeout S]";

/// The link's per-point and motion timeouts take int milliseconds; the bound on --timeout keeps
/// every value in range.
static_assert(kMaxTimeoutS * 1000.0 <= 2147483647.0, "--timeout's bound must fit an int of ms");

/// Runs an event loop until `done` is called or `timeoutMs` passes (0: no overall deadline);
/// returns done's exit code, or kExitCommunication on timeout.
class CommandLoop {
public:
    explicit CommandLoop(std::int64_t timeoutMs)
        : m_deadline([this] {
            m_timedOut = true;
            m_loop.exit(kExitCommunication);
        }) {
        if (timeoutMs > 0) {
            m_deadline.start(timeoutMs);
        }
    }
    void done(int code) { m_loop.exit(code); }
    int exec() { return m_loop.exec(); }
    bool timedOut() const { return m_timedOut; }
    QEventLoop& loop() { return m_loop; }

private:
    QEventLoop m_loop;
    Deadline m_deadline;
    bool m_timedOut = false;
};

/// A command's progress lines on `out`, flushed at most every kProgressFlushMs: a script reading
/// the pipe sees each line at most that late, and a replay of points the robot reaches at once
/// does not wake its reader for every line. The destructor flushes what is left.
class ProgressOut {
public:
    static constexpr int kProgressFlushMs = 100;

    explicit ProgressOut(std::ostream& out)
        : m_out(out) {
        m_timer.setSingleShot(true);
        QObject::connect(&m_timer, &QTimer::timeout, &m_timer, [this] { flush(); });
        m_sinceFlush.start();
    }
    ~ProgressOut() { m_out.flush(); }
    ProgressOut(const ProgressOut&) = delete;
    ProgressOut& operator=(const ProgressOut&) = delete;

    void line(const std::string& text) {
        m_out << text << '\n';
        const qint64 left = kProgressFlushMs - m_sinceFlush.elapsed();
        if (left <= 0) {
            flush();
        } else if (!m_timer.isActive()) {
            m_timer.start(static_cast<int>(left));
        }
    }

private:
    void flush() {
        m_timer.stop();
        m_out.flush();
        m_sinceFlush.restart();
    }

    std::ostream& m_out;
    QTimer m_timer;
    QElapsedTimer m_sinceFlush;
};

/// Most times the link may drop before the replay's current point is reached (counted from the
/// last point reached): a link that keeps coming back just long enough to resend the point
/// would otherwise keep a replay alive forever.
constexpr int kMaxOutagesPerPoint = 10;

/// "connecting (reason); last error: what the robot answered".
std::string describeLink(const link::RobotLink& l) {
    std::string text = link::toString(l.state());
    if (!l.stateReason().isEmpty()) {
        text += " (" + l.stateReason().toStdString() + ")";
    }
    if (!l.lastError().isEmpty() && !l.stateReason().contains(l.lastError())) {
        text += "; last error: " + l.lastError().toStdString();
    }
    return text;
}

/// A link that gives up (LinkState::Error: the robot's values cannot be trusted, or it gave up
/// reconnecting) ends the command with its reason: exit 3, never "reached".
void endOnLinkError(link::RobotLink& robot, QEventLoop& loop, std::ostream& err) {
    QObject::connect(&robot, &link::RobotLink::stateChanged, &loop,
                     [&loop, &err](link::LinkState state, const QString& reason) {
                         if (state == link::LinkState::Error) {
                             err << "error: " << reason.toStdString() << "\n";
                             loop.exit(kExitCommunication);
                         }
                     });
}

/// The link of a command that takes no positional arguments, only link options (and its
/// own, read by the caller from `args`); nullopt after saying what is wrong and the usage.
std::optional<LinkOptions> linkOnlyOptions(const CliArgs& args, const char* command,
                                           const char* usage, std::ostream& err) {
    if (!args.error().empty() || !args.positionals().empty()) {
        err << "error: "
            << (args.error().empty() ? std::string(command) + " takes no positional arguments"
                                     : args.error())
            << "\nusage: " << usage << "\n";
        return std::nullopt;
    }
    std::string error;
    auto link = linkOptionsFromArgs(args, 10.0, &error);
    if (!link) {
        err << "error: " << error << "\n";
    }
    return link;
}

} // namespace

int runMove(const Tokens& tokens, std::ostream& out, std::ostream& err) {
    const CliArgs args(tokens, robotCommandValueOptions({}), {});
    const auto options = robotCommandOptions(args, 3, "expected 3 angles", kMoveUsage, err);
    if (!options) {
        return kExitBadInput;
    }
    core::JointAngles target;
    for (std::size_t i = 0; i < 3; ++i) {
        if (!parseNumber(args.positionals()[i], &target[static_cast<Eigen::Index>(i)])) {
            err << "error: '" << args.positionals()[i] << "' is not a number\n";
            return kExitBadInput;
        }
    }
    const LinkOptions* link = &options->link;
    const core::DeltaKinematics kin(options->geometry);
    const core::FkResult fk = kin.forward(target);
    if (!fk.ok()) {
        err << "error: " << kin.describe(fk) << " (nothing sent)\n";
        return kExitBadInput;
    }

    AppGuard app;
    link::RobotLink robot(link::LinkThread::Caller);
    CommandLoop loop(link->timeoutMs());
    endOnLinkError(robot, loop.loop(), err);
    quint16 sequence = 0;
    bool sent = false;
    QObject::connect(&robot, &link::RobotLink::stateChanged, &loop.loop(),
                     [&](link::LinkState state, const QString&) {
                         if (state == link::LinkState::Connected && !sent) {
                             sent = true;
                             sequence =
                                 static_cast<quint16>(robot.lastFeedback().completedSequence + 1u);
                             if (sequence == 0) {
                                 sequence = 1;
                             }
                             robot.sendJointTarget(target, Eigen::Vector3d::Zero(), sequence);
                         }
                     });
    QObject::connect(&robot, &link::RobotLink::targetRefused, &loop.loop(),
                     [&](quint16, int code, const QString& reason) {
                         err << "error: the robot refused the target: exception " << code << " ("
                             << reason.toStdString() << ")\n";
                         loop.done(exitForRefusal(code));
                     });
    // The pose printed is the one read with the reached flag: that poll's feedback follows the
    // positionReached signal (the cached feedback is still the previous poll's before it).
    bool reached = false;
    QObject::connect(&robot, &link::RobotLink::positionReached, &loop.loop(),
                     [&](quint16 s) { reached = reached || s == sequence; });
    QObject::connect(&robot, &link::RobotLink::feedbackReceived, &loop.loop(),
                     [&](const link::RobotFeedback&) {
                         if (reached) {
                             loop.done(kExitOk);
                         }
                     });
    link::LinkSettings settings = link->settings;
    robot.connectTo(settings);
    const int code = loop.exec();
    if (code == kExitOk) {
        const link::RobotFeedback& f = robot.lastFeedback();
        const core::JointAngles shown = f.hasActuals ? f.anglesDeg : target;
        out << "reached " << formatValue(shown[0]) << ' ' << formatValue(shown[1]) << ' '
            << formatValue(shown[2]) << '\n';
    } else if (loop.timedOut()) {
        err << "error: timeout after " << formatValue(link->timeoutS)
            << " s: " << (sent ? "the target was not reached" : "no connection") << "; link "
            << describeLink(robot) << "\n";
    }
    return code;
}

int runReplay(const Tokens& tokens, std::ostream& out, std::ostream& err) {
    const CliArgs args(tokens, robotCommandValueOptions({"loops"}), {});
    const auto options = robotCommandOptions(args, 1, "expected one CSV file", kReplayUsage, err);
    if (!options) {
        return kExitBadInput;
    }
    const LinkOptions* link = &options->link;
    core::ReplayOptions replayOptions;
    replayOptions.autoResume = true; // a dropped link pauses; the replay goes on when it is back
    if (const auto loops = args.value("loops")) {
        double v = 0;
        if (!parseNumber(*loops, &v) || v < 1 || v > 1e6 || v != static_cast<unsigned>(v)) {
            err << "error: --loops '" << *loops << "' must be a whole number >= 1\n";
            return kExitBadInput;
        }
        replayOptions.loops = static_cast<unsigned>(v);
    }
    // The whole file, and every point's reachability, before anything is sent.
    const core::DeltaKinematics kin(options->geometry);
    const std::optional<core::PointList> points =
        readPointFile(args.positionals()[0], kin, out, err);
    if (!points) {
        return kExitBadInput;
    }
    if (points->empty()) {
        err << args.positionals()[0] << ": no points to replay\n";
        return kExitBadInput;
    }
    if (const auto problem = points->firstProblem(kin)) {
        err << args.positionals()[0] << ": " << problem->message << "\n";
        return kExitBadInput;
    }

    AppGuard app;
    link::RobotLink robot(link::LinkThread::Caller);
    // Connected before the driver's own handler, which may end the replay at once.
    int refusalCode = 0;
    QObject::connect(&robot, &link::RobotLink::targetRefused, &robot,
                     [&](quint16, int code, const QString&) { refusalCode = code; });
    link::ReplayDriver driver(robot);
    driver.setPointTimeout(static_cast<int>(link->timeoutMs()));
    // No overall deadline, so neither a long file nor many outages can end a replay that is
    // still reaching points. Every wait is bounded instead: connecting (connectDeadline), each
    // point from when it is sent and each outage until the link is back (the driver's
    // --timeout), and the outages before a point is reached (kMaxOutagesPerPoint).
    CommandLoop loop(0);
    endOnLinkError(robot, loop.loop(), err);
    ProgressOut progress(out);
    int outagesThisPoint = 0;
    bool started = false;
    QObject::connect(&robot, &link::RobotLink::stateChanged, &loop.loop(),
                     [&](link::LinkState state, const QString& reason) {
                         if (state == link::LinkState::Connected && !started) {
                             started = true;
                             const core::ReplayResult r = driver.start(*points, kin, replayOptions);
                             if (r != core::ReplayResult::Ok) {
                                 err << "error: " << driver.engine().error().message << "\n";
                                 loop.done(kExitBadInput);
                             }
                         } else if (started && state != link::LinkState::Connected) {
                             progress.line(std::string("link ") + link::toString(state) + ": " +
                                           reason.toStdString());
                         }
                     });
    QObject::connect(
        &driver, &link::ReplayDriver::replayEvent, &loop.loop(), [&](const core::ReplayEvent& e) {
            if (e.type == core::ReplayEventType::PointReached) {
                outagesThisPoint = 0;
            } else if (e.type == core::ReplayEventType::LinkLost &&
                       ++outagesThisPoint > kMaxOutagesPerPoint) {
                err << "error: the link dropped " << outagesThisPoint << " times before row "
                    << e.row + 1 << " was reached; link " << describeLink(robot) << "\n";
                loop.done(kExitCommunication);
            }
            if (e.type == core::ReplayEventType::PointReached ||
                e.type == core::ReplayEventType::Resumed) {
                progress.line(e.describe());
            }
        });
    QObject::connect(
        &driver, &link::ReplayDriver::replayEnded, &loop.loop(),
        [&](bool ok, const QString& message) {
            if (!ok) {
                err << "error: " << message.toStdString() << "\n";
            }
            const bool refused =
                driver.engine().error().kind == core::ReplayErrorKind::TargetRefused;
            loop.done(ok ? kExitOk : refused ? exitForRefusal(refusalCode) : kExitCommunication);
        });
    Deadline connectDeadline([&] {
        if (!started) {
            err << "error: no connection within " << formatValue(link->timeoutS) << " s; link "
                << describeLink(robot) << "\n";
            loop.done(kExitCommunication);
        }
    });
    connectDeadline.start(link->timeoutMs());
    robot.connectTo(link->settings);
    return loop.exec();
}

int runMonitor(const Tokens& tokens, std::ostream& out, std::ostream& err) {
    const CliArgs args(tokens, robotCommandValueOptions({"count"}), {});
    const auto link = linkOnlyOptions(args, "monitor", kMonitorUsage, err);
    if (!link) {
        return kExitBadInput;
    }
    long count = 0;
    if (const auto c = args.value("count")) {
        double v = 0;
        if (!parseNumber(*c, &v) || v < 1 || v != static_cast<long>(v)) {
            err << "error: --count '" << *c << "' must be a whole number >= 1\n";
            return kExitBadInput;
        }
        count = static_cast<long>(v);
    }

    AppGuard app;
    link::RobotLink robot(link::LinkThread::Caller);
    // Without --count it runs until interrupted; the timeout guards only the silence.
    QEventLoop loop;
    Deadline silence([&] {
        err << "error: no feedback for " << formatValue(link->timeoutS) << " s; link "
            << describeLink(robot) << "\n";
        loop.exit(kExitCommunication);
    });
    long printed = 0;
    QObject::connect(&robot, &link::RobotLink::feedbackReceived, &loop,
                     [&](const link::RobotFeedback& f) {
                         silence.start(link->timeoutMs());
                         if (robot.state() != link::LinkState::Connected) {
                             return; // the map-detection read: no coils in it yet
                         }
                         if (f.hasActuals) {
                             for (int i = 0; i < 3; ++i) {
                                 out << formatValue(f.anglesDeg[i]) << ' ';
                             }
                             for (int i = 0; i < 3; ++i) {
                                 out << formatValue(f.positionMm[i]) << ' ';
                             }
                         }
                         out << "reached=" << f.reached << " effector=" << f.effectorOn
                             << " sensor=" << f.sensor << "\n"
                             << std::flush;
                         if (count > 0 && ++printed >= count) {
                             loop.exit(kExitOk);
                         }
                     });
    endOnLinkError(robot, loop, err);
    silence.start(link->timeoutMs());
    robot.connectTo(link->settings);
    return loop.exec();
}

int runStop(const Tokens& tokens, std::ostream& out, std::ostream& err) {
    const CliArgs args(tokens, robotCommandValueOptions({}), {});
    const auto link = linkOnlyOptions(args, "stop", kStopUsage, err);
    if (!link) {
        return kExitBadInput;
    }

    AppGuard app;
    link::RobotLink robot(link::LinkThread::Caller);
    CommandLoop loop(link->timeoutMs());
    endOnLinkError(robot, loop.loop(), err);
    link::RobotLink::HoldMethod method = link::RobotLink::HoldMethod::None;
    core::JointAngles pose = core::JointAngles::Zero();
    QObject::connect(&robot, &link::RobotLink::stateChanged, &loop.loop(),
                     [&](link::LinkState state, const QString&) {
                         if (state != link::LinkState::Connected ||
                             method != link::RobotLink::HoldMethod::None) {
                             return;
                         }
                         pose = robot.lastFeedback().poseDeg().value_or(pose);
                         method = robot.hold();
                         if (method == link::RobotLink::HoldMethod::None) {
                             err << "error: the robot's pose is not known; nothing sent\n";
                             loop.done(kExitCommunication);
                         }
                     });
    QObject::connect(
        &robot, &link::RobotLink::holdDone, &loop.loop(), [&](bool ok, const QString& why) {
            if (!ok) {
                err << "error: the robot did not take the HOLD: " << why.toStdString() << "\n";
                loop.done(kExitCommunication);
                return;
            }
            if (method == link::RobotLink::HoldMethod::Coil) {
                out << "held (HOLD coil " << core::regs::kCoilHold << ")\n";
            } else {
                out << "held at " << formatValue(pose[0]) << ' ' << formatValue(pose[1]) << ' '
                    << formatValue(pose[2])
                    << " (sent as the target: the robot has no HOLD coil)\n";
            }
            loop.done(kExitOk);
        });
    robot.connectTo(link->settings);
    const int code = loop.exec();
    if (loop.timedOut()) {
        err << "error: timeout after " << formatValue(link->timeoutS) << " s: "
            << (method == link::RobotLink::HoldMethod::None ? "no connection"
                                                            : "the HOLD was not acknowledged")
            << "; link " << describeLink(robot) << "\n";
    }
    return code;
}

} // namespace deltalab::cli
