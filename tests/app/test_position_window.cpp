/// PositionWindow driven through its real widgets (buttons clicked with QTest, cells edited
/// through the table's delegate editors) on the offscreen platform: CSV open / edit / save /
/// reload, a bad file, the row edits, the unsaved-changes question, and "Send" replaying points
/// on the embedded virtual robot with pause / resume / stop, a lost link, and the event loop
/// timed while it runs. File dialogs and the question are injected (docs/design.md §9).

#include <algorithm>
#include <iostream>
#include <memory>
#include <vector>

#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <gtest/gtest.h>

#include <deltalab/app/app_settings.h>
#include <deltalab/app/point_table_model.h>
#include <deltalab/app/position_window.h>
#include <deltalab/app/robot_session.h>
#include <deltalab/core/point_csv.h>

#include "qt_gtest.h"

namespace deltalab::app {
namespace {

using core::ReplayEvent;
using core::ReplayEventType;
using core::ReplayState;

constexpr int kConnectTimeoutMs = 10000;
constexpr int kReplayTimeoutMs = 30000;

/// Three reachable points at 90 deg/s: the real-time embedded robot replays them in ~1–2 s.
core::PointList threeFastPoints() {
    core::PointList list;
    list.add({"P[1]", {10, 20, 30}, {90, 90, 90}});
    list.add({"P[2]", {25, 5, 15}, {90, 90, 90}});
    list.add({"P[3]", {0, 12, 4}, {90, 90, 90}});
    return list;
}

/// Moves long enough (20° at 10 deg/s ≈ 2 s) to press buttons while one is in flight.
core::PointList threeSlowPoints() {
    core::PointList list;
    list.add({"P[1]", {20, 20, 20}, {10, 10, 10}});
    list.add({"P[2]", {0, 0, 0}, {10, 10, 10}});
    list.add({"P[3]", {20, 20, 20}, {10, 10, 10}});
    return list;
}

bool writeText(const QString& path, const char* text) {
    QFile f(path);
    return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(text) >= 0;
}

class PositionWindowTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(dir.isValid());
        QSettings().remove(settings::kLastPointFile);
        window = std::make_unique<PositionWindow>(session);
        window->setOpenFileChooser(
            [this](QWidget*, const QString&, const QString& startDir, const QString&) {
                openStartDirs.push_back(startDir);
                return openAnswer;
            });
        window->setSaveFileChooser(
            [this](QWidget*, const QString&, const QString&, const QString&) {
                ++saveChooserCalls;
                return saveAnswer;
            });
        window->setUnsavedChangesQuestion([this](QWidget*) {
            ++questions;
            return unsavedAnswer;
        });
        window->resize(800, 400);
        window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
    }

    template <class T>
    T* widget(const char* name) const {
        T* w = window->findChild<T*>(QString::fromLatin1(name));
        EXPECT_NE(w, nullptr) << name;
        return w;
    }
    QPushButton* button(const char* name) const { return widget<QPushButton>(name); }
    /// Clicks like a user; a disabled button is a test failure (a user could not click it, and
    /// the click does nothing).
    void click(const char* name) {
        QPushButton* b = button(name);
        if (b) {
            EXPECT_TRUE(b->isEnabled()) << name << " is disabled";
            QTest::mouseClick(b, Qt::LeftButton);
        }
    }
    PointTableModel& model() { return session.points(); }
    QTableView* table() const { return widget<QTableView>("tableView"); }
    const core::ReplayEngine& engine() { return session.replay().engine(); }
    QString path(const char* name) const { return dir.filePath(QString::fromLatin1(name)); }
    std::vector<std::string> labels() {
        std::vector<std::string> out;
        for (const core::TaughtPoint& p : model().points().points()) {
            out.push_back(p.label);
        }
        return out;
    }

