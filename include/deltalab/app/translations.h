#pragma once

/// Translations: installs the pendant's translation for a locale (deltalab_<language>.qm from a
/// folder, see DataLocations::translationsDir) and Qt's own (qtbase_<language>.qm, for the
/// standard dialogs' buttons) into the application, and removes them again when destroyed.
/// A course adds its language by dropping a .qm made from translations/deltalab_en.ts into the
/// folder (translations/README.md). Create it after the QCoreApplication, before any window;
/// GUI thread.

#include <memory>
#include <vector>

#include <QLocale>
#include <QString>
#include <QStringList>

class QTranslator;

namespace deltalab::app {

class Translations {
public:
    Translations(const QLocale& locale, const QString& folder);
    ~Translations();
    Translations(const Translations&) = delete;
    Translations& operator=(const Translations&) = delete;

    /// The .qm files installed, in the order they were found.
    const QStringList& loaded() const { return m_loaded; }

private:
    std::vector<std::unique_ptr<QTranslator>> m_translators;
    QStringList m_loaded;
};

} // namespace deltalab::app
