// Downsampling, normals and FPFH. Normals and FPFH follow PCL's definitions (NormalEstimation,
// FPFHEstimation: the same pair features, 11 bins per angle, the same 1/d² weighting), checked
// against PCL in tests/unit/test_features.cpp, but search neighbours on a voxel grid and run
// in parallel: about 10x faster than PCL's OpenMP versions on the sample room.
#include "mrc/registration/preprocess.h"

#include "mrc/ann/radius_grid.h"
#include "mrc/util/error.h"
#include "mrc/util/voxel_grid.h"

#include <Eigen/Eigenvalues>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <array>
#include <cmath>

namespace mrc::registration {

PointCloud voxelDownsample(const PointCloud& cloud, float voxel_m) {
    if (!(voxel_m > 0) || !std::isfinite(voxel_m)) throw ParameterError("voxel size must be a positive number of metres");
    const float inverse = 1.0f / voxel_m;
    const std::size_t n = cloud.size();
    const bool normals = cloud.hasNormals(), colours = cloud.hasColors();
    LargeArray<std::uint64_t> keys(n);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 16384), [&](const auto& range) {
        for (std::size_t i = range.begin(); i < range.end(); ++i) keys[i] = voxelKey(voxelOf(cloud.position(i), inverse));
    });
    // The voxels are split into a fixed number of shards by key, each accumulated by one task in
    // one pass; a fixed count (not the core count) keeps the output order the same everywhere.
    constexpr std::size_t kShards = 4;
    struct Shard {
        std::vector<Eigen::Vector3d> sums, normal_sums, colour_sums;
        std::vector<std::uint32_t> counts;
    };
    std::array<Shard, kShards> shards;
    auto shardOf = [](std::uint64_t key) { return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 62); };
    tbb::parallel_for(std::size_t(0), kShards, [&](std::size_t s) {
        Shard& shard = shards[s];
        VoxelTable table(n / (8 * kShards) + 16);
        for (std::size_t i = 0; i < n; ++i) {
            if (shardOf(keys[i]) != s) continue;
            const std::uint32_t v = table.insert(keys[i]);
            if (v == shard.counts.size()) {
                shard.counts.push_back(0);
                shard.sums.emplace_back(Eigen::Vector3d::Zero());
                if (normals) shard.normal_sums.emplace_back(Eigen::Vector3d::Zero());
                if (colours) shard.colour_sums.emplace_back(Eigen::Vector3d::Zero());
            }
            ++shard.counts[v];
            shard.sums[v] += cloud.position(i).cast<double>();
            if (normals) shard.normal_sums[v] += cloud.normal(i).cast<double>();
            if (colours)
                shard.colour_sums[v] += Eigen::Vector3d(cloud.colors[3 * i], cloud.colors[3 * i + 1], cloud.colors[3 * i + 2]);
        }
    });
    std::size_t voxels = 0;
    for (const Shard& shard : shards) voxels += shard.counts.size();
    PointCloud out;
    out.positions.resize(3 * voxels);
    if (normals) out.normals.resize(3 * voxels);
    if (colours) out.colors.resize(3 * voxels);
    std::size_t o = 0;
    for (const Shard& shard : shards)
        for (std::size_t v = 0; v < shard.counts.size(); ++v, ++o) {
            const Eigen::Vector3d c = shard.sums[v] / shard.counts[v];
            for (int k = 0; k < 3; ++k) out.positions[3 * o + k] = static_cast<float>(c[k]);
            if (normals) {
                const Eigen::Vector3d nn = shard.normal_sums[v].norm() > 0 ? shard.normal_sums[v].normalized() : Eigen::Vector3d::UnitZ();
                for (int k = 0; k < 3; ++k) out.normals[3 * o + k] = static_cast<float>(nn[k]);
            }
            if (colours)
                for (int k = 0; k < 3; ++k)
                    out.colors[3 * o + k] = static_cast<std::uint8_t>(shard.colour_sums[v][k] / shard.counts[v] + 0.5);
        }
    return out;
}

