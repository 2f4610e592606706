#include "mrc/filters/filters.h"

#include "mrc/ann/kdtree.h"
#include "mrc/util/error.h"
#include "mrc/util/random.h"
#include "mrc/util/voxel_grid.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

namespace mrc::filters {

namespace {

using Clock = std::chrono::steady_clock;

struct Timer {
    FilterStats* stats;
    const char* name;
    std::size_t input;
    Clock::time_point start = Clock::now();
    void finish(std::size_t kept) const {
        if (!stats) return;
        stats->name = name;
        stats->input = input;
        stats->kept = kept;
        stats->milliseconds = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    }
};

std::size_t inputSize(const FloatArray& xyz, std::span<const std::uint32_t> input) {
    return input.empty() ? xyz.size() / 3 : input.size();
}
std::uint32_t indexAt(std::span<const std::uint32_t> input, std::size_t i) {
    return input.empty() ? static_cast<std::uint32_t>(i) : input[i];
}

// Keeps the inputs for which keep(index) is true, in order; parallel over blocks.
template <typename Predicate>
Indices select(std::size_t count, std::span<const std::uint32_t> input, Predicate keep) {
    LargeArray<std::uint8_t> mask(count);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 16384), [&](const auto& range) {
        for (std::size_t i = range.begin(); i < range.end(); ++i) mask[i] = keep(indexAt(input, i)) ? 1 : 0;
    });
    Indices kept;
    kept.reserve(static_cast<std::size_t>(std::count(mask.begin(), mask.end(), 1)));
    for (std::size_t i = 0; i < count; ++i)
        if (mask[i]) kept.push_back(indexAt(input, i));
    return kept;
}

Eigen::Map<const Eigen::Vector3f> point(const FloatArray& xyz, std::uint32_t i) {
    return Eigen::Map<const Eigen::Vector3f>(&xyz[3 * static_cast<std::size_t>(i)]);
}

}  // namespace

Indices allIndices(std::size_t n) {
    Indices all(n);
    std::iota(all.begin(), all.end(), 0u);
    return all;
}

Indices sphereCrop(const FloatArray& xyz, std::span<const std::uint32_t> input, const Eigen::Vector3f& centre,
                   float radius_m, FilterStats* stats) {
    if (!(radius_m > 0) || !std::isfinite(radius_m)) throw ParameterError("crop radius must be a positive number of metres");
    if (!centre.allFinite()) throw ParameterError("crop centre must be finite");
    const Timer timer{stats, "radius crop", inputSize(xyz, input)};
    const float r2 = radius_m * radius_m;
    Indices kept = select(inputSize(xyz, input), input,
                          [&](std::uint32_t i) { return (point(xyz, i) - centre).squaredNorm() <= r2; });
    timer.finish(kept.size());
    return kept;
}

Indices boxCrop(const FloatArray& xyz, std::span<const std::uint32_t> input, const Eigen::AlignedBox3f& box,
                FilterStats* stats) {
    if (box.isEmpty() || !box.min().allFinite() || !box.max().allFinite())
        throw ParameterError("crop box must have finite corners with min <= max");
    const Timer timer{stats, "box crop", inputSize(xyz, input)};
    Indices kept = select(inputSize(xyz, input), input, [&](std::uint32_t i) { return box.contains(point(xyz, i)); });
    timer.finish(kept.size());
    return kept;
}

Indices voxelDensity(const FloatArray& xyz, std::span<const std::uint32_t> input, float spacing_m, int min_points,
                     FilterStats* stats) {
    if (!(spacing_m > 0) || !std::isfinite(spacing_m)) throw ParameterError("density cell size must be a positive number of metres");
    if (min_points < 1) throw ParameterError("density filter: the minimum point count must be at least 1");
    const std::size_t n = inputSize(xyz, input);
    const Timer timer{stats, "voxel density", n};
    const float inverse = 1.0f / spacing_m;
    LargeArray<std::uint64_t> keys = uninitialisedArray<std::uint64_t>(n);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 16384), [&](const auto& range) {
        for (std::size_t i = range.begin(); i < range.end(); ++i) keys[i] = voxelKey(voxelOf(point(xyz, indexAt(input, i)), inverse));
    });
    // The table starts small and grows: rooms at density-filter cells hold tens of thousands of
    // occupied cells, not the n / 4 it was once sized for, and a table that fits in cache made
    // this loop 3-5x faster (1.5 M scan points).
    VoxelTable table(n / 256 + 16);
    LargeArray<std::uint32_t> slot = uninitialisedArray<std::uint32_t>(n);
    std::vector<std::uint32_t> counts;
    for (std::size_t i = 0; i < n; ++i) {
        slot[i] = table.insert(keys[i]);
        if (slot[i] == counts.size()) counts.push_back(0);
        ++counts[slot[i]];
    }
    Indices kept;
    kept.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
        if (counts[slot[i]] >= static_cast<std::uint32_t>(min_points)) kept.push_back(indexAt(input, i));
    timer.finish(kept.size());
    return kept;
}

