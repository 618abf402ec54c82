#include <QHostAddress>
#include <QStringList>

#include <deltalab/app/classroom_roster.h>
#include <deltalab/core/text_file.h>

namespace deltalab::app {

namespace {

constexpr std::size_t kMaxRosterBytes = 1024 * 1024;

/// The comma-separated fields of one line; a field in double quotes may hold commas, and ""
/// inside it stands for one quote.
QStringList fieldsOf(const QString& line) {
    QStringList fields;
    QString field;
    bool quoted = false;
    for (qsizetype i = 0; i < line.size(); ++i) {
        const QChar c = line[i];
        if (quoted) {
            if (c == QLatin1Char('"') && i + 1 < line.size() && line[i + 1] == QLatin1Char('"')) {
                field += c;
                ++i;
            } else if (c == QLatin1Char('"')) {
                quoted = false;
            } else {
                field += c;
            }
        } else if (c == QLatin1Char('"')) {
            quoted = true;
        } else if (c == QLatin1Char(',')) {
            fields << field.trimmed();
            field.clear();
        } else {
            field += c;
        }
    }
    fields << field.trimmed();
    return fields;
}

/// An IPv4 address in dotted form or an IPv6 address. (QHostAddress alone also takes a bare
/// number, "1602", as an IPv4 address, which would make a port look like a host.)
bool isHost(const QString& text) {
    const bool dotted = text.count(QLatin1Char('.')) == 3;
    return (dotted || text.contains(QLatin1Char(':'))) && !QHostAddress(text).isNull();
}

/// A port 1–65535, or 0.
std::uint16_t portOf(const QString& text) {
    bool ok = false;
    const uint v = text.toUInt(&ok);
    return ok && v >= 1 && v <= 65535 ? static_cast<std::uint16_t>(v) : 0;
}

/// The instructor port of a robot on `observer`: `text` as a port, or as a signed offset from
/// `observer`; 0 for an empty field. False when it is neither.
bool instructorPortOf(const QString& text, int observer, std::uint16_t* out) {
    *out = 0;
    if (text.isEmpty()) {
        return true;
    }
    bool ok = false;
    const int value = text.toInt(&ok);
    const bool offset = text.startsWith(QLatin1Char('+')) || text.startsWith(QLatin1Char('-'));
    const int port = offset ? observer + value : value;
    if (!ok || port < 1 || port > 65535 || port == observer) {
        return false;
    }
    *out = static_cast<std::uint16_t>(port);
    return true;
}

} // namespace

RosterResult parseRoster(const QString& text, const QString& fileName) {
    RosterResult result;
    const QStringList lines = text.split(QLatin1Char('\n'));
    auto fail = [&](int line, const QString& what) {
        result.robots.clear();
        result.error = QStringLiteral("%1:%2: %3").arg(fileName).arg(line).arg(what);
        return result;
    };
    int expanded = 0; // robots named "Robot N" so far
    for (qsizetype n = 0; n < lines.size(); ++n) {
        const int lineNumber = static_cast<int>(n) + 1;
        const QString line = lines[n].trimmed();
        if (line.isEmpty() || line.startsWith(QLatin1Char('#'))) {
            continue;
        }
        const QStringList f = fieldsOf(line);
        if (result.robots.empty() && f.size() >= 3 &&
            f[0].compare(QLatin1String("name"), Qt::CaseInsensitive) == 0 && !isHost(f[1])) {
            continue; // a header
        }
        if (f.size() < 3 || f.size() > 4) {
            return fail(lineNumber, QStringLiteral("expected name,host,port or host,first "
                                                   "port,count (and an instructor port), "
                                                   "got %1 fields")
                                        .arg(f.size()));
        }
        const QString instructor = f.size() == 4 ? f[3] : QString();
        if (isHost(f[1])) {
            // name,host,port[,instructor]
            RosterEntry e;
            e.name = f[0];
            e.host = f[1];
            e.observerPort = portOf(f[2]);
            if (e.name.isEmpty()) {
                return fail(lineNumber, QStringLiteral("the robot has no name"));
            }
            if (e.observerPort == 0) {
                return fail(lineNumber, QStringLiteral("port '%1': expected 1 to 65535").arg(f[2]));
            }
            if (!instructorPortOf(instructor, e.observerPort, &e.instructorPort)) {
                return fail(lineNumber, QStringLiteral("instructor port '%1': expected a port "
                                                       "or an offset such as +100")
                                            .arg(instructor));
            }
            result.robots.push_back(e);
        } else if (isHost(f[0])) {
            // host,first port,count[,instructor]
            const std::uint16_t first = portOf(f[1]);
            bool ok = false;
            const int count = f[2].toInt(&ok);
            if (first == 0) {
                return fail(lineNumber,
                            QStringLiteral("first port '%1': expected 1 to 65535").arg(f[1]));
            }
            if (!ok || count < 1 || first + count - 1 > 65535) {
                return fail(lineNumber, QStringLiteral("count '%1': expected 1 robot or more, "
                                                       "their ports up to 65535")
                                            .arg(f[2]));
            }
            std::uint16_t firstInstructor = 0;
            if (!instructorPortOf(instructor, first, &firstInstructor) ||
                (firstInstructor != 0 && firstInstructor + count - 1 > 65535)) {
                return fail(lineNumber, QStringLiteral("instructor port '%1': expected a port "
                                                       "or an offset such as +100")
                                            .arg(instructor));
            }
            if (static_cast<int>(result.robots.size()) + count > kMaxRosterRobots) {
                return fail(lineNumber,
                            QStringLiteral("more than %1 robots").arg(kMaxRosterRobots));
            }
            for (int i = 0; i < count; ++i) {
                RosterEntry e;
                e.name = QStringLiteral("Robot %1").arg(++expanded);
                e.host = f[0];
                e.observerPort = static_cast<std::uint16_t>(first + i);
                e.instructorPort =
                    firstInstructor != 0 ? static_cast<std::uint16_t>(firstInstructor + i) : 0;
                result.robots.push_back(e);
            }
        } else {
            return fail(lineNumber, QStringLiteral("no IP address: expected name,host,port or "
                                                   "host,first port,count"));
        }
        if (static_cast<int>(result.robots.size()) > kMaxRosterRobots) {
            return fail(lineNumber, QStringLiteral("more than %1 robots").arg(kMaxRosterRobots));
        }
    }
    if (result.robots.empty()) {
        result.error = QStringLiteral("%1: no robots").arg(fileName);
    }
    return result;
}

RosterResult loadRoster(const QString& path) {
    const core::TextFileRead read = core::readTextFile(path.toStdString(), kMaxRosterBytes);
    if (!read.ok()) {
        RosterResult result;
        result.error = QStringLiteral("%1: %2").arg(
            path, QString::fromStdString(read.describe(kMaxRosterBytes)));
        return result;
    }
    return parseRoster(
        QString::fromUtf8(read.text.data(), static_cast<qsizetype>(read.text.size())), path);
}

} // namespace deltalab::app
