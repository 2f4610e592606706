#include "mrc/registration/residuals.h"

#include "mrc/ann/kdtree.h"
#include "mrc/util/error.h"

#include <Eigen/Eigenvalues>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace mrc::registration {

Residuals computeResiduals(const FloatArray& source_xyz, const Transform& source_to_target, const PointCloud& target,
                           const ResidualParams& params) {
    if (target.empty()) throw ParameterError("residuals need a target with points");
    if (params.mode == ResidualMode::LocalPlane && params.plane_neighbours < 3)
        throw ParameterError("a local plane needs at least 3 neighbours, not " + std::to_string(params.plane_neighbours));
    if (!(params.max_distance_m > 0)) throw ParameterError("the residual clamp distance must be positive");
    const std::size_t n = source_xyz.size() / 3;
    Residuals out;
    out.distance_m.resize(n);
    const ann::KdTree3 tree(target.positions);
    const Eigen::Matrix4f m = source_to_target.matrix().cast<float>();
    const int k = params.mode == ResidualMode::LocalPlane ? params.plane_neighbours : 1;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096), [&](const auto& range) {
        std::vector<int> nn;
        std::vector<float> d2;
        for (std::size_t i = range.begin(); i < range.end(); ++i) {
            const Eigen::Vector3f q = (m * Eigen::Vector4f(source_xyz[3 * i], source_xyz[3 * i + 1], source_xyz[3 * i + 2], 1.0f)).head<3>();
            float d = params.max_distance_m;
            if (std::isfinite(q.x()) && std::isfinite(q.y()) && std::isfinite(q.z())) {
                tree.knn(q.data(), k, nn, d2);
                if (!nn.empty()) d = std::sqrt(d2[0]);
                if (k > 1 && nn.size() >= 3 && d < params.max_distance_m) {
                    // The plane through the neighbours: its normal is the covariance's smallest eigenvector.
                    Eigen::Vector3f mean = Eigen::Vector3f::Zero();
                    for (int j : nn) mean += target.position(static_cast<std::size_t>(j));
                    mean /= static_cast<float>(nn.size());
                    Eigen::Matrix3f cov = Eigen::Matrix3f::Zero();
                    for (int j : nn) {
                        const Eigen::Vector3f e = target.position(static_cast<std::size_t>(j)) - mean;
                        cov += e * e.transpose();
                    }
                    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> solver(cov);
                    const Eigen::Vector3f normal = solver.eigenvectors().col(0);
                    // A line or a point is no plane: keep the point distance there.
                    if (solver.eigenvalues()[1] > 1e-4f * solver.eigenvalues()[2]) d = std::min(d, std::abs((q - mean).dot(normal)));
                }
            }
            out.distance_m[i] = std::min(d, params.max_distance_m);
        }
    });
    if (n == 0) return out;
    std::size_t c1 = 0, c2 = 0, c5 = 0;
    double sum = 0;
    for (const float d : out.distance_m) {
        c1 += d <= 0.01f;
        c2 += d <= 0.02f;
        c5 += d <= 0.05f;
        sum += d;
    }
    out.within_1cm = static_cast<double>(c1) / static_cast<double>(n);
    out.within_2cm = static_cast<double>(c2) / static_cast<double>(n);
    out.within_5cm = static_cast<double>(c5) / static_cast<double>(n);
    out.mean_m = sum / static_cast<double>(n);
    std::vector<float> sorted = out.distance_m;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(n / 2), sorted.end());
    out.median_m = sorted[n / 2];
    return out;
}

std::vector<std::uint32_t> residualHistogram(const std::vector<float>& distance_m, double range_m, int bins) {
    if (bins < 1 || !(range_m > 0)) throw ParameterError("a residual histogram needs at least one bin and a positive range");
    std::vector<std::uint32_t> counts(static_cast<std::size_t>(bins), 0);
    for (const float d : distance_m) {
        const double b = std::floor(static_cast<double>(d) / range_m * bins);
        ++counts[static_cast<std::size_t>(std::clamp(b, 0.0, static_cast<double>(bins - 1)))];
    }
    return counts;
}

}  // namespace mrc::registration
