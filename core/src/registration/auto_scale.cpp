#include "mrc/registration/auto_scale.h"

#include "mrc/ann/kdtree.h"
#include "mrc/registration/pipeline.h"
#include "mrc/registration/pipeline_parameters.h"
#include "mrc/util/random.h"
#include "mrc/util/voxel_grid.h"

#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>

namespace mrc::registration {
namespace {

// `count` distinct indices spread over [0, n): one uniformly within each of `count` equal strata,
// so a scan's line order cannot alias with the sampling and no index repeats (a repeat would read
// as a zero spacing).
std::vector<std::uint32_t> stratifiedSample(std::size_t n, std::size_t count, Random& random) {
    std::vector<std::uint32_t> out;
    if (count >= n) {
        out.resize(n);
        for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<std::uint32_t>(i);
        return out;
    }
    out.reserve(count);
    const double stride = static_cast<double>(n) / static_cast<double>(count);
    for (std::size_t k = 0; k < count; ++k) {
        const auto lo = static_cast<std::size_t>(std::floor(k * stride));
        const auto hi = std::max(lo + 1, static_cast<std::size_t>(std::floor((k + 1) * stride)));
        out.push_back(static_cast<std::uint32_t>(lo + random.below(hi - lo)));
    }
    return out;
}

double median(std::vector<double> values) {
    if (values.empty()) return 0.0;
    const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), middle, values.end());
    return *middle;
}

struct Local {
    double spacing_m = 0, noise_m = 0;
};

// Mean and covariance (normalised by the count) of the points `indices` of xyz.
template <typename Indices>
std::pair<Eigen::Vector3d, Eigen::Matrix3d> momentsOf(const FloatArray& xyz, const Indices& indices) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto i : indices) mean += Eigen::Vector3f(&xyz[3 * std::size_t(i)]).cast<double>();
    mean /= double(indices.size());
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (const auto i : indices) {
        const Eigen::Vector3d d = Eigen::Vector3f(&xyz[3 * std::size_t(i)]).cast<double>() - mean;
        covariance += d * d.transpose();
    }
    return {mean, covariance / double(indices.size())};
}

// RMS distance of the points `nn` from their best plane.
double planeResidual(const FloatArray& xyz, const std::vector<int>& nn) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(momentsOf(xyz, nn).second, Eigen::EigenvaluesOnly);
    return std::sqrt(std::max(0.0, solver.eigenvalues()[0]));
}

// Nearest-neighbour distances and plane residuals gathered over queries, then their medians.
class LocalSamples {
public:
    // The query's nearest other point (points at exactly its place, duplicates in a file, are
    // skipped) and the RMS of its k nearest from their plane.
    void add(const ann::KdTree3& tree, const FloatArray& xyz, const float* query, int k) {
        tree.knn(query, k, nn_, d2_);
        for (float d : d2_)
            if (d > 0.0f) {
                distances_.push_back(std::sqrt(static_cast<double>(d)));
                break;
            }
        if (nn_.size() >= 4) residuals_.push_back(planeResidual(xyz, nn_));
    }
    Local medians() { return {median(std::move(distances_)), median(std::move(residuals_))}; }

private:
    std::vector<double> distances_, residuals_;
    std::vector<int> nn_;
    std::vector<float> d2_;
};

// Within the points `subset` of xyz, for `queries` of them: the median distance to the nearest
// other point (points at exactly the same place, duplicates in a file, are skipped), and the
// median RMS distance of the `plane_neighbours` nearest from their own best plane (noise; on a
// subset, the surface's bending over the wider neighbourhood adds to it, which the median of
// mostly flat neighbourhoods keeps small).
Local medianLocalWithin(const FloatArray& xyz, const std::vector<std::uint32_t>& subset, std::size_t queries, Random& random,
                        int plane_neighbours) {
    if (subset.size() < 2) return {};
    const ann::KdTree3 tree(xyz, subset);
    LocalSamples samples;
    for (const std::uint32_t pick : stratifiedSample(subset.size(), queries, random))
        samples.add(tree, xyz, &xyz[3 * static_cast<std::size_t>(subset[pick])], plane_neighbours);
    return samples.medians();
}

