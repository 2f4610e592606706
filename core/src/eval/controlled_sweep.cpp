#include "mrc/eval/controlled_sweep.h"

#include "mrc/util/atomic_file.h"
#include "mrc/util/error.h"
#include "mrc/util/text_file.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <set>

namespace mrc::eval {

namespace {

namespace fs = std::filesystem;

constexpr const char* kPlanFormat = "mrcompare-controlled-plan";

// A cell file's plan folder: DIR/cells/<cell>.json -> DIR (with its plan.json).
fs::path planFolderOf(const fs::path& cell) {
    const fs::path dir = cell.parent_path().parent_path();
    if (cell.parent_path().filename() != "cells" || !fs::exists(dir / "plan.json"))
        throw FileError(cell.string(), "not a cell of a plan (expected PLAN/cells/CELL.json beside PLAN/plan.json)");
    return dir;
}

// Single quotes for a shell word.
std::string shellQuoted(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

std::string slurmTime(double seconds) {
    const long s = static_cast<long>(std::ceil(seconds));
    char text[32];
    std::snprintf(text, sizeof text, "%02ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
    return text;
}

}  // namespace

ControlledPlan makeControlledPlan(ControlledBenchParams params) {
    ControlledPlan plan;
    plan.runs = planControlledBench(params);
    plan.params = params;
    std::set<std::string> seen;
    for (const PlannedRun& r : plan.runs) {
        const std::string name = runFileName(r.run);
        if (seen.insert(name).second) plan.cells.push_back(name);
    }
    return plan;
}

void writeControlledPlan(const ControlledPlan& plan, const fs::path& dir) {
    std::error_code error;
    fs::remove_all(dir / "cells", error);
    fs::create_directories(dir / "cells");
    fs::create_directories(dir / "results");
    std::set<std::string> written;
    nlohmann::json runs = nlohmann::json::array();
    for (const PlannedRun& r : plan.runs) {
        const std::string name = runFileName(r.run);
        runs.push_back({{"cell", name}, {"sweep", r.sweep}});
        if (!written.insert(name).second) continue;
        // Only the description, so that a cell is never read as a result.
        writeFileAtomically((dir / "cells" / name).string(), [&](std::ostream& out) { out << toJson(r.run).dump(2) << "\n"; });
    }
    const nlohmann::json j = {{"format", kPlanFormat}, {"version", 1}, {"params", toJson(plan.params)}, {"runs", runs}};
    writeFileAtomically((dir / "plan.json").string(), [&](std::ostream& out) { out << j.dump(2) << "\n"; });
}

ControlledPlan readControlledPlan(const fs::path& dir) {
    const fs::path file = dir / "plan.json";
    if (!fs::exists(file)) throw FileError(file.string(), "no plan here (mrcompare bench controlled ... --plan DIR writes one)");
    const nlohmann::json j = readJsonFile(file.string());
    if (!j.is_object() || j.value("format", "") != kPlanFormat) throw FileError(file.string(), "not a controlled-benchmark plan");
    ControlledPlan plan = makeControlledPlan(controlledBenchParamsFromJson(j.at("params")));
    // The plan is remade from its parameters; the file's list of runs must be the same.
    std::vector<std::string> listed;
    for (const auto& r : j.value("runs", nlohmann::json::array())) listed.push_back(r.value("cell", ""));
    std::vector<std::string> remade;
    for (const PlannedRun& r : plan.runs) remade.push_back(runFileName(r.run));
    if (listed != remade)
        throw FileError(file.string(), "its runs are not the ones its parameters make (written by another version of mrcompare?)");
    return plan;
}

std::vector<CellRun> runControlledCells(const std::vector<fs::path>& cells, bool force, const CellProgress& progress) {
    std::vector<CellRun> runs;
    std::optional<PreparedControlledScene> prepared;
    for (const fs::path& cell : cells) {
        const fs::path results = planFolderOf(cell) / "results";
        const fs::path result_file = results / cell.filename();
        CellRun run;
        run.cell = cell;
        if (!force && fs::exists(result_file)) {
            run.skipped = true;
            run.result = controlledResultFromJson(readJsonFile(result_file.string()));
        } else {
            const ControlledCase c = controlledCaseFromJson(readJsonFile(cell.string()));
            if (runFileName(c) != cell.filename().string())
                throw FileError(cell.string(), "describes the cell " + runFileName(c) + ", not the one its name says");
            if (!prepared || !sameScene(prepared->params, c)) {
                prepared.reset();  // one scene in memory at a time
                prepared = prepareControlledScene(c);
            }
            run.result = runControlled(*prepared, c);
            fs::create_directories(results);
            // Atomically: a task killed while writing leaves no result, and the cell is run again.
            writeFileAtomically(result_file.string(), [&](std::ostream& out) { out << toJson(run.result).dump(2) << "\n"; });
        }
        if (progress) progress(run);
        runs.push_back(run);
    }
    return runs;
}

MergedControlledBench mergeControlledBench(const fs::path& dir) {
    const ControlledPlan plan = readControlledPlan(dir);
    MergedControlledBench merged;
    merged.report.params = plan.params;
    std::map<std::string, std::optional<ControlledResult>> results;
    for (const std::string& cell : plan.cells) {
        const fs::path file = dir / "results" / cell;
        if (fs::exists(file)) results[cell] = controlledResultFromJson(readJsonFile(file.string()));
        else {
            results[cell] = std::nullopt;
            merged.missing.push_back(cell);
        }
    }
    for (const PlannedRun& r : plan.runs) {
        const auto& found = results.at(runFileName(r.run));
        if (!found) continue;
        (r.sweep ? merged.report.sweep_runs : merged.report.table_runs).push_back(*found);
    }
    double seconds = 0;
    for (const auto& [cell, result] : results)
        if (result) seconds += result->registration_seconds;
    merged.report.seconds = seconds;  // the registrations' own time; preparation ran on the tasks
    return merged;
}

fs::path writeSlurmScripts(const ControlledPlan& plan, const fs::path& dir, const SlurmParams& params) {
    if (params.cells_per_task < 0 || params.cpus_per_task < 1 || !(params.seconds_per_cell > 0))
        throw ParameterError("Slurm: cells per task must be 0 or more, CPUs per task 1 or more, the seconds per cell positive");
    const fs::path root = fs::absolute(dir).lexically_normal();
    const fs::path slurm = root / "slurm";
    fs::create_directories(slurm / "logs");
    // Tasks: the distinct cells in order, cut where the prepared scene changes (or every
    // cells_per_task cells), so that each task prepares each of its scenes once.
    std::vector<std::vector<std::string>> tasks;
    std::optional<ControlledSceneParams> scene;
    std::set<std::string> seen;
    for (const PlannedRun& r : plan.runs) {
        const std::string name = runFileName(r.run);
        if (!seen.insert(name).second) continue;
        const bool new_scene = !scene || !sameScene(*scene, r.run);
        const bool full = !tasks.empty() && params.cells_per_task > 0 && static_cast<int>(tasks.back().size()) >= params.cells_per_task;
        if (tasks.empty() || full || (params.cells_per_task == 0 && new_scene)) tasks.emplace_back();
        tasks.back().push_back((root / "cells" / name).string());
        scene = r.run;
    }
    std::size_t largest = 0;
    writeFileAtomically((slurm / "tasks.txt").string(), [&](std::ostream& out) {
        for (const auto& task : tasks) {
            largest = std::max(largest, task.size());
            for (std::size_t i = 0; i < task.size(); ++i) out << (i ? " " : "") << shellQuoted(task[i]);
            out << "\n";
        }
    });
    const std::string program = params.mrcompare.empty() ? [] {
        std::error_code error;
        const fs::path self = fs::read_symlink("/proc/self/exe", error);
        return error ? std::string("mrcompare") : self.string();
    }()
                                                         : params.mrcompare;
    // Preparing a scene costs about as much as its cells: the limit is doubled, and never under 5 min.
    const double limit_s = std::max(300.0, 2.0 * params.seconds_per_cell * static_cast<double>(largest));
    writeFileAtomically((slurm / "array.sh").string(), [&](std::ostream& out) {
        out << "#!/bin/bash\n"
            << "# One task per line of tasks.txt: mrcompare bench controlled --run-cell with that line's cells.\n"
            << "#SBATCH --job-name=mrc-bench\n"
            << "#SBATCH --array=1-" << tasks.size() << "\n"
            << "#SBATCH --cpus-per-task=" << params.cpus_per_task << "\n"
            << "#SBATCH --time=" << slurmTime(limit_s) << "\n"
            << "#SBATCH --output=" << (slurm / "logs" / "task-%a.out").string() << "\n";
        if (!params.partition.empty()) out << "#SBATCH --partition=" << params.partition << "\n";
        out << "set -euo pipefail\n"
            << "line=$(sed -n \"${SLURM_ARRAY_TASK_ID}p\" " << shellQuoted((slurm / "tasks.txt").string()) << ")\n"
            << "eval \"set -- $line\"\n"
            << "exec " << shellQuoted(program) << " bench controlled --run-cell \"$@\"\n";
    });
    writeFileAtomically((slurm / "submit.sh").string(), [&](std::ostream& out) {
        out << "#!/bin/bash\n"
            << "# Submits the plan's cells as a job array and the merge as a job that runs after it.\n"
            << "set -euo pipefail\n"
            << "array=$(sbatch --parsable " << shellQuoted((slurm / "array.sh").string()) << ")\n"
            << "merge=$(sbatch --parsable --dependency=afterany:\"${array%%;*}\" --job-name=mrc-bench-merge --output="
            << shellQuoted((slurm / "logs" / "merge.out").string()) << " --wrap "
            << shellQuoted(shellQuoted(program) + " bench controlled --merge " + shellQuoted(root.string()) + " --out " +
                           shellQuoted((root / "report").string()))
            << ")\n"
            << "echo \"array job $array, merge job $merge\"\n";
    });
    fs::permissions(slurm / "array.sh", fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
    fs::permissions(slurm / "submit.sh", fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
    return slurm / "submit.sh";
}

}  // namespace mrc::eval
