// The paper's analysis of a study database (docs/study-statistics.md explains each statistic and
// its R equivalent):
//  - per room, and over all rooms with the room as a fixed term, for every item rated per
//    reconstruction: the cumulative link mixed model rating ~ condition (+ room) + (1|participant)
//    (stats/clmm.h), its Type II Wald test, the latent-scale pairwise contrasts with BH-adjusted p
//    and letters, and each condition's predicted response distribution and expected rating;
//  - the descriptive table of the per-room questionnaires' scores (TLX, SSQ, UMUX-LITE): n, mean,
//    SD, median and IQR per room and overall;
//  - objective measures per reconstruction (registration errors from the rooms' projects, or the
//    study's own "objective_measures" note), their Spearman correlation with each item's expected
//    ratings and the ΔRank of each reconstruction.
// What cannot be computed (too few participants, a condition nobody rated, a fit that does not
// converge) is named in `problem` / `notes` with its item and room; the rest is still computed.
#pragma once

#include "mrc/stats/clmm.h"
#include "mrc/stats/inference.h"
#include "mrc/stats/ordinal_table.h"
#include "mrc/study/database.h"

#include <nlohmann/json_fwd.hpp>

#include <map>
#include <string>
#include <vector>

namespace mrc::study {

struct AnalysisParams {
    int quadrature_nodes = 1;   // 1: Laplace, the paper's and ordinal's default; n > 1: AGQ
    double alpha = 0.05;        // letters and significance stars use BH-adjusted p < alpha
    int min_participants = 3;   // fewer participants with ratings: no model (a random intercept needs several groups)
    bool pooled_rooms = true;   // also one model over all rooms (room as a fixed term) when there are several
};

// The room of the model over all rooms.
inline constexpr const char* kAllRooms = "all rooms";

struct ItemAnalysis {
    std::string room;                      // a room id, or kAllRooms
    std::string questionnaire, item, text; // text: the item's English wording
    bool higher_is_better = true;
    Scale scale;
    std::vector<std::string> conditions;   // those rated, in the plan's order (the first the reference)
    std::vector<double> observed_mean;     // per condition: the mean of its ratings
    int participants = 0, ratings = 0;
    std::string problem;                   // why there is no model; empty when `fit` converged
    stats::OrdinalModel model;
    stats::ClmmFit fit;
    stats::WaldTest condition_test;        // Type II Wald χ² of the condition term
    std::vector<stats::WaldTest> tests;    // every term's (condition, and room when pooled)
    std::vector<stats::Contrast> contrasts;
    // Per condition, in `conditions` order: the probability of each scale point (0 for points
    // nobody used, which the model leaves out) and the expected rating with its 95 % CI.
    std::vector<stats::LevelPrediction> predictions;
    std::vector<std::string> letters;      // per condition; shared letter: not different at alpha
    bool ok() const { return problem.empty(); }
};

struct ScoreSummary {
    std::string room;  // a room id, or kAllRooms
    std::string questionnaire, score;
    int n = 0;
    double mean = 0, sd = 0, median = 0, q1 = 0, q3 = 0;  // quartiles as R's quantile(type = 7)
};

struct ObjectiveMeasure {
    std::string room, condition, metric;  // metric: "residual_median_cm", "within_2cm", ...
    double value = 0;
    bool higher_is_better = false;
    std::string source;                   // "project FILE, run N" or "simulated"
};

struct RankAgreement {
    std::string room, questionnaire, item, metric;
    int n = 0;                  // reconstructions with both
    stats::Spearman spearman;   // of the expected ratings and the metric, both oriented "higher is better"
};

struct RankDifference {
    std::string room, questionnaire, metric, condition;
    double subjective_rank = 0, objective_rank = 0, delta = 0;  // best-first; delta = subjective - objective
};

struct StudyAnalysis {
    std::string study, path;
    bool simulated = false;
    std::string simulated_with;  // "mrcompare study simulate, seed 1" when simulated
    std::map<std::string, std::string> questionnaire_titles;  // id -> English title
    std::vector<std::string> rooms, conditions;
    int participants_planned = 0, participants_answered = 0;
    std::int64_t answers = 0;
    AnalysisParams params;
    std::vector<ItemAnalysis> items;
    std::vector<ScoreSummary> scores;
    std::vector<ObjectiveMeasure> objective;
    std::vector<RankAgreement> agreement;
    std::vector<RankDifference> rank_differences;
    std::vector<std::string> notes;  // what could not be computed, one line each, naming item and room
};

StudyAnalysis analyseStudy(StudyDatabase& study, const AnalysisParams& params = {});

// Every number of the analysis (schema mrcompare.study-analysis/1).
nlohmann::json toJson(const StudyAnalysis& analysis);

// The registration measures of each condition's reconstruction in a room's project: from the
// latest run whose source is the condition's asset, its residuals' median (cm) and share within
// 2 cm, its inlier RMSE (cm) and fitness. Problems (no project, no run) go to `notes`.
std::vector<ObjectiveMeasure> objectiveMeasuresFromProject(const Room& room, std::vector<std::string>& notes);

// R's quantile(x, p, type = 7); x need not be sorted. NaN for an empty x.
double quantileType7(std::vector<double> x, double p);

}  // namespace mrc::study
