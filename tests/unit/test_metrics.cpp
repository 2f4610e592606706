#include "mrc/metrics/image_metrics.h"
#include "mrc/util/error.h"

#include <gtest/gtest.h>

TEST(Metrics, PsnrKnownValue) {
    mrc::Image a{2, 1, 1, {0, 0}, ""};
    mrc::Image b{2, 1, 1, {10, 0}, ""};
    // MSE = 50 -> 10 log10(65025 / 50) = 31.1411 dB
    EXPECT_NEAR(mrc::metrics::psnr(a, b), 31.1411, 1e-3);
    EXPECT_TRUE(std::isinf(mrc::metrics::psnr(a, a)));
    mrc::Image c{1, 1, 1, {0}, ""};
    EXPECT_THROW(mrc::metrics::psnr(a, c), mrc::ParameterError);
}

// The references in ../shared/data/images/: PSNR and SSIM as scikit-image computes them (to 1e-6),
// FLIP's means as NVIDIA's FLIP tool prints them (to 1e-4), MS-SSIM against the numpy port of
// Wang's MATLAB code in ../shared/notes (indicative: to 2e-3).
#include "mrc/io/image.h"
#include "mrc/metrics/flip.h"
#include "mrc/metrics/ssim.h"
#include "mrc/plugin/registry.h"
#include "test_helpers.h"

#include <chrono>
#include <cstdio>

namespace {

mrc::Image metricsImage(const std::string& name) { return mrc::io::readImage(mrc::test::sharedData("images/metrics/" + name)); }

struct ReferencePair {
    const char *reference, *test;
    double psnr, ssim, flip, ms_ssim;  // ms_ssim < 0: no reference value
};

const ReferencePair kPairs[] = {
    {"camera.png", "camera_A.png", 24.482632798021932, 0.9159059943839956, 0.176887900, 0.980716},
    {"camera.png", "camera_B.png", 22.239539533366113, 0.3401123673322357, 0.066232018, 0.949906},
    {"astronaut.png", "astronaut_blur.png", 26.733666760294557, 0.8761203855210766, 0.089893483, -1},
};

}  // namespace

TEST(ImageMetrics, MatchTheReferenceValues) {
    MRC_REQUIRE_SHARED_DATA("images/metrics/reference.json");
    for (const ReferencePair& pair : kPairs) {
        const mrc::Image a = metricsImage(pair.reference), b = metricsImage(pair.test);
        EXPECT_NEAR(mrc::metrics::psnr(a, b), pair.psnr, 1e-6) << pair.test;
        EXPECT_NEAR(mrc::metrics::ssim(a, b), pair.ssim, 1e-6) << pair.test;
        const mrc::metrics::FlipResult f = mrc::metrics::flip(a, b);
        EXPECT_NEAR(f.mean, pair.flip, 1e-4) << pair.test;
        ASSERT_EQ(f.error.size(), static_cast<std::size_t>(a.width) * a.height);
        EXPECT_GE(*std::min_element(f.error.begin(), f.error.end()), 0.0f);
        EXPECT_LE(*std::max_element(f.error.begin(), f.error.end()), 1.0f);
        if (pair.ms_ssim > 0) {
            EXPECT_NEAR(mrc::metrics::msSsim(a, b), pair.ms_ssim, 2e-3) << pair.test;
        }
        std::printf("%s vs %s: PSNR %.9f, SSIM %.9f, MS-SSIM %.6f, FLIP %.9f (FLIP tool %.9f)\n", pair.reference, pair.test, mrc::metrics::psnr(a, b),
                    mrc::metrics::ssim(a, b), mrc::metrics::msSsim(a, b), f.mean, pair.flip);
    }
}

