#include "mrc/metrics/learned.h"

#include "image_planes.h"
#include "mrc/util/error.h"

#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <mutex>

namespace mrc::metrics {

LearnedMetricModel lpipsModel(const std::string& path) {
    LearnedMetricModel m;
    m.name = "lpips";
    m.path = path;
    return m;
}

LearnedMetricModel distsModel(const std::string& path) {
    LearnedMetricModel m;
    m.name = "dists";
    m.path = path;
    m.input_min = 0.0;
    return m;
}

struct LearnedMetric::Network {
    cv::dnn::Net net;
    std::mutex running;  // a Net is not re-entrant
};

LearnedMetric::LearnedMetric(const LearnedMetricModel& model)
    : model_(model), network_(std::make_unique<Network>()) {
    if (!std::filesystem::exists(model.path))
        throw FileError(model.path, "no such model file (an ONNX export of " + model.name + ")");
    if (!(model.input_max > model.input_min))
        throw ParameterError(model.name + ": the input range must be increasing");
    try {
        network_->net = cv::dnn::readNetFromONNX(model.path);
    } catch (const cv::Exception& e) {
        throw FileError(model.path, "not an ONNX model OpenCV can read: " + std::string(e.err));
    }
    if (network_->net.empty()) throw FileError(model.path, "not an ONNX model OpenCV can read");
}

LearnedMetric::~LearnedMetric() = default;
LearnedMetric::LearnedMetric(LearnedMetric&&) noexcept = default;
LearnedMetric& LearnedMetric::operator=(LearnedMetric&&) noexcept = default;

double LearnedMetric::compare(const Image& reference, const Image& test) const {
    detail::checkPair(reference, test, model_.name);
    // NCHW float blobs, RGB kept in order, 0..255 mapped linearly onto [min, max].
    const double scale = (model_.input_max - model_.input_min) / 255.0, mean = -model_.input_min / scale;
    const auto blobOf = [&](const Image& image) {
        const auto channels = detail::srgbChannels(image);  // R, G, B in 0..1 (grey repeated)
        cv::Mat rgb;
        cv::merge(std::vector<cv::Mat>(channels.begin(), channels.end()), rgb);
        rgb.convertTo(rgb, CV_32F, 255.0);
        const cv::Size size = model_.size_px > 0 ? cv::Size(model_.size_px, model_.size_px)
                                                 : cv::Size(image.width, image.height);
        return cv::dnn::blobFromImage(rgb, scale, size, cv::Scalar(mean, mean, mean), false, false, CV_32F);
    };
    const cv::Mat a = blobOf(reference), b = blobOf(test);
    std::lock_guard<std::mutex> lock(network_->running);
    try {
        network_->net.setInput(a, model_.first_input);
        network_->net.setInput(b, model_.second_input);
        const cv::Mat out = network_->net.forward();
        if (out.empty()) throw FileError(model_.path, "the model gave no output");
        return cv::mean(out.reshape(1, 1))[0];
    } catch (const cv::Exception& e) {
        throw FileError(model_.path, "the model could not compare the images (its inputs must be named " +
                                         model_.first_input + " and " + model_.second_input +
                                         " and take 1x3x" + std::to_string(a.size[2]) + "x" +
                                         std::to_string(a.size[3]) + " tensors): " + std::string(e.err));
    }
}

}  // namespace mrc::metrics
