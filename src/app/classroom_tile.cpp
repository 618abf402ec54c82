#include <cmath>

#include <QCheckBox>
#include <QMouseEvent>
#include <QPainter>
#include <QVBoxLayout>

#include <deltalab/app/classroom_tile.h>
#include <deltalab/app/status_line.h>
#include <deltalab/core/register_map.h>

namespace deltalab::app {

namespace regs = core::regs;

namespace {

constexpr int kTileWidth = 230;
constexpr int kTileHeight = 134;
constexpr int kSketchSize = 72; ///< the top view [px]
/// An angle changed by more than this between two readings: the robot moved [deg].
constexpr double kMotionDeg = 0.05;
/// The top view's scale: the default robot's workspace is about ±150 mm across [px/mm].
constexpr double kSketchPxPerMm = 0.2;
/// The height bar spans z from kTopZ to kBottomZ [mm] (the default robot's reach).
constexpr double kTopZ = -120;
constexpr double kBottomZ = -340;

QColor toneColour(Tone tone, const QPalette& palette) {
    const QString name = toneColor(tone);
    return name.isEmpty() ? palette.color(QPalette::Mid) : QColor(name);
}

} // namespace

bool TileState::faulted() const {
    return hasReading && (reading.status & regs::kStatusFault) != 0;
}
bool TileState::moving() const {
    return hasReading && (reading.status & regs::kStatusMoving) != 0;
}
bool TileState::reached() const {
    return hasReading && (reading.status & regs::kStatusReached) != 0;
}
bool TileState::held() const {
    return hasReading && (reading.status & regs::kStatusHeld) != 0;
}

void TileState::take(const link::WatchReading& next, qint64 nowMs) {
    bool moved = (next.status & regs::kStatusMoving) != 0;
    if (hasReading) {
        for (std::size_t k = 0; k < 3; ++k) {
            moved = moved || std::abs(next.anglesDeg[k] - reading.anglesDeg[k]) > kMotionDeg;
        }
    }
    if (moved) {
        lastMotionMs = nowMs;
    }
    reading = next;
    hasReading = true;
}

Tone TileState::tone() const {
    if (link != link::WatchState::Connected) {
        return Tone::Unknown;
    }
    if (faulted()) {
        return Tone::Error;
    }
    return held() ? Tone::Pending : Tone::Good;
}

QString durationText(qint64 ms) {
    const qint64 s = ms / 1000;
    if (s < 60) {
        return ClassroomTile::tr("%1 s").arg(s);
    }
    if (s < 3600) {
        return ClassroomTile::tr("%1 min").arg(s / 60);
    }
    return ClassroomTile::tr("%1 h %2 min").arg(s / 3600).arg((s % 3600) / 60);
}

ClassroomTile::ClassroomTile(const QString& name, QWidget* parent)
    : QWidget(parent)
    , m_name(name)
    , m_select(new QCheckBox(name, this))
    , m_tone(Tone::Unknown) {
    m_select->setObjectName(QStringLiteral("selectBox"));
    m_select->setToolTip(tr("Select this robot for Inject and Clear faults"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 4, 6, 4);
    layout->addWidget(m_select);
    layout->addStretch();
    setToolTip(tr("Click to watch this robot in a read-only pendant"));
    setCursor(Qt::PointingHandCursor);
    connect(m_select, &QCheckBox::toggled, this, &ClassroomTile::selectionChanged);
    m_lines = {tr("connecting")};
}

bool ClassroomTile::isSelected() const {
    return m_select->isChecked();
}

void ClassroomTile::setSelected(bool selected) {
    m_select->setChecked(selected);
}

void ClassroomTile::showState(const TileState& state, qint64 nowMs) {
    QStringList lines;
    switch (state.link) {
    case link::WatchState::Connecting: lines << tr("connecting"); break;
    case link::WatchState::Connected: lines << tr("connected"); break;
    case link::WatchState::Unreachable: lines << tr("unreachable: %1").arg(state.reason); break;
    }
    if (state.hasReading) {
        lines << (state.held()      ? tr("held")
                  : state.moving()  ? tr("moving")
                  : state.reached() ? tr("reached")
                                    : tr("stopped"));
        lines << (state.faulted() ? tr("FAULT") : tr("no fault"));
        lines << tr("last motion %1 ago").arg(durationText(nowMs - state.lastMotionMs));
    }
    const link::WatchReading& r = state.reading;
    QString parts;
    if (state.hasReading && r.hasCounters) {
        // Placed always; the others only when they happened, so the line fits the tile.
        QStringList counts{tr("placed %1").arg(r.counters[0])};
        const QString others[] = {tr("dropped %1"), tr("missed %1"), tr("hit %1")};
        for (std::size_t k = 1; k < r.counters.size(); ++k) {
            if (r.counters[k] != 0) {
                counts << others[k - 1].arg(r.counters[k]);
            }
        }
        parts = counts.join(QStringLiteral(" · "));
    }
    const Tone tone = state.tone();
    const bool changed = lines != m_lines || parts != m_partsLine || tone != m_tone ||
                         state.hasReading != m_hasPose ||
                         (state.hasReading && (state.reading.positionMm != m_reading.positionMm));
    m_lines = lines;
    m_partsLine = parts;
    m_tone = tone;
    m_hasPose = state.hasReading;
    m_reading = state.reading;
    if (changed) {
        update();
    }
}

QSize ClassroomTile::sizeHint() const {
    return {kTileWidth, kTileHeight};
}

void ClassroomTile::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton && rect().contains(event->position().toPoint())) {
        emit opened();
    }
    QWidget::mouseReleaseEvent(event);
}

