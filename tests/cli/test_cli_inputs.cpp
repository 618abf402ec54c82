/// deltactl refusing hostile input before it can hang or flood (docs/design.md §8), end to end
/// through the real binary: durations above the stated maximum, files that are not regular
/// files (a FIFO with no writer used to block in open() forever), huge bad CSV fields; and the
/// original tool's blank rows, skipped and counted. Nothing here needs a robot: every case ends
/// before one would be contacted (port 1 on 127.0.0.1 has nobody listening).

#include <sys/stat.h>

#include <QFile>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include "deltactl_process.h"

namespace {

using deltalab::test::CommandRun;
using deltalab::test::lines;

/// Each case should end at once; a hang is killed (and fails) after this long.
constexpr int kLimitMs = 20000;

const QStringList kNobody{QStringLiteral("--host"), QStringLiteral("127.0.0.1"),
                          QStringLiteral("--port"), QStringLiteral("1")};

class DeltactlInputs : public ::testing::Test {
protected:
    void SetUp() override { ASSERT_TRUE(dir.isValid()); }

    QString write(const QString& name, const QByteArray& content) {
        return deltalab::test::writeFile(dir, name, content);
    }
    QString fifo(const QString& name) {
        const QString path = dir.filePath(name);
        EXPECT_EQ(::mkfifo(QFile::encodeName(path).constData(), 0600), 0);
        return path;
    }

