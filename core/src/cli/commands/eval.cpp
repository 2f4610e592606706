// mrcompare eval markers: the ArUco markers each image shows, for checking a setup.
// mrcompare eval aruco: the registration error at the markers (their poses in images and renders).
// mrcompare eval visual: the objective visual consistency of registered reconstructions with the
// room as seen (docs/evaluation.md): PSNR, SSIM, MS-SSIM and FLIP of each reconstruction's renders
// against the images of the same views, the paper's table, and optionally into a study's
// objective measures for the report's subjective-objective comparison.
#include "../command.h"
#include "mrc/eval/headset_viewpoints.h"
#include "mrc/eval/marker_error.h"
#include "mrc/eval/markers.h"
#include "mrc/eval/visual_consistency.h"
#include "mrc/study/database.h"
#include "mrc/util/error.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>

namespace mrc::cli {

namespace {

namespace fs = std::filesystem;

// A measure of one reconstruction, for a study's objective measures.
struct Measure {
    std::string condition, metric;
    double value = 0;
    bool higher_is_better = false;
};

// The study's objective_measures note with this room's entries for these reconstructions and
// metrics replaced by the new values; a value that is not finite is left out and said.
void recordInStudy(const std::string& file, const std::string& room, const std::vector<Measure>& entries,
                   const std::string& source, std::ostream& err) {
    study::StudyDatabase db(file);
    if (!db.plan().room(room))
        throw ParameterError("--room " + room + ": the study " + file + " has no such room");
    for (const auto& e : entries)
        if (!db.plan().hasCondition(e.condition))
            throw ParameterError(e.condition + ": not a condition of the study " + file +
                                 " (name the reconstruction as its plan does)");
    nlohmann::json measures = nlohmann::json::array();
    if (const std::string text = db.note("objective_measures"); !text.empty()) {
        try {
            measures = nlohmann::json::parse(text);
        } catch (const nlohmann::json::exception&) {
            throw FileError(file, "its objective_measures note is not JSON; not changed");
        }
    }
    nlohmann::json kept = nlohmann::json::array();
    for (const auto& m : measures) {
        const bool replaced = std::any_of(entries.begin(), entries.end(), [&](const Measure& e) {
            return m.value("room", "") == room && m.value("condition", "") == e.condition &&
                   m.value("metric", "") == e.metric;
        });
        if (!replaced) kept.push_back(m);
    }
    for (const auto& e : entries) {
        if (!std::isfinite(e.value)) {
            err << "mrcompare: note: " << e.condition << "'s " << e.metric << " is "
                << (e.value > 0 ? "infinite (renders identical to the images)" : "not a number")
                << "; not put into the study\n";
            continue;
        }
        kept.push_back({{"room", room},
                        {"condition", e.condition},
                        {"metric", e.metric},
                        {"value", e.value},
                        {"higher_is_better", e.higher_is_better},
                        {"source", source}});
    }
    db.setNote("objective_measures", kept.dump());
}

void addMarkers(CLI::App& parent, Context& context) {
    auto* command = parent.add_subcommand(
        "markers", "The ArUco markers each image shows: ids and corners (for checking a setup)");
    struct Arguments {
        std::vector<std::string> images;
        std::string dictionary = eval::MarkerDetectionParams{}.dictionary, refine = "subpix";
    };
    auto a = std::make_shared<Arguments>();
    command->add_option("images", a->images, "Photos or see-through screenshots")->required();
    command
        ->add_option("--dictionary", a->dictionary,
                     "A predefined dictionary (DICT_4X4_50, DICT_6X6_250, ...) or a dictionary file (.yml)")
        ->capture_default_str();
    command
        ->add_option("--refine", a->refine,
                     "Corner refinement: subpix (default), none (OpenCV's default), contour, apriltag")
        ->capture_default_str();
    command->callback([&context, a] {
        context.action = [&context, a] {
            eval::MarkerDetectionParams params;
            params.dictionary = a->dictionary;
            params.refinement = eval::cornerRefinementFromName(a->refine);
            nlohmann::json doc = {{"dictionary", a->dictionary},
                                  {"refinement", a->refine},
                                  {"images", nlohmann::json::array()}};
            int unreadable = 0;
            for (const std::string& image : a->images) {
                eval::MarkerDetections found;
                try {
                    found = eval::detectMarkers(image, params);
                } catch (const FileError& e) {
                    ++unreadable;
                    context.err << "mrcompare: error: " << e.what() << "\n";
                    doc["images"].push_back({{"image", image}, {"error", e.what()}});
                    continue;
                }
                nlohmann::json markers = nlohmann::json::array();
                for (const auto& m : found.markers) {
                    nlohmann::json corners = nlohmann::json::array();
                    for (const auto& c : m.corners) corners.push_back({c.x(), c.y()});
                    markers.push_back({{"id", m.id}, {"corners", corners}});
                }
                doc["images"].push_back({{"image", image},
                                         {"width", found.width},
                                         {"height", found.height},
                                         {"markers", markers},
                                         {"rejected", found.rejected}});
                if (context.json) continue;
                context.out << image << ": " << found.markers.size()
                            << (found.markers.size() == 1 ? " marker" : " markers");
                if (found.markers.empty())
                    context.out << " (" << found.rejected << " candidate squares decoded to none of "
                                << a->dictionary << ")";
                context.out << "\n";
                for (const auto& m : found.markers) {
                    char line[200];
                    std::snprintf(line, sizeof line,
                                  "  id %4d  (%.2f, %.2f) (%.2f, %.2f) (%.2f, %.2f) (%.2f, %.2f)\n", m.id,
                                  m.corners[0].x(), m.corners[0].y(), m.corners[1].x(), m.corners[1].y(),
                                  m.corners[2].x(), m.corners[2].y(), m.corners[3].x(), m.corners[3].y());
                    context.out << line;
                }
            }
            if (context.json) context.out << doc.dump(2) << "\n";
            return unreadable ? 1 : 0;
        };
    });
}

void addAruco(CLI::App& parent, Context& context) {
    auto* command = parent.add_subcommand(
        "aruco", "Registration error at ArUco markers: each marker's pose in the images against the renders");
    struct Arguments {
        std::string images, renders, camera, out, dictionary = eval::MarkerDetectionParams{}.dictionary,
                                                  refine = "subpix", study, room, reconstruction, viewpoints, eye = "left";
        double marker_size_m = eval::MarkerErrorParams{}.marker_size_m;
        bool renders_distorted = false;
    };
    auto a = std::make_shared<Arguments>();
    command
        ->add_option("--images", a->images,
                     "The room as seen (see-through screenshots or photos) with the markers")
        ->required();
    command
        ->add_option("--renders", a->renders,
                     "The registered reconstruction rendered from the same cameras, paired by file name")
        ->required();
    command->add_option(
        "--camera", a->camera,
        "The images' camera: an OpenCV FileStorage file (camera_matrix, distortion_coefficients)");
    command->add_option("--viewpoints", a->viewpoints,
                        "Or, for headset screenshots as --images, the headset's viewpoint file: the camera is "
                        "the screenshots' (eval viewpoints)");
    command->add_option("--eye", a->eye, "With --viewpoints: the eye the screenshots show")
        ->check(CLI::IsMember({"left", "right"}))
        ->capture_default_str();
    command->add_option("--marker-size", a->marker_size_m, "The printed markers' side, metres")
        ->capture_default_str();
    command->add_option("--dictionary", a->dictionary, "A predefined dictionary or a dictionary file (.yml)")
        ->capture_default_str();
    command->add_option("--refine", a->refine, "Corner refinement: subpix (default), none, contour, apriltag")
        ->capture_default_str();
    command->add_flag("--renders-distorted", a->renders_distorted,
                      "The renders carry the camera's distortion too (default: distortion-free)");
    command->add_option("--out", a->out, "Folder for samples.csv, markers.csv, summary.md and summary.json");
    command->add_option(
        "--study", a->study,
        "Put the room's mean error into this study's objective measures (with --room, --reconstruction)");
    command->add_option("--room", a->room, "The study's room");
    command->add_option("--reconstruction", a->reconstruction, "The study's condition these renders are of");
    command->callback([&context, a] {
        context.action = [&context, a] {
            if (!a->study.empty() && (a->room.empty() || a->reconstruction.empty()))
                throw ParameterError("--study needs --room and --reconstruction");
            if (a->camera.empty() == a->viewpoints.empty())
                throw ParameterError("the images' camera: --camera FILE, or --viewpoints for headset screenshots (one of them)");
            eval::CameraIntrinsics camera;
            if (!a->camera.empty()) {
                camera = eval::readOpenCvCamera(a->camera);
            } else {
                const eval::ScreenshotViewpoints shots = eval::screenshotViewpoints(
                    eval::readHeadsetViewpoints(a->viewpoints), a->images, a->eye == "right" ? 1 : 0);
                const eval::Viewpoint& v = eval::commonCamera(shots);
                camera.matrix << v.fx, 0, v.cx, 0, v.fy, v.cy, 0, 0, 1;
            }
            eval::MarkerErrorParams params;
            params.detection.dictionary = a->dictionary;
            params.detection.refinement = eval::cornerRefinementFromName(a->refine);
            params.marker_size_m = a->marker_size_m;
            params.renders_distorted = a->renders_distorted;
            const eval::MarkerErrorReport report = eval::evaluateMarkerError(
                a->images, a->renders, camera, a->out, params);
            for (const auto& p : report.problems) context.err << "mrcompare: warning: " << p << "\n";
            if (!a->study.empty())
                recordInStudy(
                    a->study, a->room,
                    {{a->reconstruction, "aruco_translation_cm", report.room.translation_mean_cm, false},
                     {a->reconstruction, "aruco_rotation_deg", report.room.rotation_mean_deg, false}},
                    "eval aruco " + a->images, context.err);
            if (context.json) {
                nlohmann::json doc = {{"samples", report.room.samples},
                                      {"translation_mean_cm", report.room.translation_mean_cm},
                                      {"rotation_mean_deg", report.room.rotation_mean_deg},
                                      {"problems", report.problems}};
                for (const auto& m : report.markers)
                    doc["markers"].push_back({{"marker", m.marker},
                                              {"samples", m.samples},
                                              {"translation_mean_cm", m.translation_mean_cm},
                                              {"rotation_mean_deg", m.rotation_mean_deg}});
                context.out << doc.dump(2) << "\n";
                return 0;
            }
            char line[160];
            context.out << "marker  samples  |dp| cm (mean +- SD)  |dtheta| deg (mean +- SD)\n";
            const auto print = [&](const eval::MarkerSummary& m, const std::string& name) {
                std::snprintf(line, sizeof line, "%-7s %7d  %8.2f +- %-8.2f  %8.2f +- %-8.2f\n", name.c_str(),
                              m.samples, m.translation_mean_cm,
                              std::isfinite(m.translation_sd_cm) ? m.translation_sd_cm : 0.0,
                              m.rotation_mean_deg,
                              std::isfinite(m.rotation_sd_deg) ? m.rotation_sd_deg : 0.0);
                context.out << line;
            };
            for (const auto& m : report.markers) print(m, std::to_string(m.marker));
            print(report.room, "all");
            if (!report.problems.empty())
                context.out << report.problems.size()
                            << (report.problems.size() == 1 ? " problem" : " problems") << " (on stderr)\n";
            return 0;
        };
    });
}

}  // namespace

void addEvalCommand(CLI::App& app, Context& context) {
    auto* eval_command = app.add_subcommand(
        "eval", "Objective evaluation of registered reconstructions against the room as seen");
    eval_command->require_subcommand(1);
    addMarkers(*eval_command, context);
    addAruco(*eval_command, context);
    addEvalRenderCommand(*eval_command, context);
    addEvalViewpointsCommand(*eval_command, context);
    auto* command = eval_command->add_subcommand(
        "visual", "PSNR, SSIM, MS-SSIM and FLIP of renders against the images of the same views");
    struct Arguments {
        std::vector<std::string> renders;
        std::string images, masks, out, study, room;
        double ppd = eval::VisualParams{}.flip.pixels_per_degree;
        int shift_px = 0;
        bool no_maps = false;
        std::string lpips, dists;
        std::vector<std::string> learned_inputs;
    };
    auto a = std::make_shared<Arguments>();
    command
        ->add_option(
            "--renders", a->renders,
            "A reconstruction's renders: NAME=FOLDER (repeat for each; FOLDER alone is named by its folder)")
        ->required();
    command
        ->add_option("--images", a->images,
                     "The images of the same views (see-through screenshots or photos), paired by file name")
        ->required();
    command->add_option(
        "--masks", a->masks,
        "Coverage masks by file name (non-zero = covered); else a render's alpha, where it has one");
    command
        ->add_option(
            "--out", a->out,
            "Folder for per_view.csv, summary.csv, summary.md, summary.json, views.png and the FLIP maps")
        ->required();
    command->add_option("--ppd", a->ppd, "FLIP's pixels per degree of visual angle")->capture_default_str();
    command
        ->add_option("--shift-px", a->shift_px,
                     "Also the metrics after the best image shift within this many pixels (0: none)")
        ->capture_default_str();
    command->add_flag("--no-maps", a->no_maps, "Do not write the FLIP error maps");
    command->add_option("--lpips", a->lpips,
                        "LPIPS: an ONNX export of the network (inputs in0, in1: RGB in [-1, 1]); none ships");
    command->add_option("--dists", a->dists,
                        "DISTS: an ONNX export of the network (inputs in0, in1: RGB in [0, 1]); none ships");
    command
        ->add_option("--learned-inputs", a->learned_inputs,
                     "The learned models' input names, reference first (default in0,in1)")
        ->delimiter(',')
        ->expected(2);
    command->add_option("--study", a->study,
                        "Put the means into this study's objective measures (with --room)");
    command->add_option("--room", a->room, "The study's room these views are of");
    command->callback([&context, a] {
        context.action = [&context, a] {
            if (a->study.empty() != a->room.empty()) throw ParameterError("--study and --room go together");
            std::vector<eval::ReconstructionRenders> renders;
            for (const std::string& r : a->renders) {
                const auto eq = r.find('=');
                std::string name = eq == std::string::npos
                                       ? fs::path(r).lexically_normal().filename().string()
                                       : r.substr(0, eq);
                const std::string folder = eq == std::string::npos ? r : r.substr(eq + 1);
                if (name.empty() || folder.empty())
                    throw ParameterError("--renders " + r + ": expected NAME=FOLDER");
                for (const auto& known : renders)
                    if (known.name == name)
                        throw ParameterError("--renders: the name " + name + " comes twice");
                renders.push_back({name, folder});
            }
            eval::VisualParams params;
            params.flip.pixels_per_degree = a->ppd;
            params.shift_px = a->shift_px;
            params.write_maps = !a->no_maps;
            for (const auto& [path, model] : {std::pair<std::string, metrics::LearnedMetricModel>{
                                                  a->lpips, metrics::lpipsModel(a->lpips)},
                                              {a->dists, metrics::distsModel(a->dists)}}) {
                if (path.empty()) continue;
                metrics::LearnedMetricModel m = model;
                if (a->learned_inputs.size() == 2) {
                    m.first_input = a->learned_inputs[0];
                    m.second_input = a->learned_inputs[1];
                }
                params.learned.push_back(m);
            }
            const eval::VisualReport report =
                eval::evaluateVisualConsistency(renders, a->images, a->masks, a->out, params);
            for (const auto& p : report.problems) context.err << "mrcompare: warning: " << p << "\n";
            if (!a->study.empty()) {
                std::vector<Measure> entries;  // the shift correction is reported, not compared
                for (const auto& m : report.summary)
                    if (m.metric.rfind("shifted_", 0) != 0)
                        entries.push_back({m.reconstruction, m.metric, m.mean, m.higher_is_better});
                recordInStudy(a->study, a->room, entries, "eval visual " + a->out, context.err);
            }
            if (context.json) {
                context.out << readTextFile((fs::path(a->out) / "summary.json").string()) << "\n";
                return 0;
            }
            context.out << readTextFile((fs::path(a->out) / "summary.md").string());
            if (params.learned.empty())
                context.out << "LPIPS, DISTS: no model configured (--lpips / --dists MODEL.onnx; the "
                               "networks do not ship)\n";
            context.out << report.views.size() << (report.views.size() == 1 ? " view" : " views")
                        << " compared";
            if (!report.problems.empty())
                context.out << ", " << report.problems.size()
                            << (report.problems.size() == 1 ? " problem" : " problems") << " (on stderr)";
            context.out << "; tables and pictures in " << a->out << "\n";
            if (!a->study.empty())
                context.out << "the means are in " << a->study << "'s objective measures for room " << a->room
                            << "\n";
            return 0;
        };
    });
}

}  // namespace mrc::cli
