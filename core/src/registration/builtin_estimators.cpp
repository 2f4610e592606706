// The built-in coarse and fine estimators as registry components, so the CLI, the studio and
// plugins see them the same way (name, description, typed parameters with units and defaults).
#include "mrc/plugin/registry.h"
#include "mrc/registration/fine.h"
#include "mrc/registration/tls_clique.h"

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
    for (FineMethod m : {FineMethod::Vgicp, FineMethod::Gicp, FineMethod::IcpPointToPoint, FineMethod::IcpPointToPlane})
        registry.add(std::shared_ptr<const plugin::FineEstimator>(std::make_shared<FineComponent>(m)));
}

}  // namespace mrc::registration
