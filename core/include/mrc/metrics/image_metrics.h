// Image comparison metrics (renders against references, GL against the CPU rasteriser).
#pragma once

#include "mrc/model/triangle_mesh.h"
#include "mrc/plugin/registry.h"

namespace mrc::metrics {

// Peak signal-to-noise ratio of two 8-bit images of equal size and channels, in dB, over all
// channels; +infinity for identical images. Throws ParameterError on mismatched images.
double psnr(const Image& a, const Image& b);

void registerBuiltinMetrics(plugin::Registry& registry);

}  // namespace mrc::metrics
