// mrcompare eval render: the registered reconstruction rendered from each evaluation viewpoint (a
// COLMAP text model, a TUM trajectory, or the headset's viewpoint file with its screenshots, in the
// room's world frame), at each image's size with its
// distortion-free pinhole intrinsics, as RGBA PNGs whose alpha is the reconstruction's opacity (0: not
// covered); what eval visual and eval aruco compare with the real images (docs/evaluation.md).
#include "../command.h"
#include "mrc/eval/headset_viewpoints.h"
#include "mrc/eval/viewpoints.h"
#include "mrc/io/world_import.h"
#include "mrc/render/gl_context.h"
#include "mrc/render/renderer.h"
#include "mrc/util/error.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace mrc::cli {

void addEvalRenderCommand(CLI::App& eval, Context& context) {
    auto* command = eval.add_subcommand(
        "render", "The registered reconstruction from each evaluation viewpoint (RGBA: alpha = coverage)");
    struct Arguments {
        std::string reconstruction, transform, cameras, images, out, trajectory, size, headset, screenshots,
            eye = "left";
        double tolerance_s = 1.0, clock_offset_s = 0.0;
        std::vector<double> intrinsics;
        std::vector<std::string> read_options;
        std::vector<float> background{0, 0, 0};
    };
    auto a = std::make_shared<Arguments>();
    command
        ->add_option("--reconstruction", a->reconstruction, "The reconstruction (3DGS, mesh or point cloud)")
        ->required();
    command->add_option("--transform", a->transform,
                        "Its registration to the room (a result document or transform); none: as read");
    command->add_option("--cameras", a->cameras,
                        "COLMAP cameras.txt of the evaluation viewpoints (with --images)");
    command->add_option("--images", a->images,
                        "COLMAP images.txt (poses, world to camera, in the room's frame)");
    command->add_option("--trajectory", a->trajectory,
                        "Or a TUM trajectory (camera to world) with --intrinsics and --size");
    command->add_option("--intrinsics", a->intrinsics, "The trajectory's camera: fx,fy,cx,cy in pixels")
        ->delimiter(',')
        ->expected(4);
    command->add_option("--size", a->size, "The trajectory's images: WIDTHxHEIGHT");
    command->add_option("--viewpoints", a->headset,
                        "Or the viewpoints captured in the headset (mrcompare-xr's viewpoints.json)");
    command->add_option("--screenshots", a->screenshots,
                        "With --viewpoints: the headset's screenshots; each render is named and sized as the "
                        "screenshot taken in its viewpoint's window (default: one per viewpoint at the eye's size)");
    command->add_option("--eye", a->eye, "With --viewpoints: the eye the screenshots show")
        ->check(CLI::IsMember({"left", "right"}))
        ->capture_default_str();
    command->add_option("--tolerance", a->tolerance_s,
                        "With --screenshots: seconds a screenshot may lie outside its viewpoint's window")
        ->capture_default_str();
    command->add_option("--clock-offset", a->clock_offset_s,
                        "With --screenshots: seconds the headset's clock is behind this computer's")
        ->capture_default_str();
    command->add_option("--out", a->out, "Folder for one PNG per viewpoint, named as its image")->required();
    command->add_option("--read-option", a->read_options,
                        "Importer option name=value, e.g. up=+z (repeatable)");
    command
        ->add_option("--background", a->background,
                     "Colour where nothing is drawn, r,g,b in 0..1 (its alpha is 0)")
        ->delimiter(',')
        ->expected(3);
    command->callback([&context, a] {
        context.action = [&context, a] {
            std::vector<eval::Viewpoint> viewpoints;
            const int sources = (!a->trajectory.empty() ? 1 : 0) + (!a->headset.empty() ? 1 : 0) +
                                (!a->cameras.empty() || !a->images.empty() ? 1 : 0);
            if (sources > 1)
                throw ParameterError("the viewpoints come from one of --cameras/--images (COLMAP), --trajectory or "
                                     "--viewpoints: give one");
            if (!a->screenshots.empty() && a->headset.empty())
                throw ParameterError("--screenshots pairs the headset's screenshots with --viewpoints: give both");
            if (!a->headset.empty()) {
                const eval::HeadsetViewpointFile file = eval::readHeadsetViewpoints(a->headset);
                if (file.viewpoints.empty()) throw FileError(a->headset, "no viewpoints were captured");
                const int eye = a->eye == "right" ? 1 : 0;
                if (a->screenshots.empty()) {
                    for (const auto& v : file.viewpoints) viewpoints.push_back(eval::viewpointOf(v, eye, v.name));
                } else {
                    const eval::ScreenshotViewpoints shots =
                        eval::screenshotViewpoints(file, a->screenshots, eye, a->tolerance_s, a->clock_offset_s);
                    for (const auto& note : shots.match.notes) context.err << "mrcompare: note: " << note << "\n";
                    for (std::size_t i = 0; i < file.viewpoints.size(); ++i)
                        if (!shots.match.screenshot_of[i])
                            context.err << "mrcompare: warning: no screenshot in " << file.viewpoints[i].name
                                        << "'s window: not rendered\n";
                    for (const auto& shot : shots.match.unmatched)
                        context.err << "mrcompare: warning: " << shot.string()
                                    << " was taken in no viewpoint's window: not rendered\n";
                    if (shots.viewpoints.empty())
                        throw FileError(a->screenshots, "none of its screenshots was taken in a viewpoint's window "
                                                        "(see mrcompare eval viewpoints)");
                    viewpoints = shots.viewpoints;
                }
            } else if (!a->trajectory.empty()) {
                if (a->intrinsics.size() != 4 || a->size.empty())
                    throw ParameterError(
                        "--trajectory needs --intrinsics fx,fy,cx,cy and --size WIDTHxHEIGHT");
                int width = 0, height = 0;
                if (std::sscanf(a->size.c_str(), "%dx%d", &width, &height) != 2 || width <= 0 || height <= 0)
                    throw ParameterError("--size must be WIDTHxHEIGHT (got '" + a->size + "')");
                viewpoints = eval::readTumViewpoints(a->trajectory, width, height, a->intrinsics[0],
                                                     a->intrinsics[1], a->intrinsics[2], a->intrinsics[3]);
            } else {
                if (a->cameras.empty() || a->images.empty())
                    throw ParameterError(
                        "the viewpoints: --cameras and --images (COLMAP), --trajectory, or --viewpoints");
                viewpoints = eval::readColmapViewpoints(a->cameras, a->images);
            }
            io::LoadResult loaded = io::loadIntoWorld(
                a->reconstruction, io::loadOptionsFromText(a->reconstruction, a->read_options));
            for (const auto& w : loaded.report.warnings) context.err << "mrcompare: warning: " << w << "\n";
            const Transform placement = a->transform.empty() ? Transform{} : readTransformFile(a->transform);
            std::error_code error;
            std::filesystem::create_directories(a->out, error);
            if (!std::filesystem::is_directory(a->out))
                throw FileError(a->out, "cannot make the output folder");
            render::HeadlessGlContext gl;  // throws saying what is missing
            render::Renderer renderer;
            render::ObjectId id = 0;
            if (auto* cloud = std::get_if<GaussianCloud>(&loaded.data))
                id = renderer.upload(std::make_shared<const GaussianCloud>(std::move(*cloud)));
            else if (const auto* mesh = std::get_if<TriangleMesh>(&loaded.data))
                id = renderer.upload(*mesh);
            else
                id = renderer.upload(std::get<PointCloud>(loaded.data));
            renderer.setModelTransform(id, placement.matrix());
            const Eigen::Vector3f background(a->background[0], a->background[1], a->background[2]);
            int distorted = 0;
            nlohmann::json written = nlohmann::json::array();
            for (const auto& v : viewpoints) {
                const render::RenderImage image = renderer.renderToImage(eval::viewOf(v), background);
                cv::Mat bgra(image.height, image.width, CV_8UC4);
                std::size_t covered = 0;
                for (int y = 0; y < image.height; ++y)
                    for (int x = 0; x < image.width; ++x) {
                        // The alpha is the reconstruction's accumulated opacity: 0 where nothing was drawn.
                        const std::uint8_t* p = image.pixel(x, y);
                        covered += p[3] > 0 ? 1 : 0;
                        bgra.at<cv::Vec4b>(y, x) = cv::Vec4b(p[2], p[1], p[0], p[3]);
                    }
                const std::string path = (std::filesystem::path(a->out) / (v.name + ".png")).string();
                if (!cv::imwrite(path, bgra)) throw FileError(path, "cannot write the render");
                distorted += v.had_distortion ? 1 : 0;
                written.push_back({{"view", v.name},
                                   {"path", path},
                                   {"width", v.width},
                                   {"height", v.height},
                                   {"coverage", static_cast<double>(covered) /
                                                    (static_cast<double>(image.width) * image.height)}});
            }
            if (distorted)
                context.err << "mrcompare: note: " << distorted << " viewpoint"
                            << (distorted == 1 ? " has" : "s have")
                            << " lens distortion; the renders are distortion-free: compare them with "
                               "undistorted images\n";
            if (context.json)
                context.out << nlohmann::json({{"renders", written}, {"device", gl.renderer()}}).dump(2)
                            << "\n";
            else
                context.out << viewpoints.size() << (viewpoints.size() == 1 ? " view" : " views")
                            << " rendered on " << gl.renderer() << " into " << a->out << "\n";
            return 0;
        };
    });
}

}  // namespace mrc::cli
