/// CommunicationWindow: validation, and connecting to a deltasim the test starts.

#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSpinBox>
#include <QTcpServer>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>

#include <deltalab/app/communication_window.h>
#include <deltalab/app/robot_session.h>

#include "peer_process.h"
#include "qt_gtest.h"

namespace deltalab::app {
namespace {

class CommunicationWindowTest : public ::testing::Test {
protected:
    template <typename T>
    T* child(const char* name) {
        return window.findChild<T*>(QString::fromLatin1(name));
    }

    /// Each test starts from no saved settings (a test binary run whole shares them).
    struct NoSavedSettings {
        NoSavedSettings() { QSettings().clear(); }
    } noSavedSettings;
    /// A deltasim on a free loopback port, every target reached at once.
    static bool startDeltasim(test::PeerProcess& deltasim) {
        return deltasim.start(
            QStringLiteral(DELTASIM_BINARY),
            {QStringLiteral("--port"), QStringLiteral("0"), QStringLiteral("--instant")});
    }
    /// The form set for an external robot on 127.0.0.1:`port`.
    void fillInExternal(int port) {
        child<QRadioButton>("externalRadio")->setChecked(true);
        child<QLineEdit>("hostEdit")->setText(QStringLiteral("127.0.0.1"));
        child<QSpinBox>("portSpin")->setValue(port);
    }

