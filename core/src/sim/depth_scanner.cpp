#include "mrc/sim/depth_scanner.h"

#include "mrc/util/error.h"
#include "mrc/util/random.h"

#include <embree3/rtcore.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

namespace mrc::sim {

namespace {

// Improved Perlin gradient noise in 2D with a seeded permutation; output in about [-1, 1].
class Perlin2 {
public:
    explicit Perlin2(std::uint64_t seed) {
        std::iota(permutation_.begin(), permutation_.begin() + 256, 0);
        Random random(seed);
        for (int i = 255; i > 0; --i) std::swap(permutation_[static_cast<std::size_t>(i)], permutation_[random.below(static_cast<std::uint64_t>(i) + 1)]);
        for (int i = 0; i < 256; ++i) permutation_[static_cast<std::size_t>(256 + i)] = permutation_[static_cast<std::size_t>(i)];
    }
    double operator()(double x, double y) const {
        const int xi = static_cast<int>(std::floor(x)) & 255, yi = static_cast<int>(std::floor(y)) & 255;
        const double xf = x - std::floor(x), yf = y - std::floor(y);
        const double u = fade(xf), v = fade(yf);
        const int aa = permutation_[static_cast<std::size_t>(permutation_[static_cast<std::size_t>(xi)] + yi)];
        const int ab = permutation_[static_cast<std::size_t>(permutation_[static_cast<std::size_t>(xi)] + yi + 1)];
        const int ba = permutation_[static_cast<std::size_t>(permutation_[static_cast<std::size_t>(xi + 1)] + yi)];
        const int bb = permutation_[static_cast<std::size_t>(permutation_[static_cast<std::size_t>(xi + 1)] + yi + 1)];
        const double x1 = lerp(grad(aa, xf, yf), grad(ba, xf - 1, yf), u);
        const double x2 = lerp(grad(ab, xf, yf - 1), grad(bb, xf - 1, yf - 1), u);
        return lerp(x1, x2, v) * 1.41421356;  // the 2D range is ±1/√2
    }

private:
    static double fade(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }
    static double lerp(double a, double b, double t) { return a + t * (b - a); }
    static double grad(int hash, double x, double y) {
        switch (hash & 7) {
            case 0: return x + y;
            case 1: return -x + y;
            case 2: return x - y;
            case 3: return -x - y;
            case 4: return x;
            case 5: return -x;
            case 6: return y;
            default: return -y;
        }
    }
    std::array<int, 512> permutation_{};
};

std::uint64_t mix(std::uint64_t a, std::uint64_t b) {
    Random r(a * 0x9E3779B97F4A7C15ull ^ (b + 0x632BE59BD9B4E019ull));
    return r.next();
}

Transform exponential(const Eigen::Vector3d& rotation_vector, const Eigen::Vector3d& translation) {
    const double angle = rotation_vector.norm();
    const Eigen::Quaterniond q = angle > 0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, rotation_vector / angle))
                                           : Eigen::Quaterniond::Identity();
    return Transform::fromQuaternionTranslation(q, translation);
}

}  // namespace

double axialNoiseSigma(const DepthScannerParams& p, double d, double theta) {
    const double theta_max = p.max_incidence_deg * M_PI / 180.0;
    const double relative = theta_max > 0 ? theta / theta_max : 0.0;
    return p.beta * d * d + p.sigma0_m * (1.0 + p.alpha_d * d * d) * (1.0 + p.alpha_theta * relative * relative);
}

struct DepthScanner::Impl {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;

    struct Hit {
        double distance = std::numeric_limits<double>::infinity();
        Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    };
    Hit cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        RTCRayHit rh{};
        rh.ray.org_x = static_cast<float>(origin.x());
        rh.ray.org_y = static_cast<float>(origin.y());
        rh.ray.org_z = static_cast<float>(origin.z());
        rh.ray.dir_x = static_cast<float>(direction.x());
        rh.ray.dir_y = static_cast<float>(direction.y());
        rh.ray.dir_z = static_cast<float>(direction.z());
        rh.ray.tnear = 0.0f;
        rh.ray.tfar = std::numeric_limits<float>::infinity();
        rh.ray.mask = 0xffffffffu;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene, &context, &rh);
        Hit hit;
        if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return hit;
        hit.distance = rh.ray.tfar;
        hit.normal = Eigen::Vector3d(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z).normalized();
        return hit;
    }
};

DepthScanner::DepthScanner(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
    mesh.validate();
    if (mesh.faceCount() == 0) throw ParameterError("the scanner needs a mesh with faces");
    impl_->device = rtcNewDevice(nullptr);
    if (!impl_->device) throw Error("Embree could not create a device");
    impl_->scene = rtcNewScene(impl_->device);
    RTCGeometry geometry = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.vertexCount()));
    std::copy(mesh.vertices.begin(), mesh.vertices.end(), vertices);
    auto* indices = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), mesh.faceCount()));
    std::copy(mesh.faces.begin(), mesh.faces.end(), indices);
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(impl_->scene, geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(impl_->scene);
}

