// mrcompare render FILE... --out image.png: draws 3DGS files with the GL renderer (headless EGL)
// or the CPU reference, from an automatic or given camera.
#include "../command.h"
#include "mrc/io/image.h"
#include "mrc/io/world_import.h"
#include "mrc/model/scene.h"
#include "mrc/render/cpu_rasterizer.h"
#include "mrc/render/gl_context.h"
#include "mrc/render/renderer.h"
#include "mrc/util/error.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <sstream>

namespace mrc::cli {
namespace {

std::pair<int, int> parseSize(const std::string& text) {
    int w = 0, h = 0;
    char x = 0, extra = 0;
    std::istringstream in(text);
    if (!(in >> w >> x >> h) || (x != 'x' && x != 'X') || (in >> extra) || w <= 0 || h <= 0 || w > 16384 || h > 16384)
        throw ParameterError("--size must be WIDTHxHEIGHT, 1..16384 each (got '" + text + "')");
    return {w, h};
}

render::SplatStyle styleFor(const std::string& mode, const GaussianCloud& cloud) {
    render::SplatStyle style;
    if (mode == "sh") return style;
    if (mode == "tint") {
        style.mode = render::ColourMode::Tint;
        return style;
    }
    if (mode == "rho") {  // anisotropy on a log scale: 1e-4 (flat) .. 1 (round)
        style.mode = render::ColourMode::Scalar;
        style.scalar.resize(cloud.size());
        for (std::size_t i = 0; i < cloud.size(); ++i) style.scalar[i] = std::log10(std::max(cloud.anisotropy(i), 1e-6f));
        style.scalar_min = -4.0f;
        style.scalar_max = 0.0f;
        return style;
    }
    throw ParameterError("--mode must be sh, rho or tint (got '" + mode + "')");
}

}  // namespace

void addRenderCommand(CLI::App& app, Context& context) {
    auto* command = app.add_subcommand("render", "Render 3DGS files, meshes and point clouds to a PNG (GPU through headless OpenGL, or the CPU reference)");
    struct Arguments {
        std::vector<std::string> files, reveal, read_options;
        std::vector<double> slider;
        std::string slider_texture, transform;
        float lambda = 0.0f;
        std::string camera = "auto", size = "1280x720", mode = "sh", out;
        // A neutral mid grey: black-clad subjects and white walls both stand out from it.
        std::vector<float> background{0.4f, 0.4f, 0.4f};
        bool cpu = false;
    };
    auto a = std::make_shared<Arguments>();
    command->add_option("files", a->files, "3DGS files (PLY, SPZ, .splat, .ksplat, SOG, ...), meshes, point clouds, or a scene JSON with their transforms, drawn in one frame")->required();
    command->add_option("--camera", a->camera, "auto, or a JSON file or text {\"eye\":[..],\"target\":[..],\"fov_y_deg\":50}")
        ->capture_default_str();
    command->add_option("--size", a->size, "Image size WIDTHxHEIGHT")->capture_default_str();
    command->add_option("--mode", a->mode, "Colour: sh (as captured), rho (anisotropy map), tint")->capture_default_str();
    command->add_option("--background", a->background, "Background colour r,g,b in 0..1 (default 0.4,0.4,0.4, a neutral grey)")->delimiter(',')->expected(3);
    command->add_option("--read-option", a->read_options, "Importer option name=value for every file, e.g. up=+z or units=mm (repeatable)");
    command->add_flag("--cpu", a->cpu, "Use the CPU reference rasteriser instead of OpenGL");
    command->add_option("--transform", a->transform, "Place the first file by this transform (a registration result, "
                                                     "transform JSON or 4x4 text), e.g. into its scan's frame");
    command->add_option("--reveal", a->reveal, "Files shown only through the 3D Slider (a scan, another reconstruction)");
    command->add_option("--slider", a->slider, "3D Slider: a hemisphere x,y,z,radius (m) facing the camera")->delimiter(',')->expected(4);
    command->add_option("--slider-texture", a->slider_texture, "Grayscale image T(u,v) for the slider's alpha (default T = 1)");
    command->add_option("--lambda", a->lambda, "Slider inversion: alpha = (1 - lambda) T + lambda (1 - T)")->capture_default_str();
    command->add_option("--out", a->out, "PNG to write")->required();
    command->callback([&context, a] {
        context.action = [&context, a] {
            const auto [width, height] = parseSize(a->size);
            const Eigen::Vector3f background(a->background[0], a->background[1], a->background[2]);
            if (!background.allFinite() || background.minCoeff() < 0 || background.maxCoeff() > 1)
                throw ParameterError("--background components must lie in 0..1");
            std::vector<io::LoadResult> assets;
            Eigen::AlignedBox3d bounds;
            const std::size_t revealed_from = a->files.size();
            std::vector<std::string> all_files = a->files;
            all_files.insert(all_files.end(), a->reveal.begin(), a->reveal.end());
            if (!a->reveal.empty() && a->slider.empty()) throw ParameterError("--reveal needs --slider (it shows only through it)");
            // Every file comes into the world frame (metres, +y up) as the studio reads it.
            // Placements: a scene JSON (mrcompare's project scene) brings its assets with their
            // transforms; --transform places the first file. Placements become the renderer's
            // model transforms, so splat SH stay in their own frame; the camera frames the placed bounds.
            std::vector<Transform> placements;
            std::vector<bool> revealed;
            for (std::size_t f = 0; f < all_files.size(); ++f) {
                const std::string& file = all_files[f];
                if (std::filesystem::path(file).extension() == ".json") {
                    nlohmann::json j;
                    try {
                        j = nlohmann::json::parse(readTextFile(file));
                    } catch (const nlohmann::json::parse_error& e) {
                        throw FileError(file, std::string("not valid JSON: ") + e.what(), FileLocation::atByte(e.byte));
                    }
                    const Scene scene = sceneFromJson(j);
                    for (const Asset& asset : scene.assets()) {
                        std::filesystem::path path = asset.path;
                        if (path.is_relative()) path = std::filesystem::path(file).parent_path() / path;
                        assets.push_back(io::loadIntoWorld(path.string(), io::loadOptionsFromText(path.string(), a->read_options)));
                        placements.push_back(asset.import_transform);
                        revealed.push_back(f >= revealed_from);
                    }
                    continue;
                }
                assets.push_back(io::loadIntoWorld(file, io::loadOptionsFromText(file, a->read_options)));
                for (const auto& warning : assets.back().report.warnings) context.err << "mrcompare: warning: " << warning << "\n";
                placements.push_back(f == 0 && !a->transform.empty() ? readTransformFile(a->transform) : Transform{});
                revealed.push_back(f >= revealed_from);
            }
            for (std::size_t k = 0; k < assets.size(); ++k) {
                Eigen::AlignedBox3d own;
                if (const auto* cloud = std::get_if<GaussianCloud>(&assets[k].data)) {
                    for (std::size_t i = 0; i < cloud->size(); ++i) own.extend(cloud->mean(i).cast<double>());
                } else if (const auto* mesh = std::get_if<TriangleMesh>(&assets[k].data)) {
                    for (std::size_t i = 0; i < mesh->vertexCount(); ++i) own.extend(mesh->vertex(i).cast<double>());
                } else {
                    const auto& points = std::get<PointCloud>(assets[k].data);
                    for (std::size_t i = 0; i < points.size(); ++i) own.extend(points.position(i).cast<double>());
                }
                if (own.isEmpty()) continue;
                for (int corner = 0; corner < 8; ++corner)
                    bounds.extend(placements[k].apply(own.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner))));
            }
            render::View view;
            if (a->camera == "auto") {
                view = render::autoView(bounds, width, height, Eigen::Vector3d::UnitY());
            } else {
                std::string text = a->camera;
                if (!text.empty() && text.front() != '{') text = readTextFile(a->camera);
                nlohmann::json j;
                try {
                    j = nlohmann::json::parse(text);
                } catch (const nlohmann::json::parse_error& e) {
                    throw ParameterError(std::string("--camera: not valid JSON: ") + e.what());
                }
                view = render::viewFromJson(j, width, height);
            }
            const auto start = std::chrono::steady_clock::now();
            render::RenderImage image;
            std::string device = "CPU reference";
            std::size_t splats = 0, points = 0, vertices = 0;
            for (const auto& asset : assets) {
                if (const auto* cloud = std::get_if<GaussianCloud>(&asset.data)) splats += cloud->size();
                else if (const auto* mesh = std::get_if<TriangleMesh>(&asset.data)) vertices += mesh->vertexCount();
                else points += std::get<PointCloud>(asset.data).size();
            }
            // Without GL (no EGL or no GL 4.3 here), one 3DGS file falls back to the CPU reference.
            std::unique_ptr<render::HeadlessGlContext> gl;
            if (!a->cpu) {
                try {
                    gl = std::make_unique<render::HeadlessGlContext>();
                } catch (const Error& e) {
                    const bool fallback = assets.size() == 1 && std::holds_alternative<GaussianCloud>(assets[0].data) && a->slider.empty();
                    if (!fallback) throw;
                    context.err << "mrcompare: warning: " << e.what() << "; using the CPU reference renderer\n";
                }
            }
            if (!gl) {
                if (!a->slider.empty()) throw ParameterError("--slider needs the GL path (not --cpu)");
                const auto* cloud = assets.size() == 1 ? std::get_if<GaussianCloud>(&assets[0].data) : nullptr;
                if (!cloud) throw ParameterError("--cpu renders one 3DGS file (the CPU reference draws splats only)");
                image = render::renderSplatsCpu(*cloud, placements[0].matrix(), view, styleFor(a->mode, *cloud), {background});
            } else {
                render::Renderer renderer;
                for (std::size_t k = 0; k < assets.size(); ++k) {
                    auto& asset = assets[k];
                    render::ObjectId id = 0;
                    if (auto* cloud = std::get_if<GaussianCloud>(&asset.data)) {
                        const render::SplatStyle style = styleFor(a->mode, *cloud);
                        id = renderer.upload(std::make_shared<const GaussianCloud>(std::move(*cloud)));  // shared, not copied
                        renderer.setStyle(id, style);
                    } else if (const auto* mesh = std::get_if<TriangleMesh>(&asset.data)) {
                        id = renderer.upload(*mesh);
                    } else {
                        id = renderer.upload(std::get<PointCloud>(asset.data));
                    }
                    if (revealed[k]) renderer.setLayer(id, render::Layer::Revealed);
                    renderer.setModelTransform(id, placements[k].matrix());
                }
                if (!a->slider.empty()) {
                    render::MaskLayer slider;
                    slider.mesh = render::hemisphereMesh(a->slider[3]);
                    if (!a->slider_texture.empty()) slider.texture = io::readImage(a->slider_texture);
                    slider.lambda = a->lambda;
                    const Eigen::Vector3d centre(a->slider[0], a->slider[1], a->slider[2]);
                    const Eigen::Vector3d towards_eye = (view.eyePosition() - centre).normalized();
                    Eigen::Affine3d pose = Eigen::Translation3d(centre) *
                                           Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), towards_eye);
                    slider.model = pose.matrix();
                    renderer.setMaskLayer(slider);
                }
                image = renderer.renderToImage(view, background);
                device = gl->renderer();
            }
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            render::writePng(a->out, image);
            if (context.json)
                context.out << nlohmann::json{{"out", a->out}, {"width", width}, {"height", height}, {"splats", splats},
                                              {"points", points}, {"mesh_vertices", vertices}, {"device", device}, {"seconds", seconds}}.dump(2) << "\n";
            else {
                // What was drawn, naming only the kinds present: "1 asset (152746 splats)", "2 assets (90854 splats, 12000 points)".
                std::string what;
                const auto add = [&](std::size_t n, const char* noun) {
                    if (n) what += (what.empty() ? "" : ", ") + std::to_string(n) + " " + noun;
                };
                add(splats, "splats");
                add(points, "points");
                add(vertices, "mesh vertices");
                if (what.empty()) what = "nothing to draw";
                context.out << assets.size() << (assets.size() == 1 ? " asset (" : " assets (") << what << ") rendered at " << width << "x" << height << " on " << device << " in " << seconds
                            << " s -> " << a->out << "\n";
            }
            return 0;
        };
    });
}

}  // namespace mrc::cli
