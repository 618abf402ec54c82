#pragma once

/// CellPanel: the Virtual robot window's "Cell" page — the work cell of the robot on the link.
/// It chooses the embedded robot's scene (RobotSession::setEmbeddedScene(); for an external
/// robot the choice is deltasim's `--scene` and the box is off), resets the scene (coil 11,
/// any robot with the cell block), and shows the counters the robot reports (placed, dropped,
/// missed, collisions: RobotSession::cell()) and, when the scene has a belt, its speed and part
/// interval, which the embedded robot's may change.
///
/// Threading: GUI thread only; the coil write and the cell's reports are link answers, the
/// scene change an embedded-robot call answered queued. Nothing here waits.

#include <memory>

#include <QWidget>

namespace Ui {
class CellPanel;
}

namespace deltalab::app {

struct CellReport;
class RobotSession;

class CellPanel : public QWidget {
    Q_OBJECT
public:
    /// The session must outlive the panel.
    explicit CellPanel(RobotSession& session, QWidget* parent = nullptr);
    ~CellPanel() override;

    /// The status line's text (what the last reset or scene change did).
    QString statusText() const;

public slots:
    /// Writes coil 11: every part back where the scene has it.
    void resetScene();
    /// Embedded robot only: puts it in the scene `preset` ("" = the default cell).
    void chooseScene(const QString& preset);
    /// Embedded robot only: its belt's speed [mm/s] and part interval [s]
    /// (RobotSession::setEmbeddedBelt: the cell starts afresh).
    void setBelt(double speedMmPerS, double partIntervalS);

private:
    void showReport(const CellReport& report);
    void showScene();
    void updateControls();

    RobotSession& m_session;
    std::unique_ptr<::Ui::CellPanel> m_ui;
    quint64 m_resetRequest = 0;
    quint64 m_sceneRequest = 0;
};

} // namespace deltalab::app
