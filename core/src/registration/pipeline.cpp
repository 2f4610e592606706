#include "mrc/registration/pipeline.h"

#include "mrc/ann/kdtree.h"
#include "mrc/ann/radius_grid.h"
#include "mrc/filters/filters.h"
#include "mrc/registration/preprocess.h"
#include "mrc/util/error.h"
#include "mrc/util/message_json.h"

#include <nlohmann/json.hpp>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <chrono>
#include <limits>

namespace mrc::registration {

const char* toString(CoarseMethod method) {
    switch (method) {
        case CoarseMethod::TlsClique: return "tls";
        case CoarseMethod::TurboClique: return "turbo";
        case CoarseMethod::Ransac: return "ransac";
        case CoarseMethod::Fgr: return "fgr";
        case CoarseMethod::None: return "none";
    }
    return "?";
}

CoarseMethod coarseMethodFromString(const std::string& name) {
    for (CoarseMethod m : {CoarseMethod::TlsClique, CoarseMethod::TurboClique, CoarseMethod::Ransac, CoarseMethod::Fgr,
                           CoarseMethod::None})
        if (name == toString(m)) return m;
    throw ParameterError("unknown coarse method '" + name + "' (tls, turbo, ransac, fgr, none)");
}

std::vector<std::string> presetNames() { return {"auto", "paper-realworld", "paper-replica", "fast", "robust"}; }

PipelineParams preset(const std::string& name) {
    PipelineParams p;
    if (name == "auto") return p;
    if (name == "paper-realworld") {
        p.scale.automatic = false;
        return p;
    }
    if (name == "paper-replica") {
        // Simulated scans carry no transient returns; their noise is a few millimetres.
        p.scale.automatic = false;
        p.target.density = false;
        p.tls.noise_bound_m = 0.05;
        return p;
    }
    if (name == "fast") {
        p.features.voxel_m = 0.15;
        p.features.normal_radius_m = 0.5;
        p.features.fpfh_radius_m = 1.0;
        p.features.match.max_correspondences = 3000;
        p.fine_voxel_m = 0.08;
        p.fine.max_iterations = 30;
        p.scale.preset_voxel_m = p.features.voxel_m;
        return p;
    }
    if (name == "robust") {
        p.tls.noise_bound_m = 0.15;
        p.tls.max_clique_time_s = 1.0;
        p.turbo.compatibility_m = p.turbo.inlier_threshold_m = 0.15;
        p.ransac.iterations = 100000;
        p.features.match.max_correspondences = 20000;
        return p;
    }
    std::string names;
    for (const auto& n : presetNames()) names += (names.empty() ? "" : ", ") + n;
    throw ParameterError("unknown preset '" + name + "' (" + names + ")");
}

namespace {

using Clock = std::chrono::steady_clock;

class Stages {
public:
    Stages(RegistrationResult& result, const PipelineProgress& progress) : result_(result), progress_(progress) {}
    // Ends the running stage and starts `next`; false when the user cancelled.
    bool begin(const std::string& next) {
        finish();
        current_ = next;
        start_ = Clock::now();
        return !progress_ || progress_(next, 0.0);
    }
    void finish() {
        if (!current_.empty())
            result_.timings.push_back({current_, std::chrono::duration<double>(Clock::now() - start_).count()});
        current_.clear();
    }

private:
    RegistrationResult& result_;
    const PipelineProgress& progress_;
    std::string current_;
    Clock::time_point start_;
};

PointCloud subset(const PointCloud& cloud, const filters::Indices& keep) {
    PointCloud out;
    out.positions = uninitialisedArray<float>(3 * keep.size());  // zero-filling first cost as much as the copy
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, keep.size(), 16384), [&](const auto& range) {
        for (std::size_t i = range.begin(); i < range.end(); ++i)
            std::memcpy(&out.positions[3 * i], &cloud.positions[3 * std::size_t(keep[i])], 12);
    });
    return out;
}

Eigen::Vector3f centroid(const PointCloud& cloud) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < cloud.size(); ++i) sum += cloud.position(i).cast<double>();
    return cloud.size() ? Eigen::Vector3f((sum / static_cast<double>(cloud.size())).cast<float>()) : Eigen::Vector3f::Zero();
}

// Every k-th point, k chosen so that at most `budget` remain (0: all). voxelDownsample leaves its
// points in Morton order, so every k-th is spread evenly over the cloud.
PointCloud evenShare(PointCloud cloud, std::size_t budget) {
    if (!budget || cloud.size() <= budget) return cloud;
    const std::size_t stride = (cloud.size() + budget - 1) / budget;
    PointCloud out;
    const std::size_t kept = (cloud.size() + stride - 1) / stride;
    out.positions.resize(3 * kept);
    out.normals.resize(3 * kept);
    for (std::size_t k = 0; k < kept; ++k) {
        std::memcpy(&out.positions[3 * k], &cloud.positions[3 * k * stride], 12);
        std::memcpy(&out.normals[3 * k], &cloud.normals[3 * k * stride], 12);
    }
    return out;
}

RegistrationResult cancelled(RegistrationResult result) {
    result.validity.valid = false;
    result.validity.reasons.push_back(cancelledReason());
    return result;
}

}  // namespace

