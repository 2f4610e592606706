// LDR-FLIP (Andersson, Nilsson, Akenine-Möller, Oskarsson, Åström, Fairchild: "FLIP: A Difference
// Evaluator for Alternating Images", HPG 2020), written from the paper: the perceived difference
// of a test image against a reference at a viewing distance, per pixel in 0 (none) .. 1.
//  - Colour: both images from sRGB to linear RGB to YCxCz (linearised CIELAB, D65 white of RGB
//    (1, 1, 1)); each channel filtered by its contrast sensitivity function (sums of Gaussians in
//    visual degrees: achromatic a1 1, b1 0.0047; red-green a1 1, b1 0.0053; blue-yellow a1 34.1,
//    b1 0.04, a2 13.5, b2 0.025), back to linear RGB clamped to 0..1, to CIELAB with Hunt's
//    adjustment (a*, b* scaled by 0.01 L*), then the HyAB distance, raised to qc = 0.7 and
//    redistributed: below pc = 0.4 of the largest (green against blue) it maps linearly onto
//    0..pt = 0.95, above onto pt..1.
//  - Features: edges and points of the normalised luminance Y/Yn, found with Gaussian first and
//    second derivatives (σ = 0.5 · 0.082° in pixels, positive and negative weights each summing to
//    1); the larger difference of their magnitudes, (ΔF / √2)^0.5.
//  - The error: ΔEc^(1 − ΔEf). Borders repeat the edge pixel.
// On ../shared/data/images/metrics/ it gives NVIDIA's FLIP tool's means to 4e-6.
#pragma once

#include "mrc/model/triangle_mesh.h"

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

namespace mrc::metrics {

struct FlipParams {
    // Pixels per degree of visual angle: FLIP's default, a 0.7 m wide 3840-pixel display seen
    // from 0.7 m (0.7 · 3840 / 0.7 · π / 180 = 67.02).
    double pixels_per_degree = 3840.0 * M_PI / 180.0;
};

struct FlipResult {
    double mean = 0.0;  // over the pixels compared
    int width = 0, height = 0;
    std::vector<float> error;  // each pixel's FLIP in 0..1, rows top to bottom
};

// A reference image prepared once (its filtered colours and features, about half of FLIP's work)
// for comparing several test images against it: the renders of several reconstructions of one view.
class FlipReference {
  public:
    FlipReference(const Image& reference, const FlipParams& params = {});  // throws ParameterError
    FlipResult compare(const Image& test, const std::vector<std::uint8_t>* mask = nullptr) const;

  private:
    std::shared_ptr<const struct FlipPlanes> planes_;
};

// Throws ParameterError for images of different sizes or channels, or a non-positive ppd.
// `mask` (optional, width × height, non-zero = compared): the mean over the pixels it keeps
// (the filters still see the whole image).
FlipResult flip(const Image& reference, const Image& test, const FlipParams& params = {},
                const std::vector<std::uint8_t>* mask = nullptr);

}  // namespace mrc::metrics
