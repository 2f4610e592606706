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

// A built-in metric: a function of the two images with its name, description and direction.
class BuiltinMetric final : public plugin::ImageMetric {
public:
    using Function = double (*)(const Image&, const Image&);
    BuiltinMetric(std::string name, std::string description, bool higher_is_better, std::string unit, Function function)
        : name_(std::move(name)), description_(std::move(description)), unit_(std::move(unit)), higher_is_better_(higher_is_better), function_(function) {}
    std::string name() const override { return name_; }
    std::string description() const override { return description_; }
    bool higherIsBetter() const override { return higher_is_better_; }
    std::string unit() const override { return unit_; }
    double compute(const Image& a, const Image& b, const plugin::ParameterValues&) const override { return function_(a, b); }

private:
    std::string name_, description_, unit_;
    bool higher_is_better_;
    Function function_;
};

}  // namespace

void registerBuiltinMetrics(plugin::Registry& registry) {
    const auto add = [&](const char* name, const char* description, bool higher_is_better, const char* unit, BuiltinMetric::Function f) {
        registry.add(std::shared_ptr<const plugin::ImageMetric>(std::make_shared<BuiltinMetric>(name, description, higher_is_better, unit, f)));
    };
    add("psnr", "Peak signal-to-noise ratio over all 8-bit channels", true, "dB", [](const Image& a, const Image& b) { return psnr(a, b); });
    add("ssim", "SSIM (Wang et al. 2004) on BT.601 luma, 11x11 Gaussian window, the valid region's mean", true, "",
        [](const Image& a, const Image& b) { return ssim(a, b); });
    add("ms_ssim", "MS-SSIM (Wang et al. 2003), five scales with Wang's weights, on BT.601 luma", true, "",
        [](const Image& a, const Image& b) { return msSsim(a, b); });
    add("flip", "LDR-FLIP (Andersson et al. 2020) mean at 67 pixels per degree; 0 = no perceived difference", false, "",
        [](const Image& a, const Image& b) { return flip(a, b).mean; });
}

}  // namespace mrc::metrics
