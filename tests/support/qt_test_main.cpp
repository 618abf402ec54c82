/// main() for GoogleTest suites that need a Qt event loop (QSignalSpy::wait, QTRY_*).
/// gtest_discover_tests runs the binary without the test's environment, so the offscreen
/// platform is chosen here when no display is set (docs/design.md §9).

#ifdef DELTALAB_TEST_WIDGETS
#include <QApplication>
#endif
#include <cstdlib>
#include <memory>

#include <QCoreApplication>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <gtest/gtest.h>

int main(int argc, char** argv) {
    if (!std::getenv("QT_QPA_PLATFORM") && !std::getenv("DISPLAY")) {
        setenv("QT_QPA_PLATFORM", "offscreen", 1);
    }
    ::testing::InitGoogleTest(&argc, argv);
#ifdef DELTALAB_TEST_WIDGETS
    QApplication app(argc, argv);
    // Settings and files of GUI tests go to a throw-away location, never the user's. Settings
    // get a folder of this process's own: ctest -j2 runs two test processes at once, and one
    // starting must not wipe or overwrite the settings another is between saving and reading.
    QStandardPaths::setTestModeEnabled(true);
    QApplication::setOrganizationName(QStringLiteral("DeltaLabTests"));
    QApplication::setApplicationName(QStringLiteral("DeltaLabTests"));
    const QTemporaryDir settingsDir;
    if (!settingsDir.isValid()) {
        return 1;
    }
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settingsDir.path());
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settingsDir.path());
#else
    QCoreApplication app(argc, argv);
#endif
    return RUN_ALL_TESTS();
}
