/// The installed tree (the fixture Install.IntoScratchPrefix ran `cmake --install --prefix`
/// into DELTALAB_TEST_PREFIX): the installed programs run from there, the pendant finds its
/// examples and guide from the prefix, and the desktop entry, AppStream metadata, systemd unit
/// and man pages pass the validators packagers use.

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>

#include "program_run.h"
#include "qt_gtest.h"

namespace deltalab::test {
namespace {

const QString kPrefix = QStringLiteral(DELTALAB_TEST_PREFIX);
const QString kVersion = QStringLiteral(DELTALAB_EXPECTED_VERSION);
const QString kAppId = QStringLiteral(DELTALAB_APP_ID);

QString installed(const QString& relative) {
    return kPrefix + QLatin1Char('/') + relative;
}

/// The environment of a machine without any display.
QProcessEnvironment withoutDisplay() {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove(QStringLiteral("DISPLAY"));
    env.remove(QStringLiteral("WAYLAND_DISPLAY"));
    env.remove(QStringLiteral("QT_QPA_PLATFORM"));
    return env;
}

/// A validator from Debian's packages (scripts/deps.sh installs them).
QString tool(const QString& name) {
    const QString path = QStandardPaths::findExecutable(name);
    EXPECT_FALSE(path.isEmpty()) << name.toStdString() << " is not installed (scripts/deps.sh)";
    return path;
}

TEST(Installed, DeltactlComputesForwardKinematicsAsTyped) {
    const CommandRun run = runProgram(
        installed(QStringLiteral("bin/deltactl")),
        {QStringLiteral("fk"), QStringLiteral("38"), QStringLiteral("-19"), QStringLiteral("64")});
    EXPECT_EQ(run.code, 0) << run.err.toStdString();
    EXPECT_EQ(run.out, QStringLiteral("87.727 9.232 -156.287\n"));
}

TEST(Installed, EveryProgramPrintsTheProjectVersionWithoutADisplay) {
    for (const QString& program :
         {QStringLiteral("deltalab"), QStringLiteral("deltasim"), QStringLiteral("deltactl")}) {
        const CommandRun run = runProgram(installed(QStringLiteral("bin/") + program),
                                          {QStringLiteral("--version")}, 30000, withoutDisplay());
        EXPECT_EQ(run.code, 0) << program.toStdString() << ": " << run.err.toStdString();
        EXPECT_EQ(run.out, program + QLatin1Char(' ') + kVersion + QLatin1Char('\n'));
    }
}

TEST(Installed, PendantHelpWorksWithoutADisplay) {
    const CommandRun run = runProgram(installed(QStringLiteral("bin/deltalab")),
                                      {QStringLiteral("--help")}, 30000, withoutDisplay());
    EXPECT_EQ(run.code, 0) << run.err.toStdString();
    EXPECT_TRUE(run.out.startsWith(
        QStringLiteral("Usage: deltalab [--host H [--port P] | --embedded] [--classroom ROSTER] "
                       "[--print-ready]\n")))
        << run.out.toStdString();
    for (const char* option : {"--host <H>", "--port <P>", "--embedded", "--print-ready"}) {
        EXPECT_TRUE(run.out.contains(QLatin1String(option))) << option;
    }
}

TEST(Installed, PendantStartsOffscreenAndFindsItsExamplesAndGuideFromThePrefix) {
    const QTemporaryDir home; // the pendant saves its layout on exit: not in the user's settings
    ASSERT_TRUE(home.isValid());
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    env.insert(QStringLiteral("HOME"), home.path());
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), home.path() + QStringLiteral("/config"));
    QProcess pendant;
    pendant.setProcessEnvironment(env);
    pendant.start(installed(QStringLiteral("bin/deltalab")), {QStringLiteral("--print-ready")});
    QString out;
    const bool ready = QTest::qWaitFor(
        [&] {
            out += QString::fromUtf8(pendant.readAllStandardOutput());
            return out.contains(QStringLiteral("deltalab ready\n")) ||
                   pendant.state() == QProcess::NotRunning;
        },
        60000);
    pendant.kill();
    pendant.waitForFinished(5000);
    ASSERT_TRUE(ready && out.contains(QStringLiteral("deltalab ready\n")))
        << out.toStdString() << QString::fromUtf8(pendant.readAllStandardError()).toStdString();
    const QString examples = installed(QStringLiteral("share/deltalab/examples"));
    EXPECT_TRUE(out.contains(QStringLiteral("deltalab examples ") + examples + QLatin1Char('\n')))
        << out.toStdString();
    EXPECT_TRUE(out.contains(QStringLiteral("deltalab user guide ") +
                             installed(QStringLiteral("share/doc/deltalab/user-guide.md\n"))))
        << out.toStdString();
    EXPECT_TRUE(QFileInfo::exists(examples + QStringLiteral("/square.ls")));
    EXPECT_TRUE(QFileInfo::exists(examples + QStringLiteral("/thesis_points.csv")));
}

