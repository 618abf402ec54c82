/// The Virtual robot panel on the offscreen platform: against the embedded robot it reads the
/// sim's default parameters, a Kp typed into the PID tab and applied changes joint 1's step
/// response as the feedback angles show it, a value the robot refuses stays red with the reason,
/// the embedded robot's model faults can be set from the Faults tab; against the independent
/// pymodbus peer (original block, or registers that are not ours) it says it is unavailable.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>

#include <deltalab/app/control_window.h>
#include <deltalab/app/robot_session.h>
#include <deltalab/app/robot_status_panel.h>
#include <deltalab/app/virtual_robot_window.h>
#include <deltalab/sim/robot_parameters.h>

#include "app_test_support.h"
#include "peer_process.h"
#include "qt_gtest.h"

namespace deltalab::app {
namespace {

namespace regs = core::regs;
using Availability = VirtualRobotWindow::Availability;

/// Types `value` into the spin box as a user would: select the number, type, Enter.
void type(QDoubleSpinBox* spin, double value) {
    ASSERT_NE(spin, nullptr);
    spin->setFocus();
    spin->selectAll();
    QLocale locale = spin->locale();
    locale.setNumberOptions(QLocale::OmitGroupSeparator);
    QTest::keyClicks(spin, locale.toString(value, 'f', spin->decimals()));
    QTest::keyClick(spin, Qt::Key_Enter);
    ASSERT_DOUBLE_EQ(spin->value(), value) << spin->objectName().toStdString();
}

/// Clicks Apply and waits for the writes and the read after them.
void applyAndWait(VirtualRobotWindow& w) {
    QSignalSpy finished(&w, &VirtualRobotWindow::applyFinished);
    QSignalSpy read(&w, &VirtualRobotWindow::parametersRead);
    auto* apply = w.findChild<QPushButton*>(QStringLiteral("applyButton"));
    ASSERT_NE(apply, nullptr);
    ASSERT_TRUE(apply->isEnabled());
    QTest::mouseClick(apply, Qt::LeftButton);
    ASSERT_EVENTUALLY(finished.count() == 1 && read.count() >= 1 && !w.isBusy(), 5000);
}

/// Joint 1's answer to a 20° step from rest at 0°, from the feedback the link polls.
struct StepResponse {
    double overshootDeg = 0; ///< peak beyond the target [deg]
    double riseMs = -1;      ///< send → first sample at 90 % of the step [ms]
    double settleMs = -1;    ///< send → last sample outside ±0.5° [ms]
    int samples = 0;
};

constexpr double kStepDeg = 20.0;

void measureStep(RobotSession& session, StepResponse* out) {
    link::RobotLink& robotLink = session.link();
    QSignalSpy reached(&robotLink, &link::RobotLink::positionReached);
    ASSERT_TRUE(session.sendJointTarget({0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}).ok());
    ASSERT_EVENTUALLY(reached.count() >= 1, 10000);

    std::vector<std::pair<double, double>> samples; // [ms since send], θ1 [deg]
    QElapsedTimer clock;
    const QMetaObject::Connection c = QObject::connect(
        &robotLink, &link::RobotLink::feedbackReceived, &robotLink,
        [&](const link::RobotFeedback& f) {
            samples.emplace_back(static_cast<double>(clock.nsecsElapsed()) * 1e-6, f.anglesDeg[0]);
        });
    reached.clear();
    clock.start();
    ASSERT_TRUE(session.sendJointTarget({kStepDeg, 0.0, 0.0}, {0.0, 0.0, 0.0}).ok());
    // Past "reached", so that a late overshoot is seen too.
    ASSERT_EVENTUALLY(reached.count() >= 1 && clock.elapsed() > 1500, 15000);
    QObject::disconnect(c);

    out->samples = static_cast<int>(samples.size());
    double peak = -1e9;
    for (const auto& [t, angle] : samples) {
        peak = std::max(peak, angle);
        if (out->riseMs < 0 && angle >= 0.9 * kStepDeg) {
            out->riseMs = t;
        }
        if (std::abs(angle - kStepDeg) > 0.5) {
            out->settleMs = t;
        }
    }
    out->overshootDeg = peak - kStepDeg;
}

class VirtualRobotWindowTest : public ::testing::Test {
protected:
    template <typename T>
    static T* child(QWidget& w, const char* name) {
        T* found = w.findChild<T*>(QString::fromLatin1(name));
        EXPECT_NE(found, nullptr) << name;
        return found;
    }

