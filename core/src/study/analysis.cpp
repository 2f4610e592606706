#include "mrc/study/analysis.h"

#include "mrc/study/scoring.h"
#include "mrc/util/error.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numeric>
#include <set>

namespace mrc::study {

namespace fs = std::filesystem;
using nlohmann::json;

double quantileType7(std::vector<double> x, double p) {
    if (x.empty()) return std::nan("");
    std::sort(x.begin(), x.end());
    const double h = (static_cast<double>(x.size()) - 1.0) * p;
    const auto lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(lo + 1, x.size() - 1);
    return x[lo] + (h - static_cast<double>(lo)) * (x[hi] - x[lo]);
}

namespace {

std::string number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.10g", value);
    return text;
}

std::string where(const std::string& room, const std::string& questionnaire, const std::string& item) {
    return (room == kAllRooms ? std::string("all rooms") : "room " + room) + ", " + questionnaire + "/" + item;
}

// One item's model: the answers as a tidy table, then the fit and the tests on it.
ItemAnalysis analyseItem(const StudyPlan& plan, const Questionnaire& q, const Item& item, const std::string& room,
                         const std::vector<const Answer*>& answers, const AnalysisParams& params, std::vector<std::string>& notes) {
    ItemAnalysis a;
    a.room = room;
    a.questionnaire = q.id;
    a.item = item.id;
    a.text = item.text.in("en");
    a.higher_is_better = item.higher_is_better;
    a.scale = q.scale;
    const bool pooled = room == kAllRooms;
    stats::Table table;
    table.source = where(room, q.id, item.id);
    table.columns = {"participant", "condition", "room", "rating"};
    std::set<std::string> participants, rooms;
    std::map<std::string, std::vector<double>> by_condition;
    for (const Answer* answer : answers) {
        if (!std::isfinite(answer->value)) continue;  // the database refuses them; never let one into a fit
        table.rows.push_back({answer->key.participant, answer->key.condition, answer->key.room, number(answer->value)});
        participants.insert(answer->key.participant);
        rooms.insert(answer->key.room);
        by_condition[answer->key.condition].push_back(answer->value);
    }
    a.participants = static_cast<int>(participants.size());
    a.ratings = static_cast<int>(table.rows.size());
    std::vector<std::string> unrated;
    for (const std::string& c : plan.conditions) {
        auto it = by_condition.find(c);
        if (it == by_condition.end()) {
            unrated.push_back(c);
            continue;
        }
        a.conditions.push_back(c);
        a.observed_mean.push_back(std::accumulate(it->second.begin(), it->second.end(), 0.0) / static_cast<double>(it->second.size()));
    }
    if (a.ratings == 0) {
        a.problem = "no ratings yet";
        return a;
    }
    if (!unrated.empty() && a.conditions.size() >= 2) {
        std::string list;
        for (const auto& c : unrated) list += (list.empty() ? "" : ", ") + c;
        notes.push_back(where(room, q.id, item.id) + ": nobody rated " + list + "; the model compares the others");
    }
    if (a.conditions.size() < 2) {
        a.problem = "only " + std::to_string(a.conditions.size()) + " reconstruction rated: nothing to compare";
    } else if (a.participants < params.min_participants) {
        a.problem = "only " + std::to_string(a.participants) + (a.participants == 1 ? " participant" : " participants") +
                    " rated it; the model needs at least " + std::to_string(params.min_participants);
    } else {
        std::set<std::string> values;
        for (const auto& row : table.rows) values.insert(row[3]);
        if (values.size() < 2) a.problem = "every rating is " + *values.begin() + ": no spread to model";
    }
    if (!a.problem.empty()) {
        notes.push_back(where(room, q.id, item.id) + ": " + a.problem);
        return a;
    }
    std::vector<std::string> fixed = {"condition"};
    if (pooled && rooms.size() > 1) fixed.push_back("room");
    try {
        a.model = stats::buildOrdinalModel(table, "rating", fixed, "participant", {{"condition", plan.conditions}});
        stats::ClmmParams clmm;
        clmm.quadrature_nodes = params.quadrature_nodes;
        a.fit = stats::fitClmm(a.model.data, clmm);
    } catch (const Error& e) {
        a.problem = std::string("no model: ") + e.what();
    }
    if (a.problem.empty() && !a.fit.converged) a.problem = "the model did not converge: " + a.fit.message;
    if (!a.problem.empty()) {
        notes.push_back(where(room, q.id, item.id) + ": " + a.problem);
        return a;
    }
    a.tests = stats::waldTests(a.fit, a.model.terms());
    a.condition_test = a.tests.front();
    const stats::Factor& condition = a.model.factors.front();
    a.contrasts = stats::pairwiseContrasts(a.fit, condition.levels, condition.columns);
    // Letters as cld computes them: levels sorted by their latent estimate (ascending), pairs
    // differing when the BH-adjusted p < alpha.
    const std::size_t n = condition.levels.size();
    std::vector<double> estimate(n, 0.0);
    for (std::size_t k = 1; k < n; ++k) estimate[k] = a.fit.beta[condition.columns[k - 1]];
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return estimate[x] < estimate[y]; });
    std::map<std::pair<std::string, std::string>, double> adjusted;
    for (const auto& c : a.contrasts) adjusted[{c.first, c.second}] = adjusted[{c.second, c.first}] = c.p_adjusted;
    std::vector<std::vector<double>> p(n, std::vector<double>(n, 1.0));
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) p[i][j] = p[j][i] = adjusted.at({condition.levels[order[i]], condition.levels[order[j]]});
    const auto sorted_letters = stats::compactLetters(n, p, params.alpha);
    std::map<std::string, std::string> letter_of;
    for (std::size_t i = 0; i < n; ++i) letter_of[condition.levels[order[i]]] = sorted_letters[i];
    // Predictions over the scale's points, in the plan's order of conditions.
    std::map<std::string, stats::LevelPrediction> predicted;
    for (auto& prediction : stats::predictLevels(a.model, a.fit, "condition")) predicted[prediction.level] = prediction;
    for (const std::string& c : a.conditions) {
        stats::LevelPrediction prediction = predicted.at(c);
        std::vector<double> by_point(static_cast<std::size_t>(q.scale.points()), 0.0);
        for (std::size_t k = 0; k < a.model.data.levels.size(); ++k) {
            const double value = std::stod(a.model.data.levels[k]);
            const auto point = static_cast<std::size_t>(std::lround((value - q.scale.min) / q.scale.step));
            if (point < by_point.size()) by_point[point] = prediction.probabilities[k];
        }
        prediction.probabilities = by_point;
        a.predictions.push_back(prediction);
        a.letters.push_back(letter_of.at(c));
    }
    return a;
}

