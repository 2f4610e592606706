#include "mrc/eval/controlled_bench.h"

#include "mrc/sim/procedural_scene.h"
#include "mrc/util/atomic_file.h"
#include "mrc/util/error.h"
#include "plots.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>

namespace mrc::eval {
namespace {

constexpr double kTableTau = 1.0;  // the table's filters are crop + density; pruning is the sweep's subject

std::vector<double> paperTauGrid() { return {1.0, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7}; }

std::string tauLabel(double tau) {
    if (tau < 0) return "auto";
    if (tau == 1.0) return "1";
    char buffer[16];
    std::snprintf(buffer, sizeof buffer, "1e%d", static_cast<int>(std::lround(std::log10(tau))));
    if (std::fabs(std::pow(10.0, std::lround(std::log10(tau))) - tau) > 1e-12 * tau) std::snprintf(buffer, sizeof buffer, "%g", tau);
    return buffer;
}

const char* profileLabel(sim::SplatProfile p) { return p == sim::SplatProfile::Mcmc ? "MCMC" : "GS"; }

std::string rowLabel(const ControlledResult& r, bool several_seeds) {
    std::string label = r.input.scene;
    if (several_seeds) label += " #" + std::to_string(r.input.seed);
    return label;
}

struct MeanSd {
    double mean = NAN, sd = NAN;
    std::size_t n = 0;
};

MeanSd meanSd(const std::vector<double>& v) {
    MeanSd m;
    m.n = v.size();
    if (v.empty()) return m;
    double sum = 0.0;
    for (double x : v) sum += x;
    m.mean = sum / v.size();
    double sq = 0.0;
    for (double x : v) sq += (x - m.mean) * (x - m.mean);
    m.sd = v.size() > 1 ? std::sqrt(sq / (v.size() - 1)) : 0.0;
    return m;
}

std::vector<double> tauColumns(const ControlledBenchParams& p) {
    std::vector<double> taus = p.tau_values.empty() ? paperTauGrid() : p.tau_values;
    taus.push_back(-1.0);  // the product's default, the median ρ
    return taus;
}

std::string csvEscape(const std::string& s) { return s.find(',') == std::string::npos ? s : "\"" + s + "\""; }

}  // namespace

ControlledBenchParams ControlledBenchParams::quick() {
    ControlledBenchParams p;
    p.scenes = {"closet", "office"};
    p.seeds = {1};
    p.tau_values = {1.0, 1e-2, 1e-4};
    p.splats = 30000;
    p.walk_seconds = 4.5;
    return p;
}

std::string runFileName(const ControlledCase& c) {
    return c.scene + "-s" + std::to_string(c.seed) + "-" + sim::toString(c.profile) + "-" + c.method + (c.filters ? "-filters" : "-nofilters") +
           "-tau" + tauLabel(c.tau) + ".json";
}

std::string runFileName(const ControlledResult& r) { return runFileName(static_cast<const ControlledCase&>(r.input)); }

std::vector<PlannedRun> planControlledBench(ControlledBenchParams& p) {
    if (p.scenes.empty() && p.scene_files.empty()) p.scenes = sim::sceneNames();
    if (p.methods.empty()) p.methods = controlledMethods();
    const std::vector<std::string> known_scenes = sim::sceneNames();
    for (const std::string& s : p.scenes)
        if (std::find(known_scenes.begin(), known_scenes.end(), s) == known_scenes.end()) throw ParameterError("unknown scene '" + s + "'");
    for (double tau : p.tau_values)
        if (!(tau > 0.0 && tau <= 1.0)) throw ParameterError("tau values must lie in (0, 1], got " + std::to_string(tau));
    if (p.seeds.empty() || p.profiles.empty()) throw ParameterError("the benchmark needs at least one seed and one profile");
    if (p.success_table && (p.methods.empty() || p.filters.empty()))
        throw ParameterError("the success table needs at least one method and one filter setting");
    // (label, file) per scene: the procedural rooms, then the user's meshes named by their stems.
    std::vector<std::pair<std::string, std::string>> scenes;
    for (const std::string& name : p.scenes) scenes.emplace_back(name, std::string());
    for (std::string& file : p.scene_files) {
        if (!std::filesystem::is_regular_file(file)) throw ParameterError("scene file '" + file + "' does not exist");
        // Absolute, so that a cell's JSON re-runs (--rerun, --run-cell) from any folder.
        file = std::filesystem::absolute(file).lexically_normal().string();
        scenes.emplace_back(std::filesystem::path(file).stem().string(), file);
    }
    std::vector<PlannedRun> plan;
    for (const auto& [scene, scene_file] : scenes)
        for (std::uint64_t seed : p.seeds)
            for (sim::SplatProfile profile : p.profiles) {
                ControlledCase c;
                c.scene = scene;
                c.scene_file = scene_file;
                c.seed = seed;
                c.profile = profile;
                c.splats = p.splats;
                c.walk_seconds = p.walk_seconds;
                c.retry = p.retry;
                if (p.success_table)
                    for (bool filters : p.filters)
                        for (const std::string& method : p.methods) {
                            c.method = method;
                            c.filters = filters;
                            c.tau = kTableTau;
                            plan.push_back({c, false});
                        }
                if (p.tau_sweep)
                    for (double tau : tauColumns(p)) {
                        c.method = p.tau_sweep_method;
                        c.filters = true;
                        c.tau = tau;
                        plan.push_back({c, true});
                    }
            }
    return plan;
}

ControlledBenchReport runControlledBench(const ControlledBenchParams& params, const ControlledBenchProgress& progress) {
    const auto start = std::chrono::steady_clock::now();
    ControlledBenchReport report;
    report.params = params;
    const std::vector<PlannedRun> plan = planControlledBench(report.params);

    auto say = [&](const ControlledResult& r, const char* kind) {
        if (!progress) return true;
        char line[256];
        std::snprintf(line, sizeof line, "%-5s %-8s s%llu %-8s %-13s %-9s tau %-5s  %s  %6.2f cm %6.2f deg  %5.2f s", kind,
                      r.input.scene.c_str(), static_cast<unsigned long long>(r.input.seed), sim::toString(r.input.profile),
                      r.input.method.c_str(), r.input.filters ? "filters" : "none", tauLabel(r.input.tau).c_str(),
                      r.success ? "ok  " : "FAIL", 100.0 * r.translation_error_m, r.rotation_error_deg, r.registration_seconds);
        return progress(line);
    };
    // Each scene, seed and profile is prepared once for all its runs; a run the plan names twice
    // (the sweep's tau = 1 and the table's cell) runs once, as registration is deterministic.
    std::optional<PreparedControlledScene> prepared;
    std::map<std::string, ControlledResult> done;
    for (const PlannedRun& planned : plan) {
        const ControlledCase& c = planned.run;
        if (!prepared || !sameScene(prepared->params, c)) {
            prepared.reset();
            prepared = prepareControlledScene(c);
            done.clear();
        }
        const std::string name = runFileName(c);
        auto found = done.find(name);
        if (found == done.end()) found = done.emplace(name, runControlled(*prepared, c)).first;
        (planned.sweep ? report.sweep_runs : report.table_runs).push_back(found->second);
        if (!say(found->second, planned.sweep ? "sweep" : "table")) return report;
    }
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return report;
}

nlohmann::json toJson(const ControlledBenchParams& p) {
    nlohmann::json profiles = nlohmann::json::array();
    for (sim::SplatProfile profile : p.profiles) profiles.push_back(sim::toString(profile));
    return {{"scenes", p.scenes},
            {"scene_files", p.scene_files},
            {"seeds", p.seeds},
            {"profiles", profiles},
            {"methods", p.methods},
            {"filters", p.filters},
            {"success_table", p.success_table},
            {"tau_sweep", p.tau_sweep},
            {"tau_values", p.tau_values},
            {"tau_sweep_method", p.tau_sweep_method},
            {"splats", p.splats},
            {"walk_seconds", p.walk_seconds},
            {"retry", p.retry}};
}

ControlledBenchParams controlledBenchParamsFromJson(const nlohmann::json& j) {
    try {
        ControlledBenchParams p;
        p.scenes = j.at("scenes").get<std::vector<std::string>>();
        p.scene_files = j.at("scene_files").get<std::vector<std::string>>();
        p.seeds = j.at("seeds").get<std::vector<std::uint64_t>>();
        p.profiles.clear();
        for (const auto& name : j.at("profiles")) p.profiles.push_back(sim::splatProfileFromString(name.get<std::string>()));
        p.methods = j.at("methods").get<std::vector<std::string>>();
        p.filters = j.at("filters").get<std::vector<bool>>();
        p.success_table = j.at("success_table").get<bool>();
        p.tau_sweep = j.at("tau_sweep").get<bool>();
        p.tau_values = j.at("tau_values").get<std::vector<double>>();
        p.tau_sweep_method = j.at("tau_sweep_method").get<std::string>();
        p.splats = j.at("splats").get<std::size_t>();
        p.walk_seconds = j.at("walk_seconds").get<double>();
        p.retry = j.at("retry").get<bool>();
        return p;
    } catch (const nlohmann::json::exception& e) {
        throw ParameterError(std::string("controlled-benchmark plan: ") + e.what());
    }
}

std::string successTableMarkdown(const ControlledBenchReport& report) {
    const ControlledBenchParams& p = report.params;
    const bool several_seeds = p.seeds.size() > 1;
    std::ostringstream out;
    for (bool filters : p.filters) {
        out << "### " << (filters ? "With radius crop + density filters" : "Without filters") << (p.retry ? ", with retries" : "")
            << "\n\n| Scene | Source |";
        for (const std::string& m : p.methods) out << " " << m << " |";
        out << "\n|---|---|";
        for (std::size_t i = 0; i < p.methods.size(); ++i) out << "---|";
        out << "\n";
        std::map<std::string, std::pair<int, int>> totals;  // method -> (successes, runs)
        std::vector<std::string> rows;
        std::map<std::string, std::map<std::string, const ControlledResult*>> cells;  // row -> method -> run
        for (const ControlledResult& r : report.table_runs) {
            if (r.input.filters != filters) continue;
            const std::string row = rowLabel(r, several_seeds) + " | " + profileLabel(r.input.profile);
            if (!cells.count(row)) rows.push_back(row);
            cells[row][r.input.method] = &r;
            auto& t = totals[r.input.method];
            t.first += r.success;
            ++t.second;
        }
        for (const std::string& row : rows) {
            out << "| " << row << " |";
            for (const std::string& m : p.methods) {
                const auto it = cells[row].find(m);
                if (it == cells[row].end()) {
                    out << " |";
                    continue;
                }
                char cell[64];
                std::snprintf(cell, sizeof cell, " %s %.1f cm %.1f° |", it->second->success ? "✓" : "✗",
                              100.0 * it->second->translation_error_m, it->second->rotation_error_deg);
                out << cell;
            }
            out << "\n";
        }
        out << "| **Total** | |";
        for (const std::string& m : p.methods) out << " **" << totals[m].first << "/" << totals[m].second << "** |";
        out << "\n\n";
    }
    out << "Success: mean camera-pose error <= " << 100.0 * kSuccessTranslationM << " cm and <= " << kSuccessRotationDeg
        << "°.\n";
    return out.str();
}

namespace {

struct SweepCell {
    std::vector<double> t_cm, r_deg, retention_pct, seconds;
    int successes = 0, runs = 0;
};

// [profile][tau column] over scenes and seeds; errors only of successful runs.
std::map<sim::SplatProfile, std::vector<SweepCell>> sweepCells(const ControlledBenchReport& report) {
    const std::vector<double> taus = tauColumns(report.params);
    std::map<sim::SplatProfile, std::vector<SweepCell>> cells;
    for (const ControlledResult& r : report.sweep_runs) {
        auto& row = cells[r.input.profile];
        row.resize(taus.size());
        const std::size_t k = std::find(taus.begin(), taus.end(), r.input.tau) - taus.begin();
        if (k >= taus.size()) continue;
        SweepCell& c = row[k];
        ++c.runs;
        c.retention_pct.push_back(100.0 * r.retention);
        c.seconds.push_back(r.registration_seconds);
        if (!r.success) continue;
        ++c.successes;
        c.t_cm.push_back(100.0 * r.translation_error_m);
        c.r_deg.push_back(r.rotation_error_deg);
    }
    return cells;
}

// Mean errors of tau = 1 and of `other` over the (scene, seed) pairs where both succeeded.
std::pair<double, double> pairedTranslationCm(const ControlledBenchReport& report, sim::SplatProfile profile, double other) {
    std::map<std::pair<std::string, std::uint64_t>, std::pair<const ControlledResult*, const ControlledResult*>> pairs;
    for (const ControlledResult& r : report.sweep_runs) {
        if (r.input.profile != profile || !r.success) continue;
        if (r.input.tau == 1.0) pairs[{r.input.scene, r.input.seed}].first = &r;
        if (r.input.tau == other) pairs[{r.input.scene, r.input.seed}].second = &r;
    }
    double a = 0.0, b = 0.0;
    int n = 0;
    for (const auto& [key, pr] : pairs)
        if (pr.first && pr.second) {
            a += pr.first->translation_error_m;
            b += pr.second->translation_error_m;
            ++n;
        }
    if (!n) return {NAN, NAN};
    return {100.0 * a / n, 100.0 * b / n};
}

}  // namespace

std::string tauSweepSummary(const ControlledBenchReport& report) {
    const std::vector<double> taus = tauColumns(report.params);
    std::ostringstream out;
    char line[256];
    for (const auto& [profile, row] : sweepCells(report)) {
        out << profileLabel(profile) << " (" << report.params.tau_sweep_method << ", crop + density on):\n";
        for (std::size_t k = 0; k < taus.size(); ++k) {
            const SweepCell& c = row[k];
            const MeanSd t = meanSd(c.t_cm), r = meanSd(c.r_deg), keep = meanSd(c.retention_pct), s = meanSd(c.seconds);
            std::snprintf(line, sizeof line,
                          "  tau %-5s  success %d/%d  error %6.2f ± %5.2f cm  %5.2f ± %4.2f°  kept %5.1f ± %4.1f %%  %5.2f ± %4.2f s\n",
                          tauLabel(taus[k]).c_str(), c.successes, c.runs, t.mean, t.sd, r.mean, r.sd, keep.mean, keep.sd, s.mean,
                          s.sd);
            out << line;
        }
        // Which tau of the grid gives the lowest error against no pruning (tau = 1).
        double best_tau = 1.0, best = INFINITY;
        for (std::size_t k = 0; k < taus.size(); ++k) {
            if (taus[k] == 1.0 || taus[k] < 0) continue;
            const auto [off, on] = pairedTranslationCm(report, profile, taus[k]);
            if (std::isfinite(on) && on - off < best) best = on - off, best_tau = taus[k];
        }
        for (double tau : {-1.0, best_tau}) {
            if (tau == 1.0) continue;
            const auto [off, on] = pairedTranslationCm(report, profile, tau);
            if (!std::isfinite(off)) continue;
            std::snprintf(line, sizeof line, "  pruning at tau %s%s: %.2f cm -> %.2f cm (%+.0f %%) where both succeeded\n",
                          tauLabel(tau).c_str(), tau < 0 ? " (median ρ)" : " (best of the grid)", off, on,
                          100.0 * (on - off) / off);
            out << line;
        }
    }
    return out.str();
}

nlohmann::json writeControlledBenchReport(const ControlledBenchReport& report, const std::string& dir) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::create_directories(fs::path(dir) / "runs", ec);
    if (ec) throw FileError(dir, "cannot create the report folder: " + ec.message());
    const ControlledBenchParams& p = report.params;
    auto path = [&](const std::string& name) { return (fs::path(dir) / name).string(); };
    auto writeText = [&](const std::string& name, const std::string& text) {
        writeFileAtomically(path(name), [&](std::ostream& os) { os << text; });
    };

