#pragma once

/// The deltactl binary run to completion by an end-to-end test (DESIGN.md §8): its exit code
/// and what it printed. Needs DELTACTL_BINARY and a Qt event loop (the Qt test main).

#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QSignalSpy>
#include <QString>
#include <QStringList>
#include <QTemporaryDir>
#include <gtest/gtest.h>

namespace deltalab::test {

struct CommandRun {
    int code = -1; ///< exit code; -1 when it crashed or did not finish
    QString out;
    QString err;
    qint64 elapsedMs = 0; ///< from start to exit [ms]
};

/// Runs deltactl `args`, killed after `limitMs` (then err says so).
inline CommandRun deltactl(const QStringList& args, int limitMs = 30000) {
    QProcess process;
    QSignalSpy finished(&process, &QProcess::finished);
    QElapsedTimer clock;
    clock.start();
    process.start(QStringLiteral(DELTACTL_BINARY), args);
    CommandRun run;
    if (!finished.wait(limitMs)) {
        process.kill();
        finished.wait(5000);
        run.err = QStringLiteral("deltactl did not finish in %1 ms").arg(limitMs);
        return run;
    }
    run.elapsedMs = clock.elapsed();
    run.code = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
    run.out = QString::fromUtf8(process.readAllStandardOutput());
    run.err = QString::fromUtf8(process.readAllStandardError());
    return run;
}

/// Writes `content` to the file `name` in `dir` (a failure is a test failure); its path.
inline QString writeFile(const QTemporaryDir& dir, const QString& name, const QByteArray& content) {
    const QString path = dir.filePath(name);
    QFile f(path);
    const bool written = f.open(QIODevice::WriteOnly) && f.write(content) == content.size();
    EXPECT_TRUE(written) << path.toStdString();
    return path;
}

/// The non-empty lines of `text`.
inline QStringList lines(const QString& text) {
    return text.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
}

} // namespace deltalab::test
