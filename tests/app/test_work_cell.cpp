/// The work cell in the pendant: what core::cellView lays out, the Robot view drawing the
/// embedded robot's cell where its registers put the parts, the Virtual robot window's Cell
/// page (scene, reset, counters), the Control window explaining a collision, and the lab
/// programs run to END by the Programming window's ProgramDriver on the table and the conveyor.

#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <gtest/gtest.h>

#include <deltalab/app/cell_monitor.h>
#include <deltalab/app/cell_panel.h>
#include <deltalab/app/control_window.h>
#include <deltalab/app/programming_window.h>
#include <deltalab/app/robot_session.h>
#include <deltalab/app/robot_view.h>
#include <deltalab/app/robot_view_window.h>
#include <deltalab/core/robot_scene.h>
#include <deltalab/link/program_driver.h>
#include <deltalab/sim/scene_presets.h>
#include <deltalab/sim/virtual_robot_server.h>

#include "../support/qt_gtest.h"
#include "app_test_support.h"

namespace deltalab::app {
namespace {

using Kind = core::CellFace::Kind;

int facesOf(const core::CellView& view, Kind kind) {
    return static_cast<int>(
        std::count_if(view.faces.begin(), view.faces.end(),
                      [kind](const core::CellFace& f) { return f.kind == kind; }));
}

TEST(CellView, TheTableSceneHasItsTopAndABinOfFourWalls) {
    const core::CellView view = core::cellView(sim::scenePreset("table")->scene);
    EXPECT_EQ(facesOf(view, Kind::TableTop), 1);
    EXPECT_EQ(facesOf(view, Kind::TableSide), 4);
    EXPECT_EQ(facesOf(view, Kind::BinFloor), 1);
    EXPECT_EQ(facesOf(view, Kind::BinWall), 4);
    EXPECT_EQ(facesOf(view, Kind::Belt), 0);
    EXPECT_FALSE(view.photoEyeBeam);
    // The bin's walls rise from its floor (−290) to its rim (−275).
    for (const core::CellFace& f : view.faces) {
        if (f.kind == Kind::BinWall) {
            EXPECT_DOUBLE_EQ(f.corners[0].z(), -290);
            EXPECT_DOUBLE_EQ(f.corners[2].z(), -275);
        }
    }
}

TEST(CellView, TheBeltsStripesMoveAsItRunsAndItsEyeCrossesIt) {
    const core::CellScene scene = sim::scenePreset("conveyor")->scene;
    const core::CellView still = core::cellView(scene);
    core::CellLiveState live;
    live.beltTravelMm = 10;
    live.photoEyeLit = true;
    const core::CellView moved = core::cellView(scene, live);
    EXPECT_EQ(facesOf(still, Kind::Belt), 1);
    // 300 mm of belt, a stripe every 30 mm.
    EXPECT_EQ(facesOf(still, Kind::BeltStripe), 10);
    const auto firstStripe = [](const core::CellView& v) {
        return std::find_if(v.faces.begin(), v.faces.end(),
                            [](const core::CellFace& f) { return f.kind == Kind::BeltStripe; })
            ->corners[0];
    };
    // The belt runs along +x from x = −150: its stripes went 10 mm with it.
    EXPECT_NEAR(firstStripe(moved).x() - firstStripe(still).x(), 10.0, 1e-9);
    ASSERT_TRUE(moved.photoEyeBeam);
    // The eye is 180 mm along the belt (x = 30) and its beam crosses the 40 mm belt at y = 30.
    EXPECT_NEAR(moved.photoEyeBeam->a.x(), 30, 1e-9);
    EXPECT_NEAR(moved.photoEyeBeam->b.x(), 30, 1e-9);
    EXPECT_GT(std::abs(moved.photoEyeBeam->a.y() - moved.photoEyeBeam->b.y()), 40);
    EXPECT_TRUE(moved.photoEyeLit);
    EXPECT_FALSE(still.photoEyeLit);
}

/// A session on a fast embedded robot standing in the cell `preset`.
bool connectInScene(RobotSession& session, const char* preset, double timeFactor = 20.0) {
    sim::SimConfig config = sim::SimConfig::labDefaults();
    config.timeFactor = timeFactor;
    const std::optional<sim::ScenePreset> cell = sim::scenePreset(preset);
    config.robot.scene = cell->scene;
    config.robot.objects = cell->parts;
    session.setEmbeddedConfig(config);
    link::LinkSettings s;
    s.pollIntervalMs = 20;
    session.connectEmbedded(s);
    return QTest::qWaitFor([&] { return session.cell().report().has_value(); }, 10000);
}

/// Moves the effector to `p` [mm] and waits until the robot stands there.
bool moveTo(RobotSession& session, const core::Position& p) {
    if (!session.sendWorldTarget(p, Eigen::Vector3d::Zero()).ok()) {
        return false;
    }
    return QTest::qWaitFor(
        [&] {
            const link::RobotFeedback& f = session.link().lastFeedback();
            return (f.positionMm - p).norm() < 0.5 && (f.status & core::regs::kStatusReached);
        },
        10000);
}

/// The first part of the last report, when there is one.
std::optional<CellReport::ReportedPart> firstPart(RobotSession& session) {
    const auto& report = session.cell().report();
    if (!report || report->parts.empty()) {
        return std::nullopt;
    }
    return report->parts.front();
}

bool setEffector(RobotSession& session, bool on) {
    session.link().writeCoil(core::regs::kCoilEffector, on);
    return QTest::qWaitFor([&] { return session.link().lastFeedback().effectorOn == on; }, 5000);
}

class WorkCellTest : public ::testing::Test {
protected:
    RobotSession session;
};

TEST_F(WorkCellTest, TheRobotViewDrawsTheTableItsBinAndItsPartsWhereTheRobotHasThem) {
    RobotViewWindow window(session);
    ASSERT_TRUE(connectInScene(session, "table"));
    const core::CellView cell = window.view().cellView();
    EXPECT_EQ(facesOf(cell, Kind::TableTop), 1);
    EXPECT_EQ(facesOf(cell, Kind::BinWall), 4);
    ASSERT_EQ(cell.parts.size(), 3u);
    // The registers' parts: x = 40, y = −30, 0, 30, tops at −270; radius 12 from the scene.
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_NEAR(cell.parts[i].top.x(), 40, 1e-3) << i;
        EXPECT_NEAR(cell.parts[i].top.y(), -30.0 + 30.0 * double(i), 1e-3) << i;
        EXPECT_NEAR(cell.parts[i].top.z(), -270, 1e-3) << i;
        EXPECT_DOUBLE_EQ(cell.parts[i].radiusMm, 12);
    }
    EXPECT_FALSE(cell.collision);
}

TEST_F(WorkCellTest, AHeldPartIsDrawnWhereTheRegistersAndTheEffectorPutIt) {
    RobotViewWindow window(session);
    ASSERT_TRUE(connectInScene(session, "table"));
    ASSERT_TRUE(moveTo(session, {40, -30, -262}));
    ASSERT_TRUE(setEffector(session, true));
    ASSERT_TRUE(moveTo(session, {40, -30, -220}));
    // The robot reports part 1 held, its top lifted to the effector…
    ASSERT_TRUE(QTest::qWaitFor(
        [&] {
            const auto p = firstPart(session);
            return p && p->state == sim::PartState::Held && std::abs(p->top.z() + 220) < 0.5;
        },
        5000));
    // …and the view draws it there, moving with the effector. The view keeps the part's offset
    // from the effector as the last report and the last feedback give it; the report that
    // showed the part lifted may be older than the feedback the view had then (the cell is
    // read every 200 ms, the feedback every 20 ms), so compare after the next report, with the
    // robot standing still.
    QSignalSpy reports(&session.cell(), &CellMonitor::reportChanged);
    ASSERT_TRUE(QTest::qWaitFor([&] { return reports.count() >= 2; }, 5000));
    const core::CellPartShape drawn = window.view().cellView().parts.front();
    EXPECT_TRUE(drawn.held);
    EXPECT_NEAR(drawn.top.x(), firstPart(session)->top.x(), 0.5);
    EXPECT_NEAR(drawn.top.y(), firstPart(session)->top.y(), 0.5);
    EXPECT_NEAR(drawn.top.z(), -220, 0.5);
    EXPECT_NEAR(window.view().cellView().parts[1].top.z(), -270, 1e-3); // the others stay
}

TEST_F(WorkCellTest, ResetOnTheCellPagePutsThePartsBack) {
    RobotViewWindow window(session);
    CellPanel panel(session);
    ASSERT_TRUE(connectInScene(session, "table"));
    ASSERT_TRUE(moveTo(session, {40, -30, -262}));
    ASSERT_TRUE(setEffector(session, true));
    ASSERT_TRUE(moveTo(session, {40, 60, -230}));
    ASSERT_TRUE(setEffector(session, false)); // dropped on the table at y = 60
    ASSERT_TRUE(QTest::qWaitFor(
        [&] {
            const auto& r = session.cell().report();
            return r && r->dropped == 1;
        },
        5000));
    EXPECT_EQ(panel.findChild<QLabel*>(QStringLiteral("droppedValue"))->text(),
              QStringLiteral("1"));
    EXPECT_NEAR(window.view().cellView().parts.front().top.y(), 60, 0.5);

    QTest::mouseClick(panel.findChild<QPushButton*>(QStringLiteral("resetButton")), Qt::LeftButton);
    ASSERT_TRUE(QTest::qWaitFor(
        [&] {
            const auto p = firstPart(session);
            return p && p->state == sim::PartState::Waiting &&
                   session.cell().report()->dropped == 0;
        },
        5000));
    EXPECT_NEAR(window.view().cellView().parts.front().top.y(), -30, 1e-3);
    EXPECT_EQ(panel.findChild<QLabel*>(QStringLiteral("droppedValue"))->text(),
              QStringLiteral("0"));
    EXPECT_TRUE(panel.statusText().startsWith(QStringLiteral("Scene reset")))
        << panel.statusText().toStdString();
}

TEST_F(WorkCellTest, TheCellPageChoosesTheEmbeddedRobotsSceneAndShowsItsBelt) {
    RobotViewWindow window(session);
    CellPanel panel(session);
    ASSERT_TRUE(connectInScene(session, "table"));
    auto* combo = panel.findChild<QComboBox*>(QStringLiteral("sceneCombo"));
    auto* beltBox = panel.findChild<QGroupBox*>(QStringLiteral("beltBox"));
    EXPECT_TRUE(combo->isEnabled());
    EXPECT_TRUE(beltBox->isHidden());
    panel.chooseScene(QStringLiteral("conveyor"));
    EXPECT_EQ(combo->currentText(), QStringLiteral("conveyor"));
    EXPECT_FALSE(beltBox->isHidden());
    EXPECT_EQ(panel.findChild<QDoubleSpinBox*>(QStringLiteral("beltSpeedSpin"))->value(), 40.0);
    EXPECT_EQ(panel.findChild<QDoubleSpinBox*>(QStringLiteral("beltIntervalSpin"))->value(), 6.0);
    EXPECT_EQ(facesOf(window.view().cellView(), Kind::Belt), 1);
    EXPECT_EQ(facesOf(window.view().cellView(), Kind::TableTop), 0);
    // The robot took it: no part on the conveyor's cell until the belt brings one.
    ASSERT_TRUE(QTest::qWaitFor(
        [&] {
            const auto& r = session.cell().report();
            return r && r->partCount == 5 && r->parts.front().state == sim::PartState::Absent;
        },
        5000));
    EXPECT_TRUE(window.view().cellView().parts.empty());
}

TEST_F(WorkCellTest, TheCellPageSetsTheEmbeddedRobotsBeltSpeedAndPartInterval) {
    CellPanel panel(session);
    panel.show();
    ASSERT_TRUE(connectInScene(session, "conveyor"));
    panel.findChild<QDoubleSpinBox*>(QStringLiteral("beltSpeedSpin"))->setValue(120.0);
    panel.findChild<QDoubleSpinBox*>(QStringLiteral("beltIntervalSpin"))->setValue(2.5);
    QSignalSpy finished(&session, &RobotSession::embeddedRequestFinished);
    QTest::mouseClick(panel.findChild<QPushButton*>(QStringLiteral("applyBeltButton")),
                      Qt::LeftButton);
    ASSERT_TRUE(QTest::qWaitFor([&] { return finished.count() == 1; }, 5000));
    EXPECT_EQ(finished.at(0).at(1).toString(), QString());
    EXPECT_EQ(panel.statusText(), QStringLiteral("The robot is in the new scene"));
    // The pendant's copy and the robot's own model both run the belt so.
    EXPECT_EQ(session.embeddedConfig().robot.scene.belt.speedMmPerS, 120.0);
    core::CellBelt running;
    sim::VirtualRobotServer* server = session.embeddedServer();
    ASSERT_NE(server, nullptr);
    QMetaObject::invokeMethod(
        server, [&] { running = server->registers().model().parameters().scene.belt; },
        Qt::BlockingQueuedConnection);
    EXPECT_EQ(running.speedMmPerS, 120.0);
    EXPECT_EQ(running.partIntervalS, 2.5);
    EXPECT_EQ(running.partCount, 5) << "the rest of the belt as it was";
}

TEST_F(WorkCellTest, TheControlWindowSaysWhatTheRobotHit) {
    RobotViewWindow view(session);
    ControlWindow control(session);
    ASSERT_TRUE(connectInScene(session, "table"));
    ASSERT_TRUE(moveTo(session, {5, -20, -280}));
    ASSERT_TRUE(session.sendWorldTarget({5, -20, -300}, Eigen::Vector3d::Zero()).ok());
    ASSERT_TRUE(QTest::qWaitFor([&] { return !session.cell().collisionReason().isEmpty(); }, 5000));
    auto* status = control.findChild<QLabel*>(QStringLiteral("statusLine"));
    ASSERT_TRUE(QTest::qWaitFor(
        [&] { return status->text().contains(QStringLiteral("effector hit the table")); }, 5000))
        << status->text().toStdString();
    EXPECT_TRUE(status->text().contains(QStringLiteral("z = -290.0 mm")))
        << status->text().toStdString();
    // The Robot view marks where: on the table top.
    ASSERT_TRUE(view.view().cellView().collision);
    EXPECT_NEAR(view.view().cellView().collision->z(), -290, 0.5);
    // The next target that does not go deeper moves it again, and the reason goes.
    ASSERT_TRUE(moveTo(session, {5, -20, -250}));
    EXPECT_TRUE(QTest::qWaitFor([&] { return !status->text().contains("hit the table"); }, 5000));
    EXPECT_FALSE(view.view().cellView().collision);
}

/// Opens resources/programs/`name` in a Programming window, runs it and waits for the end;
/// the window's status line then, or why it did not get there.
QString runLabProgram(RobotSession& session, const QString& name, int timeoutMs) {
    ProgrammingWindow window(session);
    const QString file = QDir(test::programsDir()).absoluteFilePath(name);
    window.setOpenFileChooser(
        [&](QWidget*, const QString&, const QString&, const QString&) { return file; });
    window.show();
    QTest::mouseClick(window.findChild<QPushButton*>(QStringLiteral("openButton")), Qt::LeftButton);
    if (!window.problemTexts().isEmpty()) {
        return window.problemTexts().join(QLatin1Char('\n'));
    }
    QTest::mouseClick(window.findChild<QPushButton*>(QStringLiteral("runButton")), Qt::LeftButton);
    using core::tp::RunState;
    const bool ended = QTest::qWaitFor(
        [&] {
            const RunState s = window.driver().runner().state();
            return s == RunState::Finished || s == RunState::Failed || s == RunState::Aborted;
        },
        timeoutMs);
    return ended ? window.statusText() : QStringLiteral("still running: ") + window.statusText();
}

/// The counters a second report after the program's end (the cell is read five times a
/// second): "placed P, dropped D, missed M, collisions C".
QString countersAfter(RobotSession& session) {
    QSignalSpy reports(&session.cell(), &CellMonitor::reportChanged);
    const auto& r = session.cell().report();
    if (!QTest::qWaitFor([&] { return reports.count() >= 2; }, 5000) || !r) {
        return QStringLiteral("no report");
    }
    return QStringLiteral("placed %1, dropped %2, missed %3, collisions %4")
        .arg(r->placed)
        .arg(r->dropped)
        .arg(r->missed)
        .arg(r->collisions);
}

TEST_F(WorkCellTest, ThePendantsProgramDriverPutsTheTablesThreePartsIntoTheBin) {
    // pick_and_place.ls through the GUI's ProgramDriver, with the real dynamics on a clock
    // four times real time: what `deltactl run --report` prints, the pendant's counters show.
    ASSERT_TRUE(connectInScene(session, "table", 4.0));
    const QString status = runLabProgram(session, QStringLiteral("pick_and_place.ls"), 60000);
    EXPECT_TRUE(status.startsWith(QStringLiteral("END reached"))) << status.toStdString();
    EXPECT_EQ(countersAfter(session),
              QStringLiteral("placed 3, dropped 0, missed 0, collisions 0"));
}

TEST_F(WorkCellTest, ThePendantsProgramDriverPicksTheConveyorsPartsAndMissesNone) {
    ASSERT_TRUE(connectInScene(session, "conveyor", 2.0));
    const QString status = runLabProgram(session, QStringLiteral("conveyor.ls"), 90000);
    EXPECT_TRUE(status.startsWith(QStringLiteral("END reached"))) << status.toStdString();
    EXPECT_EQ(countersAfter(session),
              QStringLiteral("placed 3, dropped 0, missed 0, collisions 0"));
}

} // namespace
} // namespace deltalab::app
