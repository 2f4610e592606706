#include "splat_prepare.h"

#include "mrc/util/error.h"

namespace mrc::render::detail {

Eigen::Vector3f styledColour(const GaussianCloud& cloud, std::size_t i, const SplatStyle& style, const Eigen::Vector3f& eye_in_model) {
    const bool masked = !style.mask.empty() && style.mask[i];
    if (style.mask_effect == MaskEffect::Highlight && masked) return style.highlight;
    const Eigen::Vector3f colour = unmaskedColour(cloud, i, style, eye_in_model);
    return masked && style.mask_effect == MaskEffect::Dim ? dimmedColour(colour) : colour;
}

Eigen::Vector3f unmaskedColour(const GaussianCloud& cloud, std::size_t i, const SplatStyle& style, const Eigen::Vector3f& eye_in_model) {
    switch (style.mode) {
        case ColourMode::Scalar: {
            const float span = style.scalar_max - style.scalar_min;
            return colourRamp(span != 0.0f ? (style.scalar[i] - style.scalar_min) / span : 0.0f);
        }
        case ColourMode::Tint: return style.tint;
        case ColourMode::Sh: break;
    }
    const Eigen::Vector3f direction = (cloud.mean(i) - eye_in_model).normalized();
    const int k = cloud.shRestPerChannel();
    const float* rest = k ? &cloud.sh_rest[i * static_cast<std::size_t>(k) * 3] : nullptr;
    return shColour(cloud.sh_degree, &cloud.sh_dc[3 * i], rest, direction);
}

float styledOpacity(const GaussianCloud& cloud, std::size_t i, const SplatStyle& style) {
    const float alpha = cloud.alpha(i) * style.opacity;
    if (style.mask.empty() || !style.mask[i] || style.mask_effect == MaskEffect::Highlight) return alpha;
    return style.mask_effect == MaskEffect::Hide ? 0.0f : alpha * style.dim_opacity;
}

void checkStyle(std::size_t splat_count, const SplatStyle& style) {
    if (style.mode == ColourMode::Scalar && style.scalar.size() != splat_count)
        throw ParameterError("scalar colour mode needs one value per splat (" + std::to_string(splat_count) + "), got " +
                             std::to_string(style.scalar.size()));
    if (!style.mask.empty() && style.mask.size() != splat_count)
        throw ParameterError("the splat mask needs one entry per splat (" + std::to_string(splat_count) + "), got " +
                             std::to_string(style.mask.size()));
    if (!(style.dim_opacity >= 0.0f && style.dim_opacity <= 1.0f)) throw ParameterError("dim opacity must be in [0, 1]");
    if (!(style.opacity >= 0.0f && style.opacity <= 1.0f)) throw ParameterError("splat opacity factor must be in [0, 1]");
}

}  // namespace mrc::render::detail
