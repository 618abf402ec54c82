/// The main window's layout on the screens students use: no layout loop (scroll bars shown and
/// hidden for ever) at any point count and screen size.

#include <algorithm>
#include <cstdlib>

#include <QAbstractScrollArea>
#include <QApplication>
#include <QMdiArea>
#include <QMdiSubWindow>
#include <QScreen>
#include <QScrollBar>
#include <QSettings>
#include <QTableView>
#include <gtest/gtest.h>

#include <deltalab/app/app_settings.h>
#include <deltalab/app/control_window.h>
#include <deltalab/app/main_window.h>
#include <deltalab/app/point_table_model.h>
#include <deltalab/app/position_window.h>
#include <deltalab/app/robot_session.h>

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

TEST(Layout, TheDefaultArrangementFollowsTheMainWindowUntilArrangedByHand) {
    RobotSession session;
    MainWindow window(session);
    window.resize(1280, 800);
    window.show();
    runEventRounds(kSettleRounds); // the first start's own layout is applied
    window.resetLayout();
    QMdiSubWindow* control = window.subWindowOf(window.controlWindow());
    QMdiSubWindow* position = window.subWindowOf(window.positionWindow());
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

} // namespace
} // namespace deltalab::app
