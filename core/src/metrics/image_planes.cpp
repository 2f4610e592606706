#include "image_planes.h"

#include "mrc/util/error.h"

namespace mrc::metrics::detail {

void checkShape(int width, int height, int channels, const Image& b, const std::string& metric) {
    if (b.width != width || b.height != height || b.channels != channels)
        throw ParameterError(metric + " needs images of the same size and channels (" +
                             std::to_string(width) + "x" + std::to_string(height) + "x" +
                             std::to_string(channels) + " against " + std::to_string(b.width) + "x" +
                             std::to_string(b.height) + "x" + std::to_string(b.channels) + ")");
    if (b.pixels.empty()) throw ParameterError(metric + " of an empty image");
    const std::size_t n = static_cast<std::size_t>(b.width) * static_cast<std::size_t>(b.height) *
                          static_cast<std::size_t>(b.channels);
    if (b.channels < 1 || b.channels > 4 || b.pixels.size() != n)
        throw ParameterError(metric + ": an image's pixels do not match its size");
}

void checkPair(const Image& a, const Image& b, const std::string& metric) {
    if (a.width <= 0 || a.height <= 0 || a.pixels.empty() || b.pixels.empty())
        throw ParameterError(metric + " of an empty image");
    checkShape(a.width, a.height, a.channels, b, metric);  // "a against b"
    checkShape(a.width, a.height, a.channels, a, metric);  // a's own pixels against its size
}

cv::Mat luma(const Image& image) {
    cv::Mat y(image.height, image.width, CV_64F);
    const int c = image.channels;
    for (int r = 0; r < image.height; ++r) {
        const std::uint8_t* p = image.pixels.data() + static_cast<std::size_t>(r) * image.width * c;
        double* out = y.ptr<double>(r);
        for (int x = 0; x < image.width; ++x, p += c)
            out[x] = c < 3 ? static_cast<double>(p[0]) : 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
    }
    return y;
}

cv::Mat maskPlane(const std::vector<std::uint8_t>* mask, const Image& image, const std::string& metric) {
    if (!mask) return {};
    if (mask->size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height))
        throw ParameterError(metric + ": the mask has " + std::to_string(mask->size()) +
                             " pixels, the images " + std::to_string(image.width) + "x" +
                             std::to_string(image.height));
    return cv::Mat(image.height, image.width, CV_8U, const_cast<std::uint8_t*>(mask->data())).clone();
}

std::array<cv::Mat, 3> srgbChannels(const Image& image) {
    std::array<cv::Mat, 3> rgb;
    for (auto& m : rgb) m.create(image.height, image.width, CV_64F);
    const int c = image.channels;
    for (int r = 0; r < image.height; ++r) {
        const std::uint8_t* p = image.pixels.data() + static_cast<std::size_t>(r) * image.width * c;
        double *R = rgb[0].ptr<double>(r), *G = rgb[1].ptr<double>(r), *B = rgb[2].ptr<double>(r);
        for (int x = 0; x < image.width; ++x, p += c) {
            R[x] = p[0] / 255.0;
            G[x] = (c < 3 ? p[0] : p[1]) / 255.0;
            B[x] = (c < 3 ? p[0] : p[2]) / 255.0;
        }
    }
    return rgb;
}

}  // namespace mrc::metrics::detail