    /// Opens the cell's delegate editor, types `text` over its content and presses Return.
    template <class Editor>
    void typeIntoCell(int row, int column, const QString& text) {
        const QModelIndex index = model().index(row, column);
        table()->setCurrentIndex(index);
        table()->edit(index);
        // The view's open editor for that cell (earlier editors may await deferred deletion).
        auto* editor = qobject_cast<Editor*>(table()->indexWidget(index));
        ASSERT_NE(editor, nullptr);
        editor->selectAll();
        QTest::keyClicks(editor, text);
        QTest::keyClick(editor, Qt::Key_Return);
        // The delegate commits and closes on the next event-loop pass.
        ASSERT_EVENTUALLY(table()->indexWidget(index) == nullptr, 2000);
    }

    void connectEmbedded() {
        session.connectEmbedded();
        ASSERT_EVENTUALLY(session.link().state() == link::LinkState::Connected, kConnectTimeoutMs);
    }

    QTemporaryDir dir;
    RobotSession session;
    std::unique_ptr<PositionWindow> window; // after the session: destroyed before it
    QString openAnswer;
    QString saveAnswer;
    QMessageBox::StandardButton unsavedAnswer = QMessageBox::Cancel;
    std::vector<QString> openStartDirs;
    int saveChooserCalls = 0;
    int questions = 0;
};

TEST_F(PositionWindowTest, HasItsNameAndTitle) {
    EXPECT_EQ(window->objectName(), QStringLiteral("PositionWindow"));
    EXPECT_EQ(window->windowTitle(), QStringLiteral("Position"));
    EXPECT_EQ(table()->model(), &model());
}

TEST_F(PositionWindowTest, LettersOrANegativeSpeedInACellAreRefusedWithTheReason) {
    model().setPoints(threeFastPoints());
    ASSERT_NO_FATAL_FAILURE(typeIntoCell<QLineEdit>(1, PointTableModel::A2, QStringLiteral("1x")));
    EXPECT_DOUBLE_EQ(model().points()[1].anglesDeg[1], 5.0); // kept
    EXPECT_TRUE(window->statusText().contains(QLatin1String("P[2] A2")))
        << window->statusText().toStdString();
    EXPECT_TRUE(window->statusText().contains(QLatin1String("\"1x\" is not a number")))
        << window->statusText().toStdString();
    EXPECT_TRUE(window->statusText().contains(QLatin1String("keeps 5.000")))
        << window->statusText().toStdString();

    ASSERT_NO_FATAL_FAILURE(typeIntoCell<QLineEdit>(0, PointTableModel::V1, QStringLiteral("-5")));
    EXPECT_DOUBLE_EQ(model().points()[0].speedsDegPerS[0], 90.0);
    EXPECT_TRUE(window->statusText().contains(QLatin1String("not negative")))
        << window->statusText().toStdString();
    // A minus sign on an angle is kept, not dropped.
    ASSERT_NO_FATAL_FAILURE(typeIntoCell<QLineEdit>(0, PointTableModel::A1, QStringLiteral("-5")));
    EXPECT_DOUBLE_EQ(model().points()[0].anglesDeg[0], -5.0);
    EXPECT_FALSE(model().points()[0].label.empty());
}