Indices opacityAtLeast(const GaussianCloud& cloud, std::span<const std::uint32_t> input, float min_alpha, FilterStats* stats) {
    if (!(min_alpha >= 0.0f && min_alpha <= 1.0f)) throw ParameterError("opacity threshold must be in [0, 1]");
    const Timer timer{stats, "opacity", input.empty() ? cloud.size() : input.size()};
    // Compare logits: no sigmoid per splat.
    const float threshold = min_alpha <= 0.0f ? -std::numeric_limits<float>::infinity()
                            : min_alpha >= 1.0f ? std::numeric_limits<float>::infinity()
                                                : logit(min_alpha);
    Indices kept = select(input.empty() ? cloud.size() : input.size(), input,
                          [&](std::uint32_t i) { return cloud.opacity_logits[i] >= threshold; });
    timer.finish(kept.size());
    return kept;
}

Indices statisticalOutliers(const FloatArray& xyz, std::span<const std::uint32_t> input, int k, float std_ratio,
                            FilterStats* stats) {
    if (k < 1) throw ParameterError("outlier filter: k must be at least 1");
    if (!(std_ratio > 0)) throw ParameterError("outlier filter: the standard-deviation ratio must be positive");
    const std::size_t n = inputSize(xyz, input);
    const Timer timer{stats, "statistical outliers", n};
    const std::vector<std::uint32_t> subset(input.begin(), input.end());
    const ann::KdTree3 tree(xyz, subset);
    std::vector<float> mean_distance(n);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 2048), [&](const auto& range) {
        std::vector<int> nn;
        std::vector<float> d2;
        for (std::size_t i = range.begin(); i < range.end(); ++i) {
            tree.knn(&xyz[3 * static_cast<std::size_t>(indexAt(input, i))], k + 1, nn, d2);
            double sum = 0.0;
            for (std::size_t j = 1; j < d2.size(); ++j) sum += std::sqrt(d2[j]);  // j = 0 is the point itself
            mean_distance[i] = d2.size() > 1 ? static_cast<float>(sum / static_cast<double>(d2.size() - 1)) : 0.0f;
        }
    });
    double mean = 0.0, square = 0.0;
    for (float d : mean_distance) {
        mean += d;
        square += static_cast<double>(d) * d;
    }
    mean /= std::max<std::size_t>(n, 1);
    const double deviation = std::sqrt(std::max(0.0, square / std::max<std::size_t>(n, 1) - mean * mean));
    const double limit = mean + std_ratio * deviation;
    Indices kept;
    for (std::size_t i = 0; i < n; ++i)
        if (mean_distance[i] <= limit) kept.push_back(indexAt(input, i));
    timer.finish(kept.size());
    return kept;
}

void checkTau(float tau) {
    if (!(tau >= 1e-7f && tau <= 1.0f)) throw ParameterError("anisotropy threshold τ must be in [1e-7, 1] (or auto)");
}

AnisotropyIndex::AnisotropyIndex(const GaussianCloud& cloud, std::span<const std::uint32_t> input)
    : cloud_size_(cloud.size()) {
    const std::size_t n = input.empty() ? cloud.size() : input.size();
    std::vector<std::pair<float, std::uint32_t>> pairs(n);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 16384), [&](const auto& range) {
        for (std::size_t i = range.begin(); i < range.end(); ++i) {
            const std::uint32_t index = indexAt(input, i);
            pairs[i] = {cloud.anisotropy(index), index};
        }
    });
    tbb::parallel_sort(pairs.begin(), pairs.end());
    sorted_rho_.resize(n);
    sorted_indices_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        sorted_rho_[i] = pairs[i].first;
        sorted_indices_[i] = pairs[i].second;
    }
}

float AnisotropyIndex::medianRho() const {
    if (sorted_rho_.empty()) return 0.0f;
    const std::size_t n = sorted_rho_.size();
    return n % 2 ? sorted_rho_[n / 2] : 0.5f * (sorted_rho_[n / 2 - 1] + sorted_rho_[n / 2]);
}

std::size_t AnisotropyIndex::countKept(float tau) const {
    return static_cast<std::size_t>(std::upper_bound(sorted_rho_.begin(), sorted_rho_.end(), tau) - sorted_rho_.begin());
}

