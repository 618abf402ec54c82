/// The controls whose meaning or unit is not on them explain themselves in a tooltip, and the
/// tooltip names the unit or the register behind the control.

#include <memory>

#include <QFormLayout>
#include <QLabel>
#include <gtest/gtest.h>

#include <deltalab/app/communication_window.h>
#include <deltalab/app/io_window.h>
#include <deltalab/app/monitor_window.h>
#include <deltalab/app/robot_session.h>

namespace deltalab::app {
namespace {

struct TipCase {
    const char* window; ///< "communication", "io" or "monitor"
    const char* widget; ///< objectName
    const char* says;   ///< a piece of its tooltip
};

void PrintTo(const TipCase& c, std::ostream* os) {
    *os << c.window << '/' << c.widget;
}

class Tooltips : public ::testing::TestWithParam<TipCase> {
protected:
    std::unique_ptr<QWidget> make(const std::string& name) {
        if (name == "communication") {
            return std::make_unique<CommunicationWindow>(session);
        }
        if (name == "io") {
            return std::make_unique<IoWindow>(session);
        }
        return std::make_unique<MonitorWindow>(session);
    }
    RobotSession session;
};

TEST_P(Tooltips, SayWhatTheControlMeansAndItsUnit) {
    const TipCase& c = GetParam();
    const std::unique_ptr<QWidget> window = make(c.window);
    const QWidget* w = window->findChild<QWidget*>(QString::fromLatin1(c.widget));
    ASSERT_NE(w, nullptr) << c.widget;
    EXPECT_TRUE(w->toolTip().contains(QString::fromUtf8(c.says))) << w->toolTip().toStdString();
}

INSTANTIATE_TEST_SUITE_P(
    Controls, Tooltips,
    ::testing::Values(TipCase{"communication", "hostEdit", "IP address"},
                      TipCase{"communication", "portSpin", "TCP port"},
                      TipCase{"communication", "unitSpin", "unit id"},
                      TipCase{"communication", "pollSpin", "[ms]"},
                      TipCase{"communication", "timeoutSpin", "[ms]"},
                      TipCase{"communication", "orderCombo", "two 16-bit registers"},
                      TipCase{"communication", "embeddedRadio", "no server is needed"},
                      TipCase{"io", "roGroup", "coils 0 and 3–9"},
                      TipCase{"io", "doGroup", "coils 16–31"},
                      TipCase{"io", "diGroup", "discrete inputs 0–15"},
                      TipCase{"io", "movingLamp", "input register 18"},
                      TipCase{"monitor", "windowCombo", "[s]"},
                      TipCase{"monitor", "readoutLabel", "[°/s]"}));

/// A student points at the words: each Communication label shows its field's tooltip.
TEST(TooltipsOfLabels, CommunicationLabelsExplainTheirFields) {
    RobotSession session;
    CommunicationWindow window(session);
    int rows = 0;
    for (const char* name : {"form", "timingForm"}) {
        auto* form = window.findChild<QFormLayout*>(QString::fromLatin1(name));
        ASSERT_NE(form, nullptr) << name;
        for (int row = 0; row < form->rowCount(); ++row, ++rows) {
            const QWidget* label = form->itemAt(row, QFormLayout::LabelRole)->widget();
            const QWidget* field = form->itemAt(row, QFormLayout::FieldRole)->widget();
            EXPECT_FALSE(field->toolTip().isEmpty()) << field->objectName().toStdString();
            EXPECT_EQ(label->toolTip(), field->toolTip()) << label->objectName().toStdString();
        }
    }
    EXPECT_EQ(rows, 6);
}

} // namespace
} // namespace deltalab::app
