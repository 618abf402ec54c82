#pragma once

/// For the fixed-length measurement programs (bench/lab, bench/classroom): what they read of
/// /proc about a process and the machine, their comma-separated count lists and their JSON file.
/// Linux only, as those programs are.

#include <cstdio>
#include <functional>
#include <string>
#include <unistd.h>
#include <vector>

#include <QByteArray>
#include <QFile>
#include <QList>
#include <QString>
#include <QStringList>

namespace deltalab::bench {

/// The text of a /proc file (empty when it cannot be read).
inline QByteArray procFile(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// The machine's 1-minute load average.
inline double loadAverage() {
    return procFile("/proc/loadavg").split(' ').value(0).toDouble();
}

/// utime + stime of a process [s] (0 when it is gone).
inline double cpuSeconds(qint64 pid) {
    const QByteArray text = procFile(QString("/proc/%1/stat").arg(pid));
    // The fields after the ")" that closes the command name, from field 3 (state) on.
    const QList<QByteArray> fields = text.mid(text.lastIndexOf(')') + 2).split(' ');
    if (fields.size() < 13) {
        return 0;
    }
    const double ticks = fields.at(11).toDouble() + fields.at(12).toDouble(); // utime, stime
    return ticks / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

/// "30,100,256" → {30, 100, 256}; *ok false for an empty list or a value that is not a whole
/// number ≥ 0.
inline std::vector<int> parseCounts(const QString& text, bool* ok) {
    std::vector<int> out;
    *ok = true;
    for (const QString& part : text.split(',', Qt::SkipEmptyParts)) {
        bool good = false;
        const int v = part.trimmed().toInt(&good);
        if (!good || v < 0) {
            *ok = false;
        }
        out.push_back(v);
    }
    *ok = *ok && !out.empty();
    return out;
}

/// Reads `value` into *out when it is a whole number from `low` to `high`.
inline bool intIn(const QString& value, int low, int high, int* out) {
    bool ok = false;
    const int v = value.toInt(&ok);
    if (!ok || v < low || v > high) {
        return false;
    }
    *out = v;
    return true;
}

/// What an option handler made of `--name value`.
enum class Option { Taken, Bad, Unknown };

/// What every fixed-length program is told: how long to warm up and measure, how many rounds,
/// where the JSON goes.
struct RunOptions {
    int warmupS = 3;  ///< --warmup [s]
    int seconds = 20; ///< --seconds: the measuring window per run [s]
    int rounds = 1;   ///< --rounds
    QString json;     ///< --json FILE; empty = none
};

/// Takes `--name value` when it is one of RunOptions'; Unknown for another name.
inline Option takeRunOption(const QString& name, const QString& value, RunOptions* o) {
    bool ok = true;
    if (name == "--seconds") {
        ok = intIn(value, 1, 3600, &o->seconds);
    } else if (name == "--warmup") {
        ok = intIn(value, 0, 600, &o->warmupS);
    } else if (name == "--rounds") {
        ok = intIn(value, 1, 100, &o->rounds);
    } else if (name == "--json") {
        o->json = value;
    } else {
        return Option::Unknown;
    }
    return ok ? Option::Taken : Option::Bad;
}

/// Walks `args` (the program's arguments after its name) as `--name value` pairs through
/// `take`; `--help` or `-h` prints `usage`. Returns the code main exits with — 0 after the
/// help, 2 after a message on stderr for a missing, bad or unknown option — or -1 to go on.
inline int parseOptions(const QStringList& args, const char* usage,
                        const std::function<Option(const QString&, const QString&)>& take) {
    for (qsizetype i = 0; i < args.size(); ++i) {
        const QString name = args.at(i);
        if (name == "--help" || name == "-h") {
            std::fputs(usage, stdout);
            return 0;
        }
        if (i + 1 >= args.size()) {
            std::fprintf(stderr, "%s needs a value\n", name.toUtf8().constData());
            return 2;
        }
        const QString value = args.at(++i);
        switch (take(name, value)) {
        case Option::Taken: break;
        case Option::Unknown:
            std::fprintf(stderr, "unknown argument %s (see --help)\n", name.toUtf8().constData());
            return 2;
        case Option::Bad:
            std::fprintf(stderr, "%s %s: bad value\n", name.toUtf8().constData(),
                         value.toUtf8().constData());
            return 2;
        }
    }
    return -1;
}

/// Writes `text` to `path` whole; false when it cannot.
inline bool writeWhole(const QString& path, const std::string& text) {
    QFile out(path);
    return out.open(QIODevice::WriteOnly | QIODevice::Truncate) &&
           out.write(text.data(), static_cast<qint64>(text.size())) ==
               static_cast<qint64>(text.size());
}

} // namespace deltalab::bench
