// A 3D Gaussian Splatting reconstruction: what splatfacto, INRIA 3DGS, Postshot, Scaniverse and
// SuperSplat produce. Stored the way the formats store it (log scales, opacity logits, SH
// coefficients) so a load-save round trip is lossless; accessors give the activated values.
#pragma once

#include "mrc/util/large_array.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace mrc {

// Axis convention of the frame a reconstruction's coordinates are given in.
enum class AxisConvention {
    Unknown,
    RDF,    // x right, y down, z forward: COLMAP/OpenCV cameras; INRIA 3DGS PLY
    RUB,    // x right, y up, z back: OpenGL; what the SPZ specification states
    Unity,  // x right, y up, z forward, left-handed
};
const char* toString(AxisConvention convention);
AxisConvention axisConventionFromString(const std::string& name);  // throws ParameterError

// Number of spherical-harmonics coefficients per colour channel beyond the DC term.
constexpr int shRestCoefficientCount(int degree) { return (degree + 1) * (degree + 1) - 1; }
// Degree for a count of f_rest values per channel (0, 3, 8, 15); -1 when the count is not valid.
int shDegreeForRestCount(int rest_per_channel);

constexpr float kShC0 = 0.28209479177387814f;  // Y_0^0, the DC basis function

inline float sigmoid(float x) { return 1.0f / (1.0f + std::exp(-x)); }
inline float logit(float p) { return std::log(p / (1.0f - p)); }

class GaussianCloud {
public:
    // Per-splat arrays, all contiguous.
    FloatArray means;           // 3 per splat, x y z
    FloatArray log_scales;      // 3 per splat, natural log of the per-axis standard deviation σ
    FloatArray rotations;       // 4 per splat, unit quaternion in (w, x, y, z) order
    FloatArray opacity_logits;  // 1 per splat, alpha = sigmoid(logit)
    FloatArray sh_dc;           // 3 per splat, RGB DC coefficients; colour = 0.5 + C0 * dc
    // Higher SH bands: per splat, coefficient-major with the RGB channel innermost:
    //   sh_rest[(i * K + k) * 3 + c], K = shRestCoefficientCount(sh_degree), k = 0 is band 1, m = -1.
    // (INRIA PLY stores f_rest channel-major, f_rest[c * K + k]; loaders and writers convert.)
    FloatArray sh_rest;
    int sh_degree = 0;  // 0..3

    AxisConvention convention = AxisConvention::Unknown;
    // 2D Gaussian (surfel) files carry two scales; the third log scale is then -infinity (σ = 0).
    bool surfels = false;
    // Mip-Splatting style "antialiased" rendering requested by the file (Postshot, Brush).
    bool antialiased = false;
    std::vector<std::string> comments;  // header comments from the source file, kept for writers

    std::size_t size() const { return opacity_logits.size(); }
    bool empty() const { return opacity_logits.empty(); }
    int shRestPerChannel() const { return shRestCoefficientCount(sh_degree); }

    void resize(std::size_t n, int degree);

    Eigen::Map<const Eigen::Vector3f> mean(std::size_t i) const { return Eigen::Map<const Eigen::Vector3f>(&means[3 * i]); }
    Eigen::Vector3f sigma(std::size_t i) const {
        return Eigen::Vector3f(std::exp(log_scales[3 * i]), std::exp(log_scales[3 * i + 1]), std::exp(log_scales[3 * i + 2]));
    }
    float alpha(std::size_t i) const { return sigmoid(opacity_logits[i]); }
    Eigen::Quaternionf rotation(std::size_t i) const {
        return Eigen::Quaternionf(rotations[4 * i], rotations[4 * i + 1], rotations[4 * i + 2], rotations[4 * i + 3]);
    }
    // Base colour (SH band 0 only), not clamped.
    Eigen::Vector3f dcColor(std::size_t i) const {
        return Eigen::Vector3f(0.5f + kShC0 * sh_dc[3 * i], 0.5f + kShC0 * sh_dc[3 * i + 1], 0.5f + kShC0 * sh_dc[3 * i + 2]);
    }
    float shRest(std::size_t i, int k, int channel) const {
        return sh_rest[(i * static_cast<std::size_t>(shRestPerChannel()) + k) * 3 + channel];
    }
    // ρ = min σ / max σ in (0, 1]; for surfels the two in-plane axes are compared.
    float anisotropy(std::size_t i) const;
    // Covariance Σ = R S² Rᵀ in the cloud's frame.
    Eigen::Matrix3f covariance(std::size_t i) const;

    // Sets splat i from activated values: linear σ per axis, alpha in (0, 1), base colour in 0..1
    // (its DC coefficients; higher bands untouched).
    void setSplat(std::size_t i, const Eigen::Vector3d& mean, const Eigen::Quaterniond& rotation, const Eigen::Vector3d& sigma,
                  double alpha, const Eigen::Vector3d& colour);

    // Keeps splat i where keep[i] != 0, preserving order, in place (keep.size() == size()).
    void compact(std::span<const std::uint8_t> keep);

    void validate() const;  // throws mrc::Error when array sizes disagree
    std::size_t memoryBytes() const;
};

// Converts between RDF (PLY, COLMAP) and RUB (OpenGL, the SPZ specification): a half turn about x,
// (x, y, z) -> (x, -y, -z), applied to means, rotations and the SH coefficients whose basis
// functions change sign. The map is its own inverse; `convention` is swapped accordingly.
void flipRdfRub(GaussianCloud& cloud);

}  // namespace mrc
