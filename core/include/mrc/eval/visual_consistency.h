// Visual consistency of registered reconstructions with the room as seen (the paper's VST
// comparison): renders of each reconstruction against the see-through (or photo) images of the
// same views, by PSNR, SSIM, MS-SSIM and FLIP (metrics/), per view and as mean ± SD per
// reconstruction, with FLIP error maps and a picture of the worst and best views.
//
// Files pair by name: a render `renders/view07.png` with the image `images/view07.jpg` (any
// extension OpenCV reads). A render with an alpha channel marks its coverage by alpha > 0 and the
// metrics then count the covered pixels only (a mask folder, same names, non-zero = covered, takes
// precedence). Problems (a render without its image, sizes that differ, an unreadable file) are
// listed one line each, and the rest is evaluated.
#pragma once

#include "mrc/metrics/flip.h"
#include "mrc/metrics/learned.h"

#include <map>

#include <string>
#include <vector>

namespace mrc::eval {

struct VisualParams {
    metrics::FlipParams flip;  // FLIP's pixels per degree
    // The alignment correction: the integer image shift within ±shift_px (0: none) that makes the
    // render agree best with the image (least squared difference over the overlap); the metrics at
    // that shift are reported beside the plain ones, since a residual registration error shows as
    // misalignment.
    int shift_px = 0;
    bool write_maps = true;  // FLIP error maps as PNG into OUT/flip/<reconstruction>/
    // LPIPS, DISTS, ...: ONNX models the user supplies (none ships); over the whole image (a learned
    // metric has no masked form). Empty: none, and the tables say so.
    std::vector<metrics::LearnedMetricModel> learned;
};

struct ReconstructionRenders {
    std::string name;    // "splatfacto" (a study's condition)
    std::string folder;  // its renders
};

struct ViewScores {
    std::string reconstruction, view, render, image;
    int pixels = 0;                                       // compared (covered) pixels
    double psnr_db = 0, ssim = 0, ms_ssim = 0, flip = 0;  // ms_ssim NaN where the view is too small or masked
    int shift_x_px = 0, shift_y_px = 0;                   // with VisualParams::shift_px
    double shifted_psnr_db = 0, shifted_ssim = 0, shifted_flip = 0;
    std::string flip_map;                   // the PNG written, if any
    std::map<std::string, double> learned;  // per learned metric's name
};

struct MetricSummary {
    std::string reconstruction, metric;  // psnr_db, ssim, ms_ssim, flip (and shifted_*)
    int views = 0;
    double mean = 0, sd = 0;  // SD with n − 1; NaN for one view
    bool higher_is_better = true;
};

struct VisualReport {
    std::vector<ViewScores> views;
    std::vector<MetricSummary> summary;
    std::vector<std::string> problems;  // one line each, naming the files
    std::vector<std::string> written;   // tables and pictures
};

// Evaluates every reconstruction's renders against `images_folder` (masks from `masks_folder`
// when not empty) and writes into `out_folder`: per_view.csv, summary.csv, summary.md,
// summary.json, views.png and the FLIP maps. Throws FileError for a folder that cannot be read or
// written, ParameterError when no pair at all can be compared.
VisualReport evaluateVisualConsistency(const std::vector<ReconstructionRenders>& reconstructions,
                                       const std::string& images_folder, const std::string& masks_folder,
                                       const std::string& out_folder, const VisualParams& params = {});

}  // namespace mrc::eval