TEST_F(PositionWindowTest, CsvLoadsEditsSavesAndReloadsIdentically) {
    const QString original = path("lab1.csv");
    ASSERT_TRUE(writeText(original, "point,a1,a2,a3,v1,v2,v3\n"
                                    "P[1],10,20,30,0,0,0\n"
                                    "Perch,12.5,-5.25,40.125,30,30,30\n"
                                    "P[3],5,5,5,10,0,0.5\n"));
    openAnswer = original;
    click("openButton");
    ASSERT_EQ(model().rowCount(), 3) << window->statusText().toStdString();
    EXPECT_FALSE(model().isModified());
    EXPECT_EQ(window->currentFile(), original);
    EXPECT_TRUE(window->statusText().contains(QLatin1String("3 point")))
        << window->statusText().toStdString();
    EXPECT_EQ(model().points()[1].anglesDeg, core::JointAngles(12.5, -5.25, 40.125));

    // Edit through the table's editors, as a student would.
    ASSERT_NO_FATAL_FAILURE(
        typeIntoCell<QLineEdit>(1, PointTableModel::A2, QStringLiteral("7.75")));
    ASSERT_NO_FATAL_FAILURE(typeIntoCell<QLineEdit>(2, PointTableModel::V2, QStringLiteral("45")));
    ASSERT_NO_FATAL_FAILURE(
        typeIntoCell<QLineEdit>(2, PointTableModel::Label, QStringLiteral("Place")));
    EXPECT_DOUBLE_EQ(model().points()[1].anglesDeg[1], 7.75);
    EXPECT_DOUBLE_EQ(model().points()[2].speedsDegPerS[1], 45.0);
    EXPECT_EQ(model().points()[2].label, "Place");
    // Opening an editor and leaving it unchanged keeps the full-precision value.
    ASSERT_NO_FATAL_FAILURE(typeIntoCell<QLineEdit>(1, PointTableModel::A3, QString()));
    EXPECT_DOUBLE_EQ(model().points()[1].anglesDeg[2], 40.125);
    EXPECT_TRUE(model().isModified());
    EXPECT_TRUE(widget<QLabel>("fileLabel")->text().contains(QLatin1String("modified")));
    const core::PointList edited = model().points();

    saveAnswer = path("edited"); // no suffix: ".csv" is added
    click("saveAsButton");
    EXPECT_EQ(saveChooserCalls, 1);
    const QString saved = path("edited.csv");
    ASSERT_TRUE(QFile::exists(saved)) << window->statusText().toStdString();
    EXPECT_FALSE(model().isModified());
    EXPECT_EQ(window->currentFile(), saved);
    EXPECT_EQ(QSettings().value(settings::kLastPointFile).toString(), saved);

    // The file itself reads back to the edited list, independently of the window.
    const auto direct =
        core::PointCsv::read(QFile::encodeName(saved).toStdString(), session.kinematics());
    ASSERT_TRUE(direct.ok) << direct.error.toString();
    EXPECT_EQ(direct.points, edited);

    // Through the window again: a fresh table, Open starts in the remembered folder.
    model().setPoints({});
    openAnswer = saved;
    click("openButton");
    EXPECT_EQ(model().points(), edited);
    EXPECT_FALSE(model().isModified());
    ASSERT_EQ(openStartDirs.size(), 2u);
    EXPECT_EQ(openStartDirs.back(), dir.path());
    EXPECT_EQ(questions, 0); // nothing was unsaved at either Open
}

TEST_F(PositionWindowTest, BadCsvLeavesTheTableUnchangedAndShowsFileAndLine) {
    const QString good = path("good.csv");
    ASSERT_TRUE(writeText(good, "point,a1,a2,a3,v1,v2,v3\nP[1],10,20,30,0,0,0\n"));
    openAnswer = good;
    click("openButton");
    ASSERT_EQ(model().rowCount(), 1);
    session.sendJointTarget({1, 2, 3}, Eigen::Vector3d::Zero());
    click("addButton"); // unsaved work the failed load must not destroy
    const core::PointList before = model().points();
    ASSERT_EQ(before.size(), 2u);

    const QString bad = path("bad.csv");
    ASSERT_TRUE(writeText(bad, "point,a1,a2,a3,v1,v2,v3\n"
                               "P[1],10,20,30,0,0,0\n"
                               "P[2],10,abc,30,0,0,0\n"
                               "P[3],5,5,5,0,0,0\n"));
    unsavedAnswer = QMessageBox::Discard;
    openAnswer = bad;
    click("openButton");
    EXPECT_EQ(questions, 1);
    EXPECT_EQ(model().points(), before);
    EXPECT_TRUE(model().isModified());
    EXPECT_EQ(window->currentFile(), good);
    const std::string status = window->statusText().toStdString();
    EXPECT_NE(status.find("bad.csv:3: "), std::string::npos) << status;
    EXPECT_NE(status.find("abc"), std::string::npos) << status;
}

