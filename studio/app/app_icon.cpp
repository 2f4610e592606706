#include "app/app_icon.h"

#include <QPainter>
#include <QPainterPath>
#include <QPolygonF>

namespace mrc::studio {

QImage drawAppIcon(int size_px) {
    QImage image(size_px, size_px, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    QPainter p(&image);
    p.setRenderHint(QPainter::Antialiasing);
    p.scale(size_px / 128.0, size_px / 128.0);  // the SVG's 128-unit canvas
    p.setPen(Qt::NoPen);
    p.setBrush(QColor("#1f2a36"));
    p.drawRoundedRect(QRectF(4, 4, 120, 120), 24, 24);
    // The room's corner (the scan).
    p.setBrush(QColor("#3a4f66"));
    p.drawPolygon(QPolygonF({{24, 92}, {64, 108}, {104, 92}, {104, 40}, {64, 56}, {24, 40}}));
    QPen edge(QColor("#8fb3d9"), 3);
    p.setPen(edge);
    p.setBrush(Qt::NoBrush);
    p.drawLine(QPointF(64, 56), QPointF(64, 108));
    p.drawPolyline(QPolygonF({{24, 40}, {64, 56}, {104, 40}}));
    // The 3D Slider's hemisphere over it.
    p.setPen(Qt::NoPen);
    QColor orange("#f0a23a");
    orange.setAlphaF(0.85);
    p.setBrush(orange);
    QPainterPath dome;
    dome.moveTo(40, 84);
    dome.arcTo(QRectF(40, 56, 56, 56), 180, -180);
    dome.closeSubpath();
    p.drawPath(dome);
    p.setBrush(Qt::white);
    p.drawEllipse(QPointF(68, 70), 4, 4);
    return image;
}

}  // namespace mrc::studio
