#pragma once

/// The Classroom dashboard's roster: which robots a class has and where they answer, read from
/// a CSV file. Each line is one of
///
///     name,host,port[,instructor]             one robot: its observer port
///     host,first port,count[,instructor]      count robots on consecutive observer ports,
///                                             named "Robot 1", "Robot 2", … in roster order
///
/// where `instructor` is the robot's instructor port (for the expansion: the first one), or
/// an offset from the observer port written with a sign ("+100"); without it the dashboard can
/// watch the robot but not act on it. Blank lines and lines starting with '#' are skipped, and
/// so is a first line "name,host,port…" (a header). Hosts are IP addresses. Values may be
/// quoted ("Ada, B.").

#include <cstdint>
#include <vector>

#include <QString>

namespace deltalab::app {

struct RosterEntry {
    QString name;
    QString host;
    std::uint16_t observerPort = 0;
    std::uint16_t instructorPort = 0; ///< 0 = none
};

struct RosterResult {
    std::vector<RosterEntry> robots;
    /// "FILE:LINE: what is wrong" for the first bad line, or what went wrong reading the file;
    /// empty when the roster is good.
    QString error;
    bool ok() const { return error.isEmpty(); }
};

/// The most robots a roster may list.
constexpr int kMaxRosterRobots = 1000;

/// Reads roster `text`; `fileName` names it in the errors.
RosterResult parseRoster(const QString& text, const QString& fileName);
/// Reads the roster file at `path` (a regular file of at most 1 MiB).
RosterResult loadRoster(const QString& path);

} // namespace deltalab::app
