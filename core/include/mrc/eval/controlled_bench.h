// `mrcompare bench controlled`: the paper's controlled benchmark in one call — the success table
// (scenes x {GS, MCMC} x methods, with and without radius crop + density) and the sweep of the
// anisotropy threshold tau, with every run's parameters kept so that a cell can be re-run alone.
#pragma once

#include "mrc/eval/controlled.h"

#include <nlohmann/json_fwd.hpp>

#include <functional>
#include <string>
#include <vector>

namespace mrc::eval {

struct ControlledBenchParams {
    std::vector<std::string> scenes;    // empty = all eight procedural rooms (none when scene_files are given)
    std::vector<std::string> scene_files;  // room meshes of the user's own, each a scene named by its file's stem
    // Several draws per room (scan noise, the unknown SfM frame), as the paper repeats its runs;
    // a table of one seed is one rotation draw per room.
    std::vector<std::uint64_t> seeds = {1, 2, 3};
    std::vector<sim::SplatProfile> profiles = {sim::SplatProfile::Standard, sim::SplatProfile::Mcmc};
    std::vector<std::string> methods;   // empty = controlledMethods()
    std::vector<bool> filters = {true, false};
    bool success_table = true;
    bool tau_sweep = true;
    std::vector<double> tau_values;     // empty = the paper's log grid 1, 1e-1, ..., 1e-7
    std::string tau_sweep_method = "tls+vgicp";  // run with crop + density on, as in the paper
    std::size_t splats = 60000;
    double walk_seconds = 6.0;
    bool retry = false;                 // every registration with the pipeline's retries (the studio's way)

    // 2 scenes, 1 seed, 3 tau values, smaller reconstructions: about 10 s on the 2-core CI machine.
    static ControlledBenchParams quick();
};

struct ControlledBenchReport {
    ControlledBenchParams params;
    std::vector<ControlledResult> table_runs;   // success table cells
    std::vector<ControlledResult> sweep_runs;   // tau sweep cells
    double seconds = 0.0;
};

// Called with one line per finished run; return false to stop early (the report keeps what ran).
using ControlledBenchProgress = std::function<bool(const std::string& line)>;

ControlledBenchReport runControlledBench(const ControlledBenchParams& params, const ControlledBenchProgress& progress = {});

// The runs a benchmark consists of, in the order runControlledBench runs them: per scene, seed and
// profile the table's cells, then the sweep's (whose tau = 1 column is the table's own cell with
// filters and the sweep's method: the same run, the same file name). `params` comes back with its
// defaults filled in (all scenes, all methods); throws ParameterError for an unknown scene, a tau
// outside (0, 1] or a scene file that does not exist.
struct PlannedRun {
    ControlledCase run;
    bool sweep = false;
};
std::vector<PlannedRun> planControlledBench(ControlledBenchParams& params);

nlohmann::json toJson(const ControlledBenchParams& params);
ControlledBenchParams controlledBenchParamsFromJson(const nlohmann::json& j);  // throws ParameterError

// The success table as Markdown: one block per filter setting, rows scene/profile, columns
// methods, totals "k/n" in the last row.
std::string successTableMarkdown(const ControlledBenchReport& report);

// Per profile: mean translation/rotation error of tau = 1 (no pruning) against the auto (median)
// and the best tau of the grid, over the scenes where both succeeded; retention and runtime.
std::string tauSweepSummary(const ControlledBenchReport& report);

// Writes into `dir` (created): success_table.md/.csv, tau_sweep.csv, tau_sweep_translation.png,
// tau_sweep_rotation.png, tau_sweep_retention.png, tau_sweep_runtime.png, summary.json and
// runs/<cell>.json (every parameter of the cell: `mrcompare bench controlled --rerun FILE`).
// Returns what summary.json holds.
nlohmann::json writeControlledBenchReport(const ControlledBenchReport& report, const std::string& dir);

std::string runFileName(const ControlledResult& r);  // "office-s1-mcmc-tls+vgicp-filters-tau1.json"
std::string runFileName(const ControlledCase& c);

}  // namespace mrc::eval
