/// The Classroom dashboard: its roster, and a dashboard over a deltasim lab of 8 robots
/// (started as a process on 127.0.0.1, each robot with an observer and an instructor port)
/// that shows each robot's state, follows a student's move, shows an injected fault on the
/// right tile, stops a moving robot with HOLD all; and a student's move sent to an instructor
/// port is refused.

#include <QCheckBox>
#include <QComboBox>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>

#include <deltalab/app/classroom_roster.h>
#include <deltalab/app/classroom_window.h>
#include <deltalab/app/status_line.h>
#include <deltalab/core/register_map.h>
#include <deltalab/link/lab_watch.h>
#include <deltalab/link/robot_link.h>

#include "peer_process.h"
#include "qt_gtest.h"

namespace deltalab::app {
namespace {

constexpr int kTimeoutMs = 15000;
constexpr int kRobots = 8;

// ---- the roster ----

TEST(ClassroomRoster, ReadsNamedRowsExpansionsAndInstructorPorts) {
    const RosterResult r = parseRoster(QStringLiteral("name,host,port,instructor\n"
                                                      "# the front row\n"
                                                      "\"Ada, B.\",127.0.0.1,1602,1702\n"
                                                      "Bob,127.0.0.7,1603\n"
                                                      "\n"
                                                      "127.0.0.20,1610,3,+100\n"),
                                       QStringLiteral("class.csv"));
    ASSERT_TRUE(r.ok()) << r.error.toStdString();
    ASSERT_EQ(r.robots.size(), 5u);
    EXPECT_EQ(r.robots[0].name, QStringLiteral("Ada, B."));
    EXPECT_EQ(r.robots[0].host, QStringLiteral("127.0.0.1"));
    EXPECT_EQ(r.robots[0].observerPort, 1602);
    EXPECT_EQ(r.robots[0].instructorPort, 1702);
    EXPECT_EQ(r.robots[1].instructorPort, 0) << "watched only";
    EXPECT_EQ(r.robots[2].name, QStringLiteral("Robot 1"));
    EXPECT_EQ(r.robots[4].name, QStringLiteral("Robot 3"));
    EXPECT_EQ(r.robots[4].host, QStringLiteral("127.0.0.20"));
    EXPECT_EQ(r.robots[4].observerPort, 1612);
    EXPECT_EQ(r.robots[4].instructorPort, 1712) << "the offset from each observer port";
}

struct BadRoster {
    const char* name;
    const char* text;
    const char* error; ///< the whole error
};

class ClassroomRosterError : public ::testing::TestWithParam<BadRoster> {};

TEST_P(ClassroomRosterError, NamesTheFileAndTheLine) {
    const RosterResult r = parseRoster(QString::fromUtf8(GetParam().text), "class.csv");
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(r.robots.empty());
    EXPECT_EQ(r.error.toStdString(), GetParam().error);
}

INSTANTIATE_TEST_SUITE_P(
    Rows, ClassroomRosterError,
    ::testing::Values(
        BadRoster{"TooFewFields", "Ada,127.0.0.1\n",
                  "class.csv:1: expected name,host,port or host,first port,count (and an "
                  "instructor port), got 2 fields"},
        BadRoster{"BadPort", "Ada,127.0.0.1,1602\nBob,127.0.0.1,70000\n",
                  "class.csv:2: port '70000': expected 1 to 65535"},
        BadRoster{"NoAddress", "# c\nAda,lab-pc-3,1602\n",
                  "class.csv:2: no IP address: expected name,host,port or host,first port,count"},
        BadRoster{"NoRobots", "127.0.0.1,1602,0\n",
                  "class.csv:1: count '0': expected 1 robot or more, their ports up to 65535"},
        BadRoster{"BadInstructor", "Ada,127.0.0.1,1602,desk\n",
                  "class.csv:1: instructor port 'desk': expected a port or an offset such as "
                  "+100"},
        BadRoster{"Empty", "# nobody yet\n", "class.csv: no robots"}),
    [](const ::testing::TestParamInfo<BadRoster>& p) { return p.param.name; });

TEST(ClassroomRoster, AFileThatCannotBeReadIsNamed) {
    const RosterResult r = loadRoster(QStringLiteral("/nonexistent/class.csv"));
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(r.error.startsWith(QStringLiteral("/nonexistent/class.csv: cannot open")))
        << r.error.toStdString();
}

TEST(LabWatch, PollsLessOftenAsTheClassGrows) {
    // 24 ms a robot: one state read per poll and a counters read every fifth, 50 a second.
    EXPECT_EQ(link::LabWatch::pollIntervalFor(1), 200);
    EXPECT_EQ(link::LabWatch::pollIntervalFor(8), 200);
    EXPECT_EQ(link::LabWatch::pollIntervalFor(10), 240);
    EXPECT_EQ(link::LabWatch::pollIntervalFor(30), 720);
    EXPECT_EQ(link::LabWatch::pollIntervalFor(60), 1440);
    EXPECT_EQ(link::LabWatch::pollIntervalFor(1000), 5000);
}

// ---- a dashboard over a lab of 8 robots ----

class ClassroomTest : public ::testing::Test {
protected:
    void SetUp() override {
        // Real time: a move takes a second or two, long enough to be seen moving and held.
        ASSERT_TRUE(lab.start(QStringLiteral(DELTASIM_BINARY),
                              {"--port", "0", "--observer-port", "0", "--instructor-port", "0",
                               "--robots", QString::number(kRobots)}))
            << lab.log().toStdString();
        robotPorts = lab.waitForPorts(QStringLiteral("listening"), kRobots);
        const std::vector<quint16> observers =
            lab.waitForPorts(QStringLiteral("observer"), kRobots);
        instructorPorts = lab.waitForPorts(QStringLiteral("instructor"), kRobots);
        ASSERT_EQ(instructorPorts.size(), std::size_t{kRobots}) << lab.log().toStdString();
        std::vector<RosterEntry> roster;
        for (int i = 0; i < kRobots; ++i) {
            roster.push_back({QStringLiteral("Student %1").arg(i + 1), QStringLiteral("127.0.0.1"),
                              observers[std::size_t(i)], instructorPorts[std::size_t(i)]});
        }
        window.setWatchLauncher([this](const RosterEntry& robot) {
            launched.push_back(robot);
            return true;
        });
        window.resize(1000, 700);
        window.show();
        window.setRoster(roster, QStringLiteral("test roster"));
        ASSERT_EVENTUALLY(everyRobotRead(), kTimeoutMs);
    }

