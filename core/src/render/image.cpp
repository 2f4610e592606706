#include "mrc/render/image.h"

#include "mrc/util/error.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <limits>

namespace mrc::render {

void writePng(const std::string& path, const RenderImage& image) {
    if (image.width <= 0 || image.height <= 0) throw FileError(path, "the image is empty");
    cv::Mat rgba(image.height, image.width, CV_8UC4, const_cast<std::uint8_t*>(image.rgba.data()));
    // Written opaque: the background has been composited; the coverage stays in RenderImage.
    cv::Mat bgra;
    cv::cvtColor(rgba, bgra, cv::COLOR_RGBA2BGR);
    bool ok = false;
    try {
        ok = cv::imwrite(path, bgra);
    } catch (const cv::Exception& e) {
        throw FileError(path, std::string("cannot write the image: ") + e.what());
    }
    if (!ok) throw FileError(path, "cannot write the image (unknown extension or unwritable folder)");
}

double psnrRgb(const RenderImage& a, const RenderImage& b) {
    if (a.width != b.width || a.height != b.height) throw Error("PSNR of images of different sizes");
    double sum = 0.0;
    const std::size_t n = static_cast<std::size_t>(a.width) * a.height;
    for (std::size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) {
            const double d = static_cast<double>(a.rgba[4 * i + c]) - b.rgba[4 * i + c];
            sum += d * d;
        }
    if (sum == 0.0) return std::numeric_limits<double>::infinity();
    const double mse = sum / (3.0 * static_cast<double>(n));
    return 10.0 * std::log10(255.0 * 255.0 / mse);
}

}  // namespace mrc::render
