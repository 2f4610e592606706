// Per-frame splat preparation shared by the CPU reference and the GL renderer: projection,
// colour and opacity of every splat for one view, and the back-to-front order.
#pragma once

#include "mrc/model/gaussian_cloud.h"
#include "mrc/render/camera.h"
#include "mrc/render/splat_math.h"
#include "mrc/render/splat_style.h"

#include <vector>

namespace mrc::render::detail {

struct PreparedSplat {
    ProjectedSplat projected;
    Eigen::Vector3f colour;
    float opacity = 0.0f;
};

// The splat's colour under `style` for a camera at `eye_in_model` (the cloud's frame).
Eigen::Vector3f styledColour(const GaussianCloud& cloud, std::size_t i, const SplatStyle& style, const Eigen::Vector3f& eye_in_model);
// The same before the mask's effect.
Eigen::Vector3f unmaskedColour(const GaussianCloud& cloud, std::size_t i, const SplatStyle& style, const Eigen::Vector3f& eye_in_model);
// Opacity after the mask (hidden: 0, dimmed: × dim_opacity).
float styledOpacity(const GaussianCloud& cloud, std::size_t i, const SplatStyle& style);

void checkStyle(std::size_t splat_count, const SplatStyle& style);  // throws ParameterError

}  // namespace mrc::render::detail