    RobotSession session;
    CommunicationWindow window{session};
};

TEST_F(CommunicationWindowTest, BadAddressIsRefusedWithAMessage) {
    window.show();
    child<QRadioButton>("externalRadio")->setChecked(true);
    child<QLineEdit>("hostEdit")->setText(QStringLiteral("300.1.2.3"));
    QTest::mouseClick(child<QPushButton>("connectButton"), Qt::LeftButton);
    EXPECT_TRUE(child<QLabel>("errorLabel")->text().contains(QStringLiteral("300.1.2.3")));
    EXPECT_EQ(session.link().state(), link::LinkState::Disconnected);
    child<QLineEdit>("hostEdit")->setText(QStringLiteral("robot.local"));
    EXPECT_FALSE(window.connectRobot());
}

TEST_F(CommunicationWindowTest, HostAndPortFieldsOnlyForAnExternalRobot) {
    child<QRadioButton>("embeddedRadio")->setChecked(true);
    EXPECT_FALSE(child<QLineEdit>("hostEdit")->isEnabled());
    child<QRadioButton>("externalRadio")->setChecked(true);
    EXPECT_TRUE(child<QLineEdit>("hostEdit")->isEnabled());
    EXPECT_EQ(child<QComboBox>("orderCombo")->count(), 4);
}

TEST_F(CommunicationWindowTest, ConnectsToADeltasimStartedByTheTest) {
    test::PeerProcess deltasim;
    ASSERT_TRUE(startDeltasim(deltasim)) << deltasim.log().toStdString();
    window.show();
    fillInExternal(deltasim.port());
    QTest::mouseClick(child<QPushButton>("connectButton"), Qt::LeftButton);
    ASSERT_EVENTUALLY((session.link().state()) == (link::LinkState::Connected), 10000);
    EXPECT_EQ(session.link().mapSupport(), link::MapSupport::Extended);
    ASSERT_EVENTUALLY(child<QLabel>("stateLabel")->text().startsWith(QStringLiteral("Connected")),
                      5000);
    EXPECT_TRUE(child<QLabel>("mapLabel")->text().contains(QStringLiteral("DeltaLab")));
    EXPECT_FALSE(session.usingEmbedded());
    QTest::mouseClick(child<QPushButton>("disconnectButton"), Qt::LeftButton);
    ASSERT_EVENTUALLY((session.link().state()) == (link::LinkState::Disconnected), 5000);
}

TEST_F(CommunicationWindowTest, EmbeddedRobotConnectsOnItsOwnFreePort) {
    window.show();
    child<QRadioButton>("embeddedRadio")->setChecked(true);
    QTest::mouseClick(child<QPushButton>("connectButton"), Qt::LeftButton);
    ASSERT_EVENTUALLY((session.link().state()) == (link::LinkState::Connected), 10000);
    EXPECT_TRUE(session.usingEmbedded());
    EXPECT_NE(session.embeddedPort(), 0);
    EXPECT_EQ(session.link().settings().port, session.embeddedPort());
}

TEST_F(CommunicationWindowTest, AnIpv6AddressInBracketsConnects) {
    {
        QTcpServer probe;
        if (!probe.listen(QHostAddress::LocalHostIPv6, 0)) {
            GTEST_SKIP() << "no ::1 on this machine";
        }
    }
    test::PeerProcess deltasim;
    ASSERT_TRUE(
        deltasim.start(QStringLiteral(DELTASIM_BINARY),
                       {QStringLiteral("--bind"), QStringLiteral("::1"), QStringLiteral("--port"),
                        QStringLiteral("0"), QStringLiteral("--instant")}))
        << deltasim.log().toStdString();
    window.show();
    child<QRadioButton>("externalRadio")->setChecked(true);
    child<QLineEdit>("hostEdit")->setText(QStringLiteral("[::1]"));
    child<QSpinBox>("portSpin")->setValue(deltasim.port());
    QTest::mouseClick(child<QPushButton>("connectButton"), Qt::LeftButton);
    ASSERT_EVENTUALLY((session.link().state()) == (link::LinkState::Connected), 10000);
    EXPECT_EQ(session.link().mapSupport(), link::MapSupport::Extended);
}

TEST_F(CommunicationWindowTest, AServerWithoutTheMapVersionIsShownAsTheOriginalBlock) {
    QTemporaryDir dir;
    test::PeerProcess peer;
    ASSERT_TRUE(peer.start(QStringLiteral("/usr/bin/python3"),
                           {test::robotPeerScript(), QStringLiteral("--no-map-version"),
                            QStringLiteral("--log"), dir.filePath(QStringLiteral("w.log")),
                            QStringLiteral("--lifetime"), QStringLiteral("60")}))
        << peer.log().toStdString();
    window.show();
    fillInExternal(peer.port());
    QTest::mouseClick(child<QPushButton>("connectButton"), Qt::LeftButton);
    ASSERT_EVENTUALLY((session.link().state()) == (link::LinkState::Connected), 10000);
    EXPECT_EQ(session.link().mapSupport(), link::MapSupport::Original);
    ASSERT_EVENTUALLY(
        child<QLabel>("stateLabel")
            ->text()
            .contains(QStringLiteral("original register block (input register 21 holds 0")),
        5000);
    EXPECT_TRUE(child<QLabel>("mapLabel")->text().contains(QStringLiteral("original block")));
}

TEST_F(CommunicationWindowTest, AUnitTheRobotDoesNotServeIsTheLastError) {
    test::PeerProcess deltasim;
    ASSERT_TRUE(startDeltasim(deltasim)) << deltasim.log().toStdString();
    window.show();
    fillInExternal(deltasim.port());
    child<QSpinBox>("unitSpin")->setValue(7);
    QTest::mouseClick(child<QPushButton>("connectButton"), Qt::LeftButton);
    ASSERT_EVENTUALLY(
        child<QLabel>("errorLabel")
            ->text()
            .contains(QStringLiteral("unit 7 does not answer (exception 0B, gateway target failed"),
                      Qt::CaseInsensitive),
        10000);
    EXPECT_NE(session.link().state(), link::LinkState::Connected);
}

TEST_F(CommunicationWindowTest, AWrongWordOrderIsShownAsSuchAndNeverConnects) {
    // deltasim serves ABCD; BADC garbles its dimensions as the pendant reads them.
    test::PeerProcess deltasim;
    ASSERT_TRUE(startDeltasim(deltasim)) << deltasim.log().toStdString();
    window.show();
    fillInExternal(deltasim.port());
    auto* order = child<QComboBox>("orderCombo");
    order->setCurrentIndex(order->findText(QStringLiteral("BADC"), Qt::MatchStartsWith));
    ASSERT_GE(order->currentIndex(), 0);
    QTest::mouseClick(child<QPushButton>("connectButton"), Qt::LeftButton);
    ASSERT_EVENTUALLY(session.link().state() == link::LinkState::Error, 10000);
    ASSERT_EVENTUALLY(
        child<QLabel>("stateLabel")->text().contains(QStringLiteral("wrong float word order?")) ||
            child<QLabel>("errorLabel")->text().contains(QStringLiteral("wrong float word order?")),
        5000);
}

TEST_F(CommunicationWindowTest, NamesTheRobotItTalksToAndConnectsAgainWithoutDisconnecting) {
    test::PeerProcess deltasim;
    ASSERT_TRUE(startDeltasim(deltasim)) << deltasim.log().toStdString();
    window.show();
    child<QRadioButton>("embeddedRadio")->setChecked(true);
    QTest::mouseClick(child<QPushButton>("connectButton"), Qt::LeftButton);
    ASSERT_EVENTUALLY(session.link().state() == link::LinkState::Connected, 10000);
    const QString embedded =
        QStringLiteral("Connected to the embedded virtual robot on 127.0.0.1:%1")
            .arg(session.embeddedPort());
    ASSERT_EVENTUALLY(child<QLabel>("stateLabel")->text().startsWith(embedded), 5000);
    // Straight to the external robot: Connect stays usable while connected.
    fillInExternal(deltasim.port());
    ASSERT_TRUE(child<QPushButton>("connectButton")->isEnabled());
    QTest::mouseClick(child<QPushButton>("connectButton"), Qt::LeftButton);
    const QString external =
        QStringLiteral("Connected to the robot at 127.0.0.1:%1").arg(deltasim.port());
    ASSERT_EVENTUALLY(child<QLabel>("stateLabel")->text().startsWith(external), 10000);
    EXPECT_EQ(session.link().settings().port, deltasim.port());
    // Nothing failed: the attempts' addresses are no error.
    EXPECT_EQ(child<QLabel>("errorLabel")->text(), QString());
}

TEST_F(CommunicationWindowTest, TheLastErrorIsASentenceNamingTheRobotAndTheTime) {
    // A port nobody listens on: take a free one and close it.
    quint16 port = 0;
    {
        QTcpServer probe;
        ASSERT_TRUE(probe.listen(QHostAddress::LocalHost, 0));
        port = probe.serverPort();
    }
    window.show();
    fillInExternal(port);
    QTest::mouseClick(child<QPushButton>("connectButton"), Qt::LeftButton);
    const QRegularExpression sentence(
        QStringLiteral("^[A-Z].* — the robot at 127\\.0\\.0\\.1:%1, at \\d\\d:\\d\\d:\\d\\d\\.$")
            .arg(port));
    const bool shown = QTest::qWaitFor(
        [&] { return sentence.match(child<QLabel>("errorLabel")->text()).hasMatch(); }, 10000);
    EXPECT_TRUE(shown) << child<QLabel>("errorLabel")->text().toStdString() << " / "
                       << child<QLabel>("stateLabel")->text().toStdString();
    EXPECT_FALSE(child<QLabel>("errorLabel")->text().contains(QStringLiteral(".;")));
}

} // namespace
} // namespace deltalab::app
