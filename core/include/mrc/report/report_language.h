// The reports' words in the reader's language, with no Qt in the engine: a report is written
// with a Language (mrc/util/message.h), whose translations the studio fills from its own
// (QCoreApplication::translate); the CLI writes English.
//
// Templates are written as language.phrase("Context", "English"): Qt's lupdate finds them there
// (translations/CMakeLists.txt scans the report sources with `phrase` as an alias of
// QT_TRANSLATE_NOOP), so they are translated in the studio's .ts files with everything else.
#pragma once

#include "mrc/util/message.h"

namespace mrc::report {

using ReportLanguage = mrc::Language;
using mrc::fill;

}  // namespace mrc::report
