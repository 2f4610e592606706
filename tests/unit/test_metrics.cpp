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