void estimateNormals(PointCloud& cloud, float radius_m, const Eigen::Vector3f& viewpoint) {
    if (!(radius_m > 0)) throw ParameterError("normal radius must be a positive number of metres");
    const ann::RadiusGrid grid(cloud.positions, radius_m);
    cloud.normals.resize(3 * cloud.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cloud.size(), 512), [&](const auto& range) {
        for (std::size_t i = range.begin(); i < range.end(); ++i) {
            Eigen::Vector3d sum = Eigen::Vector3d::Zero();
            Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
            std::size_t count = 0;
            grid.forEachNeighbour(&cloud.positions[3 * i], [&](std::uint32_t j, float) {
                const Eigen::Vector3d p = cloud.position(j).cast<double>();
                sum += p;
                outer += p * p.transpose();
                ++count;
            });
            Eigen::Vector3f n = Eigen::Vector3f::UnitZ();
            if (count >= 3) {
                const Eigen::Vector3d mean = sum / static_cast<double>(count);
                const Eigen::Matrix3d covariance = outer / static_cast<double>(count) - mean * mean.transpose();
                const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
                n = eigen.eigenvectors().col(0).cast<float>();
                if (n.dot(viewpoint - cloud.position(i)) < 0) n = -n;  // face the viewpoint, as PCL does
            }
            for (int k = 0; k < 3; ++k) cloud.normals[3 * i + k] = n[k];
        }
    });
}

namespace {

constexpr int kBins = 11;

// atan2 to 2e-4 rad, 0.01° (a polynomial on [0, 1] after range reduction): the FPFH bins are
// 0.57 rad wide, and libm's atan2f was a fifth of the feature time (perf, synthetic room).
float fastAtan2(float y, float x) {
    const float ax = std::abs(x), ay = std::abs(y);
    const float hi = std::max(ax, ay);
    if (hi == 0.0f) return 0.0f;
    const float a = std::min(ax, ay) / hi, s = a * a;
    float r = ((-0.0464964749f * s + 0.15931422f) * s - 0.327622764f) * s * a + a;
    if (ay > ax) r = static_cast<float>(M_PI_2) - r;
    if (x < 0.0f) r = static_cast<float>(M_PI) - r;
    return y < 0.0f ? -r : r;
}

// PCL's computePairFeatures: the Darboux-frame angles between two oriented points.
bool pairFeatures(const Eigen::Vector3f& p1, const Eigen::Vector3f& n1, const Eigen::Vector3f& p2, const Eigen::Vector3f& n2,
                  float& f1, float& f2, float& f3) {
    Eigen::Vector3f d = p2 - p1;
    const float length = d.norm();
    if (length == 0.0f) return false;
    Eigen::Vector3f a = n1, b = n2;
    const float angle1 = n1.dot(d) / length, angle2 = n2.dot(d) / length;
    if (std::abs(angle1) < std::abs(angle2)) {  // acos(|a1|) > acos(|a2|): acos decreases
        a = n2;
        b = n1;
        d = -d;
        f3 = -angle2;
    } else {
        f3 = angle1;
    }
    Eigen::Vector3f v = d.cross(a);
    const float v_norm = v.norm();
    if (v_norm == 0.0f) return false;
    v /= v_norm;
    const Eigen::Vector3f w = a.cross(v);
    f2 = v.dot(b);
    f1 = fastAtan2(w.dot(b), a.dot(b));
    return true;
}

int bin(float value, float lo, float hi) {
    const int b = static_cast<int>(std::floor(kBins * (value - lo) / (hi - lo)));
    return std::clamp(b, 0, kBins - 1);
}

}  // namespace

