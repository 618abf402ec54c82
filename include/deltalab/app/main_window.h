#pragma once

/// MainWindow: the pendant's frame — an MDI area hosting the subwindows of the registry
/// (window_registry.h: the original tool's Control, Position, Communication, Dimensions,
/// Programming, and DeltaLab's own Robot view, Monitor, I/O, Traffic log, Virtual robot), a
/// Window menu that shows, hides, tiles and cascades them and restores the original layout, and
/// a status bar with the link state, a position-reached lamp, the effector state and the last
/// error. Closing a subwindow hides it (as in the original); layout and geometry are saved with
/// QSettings.
///
/// Map of the program: main.cpp builds a RobotSession (link, embedded robot, kinematics, point
/// table, replay) and this window; each subwindow is its own class taking the session, built
/// from its registry entry. GUI thread only.

#include <memory>
#include <vector>

#include <QMainWindow>
#include <QPointer>

#include <deltalab/app/data_locations.h>

class QLabel;
class QMdiSubWindow;

namespace Ui {
class MainWindow;
}

namespace deltalab::app {

class RobotSession;
class UserGuideWindow;
struct WindowKind;
enum class DefaultPlace;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    /// `locations`: where Help finds the user guide and the examples (the installed ones by
    /// default).
    explicit MainWindow(RobotSession& session, QWidget* parent = nullptr,
                        const DataLocations& locations = DataLocations::forApplication());
    ~MainWindow() override;

    /// Restores the default arrangement (each window at its registry entry's DefaultPlace),
    /// scaled to the MDI area: Control on the left (~40 % of
    /// the width) above Communication, Position on the right (at least 8 rows of points)
    /// above the Robot view, with Dimensions beside the view when the area holds it whole.
    /// Each gets the size its controls need where the area allows it; the other subwindows
    /// are hidden and the Window menu opens each at its own size, over the right-hand side.
    /// Until a subwindow is moved or resized by hand, the arrangement follows the main
    /// window's size (maximise, a window manager's resize).
    void resetLayout();

    /// Window → Tile: the visible subwindows in a grid that fills the MDI area, never larger
    /// than it (the main window keeps its size).
    void tileWindows();

    /// The subwindow content of type `Window` (`window<ControlWindow>()`), never nullptr: a
    /// type the registry does not build is a programming error (qFatal).
    template <class Window>
    Window* window() const {
        for (const Pane& p : m_panes) {
            if (auto* content = qobject_cast<Window*>(p.content)) {
                return content;
            }
        }
        noWindowOf(Window::staticMetaObject.className());
    }
    /// The MDI subwindow holding `content`, or nullptr.
    QMdiSubWindow* subWindowOf(const QWidget* content) const;
    /// Shows `content`'s subwindow maximized, and keeps the arrangement as it is from then on
    /// (it no longer follows the main window's size), as after the user arranged it by hand:
    /// `deltalab --classroom` opens with the Classroom window filling the pendant. Call it once
    /// the window is shown and its first arrangement made (queued after the constructor).
    void showMaximizedAlone(const QWidget* content);
    /// At start: the Position window reopens the last session's point file; the status bar
    /// says what happened (PositionWindow::reopenLastFile).
    void reopenLastPointFile();
    /// A message in the status bar's message field, not coloured as an error.
    void showNote(const QString& text);
    /// The text of the status bar's link, reached, effector and error fields.
    QString statusText() const;

protected:
    void closeEvent(QCloseEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    struct Pane {
        const WindowKind* kind = nullptr;
        QWidget* content = nullptr;
        QMdiSubWindow* window = nullptr;
        QAction* toggle = nullptr;
    };

    [[noreturn]] static void noWindowOf(const char* type);
    void addPane(const WindowKind& kind, const QString& shortcut);
    /// The content the registry puts at `place` (one of the arranged places).
    QWidget* placed(DefaultPlace place) const;
    /// The size of `content`'s subwindow at which its controls need no scrolling [px].
    QSize neededSize(const QWidget* content) const;
    /// Where a subwindow outside the arrangement opens: its needed size, bounded by the area.
    QRect ownPlace(const QWidget* content) const;
    void restoreLayout();
    /// Applies resetLayout() again if the subwindows it arranged are still where it put them.
    void reflowIfDefault();
    void saveLayout() const;
    void setupStatusBar();
    /// The HOLD action: a toolbar button and Esc anywhere in the window (RobotSession::hold()).
    void setupHold();
    // Help menu: the guide in a window of its own, the examples folder in the file manager,
    // About with the version. None of them blocks: messages are window-modal and open().
    void showUserGuide();
    void showExamples();
    void showAbout();
    void showMessage(const QString& title, const QString& text);

    RobotSession& m_session;
    std::unique_ptr<::Ui::MainWindow> m_ui;
    QAction* m_holdAction = nullptr;
    std::vector<Pane> m_panes;
    /// Where resetLayout() last put each subwindow it arranged; empty once restored
    /// from the settings (the student's own arrangement).
    std::vector<std::pair<QMdiSubWindow*, QRect>> m_defaultRects;
    bool m_reflowQueued = false;
    QLabel* m_linkLabel = nullptr;
    QLabel* m_reachedLamp = nullptr;
    QLabel* m_effectorLabel = nullptr;
    QLabel* m_errorLabel = nullptr;
    DataLocations m_data;
    QPointer<UserGuideWindow> m_userGuide;
};

} // namespace deltalab::app
