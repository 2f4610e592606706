// mrcompare scan-sim MESH --out SCAN.ply: the simulated Quest 3 depth scanner walking through a room.
#include "../command.h"
#include "mrc/io/world_import.h"
#include "mrc/io/ply_formats.h"
#include "mrc/sim/depth_scanner.h"
#include "mrc/sim/procedural_scene.h"
#include "mrc/util/error.h"

#include <nlohmann/json.hpp>

#include <iomanip>

namespace mrc::cli {

void addScanSimCommand(CLI::App& app, Context& context) {
    auto* command = app.add_subcommand("scan-sim", "Simulate a Quest 3-like depth scan of a room mesh along a walk");
    struct Arguments {
        std::string mesh, scene, scene_mesh, out, up = "auto";
        std::vector<std::string> read_options;
        double duration_s = 20.0, eye_height_m = 1.6, speed = 0.5;
        std::uint64_t seed = 1;
        int resolution = sim::DepthScannerParams{}.resolution;
        bool unity = false;
    };
    auto a = std::make_shared<Arguments>();
    command->add_option("mesh", a->mesh, "Room mesh (OBJ, GLB, PLY, ...); brought into metres, +y up as everywhere");
    command->add_option("--scene", a->scene, "A built-in procedural room instead of a mesh: closet, bedroom, office, kitchen, "
                                             "studio, lab, lounge or hall (the seed varies its furniture)");
    command->add_option("--scene-mesh", a->scene_mesh, "Also write the procedural room's vertices here (PLY)");
    command->add_option("--out", a->out, "Scan to write (PLY)")->required();
    command->add_option("--up", a->up, "The mesh's up axis: auto (as the file, its format or a room's shape says), +y, -y, +z, -z, +x, -x")
        ->capture_default_str();
    command->add_option("--read-option", a->read_options, "Importer option name=value, e.g. units=mm (repeatable)");
    command->add_option("--duration", a->duration_s, "Length of the walk, s (one scan every 0.15 s)")->capture_default_str();
    command->add_option("--eye-height", a->eye_height_m, "Height of the headset above the floor, m")->capture_default_str();
    command->add_option("--speed", a->speed, "Walking speed, m/s")->capture_default_str();
    command->add_option("--resolution", a->resolution, "Rays per image side (R)")->capture_default_str();
    command->add_option("--seed", a->seed, "Seed of the noise, dropout and drift")->capture_default_str();
    command->add_flag("--unity", a->unity, "Write Unity's left-handed axes (z negated)");
    command->callback([&context, a] {
        context.action = [&context, a] {
            if (a->mesh.empty() == a->scene.empty()) throw ParameterError("give either a mesh file or --scene NAME");
            io::LoadResult loaded{TriangleMesh{}, "procedural", {}, LengthUnit::Metres};
            if (!a->scene.empty()) {
                loaded.data = sim::proceduralScene(a->scene, a->seed);  // metres, +y up already
            } else {
                io::LoadOptions options = io::loadOptionsFromText(a->mesh, a->read_options);
                if (a->up != "auto") options.up = a->up.size() == 1 ? "+" + a->up : a->up;  // "z" as before: +z
                loaded = io::loadIntoWorld(a->mesh, options);
                for (const auto& warning : loaded.report.warnings) context.err << "mrcompare: warning: " << warning << "\n";
            }
            const auto* mesh_in = std::get_if<TriangleMesh>(&loaded.data);
            if (!mesh_in) throw ParameterError(a->mesh + ": the scanner needs a mesh, not a " + toString(kindOf(loaded.data)));
            const TriangleMesh& mesh = *mesh_in;
            if (!a->scene_mesh.empty()) {
                PointCloud vertices;
                vertices.positions = mesh.vertices;
                vertices.normals = mesh.normals;
                io::writePlyPointCloud(a->scene_mesh, vertices);
            }
            Eigen::AlignedBox3d bounds;
            for (std::size_t i = 0; i < mesh.vertexCount(); ++i) bounds.extend(mesh.vertex(i).cast<double>());
            double eye = a->eye_height_m;
            if (eye >= 0.9 * bounds.sizes().y()) {  // a small model (a Cornell box): walk inside it
                eye = 0.5 * bounds.sizes().y();
                context.err << "mrcompare: warning: " << a->mesh << " is " << bounds.sizes().y()
                            << " m tall: scanning from half its height (" << eye << " m) instead\n";
            }
            sim::DepthScannerParams params;
            params.seed = a->seed;
            params.resolution = a->resolution;
            const auto poses = sim::roomWalk(bounds, eye, a->duration_s, params.scan_interval_s, a->speed);
            const sim::DepthScanner scanner(mesh);
            sim::ScanStats stats;
            PointCloud scan = scanner.scan(poses, params, &stats);
            if (a->unity)
                for (std::size_t i = 0; i < scan.size(); ++i) scan.positions[3 * i + 2] = -scan.positions[3 * i + 2];
            io::writePlyPointCloud(a->out, scan);
            const double rays_per_s = stats.seconds > 0 ? static_cast<double>(stats.rays) / stats.seconds : 0.0;
            if (context.json) {
                context.out << nlohmann::json{{"out", a->out}, {"scans", stats.scans}, {"rays", stats.rays},
                                              {"points", stats.points}, {"no_hit", stats.no_hit}, {"too_far", stats.too_far},
                                              {"grazing", stats.grazing}, {"edge", stats.edge}, {"dropped", stats.dropped},
                                              {"bursts", stats.bursts}, {"seconds", stats.seconds}, {"rays_per_second", rays_per_s}}
                                   .dump(2)
                            << "\n";
            } else {
                context.out << std::fixed << std::setprecision(2) << stats.scans << " scans, " << stats.rays << " rays, "
                            << stats.points << " points -> " << a->out << " in " << stats.seconds << " s ("
                            << rays_per_s / 1e6 << " M rays/s); rejected: " << stats.no_hit << " no hit, " << stats.too_far
                            << " beyond d_max, " << stats.grazing << " grazing, " << stats.edge << " edges, " << stats.dropped
                            << " dropped; " << stats.bursts << " drift bursts\n";
            }
            return 0;
        };
    });
}

}  // namespace mrc::cli