PointCloud sourcePointsAfterFilters(const GaussianCloud& splats, const PipelineParams::SourceFilters& sf, float* tau_used,
                                     std::size_t* outside_crop) {
    filters::Indices keep = filters::allIndices(splats.size());
    // The filters read an empty index list as "all", so the chain stops once nothing is left.
    if (sf.enabled) {
        keep = filters::sphereCrop(splats.means, keep, sf.crop_centre_m.cast<float>(), static_cast<float>(sf.crop_radius_m));
        if (outside_crop) *outside_crop = splats.size() - keep.size();
        if (!keep.empty() && sf.box_m) keep = filters::boxCrop(splats.means, keep, sf.box_m->cast<float>());
        if (!keep.empty())
            keep = filters::voxelDensity(splats.means, keep, static_cast<float>(sf.density_cell_m), sf.density_min_points);
        if (!keep.empty() && sf.min_opacity > 0) keep = filters::opacityAtLeast(splats, keep, static_cast<float>(sf.min_opacity));
        if (!keep.empty()) keep = filters::anisotropyAtMost(splats, keep, sf.tau < 0 ? -1.0f : static_cast<float>(sf.tau), tau_used);
    }
    return keep.empty() ? PointCloud{} : filters::gaussianCentres(splats, keep);
}

PointCloud targetPointsAfterFilters(const PointCloud& scan, const PipelineParams::TargetFilters& tf) {
    if (!tf.density) {
        PointCloud out;
        out.positions = scan.positions;
        return out;
    }
    return subset(scan, filters::voxelDensity(scan.positions, {}, static_cast<float>(tf.density_cell_m), tf.density_min_points));
}

namespace {

// The source by reference, whichever kind it is.
using SourceRef = std::variant<const PointCloud*, const GaussianCloud*, const TriangleMesh*>;

RegistrationResult registerSource(SourceRef source_data, const PointCloud& target_cloud, const PipelineParams& params,
                                  const Transform& initial, const PipelineProgress& progress);

RegistrationResult registerWithRetries(SourceRef source, const PointCloud& target, const PipelineParams& params,
                                       const Transform& initial, const PipelineProgress& progress);

}  // namespace

RegistrationResult registerAssets(const AssetData& source, const PointCloud& target, const PipelineParams& params,
                                  const Transform& initial, const PipelineProgress& progress) {
    const SourceRef ref = std::visit([](const auto& data) { return SourceRef(&data); }, source);
    return registerWithRetries(ref, target, params, initial, progress);
}
RegistrationResult registerAssets(const GaussianCloud& source, const PointCloud& target, const PipelineParams& params,
                                  const Transform& initial, const PipelineProgress& progress) {
    return registerWithRetries(&source, target, params, initial, progress);
}
RegistrationResult registerAssets(const PointCloud& source, const PointCloud& target, const PipelineParams& params,
                                  const Transform& initial, const PipelineProgress& progress) {
    return registerWithRetries(&source, target, params, initial, progress);
}
RegistrationResult registerAssets(const TriangleMesh& source, const PointCloud& target, const PipelineParams& params,
                                  const Transform& initial, const PipelineProgress& progress) {
    return registerWithRetries(&source, target, params, initial, progress);
}

