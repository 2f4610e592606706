// Downsampling, normals and FPFH. Normals and FPFH follow PCL's definitions (NormalEstimation,
// FPFHEstimation: the same pair features, 11 bins per angle, the same 1/d² weighting), checked
// against PCL in tests/unit/test_features.cpp, but search neighbours on a voxel grid and run
// in parallel: about 10x faster than PCL's OpenMP versions on the sample room.
#include "mrc/registration/preprocess.h"

#include "mrc/ann/kdtree.h"
#include "mrc/ann/radius_grid.h"
#include "mrc/util/error.h"
#include "mrc/util/voxel_grid.h"

#include <Eigen/Eigenvalues>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <array>
#include <cmath>
#include <cstring>

namespace mrc::registration {

PointCloud voxelDownsample(const PointCloud& cloud, float voxel_m) {
    if (!(voxel_m > 0) || !std::isfinite(voxel_m)) throw ParameterError("voxel size must be a positive number of metres");
    const float inverse = 1.0f / voxel_m;
    const std::size_t n = cloud.size();
    const bool normals = cloud.hasNormals(), colours = cloud.hasColors();
    LargeArray<std::uint64_t> keys = uninitialisedArray<std::uint64_t>(n);  // 20 MB for 2.5 M points: zero-filling cost 5-10 ms
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 16384), [&](const auto& range) {
        for (std::size_t i = range.begin(); i < range.end(); ++i) keys[i] = voxelKey(voxelOf(cloud.position(i), inverse));
    });
    // The voxels are split into a fixed number of shards by key, each accumulated by one task in
    // one pass; a fixed count (not the core count) keeps the output order the same everywhere.
    constexpr std::size_t kShards = 4;
    struct Shard {
        std::vector<Eigen::Vector3d> sums, normal_sums, colour_sums;
        std::vector<std::uint32_t> counts;
        std::vector<std::uint64_t> keys;
    };
    std::array<Shard, kShards> shards;
    auto shardOf = [](std::uint64_t key) { return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 62); };
    tbb::parallel_for(std::size_t(0), kShards, [&](std::size_t s) {
        Shard& shard = shards[s];
        VoxelTable table(n / (256 * kShards) + 16);  // grows when needed; small enough for the cache
        // A block's points of this shard are picked without branches first: testing the shard
        // point by point mispredicts on about every fourth point (the downsampling of 2.5 M points
        // spent a quarter of its time there).
        constexpr std::size_t kBlock = 1024;
        std::array<std::uint32_t, kBlock> mine;
        for (std::size_t block = 0; block < n; block += kBlock) {
            const std::size_t end = std::min(n, block + kBlock);
            std::size_t count = 0;
            for (std::size_t i = block; i < end; ++i) {
                mine[count] = static_cast<std::uint32_t>(i - block);
                count += shardOf(keys[i]) == s;
            }
            for (std::size_t m = 0; m < count; ++m) {
                const std::size_t i = block + mine[m];
                const std::uint32_t v = table.insert(keys[i]);
                if (v == shard.counts.size()) {
                    shard.counts.push_back(0);
                    shard.keys.push_back(keys[i]);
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
        }
    });
    // Out in Morton order of the voxels, so that points near in space are near in memory: the
    // neighbour searches of normals, FPFH and the fine stage's covariances then hit the cache
    // (the fine stage's covariances of 65 k splat centres: 0.14 s in hash order, 0.10 s in Morton order).
    struct Entry {
        std::uint64_t morton;
        std::uint32_t shard, voxel;
    };
    std::vector<Entry> entries;
    for (std::uint32_t sh = 0; sh < kShards; ++sh)
        for (std::uint32_t v = 0; v < shards[sh].counts.size(); ++v) entries.push_back({mortonOfVoxelKey(shards[sh].keys[v]), sh, v});
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.morton < b.morton; });
    const std::size_t voxels = entries.size();
    PointCloud out;
    out.positions.resize(3 * voxels);
    if (normals) out.normals.resize(3 * voxels);
    if (colours) out.colors.resize(3 * voxels);
    for (std::size_t o = 0; o < voxels; ++o) {
        const Shard& shard = shards[entries[o].shard];
        const std::size_t v = entries[o].voxel;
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

Eigen::Vector3d planeNormal(const PointCloud& cloud, std::span<const int> neighbours) {
    if (neighbours.size() < 3) return Eigen::Vector3d::Zero();
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int j : neighbours) mean += cloud.position(static_cast<std::size_t>(j)).cast<double>();
    mean /= static_cast<double>(neighbours.size());
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (int j : neighbours) {
        const Eigen::Vector3d e = cloud.position(static_cast<std::size_t>(j)).cast<double>() - mean;
        covariance += e * e.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
    eigen.computeDirect(covariance);  // closed form: a third of the iterative solver's time
    // Eigenvalues ascend; the middle one near zero means the neighbours lie on a line.
    if (!(eigen.eigenvalues()[1] > 1e-3 * eigen.eigenvalues()[2])) return Eigen::Vector3d::Zero();
    return eigen.eigenvectors().col(0);
}

void estimateNormalsKnn(PointCloud& cloud, int k) {
    if (k < 3) throw ParameterError("normals need at least 3 neighbours, not " + std::to_string(k));
    cloud.normals.resize(3 * cloud.size());
    if (cloud.empty()) return;
    const ann::KdTree3 tree(cloud.positions);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cloud.size(), 1024), [&](const auto& range) {
        std::vector<int> nn;
        std::vector<float> d2;
        for (std::size_t i = range.begin(); i < range.end(); ++i) {
            tree.knn(&cloud.positions[3 * i], k, nn, d2);
            const Eigen::Vector3f n = planeNormal(cloud, nn).cast<float>();
            for (int c = 0; c < 3; ++c) cloud.normals[3 * i + c] = n[c];
        }
    });
}

