// The source filters of one reconstruction, recomputed live as the user moves the controls: the
// base filters (radius crop about the origin, voxel-hash density, opacity) when their settings
// change, then the anisotropy threshold τ — a lookup in a sorted index, cheap enough for every
// slider step on a million splats.
#pragma once

#include "mrc/filters/filters.h"
#include "mrc/model/gaussian_cloud.h"

#include <Eigen/Geometry>

#include <memory>
#include <optional>
#include <vector>

namespace mrc::studio {

// Defaults as registration::PipelineParams::SourceFilters (the paper's), switched off until asked.
// Positions are in the reconstruction's own frame, where the paper's crop is about the origin.
struct BaseFilterSettings {
    bool crop = false;
    double crop_radius_m = 10.0;
    Eigen::Vector3d crop_centre_m = Eigen::Vector3d::Zero();
    bool box = false;  // box region of interest
    Eigen::AlignedBox3d box_m{Eigen::Vector3d::Constant(-1.0), Eigen::Vector3d::Constant(1.0)};
    bool density = false;
    double density_cell_m = 0.2;
    int density_min_points = 3;
    double min_opacity = 0.0;  // 0 = off
};

// Everything the Filters panel holds for one reconstruction; kept with the asset and its project.
struct FilterSettings {
    BaseFilterSettings base;
    std::optional<double> tau;  // nullopt = auto (median ρ)
    int removed_effect = 1;     // 0 hide, 1 dim, 2 highlight in red
    bool colour_by_rho = false;
    // Whether the view shows the filters at all: off until the user turns a filter on, so a
    // reconstruction opens as it was captured.
    bool preview = false;
};

bool sameSettings(const FilterSettings& a, const FilterSettings& b);

struct LiveFilterResult {
    std::size_t kept = 0, total = 0;
    float tau_used = 1.0f;
    double milliseconds = 0.0;  // this update's filter time
};

class LiveSourceFilters {
public:
    explicit LiveSourceFilters(std::shared_ptr<const GaussianCloud> cloud, const BaseFilterSettings& settings = {});

    void setBase(const BaseFilterSettings& settings);  // reruns the base filters and rebuilds the τ index
    const BaseFilterSettings& base() const { return base_; }

    // τ in [1e-7, 1], or nullopt for the median ρ of what the base filters kept. `removed` gets one
    // entry per splat, 1 where a filter removed it.
    LiveFilterResult apply(std::optional<float> tau, std::vector<std::uint8_t>& removed) const;

    const filters::AnisotropyIndex& index() const { return *index_; }
    const GaussianCloud& cloud() const { return *cloud_; }

private:
    std::shared_ptr<const GaussianCloud> cloud_;
    BaseFilterSettings base_;
    std::unique_ptr<filters::AnisotropyIndex> index_;
    bool nothing_left_ = false;
};

}  // namespace mrc::studio
