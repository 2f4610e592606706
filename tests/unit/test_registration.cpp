#include "mrc/filters/filters.h"
#include "mrc/registration/coarse.h"
#include "mrc/registration/fine.h"
#include "mrc/registration/max_clique.h"
#include "mrc/registration/preprocess.h"
#include "mrc/registration/tls_clique.h"
#include "mrc/registration/umeyama.h"
#include "mrc/sample/sample_scene.h"
#include "mrc/util/error.h"
#include "mrc/util/random.h"
#include "mrc/util/voxel_grid.h"

#include <gtest/gtest.h>

using namespace mrc;
using namespace mrc::registration;

namespace {

Transform someMotion(double degrees, double metres) {
    return Transform::fromQuaternionTranslation(
        Eigen::Quaterniond(Eigen::AngleAxisd(degrees * M_PI / 180.0, Eigen::Vector3d(0.3, 1.0, -0.2).normalized())),
        Eigen::Vector3d(0.6, -0.2, 0.35).normalized() * metres);
}

// n correspondences in a 5 m room, the share `outliers` of them replaced by random targets.
Correspondences syntheticCorrespondences(std::size_t n, double outliers, const Transform& truth, std::uint64_t seed,
                                         double noise_m = 0.01) {
    Random random(seed);
    Correspondences c;
    c.source.resize(3, static_cast<Eigen::Index>(n));
    c.target.resize(3, static_cast<Eigen::Index>(n));
    const std::size_t bad = static_cast<std::size_t>(outliers * static_cast<double>(n));
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d p(random.uniform(0, 5), random.uniform(0, 3), random.uniform(0, 4));
        c.source.col(static_cast<Eigen::Index>(i)) = p;
        if (i < bad)
            c.target.col(static_cast<Eigen::Index>(i)) = Eigen::Vector3d(random.uniform(-2, 6), random.uniform(-2, 4), random.uniform(-2, 5));
        else
            c.target.col(static_cast<Eigen::Index>(i)) =
                truth.apply(p) + Eigen::Vector3d(random.normal(0, noise_m), random.normal(0, noise_m), random.normal(0, noise_m));
    }
    return c;
}

}  // namespace

TEST(VoxelDownsample, CentroidsInMortonOrder) {
    // Four points in two voxels of 1 m, given far-voxel first: the output follows the Z-curve
    // (voxel (0,0,0) before (1,1,1)), one centroid per voxel.
    PointCloud cloud;
    cloud.positions = {1.5f, 1.5f, 1.5f, 0.2f, 0.2f, 0.2f, 1.7f, 1.7f, 1.7f, 0.4f, 0.4f, 0.4f};
    const PointCloud down = registration::voxelDownsample(cloud, 1.0f);
    ASSERT_EQ(down.size(), 2u);
    EXPECT_NEAR(down.positions[0], 0.3f, 1e-6);
    EXPECT_NEAR(down.positions[3], 1.6f, 1e-6);
    const std::uint64_t origin = mortonOfVoxelKey(voxelKey({0, 0, 0}));
    EXPECT_EQ(mortonOfVoxelKey(voxelKey({1, 0, 0})) - origin, 1u);  // x lowest, then y, then z
    EXPECT_EQ(mortonOfVoxelKey(voxelKey({0, 1, 0})) - origin, 2u);
    EXPECT_EQ(mortonOfVoxelKey(voxelKey({0, 0, 1})) - origin, 4u);
    EXPECT_LT(mortonOfVoxelKey(voxelKey({1, 1, 1})), mortonOfVoxelKey(voxelKey({2, 0, 0})));
}

