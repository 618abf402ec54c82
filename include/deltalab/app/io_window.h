#pragma once

/// IoWindow: the pendant's I/O panel — lamps for what the robot *reports*: effector
/// (RO[1]), position reached, effector sensor (RI[1]), moving and fault, the robot outputs
/// RO[1..8], the digital outputs DO[1..16] and the digital inputs DI[1..16]; a button under
/// each writable output (RO, DO) asks the robot to toggle it (link::RobotLink::writeCoil with
/// the opposite of the reported state).
///
/// A lamp never shows what was clicked, only the next poll's report, so a write the robot
/// ignored or refused is visible as a lamp that did not change; a refused write (coilWritten
/// with ok = false) also rings the lamp red and says why on the status line. Against a server
/// with only the original register block (coils 0–2) the RO[2..8], DO and DI lamps show
/// "unavailable" and their buttons are disabled; while not connected every lamp is grey.
///
/// Child object names (for tests and style sheets): effectorLamp, reachedLamp, sensorLamp,
/// movingLamp, faultLamp; roLamp1..8 + roButton1..8; doLamp1..16 + doButton1..16;
/// diLamp1..16; statusLabel.
///
/// Threading: GUI thread only; reacts to the link's queued signals and never waits.

#include <memory>
#include <vector>

#include <QString>
#include <QWidget>

class QPushButton;

namespace Ui {
class IoWindow;
}

namespace deltalab::link {
struct RobotFeedback;
enum class LinkState;
} // namespace deltalab::link

namespace deltalab::app {

class IoLamp;
class RobotSession;

class IoWindow : public QWidget {
    Q_OBJECT
public:
    /// The session must outlive the window.
    explicit IoWindow(RobotSession& session, QWidget* parent = nullptr);
    ~IoWindow() override;

    IoLamp* effectorLamp() const;
    IoLamp* reachedLamp() const;
    IoLamp* sensorLamp() const;
    /// RO[n], n = 1..8.
    IoLamp* robotOutputLamp(int n) const;
    QPushButton* robotOutputButton(int n) const;
    /// DO[n], n = 1..16.
    IoLamp* digitalOutputLamp(int n) const;
    QPushButton* digitalOutputButton(int n) const;
    /// DI[n], n = 1..16.
    IoLamp* digitalInputLamp(int n) const;
    /// The status line's text (also what tests check).
    QString statusText() const;

private:
    /// One writable output: its coil, the lamp showing the report, the toggle button.
    struct Output {
        QString name; ///< "RO[2]", "DO[5]"
        int coil = 0;
        bool extension = false; ///< only on servers with the DeltaLab map
        IoLamp* lamp = nullptr;
        QPushButton* button = nullptr;
    };

    void buildOutputs();
    void buildInputs();
    void onFeedback(const link::RobotFeedback& feedback);
    void onStateChanged(link::LinkState state);
    void onCoilWritten(int address, bool on, bool ok, const QString& error);
    void toggle(std::size_t output);
    /// Every lamp grey and every button disabled (no robot, or not yet a report).
    void showUnknown();
    void setStatus(const QString& text, bool error = false);

    RobotSession& m_session;
    std::unique_ptr<::Ui::IoWindow> m_ui;
    std::vector<Output> m_outputs; ///< RO[1..8] then DO[1..16]
    std::vector<IoLamp*> m_inputs; ///< DI[1..16]
    bool m_haveFeedback = false;
};

} // namespace deltalab::app
