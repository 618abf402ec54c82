/// The main window's layout on the screens students use: every window readable without
/// scrolling, eight points in view, nothing past the screen, and no layout loop (scroll bars
/// shown and hidden for ever) at any point count and screen size.

#include <algorithm>
#include <cstdlib>

#include <QAbstractScrollArea>
#include <QApplication>
#include <QHeaderView>
#include <QMdiArea>
#include <QMdiSubWindow>
#include <QMenu>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QStatusBar>
#include <QTableView>
#include <gtest/gtest.h>

#include <deltalab/app/app_settings.h>
#include <deltalab/app/classroom_window.h>
#include <deltalab/app/communication_window.h>
#include <deltalab/app/control_window.h>
#include <deltalab/app/main_window.h>
#include <deltalab/app/point_table_model.h>
#include <deltalab/app/position_window.h>
#include <deltalab/app/robot_session.h>
#include <deltalab/app/robot_view_window.h>

#include "app_test_support.h"
#include "qt_gtest.h"

namespace deltalab::app {
namespace {

/// Counts scroll bars appearing and disappearing anywhere in the application. A loop spins
/// inside one event dispatch (each flip queues the next), so past kLoopFlips the scroll area
/// is stopped here — both its bars switched off — and the loop recorded, for the test to fail
/// instead of hanging.
class ScrollBarFlips : public QObject {
public:
    static constexpr int kLoopFlips = 200;

    ScrollBarFlips() { qApp->installEventFilter(this); }
    ~ScrollBarFlips() override { qApp->removeEventFilter(this); }

    int count = 0;
    QString looped; ///< objectName path of the scroll area that looped; empty if none

