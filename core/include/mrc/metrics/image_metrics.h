// Image comparison metrics (renders against references, GL against the CPU rasteriser).
#pragma once

#include "mrc/model/triangle_mesh.h"
#include "mrc/plugin/registry.h"

#include <cstdint>
#include <vector>

namespace mrc::metrics {

// Peak signal-to-noise ratio of two 8-bit images of equal size and channels, in dB, over all
// channels; +infinity for identical images. Throws ParameterError on mismatched images.
// `mask` (optional, width × height, non-zero = compared): over the pixels it keeps.
double psnr(const Image& a, const Image& b, const std::vector<std::uint8_t>* mask = nullptr);

void registerBuiltinMetrics(plugin::Registry& registry);

}  // namespace mrc::metrics
