// Learned image metrics (LPIPS, DISTS) through ONNX models the user supplies, run by OpenCV's dnn
// module. No network ships with the product (no weights can be had here); a model is the user's
// export of the published network, taking two images as NCHW float tensors and giving the
// distance (any shape; its mean is taken). The conventions differ by network, so they are
// parameters: LPIPS takes RGB in [-1, 1], DISTS in [0, 1]; lower is more alike for both.
#pragma once

#include "mrc/model/triangle_mesh.h"

#include <memory>
#include <string>

namespace mrc::metrics {

struct LearnedMetricModel {
    std::string name = "lpips";  // how tables name it
    std::string path;            // the ONNX file
    std::string first_input = "in0",
                second_input = "in1";          // the graph's input names (the reference, then the test)
    double input_min = -1.0, input_max = 1.0;  // 8-bit 0..255 maps linearly onto this range
    int size_px = 0;                           // square input size the network wants; 0: the images' own
};

LearnedMetricModel lpipsModel(const std::string& path);  // [-1, 1], inputs in0, in1
LearnedMetricModel distsModel(const std::string& path);  // [0, 1], inputs in0, in1

class LearnedMetric {
  public:
    // Throws FileError naming the model file when it is missing or not an ONNX model OpenCV reads.
    explicit LearnedMetric(const LearnedMetricModel& model);
    ~LearnedMetric();
    LearnedMetric(LearnedMetric&&) noexcept;
    LearnedMetric& operator=(LearnedMetric&&) noexcept;
    // The distance of `test` from `reference` (RGB or grey, equal sizes); throws ParameterError for
    // images that do not pair, FileError naming the model when it cannot run them (a wrong input
    // name, a shape it does not take).
    double compare(const Image& reference, const Image& test) const;
    const LearnedMetricModel& model() const { return model_; }

  private:
    LearnedMetricModel model_;
    struct Network;
    std::unique_ptr<Network> network_;
};

}  // namespace mrc::metrics