    for (const auto* runs : {&report.table_runs, &report.sweep_runs})
        for (const ControlledResult& r : *runs) writeText("runs/" + runFileName(r), toJson(r).dump(2) + "\n");

    std::ostringstream csv;
    csv << "scene,seed,profile,method,filters,tau,success,translation_error_cm,rotation_error_deg,registration_error_cm,"
           "retention_pct,seconds\n";
    for (const ControlledResult& r : report.table_runs)
        csv << csvEscape(r.input.scene) << "," << r.input.seed << "," << sim::toString(r.input.profile) << "," << r.input.method
            << "," << (r.input.filters ? 1 : 0) << "," << tauLabel(r.input.tau) << "," << (r.success ? 1 : 0) << ","
            << 100.0 * r.translation_error_m << "," << r.rotation_error_deg << "," << 100.0 * r.registration_error_m << ","
            << 100.0 * r.retention << "," << r.registration_seconds << "\n";
    if (p.success_table) {
        writeText("success_table.csv", csv.str());
        writeText("success_table.md", successTableMarkdown(report));
    }

    nlohmann::json summary = {{"seconds", report.seconds}, {"splats", p.splats}, {"walk_seconds", p.walk_seconds}, {"retry", p.retry},
                              {"scenes", p.scenes},        {"scene_files", p.scene_files},        {"seeds", p.seeds},   {"methods", p.methods}};
    nlohmann::json totals = nlohmann::json::object();
    for (const ControlledResult& r : report.table_runs) {
        auto& t = totals[std::string(r.input.filters ? "filters" : "no_filters")][r.input.method];
        if (t.is_null()) t = {{"success", 0}, {"runs", 0}};
        t["success"] = t["success"].get<int>() + (r.success ? 1 : 0);
        t["runs"] = t["runs"].get<int>() + 1;
    }
    summary["success_table"] = totals;

