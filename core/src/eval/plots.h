// Small PNG charts for benchmark reports, drawn with OpenCV (no plotting library on Debian that a
// C++ core could use without Python): heatmaps with masked cells and line charts with ± bands.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace mrc::eval::plots {

struct Heatmap {
    std::string title, value_label;                 // value_label: the colour bar's ("cm")
    std::vector<std::string> row_labels, column_labels;
    std::vector<std::vector<double>> values;        // [row][column]
    std::vector<std::vector<bool>> masked;          // drawn hatched grey ("failed")
    double min_value = 0.0, max_value = 1.0;        // colour range; values are clamped
};

struct Series {
    std::string label;
    std::array<unsigned char, 3> rgb{0, 0, 0};
    std::vector<double> mean, sd;                   // one per x; sd may be empty
};

struct LineChart {
    std::string title, x_label, y_label;
    std::vector<std::string> x_labels;              // categorical x axis (the tau grid)
    std::vector<Series> series;
};

struct Histogram {
    std::string title, x_label, y_label;
    std::vector<double> counts;                     // equal bins over [x_min, x_max]
    double x_min = 0.0, x_max = 1.0;
    std::vector<double> marks;                      // dashed verticals at these x (1, 2, 5 cm)
    bool ramp_colours = false;                      // bars in the renderer's colour ramp (a residual map's legend)
};

void writeHistogram(const std::string& path, const Histogram& histogram);

// The renderer's colour ramp from 0 to `max_value` (the last tick reads "max+"), with `label` under
// it: the legend of a residual map.
void writeColourBar(const std::string& path, const std::string& label, double max_value);

// A figure: panels side by side (one per profile), written as PNG; throws FileError on failure.
void writeHeatmaps(const std::string& path, const std::vector<Heatmap>& panels);
void writeLineCharts(const std::string& path, const std::vector<LineChart>& panels);

}  // namespace mrc::eval::plots
