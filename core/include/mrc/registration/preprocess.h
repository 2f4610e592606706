// Point preprocessing for registration: voxel downsampling, normals and FPFH descriptors.
#pragma once

#include "mrc/model/point_cloud.h"

#include <array>
#include <span>
#include <cstdint>
#include <vector>

namespace mrc::registration {

// Centroid of the points in each cubic voxel of `voxel_m` (hash grid, O(N)), in Morton (Z-curve)
// order of the voxels, so that points near in space are near in memory. Normals and colours are
// averaged too when present.
PointCloud voxelDownsample(const PointCloud& cloud, float voxel_m);

// PCA normals from the neighbours within `radius_m` (at least 3 needed; else the normal is +z and
// flagged with a curvature of 1). Oriented towards `viewpoint`. Multi-threaded.
void estimateNormals(PointCloud& cloud, float radius_m, const Eigen::Vector3f& viewpoint = Eigen::Vector3f::Zero());

// The unit normal of the plane through the points `neighbours` (indices into `cloud`), by PCA:
// the covariance's smallest eigenvector (closed-form solver). Zero where they form no plane (fewer
// than 3, or on a line, or in one spot).
Eigen::Vector3d planeNormal(const PointCloud& cloud, std::span<const int> neighbours);

// PCA normals from the k nearest neighbours, for any point spacing (the fine stage's point-to-plane
// ICP, the verdict's constraint check). Unoriented. A point whose neighbours form no plane (a line,
// one spot) gets a zero normal, so that it holds nothing. Multi-threaded.
void estimateNormalsKnn(PointCloud& cloud, int k);

// Fast Point Feature Histograms (Rusu et al. 2009): 33 bins (11 per angle), from neighbours within
// `radius_m`; needs normals. Multi-threaded.
using Fpfh = std::array<float, 33>;
std::vector<Fpfh> computeFpfh(const PointCloud& cloud, float radius_m);

}  // namespace mrc::registration