TEST_F(PositionWindowTest, SaveWithoutAFileAsksForOneAndSaveAgainDoesNot) {
    session.sendJointTarget({5, 6, 7}, Eigen::Vector3d::Zero());
    click("addButton");
    saveAnswer = path("first.csv");
    click("saveButton");
    EXPECT_EQ(saveChooserCalls, 1);
    ASSERT_TRUE(QFile::exists(saveAnswer));
    click("addButton");
    click("saveButton");
    EXPECT_EQ(saveChooserCalls, 1); // the current file is reused
    const auto read =
        core::PointCsv::read(QFile::encodeName(saveAnswer).toStdString(), session.kinematics());
    ASSERT_TRUE(read.ok) << read.error.toString();
    EXPECT_EQ(read.points.size(), 2u);
    EXPECT_FALSE(model().isModified());
}

TEST_F(PositionWindowTest, SaveAsOffersTheOriginalToolsFormatAndSaveKeepsIt) {
    // A file of the original tool, with the blank rows its grid saved: they are skipped and
    // counted in the status line.
    const QString old = path("thesis.csv");
    ASSERT_TRUE(writeText(old, "P[1],10,20,30,0,0,0,\r\n , , , , , ,\r\n"
                               "P[2],5,5,5,10,0,0.5,\r\n , , , , , ,\r\n"));
    openAnswer = old;
    click("openButton");
    ASSERT_EQ(model().rowCount(), 2) << window->statusText().toStdString();
    EXPECT_TRUE(window->statusText().contains(QLatin1String("skipped 2 empty row")))
        << window->statusText().toStdString();
    EXPECT_EQ(window->currentFormat(), core::PointCsvFormat::Original);

    // Save As lists both file types and preselects the current file's.
    QStringList offered;
    QString preselected;
    QString answerType = PositionWindow::originalFileType();
    int calls = 0;
    window->setSaveFileTypeChooser(
        [&](QWidget*, const QString&, const QString&, const QString& filter, QString* selected) {
            ++calls;
            offered = filter.split(QStringLiteral(";;"));
            preselected = *selected;
            *selected = answerType;
            return saveAnswer;
        });
    ASSERT_NO_FATAL_FAILURE(
        typeIntoCell<QLineEdit>(1, PointTableModel::Label, QStringLiteral("Perch")));
    saveAnswer = path("back_to_the_old_tool.csv");
    click("saveAsButton");
    EXPECT_EQ(calls, 1);
    EXPECT_TRUE(offered.contains(PositionWindow::deltaLabFileType()))
        << offered.join('|').toStdString();
    EXPECT_TRUE(offered.contains(PositionWindow::originalFileType()))
        << offered.join('|').toStdString();
    EXPECT_EQ(preselected, PositionWindow::originalFileType());
    QFile saved(saveAnswer);
    ASSERT_TRUE(saved.open(QIODevice::ReadOnly)) << window->statusText().toStdString();
    // What the thesis tool reads: no header, P[n] by row, trailing comma.
    EXPECT_EQ(saved.readAll(), QByteArray("P[1],10,20,30,0,0,0,\nP[2],5,5,5,10,0,0.5,\n"));
    saved.close();
    EXPECT_TRUE(window->statusText().contains(QLatin1String("original tool's format")))
        << window->statusText().toStdString();
    EXPECT_FALSE(model().isModified());

    // Save (no dialog) keeps the file's format.
    session.sendJointTarget({1, 2, 3}, Eigen::Vector3d::Zero());
    click("addButton");
    click("saveButton");
    EXPECT_EQ(calls, 1);
    ASSERT_TRUE(saved.open(QIODevice::ReadOnly));
    const QByteArray text = saved.readAll();
    saved.close();
    EXPECT_TRUE(text.startsWith("P[1],10,20,30,0,0,0,\n")) << text.toStdString();
    EXPECT_EQ(text.count('\n'), 3) << text.toStdString();
    EXPECT_FALSE(text.contains("point,")) << text.toStdString();

    // Choosing DeltaLab's type writes the header format again.
    answerType = PositionWindow::deltaLabFileType();
    saveAnswer = path("deltalab.csv");
    click("saveAsButton");
    EXPECT_EQ(calls, 2);
    EXPECT_EQ(preselected, PositionWindow::originalFileType());
    const auto read =
        core::PointCsv::read(QFile::encodeName(saveAnswer).toStdString(), session.kinematics());
    ASSERT_TRUE(read.ok) << read.error.toString();
    EXPECT_EQ(read.format, core::PointCsvFormat::DeltaLab);
    EXPECT_EQ(read.points, model().points());
    EXPECT_EQ(window->currentFormat(), core::PointCsvFormat::DeltaLab);
}

