// mrcompare register SOURCE TARGET: the registration pipeline from the command line.
#include "../command.h"
#include "mrc/document/export_files.h"
#include "mrc/io/world_import.h"
#include "mrc/model/apply_transform.h"
#include "mrc/registration/pipeline.h"
#include "mrc/util/atomic_file.h"
#include "mrc/util/error.h"
#include "mrc/util/hash.h"

#include <nlohmann/json.hpp>

#include <iomanip>
#include <sstream>
#include <tuple>

namespace mrc::cli {

namespace {


}  // namespace

void addRegisterCommand(CLI::App& app, Context& context) {
    auto* command = app.add_subcommand("register", "Register a reconstruction (source) to a scan (target)");
    struct Arguments {
        std::string source, target, preset = "auto", coarse, fine, tau, density, initial, out, aligned, anchor, up = "+y";
        bool unity = false, matrix = false;
        long long mesh_samples = -1;
        std::vector<std::string> source_options, target_options;
        double radius = -1, voxel = -1, noise_bound = -1, normal_radius = -1, fpfh_radius = -1, ratio = -1, fine_voxel = -1,
               max_correspondence = -1, fitness_distance = -1;
        bool no_mutual = false, retry = false, no_turns = false;
    };
    auto a = std::make_shared<Arguments>();
    // The defaults --help shows are the paper's real-world settings, which auto scales to the data.
    const registration::PipelineParams paper = registration::preset("paper-realworld");
    const auto metres = [](double m) {
        std::ostringstream text;
        text << m << " m";
        return text.str();
    };
    command->add_option("source", a->source, "Reconstruction: 3DGS, mesh or point cloud")->required();
    command->add_option("target", a->target, "Scan of the room (point cloud)")->required();
    command->add_option("--preset", a->preset, "auto (the paper's values scaled to the data), paper-realworld (the paper's as they are), paper-replica, fast or robust")->capture_default_str();
    command->add_option("--coarse", a->coarse, "Coarse estimator: tls, turbo, ransac, fgr or none (default: tls)");
    command->add_option("--fine", a->fine, "Fine estimator: vgicp, gicp, icp, icp-plane or none");
    command->add_option("--tau", a->tau, "Anisotropy threshold: auto (median ρ) or a value in [1e-7, 1] (default: auto)");
    command->add_option("--radius", a->radius, "Source crop radius about the model origin, m (default " + metres(paper.source.crop_radius_m) + ", more for large scenes)");
    command->add_option("--density", a->density,
                        "Density filter S,N (cell m, min points) or off (default " + std::to_string(paper.source.density_cell_m).substr(0, 3) + "," +
                            std::to_string(paper.source.density_min_points) + ")");
    command->add_option("--voxel", a->voxel, "Feature voxel size, m (default: auto, from the clouds' spacing and size; the paper's " + metres(paper.features.voxel_m) +
                            " for a room). Alone, it scales every other length with it");
    command->add_option("--noise-bound", a->noise_bound, "TLS-clique noise bound β, m");
    command->add_option("--normal-radius", a->normal_radius, "Normal estimation radius, m");
    command->add_option("--fpfh-radius", a->fpfh_radius, "FPFH radius, m");
    command->add_option("--fine-voxel", a->fine_voxel, "Voxel size both clouds are downsampled to for the fine stage, m");
    command->add_option("--max-correspondence", a->max_correspondence,
                        "Fine stage: farthest a source point's match may be, m (paper: 0.2)");
    command->add_option("--fitness-distance", a->fitness_distance,
                        "A source point within this of the target counts for fitness and the verdict, m (default 0.05)");
    command->add_option("--ratio", a->ratio, "Feature ratio test threshold in (0, 1]; 1 turns it off");
    command->add_flag("--no-mutual", a->no_mutual, "Keep matches that are not mutual nearest neighbours");
    command->add_flag("--no-turns", a->no_turns, "Do not try the room's turned placements before the verdict (see docs/registration-result.md)");
    command->add_flag("--retry", a->retry,
                      "When the result is invalid, try again at twice and half the scale and with RANSAC, keeping the best valid "
                      "attempt (all are recorded in the result)");
    command->add_option("--initial", a->initial, "Initial source-to-target transform (JSON or 4x4 text), for --coarse none");
    command->add_option("--source-option", a->source_options, "Read option for the source, name=value: up=+z, units=mm (repeatable)");
    command->add_option("--target-option", a->target_options, "Read option for the target, name=value: up=+z, units=mm (repeatable)");
    command->add_option("--out", a->out, "Write the result JSON here (schema mrcompare.registration/1)");
    command->add_option("--aligned", a->aligned, "Write the source moved into the target frame here");
    command->add_option("--mesh-samples", a->mesh_samples,
                        "A mesh source is registered as this many area-weighted samples of its surface; 0: its vertices (default " +
                            std::to_string(paper.source.mesh_surface_samples) + ")");
    command->add_option("--anchor", a->anchor,
                        "Anchor the result (as the studio's Export does): NAME for the scan's frame, NAME:UUID for a spatial anchor "
                        "(e.g. a Quest spatial anchor the scan was taken in)");
    command->add_option("--up", a->up, "The anchor frame's up axis: +y, +z, -y, ...")->capture_default_str();
    command->add_flag("--unity", a->unity, "With --out: also NAME.unity.json (the transform in Unity's left-handed convention)");
    command->add_flag("--matrix", a->matrix, "With --out: also NAME.matrix.txt (the 4x4 matrix)");
    command->callback([&context, a] {
        context.action = [&context, a] {
            registration::PipelineParams params = registration::preset(a->preset);
            if (!a->coarse.empty()) params.coarse = registration::coarseMethodFromString(a->coarse);
            if (!a->fine.empty()) {
                params.fine_enabled = a->fine != "none";
                if (params.fine_enabled) params.fine.method = registration::fineMethodFromString(a->fine);
                params.scale.pinned.emplace_back("fine.method");  // the user's choice: auto keeps it
            }
            if (!a->tau.empty()) {
                if (a->tau == "auto") {
                    params.source.tau = -1;
                } else {
                    try {
                        params.source.tau = std::stod(a->tau);
                    } catch (...) {
                        throw ParameterError("--tau must be auto or a number in [1e-7, 1], not '" + a->tau + "'");
                    }
                    if (!(params.source.tau >= 1e-7 && params.source.tau <= 1.0))
                        throw ParameterError("--tau must be in [1e-7, 1]");
                }
            }
            // A length the user gives is theirs: auto scales the others around it.
            const auto pin = [&params](const char* name) { params.scale.pinned.emplace_back(name); };
            if (a->radius >= 0) {
                if (!(a->radius > 0)) throw ParameterError("--radius must be positive");
                params.source.crop_radius_m = a->radius;
                pin("source.crop_radius_m");
            }
            if (!a->density.empty()) {
                if (a->density == "off") {
                    params.source.density_min_points = 1;
                    params.target.density = false;
                } else {
                    const auto comma = a->density.find(',');
                    try {
                        params.source.density_cell_m = params.target.density_cell_m = std::stod(a->density.substr(0, comma));
                        params.source.density_min_points = params.target.density_min_points =
                            comma == std::string::npos ? 3 : std::stoi(a->density.substr(comma + 1));
                    } catch (...) {
                        throw ParameterError("--density must be S,N (e.g. 0.2,3) or off");
                    }
                    if (!(params.source.density_cell_m > 0) || params.source.density_min_points < 1)
                        throw ParameterError("--density needs a positive cell size and at least 1 point");
                    pin("source.density_cell_m");
                    pin("target.density_cell_m");
                }
            }
            if (a->voxel >= 0) {
                if (!(a->voxel > 0)) throw ParameterError("--voxel must be positive");
                params.features.voxel_m = a->voxel;
                pin("features.voxel_m");
            }
            for (auto [value, target, flag, name] :
                 {std::tuple{a->normal_radius, &params.features.normal_radius_m, "--normal-radius", "features.normal_radius_m"},
                  std::tuple{a->fpfh_radius, &params.features.fpfh_radius_m, "--fpfh-radius", "features.fpfh_radius_m"},
                  std::tuple{a->fine_voxel, &params.fine_voxel_m, "--fine-voxel", "fine_voxel_m"},
                  std::tuple{a->max_correspondence, &params.fine.max_correspondence_m, "--max-correspondence", "fine.max_correspondence_m"},
                  std::tuple{a->fitness_distance, &params.fitness_distance_m, "--fitness-distance", "fitness_distance_m"}}) {
                if (value < 0) continue;
                if (!(value > 0)) throw ParameterError(std::string(flag) + " must be positive");
                *target = value;
                pin(name);
            }
            if (a->ratio >= 0) {
                if (!(a->ratio > 0 && a->ratio <= 1)) throw ParameterError("--ratio must be in (0, 1]");
                params.features.match.ratio = static_cast<float>(a->ratio);
            }
            if (a->no_mutual) params.features.match.mutual = false;
            if (a->no_turns) params.turns.enabled = false;
            params.retry.enabled = a->retry;
            if (a->noise_bound >= 0) {
                if (!(a->noise_bound > 0)) throw ParameterError("--noise-bound must be positive");
                params.tls.noise_bound_m = a->noise_bound;
                pin("tls.noise_bound_m");
            }
            if (a->mesh_samples >= 0) params.source.mesh_surface_samples = static_cast<std::size_t>(a->mesh_samples);
            else if (a->mesh_samples != -1) throw ParameterError("--mesh-samples must be 0 or more");
            if ((a->unity || a->matrix) && a->out.empty()) throw ParameterError("--unity and --matrix write beside --out: give --out");
            if (a->anchor.empty() && a->up != "+y") throw ParameterError("--up is the anchor's: give --anchor");
            Transform initial;
            if (!a->initial.empty()) {
                initial = readTransformFile(a->initial);
                // The coarse stage searches globally and takes no start: a pose given with it would be dropped unseen.
                if (params.coarse != registration::CoarseMethod::None)
                    throw ParameterError("--initial is the fine stage's start and needs --coarse none (the coarse stage, " +
                                         std::string(registration::toString(params.coarse)) + ", searches without one)");
            }

            // Both in the world frame (metres, +y up), as the studio reads them: the transform places
            // the source there; file_frame_transform in the document is the same between the files' own axes.
            const io::LoadResult source = io::loadIntoWorld(a->source, io::loadOptionsFromText(a->source, a->source_options));
            const io::LoadResult target = io::loadIntoWorld(a->target, io::loadOptionsFromText(a->target, a->target_options));
            if (!context.json)
                for (const auto* loaded : {&source, &target})
                    for (const auto& warning : loaded->report.warnings) context.err << "mrcompare: warning: " << warning << "\n";
            const PointCloud* target_cloud = std::get_if<PointCloud>(&target.data);
            PointCloud target_points;
            if (!target_cloud) {  // a mesh or splats as target: register against its vertices / centres
                target_points = asPointCloud(target.data);
                target_cloud = &target_points;
            }
            const registration::RegistrationResult result =
                registration::registerAssets(source.data, *target_cloud, params, initial);
            // The same document the studio exports: anchored to the scan's frame, with Unity's form,
            // every parameter by name and the files' import frames.
            const document::AnchorFrame anchor = a->anchor.empty() ? document::AnchorFrame{} : document::anchorFromText(a->anchor, a->up);
            nlohmann::json document = document::anchoredDocument(result, params, anchor, document::fileFacts(a->source, source),
                                                                 document::fileFacts(a->target, target));
            // The residual summary the studio shows and exports: every source element at the result's pose.
            document["residuals"] = document::residualSummary(
                registration::computeResiduals(positionsOf(source.data), result.transform, *target_cloud, document::exportResidualParams()));
            if (!a->out.empty()) document::writeExport(document, a->out, {a->unity, a->matrix, nullptr});
            if (!a->aligned.empty()) {
                AssetData moved = source.data;
                applyTransform(moved, result.transform);
                io::save(a->aligned, moved);
            }
            if (context.json) {
                context.out << document.dump(2) << "\n";
            } else {
                const registration::PipelineParams& used = registration::parametersUsed(result, params);
                const auto q = result.transform.quaternionWxyz();
                const Eigen::Vector3d& t = result.transform.translation();
                context.out << std::fixed << std::setprecision(4) << verdictWord(result.validity)
                            << " registration of " << a->source << " to " << a->target << "\n"
                            << "  fitness " << result.fitness * 100 << " % within " << used.fitness_distance_m * 1000
                            << " mm, inlier RMSE " << result.inlier_rmse_m * 1000 << " mm\n"
                            << "  rotation (w x y z) " << q[0] << " " << q[1] << " " << q[2] << " " << q[3]
                            << ", translation " << t.x() << " " << t.y() << " " << t.z() << " m\n"
                            << "  correspondences " << result.correspondences << ", max clique " << result.tls.max_clique;
                // τ filters splats only: a mesh or point cloud source has none to apply.
                if (std::holds_alternative<GaussianCloud>(source.data)) context.out << ", τ " << std::setprecision(6) << result.tau_used;
                else context.out << ", τ n/a (not splats)";
                context.out << std::setprecision(3) << "\n";
                context.out << "  scale: " << result.scale.explanation << "\n"
                            << std::defaultfloat << "  lengths: normals " << used.features.normal_radius_m << " m, FPFH "
                            << used.features.fpfh_radius_m << " m, noise bound " << used.tls.noise_bound_m << " m, fine voxel "
                            << used.fine_voxel_m << " m, VGICP voxel " << used.fine.voxel_resolution_m << " m, fine pairs within "
                            << used.fine.max_correspondence_m << " m, density cells " << used.source.density_cell_m << " / "
                            << used.target.density_cell_m << " m, fitness within " << used.fitness_distance_m << " m\n"
                            << std::fixed;
                if (result.source_outside_crop > 0)
                    context.out << "  crop: " << result.source_outside_crop << " of " << result.source_points << " source points ("
                                << std::setprecision(1) << 100.0 * static_cast<double>(result.source_outside_crop) / static_cast<double>(std::max<std::size_t>(1, result.source_points))
                                << " %) lie beyond " << used.source.crop_radius_m << " m of the crop centre and were left out (--radius widens it)\n"
                                << std::setprecision(3);
                context.out << "  time";
                for (const auto& s : result.timings) context.out << " " << s.stage << " " << s.seconds << " s,";
                context.out << " total " << result.total_seconds << " s\n";
                for (std::size_t i = 0; i < result.attempts.size(); ++i) {
                    const auto& attempt = result.attempts[i];
                    context.out << "  attempt " << i + 1 << " (" << attempt.change << "): " << attempt.status << ", fitness "
                                << std::setprecision(1) << attempt.fitness * 100 << " %"
                                << (static_cast<int>(i) == result.chosen_attempt ? " ← the result" : "")
                                << (attempt.reason.empty() ? "" : "; " + attempt.reason.text()) << "\n" << std::setprecision(3);
                }
                for (const auto& reason : result.validity.reasons) context.out << "  note: " << reason << "\n";
            }
            return result.validity.valid ? 0 : 1;
        };
    });
}

}  // namespace mrc::cli
