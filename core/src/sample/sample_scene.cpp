#include "mrc/sample/sample_scene.h"

#include "mrc/io/ply_formats.h"
#include "mrc/model/scene.h"
#include "mrc/util/atomic_file.h"
#include "mrc/util/error.h"
#include "mrc/util/random.h"

#include <nlohmann/json.hpp>

#include <filesystem>

namespace mrc::sample {

namespace {

// A rectangle o + a·u + b·v, a, b in [0, 1], with a colour pattern.
struct Patch {
    Eigen::Vector3d origin, u, v;
    Eigen::Vector3d color;      // base RGB in 0..1
    double pattern_period_m;    // checker period for a "textured" look; 0 = plain
    double area() const { return u.cross(v).norm(); }
    Eigen::Vector3d normal() const { return u.cross(v).normalized(); }
};

void addBox(std::vector<Patch>& patches, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
            const Eigen::Vector3d& color, double period) {
    const Eigen::Vector3d d = hi - lo;
    const Eigen::Vector3d ex(d.x(), 0, 0), ey(0, d.y(), 0), ez(0, 0, d.z());
    patches.push_back({lo + ey, ex, ez, color, period});                          // top
    patches.push_back({lo, ey, ex, color * 0.9, period});                         // front (z = lo)
    patches.push_back({lo + ez, ex, ey, color * 0.9, period});                    // back (z = hi)
    patches.push_back({lo, ez, ey, color * 0.8, period});                         // left (x = lo)
    patches.push_back({lo + ex, ey, ez, color * 0.8, period});                    // right (x = hi)
}

std::vector<Patch> roomPatches(const SampleSceneParams& p) {
    const double w = p.room_width_m, d = p.room_depth_m, h = p.room_height_m;
    std::vector<Patch> patches;
    const Eigen::Vector3d X(w, 0, 0), Y(0, h, 0), Z(0, 0, d);
    patches.push_back({{0, 0, 0}, Z, X, {0.55, 0.42, 0.30}, 0.25});    // floor, wooden checker
    patches.push_back({{0, h, 0}, X, Z, {0.92, 0.92, 0.90}, 0.0});     // ceiling
    patches.push_back({{0, 0, 0}, X, Y, {0.80, 0.78, 0.72}, 0.0});     // wall z = 0
    patches.push_back({{0, 0, d}, Y, X, {0.70, 0.75, 0.80}, 0.5});     // wall z = d
    patches.push_back({{0, 0, 0}, Y, Z, {0.78, 0.72, 0.65}, 0.0});     // wall x = 0
    patches.push_back({{w, 0, 0}, Z, Y, {0.75, 0.80, 0.70}, 0.0});     // wall x = w
    // A door, a little proud of the wall x = w, and furniture that breaks the room's symmetry.
    patches.push_back({{w - 0.01, 0, 0.4}, Y * (2.0 / h), Eigen::Vector3d(0, 0, 0.9), {0.45, 0.30, 0.20}, 0.0});
    addBox(patches, {0.6, 0.0, 0.5}, {1.8, 0.75, 1.2}, {0.60, 0.45, 0.35}, 0.0);    // table
    addBox(patches, {0.05, 0.0, 1.6}, {0.45, 1.8, 2.6}, {0.35, 0.35, 0.40}, 0.3);  // shelf
    addBox(patches, {2.6, 0.0, 1.9}, {3.1, 0.45, 2.4}, {0.20, 0.40, 0.65}, 0.0);   // seat
    addBox(patches, {1.0, 0.75, 0.7}, {1.25, 1.05, 0.9}, {0.85, 0.20, 0.15}, 0.0); // box on the table
    return patches;
}

struct SurfaceSample {
    Eigen::Vector3d position, normal, tangent, color;
};

class SurfaceSampler {
public:
    explicit SurfaceSampler(std::vector<Patch> patches) : patches_(std::move(patches)) {
        double total = 0.0;
        for (const auto& patch : patches_) cumulative_.push_back(total += patch.area());
    }
    SurfaceSample sample(Random& random) const {
        const double pick = random.uniform() * cumulative_.back();
        const std::size_t index = static_cast<std::size_t>(
            std::upper_bound(cumulative_.begin(), cumulative_.end(), pick) - cumulative_.begin());
        const Patch& patch = patches_[std::min(index, patches_.size() - 1)];
        const double a = random.uniform(), b = random.uniform();
        SurfaceSample s;
        s.position = patch.origin + a * patch.u + b * patch.v;
        s.normal = patch.normal();
        s.tangent = patch.u.normalized();
        s.color = patch.color;
        if (patch.pattern_period_m > 0) {
            const int cell = static_cast<int>(std::floor(a * patch.u.norm() / patch.pattern_period_m)) +
                             static_cast<int>(std::floor(b * patch.v.norm() / patch.pattern_period_m));
            if (cell % 2) s.color *= 0.75;
        }
        return s;
    }

private:
    std::vector<Patch> patches_;
    std::vector<double> cumulative_;
};

std::uint8_t toByte(double v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0, 1.0) * 255.0 + 0.5); }

}  // namespace

