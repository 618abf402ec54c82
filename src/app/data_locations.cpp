#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

#include <deltalab/app/data_locations.h>
#include <deltalab/install_dirs.h>

namespace deltalab::app {

namespace {

/// Whether `dir` is `root` or inside it (both resolved through symbolic links).
bool isInside(const QString& dir, const QString& root) {
    const QString d = QFileInfo(dir).canonicalFilePath();
    const QString r = QFileInfo(root).canonicalFilePath();
    return !d.isEmpty() && !r.isEmpty() && (d == r || d.startsWith(r + QLatin1Char('/')));
}

} // namespace

DataLocations DataLocations::forApplication() {
    return DataLocations(QCoreApplication::applicationDirPath());
}

DataLocations::DataLocations(const QString& programDir) {
    const QDir bin(programDir);
    const bool inBuildTree = isInside(programDir, QString::fromUtf8(install::kBuildDir));
    // The installed place first; the checkout only for a program of this build tree, so an
    // installed copy never reads a checkout that happens to be on the same machine.
    auto find = [&](const QString& installed, const QString& checkout, bool isFolder) {
        QStringList candidates{QDir::cleanPath(bin.absoluteFilePath(installed))};
        if (inBuildTree) {
            candidates << checkout;
        }
        for (const QString& path : candidates) {
            m_searched << path;
            const QFileInfo info(path);
            if (isFolder ? info.isDir() : info.isFile()) {
                return path;
            }
        }
        return QString();
    };
    const QString doc = QString::fromUtf8(install::kBinToDoc);
    m_examplesDir = find(QString::fromUtf8(install::kBinToExamples),
                         QString::fromUtf8(install::kSourceExamples), true);
    m_userGuide =
        find(doc + QStringLiteral("/user-guide.md"),
             QString::fromUtf8(install::kSourceDoc) + QStringLiteral("/user-guide.md"), false);
    m_translationsDir = find(QString::fromUtf8(install::kBinToTranslations),
                             QString::fromUtf8(install::kBuildTranslations), true);
}

} // namespace deltalab::app
