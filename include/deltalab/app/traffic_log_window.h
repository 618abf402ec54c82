#pragma once

/// TrafficLogWindow: every Modbus request the link sent and what came back — time,
/// function, address, count, the values decoded in the link's word order (floats where the
/// register map has floats, raw words and bits elsewhere), the result (ok, the exception or the
/// error) and the round-trip time. Filters by function code, errors only and a text or address
/// ("100-201"); Pause freezes the table (entries keep being collected and appear on resume,
/// within the buffer's capacity); Clear; Save CSV writes the rows shown, atomically.
///
/// Cheap at 60+ entries/s: the link's entries are collected in a vector and appended to the
/// model in one batch per kFlushIntervalMs; the table follows the newest row unless the user
/// scrolled up; column widths are fixed (no per-row size measuring); the table's rows are raw
/// entries in a ring allocated at construction, formatted only when shown, and a full buffer
/// drops its oldest rows in batches (TrafficLogModel::trimBatch()). While the window is hidden (the
/// default layout) it does no table work at all: the flush timer stops, the entries wait as
/// they came in a TrafficEntryRing of the model's capacity (the newest kept; its memory taken
/// at construction, so that a whole session's queue costs nothing more after the start) and go
/// into the table when it is shown.
///
/// Threading: GUI thread only; the entries come from RobotLink::trafficLogged (queued from the
/// link thread). The file chooser is injectable (docs/design.md §9: a modal dialog blocks a test);
/// a failed save goes to the status line.

#include <functional>
#include <memory>

#include <QString>
#include <QTimer>
#include <QVector>
#include <QWidget>

#include <deltalab/app/file_dialogs.h>
#include <deltalab/app/traffic_entry_ring.h>
#include <deltalab/link/link_types.h>

namespace Ui {
class TrafficLogWindow;
}

namespace deltalab::app {

class RobotSession;
class TrafficLogModel;
class TrafficLogFilter;

class TrafficLogWindow : public QWidget {
    Q_OBJECT
public:
    /// Chooses a file to save to: its path, or empty when cancelled (QFileDialog's signature).
    using FileChooser = app::FileChooser; ///< file_dialogs.h

    /// Period of the batched row inserts [ms].
    static constexpr int kFlushIntervalMs = 100;

    /// The session must outlive the window.
    explicit TrafficLogWindow(RobotSession& session, QWidget* parent = nullptr);
    ~TrafficLogWindow() override;

    void setSaveFileChooser(FileChooser chooser);

    /// Wide enough for every column at its width and kValuesWidthPx of values, so that the
    /// window opens with no column cut off.
    QSize sizeHint() const override;
    /// Width of the values column in a window at its size hint [px]: five decoded floats.
    static constexpr int kValuesWidthPx = 280;

    TrafficLogModel& model() { return *m_model; }
    /// The rows shown (filtered).
    TrafficLogFilter& filter() { return *m_filter; }
    bool isPaused() const { return m_paused; }
    /// Entries received and not yet in the table (between flushes, or while paused or hidden).
    int pendingCount() const { return m_pending.size(); }
    /// Most entries kept waiting: the model's capacity (more would be dropped by the table).
    int pendingLimit() const;
    /// The queue of entries waiting (its capacity is allocated up front).
    const TrafficEntryRing& pending() const { return m_pending; }
    /// The status line's text (also what tests check).
    QString statusText() const;

    /// Writes the rows shown to `path` as CSV (temporary file + rename); false with the reason
    /// in the status line when it cannot.
    bool saveToFile(const QString& path);

public slots:
    void setPaused(bool paused);
    void clear();
    /// Asks the file chooser, then saves.
    bool saveAs();
    /// Moves the collected entries into the table now (the timer does it every
    /// kFlushIntervalMs).
    void flush();

protected:
    void showEvent(QShowEvent* event) override;
    void hideEvent(QHideEvent* event) override;

private:
    void onTrafficLogged(const link::TrafficEntry& entry);
    void updateStatus();
    void setStatus(const QString& text, bool error = false);

    RobotSession& m_session;
    std::unique_ptr<::Ui::TrafficLogWindow> m_ui;
    TrafficLogModel* m_model = nullptr;
    TrafficLogFilter* m_filter = nullptr;
    FileChooser m_saveChooser;
    TrafficEntryRing m_pending;
    QTimer m_flushTimer;
    bool m_paused = false;
    QString m_message; ///< the last save's outcome, shown after the counts
    bool m_messageIsError = false;
};

} // namespace deltalab::app