void AnisotropyIndex::keptMask(float tau, std::vector<std::uint8_t>& mask) const {
    checkTau(tau);
    mask.assign(cloud_size_, 0);
    const std::size_t count = countKept(tau);
    for (std::size_t i = 0; i < count; ++i) mask[sorted_indices_[i]] = 1;
}

Indices AnisotropyIndex::kept(float tau, FilterStats* stats) const {
    checkTau(tau);
    const Timer timer{stats, "anisotropy", sorted_rho_.size()};
    std::vector<std::uint8_t> mask;
    keptMask(tau, mask);
    Indices kept;
    kept.reserve(countKept(tau));
    for (std::size_t i = 0; i < mask.size(); ++i)
        if (mask[i]) kept.push_back(static_cast<std::uint32_t>(i));
    timer.finish(kept.size());
    return kept;
}

Indices anisotropyAtMost(const GaussianCloud& cloud, std::span<const std::uint32_t> input, float tau, float* tau_used,
                         FilterStats* stats) {
    if (tau >= 0) checkTau(tau);
    const std::size_t n = input.empty() ? cloud.size() : input.size();
    const Timer timer{stats, "anisotropy", n};
    std::vector<float> rho(n);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 16384), [&](const auto& range) {
        for (std::size_t i = range.begin(); i < range.end(); ++i) rho[i] = cloud.anisotropy(indexAt(input, i));
    });
    float threshold = tau;
    if (tau < 0) {
        if (n == 0) {
            threshold = 1.0f;
        } else {
            std::vector<float> copy = rho;
            auto middle = copy.begin() + static_cast<std::ptrdiff_t>(n / 2);
            std::nth_element(copy.begin(), middle, copy.end());
            threshold = *middle;
            if (n % 2 == 0) threshold = 0.5f * (threshold + *std::max_element(copy.begin(), middle));
        }
    }
    if (tau_used) *tau_used = threshold;
    Indices kept;
    for (std::size_t i = 0; i < n; ++i)
        if (rho[i] <= threshold) kept.push_back(indexAt(input, i));
    timer.finish(kept.size());
    return kept;
}

PointCloud gaussianCentres(const GaussianCloud& cloud, std::span<const std::uint32_t> indices) {
    PointCloud points;
    const std::size_t n = indices.empty() ? cloud.size() : indices.size();
    points.positions.resize(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t s = indices.empty() ? i : indices[i];
        std::memcpy(&points.positions[3 * i], &cloud.means[3 * s], 12);
    }
    return points;
}

PointCloud meshVertices(const TriangleMesh& mesh) {
    PointCloud points;
    points.positions = mesh.vertices;
    if (!mesh.normals.empty()) points.normals = mesh.normals;
    if (!mesh.colors.empty()) points.colors = mesh.colors;
    return points;
}

PointCloud sampleMeshSurface(const TriangleMesh& mesh, std::size_t count, std::uint64_t seed) {
    mesh.validate();
    if (mesh.faceCount() == 0) throw ParameterError("cannot sample a mesh without faces");
    std::vector<double> cumulative(mesh.faceCount());
    double total = 0.0;
    for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
        const Eigen::Vector3d a = mesh.vertex(mesh.faces[3 * f]).cast<double>();
        const Eigen::Vector3d b = mesh.vertex(mesh.faces[3 * f + 1]).cast<double>();
        const Eigen::Vector3d c = mesh.vertex(mesh.faces[3 * f + 2]).cast<double>();
        cumulative[f] = total += 0.5 * (b - a).cross(c - a).norm();
    }
    if (!(total > 0)) throw ParameterError("cannot sample a mesh whose faces have no area");
    Random random(seed);
    PointCloud points;
    points.positions.reserve(3 * count);
    points.normals.reserve(3 * count);
    for (std::size_t i = 0; i < count; ++i) {
        const std::size_t f = static_cast<std::size_t>(
            std::upper_bound(cumulative.begin(), cumulative.end(), random.uniform() * total) - cumulative.begin());
        const std::size_t face = std::min(f, mesh.faceCount() - 1);
        const Eigen::Vector3f a = mesh.vertex(mesh.faces[3 * face]), b = mesh.vertex(mesh.faces[3 * face + 1]),
                              c = mesh.vertex(mesh.faces[3 * face + 2]);
        float u = static_cast<float>(random.uniform()), v = static_cast<float>(random.uniform());
        if (u + v > 1.0f) u = 1.0f - u, v = 1.0f - v;  // fold into the triangle: uniform over its area
        points.addPoint(a + u * (b - a) + v * (c - a));
        const Eigen::Vector3f n = (b - a).cross(c - a).normalized();
        points.normals.insert(points.normals.end(), {n.x(), n.y(), n.z()});
    }
    return points;
}

}  // namespace mrc::filters
