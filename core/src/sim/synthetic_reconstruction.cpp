#include "mrc/sim/synthetic_reconstruction.h"

#include "mrc/filters/filters.h"
#include "mrc/sim/depth_scanner.h"
#include "mrc/model/apply_transform.h"
#include "mrc/util/error.h"
#include "mrc/util/random.h"

#include <cmath>

namespace mrc::sim {

const char* toString(SplatProfile profile) { return profile == SplatProfile::Mcmc ? "mcmc" : "standard"; }

SplatProfile splatProfileFromString(const std::string& name) {
    if (name == "mcmc") return SplatProfile::Mcmc;
    if (name == "standard") return SplatProfile::Standard;
    throw ParameterError("unknown splat profile '" + name + "' (mcmc, standard)");
}

namespace {

Eigen::Quaterniond randomRotation(Random& random) {
    return Eigen::Quaterniond(random.normal(), random.normal(), random.normal(), random.normal()).normalized();
}

Eigen::Matrix3d frameFromNormal(const Eigen::Vector3d& n, Random& random) {
    Eigen::Vector3d t = n.unitOrthogonal();
    const double spin = random.uniform(0, 2 * M_PI);
    t = Eigen::AngleAxisd(spin, n) * t;
    Eigen::Matrix3d frame;
    frame << t, n.cross(t), n;
    return frame;
}

// What a reconstruction's splats look like. Standard 3DGS is measured on the shared real files
// (../shared/data/gaussians, both standard training; tests/unit/test_depth_scanner.cpp prints
// the same statistics for the model):
//
//                          biker.spz (153 k)   guitar.compressed.ply (91 k)
//   ρ = min σ / max σ      q10 0.013  q50 0.053  q90 0.20    q10 0.003  q50 0.029  q90 0.16
//   middle σ / max σ       q50 0.24                          q50 0.18
//   needles (middle < 0.3 of max, ρ <= 0.3)   59 %           66 %
//   discs (middle >= 0.3, ρ <= 0.3)           37 %           31 %
//   round (ρ > 0.3)                            4 %            3 %
//   max σ / scene diagonal q10 0.16 %  q50 0.42 %  q90 0.94 %   q10 0.14 %  q50 0.55 %  q90 1.3 %
//
// Where a splat sits and which way its needle points cannot be read from a file without its
// cameras and surfaces; for those the model follows the MR-Compare paper's description of
// standard 3DGS: in weakly observed places (seen from far, at a grazing angle, or textureless:
// a share of every surface, our rooms have no texture) a splat stretches along the viewing ray
// and its centre slides along it, off the surface. Floaters hang in front of the cameras.
// 3DGS-MCMC has no file here; the paper describes its splats as more isotropic and hugging the
// surface, so it gets no weakly observed stretching, no floaters and a higher ρ (an assumption,
// said as one in docs/controlled-benchmark.md).
struct SplatShapes {
    double needle_share, round_share;      // the rest are discs
    double log_rho_median, log_rho_sd;     // ρ of needles and discs, log-normal
    double median_size_of_diagonal;        // max σ: its median, as a share of the scene's diagonal
    double log_size_sd;
    double weak_share;                     // weakly observed regardless of the view (textureless)
    double weak_beyond_m, weak_below_cosine;  // weakly observed when seen from farther, or more grazing
    double camera_floaters, sky;           // shares of all splats
};
// σ sizes: log-sd from the files' q10 / q90 (biker 0.63, guitar 0.67-1.05); ρ's from biker's.
constexpr SplatShapes kStandardShapes{.needle_share = 0.62, .round_share = 0.04,
                                      .log_rho_median = -3.35, .log_rho_sd = 1.05,  // ρ median 0.035
                                      .median_size_of_diagonal = 0.0048, .log_size_sd = 0.7,
                                      .weak_share = 0.15, .weak_beyond_m = 3.0, .weak_below_cosine = 0.35,
                                      .camera_floaters = 0.03, .sky = 0.03};
constexpr SplatShapes kMcmcShapes{.needle_share = 0.25, .round_share = 0.04,
                                  .log_rho_median = -2.1, .log_rho_sd = 0.8,  // ρ median 0.12
                                  .median_size_of_diagonal = 0.0035, .log_size_sd = 0.5,
                                  .weak_share = 0.0, .weak_beyond_m = 1e9, .weak_below_cosine = -1.0,  // never weakly observed
                                  .camera_floaters = 0.0, .sky = 0.0};

struct SplatShape {
    enum Kind { Needle, Disc, Blob } kind;
    Eigen::Vector3d sigma;  // longest, middle, shortest
};

SplatShape drawShape(const SplatShapes& s, double diagonal_m, Random& random) {
    SplatShape out;
    const double u = random.uniform();
    out.kind = u < s.round_share ? SplatShape::Blob : u < s.round_share + s.needle_share ? SplatShape::Needle : SplatShape::Disc;
    const double longest = s.median_size_of_diagonal * diagonal_m * std::exp(random.normal(0, s.log_size_sd));
    double middle = 1.0, rho = 1.0;
    if (out.kind == SplatShape::Blob) {
        rho = random.uniform(0.3, 1.0);
        middle = random.uniform(rho, 1.0);
    } else {
        middle = out.kind == SplatShape::Needle ? random.uniform(0.03, 0.3) : random.uniform(0.3, 1.0);
        rho = std::clamp(std::exp(random.normal(s.log_rho_median, s.log_rho_sd)), 1e-6, std::min(middle, 0.3));
    }
    out.sigma = Eigen::Vector3d(longest, longest * middle, longest * rho);
    return out;
}

// Surface samples that some capture camera sees: in its field of view, in range, facing it and
// unoccluded. Candidates are drawn in rounds until `count` are found or the rounds run out (a
// trajectory that sees little of the scene gives fewer). `viewers` receives, per sample, the
// position of the camera that saw it.
PointCloud visibleSurfaceSamples(const TriangleMesh& scene, const std::vector<Pose>& cameras, std::size_t count,
                                 const SyntheticReconstructionParams& p, std::vector<Eigen::Vector3d>& viewers) {
    const DepthScanner caster(scene);
    const double cos_half_fov = std::cos(0.5 * p.capture_field_of_view_deg * M_PI / 180.0);
    PointCloud out;
    std::vector<float> positions, normals;
    Random order(p.seed * 977 + 3);
    for (int round = 0; round < 8 && positions.size() < 3 * count; ++round) {
        const PointCloud candidates = filters::sampleMeshSurface(scene, 2 * count, p.seed * 31 + 7 + 1000003ull * round);
        for (std::size_t i = 0; i < candidates.size() && positions.size() < 3 * count; ++i) {
            const Eigen::Vector3d x = candidates.position(i).cast<double>();
            Eigen::Vector3d n = candidates.normal(i).cast<double>();
            const std::size_t first = static_cast<std::size_t>(order.uniform() * static_cast<double>(cameras.size()));
            for (std::size_t k = 0; k < std::min<std::size_t>(cameras.size(), 24); ++k) {  // a few cameras, from a random one
                const Pose& camera = cameras[(first + k * 7) % cameras.size()];
                Eigen::Vector3d to_camera = camera.translation() - x;
                const double distance = to_camera.norm();
                if (distance < 1e-6 || distance > p.capture_max_distance_m) continue;
                to_camera /= distance;
                const Eigen::Vector3d forward = -(camera.rotation() * Eigen::Vector3d::UnitZ());
                if (forward.dot(-to_camera) < cos_half_fov) continue;
                if (n.dot(to_camera) < 0) n = -n;  // either side of a thin panel
                if (n.dot(to_camera) < 0.05) continue;
                if (caster.castRay(x + 1e-3 * n, to_camera) < distance - 2e-3) continue;  // occluded
                for (int c = 0; c < 3; ++c) {
                    positions.push_back(static_cast<float>(x[c]));
                    normals.push_back(static_cast<float>(n[c]));
                }
                viewers.push_back(camera.translation());
                break;
            }
        }
    }
    out.positions.assign(positions.begin(), positions.end());
    out.normals.assign(normals.begin(), normals.end());
    return out;
}

}  // namespace

SyntheticReconstruction synthesizeSplats(const TriangleMesh& scene, const std::vector<Pose>& true_poses, SplatProfile profile,
                                         const SyntheticReconstructionParams& p) {
    if (p.splats == 0) throw ParameterError("a synthetic reconstruction needs at least one splat");
    if (!(p.min_sfm_scale > 0 && p.max_sfm_scale >= p.min_sfm_scale)) throw ParameterError("SfM scale range must be positive");
    Random random(p.seed * 0x2545F4914F6CDD1Dull + 17);
    SyntheticReconstruction out;
    // The unknown similarity of the SfM frame: log-uniform scale, any rotation, and the origin near
    // the cameras' centroid (within 0.5 m), as Nerfstudio's pose centring leaves it; the source's
    // radius crop is about that origin.
    const double scale = std::exp(random.uniform(std::log(p.min_sfm_scale), std::log(p.max_sfm_scale)));
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const Pose& pose : true_poses) centroid += pose.translation() / static_cast<double>(true_poses.size());
    const Eigen::Quaterniond rotation = randomRotation(random);
    const Eigen::Vector3d offset_m(random.uniform(-0.5, 0.5), random.uniform(-0.5, 0.5), random.uniform(-0.5, 0.5));
    out.world_to_sfm = Transform::fromQuaternionTranslation(rotation, -scale * (rotation * (centroid + offset_m)), scale);
    for (const Pose& pose : true_poses) {
        const Transform noise = Transform::fromQuaternionTranslation(
            Eigen::Quaterniond(Eigen::AngleAxisd(random.normal(0, p.pose_noise_deg * M_PI / 180.0),
                                                 Eigen::Vector3d(random.normal(), random.normal(), random.normal()).normalized())),
            Eigen::Vector3d(random.normal(0, p.pose_noise_m), random.normal(0, p.pose_noise_m), random.normal(0, p.pose_noise_m)));
        out.estimated_poses.push_back(out.world_to_sfm * noise * pose);
    }

