// The controlled benchmark as a sweep of cells (mrc/eval/controlled_sweep.h): a plan's cells run
// in batches (and through the Slurm array script, by hand, as its tasks would) merge into the same
// tables as a local run of the same plan; the merge lists what has not finished; a rerun fills
// only the missing cells; bad cells and folders are refused by name.
#include "test_helpers.h"

#include "mrc/cli/cli.h"
#include "mrc/eval/controlled_sweep.h"
#include "mrc/util/error.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace mrc::eval {
namespace {

namespace fs = std::filesystem;

ControlledBenchParams tinyBench() {
    ControlledBenchParams p;
    p.scenes = {"closet"};
    p.seeds = {1};
    p.profiles = {sim::SplatProfile::Standard, sim::SplatProfile::Mcmc};
    p.methods = {"tls+vgicp"};
    p.filters = {true};
    p.tau_values = {1.0, 1e-2};
    p.splats = 20000;
    p.walk_seconds = 3.0;
    return p;
}

std::string readText(const fs::path& path) {
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

int run(const std::vector<std::string>& args, std::string* out = nullptr) {
    std::vector<const char*> argv;
    for (const auto& a : args) argv.push_back(a.c_str());
    std::ostringstream o, e;
    const int status = cli::run(static_cast<int>(argv.size()), argv.data(), o, e);
    if (out) *out = o.str() + e.str();
    return status;
}

}  // namespace

TEST(ControlledSweep, CellsRunInBatchesMergeIntoTheLocalRunsTables) {
    const fs::path dir = test::tempDir("controlled_sweep");
    const ControlledPlan plan = makeControlledPlan(tinyBench());
    // Per profile: the table's cell (which is also the sweep's tau = 1), tau 1e-2 and auto.
    ASSERT_EQ(plan.cells.size(), 6u);
    ASSERT_EQ(plan.runs.size(), 8u);
    writeControlledPlan(plan, dir / "plan");
    std::vector<fs::path> cells;
    for (const std::string& c : plan.cells) cells.push_back(dir / "plan" / "cells" / c);
    ASSERT_TRUE(fs::exists(cells.front()));

    // Half of them: the merge builds what it can and names the rest.
    const std::vector<fs::path> first(cells.begin(), cells.begin() + 3);
    runControlledCells(first);
    MergedControlledBench partial = mergeControlledBench(dir / "plan");
    EXPECT_EQ(partial.missing, (std::vector<std::string>{plan.cells[3], plan.cells[4], plan.cells[5]}));
    std::string said;
    EXPECT_EQ(run({"mrcompare", "bench", "controlled", "--merge", (dir / "plan").string()}, &said), 1);
    EXPECT_NE(said.find("not finished: " + plan.cells[5]), std::string::npos) << said;

    // The rest, then a second pass over all: nothing runs twice.
    runControlledCells({cells.begin() + 3, cells.end()});
    const auto before = fs::last_write_time(dir / "plan" / "results" / plan.cells[0]);
    fs::remove(dir / "plan" / "results" / plan.cells[4]);  // as a killed task leaves it: no result
    const std::vector<CellRun> again = runControlledCells(cells);
    for (std::size_t i = 0; i < again.size(); ++i) EXPECT_EQ(again[i].skipped, i != 4) << plan.cells[i];
    EXPECT_EQ(fs::last_write_time(dir / "plan" / "results" / plan.cells[0]), before);

    ASSERT_EQ(run({"mrcompare", "bench", "controlled", "--merge", (dir / "plan").string(), "--out", (dir / "merged").string()}, &said), 0)
        << said;
    const ControlledBenchReport local = runControlledBench(tinyBench());
    writeControlledBenchReport(local, (dir / "local").string());
    EXPECT_EQ(readText(dir / "merged" / "success_table.md"), readText(dir / "local" / "success_table.md"));
    const auto sweep = [](const fs::path& csv) {  // without the timing column
        std::istringstream in(readText(csv));
        std::string text;
        for (std::string line; std::getline(in, line);) text += line.substr(0, line.rfind(',')) + "\n";
        return text;
    };
    EXPECT_EQ(sweep(dir / "merged" / "tau_sweep.csv"), sweep(dir / "local" / "tau_sweep.csv"));
    EXPECT_FALSE(readText(dir / "merged" / "success_table.md").empty());
}

TEST(ControlledSweep, TheSlurmArraysTasksRunTheirCellsAndTheMergeFollows) {
    const fs::path dir = test::tempDir("controlled_sweep_slurm");
    std::string said;
    // On the command line: the plan with its job array.
    ASSERT_EQ(run({"mrcompare", "bench", "controlled", "--scenes", "closet", "--seeds", "1", "--profiles", "standard", "--methods",
                   "tls+vgicp", "--filters", "on", "--tau", "1,1e-2", "--splats", "20000", "--walk", "3", "--plan", dir.string(), "--slurm",
                   "--cells-per-task", "2"},
                  &said),
              0)
        << said;
    EXPECT_NE(said.find("3 cells planned"), std::string::npos) << said;
    // The scripts again for this build's mrcompare (in process, the CLI's own program is this test).
    SlurmParams slurm;
    slurm.cells_per_task = 2;
    slurm.mrcompare = MRC_MRCOMPARE;
    writeSlurmScripts(readControlledPlan(dir), dir, slurm);
    const std::string array = readText(dir / "slurm" / "array.sh");
    EXPECT_NE(array.find("#SBATCH --array=1-2"), std::string::npos) << array;  // 3 cells, 2 a task
    EXPECT_NE(readText(dir / "slurm" / "submit.sh").find("--dependency=afterany:"), std::string::npos);
    // Each task as Slurm would start it.
    for (int task : {1, 2}) {
        const fs::path log = dir / ("task" + std::to_string(task) + ".log");
        const std::string command =
            "SLURM_ARRAY_TASK_ID=" + std::to_string(task) + " bash '" + (dir / "slurm" / "array.sh").string() + "' > '" + log.string() + "' 2>&1";
        ASSERT_EQ(std::system(command.c_str()), 0) << readText(log);
    }
    ASSERT_EQ(run({"mrcompare", "bench", "controlled", "--merge", dir.string()}, &said), 0) << said;
    EXPECT_TRUE(fs::exists(dir / "report" / "success_table.md"));
}

TEST(ControlledSweep, BadCellsAndFoldersAreRefusedByName) {
    const fs::path dir = test::tempDir("controlled_sweep_bad");
    const ControlledPlan plan = makeControlledPlan(tinyBench());
    writeControlledPlan(plan, dir / "plan");
    // A cell outside a plan, and one whose text is another cell's.
    fs::copy_file(dir / "plan" / "cells" / plan.cells[0], dir / "stray.json");
    try {
        runControlledCells({dir / "stray.json"});
        ADD_FAILURE() << "a cell outside a plan ran";
    } catch (const FileError& e) {
        EXPECT_NE(std::string(e.what()).find("stray.json"), std::string::npos) << e.what();
    }
    fs::copy_file(dir / "plan" / "cells" / plan.cells[1], dir / "plan" / "cells" / plan.cells[0], fs::copy_options::overwrite_existing);
    EXPECT_THROW(runControlledCells({dir / "plan" / "cells" / plan.cells[0]}), FileError);
    EXPECT_THROW(mergeControlledBench(dir / "nothing"), FileError);
    std::string said;
    EXPECT_NE(run({"mrcompare", "bench", "controlled", "--slurm", "--out", dir.string()}, &said), 0);
    EXPECT_NE(said.find("--plan"), std::string::npos) << said;
}

}  // namespace mrc::eval
