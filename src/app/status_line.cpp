#include <QLabel>
#include <QVariant>
#include <QWidget>

#include <deltalab/app/status_line.h>

namespace deltalab::app {

QString toneColor(Tone tone) {
    switch (tone) {
    case Tone::Normal: return {};
    case Tone::Good: return QStringLiteral("#1b7f3b");
    case Tone::Pending: return QStringLiteral("#a06000");
    case Tone::Error: return QStringLiteral("#b00020");
    case Tone::Unknown: return QStringLiteral("#555555");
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

void showMotionOwner(QLabel* label, const QString& reason) {
    static const char* const kOwnerText = "deltalabOwnerText";
    static const char* const kTextBefore = "deltalabTextBefore";
    static const char* const kStyleBefore = "deltalabStyleBefore";
    const QString shown = label->property(kOwnerText).toString();
    const bool showing = !shown.isEmpty() && label->text() == shown;
    if (reason.isEmpty()) {
        if (showing) {
            label->setText(label->property(kTextBefore).toString());
            label->setStyleSheet(label->property(kStyleBefore).toString());
        }
        label->setProperty(kOwnerText, QString());
        return;
    }
    if (!showing) {
        label->setProperty(kTextBefore, label->text());
        label->setProperty(kStyleBefore, label->styleSheet());
    }
    label->setProperty(kOwnerText, reason);
    showStatus(label, reason, Tone::Pending);
}

void showBusyReason(QWidget* control, const QString& reason) {
    static const char* const kOwnTip = "deltalabOwnToolTip";
    if (!control->property(kOwnTip).isValid()) {
        control->setProperty(kOwnTip, control->toolTip());
    }
    const QString own = control->property(kOwnTip).toString();
    if (reason.isEmpty()) {
        control->setToolTip(own);
    } else {
        control->setToolTip(own.isEmpty() ? reason : own + QLatin1Char('\n') + reason);
    }
}

} // namespace deltalab::app
