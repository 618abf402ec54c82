#pragma once

/// ProgrammingWindow: the pendant's Programming subwindow (docs/design.md §7) — a TP
/// program editor with line numbers and syntax colours (CodeEditor, TpHighlighter), its
/// problems re-checked as you type (core's TpParser + TpChecker after a short pause; wavy
/// underline at the place, and a LINE:COL list that jumps there), Open / Save / Save As of .ls
/// files (saved atomically), and the program run on the session's robot through
/// link::ProgramDriver: Run / Step / Pause / Abort, OVERRIDE, the running line highlighted, the
/// R[] and PR[] registers in a table refreshed while it runs, a run-time error with its line.
///
/// P[n] come from the program's /POS section, else from the Position table
/// (RobotSession::points()). CALL looks for NAME.ls beside the open file.
///
/// Threading: GUI thread only. Nothing waits: the runner is a step function ticked by the
/// driver's timer, and this window only reacts to its signals. File dialogs are injectable
/// (docs/design.md §9: a modal dialog blocks a test).

#include <functional>
#include <memory>

#include <QString>
#include <QTimer>
#include <QWidget>

#include <deltalab/app/file_dialogs.h>
#include <deltalab/core/tp_syntax.h>

class QFileDevice;
class QTextEdit;

namespace deltalab::link {
class ProgramDriver;
}

namespace deltalab::app {

namespace Ui {
class ProgrammingWindow;
}

class CodeEditor;
class RobotSession;
class TpHighlighter;

class ProgrammingWindow : public QWidget {
    Q_OBJECT
public:
    using FileChooser = app::FileChooser; ///< file_dialogs.h

    explicit ProgrammingWindow(RobotSession& session, QWidget* parent = nullptr);
    ~ProgrammingWindow() override;

    void setOpenFileChooser(FileChooser chooser);
    void setSaveFileChooser(FileChooser chooser);
    void setUnsavedChangesQuestion(UnsavedChangesQuestion question);

    /// True when it is fine to close or replace the program: nothing unsaved, or the user chose
    /// Save (and it saved) or Discard.
    bool maybeSave();

    /// Loads a .ls file into the editor; false (reason in the status line) when unreadable.
    bool loadFile(const QString& path);
    /// Writes the editor's text to `path` atomically; false with the reason in the status line.
    bool saveToFile(const QString& path);

    CodeEditor& editor() { return *m_editor; }
    const link::ProgramDriver& driver() const { return *m_driver; }
    QString currentFile() const { return m_path; }
    QString statusText() const;
    /// The problems as listed ("LINE:COL message").
    QStringList problemTexts() const;
    /// The line highlighted as running (1-based), 0 when none.
    int runningLine() const { return m_runningLine; }
    /// Parses and checks the editor's text now (it also happens shortly after each edit).
    void checkNow();

private:
    void onOpen();
    bool onSave();
    bool onSaveAs();
    void onRun();
    void onStep();
    void onPause();
    void onAbort();
    void onProblemClicked();
    void onLineChanged(int line);
    void onFinished(bool ok, const QString& message);
    bool startProgram(bool paused);
    void refreshRegisters();
    void updateButtons();
    void updateSelections();
    void updateFileLabel();
    void setStatus(const QString& text, bool error = false);
    QString folder() const;
    /// "Cannot … %1: %2" (`sentence`) with `path` and the file's error in the status line; false.
    bool fileFailed(const QString& sentence, const QString& path, const QFileDevice& file);

    RobotSession& m_session;
    std::unique_ptr<Ui::ProgrammingWindow> m_ui;
    CodeEditor* m_editor = nullptr;
    TpHighlighter* m_highlighter = nullptr;
    std::unique_ptr<link::ProgramDriver> m_driver;
    QTimer m_checkTimer;
    QTimer m_registerTimer;
    FileChooser m_openChooser;
    FileChooser m_saveChooser;
    UnsavedChangesQuestion m_unsavedQuestion;
    QString m_path;
    std::vector<core::tp::Problem> m_problems;
    int m_runningLine = 0;
    int m_errorLine = 0; ///< the line of the last run-time error, 0 when none
};

} // namespace deltalab::app
