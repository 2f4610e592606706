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

// Surface samples that some capture camera sees: in its field of view, in range, facing it and
// unoccluded. Candidates are drawn in rounds until `count` are found or the rounds run out (a
// trajectory that sees little of the scene gives fewer).
PointCloud visibleSurfaceSamples(const TriangleMesh& scene, const std::vector<Pose>& cameras, std::size_t count,
                                 const SyntheticReconstructionParams& p) {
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
    const double floaters = profile == SplatProfile::Standard ? 0.05 : 0.0, sky = profile == SplatProfile::Standard ? 0.03 : 0.0;
    const std::size_t n_float = static_cast<std::size_t>(floaters * static_cast<double>(p.splats));
    const std::size_t n_sky = static_cast<std::size_t>(sky * static_cast<double>(p.splats));
    const std::size_t n_surface = p.splats - n_float - n_sky;
    const PointCloud surface = p.visible_surfaces_only && !true_poses.empty()
                                   ? visibleSurfaceSamples(scene, true_poses, n_surface, p)
                                   : filters::sampleMeshSurface(scene, n_surface, p.seed * 31 + 7);
    if (surface.size() < n_surface)
        throw ParameterError("the capture trajectory sees too little of the scene: " + std::to_string(surface.size()) + " of " +
                             std::to_string(n_surface) + " visible surface samples found");
    GaussianCloud& g = out.splats;
    g.resize(p.splats, 0);
    const double log_rho_median = profile == SplatProfile::Mcmc ? std::log(5e-4) : std::log(5e-2);
    for (std::size_t i = 0; i < n_surface; ++i) {
        const Eigen::Vector3d n = surface.normal(i).cast<double>();
        double tangent = std::exp(random.normal(std::log(0.012), 0.4));
        double rho = std::exp(random.normal(log_rho_median, 0.8));
        if (profile == SplatProfile::Standard && random.uniform() < 0.3) {  // near-spherical blobs, larger
            rho = random.uniform(0.3, 1.0);
            tangent *= 2.0;
        }
        rho = std::clamp(rho, 1e-6, 1.0);
        const Eigen::Vector3d sigma(tangent, tangent * random.uniform(0.5, 1.0), tangent * rho);
        // A splat's centre is uncertain along the normal by about its thickness: thin splats sit on
        // the surface, round blobs (standing in for poorly constrained geometry) off it.
        const Eigen::Vector3d mean = surface.position(i).cast<double>() + n * random.normal(0, p.surface_noise_m + sigma.z());
        const Eigen::Vector3d colour = Eigen::Vector3d::Constant(random.uniform(0.2, 0.9));
        g.setSplat(i, mean, Eigen::Quaterniond(frameFromNormal(n, random)), sigma, random.uniform(0.5, 0.99), colour);
    }
    for (std::size_t i = n_surface; i < n_surface + n_float; ++i) {  // floaters: faint, round, anywhere in the room
        const Eigen::Vector3d mean = bounds.min() + bounds.sizes().cwiseProduct(
                                                        Eigen::Vector3d(random.uniform(), random.uniform(), random.uniform()));
        const double s = random.uniform(0.02, 0.08);
        g.setSplat(i, mean, randomRotation(random), Eigen::Vector3d(s, s * random.uniform(0.6, 1), s * random.uniform(0.6, 1)),
                 random.uniform(0.02, 0.3), Eigen::Vector3d::Constant(0.6));
    }
    for (std::size_t i = n_surface + n_float; i < p.splats; ++i) {  // sky: large splats 12-30 m away
        const Eigen::Vector3d direction = Eigen::Vector3d(random.normal(), std::abs(random.normal()), random.normal()).normalized();
        const Eigen::Vector3d mean = bounds.center() + direction * random.uniform(12.0, 30.0);
        const double s = random.uniform(0.3, 1.5);
        g.setSplat(i, mean, randomRotation(random), Eigen::Vector3d(s, s * random.uniform(0.3, 1), s * random.uniform(0.1, 1)),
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