    RobotSession session;
};

TEST_F(VirtualRobotWindowTest, ReadsTheSimsDefaultParameters) {
    ASSERT_TRUE(test::connectFastEmbedded(session));
    VirtualRobotWindow w(session);
    EXPECT_EQ(w.objectName(), QStringLiteral("VirtualRobotWindow"));
    EXPECT_EQ(w.windowTitle(), QStringLiteral("Virtual robot"));
    ASSERT_EVENTUALLY(w.availability() == Availability::Available, 5000);
    EXPECT_TRUE(w.availabilityText().contains(QStringLiteral("embedded")))
        << w.availabilityText().toStdString();

    // The defaults from robot_parameters.h, as float32 registers.
    const sim::RobotParameters defaults;
    for (int k = 0; k < 3; ++k) {
        const int base = regs::kParPid + k * regs::kParPidStride;
        const sim::PidGains& g = defaults.pid[static_cast<std::size_t>(k)];
        ASSERT_NE(w.editor(base), nullptr);
        EXPECT_FLOAT_EQ(static_cast<float>(*w.robotValue(base)), static_cast<float>(g.kp));
        EXPECT_FLOAT_EQ(static_cast<float>(*w.robotValue(base + 2)), static_cast<float>(g.ki));
        EXPECT_FLOAT_EQ(static_cast<float>(*w.robotValue(base + 4)), static_cast<float>(g.kd));
        EXPECT_DOUBLE_EQ(w.editor(base)->value(), g.kp);
        EXPECT_DOUBLE_EQ(w.editor(base + 2)->value(), g.ki);
        EXPECT_DOUBLE_EQ(w.editor(base + 4)->value(), g.kd);
    }
    EXPECT_DOUBLE_EQ(w.editor(regs::motorRegister(1, regs::kParMotorKt))->value(),
                     defaults.motors[0].kt);
    EXPECT_DOUBLE_EQ(w.editor(regs::motorRegister(2, regs::kParMotorInertia))->value(),
                     defaults.motors[1].inertia);
    EXPECT_DOUBLE_EQ(w.editor(regs::motorRegister(3, regs::kParGearRatio))->value(),
                     defaults.motors[2].gearRatio);
    EXPECT_DOUBLE_EQ(w.editor(regs::kParMassPlatform)->value(), defaults.masses.platform);
    EXPECT_DOUBLE_EQ(w.editor(regs::kParAcceleration)->value(),
                     defaults.motion.accelerationDegPerS2[0]);
    EXPECT_TRUE(child<QCheckBox>(w, "par181")->isChecked());
    EXPECT_TRUE(child<QCheckBox>(w, "par180_3")->isChecked());
    // Status and Faults show the read-only registers: the time factor the test asked for.
    EXPECT_DOUBLE_EQ(*w.robotValue(regs::kParTimeFactor), 20.0);
    EXPECT_EQ(child<QLabel>(w, "par200")->text(), QStringLiteral("20 × real time"));
    EXPECT_EQ(child<QLabel>(w, "par194")->text(), QStringLiteral("none"));
    // Nothing edited: nothing to apply.
    EXPECT_EQ(w.changedCount(), 0);
    EXPECT_FALSE(child<QPushButton>(w, "applyButton")->isEnabled());
}

TEST_F(VirtualRobotWindowTest, EachMotorHasItsOwnTabAndMotorTwosVoltageReachesOnlyJointTwo) {
    ASSERT_TRUE(test::connectFastEmbedded(session));
    VirtualRobotWindow w(session);
    w.show();
    ASSERT_EVENTUALLY(w.availability() == Availability::Available, 5000);
    auto* tabs = child<QTabWidget>(w, "tabs");
    ASSERT_NE(tabs, nullptr);
    QStringList titles;
    for (int i = 0; i < tabs->count(); ++i) {
        titles << tabs->tabText(i);
    }
    for (int k = 1; k <= 3; ++k) {
        EXPECT_TRUE(titles.contains(QStringLiteral("Motor %1").arg(k)))
            << titles.join(", ").toStdString();
        // The motor's nine constants, and no other motor's.
        auto* page = w.findChild<QWidget*>(QStringLiteral("motor%1Page").arg(k));
        ASSERT_NE(page, nullptr);
        const auto spins = page->findChildren<QDoubleSpinBox*>();
        EXPECT_EQ(spins.size(), 9) << "motor " << k;
        for (const QDoubleSpinBox* spin : spins) {
            const int address = spin->objectName().mid(3).toInt();
            EXPECT_GE(address, regs::motorRegister(k, regs::kParMotorInertia));
            EXPECT_LE(address, regs::motorRegister(k, regs::kParGearRatio));
        }
        EXPECT_NE(page->findChild<QDoubleSpinBox*>(
                      QStringLiteral("par%1").arg(regs::motorRegister(k, regs::kParMotorVoltage))),
                  nullptr);
    }
    // The masses: LA1–LA3, LB1–LB3 and the platform.
    EXPECT_EQ(child<QWidget>(w, "massPage")->findChildren<QDoubleSpinBox*>().size(), 7);

    tabs->setCurrentWidget(child<QWidget>(w, "motor2Page"));
    type(w.editor(regs::motorRegister(2, regs::kParMotorVoltage)), 6.0);
    EXPECT_EQ(w.changedCount(), 1);
    applyAndWait(w);
    std::array<double, 3> volts{};
    QMetaObject::invokeMethod(
        session.embeddedServer(),
        [&] {
            const auto& motors = session.embeddedServer()->registers().model().parameters().motors;
            volts = {motors[0].voltage, motors[1].voltage, motors[2].voltage};
        },
        Qt::BlockingQueuedConnection);
    EXPECT_DOUBLE_EQ(volts[0], 10.0);
    EXPECT_DOUBLE_EQ(volts[1], 6.0);
    EXPECT_DOUBLE_EQ(volts[2], 10.0);
}

TEST_F(VirtualRobotWindowTest, KpAppliedThroughThePanelChangesTheStepResponse) {
    // Real time, so that the 20 ms polls sample the step finely.
    ASSERT_TRUE(test::connectFastEmbedded(session, 1.0));
    VirtualRobotWindow w(session);
    w.show();
    ASSERT_EVENTUALLY(w.availability() == Availability::Available, 5000);

    // A real step: joint 1's move profile as fast as the motor allows.
    type(w.editor(regs::kParDefaultSpeed), 2000.0);
    type(w.editor(regs::kParAcceleration), 100000.0);
    EXPECT_EQ(w.changedCount(), 2);
    applyAndWait(w);
    ASSERT_FLOAT_EQ(static_cast<float>(*w.robotValue(regs::kParDefaultSpeed)), 2000.0f);

    StepResponse stiff;
    measureStep(session, &stiff);
    ASSERT_FALSE(HasFatalFailure());

    w.findChild<QTabWidget*>(QStringLiteral("tabs"))
        ->setCurrentWidget(w.findChild<QWidget*>(QStringLiteral("pidPage")));
    type(w.editor(regs::kParPid), 1.0);
    applyAndWait(w);
    EXPECT_TRUE(w.statusText().startsWith(QStringLiteral("Applied 1 parameter")))
        << w.statusText().toStdString();
    // The robot holds it: a direct look into the embedded robot agrees with the panel.
    double kp = 0;
    QMetaObject::invokeMethod(
        session.embeddedServer(),
        [&] { kp = session.embeddedServer()->registers().model().parameters().pid[0].kp; },
        Qt::BlockingQueuedConnection);
    EXPECT_DOUBLE_EQ(kp, 1.0);

    StepResponse soft;
    measureStep(session, &soft);
    ASSERT_FALSE(HasFatalFailure());

    std::printf("step 0→20° of joint 1: Kp 4: overshoot %.3f° rise %.0f ms settle %.0f ms (%d "
                "samples); Kp 1: overshoot %.3f° rise %.0f ms settle %.0f ms (%d samples)\n",
                stiff.overshootDeg, stiff.riseMs, stiff.settleMs, stiff.samples, soft.overshootDeg,
                soft.riseMs, soft.settleMs, soft.samples);
    ASSERT_GE(stiff.samples, 20);
    ASSERT_GE(soft.samples, 20);
    // A lower Kp lets the integral term dominate: the arm overshoots more and settles later
    // (measured: about 1.0° and 0.6 s with Kp 4, 3.1° and 1.7 s with Kp 1). The rise is the
    // same: the drive is saturated at its voltage for most of the step either way.
    EXPECT_GT(soft.overshootDeg, stiff.overshootDeg + 1.0);
    EXPECT_GT(soft.settleMs, stiff.settleMs + 300.0);
}

TEST_F(VirtualRobotWindowTest, RefusedValueStaysRedWithTheReason) {
    ASSERT_TRUE(test::connectFastEmbedded(session));
    VirtualRobotWindow w(session);
    w.show();
    ASSERT_EVENTUALLY(w.availability() == Availability::Available, 5000);

    QDoubleSpinBox* platform = w.editor(regs::kParMassPlatform);
    type(platform, -2.0);
    type(w.editor(regs::kParMassForearms + 2), 1.5); // LB2
    applyAndWait(w);

    // The forearm is accepted, the negative mass refused: the robot kept its value.
    EXPECT_FLOAT_EQ(static_cast<float>(*w.robotValue(regs::kParMassForearms + 2)), 1.5f);
    EXPECT_FLOAT_EQ(static_cast<float>(*w.robotValue(regs::kParMassPlatform)), 1.0f);
    EXPECT_TRUE(w.statusText().contains(QStringLiteral("1 of 2 refused")))
        << w.statusText().toStdString();
    EXPECT_TRUE(w.statusText().contains(QStringLiteral("Platform: the robot refuses this value "
                                                       "(exception 03, illegal data value)")))
        << w.statusText().toStdString();
    // The refused entry stays in its field, red, the reason in its tooltip.
    EXPECT_DOUBLE_EQ(platform->value(), -2.0);
    EXPECT_TRUE(platform->styleSheet().contains(QStringLiteral("#ffc8c8")));
    EXPECT_TRUE(platform->toolTip().contains(QStringLiteral("exception 03")));
    // The robot says why too (input register 19).
    ASSERT_EVENTUALLY(session.link().lastFeedback().rejectReason ==
                          static_cast<quint16>(regs::RejectReason::BadParameter),
                      5000);

    // Revert puts the robot's value back.
    QTest::mouseClick(child<QPushButton>(w, "revertButton"), Qt::LeftButton);
    EXPECT_DOUBLE_EQ(platform->value(), 1.0);
    EXPECT_TRUE(platform->styleSheet().isEmpty());
}

TEST_F(VirtualRobotWindowTest, InstructorSetsTheEmbeddedRobotsFaults) {
    ASSERT_TRUE(test::connectFastEmbedded(session));
    VirtualRobotWindow w(session);
    w.show();
    ASSERT_EVENTUALLY(w.availability() == Availability::Available, 5000);
    EXPECT_TRUE(child<QLabel>(w, "faultsHelp")->text().contains(QStringLiteral("--stall-motor")));
    ASSERT_TRUE(child<QWidget>(w, "embeddedFaultsGroup")->isEnabled());

    child<QComboBox>(w, "instructor194")->setCurrentIndex(2);
    child<QComboBox>(w, "instructor195")->setCurrentIndex(2);
    child<QDoubleSpinBox>(w, "instructor196")->setValue(0.25);
    QSignalSpy read(&w, &VirtualRobotWindow::parametersRead);
    QTest::mouseClick(child<QPushButton>(w, "applyFaultsButton"), Qt::LeftButton);
    // Read back over Modbus: the fault registers show what the robot has now.
    ASSERT_EVENTUALLY(read.count() >= 1 && !w.isBusy(), 5000);
    EXPECT_EQ(w.statusText(), QStringLiteral("Faults of the embedded robot set."));
    EXPECT_EQ(*w.robotValue(regs::kParFaultStalledMotor), 2.0);
    EXPECT_EQ(*w.robotValue(regs::kParFaultStuckSensor), 2.0);
    EXPECT_FLOAT_EQ(static_cast<float>(*w.robotValue(regs::kParFaultEncoderNoise)), 0.25f);
    EXPECT_EQ(child<QLabel>(w, "par194")->text(), QStringLiteral("joint 2 jammed"));
    EXPECT_EQ(child<QLabel>(w, "par195")->text(), QStringLiteral("stuck on"));
    // The stuck sensor is what the robot reports now.
    ASSERT_EVENTUALLY(session.link().lastFeedback().sensor, 5000);

    // Over Modbus they stay read-only: the robot refuses a write.
    QSignalSpy written(&session.link(), &link::RobotLink::holdingRegistersWritten);
    session.link().writeHoldingRegisters(regs::kParFaultStalledMotor, {0});
    ASSERT_EVENTUALLY(written.count() == 1, 5000);
    EXPECT_FALSE(written.at(0).at(1).toBool());
    EXPECT_EQ(written.at(0).at(2).toInt(), 2);
}

/// The speed a label should show for `degPerS`, with rad/s worked out here: 2π rad a turn.
QString expectedSpeed(double degPerS) {
    const double radPerS = degPerS / 360.0 * 2.0 * std::acos(-1.0);
    return QStringLiteral("%1 °/s (%2 rad/s)").arg(degPerS, 0, 'f', 1).arg(radPerS, 0, 'f', 3);
}

/// Where a click on a check box lands on its indicator (its middle may be empty space).
QPoint indicator(const QCheckBox* box) {
    return {box->height() / 2, box->height() / 2};
}

TEST_F(VirtualRobotWindowTest, LocalControlSendsPositionAndThePendantsMovesAreRefusedAndExplained) {
    ASSERT_TRUE(test::connectFastEmbedded(session, 1.0));
    VirtualRobotWindow w(session);
    ControlWindow control(session);
    w.show();
    control.show();
    ASSERT_EVENTUALLY(w.availability() == Availability::Available, 5000);
    RobotStatusPanel* panel = w.statusPanel();
    ASSERT_NE(panel, nullptr);
    auto* box = child<QCheckBox>(w, "localControlBox");
    auto* send = child<QPushButton>(w, "sendButton");
    ASSERT_TRUE(box->isEnabled());
    EXPECT_FALSE(box->isChecked());
    EXPECT_FALSE(send->isEnabled()) << "Send position only under local control";

    QTest::mouseClick(box, Qt::LeftButton, {}, indicator(box));
    ASSERT_EVENTUALLY(box->isChecked() && send->isEnabled(), 5000);
    EXPECT_TRUE(panel->statusText().startsWith(QStringLiteral("Under local control")))
        << panel->statusText().toStdString();
    ASSERT_EVENTUALLY(session.link().lastFeedback().localControl(), 5000);

    // Send position: the robot moves, and the panel shows its joint speeds in °/s and rad/s.
    int speedsSeen = 0;
    QStringList mismatches;
    const QMetaObject::Connection c =
        QObject::connect(&session.link(), &link::RobotLink::feedbackReceived, panel,
                         [&](const link::RobotFeedback& f) {
                             if (std::abs(f.speedsDegPerS[2]) > 1.0) {
                                 ++speedsSeen;
                                 if (panel->speedText(3) != expectedSpeed(f.speedsDegPerS[2])) {
                                     mismatches << panel->speedText(3);
                                 }
                             }
                         });
    type(child<QDoubleSpinBox>(w, "theta1"), 20);
    type(child<QDoubleSpinBox>(w, "theta2"), 30);
    type(child<QDoubleSpinBox>(w, "theta3"), 40);
    QTest::mouseClick(send, Qt::LeftButton);
    ASSERT_EVENTUALLY(panel->statusText().startsWith(QStringLiteral("Sent")), 5000)
        << panel->statusText().toStdString();
    EXPECT_EQ(test::embeddedTarget(session).targetDeg, (std::array<double, 3>{20, 30, 40}));
    ASSERT_EVENTUALLY(std::abs(session.link().lastFeedback().anglesDeg[2] - 40.0) < 0.1 &&
                          session.link().lastFeedback().reached,
                      10000);
    QObject::disconnect(c);
    EXPECT_GT(speedsSeen, 3);
    EXPECT_TRUE(mismatches.isEmpty()) << mismatches.join(QStringLiteral(", ")).toStdString();
    EXPECT_EQ(panel->speedText(3), expectedSpeed(session.link().lastFeedback().speedsDegPerS[2]));

    // A target typed in the Control window is refused, and the status line says why.
    const std::uint64_t moves = test::embeddedTarget(session).acceptedMoves;
    auto* status = child<QLabel>(control, "statusLine");
    QDoubleSpinBox* alpha1 = control.spinBox(ControlWindow::Mode::Joint, 0);
    alpha1->selectAll();
    QTest::keyClicks(alpha1, QStringLiteral("10.000"));
    QTest::keyClick(alpha1, Qt::Key_Return);
    ASSERT_EVENTUALLY(status->text().contains(QStringLiteral("refused")), 5000)
        << status->text().toStdString();
    EXPECT_EQ(status->text(),
              QStringLiteral("The robot refused the target: the robot is under local control on "
                             "its panel: motion from the pendant is refused"));
    EXPECT_EQ(test::embeddedTarget(session).acceptedMoves, moves);
    EXPECT_EQ(test::embeddedTarget(session).targetDeg, (std::array<double, 3>{20, 30, 40}));

    // Local control off: the pendant moves the robot again, from where the panel left it.
    QTest::mouseClick(box, Qt::LeftButton, {}, indicator(box));
    ASSERT_EVENTUALLY(!box->isChecked() && !send->isEnabled() &&
                          !session.link().lastFeedback().localControl(),
                      5000);
    ASSERT_EVENTUALLY(session.lastTarget() == core::JointAngles(20, 30, 40) ||
                          (session.lastTarget() - core::JointAngles(20, 30, 40)).norm() < 0.1,
                      5000);
    alpha1->selectAll();
    QTest::keyClicks(alpha1, QStringLiteral("10.000"));
    QTest::keyClick(alpha1, Qt::Key_Return);
    ASSERT_EVENTUALLY(test::embeddedTarget(session).targetDeg[0] == 10.0, 5000)
        << status->text().toStdString();
    EXPECT_NEAR(test::embeddedTarget(session).targetDeg[2], 40.0, 0.1);
}

class VirtualRobotWindowPeer : public ::testing::Test {
protected:
    bool startPeer(const QStringList& extra) {
        QStringList args{test::robotPeerScript(),
                         QStringLiteral("--log"),
                         dir.filePath(QStringLiteral("writes.log")),
                         QStringLiteral("--lifetime"),
                         QStringLiteral("60"),
                         QStringLiteral("--port"),
                         QStringLiteral("0")};
        args += extra;
        if (!peer.start(QStringLiteral("/usr/bin/python3"), args)) {
            return false;
        }
        link::LinkSettings s;
        s.host = QStringLiteral("127.0.0.1");
        s.port = peer.port();
        s.pollIntervalMs = 20;
        session.connectExternal(s);
        return QTest::qWaitFor(
            [this] { return session.link().state() == link::LinkState::Connected; }, 10000);
    }

