#include "widgets/units.h"

#include <QCoreApplication>

namespace mrc::studio {
namespace {
// For lupdate: the units the studio shows.
[[maybe_unused]] constexpr const char* kUnits[] = {QT_TRANSLATE_NOOP("mrc::studio::Units", "m"), QT_TRANSLATE_NOOP("mrc::studio::Units", "cm"),
                                                   QT_TRANSLATE_NOOP("mrc::studio::Units", "mm"), QT_TRANSLATE_NOOP("mrc::studio::Units", "px"),
                                                   QT_TRANSLATE_NOOP("mrc::studio::Units", "s"), QT_TRANSLATE_NOOP("mrc::studio::Units", "deg")};
}  // namespace

QString unitSuffix(const char* unit) {
    const QString name = QString::fromUtf8(unit);
    if (name == "deg" || name == "°") return QStringLiteral("°");
    return " " + QCoreApplication::translate("mrc::studio::Units", unit);
}

}  // namespace mrc::studio
