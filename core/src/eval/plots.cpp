#include "plots.h"
#include "plot_drawing.h"

#include "mrc/util/error.h"

#include <opencv2/freetype.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>

namespace mrc::eval::plots {

namespace draw {

namespace {

// Text beyond ASCII (a translated report's German or Chinese labels) is drawn with FreeType in a
// font that has both scripts; OpenCV's built-in Hershey fonts have ASCII only. ASCII text keeps the
// Hershey font, so English charts are drawn as before.
struct UnicodeFont {
    std::mutex mutex;  // a FreeType2 object is not safe to share between threads
    cv::Ptr<cv::freetype::FreeType2> face;
    UnicodeFont() {
        for (const char* file : {"/usr/share/fonts/truetype/wqy/wqy-microhei.ttc", "/usr/share/fonts/truetype/noto/NotoSans-Regular.ttf",
                                 "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"}) {
            if (!std::filesystem::exists(file)) continue;
            try {
                face = cv::freetype::createFreeType2();
                face->loadFontData(file, 0);
                return;
            } catch (const cv::Exception&) {
                face.release();
            }
        }
    }
};

bool ascii(const std::string& s) {
    return std::all_of(s.begin(), s.end(), [](char c) { return static_cast<unsigned char>(c) < 0x80; });
}

}  // namespace

void text(cv::Mat& image, const std::string& s, cv::Point at, double scale, bool centred, const cv::Scalar& colour) {
    if (!ascii(s)) {
        static UnicodeFont font;
        if (font.face) {
            std::lock_guard<std::mutex> lock(font.mutex);
            const int height_px = std::max(8, static_cast<int>(std::lround(30.0 * scale)));  // about the Hershey font's size
            int baseline = 0;
            const cv::Size size = font.face->getTextSize(s, height_px, -1, &baseline);
            if (centred) at.x -= size.width / 2;
            font.face->putText(image, s, at, height_px, colour, -1, cv::LINE_AA, true);
            return;
        }
    }
    int baseline = 0;
    const cv::Size size = cv::getTextSize(s, kFont, scale, 1, &baseline);
    if (centred) at.x -= size.width / 2;
    cv::putText(image, s, at, kFont, scale, colour, 1, cv::LINE_AA);
}

// Tick labels with as many decimals as their step needs: 368.95, 369.00, 369.05 (not 369, 369, 369).
std::string formatTick(double v, double step) {
    int decimals = 0;
    if (step > 0 && std::isfinite(step)) decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(step))) + (step < 1 ? 1 : 0), 0, 6);
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
    return buffer;
}

std::string format(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, std::fabs(v) >= 100 ? "%.0f" : std::fabs(v) >= 10 ? "%.1f" : "%.2f", v);
    return buffer;
}

void write(const std::string& path, const cv::Mat& image) {
    bool ok = false;
    try {
        ok = cv::imwrite(path, image);
    } catch (const cv::Exception& e) {
        throw FileError(path, std::string("cannot write the chart: ") + e.what());
    }
    if (!ok) throw FileError(path, "cannot write the chart");
}

// Viridis-like ramp from dark blue (low) to yellow (high), in BGR.
cv::Scalar ramp(double t) {
    static const std::array<cv::Vec3d, 5> stops = {cv::Vec3d(84, 1, 68), cv::Vec3d(139, 82, 59), cv::Vec3d(142, 145, 33),
                                                   cv::Vec3d(98, 201, 94), cv::Vec3d(37, 231, 253)};
    t = std::clamp(t, 0.0, 1.0) * (stops.size() - 1);
    const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(t), stops.size() - 2);
    const cv::Vec3d c = stops[i] * (1.0 - (t - i)) + stops[i + 1] * (t - i);
    return cv::Scalar(c[0], c[1], c[2]);
}

}  // namespace draw