void summariseScores(StudyDatabase& study, const std::vector<Answer>& current, StudyAnalysis& out) {
    const StudyPlan& plan = study.plan();
    // (questionnaire, score) in first-seen order -> room -> values
    std::vector<std::pair<std::string, std::string>> names;
    std::map<std::pair<std::string, std::string>, std::map<std::string, std::vector<double>>> values;
    const std::vector<ParticipantScores> all = scoreAnswers(plan, study.questionnaires(), current);
    for (const Questionnaire& q : study.questionnaires()) {
        if (q.rated != Rated::PerRoom || q.id == "nasa_tlx_weights") continue;
        for (const ParticipantScores& set : all) {
            if (set.questionnaire != &q) continue;
            for (const Score& s : set.scores) {
                if (s.name.rfind("weight_", 0) == 0) continue;  // the pairwise weights are inputs, not scores
                const std::pair<std::string, std::string> key{q.id, s.name};
                if (!values.count(key)) names.push_back(key);
                values[key][set.room].push_back(s.value);
                values[key][kAllRooms].push_back(s.value);
            }
        }
    }
    std::vector<std::string> rooms;
    for (const Room& r : plan.rooms) rooms.push_back(r.id);
    rooms.push_back(kAllRooms);
    for (const auto& key : names)
        for (const std::string& room : rooms) {
            auto it = values[key].find(room);
            if (it == values[key].end()) continue;
            const std::vector<double>& x = it->second;
            ScoreSummary s;
            s.room = room;
            s.questionnaire = key.first;
            s.score = key.second;
            s.n = static_cast<int>(x.size());
            s.mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
            double ss = 0;
            for (double v : x) ss += (v - s.mean) * (v - s.mean);
            s.sd = x.size() > 1 ? std::sqrt(ss / static_cast<double>(x.size() - 1)) : std::nan("");
            s.median = quantileType7(x, 0.5);
            s.q1 = quantileType7(x, 0.25);
            s.q3 = quantileType7(x, 0.75);
            out.scores.push_back(s);
        }
}

std::vector<ObjectiveMeasure> objectiveMeasuresFromNote(const std::string& text, const std::string& path, std::vector<std::string>& notes) {
    std::vector<ObjectiveMeasure> out;
    if (text.empty()) return out;
    try {
        for (const json& j : json::parse(text)) {
            ObjectiveMeasure m;
            m.room = j.at("room").get<std::string>();
            m.condition = j.at("condition").get<std::string>();
            m.metric = j.at("metric").get<std::string>();
            m.value = j.at("value").get<double>();
            m.higher_is_better = j.at("higher_is_better").get<bool>();
            m.source = j.value("source", std::string("the study's objective_measures note"));
            if (std::isfinite(m.value)) out.push_back(m);
        }
    } catch (const json::exception& e) {
        notes.push_back(path + ": the objective_measures note is malformed (" + e.what() + "); not used");
        out.clear();
    }
    return out;
}

