#pragma once

/// PositionWindow: the pendant's Position subwindow (docs/design.md §1) — the taught-point
/// table of the session (RobotSession::points()) with Open / Save / Save As (CSV of docs/design.md
/// §6 through core::PointCsv; Save As also offers the original tool's headerless format), Add /
/// Delete / Move up / Move down / Touch up / Go to, and "Send": a non-blocking replay of the list
/// through RobotSession::replay() with the current row highlighted, a progress bar, a "row k of n
/// reached" status line, Pause / Resume / Stop and a loop count.
///
/// Threading: GUI thread only. Nothing here waits: the replay is core's state machine driven by
/// the link's queued signals (link::ReplayDriver), and this window only reacts to its events.
///
/// Dialogs are injectable (docs/design.md §9: a modal dialog blocks a test): the file choosers and
/// the unsaved-changes question default to QFileDialog / QMessageBox and can be replaced.
/// Errors in the paths tests exercise (a bad file, a refused save, a refused target) go to the
/// status line, never to a modal box.
///
/// While a replay is active the table is read-only and the editing buttons are disabled, so the
/// highlighted row is always the row the engine is working on (the engine replays a copy of
/// the list anyway).

#include <functional>
#include <memory>

#include <QAbstractItemView>
#include <QMessageBox>
#include <QString>
#include <QWidget>

#include <deltalab/app/file_dialogs.h>
#include <deltalab/core/kinematics_types.h>
#include <deltalab/core/point_csv.h>
#include <deltalab/core/replay_engine.h>

namespace deltalab::app {

namespace Ui {
class PositionWindow;
}

class RobotSession;

class PositionWindow : public QWidget {
    Q_OBJECT
public:
    /// Chooses a file: returns its path, or an empty string when the user cancelled.
    using FileChooser = app::FileChooser;                       ///< file_dialogs.h
    using FileTypeChooser = app::FileTypeChooser;               ///< file_dialogs.h
    using UnsavedChangesQuestion = app::UnsavedChangesQuestion; ///< file_dialogs.h

    /// The session must outlive the window.
    explicit PositionWindow(RobotSession& session, QWidget* parent = nullptr);
    ~PositionWindow() override;

    // ---- injectable dialogs (defaults: QFileDialog / QMessageBox::question) ----
    void setOpenFileChooser(FileChooser chooser);
    /// Save As's chooser when the file type does not matter: it always saves DeltaLab's format.
    void setSaveFileChooser(FileChooser chooser);
    /// Save As's chooser with the file type: kDeltaLabFileType or kOriginalFileType (the
    /// original tool's headerless rows, core::PointCsvFormat::Original).
    void setSaveFileTypeChooser(FileTypeChooser chooser);
    /// The file types Save As offers, as QFileDialog filters.
    static QString deltaLabFileType();
    static QString originalFileType();
    void setUnsavedChangesQuestion(UnsavedChangesQuestion question);

    /// True when it is fine to close or replace the table: nothing unsaved, or the user chose
    /// Discard, or Save and the save succeeded. False for Cancel or a failed / cancelled save.
    bool maybeSave();

    /// Loads `path` into the table (all or nothing). On failure the table is unchanged and the
    /// status line shows "file:line: reason". Does not ask about unsaved changes.
    bool loadFile(const QString& path);
    /// At start: loads the point file of the last session (the last one opened or saved),
    /// saying so in the status line; when it is gone or no longer loads, the table stays empty
    /// and the status line says why. False when nothing was loaded.
    bool reopenLastFile();
    /// Saves the table atomically to `path` in `format` and makes it the current file (Save
    /// then keeps that format). Loading a file also remembers its format.
    bool saveToFile(const QString& path,
                    core::PointCsvFormat format = core::PointCsvFormat::DeltaLab);
    /// The format Save writes the current file in.
    core::PointCsvFormat currentFormat() const { return m_currentFormat; }
    /// The file the table was loaded from or last saved to; empty for a new table.
    QString currentFile() const { return m_currentFile; }
    /// The status line's text (also what tests check).
    QString statusText() const;

    /// The robot's current pose [deg]: the actual angles when the robot reports them, else the
    /// last target sent.
    core::JointAngles currentPose() const;

public slots:
    /// Asks about unsaved changes, then the open file chooser, then loads.
    void open();
    /// Saves to the current file, or asks for one (Save As) when there is none.
    bool save();
    bool saveAs();

    void addPoint();
    void deleteSelected();
    void moveSelectedUp();
    void moveSelectedDown();
    void touchUpSelected();
    void goToSelected();

    /// Starts the replay of the whole table (loop count from the spin box).
    void send();
    void pauseReplay();
    void resumeReplay();
    void stopReplay();

private:
    void onReplayEvent(const core::ReplayEvent& event);
    void onReplayEnded(bool ok, const QString& message);
    int selectedRow() const;
    QString labelOf(int row) const; ///< the label of point `row` (0-based)
    void selectRow(int row);
    void moveSelected(int delta);
    /// Enables the buttons and the table's editing for the replay state and the selection.
    void updateControls();
    void updateFileLabel();
    void setStatus(const QString& text, bool error = false);
    QString startDirectory() const;
    void rememberFile(const QString& path);

    RobotSession& m_session;
    std::unique_ptr<Ui::PositionWindow> m_ui;
    FileChooser m_openChooser;
    FileTypeChooser m_saveChooser;
    UnsavedChangesQuestion m_unsavedQuestion;
    QString m_currentFile;
    core::PointCsvFormat m_currentFormat = core::PointCsvFormat::DeltaLab;
    /// The table's edit triggers from the form, restored after a replay.
    QAbstractItemView::EditTriggers m_editTriggers;
    /// The last "row k of n reached" line of the running replay.
    QString m_lastReached;
    /// The link dropped during this replay and the "paused" after it is still to come.
    bool m_linkWasLost = false;
};

} // namespace deltalab::app
