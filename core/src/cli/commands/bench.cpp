// mrcompare bench controlled: the paper's controlled benchmark (success table and tau sweep).
#include "../command.h"
#include "mrc/eval/controlled_bench.h"
#include "mrc/eval/controlled_sweep.h"
#include "mrc/registration/pipeline.h"
#include "mrc/util/error.h"
#include "mrc/util/text_file.h"

#include <nlohmann/json.hpp>


namespace mrc::cli {
namespace {

void addControlledCommand(CLI::App& bench, Context& context) {
    auto* command = bench.add_subcommand("controlled", "The controlled benchmark: simulated scans of procedural rooms, synthetic "
                                                       "3DGS reconstructions, success table and anisotropy (tau) sweep");
    struct Arguments {
        std::vector<std::string> scenes, scene_files, methods, filters, profiles;
        std::vector<std::uint64_t> seeds;
        std::vector<double> taus;
        std::string out, rerun, plan, merge, partition;
        std::vector<std::string> run_cells;
        bool quick = false, sweep_only = false, no_sweep = false, retry = false, force = false, slurm = false;
        int cells_per_task = 0, cpus_per_task = 2;
        double seconds_per_cell = 20.0;
        std::size_t splats = 0;
        double walk_seconds = 0.0;
    };
    auto a = std::make_shared<Arguments>();
    command->add_option("--scenes", a->scenes, "Rooms (default: all eight, or none with --scene-file)")->delimiter(',');
    command->add_option("--scene-file", a->scene_files,
                        "A room mesh of your own (glTF, OBJ, PLY...; e.g. a Replica or ScanNet room) run with the same protocol; "
                        "repeatable, each named by its file's stem");
    command->add_option("--seeds", a->seeds, "Seeds of rooms, scans and reconstructions (default: 1,2,3; quick 1)")->delimiter(',');
    command->add_option("--methods", a->methods, "Methods of the table (default: icp,gicp,vgicp,tls+vgicp,turbo+vgicp,"
                                                 "ransac+vgicp,fgr+vgicp)")->delimiter(',');
    command->add_option("--filters", a->filters, "Filter settings of the table: on, off or on,off (default)")->delimiter(',');
    command->add_option("--profiles", a->profiles, "Reconstruction profiles: standard, mcmc (default both)")->delimiter(',');
    command->add_option("--tau", a->taus, "Tau grid of the sweep (default 1,1e-1,...,1e-7; the median is always added)")
        ->delimiter(',');
    command->add_flag("--tau-sweep", a->sweep_only, "Run only the tau sweep");
    command->add_flag("--no-tau-sweep", a->no_sweep, "Run only the success table");
    command->add_flag("--quick", a->quick, "2 scenes, 3 tau values, smaller reconstructions (about a minute)");
    command->add_option("--splats", a->splats, "Splats per reconstruction (default 60000; quick 30000)");
    command->add_option("--walk", a->walk_seconds, "Length of each scan walk, s (default 6; quick 4.5)");
    command->add_flag("--retry", a->retry, "Register with the pipeline's retries when a run is invalid, as the studio does");
    command->add_option("--out", a->out, "Report folder (tables, CSV, PNG charts, runs/*.json)");
    command->add_option("--rerun", a->rerun, "Re-run one cell from its runs/*.json and print the result");
    command->add_option("--plan", a->plan, "Write the plan into this folder (plan.json, cells/*.json) instead of running it");
    command->add_flag("--slurm", a->slurm, "With --plan: also write a Slurm job array for it (slurm/submit.sh)");
    command->add_option("--cells-per-task", a->cells_per_task, "With --slurm: cells per array task (default: one prepared scene's)");
    command->add_option("--cpus-per-task", a->cpus_per_task, "With --slurm: CPUs per array task")->capture_default_str();
    command->add_option("--seconds-per-cell", a->seconds_per_cell, "With --slurm: the estimate a task's time limit is made from")
        ->capture_default_str();
    command->add_option("--partition", a->partition, "With --slurm: the Slurm partition (default: the cluster's)");
    command->add_option("--run-cell", a->run_cells, "Run these cells of a plan (PLAN/cells/*.json), their results into PLAN/results/");
    command->add_flag("--force", a->force, "With --run-cell: run cells that have a result already");
    command->add_option("--merge", a->merge, "Build the report from a plan's finished cells (into --out, default PLAN/report)");
    command->callback([&context, a] {
        context.action = [&context, a] {
            if (!a->rerun.empty()) {
                const eval::ControlledResult r = eval::runControlledCase(eval::controlledCaseFromJson(readJsonFile(a->rerun)));
                context.out << eval::toJson(r).dump(2) << "\n";
                return r.success ? 0 : 1;
            }
            if (!a->run_cells.empty()) {
                std::vector<std::filesystem::path> cells(a->run_cells.begin(), a->run_cells.end());
                eval::runControlledCells(cells, a->force, [&](const eval::CellRun& run) {
                    context.err << (run.skipped ? "done already " : "ran ") << run.cell.filename().string() << ": "
                                << (run.result.success ? "ok" : "FAIL") << "\n";
                });
                return 0;  // a cell that does not register is a result; a bad cell file is an error (thrown)
            }
            if (!a->merge.empty()) {
                const eval::MergedControlledBench merged = eval::mergeControlledBench(a->merge);
                const std::string out = a->out.empty() ? (std::filesystem::path(a->merge) / "report").string() : a->out;
                const nlohmann::json summary = eval::writeControlledBenchReport(merged.report, out);
                if (context.json) {
                    nlohmann::json j = summary;
                    j["missing_cells"] = merged.missing;
                    context.out << j.dump(2) << "\n";
                } else {
                    if (merged.report.params.success_table) context.out << eval::successTableMarkdown(merged.report) << "\n";
                    if (merged.report.params.tau_sweep) context.out << "Tau sweep:\n" << eval::tauSweepSummary(merged.report) << "\n";
                    context.out << "Report written to " << out << "\n";
                }
                for (const std::string& cell : merged.missing) context.err << "mrcompare: not finished: " << cell << "\n";
                if (!merged.missing.empty())
                    context.err << "mrcompare: " << merged.missing.size() << " of the plan's cells have no result yet; the report "
                                << "holds the others\n";
                return merged.missing.empty() ? 0 : 1;
            }
            if (a->slurm && a->plan.empty()) throw ParameterError("--slurm writes a plan's job array: give --plan DIR");
            if (a->out.empty() && a->plan.empty()) throw ParameterError("--out DIR is required (or --rerun FILE, --plan DIR, --run-cell, --merge)");
            if (a->sweep_only && a->no_sweep) throw ParameterError("--tau-sweep and --no-tau-sweep exclude each other");
            eval::ControlledBenchParams p = a->quick ? eval::ControlledBenchParams::quick() : eval::ControlledBenchParams{};
            if (!a->scenes.empty()) p.scenes = a->scenes;
            if (!a->scene_files.empty()) {
                p.scene_files = a->scene_files;
                if (a->scenes.empty()) p.scenes.clear();  // only the user's rooms, unless rooms are named too
            }
            if (!a->seeds.empty()) p.seeds = a->seeds;
            if (!a->methods.empty()) p.methods = a->methods;
            if (!a->taus.empty()) p.tau_values = a->taus;
            if (a->splats) p.splats = a->splats;
            if (a->walk_seconds > 0) p.walk_seconds = a->walk_seconds;
            if (!a->filters.empty()) {
                p.filters.clear();
                for (const std::string& f : a->filters) {
                    if (f != "on" && f != "off") throw ParameterError("--filters takes on, off or on,off, not '" + f + "'");
                    p.filters.push_back(f == "on");
                }
            }
            if (!a->profiles.empty()) {
                p.profiles.clear();
                for (const std::string& name : a->profiles) p.profiles.push_back(sim::splatProfileFromString(name));
            }
            for (const std::string& m : p.methods) {  // fail before an hour of work, not in the middle
                const auto plus = m.find('+');
                if (plus != std::string::npos) registration::coarseMethodFromString(m.substr(0, plus));
                registration::fineMethodFromString(plus == std::string::npos ? m : m.substr(plus + 1));
            }
            p.retry = a->retry;
            p.success_table = !a->sweep_only;
            p.tau_sweep = !a->no_sweep;
            if (!a->plan.empty()) {
                const eval::ControlledPlan plan = eval::makeControlledPlan(p);
                eval::writeControlledPlan(plan, a->plan);
                context.out << plan.cells.size() << " cells planned in " << a->plan << " (" << plan.runs.size() << " runs)\n";
                if (a->slurm) {
                    eval::SlurmParams slurm;
                    slurm.cells_per_task = a->cells_per_task;
                    slurm.cpus_per_task = a->cpus_per_task;
                    slurm.seconds_per_cell = a->seconds_per_cell;
                    slurm.partition = a->partition;
                    context.out << "Slurm: " << eval::writeSlurmScripts(plan, a->plan, slurm).string() << "\n";
                }
                return 0;
            }
            const eval::ControlledBenchReport report =
                eval::runControlledBench(p, [&context](const std::string& line) {
                    context.err << line << "\n";
                    return true;
                });
            const nlohmann::json summary = eval::writeControlledBenchReport(report, a->out);
            if (context.json) {
                context.out << summary.dump(2) << "\n";
            } else {
                if (p.success_table) context.out << eval::successTableMarkdown(report) << "\n";
                if (p.tau_sweep) context.out << "Tau sweep:\n" << eval::tauSweepSummary(report) << "\n";
                context.out << "Report written to " << a->out << " in " << report.seconds << " s\n";
            }
            return 0;
        };
    });
}

}  // namespace

void addBenchCommand(CLI::App& app, Context& context) {
    auto* bench = app.add_subcommand("bench", "Benchmarks that measure accuracy and speed");
    bench->require_subcommand(1);
    addControlledCommand(*bench, context);
}

}  // namespace mrc::cli