void agreeRanks(StudyAnalysis& out) {
    // metric directions and values per (room, metric, condition)
    std::map<std::pair<std::string, std::string>, std::map<std::string, double>> measured;
    std::map<std::string, bool> higher_better;
    std::vector<std::string> metrics;
    for (const ObjectiveMeasure& m : out.objective) {
        measured[{m.room, m.metric}][m.condition] = m.value;
        if (!higher_better.count(m.metric)) metrics.push_back(m.metric);
        higher_better[m.metric] = m.higher_is_better;
    }
    for (const ItemAnalysis& item : out.items) {
        if (!item.ok() || item.room == kAllRooms) continue;
        for (const std::string& metric : metrics) {
            auto it = measured.find({item.room, metric});
            if (it == measured.end()) continue;
            std::vector<double> subjective, objective;
            for (std::size_t c = 0; c < item.conditions.size(); ++c) {
                auto v = it->second.find(item.conditions[c]);
                if (v == it->second.end()) continue;
                subjective.push_back(item.higher_is_better ? item.predictions[c].expected : -item.predictions[c].expected);
                objective.push_back(higher_better[metric] ? v->second : -v->second);
            }
            if (subjective.size() < 3) continue;
            RankAgreement r;
            r.room = item.room;
            r.questionnaire = item.questionnaire;
            r.item = item.item;
            r.metric = metric;
            r.n = static_cast<int>(subjective.size());
            try {
                r.spearman = stats::spearman(subjective, objective);
            } catch (const ParameterError& e) {  // every value alike: no ranking to correlate
                out.notes.push_back(where(item.room, item.questionnaire, item.item) + " against " + metric + ": no correlation (" + e.what() + ")");
                continue;
            }
            out.agreement.push_back(r);
        }
    }
    // ΔRank per room and per-reconstruction questionnaire: the reconstructions ranked by the mean of
    // their items' expected ratings (each on 0..1 of its scale, turned where lower is better).
    for (const std::string& room : out.rooms) {
        std::vector<std::string> questionnaires;  // those with items in this room, in order
        for (const ItemAnalysis& i : out.items)
            if (i.room == room && std::find(questionnaires.begin(), questionnaires.end(), i.questionnaire) == questionnaires.end())
                questionnaires.push_back(i.questionnaire);
        for (const std::string& questionnaire : questionnaires) {
            std::map<std::string, std::pair<double, int>> score;  // condition -> (sum, items)
            int items = 0;
            for (const ItemAnalysis& i : out.items) {
                if (i.room != room || i.questionnaire != questionnaire || !i.ok()) continue;
                ++items;
                for (std::size_t c = 0; c < i.conditions.size(); ++c) {
                    double t = (i.predictions[c].expected - i.scale.min) / (i.scale.max - i.scale.min);
                    if (!i.higher_is_better) t = 1.0 - t;
                    score[i.conditions[c]].first += t;
                    score[i.conditions[c]].second += 1;
                }
            }
            if (items == 0) continue;
            for (const std::string& metric : metrics) {
                auto it = measured.find({room, metric});
                if (it == measured.end()) continue;
                std::vector<std::string> conditions;
                std::vector<double> subjective, objective;
                for (const std::string& c : out.conditions) {
                    auto s = score.find(c);
                    auto v = it->second.find(c);
                    if (s == score.end() || s->second.second != items || v == it->second.end()) continue;
                    conditions.push_back(c);
                    subjective.push_back(s->second.first / items);
                    objective.push_back(v->second);
                }
                if (conditions.size() < 2) continue;
                const auto subjective_rank = stats::bestFirstRanks(subjective, true);
                const auto objective_rank = stats::bestFirstRanks(objective, higher_better[metric]);
                for (std::size_t c = 0; c < conditions.size(); ++c)
                    out.rank_differences.push_back(
                        {room, questionnaire, metric, conditions[c], subjective_rank[c], objective_rank[c], subjective_rank[c] - objective_rank[c]});
            }
        }
    }
}

}  // namespace

