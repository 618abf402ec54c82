#pragma once

/// The pendant's subwindows, one entry each (windowRegistry()): MainWindow builds, names, saves,
/// restores and arranges them from this table and names none of them itself. Adding a window
/// is its own files (header, source, form) and one entry (docs/architecture.md, "Recipe: add a
/// window"). The title is the form's windowTitle, so it is translated with the form.

#include <cstddef>
#include <vector>

class QWidget;

namespace deltalab::app {

class RobotSession;

/// Where a window goes in MainWindow::resetLayout's default arrangement. Each place other than
/// Hidden is held by exactly one window.
enum class DefaultPlace {
    LeftTop,    ///< the left column (≥ 40 % of the width), at its controls' height (Control)
    LeftBelow,  ///< under LeftTop when the column holds both whole, else beside the view
                ///< (Communication)
    RightTop,   ///< the right column's top, 2/5 to 3/5 of the height (Position)
    RightBelow, ///< under RightTop, the width the others leave (the Robot view)
    BesideView, ///< beside RightBelow when the area holds it whole, else Hidden (Dimensions)
    Hidden,     ///< not arranged: hidden, the Window menu opens it at its own size
};

/// The Window menu's sections, in this order, a separator after each.
enum class MenuGroup {
    Pendant,     ///< jog, teach, connect, describe, program, view
    Diagnostics, ///< what the robot and the wire did, and the virtual robot's panel
    Instructor,  ///< the class: the Classroom dashboard
};

/// One kind of subwindow. The shortcut comes from the order: the first ten entries get
/// Ctrl+1 … Ctrl+9, Ctrl+0 (windowShortcut).
struct WindowKind {
    /// The content's objectName and its QSettings key ("windows/<key>/rect", "…/visible"):
    /// renaming it forgets every saved layout's place for the window.
    const char* key;
    /// Builds the content; MainWindow owns it through its subwindow.
    QWidget* (*create)(RobotSession& session);
    DefaultPlace place;
    MenuGroup group;
    /// The content height [px] the default arrangement gives the window, from the height its
    /// controls need (`ownHeight`, MainWindow::neededSize). nullptr: `ownHeight`.
    int (*neededHeight)(const QWidget& content, int ownHeight) = nullptr;
    /// Asked before the pendant closes: false keeps it open (unsaved work the student kept).
    /// nullptr: nothing to save.
    bool (*maybeSave)(QWidget& content) = nullptr;
};

/// Every subwindow, in the Window menu's order (also the MDI area's).
const std::vector<WindowKind>& windowRegistry();

/// "Ctrl+1" … "Ctrl+9", "Ctrl+0" for the first ten entries, then "" (no shortcut).
const char* windowShortcut(std::size_t index);

} // namespace deltalab::app
