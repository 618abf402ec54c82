/// The Help menu (User guide, Examples folder, About), where the pendant finds its data
/// (DataLocations) and its translations (Translations).

#include <QAction>
#include <QCoreApplication>
#include <QDesktopServices>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QTemporaryDir>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTextDocument>
#include <QTextImageFormat>
#include <QUrl>
#include <gtest/gtest.h>

#include <deltalab/app/data_locations.h>
#include <deltalab/app/main_window.h>
#include <deltalab/app/robot_session.h>
#include <deltalab/app/translations.h>
#include <deltalab/app/user_guide_window.h>

#include "qt_gtest.h"

namespace deltalab::app {
namespace {

const QString kSourceDir = QStringLiteral(DELTALAB_SOURCE_DIR);

/// Stands in for the desktop's file manager: remembers the URLs it is asked to open.
class UrlCatcher : public QObject {
    Q_OBJECT
public:
    UrlCatcher() { QDesktopServices::setUrlHandler(QStringLiteral("file"), this, "open"); }
    ~UrlCatcher() override { QDesktopServices::unsetUrlHandler(QStringLiteral("file")); }
    QList<QUrl> opened;

public slots:
    void open(const QUrl& url) { opened << url; }
};

QAction* helpAction(MainWindow& window, const QString& text,
                    const QString& menu = QStringLiteral("Help")) {
    for (QAction* a : window.menuBar()->actions()) {
        if (a->menu() && a->text().remove(QLatin1Char('&')) == menu) {
            for (QAction* item : a->menu()->actions()) {
                if (item->text().remove(QLatin1Char('&')) == text) {
                    return item;
                }
            }
        }
    }
    return nullptr;
}

/// A prefix laid out as `cmake --install` lays it out (cmake/DeltaLabInstallLayout.cmake).
struct FakePrefix {
    QTemporaryDir dir;

