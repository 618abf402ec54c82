/// The one palette and status line every window uses (app/status_line.h).

#include <QLabel>
#include <gtest/gtest.h>

#include <deltalab/app/status_line.h>

namespace {

using deltalab::app::showStatus;
using deltalab::app::Tone;
using deltalab::app::toneColor;
using deltalab::app::toneStyle;

TEST(StatusLine, EachToneHasItsOwnColourAndNormalHasNone) {
    EXPECT_TRUE(toneColor(Tone::Normal).isEmpty());
    EXPECT_TRUE(toneStyle(Tone::Normal).isEmpty());
    const QString good = toneColor(Tone::Good);
    const QString pending = toneColor(Tone::Pending);
    const QString error = toneColor(Tone::Error);
    const QString unknown = toneColor(Tone::Unknown);
    for (const QString& c : {good, pending, error, unknown}) {
        EXPECT_TRUE(c.startsWith(QLatin1Char('#'))) << c.toStdString();
    }
    EXPECT_NE(good, error);
    EXPECT_NE(pending, error);
    EXPECT_NE(unknown, error);
    EXPECT_NE(good, pending);
    EXPECT_EQ(toneStyle(Tone::Error), QStringLiteral("color: %1;").arg(error));
}

TEST(StatusLine, AnErrorIsShownRedAndTheNextMessageClearsTheColour) {
    QLabel label;
    showStatus(&label, QStringLiteral("Not saved: disk full"), true);
    EXPECT_EQ(label.text(), QStringLiteral("Not saved: disk full"));
    EXPECT_TRUE(label.styleSheet().contains(toneColor(Tone::Error)));
    showStatus(&label, QStringLiteral("Saved"), false);
    EXPECT_EQ(label.text(), QStringLiteral("Saved"));
    EXPECT_TRUE(label.styleSheet().isEmpty());
    showStatus(&label, QStringLiteral("Connected"), Tone::Good);
    EXPECT_TRUE(label.styleSheet().contains(toneColor(Tone::Good)));
}

} // namespace