TEST(Umeyama, ExactRecoveryRigidAndSimilarity) {
    const Transform truth = Transform::fromWxyz({0.8, 0.2, -0.3, 0.4}, Eigen::Vector3d(1, -2, 3), 1.7);
    Random random(3);
    Eigen::Matrix3Xd source(3, 20), target(3, 20);
    for (int i = 0; i < 20; ++i) {
        source.col(i) = Eigen::Vector3d(random.normal(), random.normal(), random.normal());
        target.col(i) = truth.apply(source.col(i));
    }
    EXPECT_TRUE(umeyama(source, target, {}, true).isApprox(truth, 1e-9));
    const Transform rigid_truth = Transform::fromWxyz({0.8, 0.2, -0.3, 0.4}, Eigen::Vector3d(1, -2, 3));
    for (int i = 0; i < 20; ++i) target.col(i) = rigid_truth.apply(source.col(i));
    EXPECT_TRUE(umeyama(source, target).isApprox(rigid_truth, 1e-9));
    Eigen::Matrix3Xd line(3, 5);
    for (int i = 0; i < 5; ++i) line.col(i) = Eigen::Vector3d(i, 2 * i, 0);
    EXPECT_THROW(umeyama(line, line), ParameterError);
}

TEST(MaxClique, MirroringTheUpperTriangleMakesASymmetricGraph) {
    Random random(4);
    const std::size_t n = 300;  // not a multiple of 64
    CompatibilityGraph graph(n);
    std::vector<std::pair<std::size_t, std::size_t>> edges;
    for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = a + 1; b < n; ++b)
            if (random.uniform() < 0.05) {
                graph.row(a)[b >> 6] |= std::uint64_t(1) << (b & 63);
                edges.emplace_back(a, b);
            }
    graph.mirrorUpperTriangle();
    for (const auto& [a, b] : edges) ASSERT_TRUE(graph.connected(b, a));
    EXPECT_EQ(graph.edgeCount(), edges.size());
    for (std::size_t a = 0; a < n; ++a) ASSERT_FALSE(graph.connected(a, a));
}

TEST(MaxClique, FindsAPlantedClique) {
    Random random(11);
    CompatibilityGraph graph(300);
    for (std::size_t a = 0; a < 300; ++a)
        for (std::size_t b = a + 1; b < 300; ++b)
            if (random.uniform() < 0.1) graph.connect(a, b);
    std::vector<std::uint32_t> planted;
    for (std::uint32_t v = 7; v < 300; v += 13) planted.push_back(v);  // 23 vertices
    for (std::size_t i = 0; i < planted.size(); ++i)
        for (std::size_t j = i + 1; j < planted.size(); ++j) graph.connect(planted[i], planted[j]);
    const CliqueResult result = maxClique(graph, 2.0);
    EXPECT_TRUE(result.exact);
    EXPECT_EQ(result.vertices, planted);
}

namespace {

// Reference: Bron–Kerbosch with pivoting, the size of the largest maximal clique.
std::size_t referenceMaxClique(const CompatibilityGraph& g, std::vector<std::uint32_t> r, std::vector<std::uint32_t> p,
                               std::vector<std::uint32_t> x) {
    if (p.empty() && x.empty()) return r.size();
    std::size_t best = 0;
    const std::uint32_t pivot = !p.empty() ? p[0] : x[0];
    const std::vector<std::uint32_t> candidates = p;
    for (std::uint32_t v : candidates) {
        if (g.connected(pivot, v)) continue;
        std::vector<std::uint32_t> r2 = r, p2, x2;
        r2.push_back(v);
        for (std::uint32_t u : p) if (g.connected(v, u)) p2.push_back(u);
        for (std::uint32_t u : x) if (g.connected(v, u)) x2.push_back(u);
        best = std::max(best, referenceMaxClique(g, r2, p2, x2));
        p.erase(std::find(p.begin(), p.end(), v));
        x.push_back(v);
    }
    return best;
}

}  // namespace

TEST(MaxClique, ExactOnDenseRandomGraphs) {
    // Dense graphs are where the colouring bound and the vertex numbering matter.
    for (const double density : {0.3, 0.6, 0.85})
        for (int seed = 0; seed < 4; ++seed) {
            Random random(100 + static_cast<std::uint64_t>(seed));
            const std::size_t n = density > 0.8 ? 40 : 60;  // the reference is exponential
            CompatibilityGraph graph(n);
            for (std::size_t a = 0; a < n; ++a)
                for (std::size_t b = a + 1; b < n; ++b)
                    if (random.uniform() < density) graph.connect(a, b);
            std::vector<std::uint32_t> all(n);
            for (std::uint32_t v = 0; v < n; ++v) all[v] = v;
            const CliqueResult result = maxClique(graph, 10.0);
            ASSERT_TRUE(result.exact);
            EXPECT_EQ(result.vertices.size(), referenceMaxClique(graph, {}, all, {})) << "density " << density << " seed " << seed;
            for (std::size_t i = 0; i < result.vertices.size(); ++i)
                for (std::size_t j = i + 1; j < result.vertices.size(); ++j)
                    ASSERT_TRUE(graph.connected(result.vertices[i], result.vertices[j]));
        }
}