// Exact spacing and noise of a big cloud at full density, in a few patches: blocks of 3 × 3 × 3
// cubes, each cube `patch_spacings` guessed spacings wide, about random points, gathered in one
// pass over the cloud. The points of each block's middle cube are looked up among all of the
// block's points: their nearest neighbours lie within it unless the guess was 8 times too small.
Local patchLocal(const FloatArray& xyz, double guess_m, const CloudScaleParams& params, Random& random) {
    const std::size_t n = xyz.size() / 3;
    if (!(guess_m > 0) || !std::isfinite(guess_m)) return {};
    const float cell = static_cast<float>(params.patch_spacings * guess_m), inverse = 1.0f / cell;
    const auto cubeOf = [&](const Eigen::Vector3f& p) { return voxelOf(p, inverse); };
    // Middle cubes at least 3 apart, so that no two blocks share a cube.
    std::vector<Eigen::Vector3i> middles;
    for (const std::uint32_t seed : stratifiedSample(n, params.patches, random)) {
        const Eigen::Vector3i c = cubeOf(Eigen::Vector3f(&xyz[3 * std::size_t(seed)]));
        if (std::all_of(middles.begin(), middles.end(), [&](const Eigen::Vector3i& m) { return (m - c).cwiseAbs().maxCoeff() >= 3; }))
            middles.push_back(c);
    }
    // One pass: each point in a block goes to that block's list. The pass is the measurement's
    // main cost (a million points), so the lookup is a small open-addressed table of cube keys.
    constexpr std::size_t kSlots = 4096;  // > 4 × 27 × patches: probes stay short
    const auto slotOf = [](std::uint64_t key) { return std::size_t((key * 0x9E3779B97F4A7C15ull) >> 52); };
    std::vector<std::uint64_t> keys;
    std::vector<std::int32_t> block_of, table(kSlots, -1);
    for (std::size_t b = 0; b < middles.size() && keys.size() + 27 <= kSlots / 4; ++b)
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const std::uint64_t key = voxelKey(middles[b] + Eigen::Vector3i(dx, dy, dz));
                    std::size_t slot = slotOf(key);
                    while (table[slot] >= 0) slot = (slot + 1) % kSlots;
                    table[slot] = static_cast<std::int32_t>(keys.size());
                    keys.push_back(key);
                    block_of.push_back(static_cast<std::int32_t>(b));
                }
    using Lists = std::vector<std::vector<std::uint32_t>>;
    tbb::combinable<Lists> local([&] { return Lists(middles.size()); });
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 65536), [&](const auto& range) {
        Lists& lists = local.local();
        for (std::size_t i = range.begin(); i < range.end(); ++i) {
            const std::uint64_t key = voxelKey(cubeOf(Eigen::Vector3f(&xyz[3 * i])));
            for (std::size_t slot = slotOf(key); table[slot] >= 0; slot = (slot + 1) % kSlots)
                if (keys[std::size_t(table[slot])] == key) {
                    lists[std::size_t(block_of[std::size_t(table[slot])])].push_back(static_cast<std::uint32_t>(i));
                    break;
                }
        }
    });
    Lists blocks(middles.size());
    local.combine_each([&](const Lists& lists) {
        for (std::size_t b = 0; b < lists.size(); ++b) blocks[b].insert(blocks[b].end(), lists[b].begin(), lists[b].end());
    });
    LocalSamples samples;
    const std::size_t per_block = std::max<std::size_t>(8, params.spacing_queries / std::max<std::size_t>(1, middles.size()));
    for (std::size_t b = 0; b < blocks.size(); ++b) {
        const auto& block = blocks[b];
        if (block.size() < 4) continue;
        const ann::KdTree3 tree(xyz, block);
        std::size_t asked = 0;
        for (const std::uint32_t pick : stratifiedSample(block.size(), block.size(), random)) {
            if (asked == per_block) break;
            const Eigen::Vector3f p(&xyz[3 * std::size_t(block[pick])]);
            if (cubeOf(p) != middles[b]) continue;  // its neighbours may lie outside the block
            ++asked;
            samples.add(tree, xyz, p.data(), params.plane_neighbours);
        }
    }
    return samples.medians();
}

Message millimetresOrMetres(double m) {
    if (m < 0.1) return sentence("Scale", "%1 mm").with(number(1000.0 * m, 1));
    return sentence("Scale", "%1 m").with(number(m, 2));
}

Message metres(double m) { return sentence("Scale", "%1 m").with(significant(m)); }

// A factor against the paper's lengths.
Message times(double f) {
    if (f == 1.0) return sentence("Scale", "as the paper's");
    if (f > 1.0) return sentence("Scale", "the paper's × %1").with(significant(f, 6));
    return sentence("Scale", "the paper's / %1").with(significant(1.0 / f, 6));
}

constexpr double kUncroppedRadiusMetres = 1e6;  // the parameter's largest value: no crop

bool isPinned(const PipelineParams& params, const std::string& name) {
    return std::find(params.scale.pinned.begin(), params.scale.pinned.end(), name) != params.scale.pinned.end();
}

// Under auto, a point-cloud or mesh source is taken whole unless the user set a crop: a fragment
// moved 11 m from its frame's origin lost 63 % of itself to a 20 m crop about it.
PipelineParams uncropUnlessSplats(PipelineParams out, const PipelineParams& asked, bool source_is_splats) {
    if (asked.scale.automatic && !source_is_splats && !isPinned(asked, "source.crop_radius_m"))
        out.source.crop_radius_m = kUncroppedRadiusMetres;
    return out;
}

}  // namespace

