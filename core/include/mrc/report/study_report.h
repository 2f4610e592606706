// The study report as HTML (printed to PDF by mrcompare-pdf, as the registration report is):
// the paper's results section for a study database. First page: the study, and a banner when its
// data are simulated. Then, per room and over all rooms, each per-reconstruction questionnaire's
// figure (predicted answer distributions, expected ratings with 95 % CIs, letters) and omnibus
// table; the TLX / SSQ / UMUX-LITE table; the registration measures, Spearman table and ΔRank
// heatmaps; and the pairwise contrasts as an appendix. What could not be computed is listed with
// its item and room, and the rest is shown. Pictures go to NAME_files/ beside the page.
#pragma once

#include "mrc/study/analysis.h"

#include <string>
#include <vector>

namespace mrc::report {

struct StudyReportOutcome {
    std::vector<std::string> pictures;  // paths written
};

// Throws FileError when the page or a picture cannot be written.
StudyReportOutcome writeStudyReport(const study::StudyAnalysis& analysis, const std::string& html_path);

}  // namespace mrc::report
