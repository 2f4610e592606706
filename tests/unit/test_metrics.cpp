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
