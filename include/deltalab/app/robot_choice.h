#pragma once

/// RobotChoice: which robot the pendant talks to — the embedded virtual robot or an external
/// one at host:port — with the link settings of the Communication window. Connect saves it
/// (QSettings, keys in app_settings.h) and the next start connects to it again, so a student's
/// lab robot is not silently replaced by the embedded one on restart. GUI thread only.

#include <QString>

#include <deltalab/link/link_types.h>

namespace deltalab::app {

class RobotSession;

struct RobotChoice {
    bool embedded = true;
    /// host, port, unit id, poll interval [ms], timeout [ms] and word order; for the embedded
    /// robot the host and port are the external robot's, kept for the next switch.
    link::LinkSettings link;

    /// The choice saved by the last Connect; the defaults of app_settings.h when there is none.
    static RobotChoice load();
    void save() const;
    /// Connects `session` to this robot (RobotSession::connectEmbedded / connectExternal).
    void connect(RobotSession& session) const;
    /// "the embedded virtual robot" or "the external robot at 192.0.2.10:1502".
    QString describe() const;
};

} // namespace deltalab::app
