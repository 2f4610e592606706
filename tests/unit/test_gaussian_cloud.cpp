#include "mrc/model/gaussian_cloud.h"
#include "mrc/util/error.h"

#include <gtest/gtest.h>

using mrc::GaussianCloud;

TEST(GaussianCloud, Activations) {
    EXPECT_FLOAT_EQ(mrc::sigmoid(0.0f), 0.5f);
    EXPECT_NEAR(mrc::sigmoid(2.0f), 0.880797f, 1e-6);
    EXPECT_NEAR(mrc::logit(0.880797f), 2.0f, 1e-4);
    GaussianCloud g;
    g.resize(1, 0);
    g.log_scales = {std::log(0.02f), std::log(0.01f), std::log(0.0001f)};
    g.opacity_logits = {-1.0f};
    g.rotations = {1, 0, 0, 0};
    EXPECT_NEAR(g.sigma(0).x(), 0.02f, 1e-7);
    EXPECT_NEAR(g.sigma(0).z(), 0.0001f, 1e-9);
    EXPECT_NEAR(g.alpha(0), 0.268941f, 1e-6);
    EXPECT_NEAR(g.anisotropy(0), 0.005f, 1e-6);  // 0.0001 / 0.02
}

TEST(GaussianCloud, AnisotropyOfSphereIsOneAndSurfelsUseInPlaneAxes) {
    GaussianCloud g;
    g.resize(1, 0);
    g.log_scales = {-3.0f, -3.0f, -3.0f};
    EXPECT_FLOAT_EQ(g.anisotropy(0), 1.0f);
    g.surfels = true;
    g.log_scales = {std::log(0.04f), std::log(0.01f), -std::numeric_limits<float>::infinity()};
    EXPECT_NEAR(g.anisotropy(0), 0.25f, 1e-6);
}

TEST(GaussianCloud, DcColour) {
    GaussianCloud g;
    g.resize(1, 0);
    g.sh_dc = {0.0f, 1.0f / mrc::kShC0, -0.5f / mrc::kShC0};
    EXPECT_NEAR(g.dcColor(0).x(), 0.5f, 1e-6);
    EXPECT_NEAR(g.dcColor(0).y(), 1.5f, 1e-6);
    EXPECT_NEAR(g.dcColor(0).z(), 0.0f, 1e-6);
}

TEST(GaussianCloud, CovarianceIsRS2Rt) {
    GaussianCloud g;
    g.resize(1, 0);
    // 90 deg about z swaps the x and y variances.
    g.rotations = {std::sqrt(0.5f), 0.0f, 0.0f, std::sqrt(0.5f)};
    g.log_scales = {std::log(2.0f), std::log(1.0f), std::log(0.5f)};
    const Eigen::Matrix3f c = g.covariance(0);
    EXPECT_NEAR(c(0, 0), 1.0f, 1e-5);
    EXPECT_NEAR(c(1, 1), 4.0f, 1e-5);
    EXPECT_NEAR(c(2, 2), 0.25f, 1e-6);
    EXPECT_NEAR(c(0, 1), 0.0f, 1e-5);
}

TEST(GaussianCloud, ShLayoutAndDegrees) {
    EXPECT_EQ(mrc::shRestCoefficientCount(0), 0);
    EXPECT_EQ(mrc::shRestCoefficientCount(3), 15);
    EXPECT_EQ(mrc::shDegreeForRestCount(8), 2);
    EXPECT_EQ(mrc::shDegreeForRestCount(7), -1);
    GaussianCloud g;
    g.resize(2, 1);
    EXPECT_EQ(g.sh_rest.size(), 2u * 3u * 3u);
    g.sh_rest[(1 * 3 + 2) * 3 + 1] = 7.0f;  // splat 1, coefficient 2, green
    EXPECT_EQ(g.shRest(1, 2, 1), 7.0f);
    EXPECT_THROW(g.resize(1, 4), mrc::ParameterError);
}

TEST(GaussianCloud, CompactKeepsOrderAndMemoryIsArraysOnly) {
    GaussianCloud g;
    g.resize(3, 1);
    g.means = {0, 0, 0, 1, 1, 1, 2, 2, 2};
    g.opacity_logits = {0.1f, 0.2f, 0.3f};
    const std::uint8_t keep[] = {1, 0, 1};
    g.compact(keep);
    ASSERT_EQ(g.size(), 2u);
    EXPECT_EQ(g.means[3], 2.0f);
    EXPECT_EQ(g.opacity_logits[1], 0.3f);
    g.validate();
    // 3 + 3 + 4 + 1 + 3 + 9 floats per splat at degree 1.
    EXPECT_EQ(g.memoryBytes(), 2u * 23u * sizeof(float));
}

TEST(GaussianCloud, AxisConventionNames) {
    EXPECT_EQ(mrc::axisConventionFromString("RUB"), mrc::AxisConvention::RUB);
    EXPECT_STREQ(mrc::toString(mrc::AxisConvention::RDF), "RDF");
    EXPECT_THROW(mrc::axisConventionFromString("XYZ"), mrc::ParameterError);
}
