#include "app/language.h"

#include <QCoreApplication>
#include <QLocale>
#include <QSettings>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

#include <memory>

namespace mrc::studio {

QStringList availableLanguages() { return {"en", "de", "zh_CN"}; }

QString preferredLanguage() {
    const QString saved = QSettings().value("ui/language").toString();
    if (availableLanguages().contains(saved)) return saved;
    const QString system = QLocale::system().name();  // "de_DE", "zh_CN"
    if (availableLanguages().contains(system)) return system;
    const QString language = system.section('_', 0, 0);
    return availableLanguages().contains(language) ? language : QStringLiteral("en");
}

void savePreferredLanguage(const QString& code) { QSettings().setValue("ui/language", code); }

bool applyLanguage(QCoreApplication& app, const QString& code) {
    static std::unique_ptr<QTranslator> installed, qt_own;
    for (auto* t : {&installed, &qt_own})
        if (*t) {
            app.removeTranslator(t->get());
            t->reset();
        }
    // Numbers follow the language too: "20.000 von 40.000" in German (QLocale's default).
    QLocale::setDefault(QLocale(code == "en" ? QStringLiteral("en_GB") : code));
    auto translator = std::make_unique<QTranslator>();
    if (!translator->load(QStringLiteral(":/i18n/mrcompare_%1.qm").arg(code))) return code == "en";
    app.installTranslator(translator.get());
    installed = std::move(translator);
    // Qt's own strings (file dialogs, Save / Discard / Cancel): Debian's qt6-translations-l10n.
    auto qt = std::make_unique<QTranslator>();
    if (qt->load(QLocale(code), QStringLiteral("qtbase"), QStringLiteral("_"), QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
        app.installTranslator(qt.get());
        qt_own = std::move(qt);
    }
    return true;
}

}  // namespace mrc::studio