    // Splats in the world first, then moved into the SfM frame.
    Eigen::AlignedBox3d bounds;
    for (std::size_t i = 0; i < scene.vertexCount(); ++i) bounds.extend(scene.vertex(i).cast<double>());
    const SplatShapes& shapes = profile == SplatProfile::Standard ? kStandardShapes : kMcmcShapes;
    const std::size_t n_float = true_poses.empty() ? 0 : static_cast<std::size_t>(shapes.camera_floaters * static_cast<double>(p.splats));
    const std::size_t n_sky = static_cast<std::size_t>(shapes.sky * static_cast<double>(p.splats));
    const std::size_t n_surface = p.splats - n_float - n_sky;
    std::vector<Eigen::Vector3d> viewers;
    const PointCloud surface = p.visible_surfaces_only && !true_poses.empty()
                                   ? visibleSurfaceSamples(scene, true_poses, n_surface, p, viewers)
                                   : filters::sampleMeshSurface(scene, n_surface, p.seed * 31 + 7);
    if (surface.size() < n_surface)
        throw ParameterError("the capture trajectory sees too little of the scene: " + std::to_string(surface.size()) + " of " +
                             std::to_string(n_surface) + " visible surface samples found");
    const double diagonal = bounds.diagonal().norm();
    GaussianCloud& g = out.splats;
    g.resize(p.splats, 0);
    for (std::size_t i = 0; i < n_surface; ++i) {
        const Eigen::Vector3d x = surface.position(i).cast<double>(), n = surface.normal(i).cast<double>();
        // The ray from the camera that saw it; without cameras, along the normal.
        Eigen::Vector3d ray = viewers.empty() ? Eigen::Vector3d(-n) : Eigen::Vector3d(x - viewers[i]);
        const double distance = ray.norm();
        ray /= std::max(distance, 1e-9);
        const double grazing = std::abs(n.dot(ray));
        const bool weak = !viewers.empty() && (distance > shapes.weak_beyond_m || grazing < shapes.weak_below_cosine ||
                                               random.uniform() < shapes.weak_share);
        const SplatShape shape = drawShape(shapes, diagonal, random);
        Eigen::Matrix3d axes;  // columns: the longest σ's direction, the middle's, the shortest's
        Eigen::Vector3d mean = x;
        if (weak && shape.kind != SplatShape::Blob) {
            // Depth poorly constrained: the splat stretches along the viewing ray and its centre
            // slides along it, off the surface, by about its length.
            const Eigen::Vector3d side = ray.unitOrthogonal();
            axes << ray, side, ray.cross(side);
            mean += ray * random.normal(0, shape.sigma.x());
        } else {
            // On the surface: flat in its tangent plane (a needle along a tangent direction), the
            // centre off it by about its thickness.
            const Eigen::Matrix3d tangent = frameFromNormal(n, random);
            axes << tangent.col(0), tangent.col(1), n;
            mean += n * random.normal(0, p.surface_noise_m + (shape.kind == SplatShape::Blob ? shape.sigma.x() : shape.sigma.z()));
        }
        const Eigen::Vector3d colour = Eigen::Vector3d::Constant(random.uniform(0.2, 0.9));
        g.setSplat(i, mean, Eigen::Quaterniond(axes), shape.sigma, random.uniform(0.5, 0.99), colour);
    }
    for (std::size_t i = n_surface; i < n_surface + n_float; ++i) {
        // Floaters near the cameras (what a 3DGS optimiser leaves where few views constrain the
        // space in front of the lenses): faint, roundish, 0.3-1.5 m ahead of a capture camera.
        const Pose& camera = true_poses[static_cast<std::size_t>(random.uniform() * static_cast<double>(true_poses.size())) % true_poses.size()];
        const Eigen::Vector3d forward = -(camera.rotation() * Eigen::Vector3d::UnitZ());
        const Eigen::Vector3d jitter(random.normal(0, 0.35), random.normal(0, 0.35), random.normal(0, 0.35));
        const Eigen::Vector3d mean = camera.translation() + (forward + jitter).normalized() * random.uniform(0.3, 1.5);
        const double size = shapes.median_size_of_diagonal * diagonal * std::exp(random.normal(0.5, 0.6));
        g.setSplat(i, mean, randomRotation(random), Eigen::Vector3d(size, size * random.uniform(0.4, 1), size * random.uniform(0.2, 1)),
                   random.uniform(0.05, 0.4), Eigen::Vector3d::Constant(0.6));
    }
    for (std::size_t i = n_surface + n_float; i < p.splats; ++i) {  // sky: large splats 12-30 m away
        const Eigen::Vector3d direction = Eigen::Vector3d(random.normal(), std::abs(random.normal()), random.normal()).normalized();
        const Eigen::Vector3d mean = bounds.center() + direction * random.uniform(12.0, 30.0);
        const double size = random.uniform(0.3, 1.5);
        g.setSplat(i, mean, randomRotation(random), Eigen::Vector3d(size, size * random.uniform(0.3, 1), size * random.uniform(0.1, 1)),
                   random.uniform(0.3, 0.9), Eigen::Vector3d(0.5, 0.7, 0.9));
    }
    applyTransform(g, out.world_to_sfm);
    g.convention = AxisConvention::Unknown;
    g.comments = {std::string("synthetic ") + toString(profile) + " reconstruction (seed " + std::to_string(p.seed) + ")"};
    return out;
}

