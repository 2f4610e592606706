// The built-in coarse and fine estimators as registry components, so the CLI, the studio and
// plugins see them the same way (name, description, typed parameters with units and defaults).
#include "mrc/plugin/registry.h"
#include "mrc/registration/coarse.h"
#include "mrc/registration/fine.h"
#include "mrc/registration/tls_clique.h"

#include <functional>

namespace mrc::registration {

namespace {

using plugin::ParameterSpec;
using plugin::ParameterType;

class TlsCliqueComponent final : public plugin::CoarseEstimator {
public:
    std::string name() const override { return "tls-clique"; }
    std::string description() const override {
        return "TEASER++-style: maximum clique of pairwise-consistent matches, GNC-TLS rotation, voted translation";
    }
    std::vector<ParameterSpec> parameters() const override {
        const TlsCliqueParams d;
        return {{"noise_bound_m", ParameterType::Double, "Largest error of an inlier correspondence", "m", d.noise_bound_m, 1e-6, 100.0},
                {"max_clique_time_s", ParameterType::Double, "Time budget of the exact maximum-clique search", "s",
                 d.max_clique_time_s, 0.0, 600.0},
                {"gnc_factor", ParameterType::Double, "GNC continuation factor", "", d.gnc.factor, 1.0001, 10.0},
                {"gnc_max_iterations", ParameterType::Int, "GNC iterations at most", "", std::int64_t{d.gnc.max_iterations}, 1.0, 10000.0},
                {"gnc_cost_threshold", ParameterType::Double, "GNC stops when the cost changes less", "", d.gnc.cost_threshold, 0.0, 1.0},
                {"estimate_scale", ParameterType::Bool, "Estimate a scale as well (similarity)", "", d.estimate_scale},
                {"min_inliers", ParameterType::Int, "Fewer inliers make the result invalid", "", std::int64_t(d.min_inliers), 3.0, 1e9}};
    }
    CoarseEstimate estimate(const Correspondences& c, const plugin::ParameterValues& v) const override {
        const auto specs = parameters();
        TlsCliqueParams p;
        p.noise_bound_m = v.getDouble(specs, "noise_bound_m");
        p.max_clique_time_s = v.getDouble(specs, "max_clique_time_s");
        p.gnc.factor = v.getDouble(specs, "gnc_factor");
        p.gnc.max_iterations = static_cast<int>(v.getInt(specs, "gnc_max_iterations"));
        p.gnc.cost_threshold = v.getDouble(specs, "gnc_cost_threshold");
        p.estimate_scale = v.getBool(specs, "estimate_scale");
        p.min_inliers = static_cast<std::size_t>(v.getInt(specs, "min_inliers"));
        return estimateTlsClique(c, p);
    }
};

// A coarse estimator whose parameters are plain doubles/ints of a Params struct.
template <typename Params>
class SimpleCoarseComponent final : public plugin::CoarseEstimator {
public:
    using Bind = std::function<void(Params&, const plugin::ParameterValues&, const std::vector<ParameterSpec>&)>;
    using Run = std::function<CoarseEstimate(const Correspondences&, const Params&)>;
    SimpleCoarseComponent(std::string name, std::string description, std::vector<ParameterSpec> specs, Bind bind, Run run)
        : name_(std::move(name)), description_(std::move(description)), specs_(std::move(specs)), bind_(std::move(bind)),
          run_(std::move(run)) {}
    std::string name() const override { return name_; }
    std::string description() const override { return description_; }
    std::vector<ParameterSpec> parameters() const override { return specs_; }
    CoarseEstimate estimate(const Correspondences& c, const plugin::ParameterValues& v) const override {
        Params p;
        bind_(p, v, specs_);
        return run_(c, p);
    }

private:
    std::string name_, description_;
    std::vector<ParameterSpec> specs_;
    Bind bind_;
    Run run_;
};

class FineComponent final : public plugin::FineEstimator {
public:
    explicit FineComponent(FineMethod method) : method_(method) {}
    std::string name() const override { return toString(method_); }
    std::string description() const override {
        switch (method_) {
            case FineMethod::IcpPointToPoint: return "ICP, point to point";
            case FineMethod::IcpPointToPlane: return "ICP, point to plane (needs target normals)";
            case FineMethod::Gicp: return "Generalized ICP (plane-to-plane covariances, k nearest neighbours)";
            case FineMethod::Vgicp: return "Voxelized GICP (target as voxel distributions)";
        }
        return "";
    }
    std::vector<ParameterSpec> parameters() const override {
        const FineParams d;
        std::vector<ParameterSpec> specs = {
            {"max_correspondence_m", ParameterType::Double, "Pairs farther apart are ignored", "m", d.max_correspondence_m, 1e-6, 100.0},
            {"max_iterations", ParameterType::Int, "Iterations at most", "", std::int64_t{d.max_iterations}, 1.0, 100000.0}};
        if (method_ == FineMethod::Gicp || method_ == FineMethod::Vgicp)
            specs.push_back({"covariance_neighbours", ParameterType::Int, "k for each point's covariance", "",
                             std::int64_t{d.covariance_neighbours}, 3.0, 1000.0});
        if (method_ == FineMethod::Vgicp)
            specs.push_back({"voxel_resolution_m", ParameterType::Double, "Voxel size of the target distributions", "m",
                             d.voxel_resolution_m, 1e-4, 100.0});
        return specs;
    }
    FineEstimate refine(const PointCloud& source, const PointCloud& target, const Transform& initial,
                        const plugin::ParameterValues& v) const override {
        const auto specs = parameters();
        FineParams p;
        p.method = method_;
        p.max_correspondence_m = v.getDouble(specs, "max_correspondence_m");
        p.max_iterations = static_cast<int>(v.getInt(specs, "max_iterations"));
        if (method_ == FineMethod::Gicp || method_ == FineMethod::Vgicp)
            p.covariance_neighbours = static_cast<int>(v.getInt(specs, "covariance_neighbours"));
        if (method_ == FineMethod::Vgicp) p.voxel_resolution_m = v.getDouble(specs, "voxel_resolution_m");
        return registration::refine(source, target, initial, p);
    }

private:
    FineMethod method_;
};

}  // namespace

void registerBuiltinEstimators(plugin::Registry& registry) {
    registry.add(std::shared_ptr<const plugin::CoarseEstimator>(std::make_shared<TlsCliqueComponent>()));
    const TurboCliqueParams turbo;
    registry.add(std::shared_ptr<const plugin::CoarseEstimator>(std::make_shared<SimpleCoarseComponent<TurboCliqueParams>>(
        "turbo-clique", "TurboReg-style: second-order compatibility, top-K pivots, 3-cliques, batched Kabsch",
        std::vector<ParameterSpec>{
            {"compatibility_m", ParameterType::Double, "Length difference of compatible matches", "m", turbo.compatibility_m, 1e-6, 100.0},
            {"pivots", ParameterType::Int, "Pivot edges tried", "", std::int64_t(turbo.pivots), 1.0, 1e7},
            {"inlier_threshold_m", ParameterType::Double, "Inlier distance of a hypothesis", "m", turbo.inlier_threshold_m, 1e-6, 100.0}},
        [](TurboCliqueParams& p, const plugin::ParameterValues& v, const std::vector<ParameterSpec>& s) {
            p.compatibility_m = v.getDouble(s, "compatibility_m");
            p.pivots = static_cast<std::size_t>(v.getInt(s, "pivots"));
            p.inlier_threshold_m = v.getDouble(s, "inlier_threshold_m");
        },
        [](const Correspondences& c, const TurboCliqueParams& p) { return estimateTurboClique(c, p); })));
    const RansacParams ransac;
    registry.add(std::shared_ptr<const plugin::CoarseEstimator>(std::make_shared<SimpleCoarseComponent<RansacParams>>(
        "ransac", "RANSAC on 3-point samples with edge-length prerejection",
        std::vector<ParameterSpec>{
            {"iterations", ParameterType::Int, "Samples drawn", "", std::int64_t{ransac.iterations}, 1.0, 1e9},
            {"inlier_distance_m", ParameterType::Double, "Inlier distance", "m", ransac.inlier_distance_m, 1e-6, 100.0},
            {"min_sample_distance_m", ParameterType::Double, "Sampled points at least this far apart", "m",
             ransac.min_sample_distance_m, 0.0, 100.0},
            {"edge_similarity", ParameterType::Double, "Prerejection edge-length ratio", "", ransac.edge_similarity, 0.01, 1.0},
            {"seed", ParameterType::Int, "Random seed", "", std::int64_t(ransac.seed), 0.0, 9e18}},
        [](RansacParams& p, const plugin::ParameterValues& v, const std::vector<ParameterSpec>& s) {
            p.iterations = static_cast<int>(v.getInt(s, "iterations"));
            p.inlier_distance_m = v.getDouble(s, "inlier_distance_m");
            p.min_sample_distance_m = v.getDouble(s, "min_sample_distance_m");
            p.edge_similarity = v.getDouble(s, "edge_similarity");
            p.seed = static_cast<std::uint64_t>(v.getInt(s, "seed"));
        },
        [](const Correspondences& c, const RansacParams& p) { return estimateRansac(c, p); })));
    const FgrParams fgr;
    registry.add(std::shared_ptr<const plugin::CoarseEstimator>(std::make_shared<SimpleCoarseComponent<FgrParams>>(
        "fgr", "Fast Global Registration: Geman-McClure with graduated non-convexity",
        std::vector<ParameterSpec>{
            {"division_factor", ParameterType::Double, "GNC division factor", "", fgr.division_factor, 1.0001, 10.0},
            {"iterations", ParameterType::Int, "Iterations", "", std::int64_t{fgr.iterations}, 1.0, 1e6},
            {"max_correspondence_m", ParameterType::Double, "Final kernel scale", "m", fgr.max_correspondence_m, 1e-6, 100.0}},
        [](FgrParams& p, const plugin::ParameterValues& v, const std::vector<ParameterSpec>& s) {
            p.division_factor = v.getDouble(s, "division_factor");
            p.iterations = static_cast<int>(v.getInt(s, "iterations"));
            p.max_correspondence_m = v.getDouble(s, "max_correspondence_m");
        },
        [](const Correspondences& c, const FgrParams& p) { return estimateFgr(c, p); })));
    for (FineMethod m : {FineMethod::Vgicp, FineMethod::Gicp, FineMethod::IcpPointToPoint, FineMethod::IcpPointToPlane})
        registry.add(std::shared_ptr<const plugin::FineEstimator>(std::make_shared<FineComponent>(m)));
}

}  // namespace mrc::registration
