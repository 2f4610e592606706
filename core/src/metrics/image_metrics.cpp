#include "mrc/metrics/image_metrics.h"

#include "mrc/metrics/flip.h"
#include "mrc/metrics/ssim.h"

#include "mrc/util/error.h"

#include <cmath>
#include <limits>

namespace mrc::metrics {

double psnr(const Image& a, const Image& b, const std::vector<std::uint8_t>* mask) {
    if (a.width != b.width || a.height != b.height || a.channels != b.channels)
        throw ParameterError("PSNR needs images of the same size and channel count");
    const std::size_t pixels = static_cast<std::size_t>(a.width) * a.height, n = pixels * a.channels;
    if (a.pixels.size() != n || b.pixels.size() != n) throw ParameterError("PSNR: image buffers do not match their size");
    if (n == 0) throw ParameterError("PSNR of empty images");
    if (mask && mask->size() != pixels) throw ParameterError("PSNR: the mask does not match the images' size");
    double squared = 0.0;
    std::size_t counted = 0;
    for (std::size_t p = 0; p < pixels; ++p) {
        if (mask && !(*mask)[p]) continue;
        for (int c = 0; c < a.channels; ++c) {
            const std::size_t i = p * a.channels + c;
            const double d = static_cast<double>(a.pixels[i]) - b.pixels[i];
            squared += d * d;
        }
        counted += a.channels;
    }
    if (counted == 0) throw ParameterError("PSNR: the mask keeps no pixel");
    if (squared == 0.0) return std::numeric_limits<double>::infinity();
    const double mse = squared / static_cast<double>(counted);
    return 10.0 * std::log10(255.0 * 255.0 / mse);
}

namespace {

class PsnrMetric final : public plugin::ImageMetric {
public:
    std::string name() const override { return "psnr"; }
    std::string description() const override { return "Peak signal-to-noise ratio over all 8-bit channels"; }
    bool higherIsBetter() const override { return true; }
    std::string unit() const override { return "dB"; }
    double compute(const Image& a, const Image& b, const plugin::ParameterValues&) const override { return psnr(a, b); }
};

class SsimMetric final : public plugin::ImageMetric {
public:
    std::string name() const override { return "ssim"; }
    std::string description() const override { return "SSIM (Wang et al. 2004) on BT.601 luma, 11x11 Gaussian window, the valid region's mean"; }
    bool higherIsBetter() const override { return true; }
    std::string unit() const override { return ""; }
    double compute(const Image& a, const Image& b, const plugin::ParameterValues&) const override { return ssim(a, b); }
};

class MsSsimMetric final : public plugin::ImageMetric {
public:
    std::string name() const override { return "ms_ssim"; }
    std::string description() const override { return "MS-SSIM (Wang et al. 2003), five scales with Wang's weights, on BT.601 luma"; }
    bool higherIsBetter() const override { return true; }
    std::string unit() const override { return ""; }
    double compute(const Image& a, const Image& b, const plugin::ParameterValues&) const override { return msSsim(a, b); }
};

class FlipMetric final : public plugin::ImageMetric {
public:
    std::string name() const override { return "flip"; }
    std::string description() const override { return "LDR-FLIP (Andersson et al. 2020) mean at 67 pixels per degree; 0 = no perceived difference"; }
    bool higherIsBetter() const override { return false; }
    std::string unit() const override { return ""; }
    double compute(const Image& a, const Image& b, const plugin::ParameterValues&) const override { return flip(a, b).mean; }
};

}  // namespace

void registerBuiltinMetrics(plugin::Registry& registry) {
    registry.add(std::shared_ptr<const plugin::ImageMetric>(std::make_shared<PsnrMetric>()));
    registry.add(std::shared_ptr<const plugin::ImageMetric>(std::make_shared<SsimMetric>()));
    registry.add(std::shared_ptr<const plugin::ImageMetric>(std::make_shared<MsSsimMetric>()));
    registry.add(std::shared_ptr<const plugin::ImageMetric>(std::make_shared<FlipMetric>()));
}

}  // namespace mrc::metrics