CloudScale measureCloudScale(const FloatArray& xyz, const CloudScaleParams& params) {
    CloudScale scale;
    scale.points = xyz.size() / 3;
    if (scale.points < 2) return scale;
    Random random(params.seed);

    // Spacing and noise: exact on a small cloud, in full-density patches on a big one.
    if (scale.points <= params.exact_limit) {
        const Local local = medianLocalWithin(xyz, stratifiedSample(scale.points, scale.points, random), params.spacing_queries, random,
                                              params.plane_neighbours);
        scale.spacing_m = local.spacing_m;
        scale.noise_m = local.noise_m;
    } else {
        // A guess from a random subset of m points: points on a surface are sqrt(n / m) times
        // closer than in the subset. A random subset of a regular scan is irregular, which puts the
        // guess up to ~2x off; it only sizes the patches below, which measure exactly.
        const std::size_t m = std::min(params.exact_limit, params.guess_subset);
        const double sm = medianLocalWithin(xyz, stratifiedSample(scale.points, m, random), params.spacing_queries / 4, random, 2).spacing_m;
        const double guess = sm * std::sqrt(double(m) / double(scale.points));
        const Local exact = patchLocal(xyz, guess, params, random);
        scale.spacing_m = exact.spacing_m > 0 ? exact.spacing_m : guess;
        scale.noise_m = exact.noise_m;
    }

    // Extents along the principal axes of a sample, between the 2nd and 98th percentiles.
    const std::vector<std::uint32_t> sample = stratifiedSample(scale.points, params.extent_samples, random);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(momentsOf(xyz, sample).second);  // eigenvalues ascending
    for (int axis = 0; axis < 3; ++axis) {
        const Eigen::Vector3d direction = solver.eigenvectors().col(2 - axis);  // largest spread first
        std::vector<double> along;
        along.reserve(sample.size());
        for (const std::uint32_t i : sample) along.push_back(direction.dot(Eigen::Vector3f(&xyz[3 * std::size_t(i)]).cast<double>()));
        const auto at = [&](double q) {
            auto it = along.begin() + static_cast<std::ptrdiff_t>(q * static_cast<double>(along.size() - 1));
            std::nth_element(along.begin(), it, along.end());
            return *it;
        };
        const double low = at(0.02), high = at(0.98);
        scale.extents_m[axis] = high - low;
    }
    std::sort(scale.extents_m.data(), scale.extents_m.data() + 3, std::greater<>());
    return scale;
}

void chooseFactors(const CloudScale& source, const CloudScale& target, const PipelineParams& params, ScaleChoice& choice) {
    const ScaleParams& s = params.scale;
    const auto powerOfTwo = [&s](double need) {
        if (!(need > 0) || !std::isfinite(need)) return 1.0;
        return std::clamp(std::exp2(std::round(std::log2(need))), s.min_factor, s.max_factor);
    };
    const double by_thickness = std::min(source.thicknessMetres(), target.thicknessMetres()) / s.reference_thickness_m;
    const double by_spacing = s.min_voxel_spacings * std::max(source.spacing_m, target.spacing_m) / params.features.voxel_m;
    choice.voxel_factor = powerOfTwo(by_thickness);
    choice.factor = std::max(choice.voxel_factor, powerOfTwo(by_spacing));
    choice.bound_by = choice.factor > choice.voxel_factor ? "spacing" : "thickness";
}

const std::vector<std::string>& downsamplingVoxelNames() {
    static const std::vector<std::string> names = {"features.voxel_m", "fine_voxel_m"};
    return names;
}

const std::vector<std::string>& scaledLengthNames() {
    static const std::vector<std::string> names = {
        "source.crop_radius_m",     "source.density_cell_m",    "target.density_cell_m",        "features.normal_radius_m",
        "features.fpfh_radius_m",   "tls.noise_bound_m",        "turbo.compatibility_m",        "turbo.inlier_threshold_m",
        "ransac.inlier_distance_m", "ransac.min_sample_distance_m", "fgr.max_correspondence_m", "fine.max_correspondence_m",
        "fine.voxel_resolution_m",  "fitness_distance_m",        "constraint.shift_search_m",  "turns.max_profile_shift_m"};
    return names;
}

