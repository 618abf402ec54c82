#pragma once

/// ClassroomTile: one robot of the Classroom dashboard — its name (a check box: the selection
/// the instructor's actions apply to), a small top view of the robot drawn from the position it
/// reports (the three arms from the base to the effector, the height as a bar), the link
/// state, moving / reached / held, the fault bit, the time since the robot last moved and,
/// for a robot with a work cell, its parts counters.
/// A click outside the check box asks for the robot's watch pendant (opened()). It only
/// displays what the dashboard gives it. GUI thread only.

#include <QString>
#include <QStringList>
#include <QWidget>

#include <deltalab/link/lab_watch.h>

class QCheckBox;

namespace deltalab::app {

enum class Tone;

/// What the dashboard knows of one robot.
struct TileState {
    link::WatchState link = link::WatchState::Connecting;
    QString reason; ///< why it is Unreachable
    bool hasReading = false;
    link::WatchReading reading;
    /// When the robot last moved, or when the watch began [ms of the dashboard's clock].
    qint64 lastMotionMs = 0;

    bool faulted() const;
    bool moving() const;
    bool reached() const;
    bool held() const;
    /// Takes a new reading at `nowMs`; the robot moved when it says so or its angles changed.
    void take(const link::WatchReading& next, qint64 nowMs);
    /// The tone of the tile's frame: Error for a fault, Unknown for a robot not reached,
    /// Pending while held, Good when connected.
    Tone tone() const;
};

class ClassroomTile : public QWidget {
    Q_OBJECT
public:
    explicit ClassroomTile(const QString& name, QWidget* parent = nullptr);

    QString name() const { return m_name; }
    bool isSelected() const;
    void setSelected(bool selected);
    /// Shows `state`, with the idle time counted up to `nowMs`.
    void showState(const TileState& state, qint64 nowMs);
    /// The text lines the tile shows under the name (link, motion, fault, idle).
    QStringList lines() const { return m_lines; }
    /// The work cell's counters — "placed 3", and dropped, missed and hit (collisions) when
    /// not 0: "placed 1 · dropped 1 · hit 2" — or "" for a robot without a work cell; drawn
    /// across the tile under the sketch.
    QString partsLine() const { return m_partsLine; }
    Tone tone() const { return m_tone; }

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override { return sizeHint(); }

signals:
    /// The tile was clicked outside its check box: open the robot's watch pendant.
    void opened();
    void selectionChanged(bool selected);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;

private:
    QString m_name;
    QCheckBox* m_select;
    QStringList m_lines;
    QString m_partsLine;
    Tone m_tone;
    bool m_hasPose = false;
    link::WatchReading m_reading;
};

/// "12 s", "3 min", "2 h 5 min".
QString durationText(qint64 ms);

} // namespace deltalab::app