namespace {

// The share of `source` within `distance_m` of the target once placed, and their RMS distance.
struct Fit {
    double fitness = 0.0, inlier_rmse_m = 0.0;
};
// (A grid of the distance's cells answers "the nearest within it" from 27 cells, and builds in
// O(N): the 10 x 8 m room's registration 0.484 -> 0.444 s against a k-d tree.)
Fit fitAt(const PointCloud& source, const ann::RadiusGrid& target_grid, const Transform& placement, double distance_m) {
    const double limit2 = distance_m * distance_m;
    struct Sum {
        std::size_t inliers = 0;
        double squared = 0;
    };
    const Sum sum = tbb::parallel_deterministic_reduce(
        tbb::blocked_range<std::size_t>(0, source.size(), 4096), Sum{},
        [&](const auto& range, Sum s) {
            for (std::size_t i = range.begin(); i < range.end(); ++i) {
                const Eigen::Vector3f q = placement.apply(source.position(i).cast<double>()).cast<float>();
                float nearest2 = std::numeric_limits<float>::infinity();
                target_grid.forEachNeighbour(q.data(), [&](std::uint32_t, float d2) { nearest2 = std::min(nearest2, d2); });
                if (nearest2 <= limit2) {
                    ++s.inliers;
                    s.squared += nearest2;
                }
            }
            return s;
        },
        [](Sum a, Sum b) { return Sum{a.inliers + b.inliers, a.squared + b.squared}; });
    Fit fit;
    if (!source.empty()) fit.fitness = static_cast<double>(sum.inliers) / static_cast<double>(source.size());
    if (sum.inliers) fit.inlier_rmse_m = std::sqrt(sum.squared / static_cast<double>(sum.inliers));
    return fit;
}

bool wasCancelled(const RegistrationResult& r) { return !r.validity.reasons.empty() && isCancelledReason(r.validity.reasons.back()); }

// A direction or offset as the reasons write it: "(0.00, 1.00, 0.00)".
Message axisText(const Eigen::Vector3d& v) {
    return sentence("Verdict", "(%1, %2, %3)").with(number(v.x(), 2), number(v.y(), 2), number(v.z(), 2));
}
// How a placement elsewhere compares with the result's when neither is clearly better.
Message howWell(double elsewhere, double result) {
    return elsewhere > result ? sentence("Verdict", "better, though not clearly") : sentence("Verdict", "nearly as well");
}

// Advice names the settings to change as sentences in context "Setting", written as the CLI's
// flags: the CLI prints them, and the studio's translations (English too) name its own controls.
Message voxelSetting(double voxel_m) { return sentence("Setting", "--voxel %1").with(significant(voxel_m)); }

// What to try next, from where the run failed; empty when there is nothing to suggest. After
// `retried` (twice and half the scale, another coarse estimator), it names only what they did not try.
Message advice(const RegistrationResult& r, const PipelineParams& used, bool retried) {
    const double voxel = used.features.voxel_m;
    if (r.source_after_filters < 3 || r.target_after_filters < 3) {
        if (r.target_after_filters * 10 < r.target_points || r.source_after_filters * 10 < r.source_points)
            return sentence("Verdict", "the density filter (cells of %1 m, 3 points) removed most points, as it does on sparse scans: %2")
                .with(significant(used.target.density_cell_m), sentence("Setting", "--density off"));
        return sentence("Verdict", "a larger %1, or check that the files hold the clouds you meant").with(sentence("Setting", "--radius"));
    }
    if (used.coarse == CoarseMethod::None)
        return sentence("Verdict", "the fine stage alone needs a start near the truth: run with a coarse stage (%1), or place the source nearer first")
            .with(sentence("Setting", "--coarse tls"));
    if (retried)
        return sentence("Verdict",
                        "if the clouds overlap only in part, fitness counts the whole source; placed near the truth by hand, the fine "
                        "stage alone (%1) may still register it")
            .with(sentence("Setting", "--coarse none --initial FILE"));
    if (r.correspondences < 30)
        return sentence("Verdict", "few feature matches; a larger voxel (%1), or %2")
            .with(voxelSetting(2 * voxel), sentence("Setting", "--retry"));
    if (r.coarse_inliers < 10 || r.fitness < used.min_fitness)
        return sentence("Verdict",
                        "%1 or %2, %3, or %4 (which tries these); if the clouds overlap only in part, fitness counts the whole source")
            .with(voxelSetting(2 * voxel), voxelSetting(0.5 * voxel), sentence("Setting", "--coarse ransac"), sentence("Setting", "--retry"));
    return {};
}

RegistrationResult registerWithRetries(SourceRef source, const PointCloud& target, const PipelineParams& params,
                                       const Transform& initial, const PipelineProgress& progress) {
    const auto attempt = [](const RegistrationResult& r, Message change) {
        RegistrationResult::Attempt a;
        a.change = std::move(change);
        a.status = verdictStatus(r.validity);
        a.fitness = r.fitness;
        a.voxel_m = r.parameters_used ? r.parameters_used->features.voxel_m : 0.0;
        a.seconds = r.total_seconds;
        if (!r.validity.valid && !r.validity.reasons.empty()) a.reason = r.validity.reasons.front();
        return a;
    };
    RegistrationResult best = registerSource(source, target, params, initial, progress);
    const bool retry = params.retry.enabled && params.coarse != CoarseMethod::None && !best.validity.valid && !wasCancelled(best);
    if (!retry) {
        if (!best.validity.valid && !best.validity.doubtful && !wasCancelled(best)) {
            const Message next = advice(best, parametersUsed(best, params), false);
            if (!next.empty()) best.validity.reasons.push_back(sentence("Verdict", "try: %1").with(next));
        }
        return best;
    }
    // The first attempt's lengths at twice and half their scale (the user's pinned ones kept),
    // then another coarse estimator at the first scale. Each runs its values as they are.
    PipelineParams first = parametersUsed(best, params);
    const auto asRun = [](PipelineParams p) {
        p.scale.automatic = false;
        p.scale.pinned.clear();
        p.retry.enabled = false;
        return p;
    };
    std::vector<std::pair<Message, PipelineParams>> plans;
    for (const double by : {2.0, 0.5}) {
        PipelineParams p = asRun(scaleLengths(first, by, by));
        // Every attempt is judged by the first one's yardstick: at twice the scale, fitness within
        // twice the distance would call PCL's office keypoints, 0.3 m apart, valid 0.8 m off.
        p.fitness_distance_m = first.fitness_distance_m;
        p.constraint.shift_search_m = first.constraint.shift_search_m;
        plans.emplace_back((by > 1 ? sentence("Verdict", "twice the scale (voxel %1 m)") : sentence("Verdict", "half the scale (voxel %1 m)"))
                               .with(significant(p.features.voxel_m)),
                           p);
    }
    {
        PipelineParams p = asRun(first);
        p.coarse = params.coarse == CoarseMethod::Ransac ? CoarseMethod::TlsClique : CoarseMethod::Ransac;
        p.ransac.iterations = std::max(p.ransac.iterations, 100000);
        plans.emplace_back(sentence("Verdict", "coarse stage %1").with(toString(p.coarse)), p);
    }
    std::vector<RegistrationResult::Attempt> attempts = {attempt(best, sentence("Verdict", "as asked"))};
    int chosen = 0;
    for (auto& [change, p] : plans) {
        if (static_cast<int>(attempts.size()) >= params.retry.max_attempts) break;
        RegistrationResult next = registerSource(source, target, p, initial, progress);
        if (wasCancelled(next)) return next;
        attempts.push_back(attempt(next, change));
        if (next.validity.valid && (!best.validity.valid || next.fitness > best.fitness)) {
            best = std::move(next);
            chosen = static_cast<int>(attempts.size()) - 1;
        }
    }
    if (!best.validity.valid) {
        const Message next = advice(best, parametersUsed(best, params), true);
        best.validity.reasons.push_back(next.empty() ? sentence("Verdict", "%1 attempts, none valid").with(attempts.size())
                                                     : sentence("Verdict", "%1 attempts, none valid; %2").with(attempts.size(), next));
    }
    best.attempts = std::move(attempts);
    best.chosen_attempt = chosen;
    return best;
}

RegistrationResult registerSource(SourceRef source_data, const PointCloud& target_cloud, const PipelineParams& asked,
                                  const Transform& initial, const PipelineProgress& progress) {
    const auto start = Clock::now();
    RegistrationResult result;
    Stages stages(result, progress);
    if (!stages.begin("scale")) return cancelled(result);

    // The source's points as given (a mesh's surface samples: their count is not a length), then
    // the lengths scaled to both clouds.
    const GaussianCloud* const* splat_source = std::get_if<const GaussianCloud*>(&source_data);
    PointCloud source;
    if (const auto* const* mesh = std::get_if<const TriangleMesh*>(&source_data))
        source = asked.source.mesh_surface_samples ? filters::sampleMeshSurface(**mesh, asked.source.mesh_surface_samples)
                                                   : filters::meshVertices(**mesh);
    else if (!splat_source)
        source = *std::get<const PointCloud*>(source_data);
    const PipelineParams params =
        resolveScale(asked, splat_source ? (*splat_source)->means : source.positions, target_cloud.positions, result.scale,
                     splat_source != nullptr);
    result.parameters_used = params;
    if (!stages.begin("filter")) return cancelled(result);

    // Source filters.
    const auto& sf = params.source;
    if (splat_source) {
        result.source_points = (*splat_source)->size();
        source = sourcePointsAfterFilters(**splat_source, sf, &result.tau_used, &result.source_outside_crop);
    } else {
        result.source_points = source.size();
        if (sf.enabled) {
            filters::Indices keep = filters::sphereCrop(source.positions, {}, sf.crop_centre_m.cast<float>(), static_cast<float>(sf.crop_radius_m));
            result.source_outside_crop = source.size() - keep.size();
            if (!keep.empty() && sf.box_m) keep = filters::boxCrop(source.positions, keep, sf.box_m->cast<float>());
            if (!keep.empty())
                keep = filters::voxelDensity(source.positions, keep, static_cast<float>(sf.density_cell_m), sf.density_min_points);
            source = subset(source, keep);
        }
    }
    result.source_after_filters = source.size();
    result.target_points = target_cloud.size();
    const PointCloud target = targetPointsAfterFilters(target_cloud, params.target);
    result.target_after_filters = target.size();
    if (source.size() < 3 || target.size() < 3) {
        stages.finish();
        result.validity.reasons.push_back(sentence("Verdict", "after filtering, %1 source and %2 target points remain: too few to register")
                                              .with(source.size(), target.size()));
        return result;
    }

    Transform coarse = initial;
    if (params.coarse != CoarseMethod::None) {
        if (!stages.begin("downsample")) return cancelled(result);
        PointCloud source_keys = voxelDownsample(source, static_cast<float>(params.features.voxel_m));
        PointCloud target_keys = voxelDownsample(target, static_cast<float>(params.features.voxel_m));
        result.source_keypoints = source_keys.size();
        result.target_keypoints = target_keys.size();
        if (!stages.begin("features")) return cancelled(result);
        // FPFH depends on the sign of the normals, so both clouds must orient them alike: towards
        // their own centroid, which for a room (scanned or reconstructed from inside) lies inside it
        // and for an object inside the object. A frame origin is no good: a scan's origin can lie on
        // its floor, which leaves the floor's normals with random signs.
        estimateNormals(source_keys, static_cast<float>(params.features.normal_radius_m), centroid(source_keys));
        estimateNormals(target_keys, static_cast<float>(params.features.normal_radius_m), centroid(target_keys));
        // Over the budget, an even share of each cloud's keypoints goes on to the descriptors.
        // Their positions stay the voxel's (the noise bound holds for them as for all), and their
        // normals come from every keypoint.
        source_keys = evenShare(std::move(source_keys), params.features.max_keypoints);
        target_keys = evenShare(std::move(target_keys), params.features.max_keypoints);
        result.described_keypoints = {source_keys.size(), target_keys.size()};
        const auto source_features = computeFpfh(source_keys, static_cast<float>(params.features.fpfh_radius_m));
        const auto target_features = computeFpfh(target_keys, static_cast<float>(params.features.fpfh_radius_m));
        if (!stages.begin("match")) return cancelled(result);
        Correspondences correspondences =
            matchFeatures(source_keys, source_features, target_keys, target_features, params.features.match, &result.matching);
        result.correspondences = correspondences.size();
        if (!stages.begin("coarse")) return cancelled(result);
        auto estimateFrom = [&](const Correspondences& c, TlsCliqueReport* tls_report) {
            CoarseEstimate e;
            switch (params.coarse) {
                case CoarseMethod::TlsClique: e = estimateTlsClique(c, params.tls, tls_report); break;
                case CoarseMethod::TurboClique: e = estimateTurboClique(c, params.turbo); break;
                case CoarseMethod::Ransac: e = estimateRansac(c, params.ransac); break;
                case CoarseMethod::Fgr: e = estimateFgr(c, params.fgr); break;
                case CoarseMethod::None: break;
            }
            return e;
        };
        CoarseEstimate estimate = estimateFrom(correspondences, &result.tls);
        // Too small a consistent set among the mutual matches: once more on every forward match
        // (MatchParams::one_way_when_unreliable says why), keeping the better of the two.
        if (!estimate.validity.valid && params.features.match.mutual && params.features.match.one_way_when_unreliable &&
            !result.matching.mutual_fallback) {
            MatchParams one_way = params.features.match;
            one_way.mutual = false;
            MatchStats one_way_stats;
            Correspondences all = matchFeatures(source_keys, source_features, target_keys, target_features, one_way, &one_way_stats);
            if (all.size() > correspondences.size()) {
                TlsCliqueReport one_way_tls;
                CoarseEstimate second = estimateFrom(all, &one_way_tls);
                if (second.validity.valid || second.inliers.size() > estimate.inliers.size()) {
                    one_way_stats.after_mutual = result.matching.after_mutual;  // what mutual matching had left
                    one_way_stats.one_way_after_small_clique = true;
                    result.matching = one_way_stats;
                    result.tls = one_way_tls;
                    estimate = std::move(second);
                    correspondences = std::move(all);
                    result.correspondences = correspondences.size();
                }
            }
        }
        coarse = estimate.transform;
        result.coarse_inliers = estimate.inliers.size();
        result.coarse_correspondences = correspondences;
        result.coarse_inlier_indices = estimate.inliers;
        if (!estimate.validity.valid) {
            result.validity = estimate.validity;
            result.coarse_transform = result.transform = coarse;
            stages.finish();
            result.total_seconds = std::chrono::duration<double>(Clock::now() - start).count();
            return result;
        }
        for (const auto& reason : estimate.validity.reasons) result.validity.reasons.push_back(reason);
    }
    result.coarse_transform = coarse;
    result.transform = coarse;

    if (!stages.begin("fine")) return cancelled(result);
    const PointCloud source_fine = voxelDownsample(source, static_cast<float>(params.fine_voxel_m));
    PointCloud target_fine = voxelDownsample(target, static_cast<float>(params.fine_voxel_m));
    // Point-to-plane ICP needs the target's normals; the filters keep positions only, so they are
    // estimated here, from neighbours counted rather than a radius, at whatever spacing the scan has.
    if (params.fine_enabled && params.fine.method == FineMethod::IcpPointToPlane)
        estimateNormalsKnn(target_fine, params.fine.covariance_neighbours);
    bool fine_valid = true;
    if (params.fine_enabled) {
        const FineEstimate fine = refine(source_fine, target_fine, coarse, params.fine, [&](int, const FineIteration&) {
            return !progress || progress("fine", 0.5);
        });
        result.transform = fine.transform;
        result.fine_history = fine.history;
        result.fine_preparation_seconds = fine.preparation_seconds;
        result.fine_iteration_seconds = fine.iteration_seconds;
        fine_valid = fine.validity.valid;
        for (const auto& reason : fine.validity.reasons) result.validity.reasons.push_back(sentence("Verdict", "fine: %1").with(reason));
    }
    stages.finish();

    // Metrics: nearest target point for each fine-stage source point.
    if (!stages.begin("verdict")) return cancelled(result);
    const ann::RadiusGrid grid(target_fine.positions, static_cast<float>(params.fitness_distance_m));
    const Fit fit = fitAt(source_fine, grid, result.transform, params.fitness_distance_m);
    result.fitness = fit.fitness;
    result.inlier_rmse_m = fit.inlier_rmse_m;

    // A turned placement that fits clearly better is taken (turn_search.h): a room's symmetries
    // can win the coarse stage's vote.
    if (params.turns.enabled && !source_fine.empty()) {
        RegistrationResult::TurnCheck& check = result.turns;
        check.fitness_before = result.fitness;
        check.transform_before = result.transform;
        // A taken turn can land on another of the room's near-symmetries (the lab, seed 2: 29 % →
        // 47 % by a quarter turn, the truth 64 % a half turn further), so the search runs again
        // from it.
        for (int round = 0; round < params.turns.max_rounds; ++round) {
            TurnSearchParams turn_params = params.turns;
            turn_params.same_placement_m = std::max(turn_params.same_placement_m, params.fine.max_correspondence_m);
            const TurnSearch search = searchTurns(source_fine, target_fine, result.transform, params.fitness_distance_m, turn_params);
            if (round == 0) {
                check.search = search;
                check.search.candidates.clear();
            }
            bool took = false;
            // The refined turns of this round that were not taken: the last round's are the
            // alternatives the doubt check weighs against the result.
            std::vector<std::pair<std::size_t, Transform>> left;
            for (const TurnCandidate& candidate : search.candidates) {
                Transform placed = candidate.transform;
                bool valid = true;
                if (params.fine_enabled) {
                    const FineEstimate fine = refine(source_fine, target_fine, candidate.transform, params.fine,
                                                     [&](int, const FineIteration&) { return !progress || progress("verdict", 0.5); });
                    placed = fine.transform;
                    valid = fine.validity.valid;
                }
                const Fit turned = fitAt(source_fine, grid, placed, params.fitness_distance_m);
                check.search.candidates.push_back(candidate);
                check.refined_fitness.push_back(turned.fitness);
                const double gain = check.turns_taken ? params.turns.min_fitness_gain_after_turn : params.turns.min_fitness_gain;
                if (!valid || turned.fitness < result.fitness + gain) {
                    if (valid) left.emplace_back(check.refined_fitness.size() - 1, placed);
                } else {
                    check.taken = static_cast<int>(check.refined_fitness.size()) - 1;
                    ++check.turns_taken;
                    took = true;
                    result.transform = placed;
                    result.fitness = turned.fitness;
                    result.inlier_rmse_m = turned.inlier_rmse_m;
                    fine_valid = true;
                }
            }
            if (!took || round + 1 == params.turns.max_rounds) {
                // Nearly as good elsewhere: a refined turn within the margin of the result that did
                // not come back to the result's own placement.
                for (const auto& [index, placed] : left) {
                    const bool elsewhere = placed.rotationErrorDegrees(result.transform) > 5.0 ||
                                           (placed.translation() - result.transform.translation()).norm() > 5.0 * params.fitness_distance_m;
                    const double f = check.refined_fitness[index];
                    if (elsewhere && f >= result.fitness - doubtMargin(result.fitness, params.turns) &&
                        (check.alike < 0 || f > check.refined_fitness[static_cast<std::size_t>(check.alike)]))
                        check.alike = static_cast<int>(index);
                }
                break;
            }
        }
        if (check.taken >= 0) {
            const TurnCandidate& c = check.search.candidates[static_cast<std::size_t>(check.taken)];
            result.validity.reasons.push_back(
                sentence("Verdict",
                         "turned: the registration's placement fitted %1%; turned %2° about the target's %3 axis%4 it fits %5%, "
                         "and that placement is the result")
                    .with(percent(check.fitness_before), number(c.angle_deg, 0), axisText(c.axis),
                          check.turns_taken > 1 ? Message(sentence("Verdict", " (the last of its turns)")) : Message(),
                          percent(result.fitness)));
        }
    }
    result.validity.valid = fine_valid && result.fitness >= params.min_fitness;
    if (result.fitness < params.min_fitness) {
        result.validity.reasons.push_back(sentence("Verdict", "only %1% of the source lies within %2 mm of the target (%3% required)")
                                              .with(percent(result.fitness), number(1000.0 * params.fitness_distance_m, 0),
                                                    percent(params.min_fitness)));
    }
    if (result.validity.valid && result.turns.alike >= 0) {
        const auto alike = static_cast<std::size_t>(result.turns.alike);
        const TurnCandidate& c = result.turns.search.candidates[alike];
        result.validity.valid = false;
        result.validity.doubtful = true;
        result.validity.reasons.push_back(
            sentence("Verdict",
                     "alike turned: turned %1° about the target's %2 axis the placement fits %3 (%4% against the result's %5%), so the "
                     "fit cannot tell which is right (the object looks alike turned); check it against a view of the room")
                .with(number(c.angle_deg, 0), axisText(c.axis), howWell(result.turns.refined_fitness[alike], result.fitness),
                      percent(result.turns.refined_fitness[alike]), percent(result.fitness)));
    }
    // A fitness share cannot see a slide along planes: ask whether the inliers hold every direction.
    if (result.validity.valid) {
        result.constraint = checkPoseConstraint(source_fine, target_fine, result.transform, params.fitness_distance_m,
                                                params.constraint);
        if (result.constraint.doubtful) {
            result.validity.valid = false;
            result.validity.doubtful = true;
            result.validity.reasons.push_back(result.constraint.reason);
        }
    }
    // A place elsewhere that the shift search found nearly as good, short of the gain that makes
    // the check doubtful by itself, is refined there and weighed as a turn is (the same margins):
    // clearly better, it is the result; about as good, the verdict is doubtful. The bench's office,
    // seed 2, RANSAC without filters: 0.37 m off with 39 % fitness, called valid; shifted back by
    // the search's 0.37 m and refined, 48 %.
    if (result.validity.valid && params.fine_enabled && result.constraint.judged &&
        result.constraint.best_shift_m.norm() > 3.0 * params.fitness_distance_m &&
        result.constraint.shifted_share >= result.constraint.unshifted_share - params.turns.doubt_share_margin) {
        const Transform shifted =
            Transform::fromQuaternionTranslation(Eigen::Quaterniond::Identity(), result.constraint.best_shift_m) * result.transform;
        const FineEstimate fine = refine(source_fine, target_fine, shifted, params.fine,
                                         [&](int, const FineIteration&) { return !progress || progress("verdict", 0.8); });
        const Fit moved = fitAt(source_fine, grid, fine.transform, params.fitness_distance_m);
        result.constraint.refined_shift_fitness = moved.fitness;
        Eigen::Vector3d centre = Eigen::Vector3d::Zero();
        for (std::size_t i = 0; i < source_fine.size(); ++i) centre += source_fine.position(i).cast<double>();
        centre /= static_cast<double>(source_fine.size());
        const Eigen::Vector3d moved_by = fine.transform.apply(centre) - result.transform.apply(centre);
        if (fine.validity.valid && moved_by.norm() > 3.0 * params.fitness_distance_m) {
            if (moved.fitness >= result.fitness + params.turns.min_fitness_gain) {
                const Message text =
                    sentence("Verdict", "shifted: the registration's placement fitted %1%; moved by %2 m it fits %3%, and that placement is the result")
                        .with(percent(result.fitness), axisText(moved_by), percent(moved.fitness));
                result.transform = fine.transform;
                result.fitness = moved.fitness;
                result.inlier_rmse_m = moved.inlier_rmse_m;
                result.validity.reasons.push_back(text);
                const double refined = result.constraint.refined_shift_fitness;
                result.constraint = checkPoseConstraint(source_fine, target_fine, result.transform, params.fitness_distance_m,
                                                        params.constraint);
                result.constraint.refined_shift_fitness = refined;
                result.constraint.shift_taken = true;
                if (result.constraint.doubtful) {
                    result.validity.valid = false;
                    result.validity.doubtful = true;
                    result.validity.reasons.push_back(result.constraint.reason);
                }
            } else if (moved.fitness >= result.fitness - doubtMargin(result.fitness, params.turns)) {
                result.validity.valid = false;
                result.validity.doubtful = true;
                result.validity.reasons.push_back(
                    sentence("Verdict",
                             "alike shifted: moved by %1 m the placement fits %2 (%3% against the result's %4%), so the fit cannot tell "
                             "which is right; check it against a view of the room")
                        .with(axisText(moved_by), howWell(moved.fitness, result.fitness), percent(moved.fitness), percent(result.fitness)));
            }
        }
    }
    stages.finish();
    result.total_seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return result;
}

}  // namespace