PipelineParams scaleLengths(const PipelineParams& params, double voxel_factor, double factor) {
    PipelineParams out = params;
    if (voxel_factor == 1.0 && factor == 1.0) return out;
    const plugin::ParameterValues values = pipelineParameterValues(params);
    plugin::ParameterValues scaled;
    static const std::vector<plugin::ParameterSpec> specs = pipelineParameterSpecs();
    const auto scale = [&](const std::string& name, double by) {
        if (isPinned(params, name)) return;
        const double value = std::get<double>(values.all().at(name));
        // The crop removes a reconstruction's far background about its origin; a small scene's
        // origin may sit in a corner of the room, so the crop grows with the scale but never shrinks.
        double out = name == "source.crop_radius_m" ? std::max(value, value * by) : value * by;
        // Within the parameter's range (an uncropped 1e6 m radius doubled by a retry stays 1e6 m).
        for (const auto& spec : specs)
            if (spec.name == name) out = std::clamp(out, spec.minimum.value_or(out), spec.maximum.value_or(out));
        scaled.set(name, out);
    };
    for (const std::string& name : downsamplingVoxelNames()) scale(name, voxel_factor);
    for (const std::string& name : scaledLengthNames()) scale(name, factor);
    applyPipelineParameters(out, scaled);
    return out;
}

PipelineParams resolveScale(const PipelineParams& params, const FloatArray& source_xyz, const FloatArray& target_xyz,
                            ScaleChoice& choice, bool source_is_splats) {
    choice = ScaleChoice{};
    if (isPinned(params, "features.voxel_m")) {
        // The user's voxel sets the factor against the preset's own (the paper's 0.1 m by default).
        choice.mode = "voxel";
        choice.factor = choice.voxel_factor = params.features.voxel_m / params.scale.preset_voxel_m;
        choice.voxel_m = params.features.voxel_m;
        choice.explanation =
            sentence("Scale", "voxel %1 set: the other lengths × %2").with(metres(choice.voxel_m), significant(choice.factor, 3));
        return uncropUnlessSplats(scaleLengths(params, choice.factor, choice.factor), params, source_is_splats);
    }
    if (!params.scale.automatic) {
        choice.mode = "fixed";
        choice.voxel_m = params.features.voxel_m;
        choice.explanation = sentence("Scale", "fixed: voxel %1 as the preset gives it").with(metres(choice.voxel_m));
        return params;
    }
    choice.mode = "auto";
    choice.measured = true;
    // Side by side: each measurement has serial parts (its subsets' trees, the extents' sort).
    tbb::parallel_invoke([&] { choice.source = measureCloudScale(source_xyz); },
                         [&] { choice.target = measureCloudScale(target_xyz); });
    chooseFactors(choice.source, choice.target, params, choice);
    PipelineParams out = scaleLengths(params, choice.voxel_factor, choice.factor);
    choice.voxel_m = out.features.voxel_m;
    // A point of a correct result lies off the other cloud by both clouds' noise: where that is
    // larger than the scaled distance (a far, noisy depth camera), fitness is counted within it.
    const double noise = std::hypot(choice.source.noise_m, choice.target.noise_m);
    choice.noise_fitness_distance_m = params.scale.fitness_noise_multiple * noise;
    if (!isPinned(params, "fitness_distance_m") && choice.noise_fitness_distance_m > out.fitness_distance_m)
        out.fitness_distance_m = choice.noise_fitness_distance_m;
    // Sparse points (the factor set by the spacing): VGICP's voxels would need to be as large as
    // the radii to hold a point's neighbours and blur the pose; GICP keeps each point's own
    // covariance. On PCL's office keypoints: VGICP 3.6° / 12 cm from the truth, GICP 1.2° / 4.7 cm.
    const bool sparse = choice.factor > choice.voxel_factor;
    if (sparse && out.fine.method == FineMethod::Vgicp && !isPinned(params, "fine.method")) out.fine.method = FineMethod::Gicp;
    const Message lengths =
        (choice.bound_by == "spacing" ? sentence("Scale", "voxel %1 (%2), radii and distances %3 (set by the spacing)")
                                      : sentence("Scale", "voxel %1 (%2), radii and distances %3 (set by the thickness)"))
            .with(metres(choice.voxel_m), times(choice.voxel_factor), times(choice.factor));
    choice.explanation =
        sentence("Scale", "auto: median spacing %1 / %2, thickness %3 / %4, noise %5 / %6 (source / scan) → %7")
            .with(millimetresOrMetres(choice.source.spacing_m), millimetresOrMetres(choice.target.spacing_m),
                  millimetresOrMetres(choice.source.thicknessMetres()), millimetresOrMetres(choice.target.thicknessMetres()),
                  millimetresOrMetres(choice.source.noise_m), millimetresOrMetres(choice.target.noise_m), lengths);
    if (out.fine.method != params.fine.method)
        choice.explanation = sentence("Scale", "%1, fine stage GICP (sparse points)").with(choice.explanation);
    if (out.fitness_distance_m == choice.noise_fitness_distance_m)
        choice.explanation =
            sentence("Scale", "%1, fitness within %2 (set by the noise)").with(choice.explanation, metres(out.fitness_distance_m));
    return uncropUnlessSplats(std::move(out), params, source_is_splats);
}

}  // namespace mrc::registration
