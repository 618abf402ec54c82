#pragma once

/// MainWindow: the pendant's frame — an MDI area hosting the subwindows of the original tool
/// (Control, Position, Communication, Dimensions, Programming) and DeltaLab's own (Robot view,
/// Monitor, I/O, Traffic log, Virtual robot), a Window menu that shows, hides, tiles and
/// cascades them and restores the original layout, and a status bar with the link state, a
/// position-reached lamp, the effector state and the last error. Closing a subwindow hides it
/// (as in the original); layout and geometry are saved with QSettings.
///
/// Map of the program: main.cpp builds a RobotSession (link, embedded robot, kinematics, point
/// table, replay) and this window; each subwindow is its own class taking the session.
/// GUI thread only.

#include <functional>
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
class ControlWindow;
class PositionWindow;
class CommunicationWindow;
class DimensionsWindow;
class ProgrammingWindow;
class RobotViewWindow;
class MonitorWindow;
class IoWindow;
class TrafficLogWindow;
class VirtualRobotWindow;
class UserGuideWindow;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    /// `locations`: where Help finds the user guide and the examples (the installed ones by
    /// default).
    explicit MainWindow(RobotSession& session, QWidget* parent = nullptr,
                        const DataLocations& locations = DataLocations::forApplication());
    ~MainWindow() override;

    /// Restores the default arrangement, scaled to the MDI area: Control on the left (~40 % of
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

    ControlWindow* controlWindow() const { return m_control; }
    PositionWindow* positionWindow() const { return m_position; }
    CommunicationWindow* communicationWindow() const { return m_communication; }
    DimensionsWindow* dimensionsWindow() const { return m_dimensions; }
    ProgrammingWindow* programmingWindow() const { return m_programming; }
    RobotViewWindow* robotViewWindow() const { return m_robotView; }
    MonitorWindow* monitorWindow() const { return m_monitor; }
    IoWindow* ioWindow() const { return m_io; }
    TrafficLogWindow* trafficLogWindow() const { return m_trafficLog; }
    VirtualRobotWindow* virtualRobotWindow() const { return m_virtualRobot; }
    /// The MDI subwindow holding `content`, or nullptr.
    QMdiSubWindow* subWindowOf(const QWidget* content) const;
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
        QWidget* content = nullptr;
        QMdiSubWindow* window = nullptr;
        QAction* toggle = nullptr;
    };

    QMdiSubWindow* addPane(QWidget* content, const QString& shortcut);
    /// The size of `content`'s subwindow at which its controls need no scrolling [px].
    QSize neededSize(const QWidget* content) const;
    /// Where a subwindow outside the arrangement opens: its needed size, bounded by the area.
    QRect ownPlace(const QWidget* content) const;
    void restoreLayout();
    /// Applies resetLayout() again if the six original subwindows are still where it put them.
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
    ControlWindow* m_control = nullptr;
    PositionWindow* m_position = nullptr;
    CommunicationWindow* m_communication = nullptr;
    DimensionsWindow* m_dimensions = nullptr;
    ProgrammingWindow* m_programming = nullptr;
    RobotViewWindow* m_robotView = nullptr;
    MonitorWindow* m_monitor = nullptr;
    IoWindow* m_io = nullptr;
    TrafficLogWindow* m_trafficLog = nullptr;
    VirtualRobotWindow* m_virtualRobot = nullptr;
    std::vector<Pane> m_panes;
    /// Where resetLayout() last put each of the six original subwindows; empty once restored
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
