#pragma once

/// CellMonitor: follows the work cell of the robot on the session's link. While the link is
/// connected to a robot with the cell block (map version ≥ 3) it reads input registers 100–183
/// every kPollIntervalMs with one FC04 (RobotLink::readInputRegisters, at most one in flight),
/// and reports the decoded CellReport; against an older map or the original block it reads
/// nothing and report() stays empty. It also says why the robot stopped when status bit 6
/// (collision) is set, from the last collision the cell block reports.
///
/// Threading: GUI thread only; the link's answers arrive queued. Nothing here waits.

#include <optional>

#include <QObject>
#include <QString>
#include <QTimer>

#include <deltalab/app/cell_report.h>
#include <deltalab/link/link_types.h>

namespace deltalab::link {
class RobotLink;
}

namespace deltalab::app {

class CellMonitor : public QObject {
    Q_OBJECT
public:
    /// The cell block is read this often while it exists [ms] (5 Hz: counters and parts move
    /// slowly; the robot's pose comes with the feedback poll).
    static constexpr int kPollIntervalMs = 200;

    explicit CellMonitor(link::RobotLink& link, QObject* parent = nullptr);

    /// The robot on the link has the cell block (map version ≥ 3).
    bool available() const { return m_available; }
    /// The last report read, nullopt before the first one or without the cell block.
    const std::optional<CellReport>& report() const { return m_report; }
    /// The robot stands where a collision stopped it (status bit 6).
    bool collided() const { return m_collided; }
    /// Why it stopped ("effector hit the table at z = -290.0 mm"), while collided() and once
    /// the cell block has told it; else "".
    QString collisionReason() const;
    /// The layout used to name what was hit (a bin's name); the embedded robot's scene.
    void setScene(const core::CellScene& scene);

public slots:
    /// Reads the cell block now (after a scene reset, say) unless a read is in flight.
    void refresh();

signals:
    /// A new report arrived.
    void reportChanged(const deltalab::app::CellReport& report);
    /// collided() or collisionReason() changed; `reason` is collisionReason().
    void collisionChanged(bool collided, const QString& reason);

private:
    void onFeedback(const link::RobotFeedback& feedback);
    void onStateChanged(link::LinkState state);
    void onRead(quint64 requestId, const QVector<quint16>& values, bool ok);
    void updateCollision(bool collided);

    link::RobotLink& m_link;
    QTimer m_timer;
    bool m_available = false;
    quint64 m_pending = 0; ///< the read in flight, 0 for none
    std::optional<CellReport> m_report;
    core::CellScene m_scene;
    bool m_collided = false;
    bool m_announcedCollided = false; ///< as collisionChanged last said
    QString m_announcedReason;
};

} // namespace deltalab::app