    if (p.tau_sweep && !report.sweep_runs.empty()) {
        const std::vector<double> taus = tauColumns(p);
        std::ostringstream sweep;
        sweep << "scene,seed,profile,tau,tau_used,success,translation_error_cm,rotation_error_deg,registration_error_cm,"
                 "retention_pct,seconds\n";
        for (const ControlledResult& r : report.sweep_runs)
            sweep << csvEscape(r.input.scene) << "," << r.input.seed << "," << sim::toString(r.input.profile) << ","
                  << tauLabel(r.input.tau) << "," << r.tau_used << "," << (r.success ? 1 : 0) << "," << 100.0 * r.translation_error_m
                  << "," << r.rotation_error_deg << "," << 100.0 * r.registration_error_m << "," << 100.0 * r.retention << ","
                  << r.registration_seconds << "\n";
        writeText("tau_sweep.csv", sweep.str());
        writeText("tau_sweep_summary.txt", tauSweepSummary(report));

        // Heatmaps: scenes x tau per profile, failed cells hatched.
        const bool several_seeds = p.seeds.size() > 1;
        std::vector<std::string> columns;
        for (double t : taus) columns.push_back(tauLabel(t));
        std::vector<plots::Heatmap> translation, rotation;
        for (sim::SplatProfile profile : p.profiles) {
            plots::Heatmap ht, hr;
            ht.title = std::string(profileLabel(profile)) + ": translation error";
            hr.title = std::string(profileLabel(profile)) + ": rotation error";
            ht.value_label = "cm";
            hr.value_label = "deg";
            ht.column_labels = hr.column_labels = columns;
            ht.max_value = 100.0 * kSuccessTranslationM;
            hr.max_value = kSuccessRotationDeg;
            std::map<std::string, std::size_t> row_of;
            for (const ControlledResult& r : report.sweep_runs) {
                if (r.input.profile != profile) continue;
                const std::string label = rowLabel(r, several_seeds);
                if (!row_of.count(label)) {
                    row_of[label] = ht.row_labels.size();
                    for (plots::Heatmap* h : {&ht, &hr}) {
                        h->row_labels.push_back(label);
                        h->values.emplace_back(taus.size(), NAN);
                        h->masked.emplace_back(taus.size(), true);
                    }
                }
                const std::size_t row = row_of[label];
                const std::size_t k = std::find(taus.begin(), taus.end(), r.input.tau) - taus.begin();
                if (k >= taus.size()) continue;
                ht.values[row][k] = 100.0 * r.translation_error_m;
                hr.values[row][k] = r.rotation_error_deg;
                ht.masked[row][k] = hr.masked[row][k] = !r.success;
            }
            translation.push_back(ht);
            rotation.push_back(hr);
        }
        plots::writeHeatmaps(path("tau_sweep_translation.png"), translation);
        plots::writeHeatmaps(path("tau_sweep_rotation.png"), rotation);

        // Retention and runtime against tau: mean ± SD across scenes, one series per profile.
        const auto cells = sweepCells(report);
        // The curves run over the numeric grid; the median's column (its tau differs per scene) is
        // in the CSV and the summary.
        const std::vector<std::string> grid(columns.begin(), columns.end() - 1);
        plots::LineChart retention{"Splats kept by the filters", "tau", "kept %", grid, {}};
        plots::LineChart runtime{"Registration time", "tau", "s", grid, {}};
        nlohmann::json sweep_json = nlohmann::json::object();
        for (const auto& [profile, row] : cells) {
            plots::Series keep{profileLabel(profile), profile == sim::SplatProfile::Mcmc ? std::array<unsigned char, 3>{214, 96, 39}
                                                                                          : std::array<unsigned char, 3>{31, 119, 180}};
            plots::Series time = keep;
            nlohmann::json columns_json = nlohmann::json::array();
            for (std::size_t k = 0; k < row.size(); ++k) {
                const MeanSd kept = meanSd(row[k].retention_pct), s = meanSd(row[k].seconds), t = meanSd(row[k].t_cm),
                             r = meanSd(row[k].r_deg);
                if (taus[k] >= 0) {
                    keep.mean.push_back(kept.mean);
                    keep.sd.push_back(kept.sd);
                    time.mean.push_back(s.mean);
                    time.sd.push_back(s.sd);
                }
                columns_json.push_back({{"tau", tauLabel(taus[k])}, {"success", row[k].successes}, {"runs", row[k].runs},
                                        {"translation_error_cm_mean", std::isfinite(t.mean) ? nlohmann::json(t.mean) : nlohmann::json()},
                                        {"rotation_error_deg_mean", std::isfinite(r.mean) ? nlohmann::json(r.mean) : nlohmann::json()},
                                        {"retention_pct_mean", kept.mean},
                                        {"seconds_mean", s.mean}});
            }
            retention.series.push_back(keep);
            runtime.series.push_back(time);
            sweep_json[sim::toString(profile)] = columns_json;
        }
        plots::writeLineCharts(path("tau_sweep_retention.png"), {retention});
        plots::writeLineCharts(path("tau_sweep_runtime.png"), {runtime});
        summary["tau_sweep"] = sweep_json;
    }
    writeText("summary.json", summary.dump(2) + "\n");
    return summary;
}

}  // namespace mrc::eval
