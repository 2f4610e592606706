// Scale-aware parameters. The paper's lengths (a 0.1 m feature voxel, 0.4 / 0.8 m normal and FPFH
// radii, a 0.1 m noise bound, ...) are right for a room a Quest 3 scanned, and wrong for a 15 cm
// object, a 3 m RGB-D fragment or a 100 m LiDAR sweep. `auto` measures both clouds and multiplies
// the preset's lengths by powers of two, so a room keeps the paper's values exactly and the
// proportions the paper tuned are kept wherever the data allow.
//
// Two needs set the factors:
//  - the scene's size: the clouds' thickness (their extent along their least-spread principal
//    axis: a room's height, a street's building height, an object's depth) over the paper's 2.7 m
//    sets the downsampling voxels (the feature voxel and the fine stage's);
//  - the points' spacing: a radius must hold neighbours and a distance must span the gaps, so the
//    radii, noise bounds, distances and density cells are at least the paper's multiples of a
//    voxel of `min_voxel_spacings` times the sparser cloud's median nearest-neighbour distance.
//    For a dense scan this is below the size need and changes nothing; for sparse points (PCL's
//    office keypoints, 0.3 m apart) the voxel stays small (downsampling would merge them) while
//    the radii grow to reach their neighbours.
// Both are measured on the clouds as given, before the filters: the filters' own lengths (the
// density cell) depend on the scale, and the statistics used (percentile extents, median spacing)
// are ones that floaters and outliers cannot move.
#pragma once

#include "mrc/util/large_array.h"
#include "mrc/util/message.h"

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace mrc::registration {

struct PipelineParams;

// What one cloud's size and density are.
struct CloudScale {
    std::size_t points = 0;
    // Median distance from a point to its nearest other point. Exact for clouds up to
    // `exact_limit` points; for larger ones measured in random patches at full density.
    double spacing_m = 0.0;
    // The 2nd-98th percentile extents along the principal axes, largest first. thickness = z().
    Eigen::Vector3d extents_m = Eigen::Vector3d::Zero();
    // Median RMS distance of a point's nearest neighbours from their plane: the surface noise.
    double noise_m = 0.0;
    double thicknessMetres() const { return extents_m.z(); }
};

struct CloudScaleParams {
    // Sizes keep the measurement near 10 ms for a 1.5 M-point scan and a million splats (the auto
    // step must cost under 5 % of a registration, 0.35 s on that room); the factors it feeds are powers of two, so a few per cent of
    // error in the spacing cannot change them but at a boundary.
    std::size_t exact_limit = 16384;     // up to this many points the spacing is measured exactly
    std::size_t spacing_queries = 512;   // points whose nearest neighbour is looked up
    std::size_t extent_samples = 4096;   // points the principal axes and percentiles come from
    std::size_t guess_subset = 4096;     // big clouds: a first guess of the spacing from this many ...
    std::size_t patches = 24;            // ... sizes patches measured at full density ...
    double patch_spacings = 8.0;         // ... blocks of 3 x 3 x 3 cubes this many guessed spacings wide
    int plane_neighbours = 10;           // the noise is the RMS off the plane of this many nearest
    std::uint64_t seed = 1;
};
CloudScale measureCloudScale(const FloatArray& xyz, const CloudScaleParams& params = {});

// The scale policy, part of PipelineParams. "auto" (the default), "fast" and "robust" scale;
// "paper-realworld" and "paper-replica" keep the paper's values as written.
struct ScaleParams {
    bool automatic = true;  // measure the clouds and scale every length (see file comment)
    // Parameter names (as in pipeline_parameters.h, e.g. "features.fpfh_radius_m", and
    // "fine.method" for the fine estimator, which auto may change for sparse points) the user set:
    // they keep their value whatever the factor. Pinning "features.voxel_m" fixes the factor to
    // voxel / the preset's voxel (what `--voxel V` does) without measuring anything, in any preset.
    std::vector<std::string> pinned;
    double preset_voxel_m = 0.1;         // the feature voxel the preset's other lengths go with (paper: 0.1 m)
    double reference_thickness_m = 2.7;  // a room of this height gets factor 1 (paper: rooms 2.5-3 m high)
    double min_voxel_spacings = 2.0;     // the feature voxel holds at least this many spacings of the sparser cloud
    // Fitness is counted at least this many times the two clouds' combined noise (auto only; the
    // scaled fitness distance when that is larger, as it is for the paper's scans: 50 mm against
    // 2.5 × 4 mm on the sample room).
    double fitness_noise_multiple = 2.5;
    double min_factor = 1.0 / 64, max_factor = 64;  // 1.6 mm to 6.4 m voxels (the parameters' own ranges)
};

// What auto decided, for the result document and the summaries.
struct ScaleChoice {
    std::string mode = "fixed";  // "auto" (measured), "voxel" (factor from a pinned voxel), "fixed" (as given)
    bool measured = false;
    CloudScale source, target;
    double voxel_factor = 1.0;   // the downsampling voxels (features.voxel_m, fine_voxel_m) × this
    double factor = 1.0;         // every other unpinned length of the preset × this (>= voxel_factor)
    double voxel_m = 0.0;        // the feature voxel used
    std::string bound_by;        // "thickness" or "spacing": which need set `factor`
    double noise_fitness_distance_m = 0.0;  // fitness_noise_multiple × the combined noise
    Message explanation;         // "auto: median spacing 4.8 mm / 6.1 mm, ... → voxel 0.1 m (as the paper's), ..." (context "Scale")
};

// The factors for two measured clouds, each 2^round(log2(need)) clamped: voxel_factor from the
// thickness, factor from the larger of thickness and spacing. Sets choice.voxel_factor, .factor
// and .bound_by.
void chooseFactors(const CloudScale& source, const CloudScale& target, const PipelineParams& params, ScaleChoice& choice);

// The names of the lengths that scale: the downsampling voxels, and the others (radii, noise
// bounds, fine-stage distances and VGICP voxel, density cells, fitness distance; the crop radius
// only grows, see scaleLengths).
const std::vector<std::string>& downsamplingVoxelNames();
const std::vector<std::string>& scaledLengthNames();

// `params` with every unpinned downsampling voxel × voxel_factor and other length × factor.
PipelineParams scaleLengths(const PipelineParams& params, double voxel_factor, double factor);

// Resolves the policy of `params` for these clouds: the parameters to run with, and what was chosen.
// `source_is_splats`: the radius crop is for a splat reconstruction's far background and floaters
// (the paper's); under auto, a point cloud or mesh source (a scan, a fragment, a LiDAR sweep, whose
// frame's origin need not lie in it) is taken whole unless the crop radius is pinned.
PipelineParams resolveScale(const PipelineParams& params, const FloatArray& source_xyz, const FloatArray& target_xyz,
                            ScaleChoice& choice, bool source_is_splats = true);

}  // namespace mrc::registration
