/// deltactl run end to end (docs/design.md §8): the real deltactl binary runs the shipped example
/// programs (resources/programs) on the real deltasim program started by the test, both on
/// 127.0.0.1. Exit codes: 0 at END, 2 for a program problem (nothing sent), 3 for a link lost.

#include <QElapsedTimer>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>

#include "deltactl_process.h"
#include "peer_process.h"

namespace {

const QString kPrograms = QStringLiteral(DELTALAB_PROGRAMS_DIR);

using deltalab::test::CommandRun;
using deltalab::test::lines;

/// A program run may take longer than a single move or replay.
constexpr int kRunLimitMs = 60000;

CommandRun deltactl(const QStringList& args) {
    return deltalab::test::deltactl(args, kRunLimitMs);
}

/// What `deltactl run square.ls` prints: each of its moves, then the end.
const QStringList kSquareTrace{
    "7: J P[1:Corner A] 50% FINE",        "8: L P[2:Corner B] 100mm/sec CNT50",
    "9: L P[3:Corner C] 100mm/sec CNT50", "10: L P[4:Corner D] 6000cm/min CNT50",
    "11: L P[1:Corner A] 100mm/sec FINE", "END: 8 statements"};

class DeltactlRun : public ::testing::Test {
protected:
    /// deltasim --instant, with a --config file when `configJson` is given, and `extra`
    /// arguments.
    void startRobot(const QByteArray& configJson = {}, const QString& speed = {},
                    const QStringList& extra = {}) {
        QStringList args = QStringList{QStringLiteral("--port"), QStringLiteral("0"),
                                       QStringLiteral("--verbose")} +
                           extra;
        if (speed.isEmpty()) {
            args << QStringLiteral("--instant");
        } else {
            args << QStringLiteral("--speed") << speed;
        }
        if (!configJson.isEmpty()) {
            const QString path = write(QStringLiteral("robot.json"), configJson);
            args << QStringLiteral("--config") << path;
        }
        ASSERT_TRUE(robot.start(QStringLiteral(DELTASIM_BINARY), args))
            << robot.log().toStdString();
    }

    QStringList at(const QString& timeoutS = QStringLiteral("10")) const {
        return {QStringLiteral("--host"),    QStringLiteral("127.0.0.1"),
                QStringLiteral("--port"),    QString::number(robot.port()),
                QStringLiteral("--timeout"), timeoutS};
    }

    QString write(const QString& name, const QByteArray& content) {
        return deltalab::test::writeFile(dir, name, content);
    }

    /// A one-move program to (0, 0, −300): 10 mm inside the table scene's table.
    QString intoTable() {
        return write(QStringLiteral("into_table.ls"),
                     "/PROG INTO_TABLE\n/MN\n 1: J P[1] 50% FINE ;\n/POS\nP[1]{\n GP1:\n UF : 0, "
                     "UT : 0,\n J1 = 73.951 deg, J2 = 73.951 deg, J3 = 73.951 deg\n};\n/END\n");
    }

    int connections() {
        QTest::qWait(50);
        return static_cast<int>(robot.log().count(QStringLiteral(" connected")));
    }