TEST_F(PositionWindowTest, AddDeleteMoveAndTouchUpChangeRowsAsExpected) {
    // Without a robot reporting actual angles, the current pose is the last target sent.
    session.sendJointTarget({10, 20, 30}, Eigen::Vector3d::Zero());
    click("addButton");
    session.sendJointTarget({15, 25, 35}, Eigen::Vector3d::Zero());
    click("addButton");
    session.sendJointTarget({5, 5, 5}, Eigen::Vector3d::Zero());
    click("addButton");
    ASSERT_EQ(labels(), (std::vector<std::string>{"P[1]", "P[2]", "P[3]"}));
    EXPECT_EQ(model().points()[1].anglesDeg, core::JointAngles(15, 25, 35));
    EXPECT_EQ(table()->selectionModel()->selectedRows().value(0).row(), 2); // the new row

    EXPECT_FALSE(button("moveDownButton")->isEnabled()); // last row
    click("moveUpButton");
    EXPECT_EQ(labels(), (std::vector<std::string>{"P[1]", "P[3]", "P[2]"}));
    click("moveUpButton");
    EXPECT_EQ(labels(), (std::vector<std::string>{"P[3]", "P[1]", "P[2]"}));
    EXPECT_FALSE(button("moveUpButton")->isEnabled()); // first row
    click("moveDownButton");
    EXPECT_EQ(labels(), (std::vector<std::string>{"P[1]", "P[3]", "P[2]"}));
    EXPECT_EQ(table()->selectionModel()->selectedRows().value(0).row(), 1);

    // Touch up P[1] (row 0) with a new pose: angles replaced, label and speeds kept.
    model().setData(model().index(0, PointTableModel::V1), 33.0);
    session.sendJointTarget({0, 10, 20}, Eigen::Vector3d::Zero());
    table()->selectRow(0);
    click("touchUpButton");
    EXPECT_EQ(model().points()[0].label, "P[1]");
    EXPECT_EQ(model().points()[0].anglesDeg, core::JointAngles(0, 10, 20));
    EXPECT_EQ(model().points()[0].speedsDegPerS[0], 33.0);

    click("deleteButton");
    EXPECT_EQ(labels(), (std::vector<std::string>{"P[3]", "P[2]"}));
    EXPECT_EQ(table()->selectionModel()->selectedRows().value(0).row(), 0);
    table()->clearSelection();
    EXPECT_FALSE(button("deleteButton")->isEnabled());
    EXPECT_FALSE(button("touchUpButton")->isEnabled());
    EXPECT_FALSE(button("goToButton")->isEnabled());
    click("addButton"); // never repeats a label
    EXPECT_EQ(labels(), (std::vector<std::string>{"P[3]", "P[2]", "P[4]"}));
}

TEST_F(PositionWindowTest, MaybeSaveFollowsTheAnswer) {
    EXPECT_TRUE(window->maybeSave()); // nothing to save: no question
    EXPECT_EQ(questions, 0);

    click("addButton");
    ASSERT_TRUE(model().isModified());
    unsavedAnswer = QMessageBox::Cancel;
    EXPECT_FALSE(window->maybeSave());
    EXPECT_TRUE(model().isModified());
    unsavedAnswer = QMessageBox::Discard;
    EXPECT_TRUE(window->maybeSave());
    EXPECT_EQ(questions, 2);

    unsavedAnswer = QMessageBox::Save;
    saveAnswer.clear(); // the student cancels the file dialog: not saved, do not close
    EXPECT_FALSE(window->maybeSave());
    EXPECT_TRUE(model().isModified());
    saveAnswer = path("kept.csv");
    EXPECT_TRUE(window->maybeSave());
    EXPECT_FALSE(model().isModified());
    EXPECT_TRUE(QFile::exists(saveAnswer));
}

