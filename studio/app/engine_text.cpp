#include "app/engine_text.h"

#include <QCoreApplication>
#include <QLocale>

namespace mrc::studio {

mrc::Language engineLanguage() {
    const QLocale locale;
    mrc::Language language;
    language.translate = [](const char* context, const char* text) { return QCoreApplication::translate(context, text).toStdString(); };
    language.decimal_point = locale.decimalPoint().toStdString();
    if (!(locale.numberOptions() & QLocale::OmitGroupSeparator)) language.group_separator = locale.groupSeparator().toStdString();
    return language;
}

QString engineText(const mrc::Message& message) { return QString::fromStdString(message.text(engineLanguage())); }

}  // namespace mrc::studio
