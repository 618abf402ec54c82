#include <QPainter>
#include <QRadialGradient>

#include <deltalab/app/io_lamp.h>

#include "changed.h"

namespace deltalab::app {

namespace {

/// Diameter of the disc [px].
constexpr int kLampDiameterPx = 16;
/// Gap between the disc and the caption [px].
constexpr int kCaptionGapPx = 5;
/// Room around the disc for the write-failed ring [px].
constexpr int kMarginPx = 3;

} // namespace

IoLamp::IoLamp(const QString& caption, QWidget* parent)
    : QWidget(parent)
    , m_caption(caption) {
    setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Fixed);
}

void IoLamp::setState(State state) {
    if (changeTo(m_state, state)) {
        update();
    }
}

void IoLamp::setOnColor(const QColor& color) {
    m_onColor = color;
    update();
}

void IoLamp::setWriteFailed(bool failed) {
    if (changeTo(m_writeFailed, failed)) {
        update();
    }
}

QSize IoLamp::sizeHint() const {
    const int disc = kLampDiameterPx + 2 * kMarginPx;
    int width = disc;
    if (!m_caption.isEmpty()) {
        width += kCaptionGapPx + fontMetrics().horizontalAdvance(m_caption);
    }
    return {width, qMax(disc, fontMetrics().height())};
}

void IoLamp::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QRectF disc(kMarginPx, (height() - kLampDiameterPx) / 2.0, kLampDiameterPx,
                      kLampDiameterPx);

    QColor fill;
    QColor rim;
    switch (m_state) {
    case State::On:
        fill = m_onColor;
        rim = m_onColor.darker(160);
        break;
    case State::Off:
        fill = QColor(0x4a, 0x4f, 0x55);
        rim = QColor(0x2a, 0x2d, 0x31);
        break;
    case State::Unknown:
        fill = QColor(0xc8, 0xcc, 0xd0);
        rim = QColor(0x9a, 0x9f, 0xa5);
        break;
    case State::Unavailable:
        fill = palette().color(QPalette::Window);
        rim = QColor(0xa0, 0xa0, 0xa0);
        break;
    }

    if (m_state == State::Unavailable) {
        // An empty dashed ring with a slash: "this robot has no such signal".
        p.setPen(QPen(rim, 1.2, Qt::DashLine));
        p.setBrush(fill);
        p.drawEllipse(disc);
        p.setPen(QPen(rim, 1.2));
        p.drawLine(disc.bottomLeft() + QPointF(3, -3), disc.topRight() + QPointF(-3, 3));
    } else {
        QRadialGradient shine(disc.center() - QPointF(3, 3), kLampDiameterPx * 0.75);
        shine.setColorAt(0.0, fill.lighter(m_state == State::On ? 150 : 125));
        shine.setColorAt(1.0, fill);
        p.setPen(QPen(rim, 1.2));
        p.setBrush(shine);
        p.drawEllipse(disc);
    }
    if (m_writeFailed) {
        p.setPen(QPen(QColor(0xd0, 0x10, 0x20), 2.0));
        p.setBrush(Qt::NoBrush);
        p.drawEllipse(disc.adjusted(-2, -2, 2, 2));
    }

    if (!m_caption.isEmpty()) {
        const int x = kLampDiameterPx + 2 * kMarginPx + kCaptionGapPx;
        p.setPen(palette().color(m_state == State::Unavailable ? QPalette::PlaceholderText
                                                               : QPalette::WindowText));
        p.drawText(QRect(x, 0, width() - x, height()), Qt::AlignLeft | Qt::AlignVCenter, m_caption);
    }
}

} // namespace deltalab::app
