#include "link_options.h"

#include <cmath>

#include <QHostAddress>

#include "robot_options.h"

namespace deltalab::cli {

std::set<std::string> linkValueOptions() {
    return {"host", "port", "unit", "timeout", "word-order", "poll"};
}

std::set<std::string> robotCommandValueOptions(std::initializer_list<const char*> extra) {
    std::set<std::string> names = linkValueOptions();
    for (const auto& n : robotValueOptions()) {
        names.insert(n);
    }
    for (const char* n : extra) {
        names.insert(n);
    }
    return names;
}

std::optional<double> secondsFromArgs(const CliArgs& args, const std::string& name,
                                      double fallbackS, std::string* error) {
    const auto text = args.value(name);
    if (!text) {
        return fallbackS;
    }
    double v = 0;
    if (!parseNumber(*text, &v) || !(v > 0) || v > kMaxTimeoutS) {
        *error = "--" + name + " '" + *text + "' must be a positive number of seconds, at most " +
                 std::to_string(static_cast<int>(kMaxTimeoutS)) + " (one day)";
        return std::nullopt;
    }
    return v;
}

std::int64_t toMilliseconds(double seconds) {
    return std::llround(seconds * 1000.0);
}

std::optional<LinkOptions> linkOptionsFromArgs(const CliArgs& args, double defaultTimeoutS,
                                               std::string* error) {
    LinkOptions o;
    o.timeoutS = defaultTimeoutS;
    const auto host = args.value("host");
    const auto port = args.value("port");
    if (!host || !port) {
        *error = "--host and --port are required";
        return std::nullopt;
    }
    // IPv4 or IPv6 (::1, or [::1] as in a URL); the link adds the brackets it needs.
    QString address = QString::fromStdString(*host);
    if (address.startsWith(QLatin1Char('[')) && address.endsWith(QLatin1Char(']'))) {
        address = address.mid(1, address.size() - 2);
    }
    if (QHostAddress(address).isNull() && address != QLatin1String("localhost")) {
        *error = "--host '" + *host + "' is not an IP address (192.0.2.10, ::1 or [::1])";
        return std::nullopt;
    }
    o.settings.host = address;
    double v = 0;
    if (!parseNumber(*port, &v) || v < 1 || v > 65535 || v != static_cast<int>(v)) {
        *error = "--port '" + *port + "' must be a whole number 1..65535";
        return std::nullopt;
    }
    o.settings.port = static_cast<quint16>(v);
    if (const auto unit = args.value("unit")) {
        if (!parseNumber(*unit, &v) || v < 0 || v > 255 || v != static_cast<int>(v)) {
            *error = "--unit '" + *unit + "' must be a whole number 0..255";
            return std::nullopt;
        }
        o.settings.unitId = static_cast<quint8>(v);
    }
    const auto timeout = secondsFromArgs(args, "timeout", defaultTimeoutS, error);
    if (!timeout) {
        return std::nullopt;
    }
    o.timeoutS = *timeout;
    if (const auto poll = args.value("poll")) {
        if (!parseNumber(*poll, &v) || v < 5 || v > 10000) {
            *error = "--poll '" + *poll + "' must be 5..10000 ms";
            return std::nullopt;
        }
        o.settings.pollIntervalMs = static_cast<int>(v);
    }
    if (const auto order = args.value("word-order")) {
        const auto named = core::regs::wordOrderNamed(*order);
        if (!named) {
            *error = "--word-order '" + *order + "' must be " + core::regs::kWordOrderChoices;
            return std::nullopt;
        }
        o.settings.wordOrder = *named;
    }
    return o;
}

std::optional<RobotCommandOptions> robotCommandOptions(const CliArgs& args, std::ostream& err) {
    const auto geometry = commandGeometry(args, err);
    if (!geometry) {
        return std::nullopt;
    }
    std::string error;
    auto link = linkOptionsFromArgs(args, 30.0, &error);
    if (!link) {
        err << "error: " << error << "\n";
        return std::nullopt;
    }
    // The link checks the robot's x, y, z against this geometry's FK of its angles: a wrong
    // --word-order (or --geometry) is an error, never a "reached" with garbled values.
    link->settings.geometry = *geometry;
    return RobotCommandOptions{*geometry, *link};
}

std::optional<RobotCommandOptions> robotCommandOptions(const CliArgs& args, std::size_t positionals,
                                                       const char* expected, const char* usage,
                                                       std::ostream& err) {
    if (!args.error().empty() || args.positionals().size() != positionals) {
        err << "error: " << (args.error().empty() ? expected : args.error()) << "\nusage: " << usage
            << "\n";
        return std::nullopt;
    }
    return robotCommandOptions(args, err);
}

} // namespace deltalab::cli
