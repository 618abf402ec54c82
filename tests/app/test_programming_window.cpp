/// ProgrammingWindow driven through its real widgets on the offscreen platform, against the
/// session's embedded virtual robot: a shipped example loaded through the (injected) open
/// chooser and run to END, single-stepped, aborted mid-move; a syntax error listed with
/// LINE:COL as you type; the screenshot for docs/program-language.md.

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QListWidget>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBlock>
#include <gtest/gtest.h>

#include <deltalab/app/code_editor.h>
#include <deltalab/app/programming_window.h>
#include <deltalab/app/robot_session.h>
#include <deltalab/link/program_driver.h>

#include "app_test_support.h"
#include "qt_gtest.h"

namespace deltalab::app {
namespace {

using core::tp::RunState;

class ProgrammingWindowTest : public ::testing::Test {
protected:
    void SetUp() override {
        window = std::make_unique<ProgrammingWindow>(session);
        window->setOpenFileChooser([this](QWidget*, const QString&, const QString&,
                                          const QString&) { return openAnswer; });
        window->setSaveFileChooser([this](QWidget*, const QString&, const QString&,
                                          const QString&) { return saveAnswer; });
        window->resize(900, 560);
        window->show();
    }

    void open(const QString& name) {
        openAnswer = QDir(test::programsDir()).absoluteFilePath(name);
        click("openButton");
        ASSERT_EQ(window->currentFile(), QFileInfo(openAnswer).absoluteFilePath())
            << window->statusText().toStdString();
        ASSERT_TRUE(window->problemTexts().isEmpty())
            << window->problemTexts().join(QLatin1Char('\n')).toStdString();
    }

    void click(const char* name) {
        auto* button = window->findChild<QPushButton*>(QLatin1String(name));
        ASSERT_NE(button, nullptr) << name;
        ASSERT_TRUE(button->isEnabled()) << name;
        QTest::mouseClick(button, Qt::LeftButton);
    }

    QString registerValue(const QString& name) {
        auto* table = window->findChild<QTableWidget*>(QStringLiteral("registerTable"));
        for (int r = 0; table && r < table->rowCount(); ++r) {
            if (table->item(r, 0) && table->item(r, 0)->text() == name) {
                return table->item(r, 1)->text();
            }
        }
        return {};
    }

    RunState state() const { return window->driver().runner().state(); }

