#include "mrc/sim/scan_pairs.h"

#include "mrc/model/apply_transform.h"
#include "mrc/model/scene.h"
#include "mrc/sim/depth_scanner.h"
#include "mrc/util/error.h"
#include "mrc/util/random.h"

#include <Eigen/Geometry>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <limits>

namespace mrc::sim {
namespace {

constexpr double kDegrees = M_PI / 180.0;

// Where the two captures are taken: a spot near the scene's middle at `height` of its height,
// wandering up to `wander` of its width, and the second `baseline` from it in a random heading.
struct CapturePlaces {
    Eigen::Vector3d first, second;
};
CapturePlaces capturePlaces(const Eigen::AlignedBox3d& box, double height, double wander, double baseline, Random& random) {
    Eigen::Vector3d spot = box.center();
    spot.y() = box.min().y() + height * box.sizes().y();
    spot.x() += random.uniform(-wander, wander) * box.sizes().x();
    spot.z() += random.uniform(-wander, wander) * box.sizes().z();
    const double heading = random.uniform(0.0, 2.0 * M_PI);
    return {spot, spot + baseline * Eigen::Vector3d(std::cos(heading), 0.0, std::sin(heading))};
}

void check(const TriangleMesh& scene, double scale) {
    if (!(scale > 0) || !std::isfinite(scale)) throw ParameterError("scan pair: the scale must be a positive number");
    if (scene.vertexCount() == 0 || scene.faces.empty()) throw ParameterError("scan pair: the scene mesh is empty");
}

// Casts one ray per direction from `origin`; a hit within `max_range` becomes a point, its range
// perturbed by noise_sigma(range). Rays are cast in parallel; each has its own noise stream (seeded
// by its index), so the cloud is the same however the work is split.
template <typename Direction, typename Sigma>
PointCloud castRays(const DepthScanner& scanner, const Eigen::Vector3d& origin, std::size_t rays, const Direction& direction,
                    double max_range, const Sigma& noise_sigma, std::uint64_t seed) {
    std::vector<Eigen::Vector3f> hits(rays, Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rays, 1024), [&](const auto& range) {
        for (std::size_t i = range.begin(); i < range.end(); ++i) {
            const Eigen::Vector3d d = direction(i);
            const double t = scanner.castRay(origin, d);
            if (!(t <= max_range)) continue;
            Random random(seed * 0x9E3779B97F4A7C15ull + i);
            const double noisy = t + noise_sigma(t, d) * random.normal();
            hits[i] = (origin + noisy * d.normalized()).cast<float>();
        }
    });
    PointCloud cloud;
    for (const Eigen::Vector3f& p : hits)
        if (std::isfinite(p.x())) cloud.addPoint(p);
    return cloud;
}

void append(PointCloud& into, const PointCloud& more) {
    into.positions.insert(into.positions.end(), more.positions.begin(), more.positions.end());
}

// A random rigid motion of the size of the scene: any rotation, a translation up to half the scene.
Transform randomMotion(Random& random, double size) {
    const Eigen::Vector3d axis = Eigen::Vector3d(random.normal(), random.normal(), random.normal()).normalized();
    const double angle = random.uniform(0.3, M_PI);
    const Eigen::Vector3d t(random.uniform(-0.5, 0.5) * size, random.uniform(-0.5, 0.5) * size, random.uniform(-0.5, 0.5) * size);
    return Transform::fromQuaternionTranslation(Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis)), t);
}

ScanPair pairFrom(PointCloud first, PointCloud second, Random& random, double size) {
    ScanPair pair;
    pair.source_to_target = randomMotion(random, size);
    applyTransform(first, pair.source_to_target.inverse());
    pair.source = std::move(first);
    pair.target = std::move(second);
    return pair;
}

}  // namespace

TriangleMesh scaledMesh(const TriangleMesh& mesh, double scale) {
    TriangleMesh out = mesh;
    for (float& v : out.vertices) v = static_cast<float>(v * scale);
    return out;
}

