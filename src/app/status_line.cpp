#include <QLabel>

#include <deltalab/app/status_line.h>

namespace deltalab::app {

QString toneColor(Tone tone) {
    switch (tone) {
    case Tone::Normal:
        return {};
    case Tone::Good:
        return QStringLiteral("#1b7f3b");
    case Tone::Pending:
        return QStringLiteral("#a06000");
    case Tone::Error:
        return QStringLiteral("#b00020");
    case Tone::Unknown:
        return QStringLiteral("#555555");
    }
    return {};
}

QString toneStyle(Tone tone) {
    const QString color = toneColor(tone);
    return color.isEmpty() ? QString() : QStringLiteral("color: %1;").arg(color);
}

void showStatus(QLabel* label, const QString& text, Tone tone) {
    label->setText(text);
    label->setStyleSheet(toneStyle(tone));
}

} // namespace deltalab::app