TEST(Installed, ExamplesPassTheProgramCheck) {
    const QString examples = installed(QStringLiteral("share/deltalab/examples/"));
    const CommandRun run =
        runProgram(installed(QStringLiteral("bin/deltactl")),
                   {QStringLiteral("check"), examples + QStringLiteral("thesis_example.ls"),
                    QStringLiteral("--points"), examples + QStringLiteral("thesis_points.csv")});
    EXPECT_EQ(run.code, 0) << run.err.toStdString();
    EXPECT_TRUE(run.out.endsWith(QStringLiteral("thesis_example.ls: ok\n")))
        << run.out.toStdString();
}

TEST(Installed, DocsIconsAndTranslationsAreInPlace) {
    for (const QString& relative :
         {QStringLiteral("share/doc/deltalab/user-guide.md"),
          QStringLiteral("share/doc/deltalab/register-map.md"),
          QStringLiteral("share/doc/deltalab/program-language.md"),
          QStringLiteral("share/doc/deltalab/screenshots/main-window.png"),
          QStringLiteral("share/doc/deltalab/copyright"),
          QStringLiteral("share/doc/deltalab/changelog.gz"),
          QStringLiteral("share/deltalab/translations/deltalab_en.qm"),
          QStringLiteral("share/icons/hicolor/scalable/apps/") + kAppId + QStringLiteral(".svg"),
          QStringLiteral("share/icons/hicolor/48x48/apps/") + kAppId + QStringLiteral(".png"),
          QStringLiteral("share/icons/hicolor/256x256/apps/") + kAppId + QStringLiteral(".png")}) {
        EXPECT_TRUE(QFileInfo(installed(relative)).isFile()) << relative.toStdString();
    }
}

TEST(Installed, DesktopEntryPassesDesktopFileValidate) {
    const QString entry =
        installed(QStringLiteral("share/applications/") + kAppId + QStringLiteral(".desktop"));
    const CommandRun run = runProgram(tool(QStringLiteral("desktop-file-validate")), {entry});
    EXPECT_EQ(run.code, 0) << run.out.toStdString() << run.err.toStdString();
    EXPECT_EQ(run.out + run.err, QString()); // not even a hint
}

TEST(Installed, MetainfoPassesAppstreamValidate) {
    const QString metainfo =
        installed(QStringLiteral("share/metainfo/") + kAppId + QStringLiteral(".metainfo.xml"));
    const CommandRun run =
        runProgram(tool(QStringLiteral("appstreamcli")),
                   {QStringLiteral("validate"), QStringLiteral("--no-net"), metainfo});
    EXPECT_EQ(run.code, 0) << run.out.toStdString() << run.err.toStdString();
    QFile file(metainfo);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    EXPECT_TRUE(file.readAll().contains("<release version=\"" + kVersion.toUtf8() + "\""));
}

/// The unit's ExecStart command line, split at spaces (it has no quoting).
QStringList execStart(const QString& unit) {
    QFile file(unit);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) {
        return {};
    }
    const QRegularExpression line(QStringLiteral("^ExecStart=(.*)$"),
                                  QRegularExpression::MultilineOption);
    return line.match(QString::fromUtf8(file.readAll()))
        .captured(1)
        .split(QLatin1Char(' '), Qt::SkipEmptyParts);
}