namespace {

using namespace draw;

constexpr int kCell = 54, kRowLabelWidth = 120, kTop = 50, kColourBarWidth = 70;

cv::Mat drawHeatmap(const Heatmap& h) {
    const int rows = static_cast<int>(h.row_labels.size()), cols = static_cast<int>(h.column_labels.size());
    cv::Mat image(kTop + rows * kCell + 60, kRowLabelWidth + cols * kCell + kColourBarWidth + 20, CV_8UC3, kWhite);
    text(image, h.title, {image.cols / 2, 25}, 0.55, true);
    const double span = std::max(h.max_value - h.min_value, 1e-12);
    for (int r = 0; r < rows; ++r) {
        text(image, h.row_labels[r], {6, kTop + r * kCell + kCell / 2 + 5});
        for (int c = 0; c < cols; ++c) {
            const cv::Rect cell(kRowLabelWidth + c * kCell, kTop + r * kCell, kCell, kCell);
            const bool masked = h.masked[r][c] || !std::isfinite(h.values[r][c]);
            if (masked) {
                cv::rectangle(image, cell, kLightGrey, cv::FILLED);
                for (int k = -kCell; k < kCell; k += 9)  // hatching
                    cv::line(image, {cell.x + std::max(k, 0), cell.y + std::max(-k, 0)},
                             {cell.x + std::min(k + kCell, kCell), cell.y + std::min(kCell - k, kCell)}, kGrey, 1);
                continue;
            }
            const double t = (h.values[r][c] - h.min_value) / span;
            cv::rectangle(image, cell, ramp(t), cv::FILLED);
            text(image, format(h.values[r][c]), {cell.x + kCell / 2, cell.y + kCell / 2 + 5}, 0.4, true,
                 t > 0.6 ? kBlack : kWhite);
        }
    }
    for (int c = 0; c < cols; ++c)
        text(image, h.column_labels[c], {kRowLabelWidth + c * kCell + kCell / 2, kTop + rows * kCell + 20}, 0.4, true);
    text(image, "tau", {kRowLabelWidth + cols * kCell / 2, kTop + rows * kCell + 45}, 0.45, true);
    // Colour bar with its range; a hatched swatch says what masked cells mean.
    const int x0 = kRowLabelWidth + cols * kCell + 20, height = rows * kCell;
    for (int y = 0; y < height; ++y)
        cv::line(image, {x0, kTop + y}, {x0 + 16, kTop + y}, ramp(1.0 - static_cast<double>(y) / std::max(height - 1, 1)));
    text(image, format(h.max_value), {x0 + 20, kTop + 10}, 0.38);
    text(image, format(h.min_value), {x0 + 20, kTop + height}, 0.38);
    text(image, h.value_label, {x0, kTop - 8}, 0.4);
    text(image, "grey: failed", {x0 - 10, kTop + height + 45}, 0.35);
    return image;
}

cv::Mat drawLineChart(const LineChart& chart) {
    constexpr int width = 460, height = 340, left = 70, right = 20, top = 45, bottom = 60;
    cv::Mat image(height, width, CV_8UC3, kWhite);
    text(image, chart.title, {width / 2, 25}, 0.55, true);
    double lo = INFINITY, hi = -INFINITY;
    for (const Series& s : chart.series)
        for (std::size_t i = 0; i < s.mean.size(); ++i) {
            if (!std::isfinite(s.mean[i])) continue;
            const double d = s.sd.empty() || !std::isfinite(s.sd[i]) ? 0.0 : s.sd[i];
            lo = std::min(lo, s.mean[i] - d);
            hi = std::max(hi, s.mean[i] + d);
        }
    if (!std::isfinite(lo)) lo = 0, hi = 1;
    // A near-constant series (a cost of 369.0 -> 368.9) is drawn near flat: the axis spans at least
    // 1 % of the values' size, not the full height for a change of a few thousandths.
    const double least = std::max(1e-9, 0.01 * std::max(std::fabs(lo), std::fabs(hi)));
    if (hi - lo < least) {
        const double centre = 0.5 * (hi + lo);
        lo = centre - 0.5 * least;
        hi = centre + 0.5 * least;
    }
    const bool non_negative = lo >= 0;
    lo -= 0.05 * (hi - lo);
    if (non_negative) lo = std::max(lo, 0.0);  // no negative percentages or seconds on the axis
    hi += 0.05 * (hi - lo);
    const int n = static_cast<int>(chart.x_labels.size());
    auto px = [&](int i) { return left + (n > 1 ? i * (width - left - right) / (n - 1) : (width - left - right) / 2); };
    auto py = [&](double v) { return top + static_cast<int>(std::lround((hi - v) / (hi - lo) * (height - top - bottom))); };
    cv::rectangle(image, {left, top}, {width - right, height - bottom}, kBlack);
    for (int k = 0; k <= 4; ++k) {
        const double v = lo + (hi - lo) * k / 4.0;
        cv::line(image, {left, py(v)}, {width - right, py(v)}, kLightGrey);
        text(image, formatTick(v, (hi - lo) / 4.0), {6, py(v) + 4}, 0.38);
    }
    for (int i = 0; i < n; ++i) text(image, chart.x_labels[i], {px(i), height - bottom + 18}, 0.36, true);
    text(image, chart.x_label, {width / 2, height - 15}, 0.42, true);
    text(image, chart.y_label, {6, top - 8}, 0.4);
    int legend_y = top + 16;
    for (const Series& s : chart.series) {
        const cv::Scalar colour(s.rgb[2], s.rgb[1], s.rgb[0]);
        const cv::Scalar band(255 - (255 - s.rgb[2]) / 4, 255 - (255 - s.rgb[1]) / 4, 255 - (255 - s.rgb[0]) / 4);
        std::vector<cv::Point> upper, lower, line;
        for (int i = 0; i < n && i < static_cast<int>(s.mean.size()); ++i) {
            if (!std::isfinite(s.mean[i])) continue;
            const double d = s.sd.empty() || !std::isfinite(s.sd[i]) ? 0.0 : s.sd[i];
            upper.push_back({px(i), py(s.mean[i] + d)});
            lower.push_back({px(i), py(s.mean[i] - d)});
            line.push_back({px(i), py(s.mean[i])});
        }
        if (line.empty()) continue;
        std::vector<cv::Point> polygon = upper;
        polygon.insert(polygon.end(), lower.rbegin(), lower.rend());
        if (line.size() > 1) cv::fillPoly(image, std::vector<std::vector<cv::Point>>{polygon}, band, cv::LINE_AA);
        cv::polylines(image, line, false, colour, 2, cv::LINE_AA);
        for (const cv::Point& p : line) cv::circle(image, p, 3, colour, cv::FILLED, cv::LINE_AA);
        cv::line(image, {width - right - 120, legend_y - 4}, {width - right - 100, legend_y - 4}, colour, 2);
        text(image, s.label, {width - right - 95, legend_y}, 0.4);
        legend_y += 18;
    }
    cv::rectangle(image, {left, top}, {width - right, height - bottom}, kBlack);
    return image;
}

template <class Panel, class Draw>
void writePanels(const std::string& path, const std::vector<Panel>& panels, Draw draw) {
    std::vector<cv::Mat> images;
    int height = 0;
    for (const Panel& p : panels) {
        images.push_back(draw(p));
        height = std::max(height, images.back().rows);
    }
    for (cv::Mat& m : images)
        if (m.rows < height) cv::copyMakeBorder(m, m, 0, height - m.rows, 0, 0, cv::BORDER_CONSTANT, kWhite);
    cv::Mat figure;
    if (images.empty()) figure = cv::Mat(10, 10, CV_8UC3, kWhite);
    else cv::hconcat(images, figure);
    write(path, figure);
}

}  // namespace