SampleScene generateSampleScene(const SampleSceneParams& params) {
    if (!(params.room_width_m > 1.6 && params.room_depth_m > 2.7 && params.room_height_m > 2.1))
        throw ParameterError("sample room must be at least 1.6 x 2.7 x 2.1 m to hold its furniture");
    const SurfaceSampler sampler(roomPatches(params));
    SampleScene scene;

    Random scan_random(params.seed);
    scene.scan.positions.reserve(3 * params.scan_points);
    scene.scan.colors.reserve(3 * params.scan_points);
    for (std::size_t i = 0; i < params.scan_points; ++i) {
        const SurfaceSample s = sampler.sample(scan_random);
        const Eigen::Vector3d p = s.position + s.normal * scan_random.normal(0.0, params.scan_noise_m);
        scene.scan.addPoint(p.cast<float>());
        for (int k = 0; k < 3; ++k) scene.scan.colors.push_back(toByte(s.color[k]));
    }

    // The reconstruction's frame: an arbitrary rigid offset from the room.
    const Eigen::Vector3d axis = Eigen::Vector3d(0.2, 1.0, 0.1).normalized();
    const Eigen::Vector3d direction = Eigen::Vector3d(1.0, 0.3, -0.5).normalized();
    const Transform room_to_reconstruction = Transform::fromQuaternionTranslation(
        Eigen::Quaterniond(Eigen::AngleAxisd(params.offset_rotation_deg * M_PI / 180.0, axis)),
        direction * params.offset_translation_m);
    scene.reconstruction_to_scan = room_to_reconstruction.inverse();

    Random splat_random(params.seed * 0x9E3779B97F4A7C15ull + 1);
    GaussianCloud& g = scene.reconstruction;
    g.resize(params.splats, 1);
    g.convention = AxisConvention::RUB;
    g.comments = {"generated by mrcompare demo (sample scene, seed " + std::to_string(params.seed) + ")"};
    const std::size_t floaters = static_cast<std::size_t>(params.floater_fraction * static_cast<double>(params.splats));
    const Eigen::Vector3d room(params.room_width_m, params.room_height_m, params.room_depth_m);
    for (std::size_t i = 0; i < params.splats; ++i) {
        Eigen::Vector3d position, color;
        Eigen::Matrix3d frame;
        Eigen::Vector3d sigma;
        double alpha;
        if (i < params.splats - floaters) {
            const SurfaceSample s = sampler.sample(splat_random);
            position = s.position + s.normal * splat_random.normal(0.0, params.splat_position_noise_m);
            // Flat splats lying in the surface: two tangent axes, a thin normal axis.
            const Eigen::Vector3d t1 = s.tangent, t2 = s.normal.cross(t1).normalized();
            frame << t1, t2, s.normal;
            sigma = {splat_random.uniform(0.008, 0.03), splat_random.uniform(0.008, 0.03),
                     splat_random.uniform(0.0003, 0.002)};
            color = s.color;
            alpha = splat_random.uniform(0.6, 0.99);
        } else {
            // Floaters: near-spherical, faint, anywhere in the room.
            position = room.cwiseProduct(Eigen::Vector3d(splat_random.uniform(), splat_random.uniform(), splat_random.uniform()));
            frame = Eigen::Quaterniond(splat_random.normal(), splat_random.normal(), splat_random.normal(), splat_random.normal())
                        .normalized()
                        .toRotationMatrix();
            const double base = splat_random.uniform(0.02, 0.06);
            sigma = {base, base * splat_random.uniform(0.7, 1.0), base * splat_random.uniform(0.7, 1.0)};
            color = Eigen::Vector3d::Constant(splat_random.uniform(0.3, 0.9));
            alpha = splat_random.uniform(0.05, 0.3);
        }
        g.setSplat(i, room_to_reconstruction.apply(position), room_to_reconstruction.rotation() * Eigen::Quaterniond(frame),
                   sigma, alpha, color);
        for (std::size_t k = 0; k < 9; ++k) g.sh_rest[9 * i + k] = static_cast<float>(splat_random.normal(0.0, 0.03));
    }
    return scene;
}

SampleSceneFiles writeSampleScene(const SampleScene& scene, const std::string& folder) {
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    if (ec) throw FileError(folder, "cannot create folder: " + ec.message());
    const std::filesystem::path base(folder);
    SampleSceneFiles files{(base / "scan.ply").string(), (base / "reconstruction.ply").string(),
                           (base / "ground_truth.json").string()};
    io::writePlyPointCloud(files.scan, scene.scan);
    io::writePlyGaussians(files.reconstruction, scene.reconstruction);
    const nlohmann::json truth = {
        {"schema", "mrcompare.sample-ground-truth/1"},
        {"description", "rigid transform mapping reconstruction.ply into scan.ply's frame (metres, y up)"},
        {"reconstruction_to_scan", toJson(scene.reconstruction_to_scan)}};
    writeFileAtomically(files.ground_truth, [&](std::ostream& out) { out << truth.dump(2) << "\n"; });
    return files;
}

}  // namespace mrc::sample