    deltalab::test::PeerProcess robot;
    QTemporaryDir dir;
};

TEST_F(DeltactlRun, SquareRunsItsFourLMovesToEnd) {
    ASSERT_NO_FATAL_FAILURE(startRobot());
    const CommandRun run = deltactl(QStringList{"run", kPrograms + "/square.ls"} + at());
    EXPECT_EQ(run.code, 0) << run.err.toStdString();
    EXPECT_EQ(lines(run.out), kSquareTrace) << run.out.toStdString();
}

TEST_F(DeltactlRun, ABusyRobotDelaysTheProgramButSkipsNoMove) {
    // A fifth of all requests, targets included, answered 06 (server busy): each refused
    // target is sent again, never dropped and never taken for a refusal.
    ASSERT_NO_FATAL_FAILURE(
        startRobot(R"({"faults": {"exceptionFraction": 0.2, "exceptionCode": 6, "seed": 7}})"));
    const CommandRun run = deltactl(QStringList{"run", kPrograms + "/square.ls"} + at());
    EXPECT_EQ(run.code, 0) << run.err.toStdString();
    EXPECT_EQ(lines(run.out), kSquareTrace) << run.out.toStdString();
}

TEST_F(DeltactlRun, CounterLoopMakesFiveStrokesAndEnds) {
    ASSERT_NO_FATAL_FAILURE(startRobot());
    const CommandRun run = deltactl(QStringList{"run", kPrograms + "/counter_loop.ls"} + at());
    EXPECT_EQ(run.code, 0) << run.err.toStdString();
    EXPECT_EQ(run.out.count(QStringLiteral("J P[2:Right] 80% CNT100")), 5) << run.out.toStdString();
    EXPECT_TRUE(run.out.endsWith(QStringLiteral("16: J P[1:Left] 50% FINE\nEND: 32 statements\n")))
        << run.out.toStdString();
}

TEST_F(DeltactlRun, PickAndPlaceMovesThreePartsWhileTheSensorSeesThem) {
    // The sensor held on (a fault of the sim): every WAIT RI[1]=ON goes on at once.
    ASSERT_NO_FATAL_FAILURE(startRobot(R"({"faults": {"stuckSensor": "on"}})"));
    const CommandRun run = deltactl(QStringList{"run", kPrograms + "/pick_and_place.ls"} + at());
    EXPECT_EQ(run.code, 0) << run.err.toStdString();
    EXPECT_EQ(run.out.count(QStringLiteral("RO[1]=ON")), 3) << run.out.toStdString();
    EXPECT_EQ(run.out.count(QStringLiteral("L P[5:Place] 50mm/sec FINE Offset,PR[2]")), 3);
    EXPECT_FALSE(run.out.contains(QStringLiteral("MESSAGE"))) << run.out.toStdString();
    EXPECT_TRUE(run.out.endsWith(QStringLiteral("END: 60 statements\n"))) << run.out.toStdString();
}

TEST_F(DeltactlRun, PickAndPlacePutsTheTableScenesThreePartsIntoTheBin) {
    // The real dynamics (on a clock four times real time): the suction grips each part where
    // the sensor sees it, carries it over the bin's rim and lets it fall inside.
    ASSERT_NO_FATAL_FAILURE(startRobot({}, QStringLiteral("4"), {"--scene", "table"}));
    const CommandRun run =
        deltactl(QStringList{"run", kPrograms + "/pick_and_place.ls", "--report"} + at());
    EXPECT_EQ(run.code, 0) << run.err.toStdString();
    EXPECT_EQ(run.out.count(QStringLiteral("RO[1]=ON")), 3) << run.out.toStdString();
    EXPECT_FALSE(run.out.contains(QStringLiteral("MESSAGE"))) << run.out.toStdString();
    EXPECT_TRUE(run.out.endsWith(
        QStringLiteral("END: 60 statements\nparts: placed 3, dropped 0, missed 0, collisions 0\n")))
        << run.out.toStdString();
}

TEST_F(DeltactlRun, ConveyorPicksThreePartsAtThePhotoEyeAndMissesNone) {
    // The belt runs while the robot waits over the station and stops when a part breaks the
    // photo-eye's beam; the part is picked where it stopped (a clock twice real time).
    ASSERT_NO_FATAL_FAILURE(startRobot({}, QStringLiteral("2"), {"--scene", "conveyor"}));
    const CommandRun run =
        deltactl(QStringList{"run", kPrograms + "/conveyor.ls", "--report"} + at());
    EXPECT_EQ(run.code, 0) << run.err.toStdString();
    EXPECT_EQ(run.out.count(QStringLiteral("RO[1]=ON")), 3) << run.out.toStdString();
    EXPECT_FALSE(run.out.contains(QStringLiteral("MESSAGE"))) << run.out.toStdString();
    EXPECT_TRUE(run.out.endsWith(
        QStringLiteral("END: 65 statements\nparts: placed 3, dropped 0, missed 0, collisions 0\n")))
        << run.out.toStdString();
}

TEST_F(DeltactlRun, AMoveIntoTheTableEndsTheProgramAtTheCollisionAndTheReportCountsIt) {
    // (0, 0, −300): 10 mm inside the table scene's table. The robot stops at its top; the
    // program ends there with what was hit (exit 2: the program's fault), long before the
    // motion timeout, and the report counts the collision.
    ASSERT_NO_FATAL_FAILURE(startRobot({}, {}, {"--scene", "table"}));
    const QString program = intoTable();
    const CommandRun run =
        deltactl(QStringList{"run", program, "--report"} + at(QStringLiteral("20")));
    EXPECT_EQ(run.code, 2) << run.err.toStdString();
    EXPECT_TRUE(run.err.contains(QStringLiteral(
        "into_table.ls:3: line 3: the robot stopped: effector hit the table at z = -300.0 mm")))
        << run.err.toStdString();
    EXPECT_TRUE(
        run.out.endsWith(QStringLiteral("parts: placed 0, dropped 0, missed 0, collisions 1\n")))
        << run.out.toStdString();
}

TEST_F(DeltactlRun, TheJsonReportIsOneObjectWithTheFourCounters) {
    ASSERT_NO_FATAL_FAILURE(startRobot({}, {}, {"--scene", "table"}));
    const QString program = intoTable();
    const CommandRun run =
        deltactl(QStringList{"run", program, "--report", "--json"} + at(QStringLiteral("20")));
    EXPECT_EQ(run.code, 2) << run.err.toStdString();
    const QStringList outLines = run.out.trimmed().split(QLatin1Char('\n'));
    QJsonParseError error;
    const QJsonDocument last = QJsonDocument::fromJson(outLines.last().toUtf8(), &error);
    ASSERT_EQ(error.error, QJsonParseError::NoError) << run.out.toStdString();
    const QJsonObject parts = last.object().value(QStringLiteral("parts")).toObject();
    EXPECT_EQ(parts.value(QStringLiteral("placed")).toInt(-1), 0);
    EXPECT_EQ(parts.value(QStringLiteral("dropped")).toInt(-1), 0);
    EXPECT_EQ(parts.value(QStringLiteral("missed")).toInt(-1), 0);
    EXPECT_EQ(parts.value(QStringLiteral("collisions")).toInt(-1), 1);
}

TEST_F(DeltactlRun, JsonWithoutReportIsRefusedBeforeTheRobotIsContacted) {
    ASSERT_NO_FATAL_FAILURE(startRobot());
    const CommandRun run =
        deltactl(QStringList{"run", intoTable(), "--json"} + at(QStringLiteral("5")));
    EXPECT_EQ(run.code, 2);
    EXPECT_TRUE(run.err.contains(QStringLiteral("--json formats the --report line")))
        << run.err.toStdString();
    EXPECT_EQ(connections(), 0);
}

TEST_F(DeltactlRun, ThesisExampleLoopsOnTheRobotUntilStopped) {
    ASSERT_NO_FATAL_FAILURE(startRobot());
    // JMP LBL[1] forever: it runs until killed, three rounds here.
    QProcess process;
    process.start(QStringLiteral(DELTACTL_BINARY),
                  QStringList{"run", kPrograms + "/thesis_example.ls", "--points",
                              kPrograms + "/thesis_points.csv"} +
                      at());
    QString out;
    const bool looped = QTest::qWaitFor(
        [&] {
            out += QString::fromUtf8(process.readAllStandardOutput());
            return out.count(QStringLiteral("8: L P[2] 100mm/sec FINE")) >= 3;
        },
        30000);
    process.kill();
    process.waitForFinished(5000);
    ASSERT_TRUE(looped) << out.toStdString()
                        << QString::fromUtf8(process.readAllStandardError()).toStdString();
    EXPECT_TRUE(
        out.startsWith(QStringLiteral("4: J P[1:Perch] 50% CNT100\n5: RO[1]=ON\n6: RO[2]=OFF\n"
                                      "7: RO[3]=ON\n8: L P[2] 100mm/sec FINE\n4: J P[1:Perch]")))
        << out.toStdString();
}

TEST_F(DeltactlRun, AStaticProblemExits2WithFileLineColumnAndSendsNothing) {
    ASSERT_NO_FATAL_FAILURE(startRobot());
    const int before = connections();
    const CommandRun run = deltactl(QStringList{"run", kPrograms + "/thesis_example.ls"} + at());
    EXPECT_EQ(run.code, 2);
    EXPECT_TRUE(run.err.startsWith(kPrograms + "/thesis_example.ls:4:6: P[1] is not taught"))
        << run.err.toStdString();
    EXPECT_TRUE(run.out.isEmpty()) << run.out.toStdString();
    EXPECT_EQ(connections(), before) << robot.log().toStdString();
}

TEST_F(DeltactlRun, AnLPathLeavingTheWorkspaceExits2AtItsLine) {
    ASSERT_NO_FATAL_FAILURE(startRobot());
    const QString path =
        write(QStringLiteral("bad_line.ls"),
              "/PROG BAD_LINE\n/MN\n 1: J P[1] 100% FINE ;\n 2: L P[2] 100mm/sec FINE ;\n"
              "/POS\n"
              "P[1]{\n GP1:\n UF : 0, UT : 0,\n X = -50 mm, Y = -30 mm, Z = -110 mm\n};\n"
              "P[2]{\n GP1:\n UF : 0, UT : 0,\n X = 50 mm, Y = -30 mm, Z = -110 mm\n};\n"
              "/END\n");
    const CommandRun run = deltactl(QStringList{"run", path} + at());
    EXPECT_EQ(run.code, 2) << run.err.toStdString();
    EXPECT_TRUE(run.err.startsWith(path + ":4: position not reachable")) << run.err.toStdString();
    EXPECT_EQ(lines(run.out), (QStringList{"3: J P[1] 100% FINE", "4: L P[2] 100mm/sec FINE"}))
        << run.out.toStdString();
}

TEST_F(DeltactlRun, ALinkLostMidMoveExits3AtItsLine) {
    ASSERT_NO_FATAL_FAILURE(startRobot({}, QStringLiteral("1")));
    const QString path = write(QStringLiteral("slow.ls"), "J P[1] 2% FINE ;\nEND ;\n");
    const QString points = write(QStringLiteral("points.csv"), "P[1],60,60,60,0,0,0,\n");
    QProcess process;
    QSignalSpy finished(&process, &QProcess::finished);
    process.start(QStringLiteral(DELTACTL_BINARY),
                  QStringList{"run", path, "--points", points} + at());
    QString out;
    ASSERT_TRUE(QTest::qWaitFor(
        [&] {
            out += QString::fromUtf8(process.readAllStandardOutput());
            return out.contains(QStringLiteral("1: J P[1] 2% FINE"));
        },
        10000))
        << out.toStdString();
    QTest::qWait(300); // the target is on its way
    robot.kill();
    ASSERT_TRUE(finished.wait(15000));
    EXPECT_EQ(process.exitCode(), 3);
    const QString err = QString::fromUtf8(process.readAllStandardError());
    EXPECT_TRUE(err.startsWith(path + ":1: link lost")) << err.toStdString();
}

// ---- --time-limit: a grading script's bound on a program that never ends ----

TEST_F(DeltactlRun, TimeLimitAbortsAProgramWaitingForeverAtItsLine) {
    ASSERT_NO_FATAL_FAILURE(startRobot());
    const QString path =
        write(QStringLiteral("wait.ls"), "RO[1]=ON ;\nWAIT DI[1]=ON ;\nRO[1]=OFF ;\nEND ;\n");
    const CommandRun run = deltactl(QStringList{"run", path, "--time-limit", "1"} + at());
    EXPECT_EQ(run.code, 3) << run.err.toStdString();
    EXPECT_EQ(run.err,
              path + ":2: the time limit of 1.000 s was reached; the program was aborted\n");
    EXPECT_EQ(lines(run.out), (QStringList{"1: RO[1]=ON", "2: WAIT DI[1]=ON"}))
        << run.out.toStdString();
}

TEST_F(DeltactlRun, TimeLimitAbortsAJumpLoopWithoutMotion) {
    ASSERT_NO_FATAL_FAILURE(startRobot());
    const QString path =
        write(QStringLiteral("spin.ls"), "LBL[1] ;\nR[1]=R[1]+1 ;\nJMP LBL[1] ;\nEND ;\n");
    const CommandRun run = deltactl(QStringList{"run", path, "--time-limit", "0.5"} + at());
    EXPECT_EQ(run.code, 3) << run.err.toStdString();
    EXPECT_TRUE(QRegularExpression(QRegularExpression::escape(path) +
                                   ":[123]: the time limit of 0\\.500 s was reached; the "
                                   "program was aborted\n")
                    .match(run.err)
                    .hasMatch())
        << run.err.toStdString();
}

TEST_F(DeltactlRun, TimeLimitAbortsTheThesisExampleLoopOnTheRobot) {
    ASSERT_NO_FATAL_FAILURE(startRobot());
    const CommandRun run =
        deltactl(QStringList{"run", kPrograms + "/thesis_example.ls", "--points",
                             kPrograms + "/thesis_points.csv", "--time-limit", "2"} +
                 at());
    EXPECT_EQ(run.code, 3) << run.err.toStdString();
    EXPECT_TRUE(QRegularExpression(
                    "^" + QRegularExpression::escape(kPrograms + "/thesis_example.ls") +
                    ":\\d+: the time limit of 2\\.000 s was reached; the program was aborted\n$")
                    .match(run.err)
                    .hasMatch())
        << run.err.toStdString();
    EXPECT_TRUE(run.out.startsWith(QStringLiteral("4: J P[1:Perch] 50% CNT100\n")))
        << run.out.toStdString();
}

TEST_F(DeltactlRun, AProgramEndingWithinItsTimeLimitExits0) {
    ASSERT_NO_FATAL_FAILURE(startRobot());
    const CommandRun run =
        deltactl(QStringList{"run", kPrograms + "/square.ls", "--time-limit", "50"} + at());
    EXPECT_EQ(run.code, 0) << run.err.toStdString();
    EXPECT_EQ(lines(run.out), kSquareTrace) << run.out.toStdString();
}

} // namespace
