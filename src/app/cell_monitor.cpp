#include <deltalab/app/cell_monitor.h>
#include <deltalab/link/robot_link.h>

namespace deltalab::app {

namespace regs = core::regs;

/// The first map version with the cell block.
constexpr std::uint16_t kCellMapVersion = 3;

CellMonitor::CellMonitor(link::RobotLink& link, QObject* parent)
    : QObject(parent)
    , m_link(link) {
    m_timer.setInterval(kPollIntervalMs);
    connect(&m_timer, &QTimer::timeout, this, &CellMonitor::refresh);
    connect(&m_link, &link::RobotLink::feedbackReceived, this, &CellMonitor::onFeedback);
    connect(&m_link, &link::RobotLink::stateChanged, this,
            [this](link::LinkState state) { onStateChanged(state); });
    connect(&m_link, &link::RobotLink::inputRegistersRead, this,
            [this](quint64 id, const QVector<quint16>& values, bool ok, const QString&) {
                onRead(id, values, ok);
            });
}

QString CellMonitor::collisionReason() const {
    return m_collided && m_report ? m_report->collisionReason(m_scene) : QString();
}

void CellMonitor::setScene(const core::CellScene& scene) {
    m_scene = scene;
    updateCollision(m_collided);
}

void CellMonitor::refresh() {
    if (!m_available || m_pending != 0) {
        return;
    }
    m_pending = m_link.readInputRegisters(regs::kInputCell, regs::kInputCellEnd - regs::kInputCell);
}

void CellMonitor::onFeedback(const link::RobotFeedback& feedback) {
    const bool available =
        feedback.support == link::MapSupport::Extended && feedback.mapVersion >= kCellMapVersion;
    if (available != m_available) {
        m_available = available;
        if (available) {
            m_timer.start();
            refresh();
        } else {
            m_timer.stop();
            m_report.reset();
        }
    }
    const bool collided = available && (feedback.status & regs::kStatusCollision) != 0;
    if (collided && !m_collided) {
        refresh(); // the reason is in the cell block: read it now, not at the next tick
    }
    updateCollision(collided);
}

void CellMonitor::onStateChanged(link::LinkState state) {
    if (state == link::LinkState::Connected) {
        return;
    }
    m_available = false;
    m_timer.stop();
    m_pending = 0; // an answer still on its way is dropped with the connection
    m_report.reset();
    updateCollision(false);
}

void CellMonitor::onRead(quint64 requestId, const QVector<quint16>& values, bool ok) {
    if (requestId != m_pending) {
        return;
    }
    m_pending = 0;
    if (!ok || !m_available) {
        return;
    }
    m_report = CellReport::decode(values, m_link.settings().wordOrder);
    if (m_report) {
        emit reportChanged(*m_report);
        updateCollision(m_collided);
    }
}

void CellMonitor::updateCollision(bool collided) {
    m_collided = collided;
    const QString reason = collisionReason();
    if (collided == m_announcedCollided && reason == m_announcedReason) {
        return;
    }
    m_announcedCollided = collided;
    m_announcedReason = reason;
    emit collisionChanged(collided, reason);
}

} // namespace deltalab::app
