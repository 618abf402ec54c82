#pragma once

/// The deltactl binary run to completion by an end-to-end test (docs/design.md §8): its exit code
/// and what it printed. Needs DELTACTL_BINARY and a Qt event loop (the Qt test main).

#include <QFile>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include "program_run.h"

namespace deltalab::test {

/// Runs deltactl `args`, killed after `limitMs` (then err says so).
inline CommandRun deltactl(const QStringList& args, int limitMs = 30000) {
    return runProgram(QStringLiteral(DELTACTL_BINARY), args, limitMs);
}

/// Writes `content` to the file `name` in `dir` (a failure is a test failure); its path.
inline QString writeFile(const QTemporaryDir& dir, const QString& name, const QByteArray& content) {
    const QString path = dir.filePath(name);
    QFile f(path);
    const bool written = f.open(QIODevice::WriteOnly) && f.write(content) == content.size();
    EXPECT_TRUE(written) << path.toStdString();
    return path;
}

} // namespace deltalab::test