TEST(ImageMetrics, IdenticalImagesAndOrderAndBadInput) {
    MRC_REQUIRE_SHARED_DATA("images/metrics/reference.json");
    const mrc::Image a = metricsImage("astronaut.png"), blurred = metricsImage("astronaut_blur.png");
    EXPECT_NEAR(mrc::metrics::ssim(a, a), 1.0, 1e-12);
    EXPECT_NEAR(mrc::metrics::msSsim(a, a), 1.0, 1e-12);
    EXPECT_EQ(mrc::metrics::flip(a, a).mean, 0.0);
    // A stronger distortion scores worse on every metric.
    mrc::Image worse = blurred;
    for (std::size_t i = 0; i < worse.pixels.size(); i += 7) worse.pixels[i] = static_cast<std::uint8_t>(255 - worse.pixels[i]);
    EXPECT_LT(mrc::metrics::psnr(a, worse), mrc::metrics::psnr(a, blurred));
    EXPECT_LT(mrc::metrics::ssim(a, worse), mrc::metrics::ssim(a, blurred));
    EXPECT_LT(mrc::metrics::msSsim(a, worse), mrc::metrics::msSsim(a, blurred));
    EXPECT_GT(mrc::metrics::flip(a, worse).mean, mrc::metrics::flip(a, blurred).mean);
    // Wrong pairs: one clear message each.
    const mrc::Image grey = metricsImage("camera.png");
    try {
        mrc::metrics::ssim(a, grey);
        ADD_FAILURE() << "images of different channels were compared";
    } catch (const mrc::ParameterError& e) {
        EXPECT_NE(std::string(e.what()).find("SSIM needs images of the same size and channels (512x512x3 against 512x512x1)"), std::string::npos)
            << e.what();
    }
    mrc::Image small{100, 100, 1, std::vector<std::uint8_t>(100 * 100, 7), ""};
    EXPECT_NO_THROW(mrc::metrics::ssim(small, small));
    try {
        mrc::metrics::msSsim(small, small);
        ADD_FAILURE() << "MS-SSIM ran on a 100-pixel image";
    } catch (const mrc::ParameterError& e) {
        EXPECT_NE(std::string(e.what()).find("at least 176 pixels"), std::string::npos) << e.what();
    }
    mrc::Image empty;
    EXPECT_THROW(mrc::metrics::flip(empty, empty), mrc::ParameterError);
    mrc::metrics::FlipParams bad;
    bad.pixels_per_degree = 0;
    EXPECT_THROW(mrc::metrics::flip(small, small, bad), mrc::ParameterError);
}

TEST(ImageMetrics, AreRegisteredComponents) {
    std::vector<std::string> names;
    for (const auto& m : mrc::plugin::Registry::global().imageMetrics()) names.push_back(m->name());
    for (const char* name : {"psnr", "ssim", "ms_ssim", "flip"}) EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
}

// Learned metrics through ONNX (mrc/metrics/learned.h): no network ships, so the loading and the
// pre-processing are checked with a model this test writes itself in ONNX's protobuf wire format:
// the mean squared difference of its two inputs. LPIPS's [-1, 1] inputs then give 4 MSE / 255²,
// DISTS's [0, 1] ones MSE / 255², with MSE over the 8-bit RGB values.
#include "mrc/eval/visual_consistency.h"
#include "mrc/metrics/learned.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>

namespace {

// Protocol buffers' wire format, as much as an ONNX model needs.
struct Protobuf {
    std::string bytes;
    void varint(unsigned long long v) {
        while (v >= 0x80) {
            bytes += static_cast<char>((v & 0x7F) | 0x80);
            v >>= 7;
        }
        bytes += static_cast<char>(v);
    }
    Protobuf& number(int field, long long v) {
        varint(static_cast<unsigned long long>(field) << 3);
        varint(static_cast<unsigned long long>(v));
        return *this;
    }
    Protobuf& text(int field, const std::string& s) {
        varint(static_cast<unsigned long long>(field) << 3 | 2);
        varint(s.size());
        bytes += s;
        return *this;
    }
    Protobuf& message(int field, const Protobuf& m) { return text(field, m.bytes); }
};

// ModelProto { ir_version 7, opset 13, graph { Sub, Mul, ReduceMean(axes 1,2,3) } } on 1x3xNxN inputs.
std::string squaredDifferenceModel(int n) {
    const auto tensor = [](const std::string& name, std::vector<long long> dims) {
        Protobuf shape;
        for (const long long d : dims) shape.message(1, Protobuf().number(1, d));
        return Protobuf().text(1, name).message(2, Protobuf().message(1, Protobuf().number(1, 1).message(2, shape)));
    };
    const auto node = [](const std::string& op, std::vector<std::string> in, const std::string& out) {
        Protobuf p;
        for (const auto& i : in) p.text(1, i);
        p.text(2, out).text(3, out).text(4, op);
        return p;
    };
    Protobuf graph;
    graph.message(1, node("Sub", {"in0", "in1"}, "d")).message(1, node("Mul", {"d", "d"}, "sq"));
    Protobuf mean = node("ReduceMean", {"sq"}, "out"), axes;
    axes.text(1, "axes");
    for (int a : {1, 2, 3}) axes.number(8, a);
    axes.number(20, 7);  // INTS
    mean.message(5, axes).message(5, Protobuf().text(1, "keepdims").number(3, 1).number(20, 2));
    graph.message(1, mean).text(2, "pair");
    graph.message(11, tensor("in0", {1, 3, n, n})).message(11, tensor("in1", {1, 3, n, n})).message(12, tensor("out", {1, 1, 1, 1}));
    Protobuf model;
    model.number(1, 7).message(8, Protobuf().number(2, 13)).text(2, "mrcompare-test").message(7, graph);
    return model.bytes;
}

mrc::Image patch(const mrc::Image& in, int size) {  // the top-left size x size pixels
    mrc::Image out{size, size, in.channels, std::vector<std::uint8_t>(static_cast<std::size_t>(size) * size * in.channels), ""};
    for (int r = 0; r < size; ++r)
        std::copy_n(in.pixels.data() + static_cast<std::size_t>(r) * in.width * in.channels, static_cast<std::size_t>(size) * in.channels,
                    out.pixels.data() + static_cast<std::size_t>(r) * size * in.channels);
    return out;
}

}  // namespace