nlohmann::json toJson(const PipelineParams& p) {
    return {{"scale",
             {{"automatic", p.scale.automatic},
              {"pinned", p.scale.pinned},
              {"preset_voxel_m", p.scale.preset_voxel_m},
              {"reference_thickness_m", p.scale.reference_thickness_m},
              {"min_voxel_spacings", p.scale.min_voxel_spacings}}},
            {"source_filters",
             {{"enabled", p.source.enabled},
              {"crop_radius_m", p.source.crop_radius_m},
              {"crop_centre_m", {p.source.crop_centre_m.x(), p.source.crop_centre_m.y(), p.source.crop_centre_m.z()}},
              {"box_m", p.source.box_m ? nlohmann::json{{"min", {p.source.box_m->min().x(), p.source.box_m->min().y(), p.source.box_m->min().z()}},
                                                         {"max", {p.source.box_m->max().x(), p.source.box_m->max().y(), p.source.box_m->max().z()}}}
                                       : nlohmann::json(nullptr)},
              {"density_cell_m", p.source.density_cell_m},
              {"density_min_points", p.source.density_min_points},
              {"tau", p.source.tau < 0 ? nlohmann::json("auto") : nlohmann::json(p.source.tau)},
              {"min_opacity", p.source.min_opacity},
              {"mesh_surface_samples", p.source.mesh_surface_samples}}},
            {"target_filters",
             {{"density", p.target.density},
              {"density_cell_m", p.target.density_cell_m},
              {"density_min_points", p.target.density_min_points}}},
            {"features",
             {{"voxel_m", p.features.voxel_m},
              {"normal_radius_m", p.features.normal_radius_m},
              {"fpfh_radius_m", p.features.fpfh_radius_m},
              {"mutual", p.features.match.mutual},
              {"min_mutual_matches", p.features.match.min_mutual_matches},
              {"one_way_when_unreliable", p.features.match.one_way_when_unreliable},
              {"ratio", p.features.match.ratio},
              {"tuple_test", p.features.match.tuple_test},
              {"max_correspondences", p.features.match.max_correspondences},
              {"max_keypoints", p.features.max_keypoints}}},
            {"coarse",
             {{"method", toString(p.coarse)},
              {"noise_bound_m", p.tls.noise_bound_m},
              {"max_clique_time_s", p.tls.max_clique_time_s},
              {"gnc_factor", p.tls.gnc.factor},
              {"gnc_max_iterations", p.tls.gnc.max_iterations},
              {"gnc_cost_threshold", p.tls.gnc.cost_threshold},
              {"estimate_scale", p.tls.estimate_scale},
              {"min_inliers", p.tls.min_inliers},
              {"turbo", {{"compatibility_m", p.turbo.compatibility_m}, {"pivots", p.turbo.pivots},
                         {"inlier_threshold_m", p.turbo.inlier_threshold_m}}},
              {"ransac", {{"iterations", p.ransac.iterations}, {"inlier_distance_m", p.ransac.inlier_distance_m},
                          {"min_sample_distance_m", p.ransac.min_sample_distance_m},
                          {"edge_similarity", p.ransac.edge_similarity}, {"seed", p.ransac.seed}}},
              {"fgr", {{"division_factor", p.fgr.division_factor}, {"iterations", p.fgr.iterations},
                       {"max_correspondence_m", p.fgr.max_correspondence_m}}}}},
            {"fine",
             {{"method", p.fine_enabled ? toString(p.fine.method) : "none"},
              {"voxel_resolution_m", p.fine.voxel_resolution_m},
              {"max_correspondence_m", p.fine.max_correspondence_m},
              {"max_iterations", p.fine.max_iterations},
              {"covariance_neighbours", p.fine.covariance_neighbours},
              {"downsample_voxel_m", p.fine_voxel_m}}},
            {"fitness_distance_m", p.fitness_distance_m},
            {"min_fitness", p.min_fitness},
            {"retry", {{"enabled", p.retry.enabled}, {"max_attempts", p.retry.max_attempts}}},
            {"constraint",
             {{"normal_neighbours", p.constraint.normal_neighbours},
              {"min_held_share", p.constraint.min_held_share},
              {"min_kept_ratio", p.constraint.min_kept_ratio}}},
            {"turns",
             {{"enabled", p.turns.enabled},
              {"min_share_gain", p.turns.min_share_gain},
              {"min_fitness_gain", p.turns.min_fitness_gain},
              {"min_fitness_gain_after_turn", p.turns.min_fitness_gain_after_turn},
              {"doubt_share_margin", p.turns.doubt_share_margin},
              {"doubt_fitness_margin", {p.turns.doubt_fitness_margin_min, p.turns.doubt_fitness_margin}},
              {"max_profile_shift_m", p.turns.max_profile_shift_m},
              {"max_candidates", p.turns.max_candidates},
              {"max_doubt_candidates", p.turns.max_doubt_candidates}}}};
}

