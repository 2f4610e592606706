// mrcompare demo: the main job on the built-in sample scene (what `./mrc demo` runs).
#include "../command.h"
#include "mrc/io/world_import.h"
#include "mrc/eval/controlled_bench.h"
#include "mrc/inspect/asset_info.h"
#include "mrc/registration/pipeline.h"
#include "mrc/document/registration_document.h"
#include "mrc/sample/sample_scene.h"

#include <nlohmann/json.hpp>

#include "mrc/util/atomic_file.h"

#include <chrono>
#include <filesystem>
#include <iomanip>

namespace mrc::cli {

void addDemoCommand(CLI::App& app, Context& context) {
    auto* command = app.add_subcommand("demo", "Generate the sample room scan and reconstruction, inspect and register them");
    auto folder = std::make_shared<std::string>("mrc-demo");
    auto seed = std::make_shared<std::uint64_t>(sample::SampleSceneParams{}.seed);
    command->add_option("--out", *folder, "Folder for the sample's files")->capture_default_str();
    command->add_option("--seed", *seed, "Seed of the sample scene")->capture_default_str();
    command->callback([&context, folder, seed] {
        context.action = [&context, folder, seed] {
            sample::SampleSceneParams params;
            params.seed = *seed;
            const auto start = std::chrono::steady_clock::now();
            const sample::SampleScene scene = sample::generateSampleScene(params);
            const sample::SampleSceneFiles files = sample::writeSampleScene(scene, *folder);
            const double generate_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

            // Inspect what was written by reading it back, as a user's files would be.
            const inspect::AssetInfo scan = inspect::describe(files.scan, io::loadIntoWorld(files.scan));
            const inspect::AssetInfo reconstruction = inspect::describe(files.reconstruction, io::loadIntoWorld(files.reconstruction));
            const Transform& truth = scene.reconstruction_to_scan;
            const double angle_deg = truth.rotation().angularDistance(Eigen::Quaterniond::Identity()) * 180.0 / M_PI;

            // The main job: register the reconstruction to the scan and compare with the truth.
            const registration::PipelineParams pipeline = registration::preset("paper-realworld");
            const io::LoadResult source = io::loadIntoWorld(files.reconstruction), target = io::loadIntoWorld(files.scan);
            const registration::RegistrationResult result =
                registration::registerAssets(source.data, std::get<PointCloud>(target.data), pipeline);
            // The full document, as the studio exports it; paths relative to the document's folder.
            nlohmann::json source_facts = document::fileFacts(files.reconstruction, source);
            nlohmann::json target_facts = document::fileFacts(files.scan, target);
            source_facts["path"] = std::filesystem::path(files.reconstruction).filename().string();
            target_facts["path"] = std::filesystem::path(files.scan).filename().string();
            nlohmann::json document = document::anchoredDocument(result, pipeline, {}, source_facts, target_facts);
            const double rotation_error_deg = result.transform.rotationErrorDegrees(truth);
            const double translation_error_m = result.transform.translationErrorMetres(truth);
            document["error_against_ground_truth"] = {{"rotation_deg", rotation_error_deg}, {"translation_m", translation_error_m}};
            const std::string result_path = (std::filesystem::path(*folder) / "registration.json").string();
            writeFileAtomically(result_path, [&](std::ostream& out) { out << document.dump(2) << "\n"; });
            if (context.json) {
                context.out << nlohmann::json{{"scan", inspect::toJson(scan)},
                                              {"reconstruction", inspect::toJson(reconstruction)},
                                              {"ground_truth", files.ground_truth},
                                              {"reconstruction_to_scan", toJson(truth)},
                                              {"registration", document},
                                              {"generate_seconds", generate_s}}
                                   .dump(2)
                               << "\n";
                return 0;
            }
            context.out << "MR-Compare demo: sample room (seed " << params.seed << ") written to " << *folder << " in "
                        << std::fixed << std::setprecision(2) << generate_s << " s\n\n"
                        << "Scan (what a headset depth scan of the room gives):\n"
                        << inspect::toText(scan) << "\n"
                        << "Reconstruction (3DGS-like, in its own frame):\n"
                        << inspect::toText(reconstruction) << "\n"
                        << "Ground truth (" << files.ground_truth << "): the reconstruction sits "
                        << std::setprecision(1) << angle_deg << " deg / " << std::setprecision(3)
                        << truth.translation().norm() << " m away from the scan.\n\n";
            context.out << "Registration (" << pipeline.features.voxel_m << " m features, TLS-clique + "
                        << registration::toString(pipeline.fine.method) << "): " << verdictWord(result.validity)
                        << "\n  error against the ground truth: " << std::setprecision(3) << rotation_error_deg << " deg, "
                        << std::setprecision(1) << translation_error_m * 1000.0 << " mm\n  fitness " << result.fitness * 100.0
                        << " % of the source within " << pipeline.fitness_distance_m * 1000.0 << " mm of the scan\n  time";
            context.out << std::setprecision(3);
            for (const auto& stage : result.timings) context.out << " " << stage.stage << " " << stage.seconds << " s,";
            context.out << " total " << result.total_seconds << " s\n";
            for (const auto& reason : result.validity.reasons) context.out << "  note: " << reason << "\n";
            context.out << "  result written to " << result_path << "\n";

            // A slice of the controlled benchmark: simulated headset scans of two procedural rooms,
            // synthetic 3DGS / 3DGS-MCMC reconstructions in unknown SfM frames, scored per camera pose.
            eval::ControlledBenchParams bench = eval::ControlledBenchParams::quick();
            bench.methods = {"vgicp", "tls+vgicp", "turbo+vgicp"};
            bench.tau_sweep = false;
            bench.retry = true;  // as the studio registers
            const eval::ControlledBenchReport controlled = eval::runControlledBench(bench);
            const std::string controlled_dir = (std::filesystem::path(*folder) / "controlled").string();
            eval::writeControlledBenchReport(controlled, controlled_dir);
            context.out << "\nControlled benchmark (quick slice, " << std::setprecision(1) << controlled.seconds
                        << " s; the full run: mrcompare bench controlled --out DIR):\n\n"
                        << eval::successTableMarkdown(controlled) << "  report written to " << controlled_dir << "\n";
            return result.validity.valid ? 0 : 1;
        };
    });
}

}  // namespace mrc::cli
