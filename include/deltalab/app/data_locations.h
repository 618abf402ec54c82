#pragma once

/// DataLocations: where the pendant finds the files installed beside it — the example programs
/// and point lists (Help → Examples), the user guide (Help → User guide) and the translations.
/// An installed program looks relative to its own folder (<prefix>/bin → <prefix>/share/…, the
/// layout of cmake/DeltaLabInstallLayout.cmake), so any prefix works; a program run from the
/// build tree it was built in falls back to the checkout (resources/programs, docs/) and the
/// build tree's translations. A value; any thread.

#include <QString>
#include <QStringList>

namespace deltalab::app {

class DataLocations {
public:
    /// For the running program (QCoreApplication::applicationDirPath()).
    static DataLocations forApplication();
    /// For a program in the folder `programDir`, e.g. /usr/bin or build/src/app.
    explicit DataLocations(const QString& programDir);

    /// The folder of the example programs (.ls) and point lists (.csv); empty when none exists.
    const QString& examplesDir() const { return m_examplesDir; }
    /// The user guide (user-guide.md, with its screenshots/ beside it); empty when none exists.
    const QString& userGuide() const { return m_userGuide; }
    /// The folder of the pendant's translations (deltalab_<language>.qm); empty when none exists.
    const QString& translationsDir() const { return m_translationsDir; }
    /// Every path looked at, in order: what to tell a user when something is missing.
    const QStringList& searched() const { return m_searched; }

private:
    QString m_examplesDir;
    QString m_userGuide;
    QString m_translationsDir;
    QStringList m_searched;
};

} // namespace deltalab::app
