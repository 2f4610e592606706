#include "study_figures.h"

#include "../eval/plot_drawing.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mrc::report::figures {

namespace {

using namespace eval::plots::draw;

constexpr int kPanelWidth = 520, kLabelWidth = 130, kLetterWidth = 56, kRowHeight = 32, kPanelTop = 58, kPanelBottom = 34;

// White to dark blue as the probability grows (0.6 and above the darkest: answers rarely go higher).
cv::Scalar probabilityColour(double p) {
    const double t = std::clamp(p / 0.6, 0.0, 1.0);
    const cv::Vec3d white(255, 255, 255), blue(140, 60, 20);  // BGR
    const cv::Vec3d c = white * (1.0 - t) + blue * t;
    return cv::Scalar(c[0], c[1], c[2]);
}

// Blue (-1) through white (0) to red (+1), BGR.
cv::Scalar signedColour(double t) {
    t = std::clamp(t, -1.0, 1.0);
    const cv::Vec3d white(255, 255, 255), blue(180, 110, 40), red(40, 50, 200);
    const cv::Vec3d c = t < 0 ? white * (1.0 + t) + blue * (-t) : white * (1.0 - t) + red * t;
    return cv::Scalar(c[0], c[1], c[2]);
}

int panelHeight(const RatingPanel& p) {
    return kPanelTop + std::max<int>(1, static_cast<int>(p.conditions.size())) * kRowHeight + kPanelBottom;
}

// Shortened to fit `width` pixels at `scale`, with ".." when cut.
std::string fit(const std::string& s, int width, double scale) {
    std::string out = s;
    int baseline = 0;
    while (out.size() > 3 && cv::getTextSize(out, kFont, scale, 1, &baseline).width > width) out = out.substr(0, out.size() - 3) + "..";
    return out;
}

void drawPanel(cv::Mat& image, const RatingPanel& p, cv::Point origin) {
    text(image, fit(p.title, kPanelWidth - 10, 0.5), {origin.x + kPanelWidth / 2, origin.y + 20}, 0.5, true);
    text(image, fit(p.subtitle, kPanelWidth - 10, 0.4), {origin.x + kPanelWidth / 2, origin.y + 40}, 0.4, true, kGrey * 0.6);
    const int top = origin.y + kPanelTop;
    if (!p.problem.empty()) {
        text(image, fit(p.problem, kPanelWidth - 20, 0.4), {origin.x + kPanelWidth / 2, top + kRowHeight / 2 + 5}, 0.4, true, cv::Scalar(0, 80, 160));
        return;
    }
    const int points = static_cast<int>(p.point_labels.size());
    const int grid = kPanelWidth - kLabelWidth - kLetterWidth;
    const double cell = static_cast<double>(grid) / std::max(points, 1);
    const int left = origin.x + kLabelWidth;
    const auto xOf = [&](double index) { return static_cast<int>(std::lround(left + (index + 0.5) * cell)); };
    for (std::size_t r = 0; r < p.conditions.size(); ++r) {
        const int y = top + static_cast<int>(r) * kRowHeight;
        text(image, fit(p.conditions[r], kLabelWidth - 10, 0.42), {origin.x + 4, y + kRowHeight / 2 + 5}, 0.42);
        for (int k = 0; k < points; ++k) {
            const double probability = k < static_cast<int>(p.probabilities[r].size()) ? p.probabilities[r][static_cast<std::size_t>(k)] : 0.0;
            const cv::Rect box(static_cast<int>(std::lround(left + k * cell)), y, static_cast<int>(std::lround(cell)) - 1, kRowHeight - 1);
            cv::rectangle(image, box, probabilityColour(probability), cv::FILLED);
            if (probability >= 0.05)
                text(image, std::to_string(static_cast<int>(std::lround(probability * 100))), {box.x + box.width / 2, y + kRowHeight - 4}, 0.3, true,
                     probability > 0.35 ? kWhite : kBlack);
        }
        // The expected rating with its CI, over the row's middle.
        const int mid = y + 10;  // above the percentages
        const int lo = xOf(p.ci_low[r]), hi = xOf(p.ci_high[r]), at = xOf(p.expected[r]);
        cv::line(image, {lo, mid}, {hi, mid}, kBlack, 2, cv::LINE_AA);
        cv::line(image, {lo, mid - 5}, {lo, mid + 5}, kBlack, 2, cv::LINE_AA);
        cv::line(image, {hi, mid - 5}, {hi, mid + 5}, kBlack, 2, cv::LINE_AA);
        cv::circle(image, {at, mid}, 6, cv::Scalar(0, 140, 255), cv::FILLED, cv::LINE_AA);
        cv::circle(image, {at, mid}, 6, kBlack, 1, cv::LINE_AA);
        text(image, r < p.letters.size() ? p.letters[r] : "", {left + grid + kLetterWidth / 2, y + kRowHeight / 2 + 6}, 0.55, true);
    }
    const int bottom = top + static_cast<int>(p.conditions.size()) * kRowHeight;
    for (int k = 0; k < points; ++k) text(image, p.point_labels[static_cast<std::size_t>(k)], {xOf(k), bottom + 16}, 0.38, true);
    text(image, "rating", {left + grid / 2, bottom + 31}, 0.36, true, kGrey * 0.6);
}

}  // namespace