TEST_F(PositionWindowTest, SendWithoutARobotSaysSoAndSendsNothing) {
    model().setPoints(threeFastPoints());
    click("sendButton");
    EXPECT_FALSE(engine().active());
    EXPECT_TRUE(window->statusText().contains(QLatin1String("not connected")))
        << window->statusText().toStdString();
    EXPECT_TRUE(button("sendButton")->isEnabled());
}

TEST_F(PositionWindowTest, SendReplaysThreePointsInOrderOnTheEmbeddedRobot) {
    ASSERT_NO_FATAL_FAILURE(connectEmbedded());
    model().setPoints(threeFastPoints());
    std::vector<std::size_t> reachedRows;
    std::vector<int> highlightedWhenSent;
    std::vector<QString> statusWhenReached;
    // Connected after the window's own slot, so it sees what the window made of each event.
    QObject::connect(&session.replay(), &link::ReplayDriver::replayEvent, window.get(),
                     [&](const ReplayEvent& e) {
                         if (e.type == ReplayEventType::PointSent) {
                             highlightedWhenSent.push_back(model().activeRow());
                         } else if (e.type == ReplayEventType::PointReached) {
                             reachedRows.push_back(e.row);
                             statusWhenReached.push_back(window->statusText());
                         }
                     });
    QSignalSpy ended(&session.replay(), &link::ReplayDriver::replayEnded);

    click("sendButton");
    EXPECT_EQ(engine().state(), ReplayState::Running);
    EXPECT_EQ(model().activeRow(), 0);
    EXPECT_TRUE(model().data(model().index(0, 0), Qt::BackgroundRole).isValid());
    // The table is locked while the replay runs.
    EXPECT_FALSE(button("sendButton")->isEnabled());
    EXPECT_FALSE(button("addButton")->isEnabled());
    EXPECT_FALSE(button("openButton")->isEnabled());
    EXPECT_TRUE(button("pauseButton")->isEnabled());
    EXPECT_TRUE(button("stopButton")->isEnabled());
    EXPECT_FALSE(button("resumeButton")->isEnabled());
    EXPECT_EQ(table()->editTriggers(), QAbstractItemView::NoEditTriggers);

    ASSERT_TRUE(ended.wait(kReplayTimeoutMs));
    EXPECT_TRUE(ended.first().first().toBool()) << ended.first().at(1).toString().toStdString();
    EXPECT_EQ(engine().state(), ReplayState::Finished);
    EXPECT_EQ(reachedRows, (std::vector<std::size_t>{0, 1, 2}));
    EXPECT_EQ(highlightedWhenSent, (std::vector<int>{0, 1, 2}));
    ASSERT_EQ(statusWhenReached.size(), 3u);
    EXPECT_EQ(statusWhenReached[0], QStringLiteral("row 1 of 3 reached"));
    EXPECT_EQ(statusWhenReached[2], QStringLiteral("row 3 of 3 reached"));
    EXPECT_TRUE(window->statusText().contains(QLatin1String("finished")));

    const link::RobotFeedback& fb = session.link().lastFeedback();
    ASSERT_TRUE(fb.hasActuals);
    const core::JointAngles last = threeFastPoints()[2].anglesDeg;
    for (int j = 0; j < 3; ++j) {
        EXPECT_NEAR(fb.anglesDeg[j], last[j], 0.1) << "joint " << j + 1;
    }
    auto* progress = widget<QProgressBar>("progressBar");
    EXPECT_EQ(progress->maximum(), 3);
    EXPECT_EQ(progress->value(), 3);
    EXPECT_EQ(model().activeRow(), -1);
    EXPECT_TRUE(button("sendButton")->isEnabled());
    EXPECT_TRUE(button("addButton")->isEnabled());
    EXPECT_FALSE(button("stopButton")->isEnabled());
    EXPECT_NE(table()->editTriggers(), QAbstractItemView::NoEditTriggers);
}

