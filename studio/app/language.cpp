#include "app/language.h"

#include <QCoreApplication>
#include <QLocale>
#include <QSettings>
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
    static std::unique_ptr<QTranslator> installed;
    if (installed) {
        app.removeTranslator(installed.get());
        installed.reset();
    }
    auto translator = std::make_unique<QTranslator>();
    if (!translator->load(QStringLiteral(":/i18n/mrcompare_%1.qm").arg(code))) return false;
    app.installTranslator(translator.get());
    installed = std::move(translator);
    return true;
}

}  // namespace mrc::studio