const PipelineParams& parametersUsed(const RegistrationResult& result, const PipelineParams& asked) {
    return result.parameters_used ? *result.parameters_used : asked;
}

nlohmann::json toJson(const ScaleChoice& choice) {
    const auto cloud = [](const CloudScale& c) {
        return nlohmann::json{{"points", c.points}, {"spacing_m", c.spacing_m}, {"noise_m", c.noise_m},
                              {"extents_m", {c.extents_m.x(), c.extents_m.y(), c.extents_m.z()}}};
    };
    nlohmann::json j = {{"mode", choice.mode}, {"voxel_factor", choice.voxel_factor}, {"factor", choice.factor}, {"voxel_m", choice.voxel_m},
                        {"explanation", choice.explanation.text()}, {"explanation_message", toJson(choice.explanation)}};
    if (choice.measured) {
        j["source"] = cloud(choice.source);
        j["target"] = cloud(choice.target);
        j["bound_by"] = choice.bound_by;
        j["noise_fitness_distance_m"] = choice.noise_fitness_distance_m;
    }
    return j;
}

namespace {

// Retries' attempts (empty without retries); "chosen" marks the one the result is.
nlohmann::json attemptsJson(const RegistrationResult& r) {
    nlohmann::json out = nlohmann::json::array();
    for (std::size_t i = 0; i < r.attempts.size(); ++i) {
        const auto& a = r.attempts[i];
        out.push_back({{"change", a.change.text()}, {"change_message", toJson(a.change)}, {"status", a.status}, {"fitness", a.fitness},
                       {"voxel_m", a.voxel_m}, {"seconds", a.seconds}, {"reason", a.reason.text()},
                       {"reason_message", toJson(a.reason)}, {"chosen", static_cast<int>(i) == r.chosen_attempt}});
    }
    return out;
}

}  // namespace