TEST_F(PositionWindowTest, PauseResumeAndStopButtonsDriveTheEngine) {
    ASSERT_NO_FATAL_FAILURE(connectEmbedded());
    model().setPoints(threeSlowPoints());
    QSignalSpy ended(&session.replay(), &link::ReplayDriver::replayEnded);
    click("sendButton");
    ASSERT_EQ(engine().state(), ReplayState::Running);

    // Pause while P[1] is in flight: the robot finishes that move, nothing new is sent.
    click("pauseButton");
    EXPECT_EQ(engine().state(), ReplayState::Pausing);
    EXPECT_FALSE(button("pauseButton")->isEnabled());
    EXPECT_TRUE(button("resumeButton")->isEnabled());
    click("resumeButton");
    EXPECT_EQ(engine().state(), ReplayState::Running);
    click("pauseButton");
    ASSERT_EVENTUALLY(engine().state() == ReplayState::Paused, kReplayTimeoutMs);
    EXPECT_EQ(engine().pointsReached(), 1u);
    EXPECT_EQ(engine().currentRow(), 1u);
    EXPECT_TRUE(window->statusText().contains(QLatin1String("paused at row 2 of 3")))
        << window->statusText().toStdString();
    EXPECT_TRUE(button("resumeButton")->isEnabled());
    EXPECT_TRUE(button("stopButton")->isEnabled());
    EXPECT_FALSE(button("sendButton")->isEnabled());

    click("resumeButton");
    EXPECT_EQ(engine().state(), ReplayState::Running);
    EXPECT_EQ(model().activeRow(), 1); // P[2] sent
    click("stopButton");
    EXPECT_EQ(engine().state(), ReplayState::Stopped);
    ASSERT_EQ(ended.size(), 1);
    EXPECT_FALSE(ended.first().first().toBool());
    EXPECT_TRUE(window->statusText().contains(QLatin1String("stopped at row 2")))
        << window->statusText().toStdString();
    EXPECT_EQ(model().activeRow(), -1);
    EXPECT_FALSE(button("stopButton")->isEnabled());
    EXPECT_FALSE(button("pauseButton")->isEnabled());
    EXPECT_FALSE(button("resumeButton")->isEnabled());
    EXPECT_TRUE(button("sendButton")->isEnabled());
}

TEST_F(PositionWindowTest, ALostLinkPausesTheReplayUntilResume) {
    ASSERT_NO_FATAL_FAILURE(connectEmbedded());
    model().setPoints(threeSlowPoints());
    QSignalSpy ended(&session.replay(), &link::ReplayDriver::replayEnded);
    click("sendButton");
    session.disconnectRobot();
    ASSERT_EVENTUALLY(engine().state() == ReplayState::LinkLost, kConnectTimeoutMs);
    EXPECT_TRUE(window->statusText().contains(QLatin1String("link lost at row 1 of 3")))
        << window->statusText().toStdString();
    EXPECT_FALSE(button("resumeButton")->isEnabled());
    EXPECT_TRUE(button("stopButton")->isEnabled());

    ASSERT_NO_FATAL_FAILURE(connectEmbedded());
    ASSERT_EVENTUALLY(engine().state() == ReplayState::Paused, kConnectTimeoutMs);
    EXPECT_TRUE(window->statusText().contains(QLatin1String("Link restored")))
        << window->statusText().toStdString();
    EXPECT_TRUE(ended.isEmpty());
    click("resumeButton");
    EXPECT_EQ(engine().state(), ReplayState::Running);
    EXPECT_EQ(model().activeRow(), 0); // P[1] is sent again: it was never confirmed
    click("stopButton");
    EXPECT_EQ(engine().state(), ReplayState::Stopped);
}