PointCloud synthesizeMeshSource(const TriangleMesh& scene, const Transform& world_to_sfm, MeshSourceProfile profile,
                                std::uint64_t seed) {
    Random random(seed * 977 + 5);
    const bool dense = profile == MeshSourceProfile::Dense;
    PointCloud points = filters::sampleMeshSurface(scene, dense ? 400000 : 40000, seed * 13 + 1);
    Eigen::AlignedBox3d bounds;
    for (std::size_t i = 0; i < scene.vertexCount(); ++i) bounds.extend(scene.vertex(i).cast<double>());
    // Holes: spheres with nothing in them.
    std::vector<std::pair<Eigen::Vector3f, float>> holes;
    for (int h = 0; h < (dense ? 12 : 4); ++h)
        holes.push_back({(bounds.min() + bounds.sizes().cwiseProduct(Eigen::Vector3d(random.uniform(), random.uniform(),
                                                                                      random.uniform())))
                             .cast<float>(),
                         static_cast<float>(random.uniform(0.1, 0.35))});
    std::vector<std::uint8_t> keep(points.size(), 1);
    for (std::size_t i = 0; i < points.size(); ++i)
        for (const auto& [centre, radius] : holes)
            if ((points.position(i) - centre).norm() < radius) keep[i] = 0;
    points.compact(keep);
    const double noise = dense ? 0.003 : 0.02;
    const double warp = dense ? 0.0 : 0.03;  // a low-frequency distortion of mobile scans
    for (std::size_t i = 0; i < points.size(); ++i) {
        Eigen::Map<Eigen::Vector3f> p(&points.positions[3 * i]);
        const Eigen::Vector3f n = points.normal(i);
        float offset = static_cast<float>(random.normal(0, noise));
        if (dense && random.uniform() < 0.001) offset += static_cast<float>(random.uniform(0.1, 0.5));  // spikes
        p += n * offset;
        p.y() += static_cast<float>(warp * std::sin(0.7 * p.x()) * std::cos(0.5 * p.z()));
    }
    points.normals.clear();
    applyTransform(points, world_to_sfm);
    return points;
}

}  // namespace mrc::sim