DepthScanner::~DepthScanner() {
    if (impl_->scene) rtcReleaseScene(impl_->scene);
    if (impl_->device) rtcReleaseDevice(impl_->device);
}

double DepthScanner::castRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const {
    return impl_->cast(origin, direction.normalized()).distance;
}

PointCloud DepthScanner::scan(const std::vector<Pose>& poses, const DepthScannerParams& p, ScanStats* stats_out) const {
    if (p.resolution < 2 || p.resolution > 4096) throw ParameterError("scanner resolution must be 2..4096 rays per side");
    if (!(p.field_of_view_deg > 0 && p.field_of_view_deg < 179)) throw ParameterError("field of view must be in (0, 179) degrees");
    if (!(p.max_depth_m > 0) || !(p.dropout >= 0 && p.dropout <= 1) || !(p.quality_scale_px > 0) ||
        p.burst_min_scans < 1 || p.burst_max_scans < p.burst_min_scans || !(p.quantisation_m >= 0) || !(p.bad_quantisation_m >= 0))
        throw ParameterError("scanner parameters out of range");
    const auto start = std::chrono::steady_clock::now();
    ScanStats stats;
    const int r = p.resolution;
    const double half_tan = std::tan(0.5 * p.field_of_view_deg * M_PI / 180.0);
    const double theta_max = p.max_incidence_deg * M_PI / 180.0;
    const double max_rows_offset = p.drag_offset;
    auto cameraRay = [&](double u_normalised, double v_normalised) {  // in [-1, 1], v up
        return Eigen::Vector3d(half_tan * u_normalised, half_tan * v_normalised, -1.0).normalized();
    };

    Random burst_random(mix(p.seed, 0xB0B0));
    int burst_left = 0, burst_step = 0;
    Eigen::Vector3d burst_axis = Eigen::Vector3d::UnitX(), burst_direction = Eigen::Vector3d::UnitX();
    PointCloud cloud;
    std::vector<std::vector<float>> rows(static_cast<std::size_t>(r));
    struct RowCounts {
        std::size_t no_hit = 0, too_far = 0, grazing = 0, edge = 0, dropped = 0, rays = 0;
    };
    std::vector<RowCounts> counts(static_cast<std::size_t>(r));

    for (std::size_t s = 0; s < poses.size(); ++s) {
        // Burst drift: the pose used to back-project drifts for L scans, decaying by ρ per scan.
        if (burst_left == 0 && burst_random.uniform() < p.burst_probability) {
            burst_left = p.burst_min_scans + static_cast<int>(burst_random.below(static_cast<std::uint64_t>(p.burst_max_scans - p.burst_min_scans + 1)));
            burst_step = 0;
            burst_axis = Eigen::Vector3d(burst_random.normal(), burst_random.normal(), burst_random.normal()).normalized();
            burst_direction = Eigen::Vector3d(burst_random.normal(), burst_random.normal(), burst_random.normal()).normalized();
            ++stats.bursts;
        }
        Pose measured = poses[s];
        if (burst_left > 0) {
            const double decay = std::pow(p.burst_decay, burst_step);
            measured = exponential(burst_axis * (p.burst_rotation_deg * M_PI / 180.0) * decay,
                                   burst_direction * p.burst_translation_m * decay) *
                       poses[s];
            --burst_left;
            ++burst_step;
        }
        const Perlin2 quality(mix(p.seed, 2 * s + 1));
        const Eigen::Matrix3d rotation = poses[s].rotationMatrix(), measured_rotation = measured.rotationMatrix();
        const Eigen::Vector3d origin = poses[s].translation(), measured_origin = measured.translation();
        tbb::parallel_for(tbb::blocked_range<int>(0, r, 4), [&](const tbb::blocked_range<int>& range) {
            for (int v = range.begin(); v < range.end(); ++v) {
                Random random(mix(mix(p.seed, s), static_cast<std::uint64_t>(v)));
                auto& out = rows[static_cast<std::size_t>(v)];
                auto& count = counts[static_cast<std::size_t>(v)];
                out.clear();
                count = {};
                const double vn = 1.0 - 2.0 * (v + 0.5) / r;
                double previous_depth = std::numeric_limits<double>::quiet_NaN();
                for (int u = 0; u < r; ++u) {
                    const double un = 2.0 * (u + 0.5) / r - 1.0;
                    const Eigen::Vector3d ray_camera = cameraRay(un, vn);
                    const Eigen::Vector3d ray = rotation * ray_camera;
                    const Impl::Hit hit = impl_->cast(origin, ray);
                    ++count.rays;
                    const double depth = hit.distance;
                    const double edge_previous = previous_depth;
                    previous_depth = depth;
                    if (!std::isfinite(depth)) {
                        ++count.no_hit;
                        continue;
                    }
                    if (depth > p.max_depth_m) {
                        ++count.too_far;
                        continue;
                    }
                    const double incidence = std::acos(std::min(1.0, std::abs(hit.normal.dot(ray))));
                    if (incidence > theta_max) {
                        ++count.grazing;
                        continue;
                    }
                    if (std::isfinite(edge_previous) && std::abs(depth - edge_previous) > p.edge_threshold_m) {
                        ++count.edge;
                        continue;
                    }
                    if (random.uniform() < p.dropout) {
                        ++count.dropped;
                        continue;
                    }
                    const double q = 0.5 * (quality(u / p.quality_scale_px, v / p.quality_scale_px) + 1.0);
                    const bool bad = q > p.bad_threshold;
                    double measured_depth = depth + random.normal(0.0, axialNoiseSigma(p, depth, incidence) * (bad ? p.bad_gamma : 1.0));
                    if (bad) {
                        // Boundary dragging: where neighbour rays disagree, depth is pulled towards them.
                        double sum = 0.0, discrepancy = 0.0;
                        int n = 0;
                        const double offsets[4][2] = {{max_rows_offset, 0}, {-max_rows_offset, 0}, {0, max_rows_offset}, {0, -max_rows_offset}};
                        for (const auto& o : offsets) {
                            const Impl::Hit neighbour = impl_->cast(origin, rotation * cameraRay(un + 2 * o[0], vn + 2 * o[1]));
                            ++count.rays;
                            if (!std::isfinite(neighbour.distance)) continue;
                            sum += neighbour.distance;
                            discrepancy = std::max(discrepancy, std::abs(neighbour.distance - depth));
                            ++n;
                        }
                        if (n > 0 && discrepancy > p.drag_threshold_m)
                            measured_depth += p.drag_intensity * (sum / n - measured_depth);
                    }
                    const double step = bad ? p.bad_quantisation_m : p.quantisation_m;
                    if (step > 0) measured_depth = std::round(measured_depth / step) * step;
                    const Eigen::Vector3d point = measured_origin + measured_rotation * (ray_camera * measured_depth);
                    out.insert(out.end(), {static_cast<float>(point.x()), static_cast<float>(point.y()), static_cast<float>(point.z())});
                }
            }
        });
        for (int v = 0; v < r; ++v) {
            const auto& row = rows[static_cast<std::size_t>(v)];
            cloud.positions.insert(cloud.positions.end(), row.begin(), row.end());
            const auto& c = counts[static_cast<std::size_t>(v)];
            stats.rays += c.rays;
            stats.no_hit += c.no_hit;
            stats.too_far += c.too_far;
            stats.grazing += c.grazing;
            stats.edge += c.edge;
            stats.dropped += c.dropped;
        }
        ++stats.scans;
    }
    stats.points = cloud.size();
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (stats_out) *stats_out = stats;
    return cloud;
}

