// The analysis of a study file and its report (core/include/mrc/study/analysis.h,
// mrc/report/study_report.h), on simulated studies whose effects are known.
#include "test_helpers.h"

#include "mrc/cli/cli.h"
#include "mrc/report/study_report.h"
#include "mrc/study/analysis.h"
#include "mrc/study/export.h"
#include "mrc/study/simulated_study.h"
#include "mrc/util/error.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace mrc::study {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const ItemAnalysis& itemOf(const StudyAnalysis& a, const std::string& room, const std::string& item) {
    for (const ItemAnalysis& i : a.items)
        if (i.room == room && i.item == item) return i;
    throw std::runtime_error("no item " + item + " in " + room);
}

std::size_t indexOf(const std::vector<std::string>& list, const std::string& value) {
    return static_cast<std::size_t>(std::find(list.begin(), list.end(), value) - list.begin());
}

bool shareALetter(const std::string& a, const std::string& b) { return a.find_first_of(b) != std::string::npos; }

// A simulated study (30 participants, 5 reconstructions, 3 rooms): the analysis finds the order
// the simulator put in, says the best and worst differ, and fills every table.
TEST(StudyAnalysis, RecoversTheSimulatedOrderOfReconstructions) {
    const std::string dir = test::tempDir("study_analysis_recovers");
    SimulatedStudyRequest request;
    request.seed = 4;
    const std::int64_t answers = writeSimulatedStudy(dir + "/sim.mrcstudy", request);
    EXPECT_EQ(answers, 30 * 3 * (5 * (8 + 4) + 6 + 15 + 16 + 2));
    StudyDatabase db(dir + "/sim.mrcstudy");
    const StudyAnalysis a = analyseStudy(db);
    EXPECT_TRUE(a.simulated);
    EXPECT_EQ(a.simulated_with, "mrcompare study simulate, seed 4");
    EXPECT_EQ(a.participants_answered, 30);
    EXPECT_TRUE(a.notes.empty()) << a.notes.front();
    ASSERT_EQ(a.items.size(), 12u * 4u);  // 12 items in 3 rooms and over all rooms
    for (const ItemAnalysis& i : a.items) EXPECT_TRUE(i.ok()) << i.room << " " << i.item << ": " << i.problem;

    // Over all rooms: visual clarity's expected ratings rise with the simulated visual quality.
    const ItemAnalysis& clarity = itemOf(a, kAllRooms, "visual_clarity");
    ASSERT_EQ(clarity.conditions, request.conditions);
    std::vector<double> expected;
    for (const auto& p : clarity.predictions) expected.push_back(p.expected);
    EXPECT_GT(stats::spearman(expected, request.visual_quality).rho, 0.85);
    EXPECT_LT(clarity.condition_test.p, 1e-4);
    EXPECT_EQ(clarity.condition_test.df, 4);
    EXPECT_EQ(clarity.tests.size(), 2u);  // condition and room
    const std::size_t best = indexOf(request.conditions, "postshot"), worst = indexOf(request.conditions, "polycam");
    EXPECT_FALSE(shareALetter(clarity.letters[best], clarity.letters[worst])) << clarity.letters[best] << " " << clarity.letters[worst];
    EXPECT_EQ(clarity.contrasts.size(), 10u);
    for (const auto& p : clarity.predictions) {
        ASSERT_EQ(p.probabilities.size(), 7u);
        double sum = 0;
        for (double v : p.probabilities) sum += v;
        EXPECT_NEAR(sum, 1.0, 1e-9);
        EXPECT_LT(p.ci_low, p.expected);
        EXPECT_GT(p.ci_high, p.expected);
    }
    // A misalignment item runs the other way: the best-registered reconstruction is rated least shifted.
    const ItemAnalysis& shift = itemOf(a, kAllRooms, "translation_misalignment");
    EXPECT_FALSE(shift.higher_is_better);
    const std::size_t registered_best = indexOf(request.conditions, "splatfacto-mcmc");
    const std::size_t registered_worst = indexOf(request.conditions, "polycam");
    EXPECT_LT(shift.predictions[registered_best].expected, shift.predictions[registered_worst].expected);

    // Scores: every participant-room has each score; TLX on 0-100, SSQ at or above 0.
    std::map<std::string, int> overall;
    for (const ScoreSummary& s : a.scores)
        if (s.room == kAllRooms) overall[s.score] = s.n;
    for (const char* score : {"raw_tlx", "weighted_tlx", "ssq_total", "ssq_nausea", "umux_lite", "sus_equivalent_unvalidated_scale"})
        EXPECT_EQ(overall[score], 90) << score;
    for (const ScoreSummary& s : a.scores) {
        EXPECT_LE(s.q1, s.median);
        EXPECT_LE(s.median, s.q3);
        if (s.score == "raw_tlx") {
            EXPECT_TRUE(s.mean > 10 && s.mean < 90) << s.mean;
        }
    }
    // Objective measures (simulated) and their agreement with the ratings: the alignment items
    // follow the registration measures.
    EXPECT_EQ(a.objective.size(), 3u * 5u * 4u);
    int agreeing = 0, alignment = 0;
    for (const RankAgreement& r : a.agreement) {
        EXPECT_EQ(r.n, 5);
        EXPECT_TRUE(r.spearman.exact);
        if (r.questionnaire == "alignment" && r.metric == "residual_median_cm") {
            ++alignment;
            agreeing += r.spearman.rho > 0 ? 1 : 0;
        }
    }
    EXPECT_EQ(alignment, 3 * 4);
    EXPECT_GE(agreeing, 10) << "of 12 alignment items x rooms, rated better where the residuals are smaller";
    EXPECT_EQ(a.rank_differences.size(), 3u * 2u * 4u * 5u);  // rooms x questionnaires x metrics x reconstructions
    for (const RankDifference& d : a.rank_differences) EXPECT_DOUBLE_EQ(d.delta, d.subjective_rank - d.objective_rank);
    // The JSON has every number.
    const json doc = toJson(a);
    EXPECT_EQ(doc["schema"], "mrcompare.study-analysis/1");
    EXPECT_EQ(doc["items"].size(), 48u);
    EXPECT_EQ(doc["items"][0]["predictions"].size(), 5u);
}