    FakePrefix() {
        QDir root(dir.path());
        root.mkpath(QStringLiteral("bin"));
        root.mkpath(QStringLiteral("share/deltalab/examples"));
        root.mkpath(QStringLiteral("share/deltalab/translations"));
        root.mkpath(QStringLiteral("share/doc/deltalab"));
        QFile guide(root.filePath(QStringLiteral("share/doc/deltalab/user-guide.md")));
        guide.open(QIODevice::WriteOnly);
        guide.write("# Installed guide\n\nSee [the language](program-language.md).\n");
    }
    QString path(const QString& relative) const { return dir.filePath(relative); }
};

TEST(DataLocations, AnInstalledProgramFindsEverythingFromItsPrefix) {
    const FakePrefix prefix;
    const DataLocations data(prefix.path(QStringLiteral("bin")));
    EXPECT_EQ(data.examplesDir(), prefix.path(QStringLiteral("share/deltalab/examples")));
    EXPECT_EQ(data.userGuide(), prefix.path(QStringLiteral("share/doc/deltalab/user-guide.md")));
    EXPECT_EQ(data.translationsDir(), prefix.path(QStringLiteral("share/deltalab/translations")));
}

TEST(DataLocations, AnInstalledProgramNeverFallsBackToACheckout) {
    const QTemporaryDir empty; // a prefix with the programs and nothing else
    ASSERT_TRUE(QDir(empty.path()).mkpath(QStringLiteral("bin")));
    const DataLocations data(empty.filePath(QStringLiteral("bin")));
    EXPECT_EQ(data.examplesDir(), QString());
    EXPECT_EQ(data.userGuide(), QString());
    EXPECT_EQ(data.searched().first(), empty.filePath(QStringLiteral("share/deltalab/examples")));
    for (const QString& path : data.searched()) {
        EXPECT_FALSE(path.startsWith(kSourceDir)) << path.toStdString();
    }
}

TEST(DataLocations, AProgramOfThisBuildTreeUsesTheCheckout) {
    // This test program lives in the build tree, like build/src/app/deltalab.
    const DataLocations data = DataLocations::forApplication();
    EXPECT_EQ(data.examplesDir(), kSourceDir + QStringLiteral("/resources/programs"));
    EXPECT_EQ(data.userGuide(), kSourceDir + QStringLiteral("/docs/user-guide.md"));
    EXPECT_TRUE(QFileInfo(data.translationsDir() + QStringLiteral("/deltalab_en.qm")).isFile())
        << data.translationsDir().toStdString();
}

TEST(HelpMenu, ExamplesOpensTheFolderOfExampleProgramsAndPointLists) {
    RobotSession session;
    MainWindow window(session);
    UrlCatcher fileManager;
    QAction* examples = helpAction(window, QStringLiteral("Examples folder"));
    ASSERT_NE(examples, nullptr);
    examples->trigger();
    ASSERT_EQ(fileManager.opened.size(), 1);
    const QString dir = fileManager.opened.first().toLocalFile();
    EXPECT_TRUE(QFileInfo(dir).isDir()) << dir.toStdString();
    EXPECT_TRUE(QFileInfo::exists(dir + QStringLiteral("/square.ls")));
    EXPECT_TRUE(QFileInfo::exists(dir + QStringLiteral("/thesis_points.csv")));
}

TEST(HelpMenu, ExamplesOfAnInstalledCopyOpenItsPrefixsFolder) {
    const FakePrefix prefix;
    RobotSession session;
    MainWindow window(session, nullptr, DataLocations(prefix.path(QStringLiteral("bin"))));
    UrlCatcher fileManager;
    helpAction(window, QStringLiteral("Examples folder"))->trigger();
    ASSERT_EQ(fileManager.opened.size(), 1);
    EXPECT_EQ(fileManager.opened.first(),
              QUrl::fromLocalFile(prefix.path(QStringLiteral("share/deltalab/examples"))));
}

TEST(HelpMenu, UserGuideShowsTheGuideWithItsScreenshotsFittedToThePage) {
    RobotSession session;
    MainWindow window(session);
    QAction* guide = helpAction(window, QStringLiteral("User guide"));
    ASSERT_NE(guide, nullptr);
    EXPECT_EQ(guide->shortcut(), QKeySequence(Qt::Key_F1));
    guide->trigger();
    auto* shown = window.findChild<UserGuideWindow*>();
    ASSERT_NE(shown, nullptr);
    EXPECT_TRUE(shown->isVisible());
    QTextBrowser* browser = shown->browser();
    EXPECT_EQ(browser->source(),
              QUrl::fromLocalFile(kSourceDir + QStringLiteral("/docs/user-guide.md")));
    const QString text = browser->document()->toPlainText();
    EXPECT_TRUE(text.startsWith(QStringLiteral("DeltaLab user guide")))
        << text.left(80).toStdString();
    EXPECT_FALSE(text.contains(QStringLiteral("## "))) << "Markdown is rendered, not shown raw";
    // Every screenshot is loaded and drawn no wider than the page; the wide ones are scaled.
    int images = 0;
    int scaled = 0;
    for (QTextBlock block = browser->document()->begin(); block.isValid(); block = block.next()) {
        for (auto it = block.begin(); !it.atEnd(); ++it) {
            const QTextImageFormat image = it.fragment().charFormat().toImageFormat();
            if (!image.isValid()) {
                continue;
            }
            ++images;
            const QImage picture = browser->document()
                                       ->resource(QTextDocument::ImageResource, QUrl(image.name()))
                                       .value<QImage>();
            EXPECT_FALSE(picture.isNull()) << image.name().toStdString();
            const bool fitted = image.hasProperty(QTextFormat::ImageWidth);
            scaled += fitted ? 1 : 0;
            const double drawnWidth = fitted ? image.width() : picture.width();
            EXPECT_LE(drawnWidth, 760.0) << image.name().toStdString();
            if (fitted) {
                EXPECT_NEAR(image.height(), drawnWidth * picture.height() / picture.width(), 1.0);
            }
        }
    }
    EXPECT_GE(images, 5);
    EXPECT_GE(scaled, 1) << "main-window.png is wider than the page";
    // Triggered again, the same window comes to the front: no second copy.
    guide->trigger();
    EXPECT_EQ(window.findChildren<UserGuideWindow*>().size(), 1);
}

TEST(HelpMenu, UserGuideFollowsLinksToTheOtherPagesAsMarkdown) {
    const FakePrefix prefix;
    QFile language(prefix.path(QStringLiteral("share/doc/deltalab/program-language.md")));
    ASSERT_TRUE(language.open(QIODevice::WriteOnly));
    language.write("# The program language\n\n## Motion\n\nJ and L moves.\n");
    language.close();
    UserGuideWindow guide(prefix.path(QStringLiteral("share/doc/deltalab/user-guide.md")));
    guide.browser()->setSource(QUrl(QStringLiteral("program-language.md")));
    EXPECT_EQ(guide.browser()->document()->toPlainText(),
              QStringLiteral("The program language\nMotion\nJ and L moves."));
    guide.browser()->backward();
    EXPECT_TRUE(
        guide.browser()->document()->toPlainText().startsWith(QStringLiteral("Installed guide")));
}

TEST(HelpMenu, UserGuideOfACopyWithoutDocsSaysWhereItLooked) {
    const QTemporaryDir empty;
    ASSERT_TRUE(QDir(empty.path()).mkpath(QStringLiteral("bin")));
    RobotSession session;
    MainWindow window(session, nullptr, DataLocations(empty.filePath(QStringLiteral("bin"))));
    window.show();
    helpAction(window, QStringLiteral("User guide"))->trigger();
    EXPECT_EQ(window.findChild<UserGuideWindow*>(), nullptr);
    QMessageBox* box = nullptr;
    ASSERT_EVENTUALLY((box = window.findChild<QMessageBox*>()) != nullptr && box->isVisible(),
                      5000);
    EXPECT_TRUE(box->text().contains(QStringLiteral("not installed")));
    EXPECT_TRUE(
        box->text().contains(empty.filePath(QStringLiteral("share/doc/deltalab/user-guide.md"))))
        << box->text().toStdString();
    box->close();
}

TEST(HelpMenu, AboutShowsTheProjectVersionWithoutBlocking) {
    RobotSession session;
    MainWindow window(session);
    window.show();
    QAction* about = helpAction(window, QStringLiteral("About DeltaLab"));
    ASSERT_NE(about, nullptr);
    about->trigger(); // returns: the box is window-modal, not a nested event loop
    auto* box = window.findChild<QMessageBox*>(QStringLiteral("aboutBox"));
    ASSERT_NE(box, nullptr);
    EXPECT_EVENTUALLY(box->isVisible(), 5000);
    EXPECT_TRUE(box->text().contains(QStringLiteral("DeltaLab ") +
                                     QStringLiteral(DELTALAB_EXPECTED_VERSION)))
        << box->text().toStdString();
    box->close();
}

TEST(Translations, TheLocalesTranslationIsLoadedAndTheMenusFollowIt) {
    const QString folder = QStringLiteral(DELTALAB_TEST_TRANSLATIONS_DIR);
    {
        const Translations german(QLocale(QStringLiteral("de_AT")), folder);
        EXPECT_TRUE(german.loaded().contains(folder + QStringLiteral("/deltalab_de.qm")))
            << german.loaded().join(QLatin1Char(' ')).toStdString();
        RobotSession session;
        MainWindow window(session);
        EXPECT_NE(helpAction(window, QStringLiteral("Benutzerhandbuch"), QStringLiteral("Hilfe")),
                  nullptr);
        EXPECT_EQ(helpAction(window, QStringLiteral("User guide")), nullptr);
    }
    // Gone with the object: the next window is English again.
    EXPECT_EQ(QCoreApplication::translate("MainWindow", "&Help"), QStringLiteral("&Help"));
}

TEST(Translations, ALocaleWithoutATranslationKeepsEnglish) {
    const QString folder = QStringLiteral(DELTALAB_TEST_TRANSLATIONS_DIR);
    const Translations french(QLocale(QStringLiteral("fr_FR")), folder);
    for (const QString& file : french.loaded()) {
        EXPECT_FALSE(file.startsWith(folder)) << file.toStdString();
    }
    EXPECT_EQ(QCoreApplication::translate("MainWindow", "&Help"), QStringLiteral("&Help"));
}

} // namespace
} // namespace deltalab::app

#include "test_help_menu.moc"