namespace {

// The walk's ellipse, well inside the walls: its half axes and (Ramanujan's) perimeter.
struct WalkEllipse {
    double a, b, perimeter;
};
WalkEllipse walkEllipse(const Eigen::AlignedBox3d& bounds) {
    const double a = 0.3 * bounds.sizes().x(), b = 0.3 * bounds.sizes().z();
    return {a, b, M_PI * (3 * (a + b) - std::sqrt((3 * a + b) * (a + 3 * b)))};
}

}  // namespace

double roomWalkLoopSeconds(const Eigen::AlignedBox3d& bounds, double speed_mps) { return walkEllipse(bounds).perimeter / speed_mps; }

std::vector<Pose> roomWalk(const Eigen::AlignedBox3d& bounds, double eye_height_m, double duration_s, double interval_s,
                           double speed_mps) {
    if (bounds.isEmpty() || !(duration_s > 0) || !(interval_s > 0) || !(speed_mps > 0))
        throw ParameterError("room walk: a non-empty room and positive duration, interval and speed are needed");
    const Eigen::Vector3d centre = bounds.center();
    const auto [a, b, perimeter] = walkEllipse(bounds);
    std::vector<Pose> poses;
    for (double t = 0; t < duration_s; t += interval_s) {
        const double phase = 2 * M_PI * speed_mps * t / std::max(perimeter, 1e-6);
        const Eigen::Vector3d position(centre.x() + a * std::cos(phase), bounds.min().y() + eye_height_m, centre.z() + b * std::sin(phase));
        // Look outwards from the centre (the camera's -z), pitching gently up and down.
        Eigen::Vector3d forward = Eigen::Vector3d(std::cos(phase), 0.0, std::sin(phase));
        const double pitch = 0.25 * std::sin(3.0 * phase);
        forward = (forward * std::cos(pitch) + Eigen::Vector3d::UnitY() * std::sin(pitch)).normalized();
        const Eigen::Vector3d z = -forward;
        const Eigen::Vector3d x = Eigen::Vector3d::UnitY().cross(z).normalized();
        const Eigen::Vector3d y = z.cross(x);
        Eigen::Matrix3d r;
        r << x, y, z;
        poses.push_back(Transform::fromQuaternionTranslation(Eigen::Quaterniond(r), position));
    }
    return poses;
}

}  // namespace mrc::sim
