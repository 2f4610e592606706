// The controlled benchmark as a sweep of cells for many machines (a Slurm cluster, or several
// shells): `mrcompare bench controlled ... --plan DIR` writes what a run would do without doing it
// (DIR/plan.json, and one JSON per run in DIR/cells/, the form `--rerun` reads); `--run-cell
// FILE...` runs cells anywhere, each prepared scene once per batch, writing DIR/results/<cell>.json
// atomically (a cell that fails or is killed leaves no result, and a rerun fills only the missing
// ones); `--merge DIR` builds the same tables, charts and summary as a local run from whatever has
// finished, listing what has not. `--slurm` writes a job-array script for the plan.
#pragma once

#include "mrc/eval/controlled_bench.h"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace mrc::eval {

struct ControlledPlan {
    ControlledBenchParams params;   // with its defaults filled in
    std::vector<PlannedRun> runs;   // in the local run's order (a cell may appear twice: see planControlledBench)
    std::vector<std::string> cells; // the distinct cells' file names, in that order
};

ControlledPlan makeControlledPlan(ControlledBenchParams params);
// DIR/plan.json and DIR/cells/*.json (the folder is created; an existing plan there is replaced).
void writeControlledPlan(const ControlledPlan& plan, const std::filesystem::path& dir);
// Throws FileError naming the file when DIR holds no plan.
ControlledPlan readControlledPlan(const std::filesystem::path& dir);

// Runs cells (files in a plan's cells/ folder); the results go into that plan's results/.
struct CellRun {
    std::filesystem::path cell;
    bool skipped = false;  // its result was there already
    ControlledResult result;
};
using CellProgress = std::function<void(const CellRun&)>;
std::vector<CellRun> runControlledCells(const std::vector<std::filesystem::path>& cells, bool force = false,
                                        const CellProgress& progress = {});

struct MergedControlledBench {
    ControlledBenchReport report;      // the finished cells, in the plan's order
    std::vector<std::string> missing;  // cells without a result
};
MergedControlledBench mergeControlledBench(const std::filesystem::path& dir);

// A Slurm job array for the plan: one task per batch of cells (batches keep a scene's cells
// together, so it is prepared once), CPUs and time per task from `seconds_per_cell`, and the merge
// as a job that depends on the array.
struct SlurmParams {
    int cells_per_task = 0;          // 0: all the cells of one prepared scene per task
    int cpus_per_task = 2;
    double seconds_per_cell = 20.0;  // the time limit per task is this times its cells, doubled, at least 5 min
    std::string mrcompare;           // the program the tasks run (default: this one)
    std::string partition;           // empty: the cluster's default
};
// Writes DIR/slurm/tasks.txt (the cells of each task, a line each), DIR/slurm/array.sh and
// DIR/slurm/submit.sh (sbatch the array, then the merge with --dependency=afterany); returns the
// path of submit.sh.
std::filesystem::path writeSlurmScripts(const ControlledPlan& plan, const std::filesystem::path& dir, const SlurmParams& params);

}  // namespace mrc::eval