    bool eventFilter(QObject* watched, QEvent* event) override {
        if ((event->type() == QEvent::Show || event->type() == QEvent::Hide) &&
            qobject_cast<QScrollBar*>(watched)) {
            ++count;
            if (count > kLoopFlips && looped.isEmpty()) {
                stop(watched);
            }
        }
        return false;
    }

private:
    void stop(QObject* bar) {
        QObject* o = bar->parent();
        while (o && !qobject_cast<QAbstractScrollArea*>(o)) {
            o = o->parent();
        }
        for (QObject* p = o; p; p = p->parent()) {
            looped = p->objectName() + QLatin1Char('/') + looped;
        }
        if (auto* area = qobject_cast<QAbstractScrollArea*>(o)) {
            area->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
            area->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
        }
    }
};

/// Delivers the posted events (layout requests, resizes, shows) a fixed number of times: a
/// layout that settles does so within a few rounds, a loop keeps posting.
void runEventRounds(int rounds) {
    for (int i = 0; i < rounds; ++i) {
        QCoreApplication::processEvents();
    }
}

constexpr int kSettleRounds = 20;
constexpr int kWatchRounds = 20;

const QSize kScreens[] = {{1024, 600}, {1280, 720}, {1280, 800},  {1366, 768},
                          {1440, 900}, {1600, 900}, {1600, 1000}, {1920, 1080}};

TEST(Layout, NoScrollBarLoopAtAnyPointCountOrScreenSize) {
    RobotSession session;
    MainWindow window(session);
    window.show();
    runEventRounds(kSettleRounds);
    ScrollBarFlips flips;
    for (int rows = 0; rows <= 30; ++rows) {
        while (session.points().rowCount() < rows) {
            session.points().appendPose({0, 0, 0}, {10, 10, 10});
        }
        for (const QSize& screen : kScreens) {
            flips.count = 0;
            window.resize(screen);
            window.resetLayout();
            runEventRounds(kSettleRounds);
            flips.count = 0;
            runEventRounds(kWatchRounds);
            ASSERT_EQ(flips.looped.toStdString(), "")
                << rows << " rows at " << screen.width() << "x" << screen.height();
            ASSERT_EQ(flips.count, 0) << rows << " rows at " << screen.width() << "x"
                                      << screen.height() << ": still flipping";
        }
    }
}

/// A pendant shown at 1280x800 after its first start's layout, in the default arrangement.
struct DefaultArrangement {
    RobotSession session;
    MainWindow window{session};
    DefaultArrangement() {
        window.resize(1280, 800);
        window.show();
        runEventRounds(kSettleRounds); // the first start's own layout is applied
        window.resetLayout();
    }
};

TEST(Layout, TheDefaultArrangementFollowsTheMainWindowUntilArrangedByHand) {
    DefaultArrangement pendant;
    MainWindow& window = pendant.window;
    QMdiSubWindow* control = window.subWindowOf(window.window<ControlWindow>());
    QMdiSubWindow* position = window.subWindowOf(window.window<PositionWindow>());
    auto* area = window.findChild<QMdiArea*>();
    ASSERT_NE(area, nullptr);

    runEventRounds(kSettleRounds);
    const int narrow = control->width();
    EXPECT_LT(narrow, 1280 * 2 / 5 + 2);

    // Maximised, or resized by the window manager: the six windows re-flow.
    window.resize(1600, 1000);
    ASSERT_EVENTUALLY(std::abs(control->width() - area->viewport()->width() * 2 / 5) <= 2, 5000);
    EXPECT_EQ(position->x(), control->width());
    EXPECT_GT(area->viewport()->width(), 1500);

    // Arranged by hand: a resize keeps the student's arrangement.
    position->setGeometry(700, 100, 500, 400);
    const QRect controlBefore = control->geometry();
    window.resize(1366, 768);
    ASSERT_EVENTUALLY(area->viewport()->width() < 1400, 5000);
    runEventRounds(kSettleRounds);
    EXPECT_EQ(position->geometry(), QRect(700, 100, 500, 400));
    EXPECT_EQ(control->geometry(), controlBefore);
}

TEST(Layout, AWindowShownMaximizedAloneStaysWhenTheMainWindowIsResized) {
    DefaultArrangement pendant;
    MainWindow& window = pendant.window;
    auto* classroom = window.window<ClassroomWindow>();
    QMdiSubWindow* sub = window.subWindowOf(classroom);
    EXPECT_FALSE(sub->isVisible()) << "hidden in the default arrangement";
    window.showMaximizedAlone(classroom); // deltalab --classroom
    runEventRounds(kSettleRounds);
    EXPECT_TRUE(sub->isVisible() && sub->isMaximized());
    // A window manager maximises the pendant: the arrangement does not re-flow over it.
    window.resize(1600, 1000);
    auto* area = window.findChild<QMdiArea*>();
    ASSERT_EVENTUALLY(area->viewport()->width() > 1500, 5000);
    runEventRounds(kSettleRounds);
    EXPECT_TRUE(sub->isVisible() && sub->isMaximized());
    EXPECT_EQ(sub->width(), area->viewport()->width());
}

TEST(Layout, TheFirstStartFitsTheScreen) {
    QSettings().remove(settings::kMainGeometry); // a first start
    RobotSession session;
    MainWindow window(session);
    const QSize available = window.screen()->availableGeometry().size();
    EXPECT_LE(window.width(), std::min(1280, available.width()));
    EXPECT_LE(window.height(), std::min(800, available.height()));
    EXPECT_LT(window.height(), available.height()); // room for the window manager's frame
}

/// The point table on its own through every height: the one where the rows fit only without a
/// horizontal scroll bar is where the loop was.
TEST(Layout, PointTableSettlesAtEveryHeight) {
    RobotSession session;
    PositionWindow position(session);
    position.show();
    ScrollBarFlips flips;
    for (int rows : {1, 3, 4, 5, 8}) {
        while (session.points().rowCount() < rows) {
            session.points().appendPose({0, 0, 0}, {10, 10, 10});
        }
        for (int width : {700, 934, 1100}) {
            for (int height = 240; height <= 520; height += 2) {
                flips.count = 0;
                position.resize(width, height);
                runEventRounds(kSettleRounds);
                flips.count = 0;
                runEventRounds(kWatchRounds);
                ASSERT_EQ(flips.looped.toStdString(), "")
                    << rows << " rows at " << width << "x" << height;
                ASSERT_EQ(flips.count, 0) << rows << " rows at " << width << "x" << height;
            }
        }
    }
}

/// What a window shows that it should not: a scroll bar of a form, a caption cut off, a place
/// outside the MDI area.
QStringList unreadable(const QMdiSubWindow* window, const QMdiArea* area) {
    QStringList out;
    const QString name = window->widget()->objectName();
    if (!QRect(QPoint(0, 0), area->viewport()->size()).contains(window->geometry())) {
        out << name + QStringLiteral(" outside the area");
    }
    for (const QScrollArea* form : window->widget()->findChildren<QScrollArea*>()) {
        if (form->verticalScrollBar()->isVisible() || form->horizontalScrollBar()->isVisible()) {
            out << name + QStringLiteral(" scrolls its controls");
        }
    }
    for (const QString& cut : test::cutOffCaptions(window->widget())) {
        out << name + QStringLiteral(": ") + cut;
    }
    return out;
}

/// A laptop's or a lab PC's screen, less a window manager's title bar.
class DefaultLayout : public ::testing::TestWithParam<QSize> {
protected:
    void SetUp() override {
        window.resize(GetParam() - QSize(0, 48));
        window.show();
        runEventRounds(kSettleRounds);
        window.resetLayout();
        runEventRounds(kSettleRounds);
    }
    QMdiArea* area() { return window.findChild<QMdiArea*>(); }