    QTemporaryDir dir;
};

struct DurationCase {
    const char* name;
    QStringList args; ///< after the command; files are created by the test
    const char* value;
};

class DeltactlDurations : public DeltactlInputs,
                          public ::testing::WithParamInterface<DurationCase> {};

TEST_P(DeltactlDurations, AboveTheMaximumExit2BeforeAnyConnection) {
    const DurationCase& c = GetParam();
    QStringList args = c.args;
    for (QString& a : args) {
        if (a == QStringLiteral("POINTS")) {
            a = write(QStringLiteral("p.csv"), "P[1],10,20,30,0,0,0,\n");
        } else if (a == QStringLiteral("PROGRAM")) {
            a = write(QStringLiteral("p.ls"), "J P[1] 50% FINE ;\nEND ;\n");
        }
    }
    const CommandRun run = deltalab::test::deltactl(args << QString::fromLatin1(c.value), kLimitMs);
    ASSERT_EQ(run.code, 2) << run.err.toStdString();
    EXPECT_TRUE(run.err.contains(QStringLiteral("' must be a positive number of seconds, at most "
                                                "86400 (one day)")))
        << run.err.toStdString();
    EXPECT_EQ(run.out, QString());
}

const QStringList kMove = QStringList{"move", "10", "20", "30"} + kNobody;
const QStringList kReplay = QStringList{"replay", "POINTS"} + kNobody;
const QStringList kMonitor = QStringList{"monitor"} + kNobody;
const QStringList kRun = QStringList{"run", "PROGRAM", "--points", "POINTS"} + kNobody;

INSTANTIATE_TEST_SUITE_P(
    Deltactl, DeltactlDurations,
    ::testing::Values(
        DurationCase{"MoveTimeout3000000", kMove + QStringList{"--timeout"}, "3000000"},
        DurationCase{"MoveTimeout1e300", kMove + QStringList{"--timeout"}, "1e300"},
        DurationCase{"ReplayTimeout1e300", kReplay + QStringList{"--timeout"}, "1e300"},
        DurationCase{"ReplayTimeoutJustAboveADay", kReplay + QStringList{"--timeout"}, "86400.5"},
        DurationCase{"MonitorTimeout3000000", kMonitor + QStringList{"--timeout"}, "3000000"},
        DurationCase{"RunTimeout1e300", kRun + QStringList{"--timeout"}, "1e300"},
        DurationCase{"RunTimeLimit3000000", kRun + QStringList{"--time-limit"}, "3000000"},
        DurationCase{"RunTimeLimitZero", kRun + QStringList{"--time-limit"}, "0"}),
    [](const ::testing::TestParamInfo<DurationCase>& c) { return std::string(c.param.name); });

TEST_F(DeltactlInputs, ReplayOfAFifoWithNoWriterIsRefusedAtOnce) {
    const QString path = fifo(QStringLiteral("points.csv"));
    const CommandRun run =
        deltalab::test::deltactl(QStringList{"replay", path} + kNobody, kLimitMs);
    EXPECT_EQ(run.code, 2) << run.err.toStdString();
    EXPECT_EQ(run.err, path + ": not a regular file\n");
}

TEST_F(DeltactlInputs, CheckAndRunRefuseAFifoForTheProgramOrThePoints) {
    const QString program = write(QStringLiteral("p.ls"), "J P[1] 50% FINE ;\nEND ;\n");
    const QString points = fifo(QStringLiteral("points.csv"));
    const QString fifoProgram = fifo(QStringLiteral("fifo.ls"));
    const struct {
        QStringList args;
        QString path;
    } cases[] = {
        {{"check", fifoProgram}, fifoProgram},
        {{"check", program, "--points", points}, points},
        {QStringList{"run", fifoProgram} + kNobody, fifoProgram},
        {QStringList{"run", program, "--points", points} + kNobody, points},
    };
    for (const auto& c : cases) {
        const CommandRun run = deltalab::test::deltactl(c.args, kLimitMs);
        EXPECT_EQ(run.code, 2) << c.args.join(' ').toStdString() << ": " << run.err.toStdString();
        EXPECT_EQ(run.err, c.path + ": not a regular file\n") << c.args.join(' ').toStdString();
    }
}

TEST_F(DeltactlInputs, ADeviceOrADirectoryIsNotAPointFile) {
    for (const QString& path : {QStringLiteral("/dev/zero"), dir.path()}) {
        const CommandRun run =
            deltalab::test::deltactl(QStringList{"replay", path} + kNobody, kLimitMs);
        EXPECT_EQ(run.code, 2) << run.err.toStdString();
        EXPECT_EQ(run.err, path + ": not a regular file\n");
    }
}

TEST_F(DeltactlInputs, AHugeBadFieldIsQuotedShortOnStderr) {
    // 15 MB in one field (the files may be up to 16 MB).
    QByteArray csv = "P[1],10,";
    csv += QByteArray(15 * 1024 * 1024, 'x');
    csv += ",30,0,0,0,\n";
    const QString path = write(QStringLiteral("big.csv"), csv);
    const CommandRun run =
        deltalab::test::deltactl(QStringList{"replay", path} + kNobody, kLimitMs);
    EXPECT_EQ(run.code, 2) << run.err.left(300).toStdString();
    EXPECT_LT(run.err.size(), 300) << run.err.left(300).toStdString();
    EXPECT_TRUE(run.err.startsWith(path + ":1: a2 \"" + QString(60, QLatin1Char('x')) +
                                   "...\" (15728640 bytes) is not a number"))
        << run.err.left(300).toStdString();
}

TEST_F(DeltactlInputs, TheOriginalToolsBlankRowsAreSkippedAndCounted) {
    const QString program = write(QStringLiteral("p.ls"), "J P[1] 50% FINE ;\nJ P[2] 50% FINE ;\n");
    const QString points = write(QStringLiteral("old.csv"), "P[1],10,20,30,0,0,0,\r\n"
                                                            " , , , , , ,\r\n"
                                                            "P[2],5,5,5,0,0,0,\r\n"
                                                            " , , , , , ,\r\n");
    const CommandRun run =
        deltalab::test::deltactl(QStringList{"check", program, "--points", points}, kLimitMs);
    EXPECT_EQ(run.code, 0) << run.err.toStdString();
    EXPECT_EQ(lines(run.out), (QStringList{points + ": skipped 2 empty rows", program + ": ok"}));
}

TEST_F(DeltactlInputs, APartlyEmptyRowIsStillAnError) {
    const QString program = write(QStringLiteral("p.ls"), "J P[1] 50% FINE ;\n");
    const QString points =
        write(QStringLiteral("old.csv"), "P[1],10,20,30,0,0,0,\n , ,20, , , ,\n");
    const CommandRun run =
        deltalab::test::deltactl(QStringList{"check", program, "--points", points}, kLimitMs);
    EXPECT_EQ(run.code, 2);
    EXPECT_EQ(run.err, points + ":2: a1 is empty\n");
}

} // namespace
