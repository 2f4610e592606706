// Marks an English text of the engine that the studio shows in its own language, with no Qt in
// the engine: Qt's lupdate reads translatable("Context", "text") as QT_TRANSLATE_NOOP
// (translations/CMakeLists.txt), and the studio looks the text up with
// QCoreApplication::translate(context, text). The engine and the CLI use the English.
#pragma once

namespace mrc {

constexpr const char* translatable(const char* /*context*/, const char* english) { return english; }

}  // namespace mrc
