// How splats are coloured and masked, the same for the GL renderer and the CPU reference.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace mrc::render {

enum class ColourMode {
    Sh,      // spherical harmonics from the view direction (what the reconstruction looks like)
    Scalar,  // a colour ramp over a per-splat value (anisotropy ρ, residual distance, kept/removed)
    Tint,    // one colour for all, shaded by opacity only
};

// What happens to masked splats (a filter's removed set): hidden, dimmed, or drawn in one colour.
enum class MaskEffect { Hide, Dim, Highlight };

struct SplatStyle {
    ColourMode mode = ColourMode::Sh;
    std::vector<float> scalar;                  // one per splat in Scalar mode
    float scalar_min = 0.0f, scalar_max = 1.0f; // mapped to the ramp's ends (values clamped)
    Eigen::Vector3f tint{0.85f, 0.55f, 0.2f};
    std::vector<std::uint8_t> mask;             // one per splat, non-zero = masked; empty = none
    MaskEffect mask_effect = MaskEffect::Hide;
    float dim_opacity = 0.1f;                   // opacity factor of dimmed splats (their colour: dimmedColour)
    float opacity = 1.0f;                       // factor on every splat's opacity (see-through overlays)
    Eigen::Vector3f highlight{0.9f, 0.15f, 0.1f};  // colour of highlighted splats
};

// What a dimmed splat's colour becomes: grey at 60 % of its luminance, so removed splats read as
// ghosts even where tens of them stack up in a pixel (their opacity alone is not enough). GLSL mirrors it.
Eigen::Vector3f dimmedColour(const Eigen::Vector3f& colour);

// The ramp of Scalar mode (viridis-like, dark blue to yellow), t in [0, 1]; GLSL mirrors it.
Eigen::Vector3f colourRamp(float t);

}  // namespace mrc::render