std::vector<ObjectiveMeasure> objectiveMeasuresFromProject(const Room& room, std::vector<std::string>& notes) {
    std::vector<ObjectiveMeasure> out;
    if (room.project.empty()) return out;
    json doc;
    try {
        doc = readProjectDocument(room.project);
    } catch (const Error& e) {
        notes.push_back("room " + room.id + ": no registration measures: " + e.what());
        return out;
    }
    const auto assets = projectAssetFiles(doc, room.project);
    const json runs = doc.value("runs", json::array());
    for (const auto& [condition, file] : room.assets) {
        int index = -1;
        for (std::size_t k = 0; k < assets.size(); ++k)
            if (sameAssetFile(assets[k].first, file) || sameAssetFile(assets[k].second, file)) index = static_cast<int>(k);
        const json* run = nullptr;
        if (runs.is_array())
            for (const json& r : runs)
                if (r.is_object() && r.value("source", -2) == index) run = &r;  // the latest
        if (index < 0 || !run) {
            notes.push_back("room " + room.id + ", " + condition + ": the project has no registration of " + fs::path(file).filename().string() +
                            "; no registration measures");
            continue;
        }
        const std::string source = "project " + room.project + ", run " + std::to_string(run->value("id", 0));
        const auto add = [&](const char* metric, const json& value, double scale, bool higher_is_better) {
            if (value.is_number() && std::isfinite(value.get<double>())) out.push_back({room.id, condition, metric, value.get<double>() * scale, higher_is_better, source});
        };
        const json residuals = run->value("residuals", json::object());
        const json metrics = run->contains("document") ? (*run)["document"].value("metrics", json::object()) : json::object();
        add("residual_median_cm", residuals.value("median_m", json()), 100.0, false);
        add("within_2cm", residuals.value("within_2cm", json()), 1.0, true);
        add("inlier_rmse_cm", metrics.value("inlier_rmse_m", json()), 100.0, false);
        add("fitness", metrics.value("fitness", json()), 1.0, true);
    }
    return out;
}

StudyAnalysis analyseStudy(StudyDatabase& study, const AnalysisParams& params) {
    StudyAnalysis out;
    const StudyPlan& plan = study.plan();
    out.study = plan.name;
    out.path = study.path();
    out.params = params;
    out.simulated = study.note("simulated") == "true";
    if (out.simulated) {
        out.simulated_with = "mrcompare study simulate";
        try {
            const json simulation = json::parse(study.note("simulation"));
            out.simulated_with += ", seed " + std::to_string(simulation.at("seed").get<std::uint64_t>());
        } catch (const json::exception&) {
        }
    }
    for (const Questionnaire& q : study.questionnaires()) out.questionnaire_titles[q.id] = q.title.in("en");
    out.conditions = plan.conditions;
    for (const Room& r : plan.rooms) out.rooms.push_back(r.id);
    out.participants_planned = static_cast<int>(plan.participants.size());
    const std::vector<Answer> current = study.currentAnswers();
    out.answers = static_cast<std::int64_t>(current.size());
    std::set<std::string> answered;
    for (const Answer& a : current) answered.insert(a.key.participant);
    out.participants_answered = static_cast<int>(answered.size());

    std::vector<std::string> rooms = out.rooms;
    if (params.pooled_rooms && rooms.size() > 1) rooms.push_back(kAllRooms);
    for (const Questionnaire& q : study.questionnaires()) {
        if (q.rated != Rated::PerReconstruction) continue;
        for (const Item& item : q.items)
            for (const std::string& room : rooms) {
                std::vector<const Answer*> answers;
                for (const Answer& a : current)
                    if (a.key.questionnaire == q.id && a.key.item == item.id && (room == kAllRooms || a.key.room == room)) answers.push_back(&a);
                out.items.push_back(analyseItem(plan, q, item, room, answers, params, out.notes));
            }
    }
    summariseScores(study, current, out);
    for (const Room& room : plan.rooms)
        for (ObjectiveMeasure& m : objectiveMeasuresFromProject(room, out.notes)) out.objective.push_back(m);
    for (ObjectiveMeasure& m : objectiveMeasuresFromNote(study.note("objective_measures"), study.path(), out.notes)) {
        const bool known = std::any_of(out.objective.begin(), out.objective.end(), [&](const ObjectiveMeasure& o) {
            return o.room == m.room && o.condition == m.condition && o.metric == m.metric;
        });
        if (!known) out.objective.push_back(m);  // a project's own run comes first
    }
    agreeRanks(out);
    return out;
}