// The numbers in the report are R's: one room's item, exported as the tidy CSV a researcher
// would take to R, fitted by R's clmm, gives the same Wald χ², σ, logLik and BH-adjusted p.
TEST(StudyAnalysis, OneItemMatchesRsClmmOnTheExportedCsv) {
    MRC_REQUIRE_R_ORDINAL();
    const std::string dir = test::tempDir("study_analysis_vs_r");
    SimulatedStudyRequest request;
    request.seed = 7;
    request.participants = 20;
    request.rooms = {"office"};
    writeSimulatedStudy(dir + "/sim.mrcstudy", request);
    StudyDatabase db(dir + "/sim.mrcstudy");
    exportCsv(db, dir + "/csv");
    const StudyAnalysis a = analyseStudy(db);
    const ItemAnalysis& item = itemOf(a, "office", "depth");
    ASSERT_TRUE(item.ok()) << item.problem;
    std::istringstream in(test::runRscript(dir, "suppressMessages(library(ordinal))\n"
                                     "d <- read.csv('" + dir + "/csv/answers.csv')\n"
                                     "d <- d[d$room == 'office' & d$item == 'depth', ]\n"
                                     "d$rating <- factor(d$value, ordered = TRUE)\n"
                                     "d$condition <- factor(d$condition, levels = c('splatfacto', 'splatfacto-mcmc', 'scaniverse', 'postshot', 'polycam'))\n"
                                     "d$participant <- factor(d$participant)\n"
                                     "m <- clmm(rating ~ condition + (1|participant), data = d)\n"
                                     "V <- vcov(m); cf <- coef(m); b <- grep('^condition', names(cf))\n"
                                     "cat(format(as.numeric(t(cf[b]) %*% solve(V[b, b]) %*% cf[b]), digits = 15),\n"
                                     "    format(as.numeric(attr(VarCorr(m)$participant, 'stddev')), digits = 15),\n"
                                     "    format(as.numeric(logLik(m)), digits = 15), nrow(d), '\\n')\n"
                                     "beta <- c(0, cf[b]); Vb <- matrix(0, 5, 5); Vb[-1, -1] <- V[b, b]; p <- c()\n"
                                     "for (i in 1:4) for (j in (i + 1):5) { L <- rep(0, 5); L[i] <- 1; L[j] <- -1\n"
                                     "  p <- c(p, 2 * pnorm(-abs(sum(L * beta) / sqrt(drop(t(L) %*% Vb %*% L))))) }\n"
                                     "cat(format(p.adjust(p, 'BH'), digits = 15), '\\n')\n"));
    double wald = 0, sigma = 0, loglik = 0, rows = 0;
    in >> wald >> sigma >> loglik >> rows;
    EXPECT_EQ(rows, item.ratings);
    EXPECT_NEAR(item.condition_test.chi_square / wald, 1.0, 2e-3);
    EXPECT_NEAR(item.fit.sigma / sigma, 1.0, 2e-3);
    EXPECT_NEAR(item.fit.log_likelihood, loglik, 2e-3);
    std::vector<double> bh;
    for (double p; in >> p;) bh.push_back(p);
    ASSERT_EQ(bh.size(), item.contrasts.size());
    for (std::size_t c = 0; c < bh.size(); ++c) EXPECT_NEAR(item.contrasts[c].p_adjusted / bh[c], 1.0, 5e-3) << "pair " << c;
}