void writeRatingPanels(const std::string& path, const std::vector<RatingPanel>& panels, int per_row) {
    per_row = std::max(1, per_row);
    const int columns = std::min<int>(per_row, std::max<int>(1, static_cast<int>(panels.size())));
    std::vector<int> row_heights;
    for (std::size_t k = 0; k < panels.size(); ++k) {
        if (k % static_cast<std::size_t>(per_row) == 0) row_heights.push_back(0);
        row_heights.back() = std::max(row_heights.back(), panelHeight(panels[k]));
    }
    int height = 0;
    for (int h : row_heights) height += h;
    cv::Mat image(std::max(height, 40), columns * kPanelWidth, CV_8UC3, kWhite);
    int y = 0;
    for (std::size_t k = 0; k < panels.size(); ++k) {
        const std::size_t row = k / static_cast<std::size_t>(per_row);
        if (k > 0 && k % static_cast<std::size_t>(per_row) == 0) y += row_heights[row - 1];
        drawPanel(image, panels[k], {static_cast<int>(k % static_cast<std::size_t>(per_row)) * kPanelWidth, y});
    }
    write(path, image);
}

void writeSignedHeatmap(const std::string& path, const SignedHeatmap& h) {
    constexpr int cell_w = 92, cell_h = 34, label_w = 150, top = 74, bar_w = 90;
    const int rows = static_cast<int>(h.row_labels.size()), cols = static_cast<int>(h.column_labels.size());
    cv::Mat image(top + std::max(rows * cell_h, 60) + 30, label_w + cols * cell_w + bar_w, CV_8UC3, kWhite);
    text(image, h.title, {(label_w + cols * cell_w) / 2, 22}, 0.5, true);
    for (int c = 0; c < cols; ++c)
        text(image, fit(h.column_labels[static_cast<std::size_t>(c)], cell_w - 4, 0.36), {label_w + c * cell_w + cell_w / 2, top - 12}, 0.36, true);
    const double limit = std::max(h.limit, 1e-12);
    for (int r = 0; r < rows; ++r) {
        text(image, fit(h.row_labels[static_cast<std::size_t>(r)], label_w - 8, 0.42), {4, top + r * cell_h + cell_h / 2 + 5}, 0.42);
        for (int c = 0; c < cols; ++c) {
            const double v = h.values[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
            const cv::Rect box(label_w + c * cell_w, top + r * cell_h, cell_w - 2, cell_h - 2);
            if (!std::isfinite(v)) {
                cv::rectangle(image, box, kLightGrey, cv::FILLED);
                continue;
            }
            cv::rectangle(image, box, signedColour(v / limit), cv::FILLED);
            std::string shown = h.cell_text.empty() ? format(v) : h.cell_text[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
            text(image, shown, {box.x + box.width / 2, box.y + cell_h / 2 + 4}, 0.4, true, std::fabs(v / limit) > 0.7 ? kWhite : kBlack);
        }
    }
    // The colour bar: +limit at the top.
    const int x0 = label_w + cols * cell_w + 18, height = std::max(rows * cell_h, 60);
    for (int y = 0; y < height; ++y)
        cv::line(image, {x0, top + y}, {x0 + 14, top + y}, signedColour(1.0 - 2.0 * y / std::max(height - 1, 1)));
    std::string high = "+", low = "-";  // appended: GCC 12 warns falsely (-Wrestrict) on "+" + string
    high += format(h.limit);
    low += format(h.limit);
    text(image, high, {x0 + 18, top + 10}, 0.36);
    text(image, "0", {x0 + 18, top + height / 2 + 4}, 0.36);
    text(image, low, {x0 + 18, top + height}, 0.36);
    text(image, fit(h.caption, image.cols - 8, 0.36), {4, 46}, 0.36, false, kGrey * 0.6);
    write(path, image);
}

}  // namespace mrc::report::figures