ScanPair fragmentPair(const TriangleMesh& scene, double scale, std::uint64_t seed, const FragmentParams& p) {
    check(scene, scale);
    if (p.width_px < 2 || p.height_px < 2 || p.views < 1 || !(p.field_of_view_deg > 0 && p.field_of_view_deg < 170))
        throw ParameterError("fragment pair: the camera needs at least 2 x 2 rays, one view and a field of view in (0, 170) degrees");
    const TriangleMesh mesh = scaledMesh(scene, scale);
    const DepthScanner scanner(mesh);
    const Eigen::AlignedBox3d box = placedBounds(mesh.vertices);
    Random random(seed);
    const double tan_x = std::tan(0.5 * p.field_of_view_deg * kDegrees);
    const double tan_y = tan_x * p.height_px / p.width_px;
    const double yaw0 = random.uniform(0.0, 2.0 * M_PI);
    const CapturePlaces places = capturePlaces(box, 0.55, 0.15, p.baseline * scale, random);

    const auto fragment = [&](const Eigen::Vector3d& origin, double yaw_centre, std::uint64_t stream) {
        PointCloud cloud;
        for (int v = 0; v < p.views; ++v) {
            const double yaw = yaw_centre + (p.views == 1 ? 0.0 : (double(v) / (p.views - 1) - 0.5) * p.sweep_deg * kDegrees);
            const Eigen::Matrix3d rotation = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()) *
                                              Eigen::AngleAxisd(-15.0 * kDegrees, Eigen::Vector3d::UnitX()))
                                                 .toRotationMatrix();
            const auto direction = [&](std::size_t i) {
                const double u = (double(i % std::size_t(p.width_px)) + 0.5) / p.width_px, w = (double(i / std::size_t(p.width_px)) + 0.5) / p.height_px;
                return Eigen::Vector3d(rotation * Eigen::Vector3d(tan_x * (2 * u - 1), tan_y * (1 - 2 * w), -1.0));
            };
            // Depth (along the optical axis) noise σ = σ1 · scale · (depth / scale)², as a Kinect's.
            const auto sigma = [&](double range, const Eigen::Vector3d& d) {
                const double depth = range / d.norm();
                return p.noise_at_unit_depth * scale * (depth / scale) * (depth / scale);
            };
            append(cloud, castRays(scanner, origin, std::size_t(p.width_px) * std::size_t(p.height_px), direction,
                                   p.max_range * scale, sigma, stream * 64 + std::uint64_t(v)));
        }
        return cloud;
    };
    PointCloud first = fragment(places.first, yaw0, seed * 2 + 1);
    PointCloud second = fragment(places.second, yaw0 + p.turn_deg * kDegrees, seed * 2 + 2);
    return pairFrom(std::move(first), std::move(second), random, box.sizes().maxCoeff());
}

ScanPair lidarPair(const TriangleMesh& scene, double scale, std::uint64_t seed, const LidarParams& p) {
    check(scene, scale);
    if (p.beams < 2 || p.azimuth_steps < 8 || !(p.max_elevation_deg > p.min_elevation_deg))
        throw ParameterError("LiDAR pair: at least 2 beams, 8 azimuth steps and a positive elevation range are needed");
    const TriangleMesh mesh = scaledMesh(scene, scale);
    const DepthScanner scanner(mesh);
    const Eigen::AlignedBox3d box = placedBounds(mesh.vertices);
    Random random(seed);
    const CapturePlaces sensors = capturePlaces(box, 0.45, 0.1, p.baseline * scale, random);
    const std::size_t steps = std::size_t(p.azimuth_steps);
    const auto sweep = [&](const Eigen::Vector3d& origin, double spin, std::uint64_t stream) {
        const auto direction = [&](std::size_t i) {
            const double elevation =
                (p.min_elevation_deg + (p.max_elevation_deg - p.min_elevation_deg) * double(i / steps) / (p.beams - 1)) * kDegrees;
            const double azimuth = spin + 2.0 * M_PI * double(i % steps) / double(steps);
            return Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth), std::sin(elevation), std::cos(elevation) * std::sin(azimuth));
        };
        const auto sigma = [&](double, const Eigen::Vector3d&) { return p.noise * scale; };
        return castRays(scanner, origin, std::size_t(p.beams) * steps, direction, p.max_range * scale, sigma, stream);
    };
    PointCloud first = sweep(sensors.first, 0.0, seed * 2 + 1);
    PointCloud second = sweep(sensors.second, random.uniform(0.0, 2.0 * M_PI / double(steps)), seed * 2 + 2);
    return pairFrom(std::move(first), std::move(second), random, box.sizes().maxCoeff());
}

}  // namespace mrc::sim