json toJson(const StudyAnalysis& a) {
    json doc = {{"schema", "mrcompare.study-analysis/1"},
                {"study", a.study},
                {"path", a.path},
                {"simulated", a.simulated},
                {"rooms", a.rooms},
                {"conditions", a.conditions},
                {"participants_planned", a.participants_planned},
                {"participants_answered", a.participants_answered},
                {"answers", a.answers},
                {"model", {{"formula", "rating ~ condition + (1|participant); over all rooms rating ~ condition + room + (1|participant)"},
                           {"link", "logit"},
                           {"quadrature_nodes", a.params.quadrature_nodes},
                           {"alpha", a.params.alpha}}},
                {"notes", a.notes}};
    const auto nullable = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
    json items = json::array();
    for (const ItemAnalysis& i : a.items) {
        json j = {{"room", i.room}, {"questionnaire", i.questionnaire}, {"item", i.item}, {"text", i.text}, {"higher_is_better", i.higher_is_better},
                  {"participants", i.participants}, {"ratings", i.ratings}, {"conditions", i.conditions}, {"observed_mean", i.observed_mean}};
        if (!i.ok()) {
            j["problem"] = i.problem;
            items.push_back(j);
            continue;
        }
        const auto& f = i.fit;
        j["fit"] = {{"log_likelihood", f.log_likelihood}, {"aic", f.aic}, {"sigma", f.sigma}, {"sigma_at_zero", f.sigma_at_zero},
                    {"log_sigma_se", std::isfinite(f.log_sigma_se) ? json(f.log_sigma_se) : json(nullptr)},
                    {"iterations", f.iterations}, {"gradient_norm", f.gradient_norm}, {"hessian_condition", f.hessian_condition},
                    {"thresholds", std::vector<double>(f.thresholds.data(), f.thresholds.data() + f.thresholds.size())},
                    {"threshold_se", std::vector<double>(f.threshold_se.data(), f.threshold_se.data() + f.threshold_se.size())},
                    {"levels", i.model.data.levels}};
        json coefficients = json::array();
        for (Eigen::Index k = 0; k < f.beta.size(); ++k)
            coefficients.push_back({{"name", i.model.data.coefficients[static_cast<std::size_t>(k)]}, {"estimate", f.beta[k]}, {"se", f.beta_se[k]}});
        j["fit"]["coefficients"] = coefficients;
        for (const auto& t : i.tests) j["wald"].push_back({{"term", t.term}, {"df", t.df}, {"chi_square", t.chi_square}, {"p", t.p}});
        for (const auto& c : i.contrasts)
            j["contrasts"].push_back({{"contrast", c.first + " - " + c.second}, {"estimate", c.estimate}, {"se", c.se}, {"z", c.z}, {"p", c.p},
                                      {"p_adjusted", c.p_adjusted}, {"odds_ratio", c.odds_ratio}, {"ci", {c.ci_low, c.ci_high}}});
        for (std::size_t c = 0; c < i.conditions.size(); ++c) {
            const auto& p = i.predictions[c];
            j["predictions"].push_back({{"condition", i.conditions[c]}, {"probabilities", p.probabilities}, {"expected", p.expected},
                                        {"expected_se", p.expected_se}, {"ci", {p.ci_low, p.ci_high}}, {"letters", i.letters[c]}});
        }
        items.push_back(j);
    }
    doc["items"] = items;
    json scores = json::array();
    for (const ScoreSummary& s : a.scores)
        scores.push_back({{"room", s.room}, {"questionnaire", s.questionnaire}, {"score", s.score}, {"n", s.n}, {"mean", s.mean},
                          {"sd", nullable(s.sd)}, {"median", s.median}, {"q1", s.q1}, {"q3", s.q3}});
    doc["scores"] = scores;
    json objective = json::array();
    for (const ObjectiveMeasure& m : a.objective)
        objective.push_back({{"room", m.room}, {"condition", m.condition}, {"metric", m.metric}, {"value", m.value},
                             {"higher_is_better", m.higher_is_better}, {"source", m.source}});
    doc["objective_measures"] = objective;
    json agreement = json::array();
    for (const RankAgreement& r : a.agreement)
        agreement.push_back({{"room", r.room}, {"questionnaire", r.questionnaire}, {"item", r.item}, {"metric", r.metric}, {"n", r.n},
                             {"rho", nullable(r.spearman.rho)}, {"p", nullable(r.spearman.p)}, {"exact", r.spearman.exact}});
    doc["rank_agreement"] = agreement;
    json differences = json::array();
    for (const RankDifference& d : a.rank_differences)
        differences.push_back({{"room", d.room}, {"questionnaire", d.questionnaire}, {"metric", d.metric}, {"condition", d.condition},
                               {"subjective_rank", d.subjective_rank}, {"objective_rank", d.objective_rank}, {"delta_rank", d.delta}});
    doc["rank_differences"] = differences;
    return doc;
}

}  // namespace mrc::study