// Too few participants, a condition nobody rated, ratings all alike: each item says why, by name,
// and what can be computed still is.
TEST(StudyAnalysis, SaysWhatCannotBeComputedAndComputesTheRest) {
    const std::string dir = test::tempDir("study_analysis_problems");
    PlanRequest request;
    request.conditions = {"a", "b", "c"};
    request.rooms = {{"lab", "", {}}};
    request.participants = 4;
    StudyDatabase::create(dir + "/s.mrcstudy", makePlan(request));
    StudyDatabase db(dir + "/s.mrcstudy");
    std::vector<std::pair<AnswerKey, double>> answers;
    const std::vector<std::string> people = {"P01", "P02", "P03", "P04"};
    for (std::size_t p = 0; p < people.size(); ++p)
        for (const std::string c : {"a", "b", "c"}) {
            const double shift = c == "a" ? 0 : c == "b" ? 1 : 2;
            // depth: everyone rates all three; clarity: two participants only; colour: all 4s;
            // completeness: nobody rates c.
            answers.push_back({{people[p], "lab", c, "visual_consistency", "depth"}, 2 + shift + static_cast<double>(p % 2)});
            if (p < 2) answers.push_back({{people[p], "lab", c, "visual_consistency", "visual_clarity"}, 3 + shift});
            answers.push_back({{people[p], "lab", c, "visual_consistency", "lighting_colour"}, 4});
            if (c != "c") answers.push_back({{people[p], "lab", c, "visual_consistency", "completeness"}, 2 + shift + static_cast<double>(p % 3)});
        }
    db.recordAll(answers, "cli");
    const StudyAnalysis a = analyseStudy(db);
    EXPECT_FALSE(a.simulated);
    EXPECT_NE(itemOf(a, "lab", "visual_clarity").problem.find("only 2 participants rated it; the model needs at least 3"), std::string::npos)
        << itemOf(a, "lab", "visual_clarity").problem;
    EXPECT_NE(itemOf(a, "lab", "lighting_colour").problem.find("every rating is 4"), std::string::npos);
    EXPECT_EQ(itemOf(a, "lab", "smoothness").problem, "no ratings yet");
    const ItemAnalysis& completeness = itemOf(a, "lab", "completeness");
    EXPECT_EQ(completeness.conditions, (std::vector<std::string>{"a", "b"}));
    const bool named = std::any_of(a.notes.begin(), a.notes.end(), [](const std::string& n) {
        return n == "room lab, visual_consistency/completeness: nobody rated c; the model compares the others";
    });
    EXPECT_TRUE(named);
    // The depth item is fitted (or, if its ratings separate perfectly, says the model did not converge).
    const ItemAnalysis& depth = itemOf(a, "lab", "depth");
    if (depth.ok()) EXPECT_EQ(depth.predictions.size(), 3u);
    else EXPECT_NE(depth.problem.find("did not converge"), std::string::npos) << depth.problem;
    // The report shows the problems and is written all the same.
    const auto outcome = report::writeStudyReport(a, dir + "/report.html");
    std::ifstream page(dir + "/report.html");
    const std::string html((std::istreambuf_iterator<char>(page)), {});
    EXPECT_NE(html.find("only 2 participants rated it"), std::string::npos);
    EXPECT_NE(html.find("No objective measures"), std::string::npos);
    EXPECT_NE(html.find("No complete TLX, SSQ or UMUX-LITE answers yet"), std::string::npos);
    EXPECT_EQ(html.find("Simulated data"), std::string::npos);
    for (const auto& picture : outcome.pictures) EXPECT_GT(fs::file_size(picture), 1000u) << picture;
}

