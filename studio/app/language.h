// The user interface language: English, German or Simplified Chinese, chosen in the settings
// (or with --language) and applied at start-up.
#pragma once

#include <QString>
#include <QStringList>

class QCoreApplication;
class QTranslator;

namespace mrc::studio {

// Language codes the studio ships translations for ("en", "de", "zh_CN").
QStringList availableLanguages();
// The saved setting, or the system locale when it is one of ours, else "en".
QString preferredLanguage();
void savePreferredLanguage(const QString& code);
// Installs the translator for `code` (replacing any earlier one); false when none is compiled in.
bool applyLanguage(QCoreApplication& app, const QString& code);

}  // namespace mrc::studio