void ClassroomTile::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QColor frame = toneColour(m_tone, palette());
    p.setPen(QPen(frame, m_tone == Tone::Error ? 3 : 1.5));
    p.setBrush(palette().color(QPalette::Base));
    p.drawRoundedRect(QRectF(rect()).adjusted(1.5, 1.5, -1.5, -1.5), 6, 6);

    // The top view: the base's three motors, the arms to the effector, the effector.
    const int top = m_select->geometry().bottom() + 4;
    const QRectF sketch(8, top, kSketchSize, kSketchSize);
    const QPointF centre = sketch.center();
    const double baseRadius = kSketchSize * 0.42;
    p.setPen(QPen(palette().color(QPalette::Mid), 1));
    p.setBrush(Qt::NoBrush);
    QPolygonF base;
    for (int k = 0; k < 3; ++k) {
        // Motor 1 sits at −y (docs/design.md §3), the others 120° on; screen y points down.
        const double a = (-90.0 + 120.0 * k) * M_PI / 180.0;
        base << centre + QPointF(baseRadius * std::cos(a), -baseRadius * std::sin(a));
    }
    p.drawPolygon(base);
    if (m_hasPose) {
        const QPointF effector =
            centre + QPointF(m_reading.positionMm[0], -m_reading.positionMm[1]) * kSketchPxPerMm;
        p.setPen(QPen(palette().color(QPalette::Text), 2));
        for (const QPointF& motor : base) {
            p.drawLine(motor, effector);
        }
        p.setBrush(frame);
        p.drawEllipse(effector, 4, 4);
        // The height: a bar beside the view, filled down to the effector's z.
        const QRectF bar(sketch.right() + 4, sketch.top(), 5, sketch.height());
        const double depth =
            std::clamp((kTopZ - m_reading.positionMm[2]) / (kTopZ - kBottomZ), 0.0, 1.0);
        p.setPen(QPen(palette().color(QPalette::Mid), 1));
        p.setBrush(Qt::NoBrush);
        p.drawRect(bar);
        p.setBrush(frame);
        p.drawRect(QRectF(bar.left(), bar.top(), bar.width(), bar.height() * depth));
    }

    // The lines, the fault line in the error colour.
    QRectF text(sketch.right() + 16, top, width() - sketch.right() - 22, kSketchSize);
    const QFontMetricsF fm(font());
    for (const QString& line : m_lines) {
        const bool fault = line == tr("FAULT");
        p.setPen(fault ? QColor(toneColor(Tone::Error)) : palette().color(QPalette::Text));
        QFont f = font();
        f.setBold(fault);
        p.setFont(f);
        p.drawText(text, Qt::AlignLeft | Qt::AlignTop,
                   fm.elidedText(line, Qt::ElideRight, text.width()));
        text.setTop(text.top() + fm.lineSpacing());
    }
    // The parts counters, across the tile under the sketch.
    if (!m_partsLine.isEmpty()) {
        p.setPen(palette().color(QPalette::Text));
        p.setFont(font());
        const QRectF row(8, sketch.bottom() + 2, width() - 16, fm.lineSpacing());
        p.drawText(row, Qt::AlignLeft | Qt::AlignVCenter,
                   fm.elidedText(m_partsLine, Qt::ElideRight, row.width()));
    }
}

} // namespace deltalab::app
