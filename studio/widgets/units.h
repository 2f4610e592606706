// Unit symbols as the user's language writes them ("m" in English and German, 米 in Chinese), for
// spin-box suffixes and labels: the same word as in the translated sentences around them.
#pragma once

#include <QString>

namespace mrc::studio {

// " m", " cm", " px", " °", ... translated; an unknown unit comes back as given.
QString unitSuffix(const char* unit);

}  // namespace mrc::studio
