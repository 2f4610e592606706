// The splat model shared by the CPU reference and the GL shaders (resources/shaders/splat.vert
// mirrors projectSplat line for line): EWA projection of Σ = R S² Rᵀ with a frustum-clamped
// Jacobian and a 0.3-pixel low-pass dilation, a 3σ square extent, and spherical-harmonic colour.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>

namespace mrc::render {

constexpr float kLowPassPixels = 0.3f;      // added to the 2D covariance's diagonal (3DGS)
constexpr float kFrustumClamp = 1.3f;       // the Jacobian's x/z, y/z clamp, in NDC units (3DGS)
constexpr float kExtentSigmas = 3.0f;       // the quad covers ±3σ of the larger 2D axis
constexpr float kMinAlpha = 1.0f / 255.0f;  // fragments below are skipped
constexpr float kMaxAlpha = 0.99f;
constexpr float kNearDepth = 0.01f;         // splats closer than this (m) are culled, as 3DGS does at 0.2 NDC

struct ProjectedSplat {
    bool visible = false;
    Eigen::Vector2f centre;   // window coordinates, pixels (origin bottom-left of the viewport)
    Eigen::Vector3f conic;    // inverse 2D covariance (a, b, c): power = -0.5 (a dx² + c dy²) - b dx dy
    float radius = 0.0f;      // half side of the square extent, pixels
    float depth = 0.0f;       // eye-space depth along -z, m
    float opacity_scale = 1.0f;  // √(det Σ / det(Σ + 0.3 I)) in the antialiased variant, else 1
};

// `model_view` maps the splat's frame to eye space (its 3x3 part may carry a scale);
// `covariance` is Σ in the splat's frame; `projection` and the viewport size as in View.
ProjectedSplat projectSplat(const Eigen::Vector3f& mean, const Eigen::Matrix3f& covariance, const Eigen::Matrix4f& model_view,
                            const Eigen::Matrix4f& projection, float viewport_width, float viewport_height, bool antialiased);

// Gaussian weight of a pixel offset (dx, dy) from the centre; alpha = min(0.99, opacity * this).
inline float gaussianFalloff(const Eigen::Vector3f& conic, float dx, float dy) {
    const float power = -0.5f * (conic.x() * dx * dx + conic.z() * dy * dy) - conic.y() * dx * dy;
    return power > 0.0f ? 0.0f : std::exp(power);
}

// max(0, 0.5 + C0·dc + Σ bands) for a unit direction from the camera to the splat in the splat's
// frame; `rest` is K×3 (K = (degree+1)² - 1), band-major as in GaussianCloud::sh_rest.
Eigen::Vector3f shColour(int degree, const float* dc, const float* rest, const Eigen::Vector3f& direction);

}  // namespace mrc::render