    QTemporaryDir dir;
    test::PeerProcess peer;
    RobotSession session;
};

TEST_F(VirtualRobotWindowPeer, OriginalBlockRobotIsUnavailable) {
    VirtualRobotWindow w(session);
    EXPECT_EQ(w.availability(), Availability::NotConnected);
    ASSERT_TRUE(startPeer({QStringLiteral("--original")})) << peer.log().toStdString();
    ASSERT_EVENTUALLY(w.availability() == Availability::Unavailable, 5000);
    EXPECT_TRUE(w.availabilityText().contains(QStringLiteral("original lab robot")))
        << w.availabilityText().toStdString();
    EXPECT_FALSE(w.findChild<QPushButton*>(QStringLiteral("applyButton"))->isEnabled());
}

TEST_F(VirtualRobotWindowPeer, RegistersThatAreNotOursAreUnavailable) {
    // The peer has the extension map, but its holding 100… are plain zeros.
    ASSERT_TRUE(startPeer({})) << peer.log().toStdString();
    VirtualRobotWindow w(session);
    ASSERT_EVENTUALLY(w.availability() == Availability::Unavailable, 5000);
    EXPECT_TRUE(w.availabilityText().contains(QStringLiteral("not a DeltaLab parameter block")))
        << w.availabilityText().toStdString();
    EXPECT_FALSE(w.findChild<QWidget*>(QStringLiteral("pidPage"))->isEnabled());
    // Map version 1: no local control either.
    EXPECT_FALSE(w.findChild<QCheckBox*>(QStringLiteral("localControlBox"))->isEnabled());
}

} // namespace
} // namespace deltalab::app