class TlsOutliers : public ::testing::TestWithParam<double> {};

TEST_P(TlsOutliers, RecoversRotationWithinTwoDegrees) {
    const Transform truth = someMotion(30, 0.5);
    const Correspondences c = syntheticCorrespondences(2000, GetParam(), truth, 5);
    TlsCliqueReport report;
    const CoarseEstimate estimate = estimateTlsClique(c, {}, &report);
    EXPECT_TRUE(estimate.validity.valid) << report.max_clique;
    EXPECT_LT(estimate.transform.rotationErrorDegrees(truth), 2.0);
    EXPECT_LT(estimate.transform.translationErrorMetres(truth), 0.05);
}
INSTANTIATE_TEST_SUITE_P(Outliers, TlsOutliers, ::testing::Values(0.5, 0.9, 0.95, 0.99));

TEST(TlsClique, PureNoiseIsInvalid) {
    const Correspondences c = syntheticCorrespondences(2000, 1.0, Transform(), 9);
    TlsCliqueReport report;
    const CoarseEstimate estimate = estimateTlsClique(c, {}, &report);
    EXPECT_FALSE(estimate.validity.valid) << "max clique " << report.max_clique;
    ASSERT_FALSE(estimate.validity.reasons.empty());
    EXPECT_NE(estimate.validity.reasons[0].text().find("unreliable"), std::string::npos) << estimate.validity.reasons[0];
}

TEST(Fine, EveryMethodRefinesTheSampleRoomFromANearbyPose) {
    sample::SampleSceneParams params;
    params.scan_points = 40000;
    params.splats = 30000;
    params.floater_fraction = 0.0;
    const auto scene = sample::generateSampleScene(params);
    const PointCloud source = filters::gaussianCentres(scene.reconstruction, {});
    const Transform truth = scene.reconstruction_to_scan;
    const Transform start = someMotion(3, 0.05) * truth;
    PointCloud target = scene.scan;
    for (FineMethod method : {FineMethod::IcpPointToPoint, FineMethod::Gicp, FineMethod::Vgicp}) {
        FineParams fine;
        fine.method = method;
        const FineEstimate estimate = refine(source, target, start, fine);
        EXPECT_TRUE(estimate.validity.valid) << toString(method);
        EXPECT_LT(estimate.transform.rotationErrorDegrees(truth), 0.5) << toString(method);
        EXPECT_LT(estimate.transform.translationErrorMetres(truth), 0.01) << toString(method);
        EXPECT_FALSE(estimate.history.empty());
    }
    // A correspondence distance of a quarter of the room: too many points per grid cell, so ICP
    // finds nearest points with the k-d tree instead, to the same pose.
    FineParams far;
    far.method = FineMethod::IcpPointToPoint;
    far.max_correspondence_m = 1.0;
    const FineEstimate by_tree = refine(source, target, start, far);
    EXPECT_LT(by_tree.transform.rotationErrorDegrees(truth), 0.5);
    EXPECT_LT(by_tree.transform.translationErrorMetres(truth), 0.01);
    FineParams too_few;
    too_few.covariance_neighbours = 2;
    EXPECT_THROW(refine(source, target, start, too_few), ParameterError);
}

