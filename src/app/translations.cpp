#include <QCoreApplication>
#include <QLibraryInfo>
#include <QTranslator>

#include <deltalab/app/translations.h>

namespace deltalab::app {

Translations::Translations(const QLocale& locale, const QString& folder) {
    auto install = [&](const QString& name, const QString& dir) {
        if (dir.isEmpty()) {
            return;
        }
        auto translator = std::make_unique<QTranslator>();
        // Tries the locale's UI languages in order (de_AT → de_AT, de), as Qt documents.
        if (translator->load(locale, name, QStringLiteral("_"), dir) &&
            QCoreApplication::installTranslator(translator.get())) {
            m_loaded << translator->filePath();
            m_translators.push_back(std::move(translator));
        }
    };
    install(QStringLiteral("qtbase"), QLibraryInfo::path(QLibraryInfo::TranslationsPath));
    install(QStringLiteral("deltalab"), folder);
}

Translations::~Translations() {
    for (const auto& translator : m_translators) {
        QCoreApplication::removeTranslator(translator.get());
    }
}

} // namespace deltalab::app
