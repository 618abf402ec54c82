/// MainWindow: the MDI frame, its Window menu and its status bar, on the embedded robot.

#include <QAction>
#include <QMdiArea>
#include <QMdiSubWindow>
#include <QMenu>
#include <QTest>
#include <gtest/gtest.h>

#include <deltalab/app/control_window.h>
#include <deltalab/app/dimensions_window.h>
#include <deltalab/app/main_window.h>
#include <deltalab/app/position_window.h>
#include <deltalab/app/robot_session.h>

#include "app_test_support.h"
#include "qt_gtest.h"

namespace deltalab::app {
namespace {

class MainWindowTest : public ::testing::Test {
protected:
    QAction* menuAction(const QString& text) {
        for (QMenu* menu : window.findChildren<QMenu*>()) {
            for (QAction* a : menu->actions()) {
                if (a->text().remove('&') == text) {
                    return a;
                }
            }
        }
        return nullptr;
    }

    RobotSession session;
    MainWindow window{session};
};

TEST_F(MainWindowTest, HostsTheOriginalToolsSubwindowsAndDeltaLabsOwn) {
    window.show();
    auto* area = window.findChild<QMdiArea*>();
    ASSERT_NE(area, nullptr);
    QStringList titles;
    for (QMdiSubWindow* w : area->subWindowList()) {
        titles << w->windowTitle();
    }
    // In this order (Ctrl+1 … Ctrl+0); a window added to the registry comes after them.
    EXPECT_EQ(titles.mid(0, 10),
              (QStringList{QStringLiteral("Control"), QStringLiteral("Position"),
                           QStringLiteral("Communication"), QStringLiteral("Dimensions"),
                           QStringLiteral("Programming"), QStringLiteral("Robot view"),
                           QStringLiteral("Monitor"), QStringLiteral("I/O"),
                           QStringLiteral("Traffic log"), QStringLiteral("Virtual robot")}));
    // The default arrangement on this small screen: Control, Communication, Position and the
    // Robot view; the others wait in the Window menu, too big to show whole beside them.
    QTest::qWait(50); // the first layout is applied once the MDI area has its size
    QStringList visible;
    for (QMdiSubWindow* w : area->subWindowList()) {
        if (w->isVisible()) {
            visible << w->windowTitle();
        }
    }
    EXPECT_EQ(visible,
              (QStringList{QStringLiteral("Control"), QStringLiteral("Position"),
                           QStringLiteral("Communication"), QStringLiteral("Robot view")}));
}

TEST_F(MainWindowTest, ClosingASubwindowHidesItAndTheWindowMenuBringsItBack) {
    window.show();
    QMdiSubWindow* control = window.subWindowOf(window.window<ControlWindow>());
    ASSERT_NE(control, nullptr);
    QAction* toggle = menuAction(QStringLiteral("Control"));
    ASSERT_NE(toggle, nullptr);
    control->close();
    EXPECT_FALSE(control->isVisible());
    EXPECT_FALSE(toggle->isChecked());
    EXPECT_NE(window.subWindowOf(window.window<ControlWindow>()), nullptr); // hidden, not deleted
    toggle->trigger();
    EXPECT_TRUE(control->isVisible());
    EXPECT_TRUE(toggle->isChecked());
}

TEST_F(MainWindowTest, ResetLayoutPutsControlOnTheLeftFortyPercent) {
    window.resize(1200, 800);
    window.show();
    QMdiSubWindow* control = window.subWindowOf(window.window<ControlWindow>());
    control->setGeometry(500, 300, 100, 100);
    menuAction(QStringLiteral("Reset layout"))->trigger();
    const int width = window.findChild<QMdiArea*>()->viewport()->width();
    EXPECT_EQ(control->geometry().left(), 0);
    EXPECT_NEAR(control->geometry().width(), width * 0.4, 2);
    QMdiSubWindow* position = window.subWindowOf(window.window<PositionWindow>());
    EXPECT_EQ(position->geometry().left(), control->geometry().right() + 1);
}

TEST_F(MainWindowTest, StatusBarShowsTheLinkAndTheReachedLamp) {
    ASSERT_TRUE(test::connectFastEmbedded(session));
    window.show();
    ASSERT_EVENTUALLY(window.statusText().contains(QStringLiteral("connected")), 5000);
    ASSERT_EVENTUALLY(window.statusText().contains(QStringLiteral("● reached")), 5000);
    EXPECT_TRUE(window.statusText().contains(QStringLiteral("embedded")));
    session.sendWorldTarget({0, 0, -400}, {0, 0, 0}); // refused before sending
    EXPECT_TRUE(window.statusText().contains(QStringLiteral("unreachable")));
}

TEST_F(MainWindowTest, LayoutIsRestoredOnTheNextStart) {
    window.show();
    QMdiSubWindow* dims = window.subWindowOf(window.window<DimensionsWindow>());
    dims->setGeometry(30, 40, 300, 250);
    window.subWindowOf(window.window<ControlWindow>())->close();
    window.close(); // saves (the point table is unmodified, so nothing is asked)
    RobotSession other;
    MainWindow again(other);
    again.show();
    EXPECT_EQ(again.subWindowOf(again.window<DimensionsWindow>())->geometry(),
              QRect(30, 40, 300, 250));
    EXPECT_FALSE(again.subWindowOf(again.window<ControlWindow>())->isVisible());
}

} // namespace
} // namespace deltalab::app