    bool everyRobotRead() const {
        for (int i = 0; i < kRobots; ++i) {
            if (!window.state(i).hasReading) {
                return false;
            }
        }
        return true;
    }

    /// A student's pendant link on robot `i`'s own port.
    std::unique_ptr<link::RobotLink> studentOn(int i, quint16 port = 0) {
        auto student = std::make_unique<link::RobotLink>();
        link::LinkSettings s;
        s.host = QStringLiteral("127.0.0.1");
        s.port = port != 0 ? port : robotPorts[std::size_t(i)];
        s.pollIntervalMs = 20;
        student->connectTo(s);
        return student;
    }

    bool near(int robot, double deg) const {
        const auto& a = window.state(robot).reading.anglesDeg;
        return std::abs(a[0] - deg) < 0.2 && std::abs(a[1] - deg) < 0.2 &&
               std::abs(a[2] - deg) < 0.2;
    }

    template <class Button>
    Button* child(const char* name) {
        return window.findChild<Button*>(QString::fromLatin1(name));
    }

    test::PeerProcess lab;
    std::vector<quint16> robotPorts;
    std::vector<quint16> instructorPorts;
    ClassroomWindow window;
    std::vector<RosterEntry> launched;
};

TEST_F(ClassroomTest, ShowsEachRobotAndFollowsAStudentsMove) {
    for (int i = 0; i < kRobots; ++i) {
        EXPECT_EQ(window.state(i).link, link::WatchState::Connected) << i;
        EXPECT_FALSE(window.state(i).faulted()) << i;
        EXPECT_EQ(window.tile(i)->name(), QStringLiteral("Student %1").arg(i + 1));
        EXPECT_EQ(window.tile(i)->lines().value(0), QStringLiteral("connected")) << i;
        EXPECT_EQ(window.tile(i)->tone(), Tone::Good) << i;
    }
    EXPECT_EQ(window.shownOrder().size(), std::size_t{kRobots});

    auto student = studentOn(2);
    ASSERT_EVENTUALLY(student->state() == link::LinkState::Connected, kTimeoutMs);
    student->sendJointTarget(core::JointAngles(40, 40, 40), {0, 0, 0}, 1);
    ASSERT_EVENTUALLY(window.state(2).moving(), kTimeoutMs);
    EXPECT_EQ(window.tile(2)->lines().value(1), QStringLiteral("moving"));
    ASSERT_EVENTUALLY(window.state(2).reached() && near(2, 40), kTimeoutMs);
    EXPECT_EQ(window.tile(2)->lines().value(1), QStringLiteral("reached"));
    EXPECT_TRUE(near(1, 0) && near(3, 0)) << "only robot 3 moved";

    // A click on the tile asks for robot 3's watch pendant, on its observer port.
    QTest::mouseClick(window.tile(2), Qt::LeftButton, {},
                      window.tile(2)->rect().bottomRight() - QPoint(10, 10));
    ASSERT_EQ(launched.size(), 1u);
    EXPECT_EQ(launched[0].observerPort, window.roster()[2].observerPort);
    EXPECT_TRUE(window.statusText().startsWith(QStringLiteral("Watching Student 3")))
        << window.statusText().toStdString();
}

TEST_F(ClassroomTest, ShowsAnInjectedFaultOnTheRightTileAndClearsIt) {
    window.tile(4)->setSelected(true);
    auto* faults = child<QComboBox>("faultCombo");
    const int stall = faults->findText(QStringLiteral("Stalled motor: joint 1 jammed"));
    ASSERT_GE(stall, 0);
    faults->setCurrentIndex(stall);
    child<QComboBox>("sortCombo")->setCurrentIndex(1); // faulted first
    QTest::mouseClick(child<QPushButton>("injectButton"), Qt::LeftButton);
    ASSERT_EVENTUALLY(window.statusText().contains(QStringLiteral("done on 1 robots")), kTimeoutMs);

    // The student's move finds joint 1 jammed: the robot lags, and the tile says FAULT.
    auto student = studentOn(4);
    ASSERT_EVENTUALLY(student->state() == link::LinkState::Connected, kTimeoutMs);
    student->sendJointTarget(core::JointAngles(60, 20, 20), {0, 0, 0}, 1);
    ASSERT_EVENTUALLY(window.state(4).faulted(), kTimeoutMs);
    EXPECT_TRUE(window.tile(4)->lines().contains(QStringLiteral("FAULT")));
    EXPECT_EQ(window.tile(4)->tone(), Tone::Error);
    for (int i = 0; i < kRobots; ++i) {
        if (i != 4) {
            EXPECT_FALSE(window.state(i).faulted()) << "robot " << i + 1;
        }
    }
    ASSERT_EVENTUALLY(!window.shownOrder().empty() && window.shownOrder().front() == 4, 3000);

    QTest::mouseClick(child<QPushButton>("clearButton"), Qt::LeftButton);
    ASSERT_EVENTUALLY(!window.state(4).faulted() && window.state(4).reached(), kTimeoutMs);
    EXPECT_TRUE(window.statusText().startsWith(QStringLiteral("Clear faults: done on 1")))
        << window.statusText().toStdString();
}

TEST_F(ClassroomTest, HoldAllStopsAMovingRobot) {
    auto student = studentOn(1);
    ASSERT_EVENTUALLY(student->state() == link::LinkState::Connected, kTimeoutMs);
    student->sendJointTarget(core::JointAngles(80, 80, 80), {0, 0, 0}, 1);
    ASSERT_EVENTUALLY(window.state(1).moving(), kTimeoutMs);
    QTest::mouseClick(child<QPushButton>("holdAllButton"), Qt::LeftButton);
    ASSERT_EVENTUALLY(window.statusText() == QStringLiteral("HOLD: done on 8 robots"), kTimeoutMs);
    ASSERT_EVENTUALLY(window.state(1).held() && !window.state(1).moving(), kTimeoutMs);
    EXPECT_EQ(window.tile(1)->lines().value(1), QStringLiteral("held"));
    EXPECT_EQ(window.tile(1)->tone(), Tone::Pending);
    EXPECT_FALSE(window.state(1).reached());
    EXPECT_LT(window.state(1).reading.anglesDeg[0], 79.0) << "stopped short of the target";
}

TEST_F(ClassroomTest, AStudentsMoveOnTheInstructorPortIsRefused) {
    auto impostor = studentOn(0, instructorPorts[0]);
    ASSERT_EVENTUALLY(impostor->state() == link::LinkState::Connected, kTimeoutMs);
    int refusedWith = -1;
    QObject::connect(impostor.get(), &link::RobotLink::targetRefused, impostor.get(),
                     [&](quint16, int code, const QString&) { refusedWith = code; });
    impostor->sendJointTarget(core::JointAngles(30, 30, 30), {0, 0, 0}, 1);
    ASSERT_EVENTUALLY(refusedWith != -1, kTimeoutMs);
    EXPECT_EQ(refusedWith, 2) << "illegal data address";
    EXPECT_FALSE(window.state(0).moving());
    EXPECT_TRUE(near(0, 0));
}

TEST(ClassroomWindow, ARobotNobodyAnswersIsUnreachableAndItsHoldFails) {
    ClassroomWindow window;
    const quint16 nobody = test::freeLoopbackPort();
    window.setRoster({{QStringLiteral("Empty desk"), QStringLiteral("127.0.0.1"), nobody,
                       static_cast<quint16>(nobody == 65535 ? nobody - 1 : nobody + 1)}},
                     QStringLiteral("test roster"));
    ASSERT_EVENTUALLY(window.state(0).link == link::WatchState::Unreachable, kTimeoutMs);
    EXPECT_TRUE(window.tile(0)->lines().value(0).startsWith(QStringLiteral("unreachable: ")))
        << window.tile(0)->lines().value(0).toStdString();
    EXPECT_EQ(window.tile(0)->tone(), Tone::Unknown);
    QTest::mouseClick(window.findChild<QPushButton*>(QStringLiteral("holdAllButton")),
                      Qt::LeftButton);
    ASSERT_EVENTUALLY(
        window.statusText().startsWith(QStringLiteral("HOLD: done on 0, failed on 1")), kTimeoutMs);
}

TEST(ClassroomWindow, EachTileCountsItsRobotsPartsAndCollisions) {
    // Two robots at their table scene; the second student drives the effector into the table.
    test::PeerProcess lab;
    ASSERT_TRUE(lab.start(QStringLiteral(DELTASIM_BINARY),
                          {"--port", "0", "--observer-port", "0", "--robots", "2", "--scene",
                           "table", "--speed", "4"}))
        << lab.log().toStdString();
    const std::vector<quint16> ports = lab.waitForPorts(QStringLiteral("listening"), 2);
    const std::vector<quint16> observers = lab.waitForPorts(QStringLiteral("observer"), 2);
    ASSERT_EQ(observers.size(), 2u) << lab.log().toStdString();
    ClassroomWindow window;
    window.setRoster({{QStringLiteral("Ada"), QStringLiteral("127.0.0.1"), observers[0], 0},
                      {QStringLiteral("Ben"), QStringLiteral("127.0.0.1"), observers[1], 0}},
                     QStringLiteral("test roster"));
    window.show();
    const QString none = QStringLiteral("placed 0");
    ASSERT_EVENTUALLY(window.tile(0)->partsLine() == none && window.tile(1)->partsLine() == none,
                      kTimeoutMs)
        << window.tile(1)->partsLine().toStdString();

    link::RobotLink student;
    link::LinkSettings s;
    s.host = QStringLiteral("127.0.0.1");
    s.port = ports[1];
    student.connectTo(s);
    ASSERT_EVENTUALLY(student.state() == link::LinkState::Connected, kTimeoutMs);
    // θ = 73.951° on every joint is (0, 0, −300): 10 mm inside the table.
    student.sendJointTarget(core::JointAngles(73.951, 73.951, 73.951), {0, 0, 0}, 1);
    ASSERT_EVENTUALLY(window.tile(1)->partsLine() == QStringLiteral("placed 0 · hit 1"), kTimeoutMs)
        << window.tile(1)->partsLine().toStdString();
    EXPECT_EQ(window.tile(0)->partsLine(), none);
}

} // namespace
} // namespace deltalab::app
