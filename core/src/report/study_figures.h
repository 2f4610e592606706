// The study report's figures, drawn with OpenCV as the other reports' charts are:
//  - rating panels in the paper's style: per item, one row per reconstruction, one cell per point
//    of the scale shaded by the model's predicted probability of that answer, the expected rating
//    as a dot with its 95 % CI as a bar over the row, and the compact letters beside it;
//  - signed heatmaps (ΔRank, Spearman's ρ) on a blue-white-red ramp with the numbers in the cells.
// Text is ASCII (OpenCV's Hershey fonts): the page around the figures carries the rest.
#pragma once

#include <string>
#include <vector>

namespace mrc::report::figures {

struct RatingPanel {
    std::string title, subtitle;                     // the item; its omnibus test
    std::vector<std::string> conditions, letters;    // rows
    std::vector<std::string> point_labels;           // columns: the scale's points as shown
    std::vector<std::vector<double>> probabilities;  // [row][point]
    std::vector<double> expected, ci_low, ci_high;   // on the point index scale (0 = first point)
    std::string problem;                             // drawn instead of the rows when not empty
};

// The panels in a grid, `per_row` side by side; throws FileError when the PNG cannot be written.
void writeRatingPanels(const std::string& path, const std::vector<RatingPanel>& panels, int per_row);

struct SignedHeatmap {
    std::string title, caption;                      // caption: under the colour bar ("subjective - objective rank")
    std::vector<std::string> row_labels, column_labels;
    std::vector<std::vector<double>> values;         // NaN: an empty cell
    std::vector<std::vector<std::string>> cell_text; // optional, else the value
    double limit = 1.0;                              // the ramp runs from -limit (blue) to +limit (red)
};
void writeSignedHeatmap(const std::string& path, const SignedHeatmap& heatmap);

}  // namespace mrc::report::figures