TEST_F(PositionWindowTest, GoToMovesTheRobotAndRefusesAPoseOutsideTheLimits) {
    ASSERT_NO_FATAL_FAILURE(connectEmbedded());
    core::PointList list;
    list.add({"P[1]", {15, 10, 5}, {90, 90, 90}});
    list.add({"Bad", {95, 10, 5}, {0, 0, 0}}); // joint 1 beyond its 89° limit
    model().setPoints(list);

    table()->selectRow(0);
    click("goToButton");
    EXPECT_EQ(session.lastTarget(), core::JointAngles(15, 10, 5));
    ASSERT_EVENTUALLY((session.link().lastFeedback().anglesDeg - core::JointAngles(15, 10, 5))
                              .cwiseAbs()
                              .maxCoeff() < 0.1,
                      kReplayTimeoutMs);
    // The jog owns the robot until it is reached: then Send may start a replay.
    ASSERT_EVENTUALLY(session.motion().owner() == link::MotionSource::None, kReplayTimeoutMs);

    table()->selectRow(1);
    click("goToButton");
    EXPECT_EQ(session.lastTarget(), core::JointAngles(15, 10, 5)); // not sent
    EXPECT_TRUE(window->statusText().startsWith(QLatin1String("Bad not sent")))
        << window->statusText().toStdString();

    // Send refuses the whole list: nothing moves, the bad row is selected.
    click("sendButton");
    EXPECT_EQ(engine().state(), ReplayState::Failed);
    EXPECT_EQ(table()->selectionModel()->selectedRows().value(0).row(), 1);
    EXPECT_TRUE(window->statusText().contains(QLatin1String("row 2 (Bad)")))
        << window->statusText().toStdString();
    EXPECT_TRUE(button("sendButton")->isEnabled());
}

/// Benchmark-style: the largest gap between 10 ms timer ticks while three points replay on the
/// embedded robot. Reported (stdout and the test's XML properties), not asserted: the machine
/// is shared and its scheduling noise is not this window's fault.
TEST_F(PositionWindowTest, EventLoopKeepsTickingDuringAReplay) {
    ASSERT_NO_FATAL_FAILURE(connectEmbedded());
    model().setPoints(threeFastPoints());
    QSignalSpy ended(&session.replay(), &link::ReplayDriver::replayEnded);

    QElapsedTimer clock;
    qint64 lastTickNs = 0;
    qint64 maxGapNs = 0;
    std::vector<qint64> gapsNs;
    QTimer ticker;
    ticker.setTimerType(Qt::PreciseTimer);
    ticker.setInterval(10);
    QObject::connect(&ticker, &QTimer::timeout, [&] {
        const qint64 now = clock.nsecsElapsed();
        gapsNs.push_back(now - lastTickNs);
        maxGapNs = std::max(maxGapNs, now - lastTickNs);
        lastTickNs = now;
    });
    clock.start();
    ticker.start();
    click("sendButton");
    ASSERT_TRUE(ended.wait(kReplayTimeoutMs));
    ticker.stop();
    const double replayMs = static_cast<double>(clock.nsecsElapsed()) / 1e6;
    EXPECT_TRUE(ended.first().first().toBool());
    ASSERT_FALSE(gapsNs.empty());

    std::sort(gapsNs.begin(), gapsNs.end());
    const double maxGapMs = static_cast<double>(maxGapNs) / 1e6;
    const double medianGapMs = static_cast<double>(gapsNs[gapsNs.size() / 2]) / 1e6;
    const double p99GapMs = static_cast<double>(gapsNs[gapsNs.size() * 99 / 100]) / 1e6;
    RecordProperty("event_loop_max_gap_ms", std::to_string(maxGapMs));
    RecordProperty("event_loop_median_gap_ms", std::to_string(medianGapMs));
    RecordProperty("event_loop_p99_gap_ms", std::to_string(p99GapMs));
    RecordProperty("event_loop_ticks", std::to_string(gapsNs.size()));
    std::cout << "[ measure  ] replay of 3 points: " << replayMs << " ms, " << gapsNs.size()
              << " ticks of 10 ms; gap median " << medianGapMs << " ms, p99 " << p99GapMs
              << " ms, max " << maxGapMs << " ms\n";
}

} // namespace
} // namespace deltalab::app
