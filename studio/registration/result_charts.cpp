#include "registration/result_charts.h"

#include "mrc/registration/residuals.h"
#include "mrc/render/splat_style.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace mrc::studio {
namespace {

constexpr int kResidualBins = 50;

QFont smallFont(const QFont& font) {
    QFont small = font;
    small.setPointSizeF(font.pointSizeF() * 0.8);
    return small;
}

}  // namespace

ConvergencePlot::ConvergencePlot(QWidget* parent) : QWidget(parent) { setMinimumHeight(100); }

void ConvergencePlot::setHistory(const std::vector<FineIteration>& history) {
    history_ = history;
    update();
}

void ConvergencePlot::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), palette().base());
    const QRectF area = rect().adjusted(6, 16, -6, -16);
    p.setFont(smallFont(font()));
    if (history_.empty()) {
        p.setPen(palette().placeholderText().color());
        p.drawText(rect(), Qt::AlignCenter, tr("No fine stage"));
        return;
    }
    double max_cost = 0, min_cost = history_.front().cost;
    std::size_t max_inliers = 1;
    for (const auto& h : history_) {
        max_cost = std::max(max_cost, h.cost);
        min_cost = std::min(min_cost, h.cost);
        max_inliers = std::max(max_inliers, h.inliers);
    }
    // A near-constant cost (369.1 -> 368.9) draws near flat: the scale spans at least 1 % of the
    // cost, not the full height for a change of a few thousandths.
    const double least = 0.01 * std::max(std::abs(max_cost), std::abs(min_cost));
    if (max_cost - min_cost < least) {
        const double centre = 0.5 * (max_cost + min_cost);
        min_cost = centre - 0.5 * least;
        max_cost = centre + 0.5 * least;
    }
    const double n = std::max<double>(1, static_cast<double>(history_.size() - 1));
    QPainterPath cost, inliers;
    for (std::size_t i = 0; i < history_.size(); ++i) {
        const double x = area.left() + area.width() * static_cast<double>(i) / n;
        const double yc = area.bottom() - area.height() * (max_cost > min_cost ? (history_[i].cost - min_cost) / (max_cost - min_cost) : 0.5);
        const double yi = area.bottom() - area.height() * static_cast<double>(history_[i].inliers) / static_cast<double>(max_inliers);
        if (i == 0) cost.moveTo(x, yc), inliers.moveTo(x, yi);
        else cost.lineTo(x, yc), inliers.lineTo(x, yi);
    }
    p.setPen(QPen(QColor(230, 120, 40), 1.6));
    p.drawPath(cost);
    p.setPen(QPen(QColor(60, 140, 220), 1.6));
    p.drawPath(inliers);
    p.setPen(QColor(230, 120, 40));
    p.drawText(QRectF(area.left(), 1, area.width() / 2, 14), Qt::AlignLeft, tr("cost %L1 → %L2").arg(history_.front().cost, 0, 'g', 5).arg(history_.back().cost, 0, 'g', 5));
    p.setPen(QColor(60, 140, 220));
    p.drawText(QRectF(area.center().x(), 1, area.width() / 2, 14), Qt::AlignRight, tr("inliers (max %L1)").arg(max_inliers));
    p.setPen(palette().text().color());
    p.drawText(QRectF(area.left(), area.bottom() + 2, area.width(), 14), Qt::AlignCenter, tr("%n iteration(s)", nullptr, static_cast<int>(history_.size())));
}

ResidualHistogram::ResidualHistogram(QWidget* parent) : QWidget(parent) { setMinimumHeight(90); }

void ResidualHistogram::setDistances(const std::vector<float>& distance_m, double range_m) {
    // The range follows the data: at least `range_m`, and wide enough for 95 % of the residuals
    // (a sparse LiDAR scan's 5 cm median would otherwise pile everything into the last bar).
    if (!distance_m.empty()) {
        std::vector<float> sorted = distance_m;
        const auto at = sorted.begin() + static_cast<std::ptrdiff_t>(0.95 * static_cast<double>(sorted.size() - 1));
        std::nth_element(sorted.begin(), at, sorted.end());
        const double p95 = *at;
        for (const double nice : {0.05, 0.1, 0.2, 0.5, 1.0})
            if (p95 > range_m && (nice >= p95 || nice == 1.0)) {
                range_m = std::max(range_m, nice);
                break;
            }
    }
    range_m_ = range_m;
    bins_ = distance_m.empty() ? std::vector<std::uint32_t>{} : registration::residualHistogram(distance_m, range_m, kResidualBins);
    update();
}

void ResidualHistogram::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), palette().base());
    p.setFont(smallFont(font()));
    if (bins_.empty()) {
        p.setPen(palette().placeholderText().color());
        p.drawText(rect(), Qt::AlignCenter, tr("No residuals"));
        return;
    }
    const QRectF area = rect().adjusted(4, 4, -4, -16);
    const double peak = std::max<double>(1, *std::max_element(bins_.begin(), bins_.end()));
    const double w = area.width() / static_cast<double>(bins_.size());
    for (std::size_t b = 0; b < bins_.size(); ++b) {
        const double h = area.height() * std::sqrt(bins_[b] / peak);  // sqrt: the tail stays visible
        const Eigen::Vector3f c = render::colourRamp((static_cast<float>(b) + 0.5f) / static_cast<float>(bins_.size()));
        p.fillRect(QRectF(area.left() + static_cast<double>(b) * w, area.bottom() - h, w - 0.5, h), QColor::fromRgbF(c.x(), c.y(), c.z()));
    }
    p.setPen(QPen(palette().text().color(), 1, Qt::DashLine));
    for (const double mark : {0.01, 0.02, 0.05, 0.1, 0.2, 0.5}) {
        if (mark >= range_m_) continue;
        const double x = area.left() + area.width() * mark / range_m_;
        p.drawLine(QPointF(x, area.top()), QPointF(x, area.bottom()));
        p.drawText(QRectF(x - 20, area.bottom() + 1, 40, 14), Qt::AlignCenter, tr("%L1 cm").arg(mark * 100, 0, 'f', 0));
    }
    p.drawText(QRectF(area.right() - 60, area.bottom() + 1, 60, 14), Qt::AlignRight, tr("≥ %L1 cm").arg(range_m_ * 100, 0, 'g', 3));
}

}  // namespace mrc::studio