namespace {

constexpr int kBins = 11;

// The three FPFH bins of point p against a batch of neighbours: PCL's computePairFeatures (the
// Darboux-frame angles between two oriented points, the frame built on the normal more parallel
// to the line) and its 11 bins per angle, over structure-of-arrays input and without branches
// (selects for the swap, a polynomial atan2), so that the loop vectorises. bins[k] packs
// b1 | b2 << 8 | b3 << 16, or is ~0u for a degenerate pair (coincident points, or a line
// parallel to the normal), which PCL skips too.
struct NeighbourBatch {
    std::vector<float> x, y, z, nx, ny, nz;
    std::vector<std::uint32_t> index, bins;
    std::size_t size = 0;
    void clear() { size = 0; }
    void push(std::uint32_t j, const float* p, const float* n) {
        if (size == index.size()) {
            const std::size_t grown = std::max<std::size_t>(64, 2 * size);
            for (auto* v : {&x, &y, &z, &nx, &ny, &nz}) v->resize(grown);
            index.resize(grown);
            bins.resize(grown);
        }
        x[size] = p[0], y[size] = p[1], z[size] = p[2];
        nx[size] = n[0], ny[size] = n[1], nz[size] = n[2];
        index[size++] = j;
    }
};

void pairBins(const float* p1, const float* n1, NeighbourBatch& batch) {
    const float px = p1[0], py = p1[1], pz = p1[2], ax1 = n1[0], ay1 = n1[1], az1 = n1[2];
    const float* __restrict x = batch.x.data();
    const float* __restrict y = batch.y.data();
    const float* __restrict z = batch.z.data();
    const float* __restrict nx = batch.nx.data();
    const float* __restrict ny = batch.ny.data();
    const float* __restrict nz = batch.nz.data();
    std::uint32_t* __restrict out = batch.bins.data();
    const float pi = static_cast<float>(M_PI), half_pi = static_cast<float>(M_PI_2);
    for (std::size_t k = 0; k < batch.size; ++k) {
        float dx = x[k] - px, dy = y[k] - py, dz = z[k] - pz;
        const float length2 = dx * dx + dy * dy + dz * dz;
        const float inverse_length = 1.0f / std::sqrt(std::max(length2, 1e-30f));
        const float angle1 = (ax1 * dx + ay1 * dy + az1 * dz) * inverse_length;
        const float angle2 = (nx[k] * dx + ny[k] * dy + nz[k] * dz) * inverse_length;
        const bool swap = std::abs(angle1) < std::abs(angle2);
        const float ax = swap ? nx[k] : ax1, ay = swap ? ny[k] : ay1, az = swap ? nz[k] : az1;
        const float bx = swap ? ax1 : nx[k], by = swap ? ay1 : ny[k], bz = swap ? az1 : nz[k];
        const float sign = swap ? -1.0f : 1.0f;
        dx *= sign, dy *= sign, dz *= sign;
        const float f3 = swap ? -angle2 : angle1;
        float vx = dy * az - dz * ay, vy = dz * ax - dx * az, vz = dx * ay - dy * ax;  // d × a
        const float v_norm2 = vx * vx + vy * vy + vz * vz;
        const float inverse_v = 1.0f / std::sqrt(std::max(v_norm2, 1e-30f));
        vx *= inverse_v, vy *= inverse_v, vz *= inverse_v;
        const float wx = ay * vz - az * vy, wy = az * vx - ax * vz, wz = ax * vy - ay * vx;  // a × v
        const float f2 = vx * bx + vy * by + vz * bz;
        // f1 = atan2(w·b, a·b) to 2e-4 rad (0.01°) by a polynomial after range reduction: the
        // bins are 0.57 rad wide, and libm's atan2f was a fifth of the feature time.
        const float ty = wx * bx + wy * by + wz * bz, tx = ax * bx + ay * by + az * bz;
        const float abs_x = std::abs(tx), abs_y = std::abs(ty);
        const float hi = std::max(std::max(abs_x, abs_y), 1e-30f);
        const float a = std::min(abs_x, abs_y) / hi, s2 = a * a;
        float r = ((-0.0464964749f * s2 + 0.15931422f) * s2 - 0.327622764f) * s2 * a + a;
        r = abs_y > abs_x ? half_pi - r : r;
        r = tx < 0.0f ? pi - r : r;
        const float f1 = ty < 0.0f ? -r : r;
        // Bins as bin(): 11 per range, clamped; truncation equals floor for the values >= lo
        // and the clamp catches the rest.
        auto binOf = [](float unit) {  // unit: the value mapped to [0, 1]
            return std::min(std::max(static_cast<int>(static_cast<float>(kBins) * unit), 0), kBins - 1);
        };
        const int b1 = binOf((f1 + pi) * (0.5f / pi)), b2 = binOf((f2 + 1.0f) * 0.5f), b3 = binOf((f3 + 1.0f) * 0.5f);
        const bool valid = length2 > 0.0f && v_norm2 > 0.0f;
        out[k] = valid ? static_cast<std::uint32_t>(b1 | (kBins + b2) << 8 | (2 * kBins + b3) << 16) : ~0u;
    }
}

}  // namespace