// The objective measures come from the rooms' projects: the latest run of each condition's asset.
TEST(StudyAnalysis, ReadsRegistrationMeasuresFromTheRoomsProject) {
    const std::string dir = test::tempDir("study_analysis_project");
    for (const char* name : {"splat_a.ply", "splat_b.ply", "scan.ply"}) test::writeText(dir + "/" + name, "ply\n");
    const json run = [](int id, int source, double median, double fitness) {
        return json{{"id", id}, {"source", source}, {"target", 2}, {"document", {{"metrics", {{"fitness", fitness}, {"inlier_rmse_m", median * 1.3}}}}},
                    {"residuals", {{"median_m", median}, {"within_2cm", 0.8}}}};
    }(1, 0, 0.02, 0.6);
    json project = {{"schema", "mrcompare.project/1"},
                    {"assets", {{{"path", dir + "/splat_a.ply"}}, {{"path", dir + "/splat_b.ply"}}, {{"path", dir + "/scan.ply"}}}},
                    {"runs", {run, {{"id", 2}, {"source", 0}, {"target", 2}, {"residuals", {{"median_m", 0.011}}}}}}};
    test::writeText(dir + "/room.mrcproj", project.dump());
    Room room{"lab", dir + "/room.mrcproj", {{"a", dir + "/splat_a.ply"}, {"b", dir + "/splat_b.ply"}}};
    std::vector<std::string> notes;
    const auto measures = objectiveMeasuresFromProject(room, notes);
    ASSERT_EQ(measures.size(), 1u);  // the latest run of a has only its residual median; b has no run
    EXPECT_EQ(measures[0].metric, "residual_median_cm");
    EXPECT_NEAR(measures[0].value, 1.1, 1e-12);
    EXPECT_FALSE(measures[0].higher_is_better);
    EXPECT_NE(measures[0].source.find("run 2"), std::string::npos);
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("room lab, b: the project has no registration of splat_b.ply"), std::string::npos) << notes[0];
    test::writeText(dir + "/room.mrcproj", "{\"schema\": ");
    notes.clear();
    EXPECT_TRUE(objectiveMeasuresFromProject(room, notes).empty());
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("room.mrcproj"), std::string::npos) << notes[0];
}

TEST(StudyAnalysis, QuantilesAreRsType7) {
    // R: quantile(c(7, 1, 3, 10), c(0.25, 0.5, 0.75)) -> 2.5, 5.0, 7.75
    EXPECT_DOUBLE_EQ(quantileType7({7, 1, 3, 10}, 0.25), 2.5);
    EXPECT_DOUBLE_EQ(quantileType7({7, 1, 3, 10}, 0.5), 5.0);
    EXPECT_DOUBLE_EQ(quantileType7({7, 1, 3, 10}, 0.75), 7.75);
    EXPECT_TRUE(std::isnan(quantileType7({}, 0.5)));
}

// The command line: simulate, then the report as HTML with its figures (the PDF is checked by
// the integration test cli.study_report_pdf); a wrong file is named.
TEST(StudyReportCli, SimulateThenReport) {
    const std::string dir = test::tempDir("study_report_cli");
    const std::string study = dir + "/sim.mrcstudy", page = dir + "/report.html";
    {
        std::ostringstream out, err;
        const char* argv[] = {"mrcompare", "study", "simulate", "--out", study.c_str(), "--participants", "12", "--rooms", "office,lab", "--seed", "2"};
        ASSERT_EQ(cli::run(11, argv, out, err), 0) << err.str();
        EXPECT_NE(out.str().find("12 simulated participants, 5 reconstructions, 2 rooms"), std::string::npos) << out.str();
    }
    {
        std::ostringstream out, err;
        const char* argv[] = {"mrcompare", "--json", "study", "report", study.c_str(), "--html", page.c_str()};
        ASSERT_EQ(cli::run(7, argv, out, err), 0) << err.str();
        const json summary = json::parse(out.str());
        EXPECT_EQ(summary["models"], 36);  // 12 items in 2 rooms and over both
        EXPECT_TRUE(summary["simulated"].get<bool>());
        // A figure per room and questionnaire (3 x 2), a Spearman heatmap and two ΔRank heatmaps per room.
        EXPECT_EQ(summary["pictures"].size(), 6u + 2u * 3u);
    }
    std::ifstream in(page);
    const std::string html((std::istreambuf_iterator<char>(in)), {});
    for (const char* text : {"Simulated data", "Room office: Visual consistency", "All rooms: Perceived alignment", "Wald χ²", "Raw TLX (0-100)",
                             "SSQ total", "UMUX-LITE (0-100)", "Spearman", "ΔRank", "Appendix: pairwise contrasts", "splatfacto − splatfacto-mcmc"})
        EXPECT_NE(html.find(text), std::string::npos) << text;
    {
        std::ostringstream out, err;
        const std::string missing = dir + "/none.mrcstudy";
        const char* argv[] = {"mrcompare", "study", "report", missing.c_str(), "--html", page.c_str()};
        EXPECT_NE(cli::run(6, argv, out, err), 0);
        EXPECT_NE(err.str().find("none.mrcstudy: no such study"), std::string::npos) << err.str();
    }
    {
        std::ostringstream out, err;
        const char* argv[] = {"mrcompare", "study", "report", study.c_str(), "--html", page.c_str(), "--alpha", "2"};
        EXPECT_EQ(cli::run(8, argv, out, err), 2);
        EXPECT_NE(err.str().find("--alpha must lie between 0 and 1"), std::string::npos) << err.str();
    }
}

}  // namespace
}  // namespace mrc::study
