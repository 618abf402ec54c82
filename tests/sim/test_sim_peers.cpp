// Clients nobody here wrote, against the virtual robot on 127.0.0.1: mbpoll and pymodbus, on
// the main port, the read-only observer port and the instructor port.

#include <map>

#include <QProcess>
#include <QRegularExpression>
#include <QStringList>
#include <gtest/gtest.h>

#include "server_fixture.h"

namespace {

using deltalab::sim::SimConfig;
using namespace deltalab::test;

QStringList mbpollBase(std::uint16_t port) {
    // TCP, unit 1, 0-based addresses (-0), big-endian word order for floats (-B).
    return {"-m", "tcp", "-a", "1", "-0", "-B", "-p", QString::number(port)};
}

/// Runs mbpoll once to completion (bounded) and returns its stdout.
QString runMbpoll(const QStringList& args, int* exitCode) {
    QProcess p;
    p.start(DELTALAB_MBPOLL_PATH, args);
    if (!p.waitForFinished(10000)) {
        p.kill();
        p.waitForFinished(2000);
        *exitCode = -1;
        return {};
    }
    *exitCode = p.exitCode();
    return QString::fromLocal8Bit(p.readAllStandardOutput());
}

/// "[n]: value" lines of mbpoll's output.
std::map<int, double> mbpollValues(const QString& out) {
    std::map<int, double> values;
    static const QRegularExpression line(R"(^\[(\d+)\]:\s+(\S+)\s*$)",
                                         QRegularExpression::MultilineOption);
    for (auto it = line.globalMatch(out); it.hasNext();) {
        const auto m = it.next();
        values[m.captured(1).toInt()] = m.captured(2).toDouble();
    }
    return values;
}

bool haveMbpoll() {
    return !QString(DELTALAB_MBPOLL_PATH).isEmpty() &&
           !QString(DELTALAB_MBPOLL_PATH).endsWith("NOTFOUND");
}

/// "name value" lines of a peer script's output.
std::map<QString, QString> peerResults(const QString& out) {
    std::map<QString, QString> result;
    for (const QString& line : out.split('\n', Qt::SkipEmptyParts)) {
        const auto space = line.indexOf(' ');
        result[line.left(space)] = line.mid(space + 1).trimmed();
    }
    return result;
}

/// A pymodbus peer script run to completion (bounded): its "key value" lines, or why not.
struct PymodbusRun {
    bool finished = false;
    bool missingPymodbus = false; ///< python3-pymodbus is not installed
    int exitCode = -1;
    QString log; ///< stdout and stderr, for a failure message
    std::map<QString, QString> results;
};

PymodbusRun runPymodbusPeer(const QString& script, const QStringList& args) {
    QProcess py;
    py.start(DELTALAB_PYTHON3_PATH, QStringList{script} + args);
    PymodbusRun run;
    run.finished = py.waitForFinished(60000);
    const QString out = QString::fromLocal8Bit(py.readAllStandardOutput());
    const QString err = QString::fromLocal8Bit(py.readAllStandardError());
    run.missingPymodbus = err.contains("No module named 'pymodbus'");
    run.exitCode = py.exitCode();
    run.log = out + err;
    run.results = peerResults(out);
    return run;
}

TEST(SimPeers, MbpollWritesAbcdFloatsWaitsForReachedAndReadsTheAngles) {
    if (!haveMbpoll()) {
        GTEST_SKIP() << "mbpoll is not installed (scripts/deps.sh installs it)";
    }
    SimConfig config = testConfig();
    config.timeFactor = 5; // real physics, five times faster than real time
    ServerThread server(config);
    ASSERT_NE(server.port(), 0);
    const QString host = "127.0.0.1";
    int rc = 0;
    // Write θ = 25, -10, 35 as 32-bit floats, high word first, to holding 0–5.
    const QString written =
        runMbpoll(mbpollBase(server.port()) +
                      QStringList{"-t", "4:float", "-r", "0", "-1", host, "--", "25", "-10", "35"},
                  &rc);
    ASSERT_EQ(rc, 0) << written.toStdString();
    EXPECT_TRUE(written.contains("Written 3 references")) << written.toStdString();

    // Poll coil 1 every 20 ms until it reads 1 (bounded: 10 s).
    QProcess poll;
    poll.start(DELTALAB_MBPOLL_PATH,
               mbpollBase(server.port()) + QStringList{"-t", "0", "-r", "1", "-l", "20", host});
    ASSERT_TRUE(poll.waitForStarted(5000));
    QString seen;
    bool reached = false;
    bool sawNotReached = false;
    while (!reached && poll.waitForReadyRead(10000)) {
        seen += QString::fromLocal8Bit(poll.readAllStandardOutput());
        sawNotReached = sawNotReached || seen.contains(QRegularExpression(R"(\[1\]:\s+0)"));
        reached = seen.contains(QRegularExpression(R"(\[1\]:\s+1)"));
    }
    poll.kill();
    poll.waitForFinished(2000);
    ASSERT_TRUE(reached) << seen.toStdString();
    EXPECT_TRUE(sawNotReached) << "a 35° move takes about 1 s simulated, 0.2 s real: "
                                  "mbpoll should see it moving first";

    // Actual angles from input registers 0–5.
    const QString angles = runMbpoll(
        mbpollBase(server.port()) + QStringList{"-t", "3:float", "-r", "0", "-c", "3", "-1", host},
        &rc);
    ASSERT_EQ(rc, 0) << angles.toStdString();
    const auto v = mbpollValues(angles);
    ASSERT_EQ(v.size(), 3u) << angles.toStdString();
    EXPECT_NEAR(v.at(0), 25.0, 0.05);
    EXPECT_NEAR(v.at(2), -10.0, 0.05);
    EXPECT_NEAR(v.at(4), 35.0, 0.05);
}

TEST(SimPeers, MbpollWritesTheHoldCoilAndTheRobotStopsShortOfItsTarget) {
    if (!haveMbpoll()) {
        GTEST_SKIP() << "mbpoll is not installed (scripts/deps.sh installs it)";
    }
    SimConfig config = testConfig();
    config.timeFactor = 1; // real time: an 80° move takes 2.1 s, HOLD comes long before
    ServerThread server(config);
    ASSERT_NE(server.port(), 0);
    const QString host = "127.0.0.1";
    int rc = 0;
    const QString written =
        runMbpoll(mbpollBase(server.port()) +
                      QStringList{"-t", "4:float", "-r", "0", "-1", host, "--", "80", "80", "80"},
                  &rc);
    ASSERT_EQ(rc, 0) << written.toStdString();
    // Coil 10 = 1: HOLD.
    const QString hold = runMbpoll(
        mbpollBase(server.port()) + QStringList{"-t", "0", "-r", "10", "-1", host, "--", "1"}, &rc);
    ASSERT_EQ(rc, 0) << hold.toStdString();
    EXPECT_TRUE(hold.contains("Written 1 references")) << hold.toStdString();
    // Poll until it stands still (status bit 0 clear), bounded; it never reads reached.
    QProcess poll;
    poll.start(DELTALAB_MBPOLL_PATH,
               mbpollBase(server.port()) + QStringList{"-t", "3", "-r", "18", "-l", "20", host});
    ASSERT_TRUE(poll.waitForStarted(5000));
    QString seen;
    int status = -1;
    static const QRegularExpression statusLine(R"(\[18\]:\s+(\d+))");
    while (poll.waitForReadyRead(10000)) {
        seen += QString::fromLocal8Bit(poll.readAllStandardOutput());
        QRegularExpressionMatchIterator it = statusLine.globalMatch(seen);
        while (it.hasNext()) {
            status = it.next().captured(1).toInt();
        }
        if (status >= 0 && (status & 1) == 0) {
            break;
        }
    }
    poll.kill();
    poll.waitForFinished(2000);
    ASSERT_GE(status, 0) << seen.toStdString();
    EXPECT_EQ(status & 1, 0) << "still moving: " << seen.toStdString();
    EXPECT_EQ(status & (1 << 5), 1 << 5) << "held";
    EXPECT_EQ(status & (1 << 1), 0) << "not reached";
    const QString coils = runMbpoll(
        mbpollBase(server.port()) + QStringList{"-t", "0", "-r", "0", "-c", "11", "-1", host}, &rc);
    ASSERT_EQ(rc, 0) << coils.toStdString();
    const auto c = mbpollValues(coils);
    EXPECT_EQ(c.at(1), 0) << "coil 1, reached";
    EXPECT_EQ(c.at(10), 1) << "coil 10, HOLD";
    const QString angles = runMbpoll(
        mbpollBase(server.port()) + QStringList{"-t", "3:float", "-r", "0", "-c", "3", "-1", host},
        &rc);
    ASSERT_EQ(rc, 0) << angles.toStdString();
    const auto v = mbpollValues(angles);
    ASSERT_EQ(v.size(), 3u) << angles.toStdString();
    EXPECT_LT(v.at(0), 70.0) << "it stopped short of 80°";
    EXPECT_NEAR(v.at(2), v.at(0), 0.05) << "on the path, all joints alike";
}

TEST(SimPeers, PymodbusSeesExceptionsAndManyClientsAreServed) {
    ServerThread server;
    ASSERT_NE(server.port(), 0);
    PymodbusRun run =
        runPymodbusPeer(DELTALAB_PYMODBUS_PEER, {"127.0.0.1", QString::number(server.port())});
    ASSERT_TRUE(run.finished) << run.log.toStdString();
    if (run.missingPymodbus) {
        GTEST_SKIP() << "python3-pymodbus is not installed (scripts/deps.sh installs it)";
    }
    ASSERT_EQ(run.exitCode, 0) << run.log.toStdString();
    auto& result = run.results;
    EXPECT_EQ(result["bad_function"], "1");
    EXPECT_EQ(result["bad_address"], "2");
    EXPECT_EQ(result["nan_target"], "3");
    EXPECT_EQ(result["reason"], "1");
    EXPECT_EQ(result["good_target"], "0");
    EXPECT_EQ(result["target_back"], "10.000 15.000 20.000");
    EXPECT_EQ(result["readonly_coil"], "2");
    EXPECT_EQ(result["local_on"], "0");
    EXPECT_EQ(result["local_target_refused"], "2");
    EXPECT_EQ(result["local_status"], "1 8") << "status bit 7, reason 8 (local control)";
    EXPECT_EQ(result["local_send"], "0");
    EXPECT_EQ(result["local_back"], "12.000 16.000 22.000");
    EXPECT_EQ(result["local_off"], "0");
    EXPECT_EQ(result["local_off_target"], "0");
    EXPECT_EQ(result["many_clients"], "10 200") << "10 clients × 20 reads, all answered";
}

TEST(SimPeers, MbpollOnTheObserverPortSeesTheMoveAndIsRefusedTheWrite) {
    if (!haveMbpoll()) {
        GTEST_SKIP() << "mbpoll is not installed (scripts/deps.sh installs it)";
    }
    SimConfig config = testConfig();
    config.observerPort = 0;
    ServerThread server(config);
    ASSERT_NE(server.observerPort(), 0);
    const QString host = "127.0.0.1";
    int rc = 0;
    // The student moves the robot through the main port...
    const QString moved =
        runMbpoll(mbpollBase(server.port()) +
                      QStringList{"-t", "4:float", "-r", "0", "-1", host, "--", "30", "-10", "45"},
                  &rc);
    ASSERT_EQ(rc, 0) << moved.toStdString();
    // ...the instructor sees the target and the angles through the observer port...
    const QString target =
        runMbpoll(mbpollBase(server.observerPort()) +
                      QStringList{"-t", "4:float", "-r", "0", "-c", "3", "-1", host},
                  &rc);
    ASSERT_EQ(rc, 0) << target.toStdString();
    auto v = mbpollValues(target);
    ASSERT_EQ(v.size(), 3u) << target.toStdString();
    EXPECT_DOUBLE_EQ(v.at(0), 30.0);
    EXPECT_DOUBLE_EQ(v.at(2), -10.0);
    EXPECT_DOUBLE_EQ(v.at(4), 45.0);
    const QString angles =
        runMbpoll(mbpollBase(server.observerPort()) +
                      QStringList{"-t", "3:float", "-r", "0", "-c", "3", "-1", host},
                  &rc);
    ASSERT_EQ(rc, 0) << angles.toStdString();
    v = mbpollValues(angles);
    ASSERT_EQ(v.size(), 3u) << angles.toStdString();
    EXPECT_NEAR(v.at(0), 30.0, 1e-3);
    EXPECT_NEAR(v.at(4), 45.0, 1e-3);
    // ...and cannot move it: mbpoll reports libmodbus's "Illegal function".
    QProcess write;
    write.setProcessChannelMode(QProcess::MergedChannels);
    write.start(DELTALAB_MBPOLL_PATH,
                mbpollBase(server.observerPort()) +
                    QStringList{"-t", "4:float", "-r", "0", "-1", host, "--", "1", "2", "3"});
    ASSERT_TRUE(write.waitForFinished(10000));
    const QString refused = QString::fromLocal8Bit(write.readAll());
    EXPECT_NE(write.exitCode(), 0) << refused.toStdString();
    EXPECT_TRUE(refused.contains("Illegal function")) << refused.toStdString();
    const QString after = runMbpoll(
        mbpollBase(server.port()) + QStringList{"-t", "4:float", "-r", "0", "-c", "3", "-1", host},
        &rc);
    ASSERT_EQ(rc, 0) << after.toStdString();
    EXPECT_DOUBLE_EQ(mbpollValues(after).at(0), 30.0) << "the target is still the student's";
}

TEST(SimPeers, PymodbusOnTheObserverPortReadsEverythingAndEveryWriteGets01) {
    SimConfig config = testConfig();
    config.observerPort = 0;
    ServerThread server(config);
    ASSERT_NE(server.observerPort(), 0);
    PymodbusRun run = runPymodbusPeer(
        DELTALAB_PYMODBUS_OBSERVER_PEER,
        {"127.0.0.1", QString::number(server.port()), QString::number(server.observerPort())});
    ASSERT_TRUE(run.finished) << run.log.toStdString();
    if (run.missingPymodbus) {
        GTEST_SKIP() << "python3-pymodbus is not installed (scripts/deps.sh installs it)";
    }
    ASSERT_EQ(run.exitCode, 0) << run.log.toStdString();
    auto& result = run.results;
    EXPECT_EQ(result["move"], "0");
    EXPECT_EQ(result["observer_target"], "25.000 -10.000 35.000");
    EXPECT_EQ(result["observer_angles"], "25.000 -10.000 35.000");
    EXPECT_EQ(result["observer_reached"], "1");
    EXPECT_EQ(result["same_view"], "1") << "holding 0-13, 100-117, coils, inputs 0-20";
    EXPECT_EQ(result["same_inputs"], "1");
    for (const char* fc : {"fc05", "fc06", "fc15", "fc16", "fc23"}) {
        EXPECT_EQ(result[fc], "1") << fc << ": illegal function";
    }
    EXPECT_EQ(result["unchanged"], "1");
    EXPECT_EQ(result["target_after"], "25.000 -10.000 35.000");
}

TEST(SimPeers, PymodbusOnTheInstructorPortIsRefusedTheMoveAndSetsTheFaultAndHold) {
    SimConfig config = testConfig();
    config.instructorPort = 0;
    ServerThread server(config);
    ASSERT_NE(server.instructorPort(), 0);
    PymodbusRun run = runPymodbusPeer(
        DELTALAB_PYMODBUS_INSTRUCTOR_PEER,
        {"127.0.0.1", QString::number(server.port()), QString::number(server.instructorPort())});
    ASSERT_TRUE(run.finished) << run.log.toStdString();
    if (run.missingPymodbus) {
        GTEST_SKIP() << "python3-pymodbus is not installed (scripts/deps.sh installs it)";
    }
    ASSERT_EQ(run.exitCode, 0) << run.log.toStdString();
    auto& result = run.results;
    EXPECT_EQ(result["student_move"], "0");
    EXPECT_EQ(result["instructor_move"], "2") << "illegal data address: not this port's";
    EXPECT_EQ(result["instructor_effector"], "2");
    EXPECT_EQ(result["target_after"], "25.000 -10.000 35.000") << "still the student's target";
    EXPECT_EQ(result["instructor_stall"], "0");
    EXPECT_EQ(result["stall_seen"], "3");
    EXPECT_EQ(result["student_stall"], "2") << "the robot's port cannot clear the fault";
    EXPECT_EQ(result["instructor_hold"], "0");
    EXPECT_EQ(result["hold_seen"], "1");
}

} // namespace
