#include "filters/rho_histogram.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace mrc::studio {
namespace {
constexpr int kBins = 70;  // 0.1 decade each over [-7, 0]
constexpr double kLogMin = -7.0;
}  // namespace

RhoHistogram::RhoHistogram(QWidget* parent) : QWidget(parent), bins_(kBins, 0) { setMinimumHeight(80); }

void RhoHistogram::setValues(const std::vector<float>& sorted_rho) {
    std::fill(bins_.begin(), bins_.end(), 0);
    for (const float rho : sorted_rho) {
        const double l = std::log10(std::max(rho, 1e-7f));
        ++bins_[std::clamp(static_cast<int>((l - kLogMin) / -kLogMin * kBins), 0, kBins - 1)];
    }
    median_log_ = sorted_rho.empty() ? 0.0 : std::log10(std::max(sorted_rho[sorted_rho.size() / 2], 1e-7f));
    update();
}

void RhoHistogram::setTau(double tau) {
    tau_log_ = std::log10(std::clamp(tau, 1e-7, 1.0));
    update();
}

void RhoHistogram::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QRectF area = rect().adjusted(4, 4, -4, -16);
    p.fillRect(rect(), palette().base());
    const int peak = std::max(1, *std::max_element(bins_.begin(), bins_.end()));
    const double bin_width = area.width() / kBins;
    auto x_of = [&](double log_value) { return area.left() + (log_value - kLogMin) / -kLogMin * area.width(); };
    for (int b = 0; b < kBins; ++b) {
        const double h = area.height() * std::sqrt(static_cast<double>(bins_[b]) / peak);  // sqrt: the tails stay visible
        const double bin_centre = kLogMin + (b + 0.5) * (-kLogMin / kBins);
        p.fillRect(QRectF(area.left() + b * bin_width, area.bottom() - h, bin_width - 0.5, h),
                   bin_centre <= tau_log_ ? palette().highlight() : palette().mid());
    }
    p.setPen(QPen(palette().text().color(), 1, Qt::DashLine));
    p.drawLine(QPointF(x_of(median_log_), area.top()), QPointF(x_of(median_log_), area.bottom()));
    p.setPen(QPen(QColor(220, 60, 40), 2));
    p.drawLine(QPointF(x_of(tau_log_), area.top()), QPointF(x_of(tau_log_), area.bottom()));
    p.setPen(palette().text().color());
    QFont small = font();
    small.setPointSizeF(small.pointSizeF() * 0.8);
    p.setFont(small);
    // The end labels sit inside the chart ("1e-7" lost its "1" to the left edge when centred on it).
    for (int decade = -7; decade <= 0; decade += 1) {
        const double x = x_of(decade);
        const QString label = decade == 0 ? QStringLiteral("1") : QStringLiteral("1e%1").arg(decade);
        if (decade == -7) p.drawText(QRectF(x, area.bottom() + 1, 40, 14), Qt::AlignLeft, label);
        else if (decade == 0) p.drawText(QRectF(x - 40, area.bottom() + 1, 40, 14), Qt::AlignRight, label);
        else p.drawText(QRectF(x - 20, area.bottom() + 1, 40, 14), Qt::AlignCenter, label);
    }
}

}  // namespace mrc::studio
