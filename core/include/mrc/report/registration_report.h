// The registration report as HTML: inputs, verdict and metrics, the overlay and residual-map
// pictures, the residual histogram, the fine stage's convergence, and every parameter. Pictures
// are PNG files in a folder beside the page (<name>_files/), rendered offscreen (headless OpenGL);
// the page is laid out for printing, one topic per page, so Qt's HTML printing makes the PDF.
#pragma once

#include "mrc/model/scene.h"
#include "mrc/report/report_language.h"

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

namespace mrc::report {

struct ReportOptions {
    int picture_width_px = 1200, picture_height_px = 800;
    double residual_range_m = 0.05;  // the residual map's colour ramp ends here
    ReportLanguage language;         // English unless the caller translates (the studio does)
};

struct ReportInputs {
    const AssetData* source = nullptr;  // the source and target data, for the pictures and the
    const AssetData* target = nullptr;  // residuals; null: the report says why they are missing
    std::vector<std::string> notes;     // shown at the top (e.g. "the source file changed since")
};

struct ReportOutcome {
    std::vector<std::string> pictures;  // paths written
    std::vector<std::string> warnings;  // e.g. no OpenGL here: the overlay picture is missing
};

// `document`: a registration result document (schema mrcompare.registration/1). Throws
// ParameterError for another schema, FileError when the page or a picture cannot be written.
ReportOutcome writeRegistrationReport(const nlohmann::json& document, const ReportInputs& inputs, const std::string& html_path,
                                      const ReportOptions& options = {});

}  // namespace mrc::report