void writeHeatmaps(const std::string& path, const std::vector<Heatmap>& panels) { writePanels(path, panels, drawHeatmap); }
void writeLineCharts(const std::string& path, const std::vector<LineChart>& panels) { writePanels(path, panels, drawLineChart); }

void writeColourBar(const std::string& path, const std::string& label, double max_value) {
    constexpr int width = 560, height = 62, left = 20, right = 20, top = 8, bar = 18;
    cv::Mat image(height, width, CV_8UC3, kWhite);
    for (int x = left; x < width - right; ++x)
        cv::line(image, {x, top}, {x, top + bar}, ramp(static_cast<double>(x - left) / (width - left - right - 1)));
    cv::rectangle(image, {left, top}, {width - right, top + bar}, kBlack);
    for (int k = 0; k <= 5; ++k) {
        const int x = left + k * (width - left - right) / 5;
        cv::line(image, {x, top + bar}, {x, top + bar + 4}, kBlack);
        const double v = max_value * k / 5.0;
        text(image, formatTick(v, max_value / 5.0) + (k == 5 ? "+" : ""), {x, top + bar + 18}, 0.38, true);
    }
    text(image, label, {width / 2, height - 4}, 0.4, true);
    write(path, image);
}

void writeHistogram(const std::string& path, const Histogram& h) {
    constexpr int width = 640, height = 300, left = 70, right = 20, top = 45, bottom = 55;
    cv::Mat image(height, width, CV_8UC3, kWhite);
    text(image, h.title, {width / 2, 25}, 0.55, true);
    const double peak = h.counts.empty() ? 1.0 : std::max(1.0, *std::max_element(h.counts.begin(), h.counts.end()));
    const int n = static_cast<int>(h.counts.size());
    const double bar = n ? static_cast<double>(width - left - right) / n : 0.0;
    const double span = std::max(h.x_max - h.x_min, 1e-12);
    for (int i = 0; i < n; ++i) {
        const int y = top + static_cast<int>(std::lround((1.0 - h.counts[i] / peak) * (height - top - bottom)));
        const cv::Rect r(left + static_cast<int>(i * bar), y, std::max(1, static_cast<int>(bar) - 1), height - bottom - y);
        cv::rectangle(image, r, h.ramp_colours ? ramp((i + 0.5) / n) : cv::Scalar(200, 130, 60), cv::FILLED);
    }
    cv::rectangle(image, {left, top}, {width - right, height - bottom}, kBlack);
    for (const double mark : h.marks) {
        if (mark <= h.x_min || mark >= h.x_max) continue;
        const int x = left + static_cast<int>(std::lround((mark - h.x_min) / span * (width - left - right)));
        for (int y = top; y < height - bottom; y += 8) cv::line(image, {x, y}, {x, std::min(y + 4, height - bottom)}, kBlack, 2);
        text(image, format(mark), {x + 3, top + 14}, 0.36);
    }
    for (int k = 0; k <= 4; ++k) {
        const double v = h.x_min + span * k / 4.0;
        text(image, format(v), {left + k * (width - left - right) / 4, height - bottom + 18}, 0.38, true);
        text(image, format(peak * (4 - k) / 4.0), {6, top + k * (height - top - bottom) / 4 + 4}, 0.38);
    }
    text(image, h.x_label, {width / 2, height - 12}, 0.42, true);
    text(image, h.y_label, {6, top - 8}, 0.4);
    write(path, image);
}

}  // namespace mrc::eval::plots
