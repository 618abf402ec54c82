#pragma once

/// CommunicationWindow: choose the embedded virtual robot or an external one (IP, port, unit
/// id, poll interval, timeout, float word order), connect / disconnect, and see the live link
/// state and the last error. Connect saves the choice (RobotChoice), which the next start
/// connects to. GUI thread only.

#include <memory>
#include <optional>

#include <QWidget>

#include <deltalab/link/link_types.h>

namespace Ui {
class CommunicationWindow;
}

namespace deltalab::app {

class RobotSession;

class CommunicationWindow : public QWidget {
    Q_OBJECT
public:
    explicit CommunicationWindow(RobotSession& session, QWidget* parent = nullptr);
    ~CommunicationWindow() override;

    /// The settings in the form, or nullopt with `error` when a field is invalid.
    std::optional<link::LinkSettings> settingsFromForm(QString* error) const;
    /// Connects with the form's settings; false (and a message in the window) when invalid.
    bool connectRobot();
    void disconnectRobot();

private:
    void loadSettings();
    /// Saves the choice of robot and `form` (RobotChoice) for the next Connect and start.
    void saveSettings(const link::LinkSettings& form) const;
    void updateEnabled();
    void onLinkState(link::LinkState state, const QString& reason);
    /// Shows `message` on the last-error line as a sentence, with the time.
    void showError(const QString& message);
    /// "the robot at 127.0.0.1:1502" or "the embedded virtual robot on 127.0.0.1:45407": the
    /// robot the link talks to.
    QString robotName() const;

    RobotSession& m_session;
    std::unique_ptr<::Ui::CommunicationWindow> m_ui;
};

} // namespace deltalab::app
