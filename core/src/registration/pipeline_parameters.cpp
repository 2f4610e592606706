#include "mrc/registration/pipeline_parameters.h"

#include "mrc/util/error.h"
#include "mrc/util/translatable.h"

#include <functional>
#include <limits>

namespace mrc::registration {
namespace {

using plugin::ParameterSpec;
using plugin::ParameterType;
using plugin::ParameterValue;

// One parameter: its spec and how it reads and writes a PipelineParams field.
struct Binding {
    ParameterSpec spec;
    std::function<ParameterValue(const PipelineParams&)> get;
    std::function<void(PipelineParams&, const ParameterValue&)> set;
};



template <class Field>
Binding number(std::string name, std::string description, std::string unit, Field field, double minimum, double maximum) {
    using Value = std::remove_reference_t<decltype(field(std::declval<PipelineParams&>()))>;
    Binding b;
    b.spec.name = std::move(name);
    b.spec.description = std::move(description);
    b.spec.unit = std::move(unit);
    b.spec.minimum = minimum;
    b.spec.maximum = maximum;
    if constexpr (std::is_same_v<Value, bool>) {
        b.spec.type = ParameterType::Bool;
        b.spec.minimum.reset();
        b.spec.maximum.reset();
        b.get = [field](const PipelineParams& p) { return ParameterValue(field(const_cast<PipelineParams&>(p))); };
        b.set = [field](PipelineParams& p, const ParameterValue& v) { field(p) = std::get<bool>(v); };
    } else if constexpr (std::is_floating_point_v<Value>) {
        b.spec.type = ParameterType::Double;
        b.get = [field](const PipelineParams& p) { return ParameterValue(static_cast<double>(field(const_cast<PipelineParams&>(p)))); };
        b.set = [field](PipelineParams& p, const ParameterValue& v) { field(p) = static_cast<Value>(std::get<double>(v)); };
    } else {
        b.spec.type = ParameterType::Int;
        b.get = [field](const PipelineParams& p) {
            return ParameterValue(static_cast<std::int64_t>(field(const_cast<PipelineParams&>(p))));
        };
        b.set = [field](PipelineParams& p, const ParameterValue& v) { field(p) = static_cast<Value>(std::get<std::int64_t>(v)); };
    }
    b.spec.default_value = b.get(PipelineParams{});
    return b;
}

#define MRC_FIELD(expr) [](PipelineParams& p) -> auto& { return p.expr; }

const std::vector<Binding>& bindings() {
    static const std::vector<Binding> all = {
        number("source.enabled", translatable("PipelineParameters", "Apply the source filters below to the reconstruction"), "", MRC_FIELD(source.enabled), 0, 1),
        number("source.crop_radius_m", translatable("PipelineParameters", "Keep source points within this distance of the crop centre (paper: 10 m)"), "m",
               MRC_FIELD(source.crop_radius_m), 1e-3, 1e6),
        number("source.density_cell_m", translatable("PipelineParameters", "Cell size of the voxel-hash density filter on the source (paper: 0.2 m)"), "m",
               MRC_FIELD(source.density_cell_m), 1e-3, 100),
        number("source.density_min_points", translatable("PipelineParameters", "Keep a source point when its cell holds at least this many (paper: 3; 1 = off)"), "",
               MRC_FIELD(source.density_min_points), 1, 1e6),
        number("source.tau", translatable("PipelineParameters", "Anisotropy threshold: keep splats with min σ / max σ at most this; -1 = the median (paper's default)"),
               "", MRC_FIELD(source.tau), -1, 1),
        number("source.min_opacity", translatable("PipelineParameters", "Keep splats at least this opaque (0 = off)"), "", MRC_FIELD(source.min_opacity), 0, 1),
        number("source.mesh_surface_samples", translatable("PipelineParameters", "Meshes: register this many area-weighted samples of the surface (0 = the mesh's vertices)"),
               "", MRC_FIELD(source.mesh_surface_samples), 0, 1e9),
        number("target.density", translatable("PipelineParameters", "Apply the density filter to the scan (removes transient returns)"), "", MRC_FIELD(target.density), 0, 1),
        number("target.density_cell_m", translatable("PipelineParameters", "Cell size of the scan's density filter (paper: 0.2 m)"), "m", MRC_FIELD(target.density_cell_m), 1e-3, 100),
        number("target.density_min_points", translatable("PipelineParameters", "Keep a scan point when its cell holds at least this many (paper: 3)"), "",
               MRC_FIELD(target.density_min_points), 1, 1e6),
        number("features.voxel_m", translatable("PipelineParameters", "Voxel size both clouds are downsampled to for features (paper: 0.1 m)"), "m", MRC_FIELD(features.voxel_m),
               1e-3, 100),
        number("features.normal_radius_m", translatable("PipelineParameters", "Radius of the normal estimation (paper: 0.4 m)"), "m", MRC_FIELD(features.normal_radius_m), 1e-3, 100),
        number("features.fpfh_radius_m", translatable("PipelineParameters", "Radius of the FPFH descriptors (paper: 0.8 m)"), "m", MRC_FIELD(features.fpfh_radius_m), 1e-3, 100),
        number("features.mutual", translatable("PipelineParameters", "Keep only matches that are each other's nearest in feature space"), "", MRC_FIELD(features.match.mutual), 0, 1),
        number("features.min_mutual_matches", translatable("PipelineParameters", "When mutual matching keeps fewer than this, every forward match is kept (sparse clouds)"), "",
               MRC_FIELD(features.match.min_mutual_matches), 0, 1e7),
        number("features.one_way_when_unreliable", translatable("PipelineParameters", "When the coarse stage finds too small a consistent set among the mutual matches, run it again on every forward match"), "",
               MRC_FIELD(features.match.one_way_when_unreliable), 0, 1),
        number("features.ratio", translatable("PipelineParameters", "Lowe's ratio test threshold (1 = off; off by default: rooms are repetitive)"), "",
               MRC_FIELD(features.match.ratio), 1e-3, 1),
        number("features.max_keypoints", translatable("PipelineParameters", "Keypoints per cloud at most: a larger room is downsampled more coarsely for features (0 = no limit)"), "",
               MRC_FIELD(features.max_keypoints), 0, 1e9),
        number("features.max_correspondences", translatable("PipelineParameters", "Keep at most this many correspondences, the best by descriptor distance"), "",
               MRC_FIELD(features.match.max_correspondences), 3, 1e7),
        number("tls.noise_bound_m", translatable("PipelineParameters", "TLS-clique noise bound β: the largest error of an inlier correspondence (paper: 0.1 m)"), "m",
               MRC_FIELD(tls.noise_bound_m), 1e-4, 100),
        number("tls.max_clique_time_s", translatable("PipelineParameters", "Time budget of the exact maximum-clique search; the heuristic clique otherwise"), "s",
               MRC_FIELD(tls.max_clique_time_s), 0, 3600),
        number("tls.estimate_scale", translatable("PipelineParameters", "Estimate a scale too (for reconstructions of unknown scale)"), "", MRC_FIELD(tls.estimate_scale), 0, 1),
        number("tls.min_inliers", translatable("PipelineParameters", "Fewer clique members than this: the coarse result is invalid"), "", MRC_FIELD(tls.min_inliers), 3, 1e6),
        number("turbo.compatibility_m", translatable("PipelineParameters", "TurboClique: two matches are compatible when their lengths differ by less than this"), "m",
               MRC_FIELD(turbo.compatibility_m), 1e-4, 100),
        number("turbo.pivots", translatable("PipelineParameters", "TurboClique: pivot edges by second-order compatibility"), "", MRC_FIELD(turbo.pivots), 1, 1e6),
        number("turbo.inlier_threshold_m", translatable("PipelineParameters", "TurboClique: a match within this of a hypothesis is an inlier"), "m",
               MRC_FIELD(turbo.inlier_threshold_m), 1e-4, 100),
        number("ransac.iterations", translatable("PipelineParameters", "RANSAC iterations (paper: 200; robust preset 100 000)"), "", MRC_FIELD(ransac.iterations), 1, 1e8),
        number("ransac.inlier_distance_m", translatable("PipelineParameters", "RANSAC correspondence distance (paper: 0.25 m)"), "m", MRC_FIELD(ransac.inlier_distance_m), 1e-4, 100),
        number("ransac.min_sample_distance_m", translatable("PipelineParameters", "RANSAC: sampled points at least this far apart (paper: 0.05 m)"), "m",
               MRC_FIELD(ransac.min_sample_distance_m), 0, 100),
        number("ransac.seed", translatable("PipelineParameters", "RANSAC random seed (same seed, same result)"), "", MRC_FIELD(ransac.seed), 0, 9e15),
        number("fgr.iterations", translatable("PipelineParameters", "FGR iterations (FGR's default: 64)"), "", MRC_FIELD(fgr.iterations), 1, 1e6),
        number("fgr.max_correspondence_m", translatable("PipelineParameters", "FGR: final scale of the Geman-McClure kernel"), "m", MRC_FIELD(fgr.max_correspondence_m), 1e-5, 100),
        number("fine.max_correspondence_m", translatable("PipelineParameters", "Fine stage: pairs farther apart than this are ignored (paper: 0.2 m)"), "m",
               MRC_FIELD(fine.max_correspondence_m), 1e-4, 100),
        number("fine.voxel_resolution_m", translatable("PipelineParameters", "VGICP voxel size (paper: 0.3 m)"), "m", MRC_FIELD(fine.voxel_resolution_m), 1e-3, 100),
        number("fine.covariance_neighbours", translatable("PipelineParameters", "Neighbours for each point's covariance (GICP, VGICP)"), "", MRC_FIELD(fine.covariance_neighbours), 3, 1000),
        number("fine.max_iterations", translatable("PipelineParameters", "Fine stage iterations at most (paper: 300)"), "", MRC_FIELD(fine.max_iterations), 1, 1e6),
        number("fine_voxel_m", translatable("PipelineParameters", "Both clouds are downsampled to this for the fine stage"), "m", MRC_FIELD(fine_voxel_m), 1e-3, 100),
        number("fitness_distance_m", translatable("PipelineParameters", "A source point within this of the scan counts as an inlier of the result"), "m",
               MRC_FIELD(fitness_distance_m), 1e-4, 100),
        // The verdict's own settings, then its shift and turn searches' (one heading each in the studio).
        number("try_turns", translatable("PipelineParameters", "Verdict: also try the placement turned by each symmetry of a box-like room, and take one that fits clearly better (1 = on)"),
               "", MRC_FIELD(turns.enabled), 0, 1),
        number("min_fitness", translatable("PipelineParameters", "Below this share of inliers the result is invalid"), "", MRC_FIELD(min_fitness), 0, 1),
        number("constraint.shift_search_m", translatable("PipelineParameters", "Verdict: how far the check for a better place shifts the result, each way"), "m",
               MRC_FIELD(constraint.shift_search_m), 1e-4, 1e4),
        number("turns.max_profile_shift_m", translatable("PipelineParameters", "Verdict: how far a turned placement may move along each of the scan's axes to lay its profile over the scan's, each way"),
               "m", MRC_FIELD(turns.max_profile_shift_m), 1e-4, 1e4),
    };
    return all;
}

#undef MRC_FIELD

}  // namespace

std::vector<ParameterSpec> pipelineParameterSpecs() {
    std::vector<ParameterSpec> specs;
    for (const Binding& b : bindings()) specs.push_back(b.spec);
    return specs;
}

plugin::ParameterValues pipelineParameterValues(const PipelineParams& params) {
    plugin::ParameterValues values;
    for (const Binding& b : bindings()) values.set(b.spec.name, b.get(params));
    return values;
}

void applyPipelineParameters(PipelineParams& params, const plugin::ParameterValues& values) {
    plugin::validate("registration pipeline", pipelineParameterSpecs(), values);
    for (const Binding& b : bindings())
        if (values.has(b.spec.name)) b.set(params, values.all().at(b.spec.name));
}

}  // namespace mrc::registration