    RobotSession session;
    std::unique_ptr<ProgrammingWindow> window;
    QString openAnswer;
    QString saveAnswer;
};

TEST_F(ProgrammingWindowTest, RunsTheCounterLoopExampleToEnd) {
    ASSERT_TRUE(test::connectFastEmbedded(session, 20.0));
    ASSERT_NO_FATAL_FAILURE(open(QStringLiteral("counter_loop.ls")));
    EXPECT_EQ(window->objectName(), QStringLiteral("ProgrammingWindow"));
    EXPECT_EQ(window->windowTitle(), QStringLiteral("Programming"));
    const std::uint64_t before = test::embeddedTarget(session).acceptedMoves;
    click("runButton");
    ASSERT_EQ(state(), RunState::Running) << window->statusText().toStdString();
    EXPECT_TRUE(window->editor().isReadOnly());
    ASSERT_EVENTUALLY(state() == RunState::Finished, 30000);
    EXPECT_TRUE(window->statusText().startsWith(QStringLiteral("END reached")))
        << window->statusText().toStdString();
    EXPECT_EQ(registerValue(QStringLiteral("R[2]")), QStringLiteral("15")); // 1+2+3+4+5
    EXPECT_EQ(registerValue(QStringLiteral("R[1]")), QStringLiteral("5"));
    EXPECT_EQ(test::embeddedTarget(session).acceptedMoves - before, 11u); // 10 strokes + home
    EXPECT_FALSE(window->editor().isReadOnly());
}

TEST_F(ProgrammingWindowTest, StepExecutesOneStatementPerClick) {
    ASSERT_TRUE(test::connectFastEmbedded(session, 20.0));
    ASSERT_NO_FATAL_FAILURE(open(QStringLiteral("square.ls")));
    click("stepButton"); // starts paused on the first statement
    ASSERT_EQ(state(), RunState::Paused) << window->statusText().toStdString();
    EXPECT_EQ(window->runningLine(), 5);
    // Each Step runs one statement and highlights it: 5 (comment), 6 (OVERRIDE), 7 (J), 8 (L),
    // 9 (L), each move to its end.
    const int expected[] = {5, 6, 7, 8, 9};
    for (std::size_t i = 0; i < std::size(expected); ++i) {
        click("stepButton");
        ASSERT_EVENTUALLY(state() == RunState::Paused &&
                              window->driver().runner().statementsExecuted() == i + 1,
                          15000);
        ASSERT_EVENTUALLY(window->runningLine() == expected[i], 2000);
        EXPECT_EQ(window->editor().markedLine(), expected[i]);
    }
    click("abortButton");
    EXPECT_EQ(state(), RunState::Aborted);
}

TEST_F(ProgrammingWindowTest, AbortStopsTheProgramMidMove) {
    ASSERT_TRUE(test::connectFastEmbedded(session, 1.0)); // real time: moves take seconds
    ASSERT_NO_FATAL_FAILURE(open(QStringLiteral("square.ls")));
    click("runButton");
    ASSERT_EVENTUALLY(window->runningLine() == 8 &&
                          session.link().lastFeedback().speedsDegPerS.norm() > 1.0,
                      15000);
    const std::uint64_t accepted = test::embeddedTarget(session).acceptedMoves;
    click("abortButton");
    EXPECT_EQ(state(), RunState::Aborted);
    EXPECT_TRUE(window->statusText().contains(QStringLiteral("aborted at line 8")))
        << window->statusText().toStdString();
    EXPECT_FALSE(window->editor().isReadOnly());
    // HOLD (no target more), then nothing more of the square: the robot is held where it
    // stopped, short of the corner, never "reached".
    ASSERT_EVENTUALLY(session.link().lastFeedback().held() &&
                          (session.link().lastFeedback().status & core::regs::kStatusMoving) == 0,
                      5000);
    EXPECT_EQ(test::embeddedTarget(session).acceptedMoves, accepted);
    EXPECT_EQ(session.link().lastFeedback().status & core::regs::kStatusReached, 0);
}

TEST_F(ProgrammingWindowTest, ASyntaxErrorIsListedWithLineAndColumnAsYouType) {
    window->editor().setPlainText(
        QStringLiteral("R[1]=0 ;\nJ P[1] 50mm/sec FINE ;\nJMP LBL[7 ;\n"));
    ASSERT_EVENTUALLY(window->problemTexts().size() == 3, 3000);
    const QStringList problems = window->problemTexts();
    EXPECT_EQ(problems, (QStringList{QStringLiteral("2:3  P[1] is not taught (no /POS section and "
                                                    "the Position table has 0 rows)"),
                                     QStringLiteral("2:8  J speed must be in %, not mm/sec"),
                                     QStringLiteral("3:11  expected ']', found ';'")}));
    // The wavy underlines sit on the problems' lines.
    int underlines = 0;
    for (const QTextEdit::ExtraSelection& s : window->editor().extraSelections()) {
        underlines += s.format.underlineStyle() == QTextCharFormat::WaveUnderline ? 1 : 0;
    }
    EXPECT_EQ(underlines, problems.size());
    // Clicking a problem jumps there.
    auto* list = window->findChild<QListWidget*>(QStringLiteral("problemList"));
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {},
                      list->visualItemRect(list->item(1)).center());
    EXPECT_EQ(window->editor().textCursor().blockNumber() + 1, 2);
    EXPECT_EQ(window->editor().textCursor().positionInBlock() + 1, 8);
    // Fixed: the list empties.
    window->editor().setPlainText(QStringLiteral("R[1]=0 ;\nEND ;\n"));
    ASSERT_EVENTUALLY(window->problemTexts().isEmpty(), 3000);
}

TEST_F(ProgrammingWindowTest, RefusedFeaturesAndIgnoredOptionsAreListedAndWrap) {
    window->editor().setPlainText(QStringLiteral(
        "/PROG CELL\n/MN\n 1: DO[39]=ON ;\n 2: J P[1] 50% CNT50 ACC80 ;\n/POS\nP[1]{\n GP1:\n"
        " UF : 0, UT : 1,\n J1= 10.000 deg, J2= 10.000 deg, J3= 10.000 deg\n};\n/END\n"));
    ASSERT_EVENTUALLY(window->problemTexts().size() == 2, 3000);
    EXPECT_EQ(
        window->problemTexts(),
        (QStringList{QStringLiteral("3:8  DO[39] is not supported by DeltaLab (the virtual "
                                    "robot has DO[1]..DO[16])"),
                     QStringLiteral("4:22  note: ACC80 is ignored: DeltaLab's path planner "
                                    "has no such option (the robot goes to the same place)")}));
    // The panel is narrow: a long message wraps instead of hiding behind a scroll bar.
    auto* list = window->findChild<QListWidget*>(QStringLiteral("problemList"));
    EXPECT_TRUE(list->wordWrap());
    EXPECT_EQ(list->horizontalScrollBarPolicy(), Qt::ScrollBarAlwaysOff);
}

TEST_F(ProgrammingWindowTest, SavesAtomicallyAndReopens) {
    QTemporaryDir dir;
    ASSERT_NO_FATAL_FAILURE(open(QStringLiteral("square.ls")));
    window->editor().appendPlainText(QStringLiteral("! added"));
    saveAnswer = dir.filePath(QStringLiteral("copy")); // ".ls" is added
    click("saveAsButton");
    QFile saved(dir.filePath(QStringLiteral("copy.ls")));
    ASSERT_TRUE(saved.open(QIODevice::ReadOnly)) << window->statusText().toStdString();
    EXPECT_TRUE(saved.readAll().endsWith("! added"));
    EXPECT_EQ(window->currentFile(), QFileInfo(saved).absoluteFilePath());
}

/// The screenshot of docs/program-language.md (written when DELTALAB_SCREENSHOT_DIR is set).
TEST_F(ProgrammingWindowTest, Screenshot) {
    ASSERT_TRUE(test::connectFastEmbedded(session, 20.0));
    ASSERT_NO_FATAL_FAILURE(open(QStringLiteral("counter_loop.ls")));
    click("runButton");
    ASSERT_EVENTUALLY(state() == RunState::Finished, 30000);
    // A problem to show: a CNT beyond 100 typed into line 11.
    QTextCursor c(window->editor().document()->findBlockByNumber(10));
    c.movePosition(QTextCursor::EndOfBlock);
    c.movePosition(QTextCursor::StartOfBlock, QTextCursor::KeepAnchor);
    c.insertText(QStringLiteral("   7:    J P[2:Right] 80% CNT150 ;"));
    ASSERT_EVENTUALLY(window->problemTexts().size() == 1, 3000);
    window->editor().goTo(11, 30);
    const QByteArray dirEnv = qgetenv("DELTALAB_SCREENSHOT_DIR");
    const QPixmap shot = window->grab();
    EXPECT_FALSE(shot.isNull());
    if (!dirEnv.isEmpty()) {
        EXPECT_TRUE(shot.save(
            QDir(QString::fromLocal8Bit(dirEnv)).filePath(QStringLiteral("programming.png"))));
    }
}

} // namespace
} // namespace deltalab::app
