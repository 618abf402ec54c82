#pragma once

/// The pendant's one palette for states and its one way of showing a window's status line:
/// every window colours an error, a good state, a pending one and an unknown one alike.

#include <QString>

class QLabel;
class QWidget;

namespace deltalab::app {

enum class Tone {
    Normal,  ///< the platform's text colour
    Good,    ///< connected, reached, valid (green)
    Pending, ///< connecting, moving, a warning (amber)
    Error,   ///< refused, failed, invalid (red)
    Unknown, ///< no link, no value (grey)
};

/// The tone's colour as a style-sheet colour ("#b00020"); empty for Normal.
QString toneColor(Tone tone);

/// `color: …;` for a style sheet; empty for Normal.
QString toneStyle(Tone tone);

/// Shows `text` on a window's status label in the tone's colour.
void showStatus(QLabel* label, const QString& text, Tone tone = Tone::Normal);

/// The common case: an error in red, anything else in the normal colour.
inline void showStatus(QLabel* label, const QString& text, bool error) {
    showStatus(label, text, error ? Tone::Error : Tone::Normal);
}

/// Shows on a window's status line that another source moves the robot (`reason`, "A jog is
/// moving the robot"), in the pending tone; an empty `reason` (the robot is free again) puts
/// back what the line said before, unless the window has shown something else meanwhile.
void showMotionOwner(QLabel* label, const QString& reason);

/// A control that is off because another source moves the robot: its own tooltip followed
/// by `reason` ("The replay is moving the robot"); its own tooltip again when `reason` is
/// empty.
void showBusyReason(QWidget* control, const QString& reason);

} // namespace deltalab::app