namespace {

nlohmann::json turnsJson(const RegistrationResult::TurnCheck& t) {
    if (!t.search.searched) return nullptr;
    nlohmann::json candidates = nlohmann::json::array();
    for (std::size_t i = 0; i < t.search.candidates.size(); ++i) {
        const TurnCandidate& c = t.search.candidates[i];
        candidates.push_back({{"angle_deg", c.angle_deg},
                              {"axis", {c.axis.x(), c.axis.y(), c.axis.z()}},
                              {"share", c.share},
                              {"refined_fitness", i < t.refined_fitness.size() ? nlohmann::json(t.refined_fitness[i]) : nlohmann::json(nullptr)}});
    }
    nlohmann::json j = {{"centre_m", {t.search.centre_m.x(), t.search.centre_m.y(), t.search.centre_m.z()}},
                        {"result_share", t.search.result_share},
                        {"best_share", t.search.best_share},
                        {"candidates", candidates},
                        {"taken", t.taken >= 0 ? nlohmann::json(t.taken) : nlohmann::json(nullptr)},
                        {"turns_taken", t.turns_taken},
                        {"alike", t.alike >= 0 ? nlohmann::json(t.alike) : nlohmann::json(nullptr)}};
    if (t.taken >= 0) {
        j["fitness_before"] = t.fitness_before;
        j["transform_before"] = toJson(t.transform_before);
    }
    return j;
}

}  // namespace

