/// The window registry: MainWindow builds its subwindows, their Window menu entries and
/// shortcuts, their saved places and the default arrangement from it.

#include <set>

#include <QAction>
#include <QMdiArea>
#include <QMdiSubWindow>
#include <QMenu>
#include <QSettings>
#include <gtest/gtest.h>

#include <deltalab/app/app_settings.h>
#include <deltalab/app/control_window.h>
#include <deltalab/app/main_window.h>
#include <deltalab/app/robot_session.h>
#include <deltalab/app/virtual_robot_window.h>
#include <deltalab/app/window_registry.h>

namespace deltalab::app {
namespace {

TEST(WindowRegistry, KeysAreTheSavedLayoutsKeys) {
    // A user's saved layout names the windows by these keys, and the order gives Ctrl+1 …
    // Ctrl+0: neither changes. A new window comes after them.
    QStringList keys;
    for (const WindowKind& kind : windowRegistry()) {
        keys << QLatin1String(kind.key);
    }
    EXPECT_EQ(
        keys.mid(0, 10),
        (QStringList{QStringLiteral("ControlWindow"), QStringLiteral("PositionWindow"),
                     QStringLiteral("CommunicationWindow"), QStringLiteral("DimensionsWindow"),
                     QStringLiteral("ProgrammingWindow"), QStringLiteral("RobotViewWindow"),
                     QStringLiteral("MonitorWindow"), QStringLiteral("IoWindow"),
                     QStringLiteral("TrafficLogWindow"), QStringLiteral("VirtualRobotWindow")}));
}

TEST(WindowRegistry, EachArrangedPlaceIsHeldByOneWindow) {
    for (DefaultPlace place :
         {DefaultPlace::LeftTop, DefaultPlace::LeftBelow, DefaultPlace::RightTop,
          DefaultPlace::RightBelow, DefaultPlace::BesideView}) {
        int holders = 0;
        for (const WindowKind& kind : windowRegistry()) {
            holders += kind.place == place ? 1 : 0;
        }
        EXPECT_EQ(holders, 1) << static_cast<int>(place);
    }
}

TEST(WindowRegistry, ShortcutsFollowTheOrder) {
    EXPECT_STREQ(windowShortcut(0), "Ctrl+1");
    EXPECT_STREQ(windowShortcut(8), "Ctrl+9");
    EXPECT_STREQ(windowShortcut(9), "Ctrl+0");
    EXPECT_STREQ(windowShortcut(10), "");
}

TEST(WindowRegistry, MainWindowBuildsEveryEntryNamedByItsKey) {
    RobotSession session;
    MainWindow window(session);
    const auto subwindows = window.findChild<QMdiArea*>()->subWindowList();
    const std::vector<WindowKind>& kinds = windowRegistry();
    ASSERT_EQ(subwindows.size(), static_cast<qsizetype>(kinds.size()));
    QMenu* menu = window.findChild<QMenu*>(QStringLiteral("menuWindow"));
    ASSERT_NE(menu, nullptr);
    for (std::size_t i = 0; i < kinds.size(); ++i) {
        const QMdiSubWindow* sub = subwindows[static_cast<qsizetype>(i)];
        // The form's own name is the key: the screenshots and the settings agree.
        EXPECT_EQ(sub->widget()->objectName(), QLatin1String(kinds[i].key));
        EXPECT_EQ(sub->objectName(), QLatin1String(kinds[i].key) + QStringLiteral("Frame"));
        QAction* toggle = nullptr;
        for (QAction* a : menu->actions()) {
            toggle = a->text() == sub->windowTitle() ? a : toggle;
        }
        ASSERT_NE(toggle, nullptr) << kinds[i].key;
        EXPECT_EQ(toggle->shortcut(), QKeySequence(QString::fromLatin1(windowShortcut(i))))
            << kinds[i].key;
    }
    // The Window menu: the Pendant group, a separator, the Diagnostics group, a separator,
    // then Tile, Cascade and Reset layout.
    QStringList items;
    for (QAction* a : menu->actions()) {
        items << (a->isSeparator() ? QStringLiteral("-") : a->text().remove('&'));
    }
    EXPECT_EQ(items.mid(0, 11).join(QLatin1Char('|')).toStdString(),
              "Control|Position|Communication|Dimensions|Programming|Robot view|-|Monitor|I/O|"
              "Traffic log|Virtual robot");
    EXPECT_EQ(items.mid(items.size() - 4).join(QLatin1Char('|')).toStdString(),
              "-|Tile|Cascade|Reset layout");
}

TEST(WindowRegistry, TheTypedLookupFindsTheWindowOfEachType) {
    RobotSession session;
    MainWindow window(session);
    ControlWindow* control = window.window<ControlWindow>();
    ASSERT_NE(control, nullptr);
    EXPECT_EQ(control->objectName(), QStringLiteral("ControlWindow"));
    VirtualRobotWindow* virtualRobot = window.window<VirtualRobotWindow>();
    ASSERT_NE(virtualRobot, nullptr);
    EXPECT_EQ(window.subWindowOf(virtualRobot)->windowTitle(), QStringLiteral("Virtual robot"));
}

TEST(WindowRegistry, ASavedLayoutRestoresUnderTheKeysOfEarlierVersions) {
    // What an earlier pendant wrote for the Monitor window, by hand.
    {
        QSettings s;
        s.remove(settings::kWindowsGroup);
        s.setValue(settings::kWindowsGroup + QStringLiteral("/MonitorWindow/rect"),
                   QRect(20, 30, 420, 310));
        s.setValue(settings::kWindowsGroup + QStringLiteral("/MonitorWindow/visible"), true);
        s.setValue(settings::kWindowsGroup + QStringLiteral("/ControlWindow/rect"),
                   QRect(0, 0, 300, 200));
        s.setValue(settings::kWindowsGroup + QStringLiteral("/ControlWindow/visible"), false);
    }
    RobotSession session;
    MainWindow window(session);
    window.show();
    QMdiSubWindow* monitor = window.findChild<QMdiSubWindow*>(QStringLiteral("MonitorWindowFrame"));
    QMdiSubWindow* control = window.findChild<QMdiSubWindow*>(QStringLiteral("ControlWindowFrame"));
    ASSERT_NE(monitor, nullptr);
    ASSERT_NE(control, nullptr);
    EXPECT_EQ(monitor->geometry(), QRect(20, 30, 420, 310));
    EXPECT_TRUE(monitor->isVisible());
    EXPECT_FALSE(control->isVisible());
    QSettings().remove(settings::kWindowsGroup);
}

} // namespace
} // namespace deltalab::app