TEST(Filters, CropDensityAnisotropyAndOpacity) {
    GaussianCloud g;
    g.resize(6, 0);
    const float xyz[6][3] = {{0, 0, 0}, {0.01f, 0, 0}, {0.02f, 0, 0}, {5, 5, 5}, {20, 0, 0}, {0.03f, 0, 0}};
    const float rho[6] = {1e-3f, 1e-2f, 0.5f, 1e-4f, 1e-3f, 1.0f};
    for (int i = 0; i < 6; ++i) {
        for (int k = 0; k < 3; ++k) g.means[3 * i + k] = xyz[i][k];
        g.log_scales[3 * i] = 0.0f;
        g.log_scales[3 * i + 1] = 0.0f;
        g.log_scales[3 * i + 2] = std::log(rho[i]);
        g.rotations[4 * i] = 1.0f;
        g.opacity_logits[i] = i == 5 ? -5.0f : 2.0f;
    }
    filters::FilterStats stats;
    const auto cropped = filters::sphereCrop(g.means, {}, Eigen::Vector3f::Zero(), 10.0f, &stats);
    EXPECT_EQ(cropped, (filters::Indices{0, 1, 2, 3, 5}));
    EXPECT_EQ(stats.kept, 5u);
    const auto dense = filters::voxelDensity(g.means, cropped, 0.2f, 3);
    EXPECT_EQ(dense, (filters::Indices{0, 1, 2, 5}));  // the lone splat at (5, 5, 5) goes
    const filters::AnisotropyIndex index(g, dense);
    EXPECT_FLOAT_EQ(index.medianRho(), 0.5f * (1e-2f + 0.5f));
    EXPECT_EQ(index.kept(0.1f), (filters::Indices{0, 1}));
    EXPECT_EQ(index.countKept(1.0f), 4u);
    EXPECT_THROW(index.kept(0.0f), ParameterError);
    EXPECT_THROW(index.kept(std::nanf("")), ParameterError);
    EXPECT_EQ(filters::opacityAtLeast(g, dense, 0.5f), (filters::Indices{0, 1, 2}));
    float tau_used = 0;
    EXPECT_EQ(filters::anisotropyAtMost(g, dense, -1.0f, &tau_used), (filters::Indices{0, 1}));  // median of 4 values
    EXPECT_FLOAT_EQ(tau_used, index.medianRho());
    EXPECT_EQ(filters::anisotropyAtMost(g, dense, 1.0f), dense);
    EXPECT_THROW(filters::sphereCrop(g.means, {}, Eigen::Vector3f::Zero(), -1.0f), ParameterError);
    EXPECT_THROW(filters::voxelDensity(g.means, {}, 0.0f, 3), ParameterError);
}

class TurboOutliers : public ::testing::TestWithParam<double> {};

TEST_P(TurboOutliers, RecoversRotationWithinTwoDegrees) {
    const Transform truth = someMotion(30, 0.5);
    const Correspondences c = syntheticCorrespondences(2000, GetParam(), truth, 6);
    const CoarseEstimate estimate = estimateTurboClique(c);
    EXPECT_TRUE(estimate.validity.valid) << estimate.inliers.size();
    EXPECT_LT(estimate.transform.rotationErrorDegrees(truth), 2.0);
}
INSTANTIATE_TEST_SUITE_P(Outliers, TurboOutliers, ::testing::Values(0.5, 0.9, 0.95));

TEST(TurboClique, PureNoiseIsInvalid) {
    const Correspondences c = syntheticCorrespondences(2000, 1.0, Transform(), 10);
    EXPECT_FALSE(estimateTurboClique(c).validity.valid);
}

TEST(RansacAndFgr, RecoverFromHalfOutliers) {
    const Transform truth = someMotion(30, 0.5);
    const Correspondences c = syntheticCorrespondences(1000, 0.5, truth, 7);
    RansacParams ransac;
    ransac.iterations = 2000;
    const CoarseEstimate r = estimateRansac(c, ransac);
    EXPECT_TRUE(r.validity.valid);
    EXPECT_LT(r.transform.rotationErrorDegrees(truth), 2.0);
    // FGR starts from identity; with a 30 degree offset and half outliers it still converges.
    const CoarseEstimate f = estimateFgr(c);
    EXPECT_TRUE(f.validity.valid);
    EXPECT_LT(f.transform.rotationErrorDegrees(truth), 2.0);
    // Deterministic for a seed.
    EXPECT_TRUE(estimateRansac(c, ransac).transform.isApprox(r.transform, 0.0));
}
