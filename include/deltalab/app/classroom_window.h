#pragma once

/// ClassroomWindow (Window → Classroom, `deltalab --classroom ROSTER`): the instructor's
/// dashboard over a class of robots — a grid of ClassroomTiles, one per robot of a roster
/// (classroom_roster.h), each watched through the robot's observer port by a link::LabWatch
/// (its own thread; input registers only, at a rate that adapts to the class's size). Sort
/// (roster order, or the robots that need attention first) and filter (idle for more than N
/// minutes); a click on a tile opens that robot's read-only watch pendant (a `deltalab --host
/// H --port OBSERVER` of its own). The instructor's actions go through each robot's
/// instructor port: inject a fault into the selected robots, clear their faults, HOLD all.
///
/// Child object names (for tests): the form's (openRosterButton, rosterLabel, sortCombo,
/// idleFilter, idleMinutes, tilesArea, selectAllButton, faultCombo, injectButton,
/// clearButton, holdAllButton, statusLabel).
///
/// Threading: GUI thread only; the watch answers with queued signals and nothing here waits.

#include <functional>
#include <memory>
#include <vector>

#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

#include <deltalab/app/classroom_roster.h>
#include <deltalab/app/classroom_tile.h>
#include <deltalab/app/file_dialogs.h>
#include <deltalab/link/lab_watch.h>

namespace Ui {
class ClassroomWindow;
}

namespace deltalab::app {

class RobotSession;

class ClassroomWindow : public QWidget {
    Q_OBJECT
public:
    /// Opens a robot's watch pendant; the default starts this program with --host and --port.
    using WatchLauncher = std::function<bool(const RosterEntry&)>;
    /// How often the tiles' idle times, the sort and the filter are brought up to date [ms].
    static constexpr int kRefreshMs = 1000;

    explicit ClassroomWindow(QWidget* parent = nullptr);
    /// For the window registry: the dashboard needs nothing of the pendant's own robot.
    explicit ClassroomWindow(RobotSession& session, QWidget* parent = nullptr);
    ~ClassroomWindow() override;

    /// Reads the roster at `path` and watches its robots; false with the status line saying
    /// why ("FILE:LINE: …") when it cannot, and the robots watched before stay.
    bool loadRoster(const QString& path);
    /// Watches `robots`; `title` says where they came from.
    void setRoster(const std::vector<RosterEntry>& robots, const QString& title);
    const std::vector<RosterEntry>& roster() const { return m_roster; }

    /// Tile `robot` of the roster (in roster order, whatever the sort), nullptr if none.
    ClassroomTile* tile(int robot) const;
    /// The roster indices of the tiles shown, in the order shown.
    std::vector<int> shownOrder() const { return m_shown; }
    /// What the dashboard knows of robot `robot`.
    const TileState& state(int robot) const { return m_states.at(static_cast<std::size_t>(robot)); }
    /// The status line's text.
    QString statusText() const;
    /// The watch over the roster's robots (for a measurement to count its readings).
    const link::LabWatch& watch() const { return m_watch; }

    void setWatchLauncher(WatchLauncher launcher) { m_launcher = std::move(launcher); }
    void setFileChooser(FileChooser chooser) { m_chooseFile = std::move(chooser); }

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    /// One instructor action on some robots, until each has answered.
    struct Action {
        QString what; ///< "HOLD", "Stalled motor: joint 1 jammed", "Clear faults"
        int pending = 0;
        int done = 0;
        QStringList failures; ///< "Robot 3: no instructor port in the roster"
    };

    void openRoster();
    void onReading(int robot, const link::WatchReading& reading);
    void onState(int robot, link::WatchState state, const QString& reason);
    void onWriteDone(int robot, bool ok, const QString& error);
    void refresh();
    /// Puts the tiles the sort and the filter give into the grid, if that changed.
    void relayout(bool force = false);
    std::vector<int> selected() const;
    void inject();
    void clearFaults();
    void holdAll();
    void startAction(const QString& what, const std::vector<int>& robots,
                     const std::function<void(int)>& send);
    void updateActions();

    std::unique_ptr<::Ui::ClassroomWindow> m_ui;
    link::LabWatch m_watch;
    std::vector<RosterEntry> m_roster;
    std::vector<TileState> m_states;
    std::vector<ClassroomTile*> m_tiles;
    std::vector<int> m_shown;
    int m_columns = 0;
    QElapsedTimer m_clock;
    QTimer m_refresh;
    Action m_action;
    WatchLauncher m_launcher;
    FileChooser m_chooseFile = openFileDialog();
};

} // namespace deltalab::app
