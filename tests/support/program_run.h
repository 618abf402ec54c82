#pragma once

/// A program run to completion by an end-to-end test: its exit code and what it printed.
/// Needs a Qt event loop (the Qt test main).

#include <QElapsedTimer>
#include <QProcess>
#include <QProcessEnvironment>
#include <QSignalSpy>
#include <QString>
#include <QStringList>

namespace deltalab::test {

struct CommandRun {
    int code = -1; ///< exit code; -1 when it crashed or did not finish
    QString out;
    QString err;
    qint64 elapsedMs = 0; ///< from start to exit [ms]
};

/// Runs `program args` in `environment`, killed after `limitMs` (then err says so).
inline CommandRun
runProgram(const QString& program, const QStringList& args, int limitMs = 30000,
           const QProcessEnvironment& environment = QProcessEnvironment::systemEnvironment()) {
    QProcess process;
    process.setProcessEnvironment(environment);
    QSignalSpy finished(&process, &QProcess::finished);
    QElapsedTimer clock;
    clock.start();
    process.start(program, args);
    CommandRun run;
    if (!finished.wait(limitMs)) {
        process.kill();
        finished.wait(5000);
        run.err = QStringLiteral("%1 did not finish in %2 ms").arg(program).arg(limitMs);
        return run;
    }
    run.elapsedMs = clock.elapsed();
    run.code = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
    run.out = QString::fromUtf8(process.readAllStandardOutput());
    run.err = QString::fromUtf8(process.readAllStandardError());
    return run;
}

/// The non-empty lines of `text`.
inline QStringList lines(const QString& text) {
    return text.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
}

} // namespace deltalab::test
