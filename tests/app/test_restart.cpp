/// What a restart brings back (the settings are this test process's own, qt_test_main.cpp):
/// the robot of the last Connect — an external host:port is not replaced by the embedded robot —
/// and the last point file, reopened with a status line that says so.

#include <QLineEdit>
#include <QRadioButton>
#include <QSettings>
#include <QSpinBox>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include <deltalab/app/app_settings.h>
#include <deltalab/app/communication_window.h>
#include <deltalab/app/main_window.h>
#include <deltalab/app/point_table_model.h>
#include <deltalab/app/position_window.h>
#include <deltalab/app/robot_choice.h>
#include <deltalab/app/robot_session.h>

namespace deltalab::app {
namespace {

/// Each test starts from a first start and leaves none of its choices to the next one.
class RestartTest : public ::testing::Test {
protected:
    void SetUp() override { forget(); }
    void TearDown() override { forget(); }
    static void forget() {
        QSettings s;
        s.remove(QStringLiteral("comm"));
        s.remove(settings::kLastPointFile);
    }
};

TEST_F(RestartTest, AFirstStartIsOnTheEmbeddedRobot) {
    const RobotChoice choice = RobotChoice::load();
    EXPECT_TRUE(choice.embedded);
    RobotSession session;
    choice.connect(session);
    EXPECT_TRUE(session.usingEmbedded());
}

TEST_F(RestartTest, TheExternalRobotOfTheLastConnectIsTheOneConnectedToNextTime) {
    {
        RobotSession session;
        CommunicationWindow window(session);
        window.findChild<QRadioButton*>(QStringLiteral("externalRadio"))->setChecked(true);
        window.findChild<QLineEdit*>(QStringLiteral("hostEdit"))->setText(QStringLiteral("::1"));
        window.findChild<QSpinBox*>(QStringLiteral("portSpin"))->setValue(1507);
        window.findChild<QSpinBox*>(QStringLiteral("unitSpin"))->setValue(7);
        window.findChild<QSpinBox*>(QStringLiteral("pollSpin"))->setValue(120);
        ASSERT_TRUE(window.connectRobot()); // nobody listens there: the link keeps trying
        session.disconnectRobot();
    }
    // The next start (what main() does without --host or --embedded).
    const RobotChoice choice = RobotChoice::load();
    EXPECT_FALSE(choice.embedded);
    EXPECT_EQ(choice.describe(), QStringLiteral("the external robot at [::1]:1507"));
    RobotSession session;
    choice.connect(session);
    EXPECT_FALSE(session.usingEmbedded());
    EXPECT_EQ(session.link().settings().host, QStringLiteral("::1"));
    EXPECT_EQ(session.link().settings().port, 1507);
    EXPECT_EQ(session.link().settings().unitId, 7);
    EXPECT_EQ(session.link().settings().pollIntervalMs, 120);
    CommunicationWindow window(session);
    EXPECT_TRUE(window.findChild<QRadioButton*>(QStringLiteral("externalRadio"))->isChecked());
    EXPECT_EQ(window.findChild<QLineEdit*>(QStringLiteral("hostEdit"))->text(),
              QStringLiteral("::1"));
    session.disconnectRobot();
}

TEST_F(RestartTest, TheLastPointFileIsReopenedAndTheStatusSaysSo) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString file = dir.filePath(QStringLiteral("lab1.csv"));
    {
        RobotSession session;
        PositionWindow position(session);
        session.points().appendPose({10, 20, 30}, {0, 0, 0});
        session.points().appendPose({20, 35, 50}, {30, 30, 30});
        ASSERT_TRUE(position.saveToFile(file)) << position.statusText().toStdString();
    }
    RobotSession session;
    MainWindow window(session);
    EXPECT_EQ(session.points().rowCount(), 0); // only the program's start reopens it
    window.reopenLastPointFile();
    EXPECT_EQ(session.points().rowCount(), 2);
    EXPECT_EQ(window.window<PositionWindow>()->currentFile(), file);
    const QString status = window.window<PositionWindow>()->statusText();
    EXPECT_TRUE(status.startsWith(QStringLiteral("Reopened the last session's point file")))
        << status.toStdString();
    EXPECT_TRUE(status.contains(QStringLiteral("lab1.csv"))) << status.toStdString();
    EXPECT_TRUE(window.statusText().contains(status)) << window.statusText().toStdString();
}

TEST_F(RestartTest, ALastPointFileThatIsGoneLeavesAnEmptyTableAndSaysWhy) {
    QString file;
    {
        QTemporaryDir dir;
        file = dir.filePath(QStringLiteral("gone.csv"));
        RobotSession session;
        PositionWindow position(session);
        session.points().appendPose({10, 20, 30}, {0, 0, 0});
        ASSERT_TRUE(position.saveToFile(file));
    } // the folder and the file are deleted
    RobotSession session;
    MainWindow window(session);
    window.reopenLastPointFile();
    EXPECT_EQ(session.points().rowCount(), 0);
    EXPECT_TRUE(window.window<PositionWindow>()->currentFile().isEmpty());
    EXPECT_TRUE(
        window.window<PositionWindow>()->statusText().contains(QStringLiteral("no longer there")))
        << window.window<PositionWindow>()->statusText().toStdString();
    EXPECT_TRUE(window.statusText().contains(QStringLiteral("gone.csv")));
}

TEST_F(RestartTest, WithoutALastPointFileNothingIsSaid) {
    RobotSession session;
    MainWindow window(session);
    const QString before = window.statusText();
    window.reopenLastPointFile();
    EXPECT_EQ(session.points().rowCount(), 0);
    EXPECT_EQ(window.statusText(), before);
}

} // namespace
} // namespace deltalab::app
