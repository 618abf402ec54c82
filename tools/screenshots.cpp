/// deltalab_screenshots: builds the pendant on the embedded robot, puts it in the state of the
/// user guide's first lab (jogged, three points taught), and writes a PNG of the main window
/// and of every subwindow, and of the Traffic log and the Virtual robot panel after a Kp is
/// tuned and a bad mass refused; then the Robot view in the table scene (a part carried) and in
/// the conveyor scene (stopped at its photo-eye), the Virtual robot's Cell page, and its Status
/// page under local control, mid-move to a position sent from the panel. Run it under Xvfb
/// through scripts/screenshots.sh.

#include <clocale>
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

#include <QApplication>
#include <QDir>
#include <QDoubleSpinBox>
#include <QMdiSubWindow>
#include <QPushButton>
#include <QRegularExpression>
#include <QScreen>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTableView>
#include <QTimer>

#include <deltalab/app/control_window.h>
#include <deltalab/app/io_window.h>
#include <deltalab/app/main_window.h>
#include <deltalab/app/monitor_window.h>
#include <deltalab/app/point_table_model.h>
#include <deltalab/app/programming_window.h>
#include <deltalab/app/robot_session.h>
#include <deltalab/app/robot_status_panel.h>
#include <deltalab/app/robot_view.h>
#include <deltalab/app/robot_view_window.h>
#include <deltalab/app/traffic_log_filter.h>
#include <deltalab/app/traffic_log_model.h>
#include <deltalab/app/traffic_log_window.h>
#include <deltalab/app/virtual_robot_window.h>
#include <deltalab/core/register_map.h>

