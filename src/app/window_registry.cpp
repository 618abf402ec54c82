#include <QHeaderView>
#include <QTableView>

#include <deltalab/app/classroom_window.h>
#include <deltalab/app/communication_window.h>
#include <deltalab/app/control_window.h>
#include <deltalab/app/dimensions_window.h>
#include <deltalab/app/io_window.h>
#include <deltalab/app/monitor_window.h>
#include <deltalab/app/position_window.h>
#include <deltalab/app/programming_window.h>
#include <deltalab/app/robot_view_window.h>
#include <deltalab/app/traffic_log_window.h>
#include <deltalab/app/virtual_robot_window.h>
#include <deltalab/app/window_registry.h>

namespace deltalab::app {

namespace {

/// Point-table rows the Position window shows in the default arrangement.
constexpr int kPositionRows = 8;

template <class Window>
QWidget* create(RobotSession& session) {
    return new Window(session);
}

template <class Window>
bool maybeSave(QWidget& content) {
    return static_cast<Window&>(content).maybeSave();
}

/// Rows, not the table's own small hint: kPositionRows points in view.
int positionHeight(const QWidget& content, int ownHeight) {
    const auto* table = content.findChild<QTableView*>();
    if (!table) {
        return ownHeight;
    }
    const int rows = kPositionRows * table->verticalHeader()->defaultSectionSize() +
                     table->horizontalHeader()->sizeHint().height() + 2 * table->frameWidth();
    return content.minimumSizeHint().height() - table->minimumSizeHint().height() + rows;
}

} // namespace

const std::vector<WindowKind>& windowRegistry() {
    using P = DefaultPlace;
    using G = MenuGroup;
    // The original tool's windows first, then DeltaLab's own. Each row: settings key,
    // factory, default place, menu group[, needed height, maybe-save].
    static const std::vector<WindowKind> kinds = {
        {"ControlWindow", &create<ControlWindow>, P::LeftTop, G::Pendant},
        {"PositionWindow", &create<PositionWindow>, P::RightTop, G::Pendant, &positionHeight,
         &maybeSave<PositionWindow>},
        {"CommunicationWindow", &create<CommunicationWindow>, P::LeftBelow, G::Pendant},
        {"DimensionsWindow", &create<DimensionsWindow>, P::BesideView, G::Pendant},
        {"ProgrammingWindow", &create<ProgrammingWindow>, P::Hidden, G::Pendant, nullptr,
         &maybeSave<ProgrammingWindow>},
        {"RobotViewWindow", &create<RobotViewWindow>, P::RightBelow, G::Pendant},
        {"MonitorWindow", &create<MonitorWindow>, P::Hidden, G::Diagnostics},
        {"IoWindow", &create<IoWindow>, P::Hidden, G::Diagnostics},
        {"TrafficLogWindow", &create<TrafficLogWindow>, P::Hidden, G::Diagnostics},
        {"VirtualRobotWindow", &create<VirtualRobotWindow>, P::Hidden, G::Diagnostics},
        {"ClassroomWindow", &create<ClassroomWindow>, P::Hidden, G::Instructor},
    };
    return kinds;
}

const char* windowShortcut(std::size_t index) {
    static const char* const kShortcuts[] = {"Ctrl+1", "Ctrl+2", "Ctrl+3", "Ctrl+4", "Ctrl+5",
                                             "Ctrl+6", "Ctrl+7", "Ctrl+8", "Ctrl+9", "Ctrl+0"};
    return index < std::size(kShortcuts) ? kShortcuts[index] : "";
}

} // namespace deltalab::app