std::vector<Fpfh> computeFpfh(const PointCloud& input, float radius_m) {
    if (!input.hasNormals()) throw ParameterError("FPFH needs normals: estimate them first");
    if (!(radius_m > 0)) throw ParameterError("FPFH radius must be a positive number of metres");
    const std::size_t n = input.size();
    // Work on a copy in grid order: a point's neighbours then lie close together in memory (a
    // cloud in scan or file order scatters them; voxelDownsample's Morton order is close to this
    // already). Mapped back at the end.
    const std::vector<std::uint32_t> order = ann::RadiusGrid(input.positions, radius_m).order();
    PointCloud cloud;
    cloud.positions.resize(3 * n);
    cloud.normals.resize(3 * n);
    for (std::size_t k = 0; k < n; ++k) {
        std::memcpy(&cloud.positions[3 * k], &input.positions[3 * std::size_t(order[k])], 12);
        std::memcpy(&cloud.normals[3 * k], &input.normals[3 * std::size_t(order[k])], 12);
    }
    const ann::RadiusGrid grid(cloud.positions, radius_m);
    // Simplified point feature histograms, then each point's weighted sum over its neighbours.
    // The pair features of i and j are the same seen from either end (the Darboux frame is built
    // on whichever normal is more parallel to the line, and f3 changes sign with the direction as
    // the swap does), so each unordered pair is computed once (forEachLaterNeighbour) and counted
    // in both histograms: per-thread raw counts, summed and scaled to 100 / neighbours afterwards.
    // The neighbours are searched again in the second pass rather than stored: a grid query is
    // cheap next to the pair features, and lists of hundreds of neighbours per point are not.
    // (The pair features run over each point's batch of later neighbours at once: 0.12 → 0.07 s
    // for the room's two clouds once the loop vectorised.)
    struct Counts {
        std::vector<std::array<std::uint32_t, 33>> bins;
        std::vector<std::uint32_t> neighbours;
    };
    tbb::enumerable_thread_specific<Counts> per_thread([n] {
        return Counts{std::vector<std::array<std::uint32_t, 33>>(n, std::array<std::uint32_t, 33>{}), std::vector<std::uint32_t>(n, 0)};
    });
    tbb::enumerable_thread_specific<NeighbourBatch> batches;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const auto& range) {
        Counts& local = per_thread.local();
        NeighbourBatch& batch = batches.local();
        for (std::size_t i = range.begin(); i < range.end(); ++i) {
            batch.clear();
            grid.forEachLaterNeighbour(static_cast<std::uint32_t>(i), [&](std::uint32_t j, float) {
                batch.push(j, &cloud.positions[3 * std::size_t(j)], &cloud.normals[3 * std::size_t(j)]);
            });
            pairBins(&cloud.positions[3 * i], &cloud.normals[3 * i], batch);
            local.neighbours[i] += static_cast<std::uint32_t>(batch.size);
            for (std::size_t k = 0; k < batch.size; ++k) {
                const std::uint32_t j = batch.index[k], packed = batch.bins[k];
                ++local.neighbours[j];
                if (packed == ~0u) continue;
                for (auto* h : {&local.bins[i], &local.bins[j]})
                    ++(*h)[packed & 0xff], ++(*h)[(packed >> 8) & 0xff], ++(*h)[packed >> 16];
            }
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
    // Second pass, each pair once again: i gains w·spfh[j] and j gains w·spfh[i], w = 1 / d².
    // What j gains goes to the accumulator of i's chunk; chunks are fixed ranges, each run by one
    // task and summed in chunk order, so the sums do not depend on the thread count or timing.
    constexpr std::size_t kChunks = 4;
    const std::size_t chunk_size = (n + kChunks - 1) / kChunks;
    std::vector<std::vector<Fpfh>> gained(kChunks);
    tbb::parallel_for(std::size_t(0), kChunks, [&](std::size_t c) {
        std::vector<Fpfh>& to = gained[c];
        to.assign(n, Fpfh{});
        for (std::size_t i = c * chunk_size; i < std::min(n, (c + 1) * chunk_size); ++i) {
            Fpfh& own = to[i];
            const Fpfh& mine = spfh[i];
            grid.forEachLaterNeighbour(static_cast<std::uint32_t>(i), [&](std::uint32_t j, float d2) {
                if (d2 <= 0.0f) return;
                const float weight = 1.0f / d2;
                const Fpfh& theirs = spfh[j];
                Fpfh& their = to[j];
                for (std::size_t b = 0; b < 33; ++b) {
                    own[b] += weight * theirs[b];
                    their[b] += weight * mine[b];
                }
            });
        }
    }, tbb::simple_partitioner());
    std::vector<Fpfh> out(n);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const auto& range) {
        for (std::size_t i = range.begin(); i < range.end(); ++i) {
            Fpfh h = gained[0][i];
            for (std::size_t c = 1; c < kChunks; ++c)
                for (std::size_t b = 0; b < 33; ++b) h[b] += gained[c][i][b];
            // Each of the three sub-histograms normalised to 100.
            for (int sub = 0; sub < 3; ++sub) {
                float sum = 0.0f;
                for (int b = 0; b < kBins; ++b) sum += h[static_cast<std::size_t>(sub * kBins + b)];
                const float scale = sum > 0 ? 100.0f / sum : 0.0f;
                for (int b = 0; b < kBins; ++b) h[static_cast<std::size_t>(sub * kBins + b)] *= scale;
            }
            out[order[i]] = h;
        }
    });
    return out;
}

}  // namespace mrc::registration
