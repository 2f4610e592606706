#include "filters/live_filters.h"

#include <algorithm>
#include <chrono>

namespace mrc::studio {

bool sameSettings(const FilterSettings& a, const FilterSettings& b) {
    const BaseFilterSettings &x = a.base, &y = b.base;
    return x.crop == y.crop && x.crop_radius_m == y.crop_radius_m && x.crop_centre_m == y.crop_centre_m && x.box == y.box &&
           x.box_m.min() == y.box_m.min() && x.box_m.max() == y.box_m.max() && x.density == y.density &&
           x.density_cell_m == y.density_cell_m && x.density_min_points == y.density_min_points && x.min_opacity == y.min_opacity &&
           a.tau == b.tau && a.removed_effect == b.removed_effect && a.colour_by_rho == b.colour_by_rho && a.preview == b.preview;
}

LiveSourceFilters::LiveSourceFilters(std::shared_ptr<const GaussianCloud> cloud, const BaseFilterSettings& settings)
    : cloud_(std::move(cloud)) {
    setBase(settings);
}

void LiveSourceFilters::setBase(const BaseFilterSettings& settings) {
    base_ = settings;
    filters::Indices keep = filters::allIndices(cloud_->size());
    // The filters read an empty list as "all": stop once nothing is left.
    if (settings.crop && !keep.empty())
        keep = filters::sphereCrop(cloud_->means, keep, settings.crop_centre_m.cast<float>(), static_cast<float>(settings.crop_radius_m));
    if (settings.box && !keep.empty())
        keep = filters::boxCrop(cloud_->means, keep, settings.box_m.cast<float>());
    if (settings.density && !keep.empty())
        keep = filters::voxelDensity(cloud_->means, keep, static_cast<float>(settings.density_cell_m), settings.density_min_points);
    if (settings.min_opacity > 0 && !keep.empty())
        keep = filters::opacityAtLeast(*cloud_, keep, static_cast<float>(settings.min_opacity));
    nothing_left_ = keep.empty();
    // An empty list would index every splat (the filters' "all"): index nothing instead.
    static const GaussianCloud kNothing;
    index_ = nothing_left_ ? std::make_unique<filters::AnisotropyIndex>(kNothing, filters::Indices{})
                           : std::make_unique<filters::AnisotropyIndex>(*cloud_, keep);
}

LiveFilterResult LiveSourceFilters::apply(std::optional<float> tau, std::vector<std::uint8_t>& removed) const {
    const auto start = std::chrono::steady_clock::now();
    LiveFilterResult result;
    result.total = cloud_->size();
    if (nothing_left_) {  // the base filters removed everything
        removed.assign(cloud_->size(), 1);
        return result;
    }
    result.tau_used = std::clamp(tau ? *tau : index_->medianRho(), 1e-7f, 1.0f);
    index_->keptMask(result.tau_used, removed);
    for (std::uint8_t& m : removed) m = m ? 0 : 1;
    result.kept = index_->countKept(result.tau_used);
    result.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace mrc::studio
