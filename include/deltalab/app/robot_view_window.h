#pragma once

/// RobotViewWindow: the "Robot view" subwindow — a RobotView canvas under a small tool row
/// (view presets Top / Front / Side / Iso, orthographic projection, workspace envelope, target
/// ghost, trail and clear trail) and a status line.
///
/// It feeds the canvas from the session: the *actual* angles of each feedback (the target
/// angles when the robot has no extension block and reports no actuals), the effector and
/// sensor coils, every target sent (the ghost), the geometry, and the work cell: its layout is
/// the embedded robot's (RobotSession::knownCellScene(), from the copy of its configuration
/// kept in the GUI thread); its parts, counters and last collision are what the robot reports
/// (RobotSession::cell(), input registers 100–183), so an external deltasim's parts are drawn
/// too, at the default belt part's size, but not its table, bins or belt, which its registers
/// do not tell. Before a report (or on an older map) the embedded robot's parts are drawn where
/// its scene starts them. The belt's stripes advance at its speed while its output (DO[n]) is
/// on, by the feedback's timestamps; the photo-eye is lit while its input (DI[n]) is. GUI
/// thread only.

#include <memory>

#include <QWidget>

namespace deltalab::link {
struct RobotFeedback;
}

namespace deltalab::app {

namespace Ui {
class RobotViewWindow;
}

struct CellReport;
class RobotSession;
class RobotView;

class RobotViewWindow : public QWidget {
    Q_OBJECT
public:
    explicit RobotViewWindow(RobotSession& session, QWidget* parent = nullptr);
    ~RobotViewWindow() override;

    RobotView& view() const;

private:
    void onFeedback(const link::RobotFeedback& feedback);
    void refreshTableObjects();
    void onCellReport(const CellReport& report);
    void updateGhost();

    RobotSession& m_session;
    std::unique_ptr<Ui::RobotViewWindow> m_ui;
    bool m_hasTarget = false;
    double m_beltTravelMm = 0;    ///< how far the belt has run [mm]
    qint64 m_lastFeedbackMs = -1; ///< timestamp of the last feedback [ms]
};

} // namespace deltalab::app
