// The reports' words in the reader's language, with no Qt in the engine. Each sentence is an
// English template with Qt's numbered places (%1, %2, ...), looked up through `translate` and
// then filled with numbers written with the language's decimal mark. The studio passes its Qt
// translations (QCoreApplication::translate); the CLI writes English.
//
// Templates are written as language.phrase("Context", "English"): Qt's lupdate finds them there
// (translations/CMakeLists.txt scans the report sources with `phrase` as an alias of
// QT_TRANSLATE_NOOP), so they are translated in the studio's .ts files with everything else.
#pragma once

#include <functional>
#include <initializer_list>
#include <string>

namespace mrc::report {

struct ReportLanguage {
    // (context, English text) -> the text in the reader's language, UTF-8; null: English.
    std::function<std::string(const char* context, const char* text)> translate;
    std::string decimal_point = ".";  // "," in German

    std::string phrase(const char* context, const char* english) const {
        return translate ? translate(context, english) : english;
    }
    // `value` with `decimals` digits after the language's decimal mark.
    std::string number(double value, int decimals) const;
};

// Qt's QString::arg for a whole list: %1 ... %9 replaced by `args` in order (a place with no
// argument is left as it is).
std::string fill(const std::string& text, std::initializer_list<std::string> args);

}  // namespace mrc::report