nlohmann::json toJson(const RegistrationResult& r, const PipelineParams& asked) {
    const PipelineParams& params = parametersUsed(r, asked);
    nlohmann::json timings = nlohmann::json::object();
    for (const auto& t : r.timings) timings[t.stage] = t.seconds;
    timings["total"] = r.total_seconds;
    nlohmann::json history = nlohmann::json::array();
    for (const auto& h : r.fine_history) history.push_back({{"cost", h.cost}, {"inliers", h.inliers}, {"step", h.step_norm}});
    return {{"schema", "mrcompare.registration/1"},
            {"transform", toJson(r.transform)},
            {"coarse_transform", toJson(r.coarse_transform)},
            {"verdict", {{"valid", r.validity.valid},
                         {"status", verdictStatus(r.validity)},
                         {"reasons", englishTexts(r.validity.reasons)},
                         {"reason_messages", toJson(r.validity.reasons)}}},
            {"metrics",
             {{"fitness", r.fitness},
              {"inlier_rmse_m", r.inlier_rmse_m},
              {"fitness_distance_m", params.fitness_distance_m},
              {"correspondences", r.correspondences},
              {"coarse_inliers", r.coarse_inliers},
              {"max_clique", r.tls.max_clique},
              {"max_clique_exact", r.tls.clique_exact},
              {"tau_used", r.tau_used},
              {"constraint",
               r.constraint.judged
                   ? nlohmann::json{{"held_share", r.constraint.held_share},
                                    {"weakest_direction", {r.constraint.weakest_direction.x(), r.constraint.weakest_direction.y(),
                                                           r.constraint.weakest_direction.z()}},
                                    {"kept_ratio", r.constraint.kept_ratio},
                                    {"kept_direction", {r.constraint.kept_direction.x(), r.constraint.kept_direction.y(),
                                                        r.constraint.kept_direction.z()}},
                                    {"best_shift_m", {r.constraint.best_shift_m.x(), r.constraint.best_shift_m.y(),
                                                      r.constraint.best_shift_m.z()}},
                                    {"shifted_share", r.constraint.shifted_share},
                                    {"unshifted_share", r.constraint.unshifted_share},
                                    {"refined_shift_fitness", r.constraint.refined_shift_fitness >= 0
                                                                  ? nlohmann::json(r.constraint.refined_shift_fitness)
                                                                  : nlohmann::json(nullptr)},
                                    {"shift_taken", r.constraint.shift_taken}}
                   : nlohmann::json(nullptr)},
              {"turns", turnsJson(r.turns)}}},
            {"counts",
             {{"source_points", r.source_points},
              {"source_after_filters", r.source_after_filters},
              {"source_outside_crop", r.source_outside_crop},
              {"target_points", r.target_points},
              {"target_after_filters", r.target_after_filters},
              {"source_keypoints", r.source_keypoints},
              {"target_keypoints", r.target_keypoints},
              {"source_described_keypoints", r.described_keypoints.first},
              {"target_described_keypoints", r.described_keypoints.second}}},
            {"timings_s", timings},
            {"fine_timings_s", {{"preparation", r.fine_preparation_seconds}, {"iterations", r.fine_iteration_seconds}}},
            {"parameters", toJson(params)},
            {"scale", toJson(r.scale)},
            {"attempts", attemptsJson(r)},
            {"fine_history", history}};
}

}  // namespace mrc::registration
