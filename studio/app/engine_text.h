// The engine's sentences (mrc/util/message.h: a verdict's reasons, why an up axis was chosen, a
// reader's warnings) in the studio's language: their templates through the studio's
// translations, their numbers in QLocale's form ("3,5", "113.662" in German).
#pragma once

#include "mrc/util/message.h"

#include <QString>

namespace mrc::studio {

// The studio's language as the engine takes it (also for reports).
mrc::Language engineLanguage();
QString engineText(const mrc::Message& message);

}  // namespace mrc::studio
