// The studio's icon (resources/desktop/org.mrcompare.Studio.svg) drawn with QPainter at any size:
// the PNG sizes the desktop's icon theme wants (made at build time by mrcompare-icons, as no SVG
// rasteriser is among the packages) and the windows' own icon.
#pragma once

#include <QImage>

namespace mrc::studio {

QImage drawAppIcon(int size_px);

}  // namespace mrc::studio
