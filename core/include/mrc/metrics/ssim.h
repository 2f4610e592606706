// Structural similarity as Wang et al. define it (the definitions R, MATLAB and scikit-image
// users cite), on the BT.601 luma of 8-bit images (data range 255):
//  - SSIM (Wang, Bovik, Sheikh, Simoncelli 2004): an 11 × 11 Gaussian window (σ 1.5, normalised),
//    K1 0.01, K2 0.03, C1 = (K1 L)², C2 = (K2 L)², population (biased) moments, the map's mean over
//    the "valid" region (the 5-pixel border, where the window leaves the image, left out). This is
//    scikit-image's structural_similarity(gaussian_weights=True, sigma=1.5,
//    use_sample_covariance=False, data_range=255). OpenCV's QualitySSIM is not: it hard-codes the
//    constants for 0..255, works per channel and averages the full map.
//  - MS-SSIM (Wang, Simoncelli, Bovik 2003): five scales with weights 0.0448, 0.2856, 0.3001,
//    0.2363, 0.1333, each next scale a 2 × 2 mean keeping every second pixel; the product of the
//    contrast-structure means of scales 1-4 and the SSIM mean of scale 5, each to its weight.
//    The shorter side must be at least 176 pixels (11 at the fifth scale).
#pragma once

#include "mrc/model/triangle_mesh.h"

#include <cstdint>
#include <vector>

namespace mrc::metrics {

struct SsimParams {
    int window_px = 11;           // the Gaussian window's side
    double sigma_px = 1.5;        // its standard deviation
    double k1 = 0.01, k2 = 0.03;  // the stabilising constants' factors
    double data_range = 255.0;    // L
};

// Each throws ParameterError for images of different sizes or channels, or too small.
// `mask` (optional, width × height, non-zero = compared): SSIM's mean is taken over the valid
// pixels the mask keeps (a render's coverage); MS-SSIM has no masked form.
double ssim(const Image& a, const Image& b, const SsimParams& params = {},
            const std::vector<std::uint8_t>* mask = nullptr);
double msSsim(const Image& a, const Image& b, const SsimParams& params = {});

// Both at once (MS-SSIM's first scale is the SSIM computation): ms_ssim is NaN with a mask or
// for an image too small for five scales, instead of an error.
struct SsimScores {
    double ssim = 0, ms_ssim = 0;
};
SsimScores ssimScores(const Image& a, const Image& b, const SsimParams& params = {},
                      const std::vector<std::uint8_t>* mask = nullptr);

}  // namespace mrc::metrics
