// The images the metrics compare, as double-precision OpenCV planes: the BT.601 luma of an 8-bit
// image (kept as float, not rounded; a grey image is its own luma) and its sRGB channels in 0..1
// (grey read as R = G = B, alpha left out). Shared by SSIM, MS-SSIM and FLIP.
#pragma once

#include "mrc/model/triangle_mesh.h"

#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <vector>
#include <string>

namespace mrc::metrics::detail {

// Throws ParameterError naming `metric` when the two images differ in size or channels, or are empty.
void checkPair(const Image& a, const Image& b, const std::string& metric);
// The same for `b` against a reference known only by its size and channels.
void checkShape(int width, int height, int channels, const Image& b, const std::string& metric);

cv::Mat luma(const Image& image);                      // CV_64F, 0..255
// A mask (width × height bytes, non-zero = kept) as CV_8U; empty without one. Throws
// ParameterError naming `metric` for a mask of the wrong size.
cv::Mat maskPlane(const std::vector<std::uint8_t>* mask, const Image& image, const std::string& metric);
std::array<cv::Mat, 3> srgbChannels(const Image& image);  // R, G, B as CV_64F in 0..1

}  // namespace mrc::metrics::detail
