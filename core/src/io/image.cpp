#include "mrc/io/image.h"

#include "image_codec.h"
#include "mrc/util/error.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstring>
#include <filesystem>

namespace mrc::io {

namespace detail {

Image toImage(const cv::Mat& decoded, const std::string& source) {
    Image image;
    if (decoded.empty()) return image;
    cv::Mat rgb;
    const int channels = decoded.channels();
    if (channels == 1) rgb = decoded;
    else if (channels == 3) cv::cvtColor(decoded, rgb, cv::COLOR_BGR2RGB);
    else cv::cvtColor(decoded, rgb, cv::COLOR_BGRA2RGBA);
    if (rgb.depth() != CV_8U) rgb.convertTo(rgb, CV_8U, rgb.depth() == CV_16U ? 1.0 / 257.0 : 1.0);
    image.width = rgb.cols;
    image.height = rgb.rows;
    image.channels = rgb.channels();
    image.source = source;
    image.pixels.resize(static_cast<std::size_t>(image.width) * image.height * image.channels);
    for (int y = 0; y < rgb.rows; ++y)
        std::memcpy(image.pixels.data() + static_cast<std::size_t>(y) * image.width * image.channels, rgb.ptr(y),
                    static_cast<std::size_t>(image.width) * image.channels);
    return image;
}

}  // namespace detail

Image readImage(const std::string& path) {
    if (!std::filesystem::exists(path)) throw FileError(path, "no such file");
    Image image = detail::toImage(cv::imread(path, cv::IMREAD_UNCHANGED), path);
    if (image.empty()) throw FileError(path, "not an image OpenCV can decode (PNG, JPEG, WebP, TIFF, ...)");
    return image;
}

}  // namespace mrc::io
