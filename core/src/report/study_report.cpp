#include "mrc/report/study_report.h"

#include "html.h"
#include "study_figures.h"
#include "mrc/util/atomic_file.h"
#include "mrc/util/error.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

namespace mrc::report {
namespace {

namespace fs = std::filesystem;
using html::escape;
using html::fixed;
using study::ItemAnalysis;
using study::StudyAnalysis;

// R's significance codes.
std::string stars(double p) {
    if (!(p >= 0)) return "";
    return p < 0.001 ? "***" : p < 0.01 ? "**" : p < 0.05 ? "*" : p < 0.1 ? "." : "";
}

std::string pValue(double p) {
    if (!std::isfinite(p)) return "&ndash;";
    return p < 0.001 ? "&lt; 0.001" : fixed(p, 3);
}

std::string scientific(double v) {  // 1.2e-07
    char text[32];
    std::snprintf(text, sizeof text, "%.1e", v);
    return text;
}

std::string pValuePlain(double p) { return !std::isfinite(p) ? "-" : p < 0.001 ? "p < .001" : "p = " + fixed(p, 3); }

std::string roomTitle(const std::string& room) { return room == study::kAllRooms ? "All rooms" : "Room " + room; }

std::string cell(const std::string& text, bool right = false) {
    return std::string("<td") + (right ? " align=\"right\"" : "") + " style=\"padding: 1px 6px;\">" + text + "</td>";
}
std::string head(const std::string& text) { return "<th style=\"padding: 1px 6px; background-color:#e8e8e8;\">" + text + "</th>"; }
constexpr const char* kTable = "<table cellspacing=\"0\" cellpadding=\"2\" border=\"1\" style=\"border-collapse: collapse; border-color:#bbbbbb;\">\n";

// The scale's points as participants saw them (a bipolar item shows -3..+3).
std::vector<std::string> pointLabels(const study::Scale& scale) {
    std::vector<std::string> labels;
    for (int k = 0; k < scale.points(); ++k) {
        const double shown = scale.value(k) + scale.display_offset;
        char text[32];
        std::snprintf(text, sizeof text, shown > 0 && scale.display_offset != 0 ? "+%g" : "%g", shown);
        labels.push_back(text);
    }
    return labels;
}

double toIndex(const study::Scale& scale, double value) { return (value - scale.min) / scale.step; }

figures::RatingPanel panelOf(const ItemAnalysis& item) {
    figures::RatingPanel p;
    p.title = item.item;
    p.point_labels = pointLabels(item.scale);
    if (!item.ok()) {
        p.problem = item.problem;
        return p;
    }
    p.subtitle = "chi2(" + std::to_string(item.condition_test.df) + ") = " + fixed(item.condition_test.chi_square, 2) + ", " +
                 pValuePlain(item.condition_test.p) + " " + stars(item.condition_test.p) + (item.higher_is_better ? "" : "   (lower is better)");
    p.conditions = item.conditions;
    p.letters = item.letters;
    for (const auto& prediction : item.predictions) {
        p.probabilities.push_back(prediction.probabilities);
        p.expected.push_back(toIndex(item.scale, prediction.expected));
        p.ci_low.push_back(toIndex(item.scale, std::max(prediction.ci_low, item.scale.min)));
        p.ci_high.push_back(toIndex(item.scale, std::min(prediction.ci_high, item.scale.max)));
    }
    return p;
}

std::string scoreName(const std::string& score) {
    static const std::map<std::string, std::string> names = {
        {"raw_tlx", "Raw TLX (0-100)"},
        {"weighted_tlx", "Weighted TLX (0-100)"},
        {"mental", "Mental demand"},
        {"physical", "Physical demand"},
        {"temporal", "Temporal demand"},
        {"performance", "Performance"},
        {"effort", "Effort"},
        {"frustration", "Frustration"},
        {"ssq_nausea", "SSQ nausea"},
        {"ssq_oculomotor", "SSQ oculomotor"},
        {"ssq_disorientation", "SSQ disorientation"},
        {"ssq_total", "SSQ total"},
        {"umux_lite", "UMUX-LITE (0-100)"},
        {"sus_equivalent", "SUS equivalent (0.65 UMUX-LITE + 22.9)"},
        {"sus_equivalent_unvalidated_scale", "SUS equivalent (scale not the validated 1-7)"}};
    auto it = names.find(score);
    return it == names.end() ? score : it->second;
}

std::string metricName(const std::string& metric) {
    static const std::map<std::string, std::string> names = {{"residual_median_cm", "residual median, cm"},
                                                             {"within_2cm", "share within 2 cm"},
                                                             {"inlier_rmse_cm", "inlier RMSE, cm"},
                                                             {"fitness", "fitness"},
                                                             {"psnr_db", "PSNR, dB"},
                                                             {"ssim", "SSIM"},
                                                             {"ms_ssim", "MS-SSIM"},
                                                             {"flip", "FLIP"},
                                                             {"aruco_translation_cm", "ArUco ‖Δp‖, cm"},
                                                             {"aruco_rotation_deg", "ArUco |Δθ|, °"}};
    auto it = names.find(metric);
    return it == names.end() ? metric : it->second;
}

std::string asciiMetric(const std::string& metric) {
    static const std::map<std::string, std::string> names = {
        {"residual_median_cm", "median cm"}, {"within_2cm", "within 2cm"}, {"inlier_rmse_cm", "RMSE cm"}, {"fitness", "fitness"},
        {"psnr_db", "PSNR"}, {"ssim", "SSIM"}, {"ms_ssim", "MS-SSIM"}, {"flip", "FLIP"}, {"aruco_translation_cm", "ArUco cm"},
        {"aruco_rotation_deg", "ArUco deg"}};
    auto it = names.find(metric);
    return it == names.end() ? metric : it->second;
}

// A questionnaire's per-item section in one room: the figure, then the omnibus table.
void itemSection(std::ostringstream& page, const std::vector<const ItemAnalysis*>& items, const std::string& figure_file,
                 const std::string& folder_name, std::vector<std::string>& pictures, const fs::path& folder) {
    std::vector<figures::RatingPanel> panels;
    for (const ItemAnalysis* item : items) panels.push_back(panelOf(*item));
    figures::writeRatingPanels((folder / figure_file).string(), panels, 2);
    pictures.push_back((folder / figure_file).string());
    page << html::picture(folder_name, figure_file,
                          "Predicted answers per reconstruction (cells: % of answers the model expects), the expected rating (dot) with its "
                          "95 % CI (bar), and letters: reconstructions sharing a letter do not differ (BH-adjusted p ≥ 0.05)",
                          900);
    page << kTable << "<tr>" << head("item") << head("n") << head("df") << head("Wald χ²") << head("p") << head("") << head("σ participant")
         << head("logLik") << head("AIC") << "</tr>\n";
    for (const ItemAnalysis* item : items) {
        page << "<tr>" << cell(escape(item->item));
        if (!item->ok()) {
            page << cell(std::to_string(item->ratings), true) << "<td colspan=\"7\" style=\"padding: 1px 6px; color:#a04000;\">" << escape(item->problem)
                 << "</td></tr>\n";
            continue;
        }
        const auto& t = item->condition_test;
        page << cell(std::to_string(item->ratings), true) << cell(std::to_string(t.df), true) << cell(fixed(t.chi_square, 2), true)
             << cell(pValue(t.p), true) << cell(stars(t.p)) << cell(item->fit.sigma_at_zero ? std::string("0 (boundary)") : fixed(item->fit.sigma, 3), true) << cell(fixed(item->fit.log_likelihood, 2), true)
             << cell(fixed(item->fit.aic, 2), true) << "</tr>\n";
    }
    page << "</table>\n";
}

}  // namespace

StudyReportOutcome writeStudyReport(const StudyAnalysis& a, const std::string& html_path) {
    StudyReportOutcome outcome;
    const fs::path html_file(html_path);
    const std::string folder_name = html_file.stem().string() + "_files";
    const fs::path folder = html_file.parent_path() / folder_name;
    std::error_code error;
    fs::create_directories(folder, error);
    if (error) throw FileError(folder.string(), "cannot create the pictures' folder: " + error.message());

    std::ostringstream page;
    const std::time_t now = std::time(nullptr);
    char stamp[64];
    std::strftime(stamp, sizeof stamp, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    page << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>Study report</title></head>\n"
         << "<body style=\"font-family: sans-serif; font-size: 9pt;\">\n"
         << "<h1>Study report: " << escape(a.study) << "</h1>\n<p>MR-Compare Studio, " << stamp << "; " << escape(a.path) << "</p>\n";
    if (a.simulated)
        page << "<table width=\"100%\" cellpadding=\"8\" style=\"background-color:#f4c7c3;\"><tr><td><span style=\"font-size:14pt;\"><b>"
             << "Simulated data</b></span><br>No person gave these answers: they were made by " << escape(a.simulated_with)
             << " from a model with known effects, and the registration measures are simulated too. The report shows what the analysis "
             << "does; it is not a finding.</td></tr></table>\n";

    // The study at a glance.
    std::string conditions;
    for (std::size_t k = 0; k < a.conditions.size(); ++k) conditions += (k ? ", " : "") + escape(a.conditions[k]) + (k == 0 ? " (reference)" : "");
    std::string rooms;
    for (std::size_t k = 0; k < a.rooms.size(); ++k) rooms += (k ? ", " : "") + escape(a.rooms[k]);
    page << "<h2>The study</h2>\n<table cellpadding=\"2\">\n"
         << "<tr><td>Reconstructions</td><td>" << conditions << "</td></tr>\n"
         << "<tr><td>Rooms</td><td>" << rooms << "</td></tr>\n"
         << "<tr><td>Participants</td><td>" << a.participants_answered << " answered (" << a.participants_planned << " planned)</td></tr>\n"
         << "<tr><td>Answers</td><td>" << a.answers << "</td></tr>\n</table>\n"
         << "<p>Each item rated per reconstruction is analysed with a cumulative link mixed model (logit link, flexible thresholds): "
         << "<i>rating ~ reconstruction + (1 | participant)</i> in each room, and <i>rating ~ reconstruction + room + (1 | participant)</i> "
         << "over all rooms, fitted by "
         << (a.params.quadrature_nodes > 1 ? "adaptive Gauss-Hermite quadrature with " + std::to_string(a.params.quadrature_nodes) + " nodes"
                                           : std::string("the Laplace approximation"))
         << " (R: <tt>ordinal::clmm</tt>). The omnibus test is the Type II Wald χ² of the reconstruction term; pairs are compared on "
         << "the latent scale with Benjamini-Hochberg adjusted p-values (R: <tt>emmeans</tt>, <tt>p.adjust</tt>), and the letters are "
         << "multcompView's compact letter display at α = " << fixed(a.params.alpha, 2)
         << ". Predicted answers and expected ratings are at the average participant (random effect 0)"
         << (a.rooms.size() > 1 ? ", over all rooms averaged over the rooms" : "") << ". Significance: *** p &lt; 0.001, ** p &lt; 0.01, * p &lt; 0.05, . p &lt; 0.1.</p>\n";
    // The omnibus tests at a glance: where the reconstructions differ, and which was rated best.
    std::vector<std::string> glance_rooms = a.rooms;
    if (std::any_of(a.items.begin(), a.items.end(), [](const ItemAnalysis& i) { return i.room == study::kAllRooms; }))
        glance_rooms.push_back(study::kAllRooms);
    if (!a.items.empty()) {
        page << "<h3>Omnibus tests at a glance</h3>\n<p>Wald χ² of the reconstruction term per item and room, with the reconstruction "
                "rated best (highest expected rating; lowest where lower is better).</p>\n"
             << kTable << "<tr>" << head("item");
        for (const auto& room : glance_rooms) page << head(escape(room == study::kAllRooms ? "all rooms" : room));
        page << "</tr>\n";
        std::vector<std::pair<std::string, std::string>> rows;
        for (const ItemAnalysis& i : a.items)
            if (std::find(rows.begin(), rows.end(), std::make_pair(i.questionnaire, i.item)) == rows.end()) rows.emplace_back(i.questionnaire, i.item);
        for (const auto& [questionnaire, name] : rows) {
            page << "<tr>" << cell(escape(name));
            for (const auto& room : glance_rooms) {
                auto it = std::find_if(a.items.begin(), a.items.end(),
                                       [&](const ItemAnalysis& i) { return i.room == room && i.questionnaire == questionnaire && i.item == name; });
                if (it == a.items.end() || !it->ok()) {
                    page << cell("<span style=\"color:#a04000;\">" + std::string(it == a.items.end() ? "&ndash;" : "no model") + "</span>");
                    continue;
                }
                std::size_t best = 0;
                for (std::size_t c = 1; c < it->predictions.size(); ++c)
                    if (it->higher_is_better ? it->predictions[c].expected > it->predictions[best].expected
                                             : it->predictions[c].expected < it->predictions[best].expected)
                        best = c;
                page << cell(fixed(it->condition_test.chi_square, 1) + " " + stars(it->condition_test.p) + "<br><small>" + escape(it->conditions[best]) +
                             "</small>");
            }
            page << "</tr>\n";
        }
        page << "</table>\n";
    }
    if (!a.notes.empty()) {
        page << "<h3>What could not be computed</h3>\n<ul>\n";
        for (const auto& note : a.notes) page << "<li>" << escape(note) << "</li>\n";
        page << "</ul>\n";
    }

    // Per room (then all rooms): each per-reconstruction questionnaire.
    std::vector<std::string> rooms_shown = a.rooms;
    if (std::any_of(a.items.begin(), a.items.end(), [](const ItemAnalysis& i) { return i.room == study::kAllRooms; }))
        rooms_shown.push_back(study::kAllRooms);
    for (std::size_t r = 0; r < rooms_shown.size(); ++r) {
        const std::string& room = rooms_shown[r];
        std::vector<std::string> questionnaires;
        for (const ItemAnalysis& i : a.items)
            if (i.room == room && std::find(questionnaires.begin(), questionnaires.end(), i.questionnaire) == questionnaires.end())
                questionnaires.push_back(i.questionnaire);
        for (std::size_t q = 0; q < questionnaires.size(); ++q) {
            std::vector<const ItemAnalysis*> items;
            for (const ItemAnalysis& i : a.items)
                if (i.room == room && i.questionnaire == questionnaires[q]) items.push_back(&i);
            const auto title = a.questionnaire_titles.count(questionnaires[q]) ? a.questionnaire_titles.at(questionnaires[q]) : questionnaires[q];
            page << "<h2 style=\"page-break-before: always;\">" << escape(roomTitle(room)) << ": " << escape(title) << "</h2>\n";
            itemSection(page, items, "ratings_" + std::to_string(r + 1) + "_" + std::to_string(q + 1) + ".png", folder_name, outcome.pictures, folder);
        }
    }

    // The questionnaires asked after each room.
    page << "<h2 style=\"page-break-before: always;\">Workload, simulator sickness and usability</h2>\n";
    if (a.scores.empty()) {
        page << "<p>No complete TLX, SSQ or UMUX-LITE answers yet (a score needs every item of its questionnaire).</p>\n";
    } else {
        std::vector<std::string> rooms_with = a.rooms;
        rooms_with.push_back(study::kAllRooms);
        page << "<p>Per room and overall: mean ± SD, then median [Q1, Q3] (R's <tt>quantile</tt> type 7) and the number of "
             << "participant-room scores. TLX subscales and the raw TLX are on 0-100 (an answer on the paper's 0-10 scale times 10; "
             << "divide by 10 for the 0-10 figures).</p>\n"
             << kTable << "<tr>" << head("score");
        for (const auto& room : rooms_with) page << head(escape(room == study::kAllRooms ? "all rooms" : room));
        page << "</tr>\n";
        std::vector<std::pair<std::string, std::string>> names;
        for (const auto& s : a.scores)
            if (std::find(names.begin(), names.end(), std::make_pair(s.questionnaire, s.score)) == names.end()) names.emplace_back(s.questionnaire, s.score);
        for (const auto& [questionnaire, score] : names) {
            page << "<tr>" << cell(escape(scoreName(score)));
            for (const auto& room : rooms_with) {
                auto it = std::find_if(a.scores.begin(), a.scores.end(),
                                       [&](const study::ScoreSummary& s) { return s.room == room && s.questionnaire == questionnaire && s.score == score; });
                if (it == a.scores.end()) {
                    page << cell("&ndash;");
                    continue;
                }
                page << cell(fixed(it->mean, 1) + " ± " + (std::isfinite(it->sd) ? fixed(it->sd, 1) : std::string("&ndash;")) + "<br>" +
                                 fixed(it->median, 1) + " [" + fixed(it->q1, 1) + ", " + fixed(it->q3, 1) + "] (" + std::to_string(it->n) + ")",
                             true);
            }
            page << "</tr>\n";
        }
        page << "</table>\n";
    }

    // Subjective against objective.
    page << "<h2 style=\"page-break-before: always;\">Subjective ratings and objective measures</h2>\n";
    if (a.objective.empty()) {
        page << "<p>No objective measures: the rooms' projects hold no registration of the reconstructions (register each "
                "reconstruction to the room's scan in the studio and save the project), so there is no Spearman table or ΔRank.</p>\n";
    } else {
        std::vector<std::string> metrics;
        for (const auto& m : a.objective)
            if (std::find(metrics.begin(), metrics.end(), m.metric) == metrics.end()) metrics.push_back(m.metric);
        std::set<std::string> sources;
        for (const auto& m : a.objective) sources.insert(m.source);
        page << "<p>Measures per reconstruction (from: ";
        for (auto it = sources.begin(); it != sources.end(); ++it) page << (it == sources.begin() ? "" : "; ") << escape(*it);
        page << "). Spearman's ρ compares each item's expected ratings with a measure over the reconstructions, both turned so that "
                "higher is better: ρ &gt; 0 means participants rated higher what the measure finds better. With up to 12 "
                "reconstructions the p-value is exact (the permutation distribution). ΔRank = subjective rank − objective rank "
                "(1 = best): negative where participants ranked a reconstruction better than the measure does.</p>\n";
        for (std::size_t r = 0; r < a.rooms.size(); ++r) {
            const std::string& room = a.rooms[r];
            page << "<h3>" << escape(roomTitle(room)) << "</h3>\n" << kTable << "<tr>" << head("reconstruction");
            for (const auto& m : metrics) page << head(escape(metricName(m)));
            page << "</tr>\n";
            for (const auto& c : a.conditions) {
                page << "<tr>" << cell(escape(c));
                for (const auto& metric : metrics) {
                    auto it = std::find_if(a.objective.begin(), a.objective.end(),
                                           [&](const study::ObjectiveMeasure& m) { return m.room == room && m.condition == c && m.metric == metric; });
                    page << cell(it == a.objective.end() ? "&ndash;" : fixed(it->value, metric == "residual_median_cm" || metric == "inlier_rmse_cm" || metric == "psnr_db" || metric.rfind("aruco_", 0) == 0 ? 2 : 3), true);
                }
                page << "</tr>\n";
            }
            page << "</table>\n";
            // Spearman: table and its heatmap.
            std::vector<const study::RankAgreement*> agreements;
            for (const auto& g : a.agreement)
                if (g.room == room) agreements.push_back(&g);
            if (agreements.empty()) {
                page << "<p>No item and measure share three reconstructions here: no correlation.</p>\n";
                continue;
            }
            std::vector<std::string> item_rows;
            for (const auto* g : agreements)
                if (std::find(item_rows.begin(), item_rows.end(), g->questionnaire + "/" + g->item) == item_rows.end())
                    item_rows.push_back(g->questionnaire + "/" + g->item);
            figures::SignedHeatmap rho;
            rho.title = "Spearman rho, " + room + ": item ratings against objective measures";
            rho.caption = "rho > 0: rated higher where the measure is better; * exact p < .05";
            rho.limit = 1.0;
            rho.column_labels.clear();
            for (const auto& m : metrics) rho.column_labels.push_back(asciiMetric(m));
            page << "<p></p>" << kTable << "<tr>" << head("item");
            for (const auto& m : metrics) page << head(escape(metricName(m)));
            page << "</tr>\n";
            for (const auto& row : item_rows) {
                rho.row_labels.push_back(row.substr(row.find('/') + 1));
                rho.values.emplace_back();
                rho.cell_text.emplace_back();
                page << "<tr>" << cell(escape(row));
                for (const auto& metric : metrics) {
                    auto it = std::find_if(agreements.begin(), agreements.end(),
                                           [&](const study::RankAgreement* g) { return g->questionnaire + "/" + g->item == row && g->metric == metric; });
                    if (it == agreements.end()) {
                        page << cell("&ndash;");
                        rho.values.back().push_back(std::nan(""));
                        rho.cell_text.back().emplace_back();
                        continue;
                    }
                    const auto& s = (*it)->spearman;
                    page << cell("ρ = " + fixed(s.rho, 2) + ", p = " + fixed(s.p, 3) + (s.exact ? "" : " (approx.)") + " " + stars(s.p), true);
                    rho.values.back().push_back(s.rho);
                    rho.cell_text.back().push_back(fixed(s.rho, 2) + (s.p < 0.05 ? "*" : ""));
                }
                page << "</tr>\n";
            }
            page << "</table>\n";
            const std::string rho_file = "spearman_" + std::to_string(r + 1) + ".png";
            figures::writeSignedHeatmap((folder / rho_file).string(), rho);
            outcome.pictures.push_back((folder / rho_file).string());
            page << html::picture(folder_name, rho_file, "Spearman's ρ per item and measure, " + roomTitle(room), 560);
            // ΔRank per questionnaire.
            std::vector<std::string> questionnaires;
            for (const auto& d : a.rank_differences)
                if (d.room == room && std::find(questionnaires.begin(), questionnaires.end(), d.questionnaire) == questionnaires.end())
                    questionnaires.push_back(d.questionnaire);
            for (std::size_t q = 0; q < questionnaires.size(); ++q) {
                figures::SignedHeatmap delta;
                const auto title = a.questionnaire_titles.count(questionnaires[q]) ? a.questionnaire_titles.at(questionnaires[q]) : questionnaires[q];
                delta.title = "Delta rank, " + room + ": " + questionnaires[q] + " against each measure";
                delta.caption = "subjective rank - objective rank (1 = best); < 0: rated better than measured";
                delta.limit = std::max<double>(1.0, static_cast<double>(a.conditions.size()) - 1.0);
                for (const auto& m : metrics) delta.column_labels.push_back(asciiMetric(m));
                for (const auto& c : a.conditions) {
                    delta.row_labels.push_back(c);
                    delta.values.emplace_back();
                    delta.cell_text.emplace_back();
                    for (const auto& metric : metrics) {
                        auto it = std::find_if(a.rank_differences.begin(), a.rank_differences.end(), [&](const study::RankDifference& d) {
                            return d.room == room && d.questionnaire == questionnaires[q] && d.metric == metric && d.condition == c;
                        });
                        delta.values.back().push_back(it == a.rank_differences.end() ? std::nan("") : it->delta);
                        // Whole ranks as whole numbers; ties share half ranks.
                        const double v = delta.values.back().back();
                        delta.cell_text.back().push_back(!std::isfinite(v) ? "" : std::fabs(v - std::round(v)) < 1e-9 ? fixed(v, 0) : fixed(v, 1));
                    }
                }
                const std::string file = "delta_rank_" + std::to_string(r + 1) + "_" + std::to_string(q + 1) + ".png";
                figures::writeSignedHeatmap((folder / file).string(), delta);
                outcome.pictures.push_back((folder / file).string());
                page << html::picture(folder_name, file,
                                      "ΔRank, " + roomTitle(room) + ": reconstructions ranked by the mean expected rating of " + title +
                                          " (each item on its scale's 0-1, turned where lower is better) against each measure",
                                      560);
            }
        }
    }

    // Appendix: every pairwise contrast and each model's fit.
    page << "<h2 style=\"page-break-before: always;\">Appendix: pairwise contrasts</h2>\n"
         << "<p>Latent-scale differences (first minus second), their odds ratios with 95 % CIs, and BH-adjusted p-values over each "
            "item's pairs. The fit line gives the iterations, the largest gradient component and the Hessian's condition number.</p>\n";
    for (const ItemAnalysis& item : a.items) {
        if (!item.ok()) continue;
        page << "<h4>" << escape(roomTitle(item.room)) << ", " << escape(item.questionnaire + "/" + item.item) << "</h4>\n"
             << "<p><small>" << escape(item.text) << "<br>" << item.ratings << " ratings from " << item.participants << " participants; σ "
             << fixed(item.fit.sigma, 3) << ", logLik " << fixed(item.fit.log_likelihood, 3) << ", AIC " << fixed(item.fit.aic, 2) << "; "
             << item.fit.iterations << " iterations, gradient " << scientific(item.fit.gradient_norm) << ", condition "
             << scientific(item.fit.hessian_condition)
             << "</small></p>\n"
             << kTable << "<tr>" << head("contrast") << head("estimate") << head("SE") << head("z") << head("odds ratio [95 % CI]") << head("p")
             << head("p (BH)") << head("") << "</tr>\n";
        for (const auto& c : item.contrasts)
            page << "<tr>" << cell(escape(c.first + " − " + c.second)) << cell(fixed(c.estimate, 3), true) << cell(fixed(c.se, 3), true)
                 << cell(fixed(c.z, 2), true)
                 << cell(fixed(c.odds_ratio, 2) + " [" + fixed(std::exp(c.ci_low), 2) + ", " + fixed(std::exp(c.ci_high), 2) + "]", true)
                 << cell(pValue(c.p), true) << cell(pValue(c.p_adjusted), true) << cell(stars(c.p_adjusted)) << "</tr>\n";
        page << "</table>\n";
    }
    page << "</body></html>\n";
    writeFileAtomically(html_path, [&](std::ostream& out) { out << page.str(); });
    return outcome;
}

}  // namespace mrc::report
