#pragma once

/// DimensionsWindow: the instructor's form for the robot's dimensions (f, e, rf, re [mm]) and
/// joint limits [deg], beside the labelled dimension diagram (resources/dimensions.svg).
/// Validation as you type (core::validateGeometry: an invalid entry shows the reason in red and
/// disables Apply); Apply hands the geometry to the RobotSession (FK/IK of every window) and
/// saves it in QSettings (settings::kGeometryGroup), which the next start applies again. The
/// workspace of the entered dimensions (z range, volume) is shown as a sanity check. When the
/// connected robot has the DeltaLab map, its own geometry (holding registers 142–161) is read
/// once per connection and after each Apply, and the window says whether it matches; when it
/// does not, "Send to robot" writes the applied geometry to it in one request (a virtual robot
/// validates and takes all of it or none) and reads it back.
///
/// Threading: a GUI-thread object; every slot runs there. The workspace is sampled on a copy of
/// the kinematics in a QThreadPool thread (it can take tens of milliseconds for a large robot)
/// and comes back through a QFutureWatcher, in the GUI thread; the worker touches nothing of
/// the window. Register reads are RobotLink requests, answered by its signals.

#include <array>
#include <memory>
#include <optional>

#include <QFutureWatcher>
#include <QStringList>
#include <QTimer>
#include <QVector>
#include <QWidget>

#include <deltalab/core/delta_geometry.h>
#include <deltalab/core/workspace.h>
#include <deltalab/link/link_types.h>

class QDoubleSpinBox;

namespace Ui {
class DimensionsWindow;
}

namespace deltalab::app {

class RobotSession;

class DimensionsWindow : public QWidget {
    Q_OBJECT
public:
    /// Loads the saved geometry (or the lab robot's) and applies it to `session`.
    explicit DimensionsWindow(RobotSession& session, QWidget* parent = nullptr);
    ~DimensionsWindow() override;

    /// The geometry in the form (not necessarily valid or applied).
    core::DeltaGeometry enteredGeometry() const;
    /// Puts `geometry` in the form (the per-joint limits shown when they differ); not applied.
    void setEnteredGeometry(const core::DeltaGeometry& geometry);
    /// Applies the form's geometry when it is valid: session, QSettings, robot re-read.
    bool apply();
    /// The geometry the robot last reported, if any (this connection).
    const std::optional<core::DeltaGeometry>& robotGeometry() const { return m_robotGeometry; }
    /// Writes the applied geometry to the robot (when it reports one that differs) and reads it
    /// back; false when there is nothing to send or no robot to send it to.
    bool sendToRobot();

    /// The geometry saved by Apply, or the lab robot when none (or an invalid one) is saved.
    static core::DeltaGeometry savedGeometry();

signals:
    /// Apply handed a new geometry to the session.
    void geometryApplied(const deltalab::core::DeltaGeometry& geometry);

private:
    /// A workspace sample and the geometry it belongs to.
    struct WorkspaceResult {
        core::DeltaGeometry geometry;
        core::WorkspaceSample sample;
        double elapsedMs = 0; ///< [ms] in the pool thread
    };

    void onFieldsEdited();
    void onPerJointToggled(bool perJoint);
    void onSessionGeometryChanged(const core::DeltaGeometry& geometry);
    void onLinkStateChanged(link::LinkState state);
    void onHoldingRegistersRead(quint64 requestId, const QVector<quint16>& values, bool ok,
                                const QString& error);
    void onHoldingRegistersWritten(quint64 requestId, bool ok, int exceptionCode,
                                   const QString& error);
    void startWorkspace();
    void onWorkspaceFinished();
    void requestRobotGeometry();
    /// Which of f, e, rf, re and the joint limits differ from the pendant's geometry.
    QStringList differences(const core::DeltaGeometry& robot) const;
    void showRobotReport();
    void showWorkspace(const WorkspaceResult* result);
    static void saveGeometry(const core::DeltaGeometry& geometry);

    RobotSession& m_session;
    std::unique_ptr<Ui::DimensionsWindow> m_ui;
    std::array<QDoubleSpinBox*, 3> m_minSpins{}; ///< per joint [deg]
    std::array<QDoubleSpinBox*, 3> m_maxSpins{}; ///< per joint [deg]
    bool m_loading = false; ///< filling the form: one onFieldsEdited() at the end

    QTimer m_workspaceDelay; ///< coalesces keystrokes before a workspace sample
    QFutureWatcher<WorkspaceResult> m_workspaceWatcher;
    bool m_workspaceAgain = false; ///< the form changed while a sample was running

    quint64 m_robotReadId = 0;  ///< the register read whose answer we wait for, 0 for none
    quint64 m_robotWriteId = 0; ///< the geometry write whose answer we wait for, 0 for none
    QString m_robotWriteError;  ///< why the last Send to robot failed, shown with the report
    std::optional<core::DeltaGeometry> m_robotGeometry;
    QString m_robotStatus; ///< shown when there is no geometry to compare
};

} // namespace deltalab::app