std::vector<Fpfh> computeFpfh(const PointCloud& cloud, float radius_m) {
    if (!cloud.hasNormals()) throw ParameterError("FPFH needs normals: estimate them first");
    if (!(radius_m > 0)) throw ParameterError("FPFH radius must be a positive number of metres");
    const std::size_t n = cloud.size();
    const ann::RadiusGrid grid(cloud.positions, radius_m);
    // Simplified point feature histograms, then each point's weighted sum over its neighbours.
    // The pair features of i and j are the same seen from either end (the Darboux frame is built
    // on whichever normal is more parallel to the line, and f3 changes sign with the direction as
    // the swap does), so each unordered pair is computed once, from its lower index, and counted
    // in both histograms: per-thread raw counts, summed and scaled to 100 / neighbours afterwards.
    // The neighbours are searched again in the second pass rather than stored: a grid query is
    // cheap next to the pair features, and lists of hundreds of neighbours per point are not.
    struct Counts {
        std::vector<std::array<std::uint32_t, 33>> bins;
        std::vector<std::uint32_t> neighbours;
    };
    tbb::enumerable_thread_specific<Counts> per_thread([n] {
        return Counts{std::vector<std::array<std::uint32_t, 33>>(n, std::array<std::uint32_t, 33>{}), std::vector<std::uint32_t>(n, 0)};
    });
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const auto& range) {
        Counts& local = per_thread.local();
        for (std::size_t i = range.begin(); i < range.end(); ++i) {
            const Eigen::Vector3f p = cloud.position(i), np = cloud.normal(i);
            grid.forEachNeighbour(&cloud.positions[3 * i], [&](std::uint32_t j, float) {
                if (j <= i) return;
                ++local.neighbours[i];
                ++local.neighbours[j];
                float f1, f2, f3;
                if (!pairFeatures(p, np, cloud.position(j), cloud.normal(j), f1, f2, f3)) return;
                const std::size_t b1 = static_cast<std::size_t>(bin(f1, -static_cast<float>(M_PI), static_cast<float>(M_PI)));
                const std::size_t b2 = static_cast<std::size_t>(kBins + bin(f2, -1.0f, 1.0f));
                const std::size_t b3 = static_cast<std::size_t>(2 * kBins + bin(f3, -1.0f, 1.0f));
                for (auto* h : {&local.bins[i], &local.bins[j]}) ++(*h)[b1], ++(*h)[b2], ++(*h)[b3];
            });
        }
    });
    std::vector<Fpfh> spfh(n);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1024), [&](const auto& range) {
        for (std::size_t i = range.begin(); i < range.end(); ++i) {
            std::array<std::uint32_t, 33> bins{};
            std::uint32_t neighbours = 0;
            for (const Counts& c : per_thread) {
                for (std::size_t b = 0; b < 33; ++b) bins[b] += c.bins[i][b];
                neighbours += c.neighbours[i];
            }
            const float increment = neighbours ? 100.0f / static_cast<float>(neighbours) : 0.0f;
            for (std::size_t b = 0; b < 33; ++b) spfh[i][b] = static_cast<float>(bins[b]) * increment;
        }
    });
    std::vector<Fpfh> out(n);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const auto& range) {
        for (std::size_t i = range.begin(); i < range.end(); ++i) {
            Fpfh& h = out[i];
            h.fill(0.0f);
            // Neighbours weighted by 1 / d², each of the three sub-histograms normalised to 100.
            float sums[3] = {0, 0, 0};
            grid.forEachNeighbour(&cloud.positions[3 * i], [&](std::uint32_t j, float d2) {
                if (j == i || d2 <= 0.0f) return;
                const float weight = 1.0f / d2;
                for (std::size_t b = 0; b < 33; ++b) h[b] += weight * spfh[j][b];
            });
            for (int s = 0; s < 3; ++s)
                for (int b = 0; b < kBins; ++b) sums[s] += h[static_cast<std::size_t>(s * kBins + b)];
            for (int s = 0; s < 3; ++s) {
                const float scale = sums[s] > 0 ? 100.0f / sums[s] : 0.0f;
                for (int b = 0; b < kBins; ++b) {
                    float& v = h[static_cast<std::size_t>(s * kBins + b)];
                    v *= scale;
                }
            }
        }
    });
    return out;
}

}  // namespace mrc::registration