TEST(Installed, ServiceStartsThePrefixsDeltasimWithThePrefixsConfiguration) {
    const QStringList command =
        execStart(installed(QStringLiteral("lib/systemd/system/deltasim.service")));
    EXPECT_EQ(command,
              (QStringList{installed(QStringLiteral("bin/deltasim")), QStringLiteral("--config"),
                           installed(QStringLiteral("etc/deltalab/deltasim.json"))}));
}

TEST(Installed, ServicePassesSystemdAnalyzeVerify) {
    // With the installed man pages on MANPATH, verify also finds Documentation=man:deltasim(1).
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("MANPATH"),
               installed(QStringLiteral("share/man")) + QLatin1Char(':'));
    QStringList args{QStringLiteral("verify")};
    if (!DELTALAB_MAN_PAGES) {
        args << QStringLiteral("--man=no");
    }
    args << installed(QStringLiteral("lib/systemd/system/deltasim.service"));
    const CommandRun run = runProgram(tool(QStringLiteral("systemd-analyze")), args, 60000, env);
    EXPECT_EQ(run.code, 0) << run.out.toStdString() << run.err.toStdString();
    EXPECT_EQ(run.out + run.err, QString());
}

TEST(Installed, ServiceCommandServesTheShippedLabOfThirtyRobots) {
    // The unit's own command line, on free loopback ports instead of the lab's: the shipped
    // configuration is accepted and every robot of it listens, each with its observer port.
    const QStringList command =
        execStart(installed(QStringLiteral("lib/systemd/system/deltasim.service")));
    ASSERT_EQ(command.size(), 3);
    QProcess lab;
    lab.start(command.first(),
              command.mid(1) + QStringList{QStringLiteral("--bind"), QStringLiteral("127.0.0.1"),
                                           QStringLiteral("--port"), QStringLiteral("0"),
                                           QStringLiteral("--observer-port"), QStringLiteral("0")});
    QString out;
    const bool listening = QTest::qWaitFor(
        [&] {
            out += QString::fromUtf8(lab.readAllStandardOutput());
            return out.count(QStringLiteral("deltasim observer on 127.0.0.1:")) == 30 ||
                   lab.state() == QProcess::NotRunning;
        },
        60000);
    lab.terminate();
    lab.waitForFinished(10000);
    EXPECT_TRUE(listening);
    EXPECT_EQ(out.count(QStringLiteral("deltasim listening on 127.0.0.1:")), 30)
        << out.toStdString() << QString::fromUtf8(lab.readAllStandardError()).toStdString();
    EXPECT_EQ(lab.exitStatus(), QProcess::NormalExit);
    EXPECT_EQ(lab.exitCode(), 0);
}

TEST(Installed, ManPagesNameEachProgram) {
    if (!DELTALAB_MAN_PAGES) {
        GTEST_SKIP() << "this build makes no man pages (sanitizer or fuzzer build, or no help2man)";
    }
    const QList<std::pair<QString, QString>> pages = {
        {QStringLiteral("deltalab"), QStringLiteral("teaching pendant for a delta robot")},
        {QStringLiteral("deltasim"), QStringLiteral("virtual delta robot and lab server")},
        {QStringLiteral("deltactl"), QStringLiteral("delta robot kinematics")}};
    for (const auto& [program, what] : pages) {
        const QString page =
            installed(QStringLiteral("share/man/man1/") + program + QStringLiteral(".1.gz"));
        const CommandRun run = runProgram(QStringLiteral("gzip"), {QStringLiteral("-dc"), page});
        ASSERT_EQ(run.code, 0) << page.toStdString() << run.err.toStdString();
        EXPECT_TRUE(run.out.contains(QStringLiteral(".SH NAME\n") + program +
                                     QStringLiteral(" \\- ") + what))
            << program.toStdString();
        EXPECT_TRUE(run.out.contains(program + QLatin1Char(' ') + kVersion))
            << program.toStdString();
    }
}

} // namespace
} // namespace deltalab::test