namespace {

bool save(QWidget* widget, const QString& path) {
    const bool ok = widget->grab().save(path);
    std::printf("%s %s\n", ok ? "wrote" : "FAILED", qPrintable(path));
    return ok;
}

} // namespace

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    std::setlocale(LC_NUMERIC, "C");
    QStandardPaths::setTestModeEnabled(true); // never touch the user's settings
    QApplication::setOrganizationName(QStringLiteral("DeltaLabScreenshots"));
    const QString dir =
        argc > 1 ? QString::fromLocal8Bit(argv[1]) : QStringLiteral("docs/screenshots");
    QDir().mkpath(dir);

    deltalab::app::RobotSession session;
    deltalab::sim::SimConfig config = deltalab::sim::SimConfig::labDefaults();
    config.timeFactor = 10.0;
    session.setEmbeddedConfig(config);
    session.connectEmbedded();
    deltalab::app::MainWindow window(session);
    window.resize(1400, 900);
    window.show();
    auto& trafficLog = *window.window<deltalab::app::TrafficLogWindow>();
    auto& virtualRobot = *window.window<deltalab::app::VirtualRobotWindow>();
    window.window<deltalab::app::ProgrammingWindow>()->loadFile(
        QStringLiteral("resources/programs/pick_and_place.ls"));

    namespace regs = deltalab::core::regs;
    QWidget* robotView = window.subWindowOf(window.window<deltalab::app::RobotViewWindow>());
    bool allSaved = false;
    bool statusShot = false;
    // The cell pictures look closer and lower than the default view, at the cell itself.
    const auto closeUp = [&] {
        deltalab::app::RobotView& v = window.window<deltalab::app::RobotViewWindow>()->view();
        deltalab::core::OrbitCamera camera = v.camera();
        camera.setAngles(30, 22);
        camera.frame({0, 0, -190}, 250);
        v.setCamera(camera);
        v.clearTrail();
    };

    // A short script of what a student does, one step per timer tick, then the pictures.
    using Step = std::function<void()>;
    auto* control = window.window<deltalab::app::ControlWindow>();
    using Mode = deltalab::app::ControlWindow::Mode;
    const std::vector<std::pair<int, Step>> steps = {
        {1500,
         [&] {
             window.resetLayout();
             // Recording from the start, so their pictures show the jog below.
             window.subWindowOf(window.window<deltalab::app::MonitorWindow>())->show();
             window.subWindowOf(window.window<deltalab::app::IoWindow>())->show();
         }},
        {300, [&] { control->spinBox(Mode::Joint, 0)->setValue(20.0); }},
        {300, [&] { control->spinBox(Mode::Joint, 1)->setValue(35.0); }},
        {300, [&] { control->spinBox(Mode::Joint, 2)->setValue(50.0); }},
        {300,
         [&] {
             session.points().appendPose(session.lastTarget(), {0, 0, 0});
         }},
        {300, [&] { control->spinBox(Mode::Joint, 1)->setValue(10.0); }},
        {300,
         [&] {
             session.points().appendPose(session.lastTarget(), {30, 30, 30});
         }},
        {300, [&] { control->setMode(Mode::World); }},
        {300,
         [&] {
             control->spinBox(Mode::World, 2)->setValue(-260.0);                      // staged…
             control->findChild<QPushButton*>(QStringLiteral("moveButton"))->click(); // …sent
         }},
        {300,
         [&] {
             session.points().appendPose(session.lastTarget(), {0, 0, 0});
         }},
        {300,
         [&] {
             // A trainee tunes joint 1 (the panel writes the Kp, reads everything back)…
             virtualRobot.findChild<QTabWidget*>(QStringLiteral("tabs"))
                 ->setCurrentWidget(virtualRobot.findChild<QWidget*>(QStringLiteral("pidPage")));
             virtualRobot.editor(regs::kParPid)->setValue(2.5);
             virtualRobot.editor(regs::kParPid + 2)->setValue(30.0);
             virtualRobot.apply();
             // …and a negative mass, written by hand, is refused: an error row in the log.
             const auto words = regs::encodeFloat(-1.0f);
             session.link().writeHoldingRegisters(regs::kParMassPlatform, {words[0], words[1]});
         }},
        {1000,
         [&] {
             // The refused write amid the polls, selected in the traffic log.
             window.subWindowOf(&trafficLog)->show();
             trafficLog.flush();
             QAbstractItemModel& shown = trafficLog.filter();
             auto* table = trafficLog.findChild<QTableView*>(QStringLiteral("table"));
             for (int r = shown.rowCount() - 1; r >= 0 && table; --r) {
                 const QModelIndex i = shown.index(r, 0);
                 if (shown.data(i, deltalab::app::TrafficLogModel::ErrorRole).toBool()) {
                     table->selectRow(r);
                     table->scrollTo(i, QAbstractItemView::PositionAtCenter);
                     break;
                 }
             }
         }},
        {500,
         [&] {
             // The main window in the original arrangement, then each subwindow on its own at
             // a size where nothing is cut off, named after it: "RobotViewWindow" → robot-view.
             window.subWindowOf(window.window<deltalab::app::MonitorWindow>())->hide();
             window.subWindowOf(window.window<deltalab::app::IoWindow>())->hide();
             window.subWindowOf(&trafficLog)->hide();
             bool ok = save(&window, dir + QStringLiteral("/main-window.png"));
             for (QMdiSubWindow* w : window.findChildren<QMdiSubWindow*>()) {
                 QString name = w->widget()->objectName().remove(QStringLiteral("Window"));
                 name.replace(QRegularExpression(QStringLiteral("([a-z])([A-Z])")),
                              QStringLiteral("\\1-\\2"));
                 w->show();
                 w->resize(w->size()
                               .expandedTo(w->widget()->sizeHint() + QSize(40, 60))
                               .expandedTo(QSize(640, 460)));
                 ok = save(w, dir + '/' + name.toLower() + QStringLiteral(".png")) && ok;
             }
             allSaved = ok;
             // Lab 2: the table scene, a part picked up and carried towards the bin.
             session.setEmbeddedScene(QStringLiteral("table"));
             session.sendWorldTarget({40, -30, -262}, {0, 0, 0});
             closeUp();
         }},
        {1500, [&] { session.link().writeCoil(regs::kCoilEffector, true); }},
        {500,
         [&] {
             session.sendWorldTarget({0, -20, -232}, {0, 0, 0});
         }},
        {1500,
         [&] {
             allSaved = save(robotView, dir + QStringLiteral("/robot-view-table.png")) && allSaved;
             // Lab 3: the conveyor, stopped when its photo-eye sees the first part, as
             // resources/programs/conveyor.ls does, the robot waiting above the eye.
             session.link().writeCoil(regs::kCoilEffector, false);
             session.setEmbeddedScene(QStringLiteral("conveyor"));
             session.sendWorldTarget({30, 30, -245}, {0, 0, 0});
             closeUp();
             QObject::connect(&session.link(), &deltalab::link::RobotLink::feedbackReceived,
                              &window, [&](const deltalab::link::RobotFeedback& f) {
                                  if (f.digitalInputs[0] && f.digitalOutputs[0]) {
                                      session.link().writeCoil(regs::kCoilDigitalOutputs, false);
                                  }
                              });
             session.link().writeCoil(regs::kCoilDigitalOutputs, true);
         }},
        {3000,
         [&] {
             allSaved =
                 save(robotView, dir + QStringLiteral("/robot-view-conveyor.png")) && allSaved;
             QWidget* panel = window.subWindowOf(&virtualRobot);
             auto* tabs = virtualRobot.findChild<QTabWidget*>(QStringLiteral("tabs"));
             tabs->setCurrentIndex(tabs->count() - 1);
             allSaved = save(panel, dir + QStringLiteral("/virtual-robot-cell.png")) && allSaved;
             // The Status tab: the robot under local control, on its way to a position sent
             // from the panel, its joint speeds in °/s and rad/s. A slow move (10 % override,
             // set with a last move from the pendant) stays at speed over several polls.
             session.link().writeCoil(regs::kCoilDigitalOutputs, false);
             session.link().setOverride(10);
             session.sendWorldTarget({30, 30, -245}, {0, 0, 0});
             tabs->setCurrentWidget(virtualRobot.findChild<QWidget*>(QStringLiteral("statusPage")));
             deltalab::app::RobotStatusPanel* status = virtualRobot.statusPanel();
             // Sent once the robot has taken local control; taken mid-move, from the poll that
             // shows the joints at speed.
             QObject::connect(
                 &session.link(), &deltalab::link::RobotLink::coilWritten, status,
                 [&, status](int address, bool on, bool ok) {
                     if (address != regs::kCoilLocalControl || !on || !ok) {
                         return;
                     }
                     status->setLocalTargetDeg({55, 20, 40});
                     status->sendPosition();
                 },
                 Qt::QueuedConnection); // after the panel has seen the answer
             QObject::connect(&session.link(), &deltalab::link::RobotLink::feedbackReceived, status,
                              [&](const deltalab::link::RobotFeedback& f) {
                                  if (!statusShot && f.localControl() &&
                                      f.speedsDegPerS.cwiseAbs().maxCoeff() > 2.0 &&
                                      std::abs(f.anglesDeg[2] - 40.0) > 4.0) {
                                      statusShot = true;
                                      allSaved =
                                          save(window.subWindowOf(&virtualRobot),
                                               dir + QStringLiteral("/virtual-robot-status.png")) &&
                                          allSaved;
                                  }
                              });
             status->setLocalControl(true);
         }},
        {3000,
         [&] {
             if (!statusShot) {
                 std::printf("FAILED virtual-robot-status.png: %s\n",
                             qPrintable(virtualRobot.statusPanel()->statusText()));
             }
             QApplication::exit(allSaved && statusShot ? 0 : 1);
         }},
    };
    int at = 0;
    for (const auto& [delay, step] : steps) {
        at += delay;
        QTimer::singleShot(at, &window, step);
    }
    return app.exec();
}
