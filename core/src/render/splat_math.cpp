#include "mrc/render/splat_math.h"

#include "mrc/model/sh_basis.h"

#include "mrc/render/splat_style.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace mrc::render {

ProjectedSplat projectSplat(const Eigen::Vector3f& mean, const Eigen::Matrix3f& covariance, const Eigen::Matrix4f& model_view,
                            const Eigen::Matrix4f& projection, float viewport_width, float viewport_height, bool antialiased) {
    ProjectedSplat out;
    const Eigen::Vector4f t = model_view * mean.homogeneous();
    const float depth = -t.z();
    if (!(depth > kNearDepth)) return out;
    const Eigen::Vector4f clip = projection * t;
    if (!(clip.w() > 0.0f)) return out;
    const float fx = 0.5f * viewport_width * projection(0, 0), fy = 0.5f * viewport_height * projection(1, 1);

    // The Jacobian of the perspective at the centre, with x/z and y/z held inside 1.3x the frustum
    // so that splats far off-screen do not blow up.
    const float p02 = projection(0, 2), p12 = projection(1, 2);
    const float xz = std::clamp(t.x() / depth, (-kFrustumClamp + p02) / projection(0, 0), (kFrustumClamp + p02) / projection(0, 0));
    const float yz = std::clamp(t.y() / depth, (-kFrustumClamp + p12) / projection(1, 1), (kFrustumClamp + p12) / projection(1, 1));
    Eigen::Matrix<float, 2, 3> jacobian;
    jacobian << fx / depth, 0.0f, fx * xz / depth, 0.0f, fy / depth, fy * yz / depth;
    const Eigen::Matrix3f w = model_view.topLeftCorner<3, 3>();
    const Eigen::Matrix<float, 2, 3> jw = jacobian * w;
    Eigen::Matrix2f cov = jw * covariance * jw.transpose();
    const float det_unfiltered = cov.determinant();
    cov(0, 0) += kLowPassPixels;
    cov(1, 1) += kLowPassPixels;
    const float det = cov.determinant();
    if (!(det > 0.0f)) return out;
    out.conic = Eigen::Vector3f(cov(1, 1) / det, -cov(0, 1) / det, cov(0, 0) / det);
    const float mid = 0.5f * (cov(0, 0) + cov(1, 1));
    const float lambda = mid + std::sqrt(std::max(0.1f, mid * mid - det));
    out.radius = std::ceil(kExtentSigmas * std::sqrt(lambda));
    out.centre = Eigen::Vector2f(0.5f * viewport_width * (clip.x() / clip.w() + 1.0f),
                                 0.5f * viewport_height * (clip.y() / clip.w() + 1.0f));
    out.depth = depth;
    out.opacity_scale = antialiased ? std::sqrt(std::max(det_unfiltered, 0.0f) / det) : 1.0f;
    out.visible = out.centre.x() + out.radius > 0.0f && out.centre.x() - out.radius < viewport_width &&
                  out.centre.y() + out.radius > 0.0f && out.centre.y() - out.radius < viewport_height;
    return out;
}

Eigen::Vector3f shColour(int degree, const float* dc, const float* rest, const Eigen::Vector3f& d) {
    constexpr float c0 = 0.28209479177387814f;
    const std::array<float, 15> basis = shBasis(degree, d);
    const int k_count = (degree + 1) * (degree + 1) - 1;
    Eigen::Vector3f colour;
    for (int c = 0; c < 3; ++c) {
        float v = 0.5f + c0 * dc[c];
        for (int k = 0; k < k_count; ++k) v += basis[k] * rest[k * 3 + c];
        colour[c] = std::max(0.0f, v);
    }
    return colour;
}

Eigen::Vector3f dimmedColour(const Eigen::Vector3f& colour) {
    return Eigen::Vector3f::Constant(0.6f * colour.dot(Eigen::Vector3f(0.2126f, 0.7152f, 0.0722f)));
}

Eigen::Vector3f colourRamp(float t) {
    static const std::array<Eigen::Vector3f, 5> stops = {Eigen::Vector3f(0.267f, 0.005f, 0.329f), Eigen::Vector3f(0.231f, 0.322f, 0.545f),
                                                         Eigen::Vector3f(0.129f, 0.569f, 0.553f), Eigen::Vector3f(0.369f, 0.788f, 0.384f),
                                                         Eigen::Vector3f(0.992f, 0.906f, 0.145f)};
    const float s = std::clamp(std::isfinite(t) ? t : 0.0f, 0.0f, 1.0f) * 4.0f;
    const int i = std::min(static_cast<int>(s), 3);
    return stops[i] + (stops[i + 1] - stops[i]) * (s - static_cast<float>(i));
}

}  // namespace mrc::render
