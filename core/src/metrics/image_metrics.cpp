#include "mrc/metrics/image_metrics.h"

#include "mrc/util/error.h"

#include <cmath>
#include <limits>

namespace mrc::metrics {

double psnr(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height || a.channels != b.channels)
        throw ParameterError("PSNR needs images of the same size and channel count");
    const std::size_t n = static_cast<std::size_t>(a.width) * a.height * a.channels;
    if (a.pixels.size() != n || b.pixels.size() != n) throw ParameterError("PSNR: image buffers do not match their size");
    if (n == 0) throw ParameterError("PSNR of empty images");
    double squared = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double d = static_cast<double>(a.pixels[i]) - b.pixels[i];
        squared += d * d;
    }
    if (squared == 0.0) return std::numeric_limits<double>::infinity();
    const double mse = squared / static_cast<double>(n);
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

}  // namespace

void registerBuiltinMetrics(plugin::Registry& registry) {
    registry.add(std::shared_ptr<const plugin::ImageMetric>(std::make_shared<PsnrMetric>()));
}

}  // namespace mrc::metrics