    RobotSession session;
    MainWindow window{session};
};

TEST_P(DefaultLayout, EveryWindowIsReadableAndEightPointsAreInView) {
    QStringList problems;
    int visible = 0;
    for (QMdiSubWindow* w : area()->subWindowList()) {
        if (w->isVisible()) {
            ++visible;
            problems << unreadable(w, area());
        }
    }
    EXPECT_GE(visible, 4);
    EXPECT_EQ(problems.join(QStringLiteral("\n")).toStdString(), "");
    for (const QWidget* original : {static_cast<QWidget*>(window.window<ControlWindow>()),
                                    static_cast<QWidget*>(window.window<PositionWindow>()),
                                    static_cast<QWidget*>(window.window<CommunicationWindow>()),
                                    static_cast<QWidget*>(window.window<RobotViewWindow>())}) {
        EXPECT_TRUE(window.subWindowOf(original)->isVisible())
            << original->objectName().toStdString();
    }
    const auto* table = window.window<PositionWindow>()->findChild<QTableView*>();
    ASSERT_NE(table, nullptr);
    EXPECT_GE(table->viewport()->height() / table->verticalHeader()->defaultSectionSize(), 8);
    // The status bar is inside the window, below the MDI area.
    EXPECT_TRUE(window.statusBar()->isVisible());
    EXPECT_LE(window.statusBar()->geometry().bottom(), window.height());
}

TEST_P(DefaultLayout, EveryWindowOfTheWindowMenuOpensWholeAndOnScreen) {
    for (QMdiSubWindow* w : area()->subWindowList()) {
        if (w->isVisible()) {
            continue;
        }
        QAction* toggle = nullptr;
        for (QAction* a : window.findChild<QMenu*>(QStringLiteral("menuWindow"))->actions()) {
            toggle = a->text() == w->windowTitle() ? a : toggle;
        }
        ASSERT_NE(toggle, nullptr) << w->windowTitle().toStdString();
        toggle->trigger();
        runEventRounds(kSettleRounds);
        ASSERT_TRUE(w->isVisible());
        if (w->widget()->minimumSizeHint().width() <= area()->viewport()->width()) {
            EXPECT_EQ(unreadable(w, area()).join(QStringLiteral("\n")).toStdString(), "");
        }
        toggle->trigger();
    }
}

TEST_P(DefaultLayout, TileKeepsTheMainWindowItsSize) {
    const QSize before = window.size();
    for (QMdiSubWindow* w : area()->subWindowList()) {
        w->show();
    }
    window.findChild<QAction*>(QStringLiteral("actionTile"))->trigger();
    runEventRounds(kSettleRounds);
    EXPECT_EQ(window.size(), before);
    for (QMdiSubWindow* w : area()->subWindowList()) {
        EXPECT_TRUE(QRect(QPoint(0, 0), area()->viewport()->size()).contains(w->geometry()))
            << w->windowTitle().toStdString();
    }
}

INSTANTIATE_TEST_SUITE_P(Screens, DefaultLayout,
                         ::testing::Values(QSize(1280, 800), QSize(1366, 768), QSize(1600, 1000),
                                           QSize(1920, 1080)),
                         [](const ::testing::TestParamInfo<QSize>& screen) {
                             return std::to_string(screen.param.width()) + "x" +
                                    std::to_string(screen.param.height());
                         });

} // namespace
} // namespace deltalab::app