TEST(LearnedMetrics, AnOnnxModelSeesTheImagesAsItsNetworkWouldAndBadModelsAreNamed) {
    MRC_REQUIRE_SHARED_DATA("images/metrics/astronaut.png");
    const std::string dir = mrc::test::tempDir("learned_metrics");
    mrc::test::writeText(dir + "/pair.onnx", squaredDifferenceModel(64));
    const mrc::Image a = patch(metricsImage("astronaut.png"), 64), b = patch(metricsImage("astronaut_blur.png"), 64);
    double mse = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) mse += std::pow(static_cast<double>(a.pixels[i]) - b.pixels[i], 2);
    mse /= static_cast<double>(a.pixels.size());
    const mrc::metrics::LearnedMetric lpips(mrc::metrics::lpipsModel(dir + "/pair.onnx"));
    EXPECT_NEAR(lpips.compare(a, b), 4 * mse / (255.0 * 255.0), 1e-6);
    EXPECT_NEAR(lpips.compare(a, a), 0.0, 1e-12);
    const mrc::metrics::LearnedMetric dists(mrc::metrics::distsModel(dir + "/pair.onnx"));
    EXPECT_NEAR(dists.compare(a, b), mse / (255.0 * 255.0), 1e-6);
    // A model whose inputs are named otherwise, a missing file, a file that is no model.
    mrc::metrics::LearnedMetricModel renamed = mrc::metrics::lpipsModel(dir + "/pair.onnx");
    renamed.first_input = "reference";
    try {
        mrc::metrics::LearnedMetric(renamed).compare(a, b);
        ADD_FAILURE() << "a wrong input name ran";
    } catch (const mrc::FileError& e) {
        EXPECT_NE(std::string(e.what()).find("pair.onnx: the model could not compare the images (its inputs must be named reference and in1"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_THROW(mrc::metrics::LearnedMetric(mrc::metrics::lpipsModel(dir + "/none.onnx")), mrc::FileError);
    mrc::test::writeText(dir + "/broken.onnx", "not a model");
    EXPECT_THROW(mrc::metrics::LearnedMetric(mrc::metrics::lpipsModel(dir + "/broken.onnx")), mrc::FileError);

    // Through eval visual: a column per learned metric, and its mean in the table.
    for (const char* f : {"images", "renders"}) std::filesystem::create_directories(dir + "/" + f);
    const auto write = [](const std::string& path, const mrc::Image& image) {
        cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.pixels.data())), bgr;
        cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
        cv::imwrite(path, bgr);
    };
    write(dir + "/images/v.png", a);
    write(dir + "/renders/v.png", b);
    mrc::eval::VisualParams params;
    params.learned = {mrc::metrics::lpipsModel(dir + "/pair.onnx")};
    const auto report = mrc::eval::evaluateVisualConsistency({{"blurred", dir + "/renders"}}, dir + "/images", "", dir + "/out", params);
    bool found = false;
    for (const auto& s : report.summary)
        if (s.metric == "lpips") {
            found = true;
            EXPECT_NEAR(s.mean, 4 * mse / (255.0 * 255.0), 1e-6);
            EXPECT_FALSE(s.higher_is_better);
        }
    EXPECT_TRUE(found);
}
