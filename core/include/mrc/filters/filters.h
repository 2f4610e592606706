// Source and target filters of the MR-Compare pipeline. Each takes the indices that survived the
// previous filter (empty span = all points) and returns the indices it keeps, in order, with
// statistics. O(N) and multi-threaded where the work is large.
#pragma once

#include "mrc/model/gaussian_cloud.h"
#include "mrc/model/point_cloud.h"
#include "mrc/model/triangle_mesh.h"
#include "mrc/util/large_array.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace mrc::filters {

// Large arrays (huge pages): these run to millions of entries.
using Indices = LargeArray<std::uint32_t>;

struct FilterStats {
    std::string name;
    std::size_t input = 0;
    std::size_t kept = 0;
    double milliseconds = 0.0;
    double keptShare() const { return input ? static_cast<double>(kept) / static_cast<double>(input) : 0.0; }
};

// Every index 0..n-1.
Indices allIndices(std::size_t n);

// Points within `radius_m` of `centre` (the paper's radius crop: default 10 m about the model's
// origin).
Indices sphereCrop(const FloatArray& xyz, std::span<const std::uint32_t> input, const Eigen::Vector3f& centre,
                   float radius_m, FilterStats* stats = nullptr);
// Points inside an axis-aligned box (a region of interest).
Indices boxCrop(const FloatArray& xyz, std::span<const std::uint32_t> input, const Eigen::AlignedBox3f& box,
                FilterStats* stats = nullptr);

// Voxel-hash density filter: keeps a point when its cubic cell of `spacing_m` holds at least
// `min_points` of the input points (paper: 0.2 m, 3). Removes isolated floaters from splat
// sources and transient returns from headset scans.
Indices voxelDensity(const FloatArray& xyz, std::span<const std::uint32_t> input, float spacing_m, int min_points,
                     FilterStats* stats = nullptr);

// Splats at least this opaque.
Indices opacityAtLeast(const GaussianCloud& cloud, std::span<const std::uint32_t> input, float min_alpha,
                       FilterStats* stats = nullptr);

// Statistical outlier removal: drops points whose mean distance to their k nearest neighbours is
// more than `std_ratio` standard deviations above the mean of those distances.
Indices statisticalOutliers(const FloatArray& xyz, std::span<const std::uint32_t> input, int k, float std_ratio,
                            FilterStats* stats = nullptr);

// The anisotropy filter keeps splats with ρ = min σ / max σ <= τ (flat splats lie on surfaces).
// ρ is computed and sorted once, so a new τ (the studio's live slider) is a binary search plus
// writing the kept set: well under 16 ms for 1 M splats.
class AnisotropyIndex {
public:
    AnisotropyIndex(const GaussianCloud& cloud, std::span<const std::uint32_t> input);

    // The paper's default τ: the median ρ of the indexed splats (0 when empty).
    float medianRho() const;
    // How many splats have ρ <= tau.
    std::size_t countKept(float tau) const;
    // Indices with ρ <= tau, in increasing index order. Throws ParameterError unless tau is in [1e-7, 1].
    Indices kept(float tau, FilterStats* stats = nullptr) const;
    // A mask over all splats of the cloud (1 = kept), for viewers that hide or dim the rest.
    void keptMask(float tau, std::vector<std::uint8_t>& mask) const;

    std::size_t size() const { return sorted_rho_.size(); }
    const std::vector<float>& sortedRho() const { return sorted_rho_; }

private:
    std::size_t cloud_size_ = 0;
    std::vector<float> sorted_rho_;              // ascending
    std::vector<std::uint32_t> sorted_indices_;  // splat index of each sorted ρ
};

// One-shot anisotropy filter (no sorted index): keeps ρ <= tau, or ρ <= the median ρ of the input
// when tau < 0; O(N). `tau_used` receives the threshold applied.
Indices anisotropyAtMost(const GaussianCloud& cloud, std::span<const std::uint32_t> input, float tau, float* tau_used = nullptr,
                         FilterStats* stats = nullptr);

// Validated τ: "auto" is represented by a negative value.
void checkTau(float tau);

// Points to register from a reconstruction: Gaussian centres, or mesh vertices.
PointCloud gaussianCentres(const GaussianCloud& cloud, std::span<const std::uint32_t> indices);
PointCloud meshVertices(const TriangleMesh& mesh);
// Area-weighted random points on the mesh surface (photogrammetry vertex density is uneven);
// deterministic for a seed.
PointCloud sampleMeshSurface(const TriangleMesh& mesh, std::size_t count, std::uint64_t seed = 1);

}  // namespace mrc::filters
