#include "mrc/eval/controlled.h"
#include "mrc/io/load.h"
#include "mrc/sim/depth_scanner.h"
#include "mrc/sim/procedural_scene.h"
#include "mrc/sim/synthetic_reconstruction.h"
#include "mrc/util/error.h"
#include "test_helpers.h"

#include <nlohmann/json.hpp>

using namespace mrc;

namespace {

// A 40 x 40 m wall facing +z at z = -distance.
TriangleMesh wall(double distance) {
    TriangleMesh mesh;
    const float z = static_cast<float>(-distance);
    mesh.vertices = {-20, -20, z, 20, -20, z, 20, 20, z, -20, 20, z};
    mesh.faces = {0, 1, 2, 0, 2, 3};
    return mesh;
}

sim::DepthScannerParams cleanParams() {
    sim::DepthScannerParams p;
    p.field_of_view_deg = 10.0;   // near-normal incidence everywhere
    p.resolution = 100;
    p.bad_threshold = 2.0;        // no bad regions
    p.dropout = 0.0;
    p.burst_probability = 0.0;
    p.quantisation_m = 0.0;
    return p;
}

// Standard deviation of the range error of points on the wall.
double rangeNoise(const PointCloud& cloud, double distance) {
    double sum = 0, sum2 = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        const Eigen::Vector3d p = cloud.position(i).cast<double>();
        const double true_range = distance * p.norm() / std::abs(p.z());
        const double e = p.norm() - true_range;
        sum += e;
        sum2 += e * e;
    }
    const double n = static_cast<double>(cloud.size());
    return std::sqrt(sum2 / n - (sum / n) * (sum / n));
}

}  // namespace

TEST(DepthScanner, AxialNoiseMatchesTheModelAtOneAndThreeMetres) {
    for (double distance : {1.0, 3.0}) {
        const sim::DepthScanner scanner(wall(distance));
        const std::vector<Pose> poses(8, Pose());
        sim::ScanStats stats;
        const PointCloud cloud = scanner.scan(poses, cleanParams(), &stats);
        ASSERT_GT(cloud.size(), 70000u);
        // The model's σ at normal incidence, β d² + σ0 (1 + α_d d²) with the documented β 0.002 /m,
        // σ0 1.5 mm, α_d 0.08 /m², worked out by hand: 3.62 mm at 1 m, 20.58 mm at 3 m.
        const double expected = distance == 1.0 ? 0.00362 : 0.02058;
        EXPECT_NEAR(sim::axialNoiseSigma(cleanParams(), distance, 0.0), expected, 1e-9);
        EXPECT_NEAR(rangeNoise(cloud, distance), expected, 0.1 * expected) << distance << " m";
    }
}

TEST(DepthScanner, NothingBeyondMaximumDepthAndDropoutRate) {
    sim::DepthScannerParams p = cleanParams();
    EXPECT_EQ(sim::DepthScanner(wall(6.0)).scan({Pose()}, p).size(), 0u);  // d_max 5 m
    p.dropout = 0.2;
    sim::ScanStats stats;
    const sim::DepthScanner scanner(wall(2.0));
    scanner.scan(std::vector<Pose>(10, Pose()), p, &stats);
    EXPECT_NEAR(static_cast<double>(stats.dropped) / static_cast<double>(stats.rays), 0.2, 0.01);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_LE(scanner.scan({Pose()}, p).size(), 100u * 100u);
}

TEST(DepthScanner, DeterministicForASeed) {
    const sim::DepthScanner scanner(wall(2.0));
    sim::DepthScannerParams p;  // the paper's defaults, bursts and bad regions included
    p.burst_probability = 0.5;
    const std::vector<Pose> poses(6, Pose());
    const PointCloud a = scanner.scan(poses, p), b = scanner.scan(poses, p);
    EXPECT_EQ(a.positions, b.positions);
    p.seed = 2;
    EXPECT_NE(scanner.scan(poses, p).positions, a.positions);
}

TEST(DepthScanner, WalkThroughTheSharedRoom) {
    MRC_REQUIRE_SHARED_DATA("meshes/habitat-simple_room.glb");
    TriangleMesh room = std::get<TriangleMesh>(io::load(test::sharedData("meshes/habitat-simple_room.glb")).data);
    // The room is z-up; the scanner's world is y-up: (x, y, z) -> (x, z, -y).
    for (std::size_t i = 0; i < room.vertexCount(); ++i) {
        const float y = room.vertices[3 * i + 1], z = room.vertices[3 * i + 2];
        room.vertices[3 * i + 1] = z;
        room.vertices[3 * i + 2] = -y;
    }
    Eigen::AlignedBox3d bounds;
    for (std::size_t i = 0; i < room.vertexCount(); ++i) bounds.extend(room.vertex(i).cast<double>());
    const auto poses = sim::roomWalk(bounds, 1.5, 6.0, 0.15);
    EXPECT_EQ(poses.size(), 40u);
    const sim::DepthScanner scanner(room);
    sim::ScanStats stats;
    const PointCloud scan = scanner.scan(poses, {}, &stats);
    EXPECT_GT(scan.size(), 100000u);
    EXPECT_GT(stats.rays, 40u * 160u * 160u - 1);
    Eigen::AlignedBox3d grown = bounds;
    grown.extend(bounds.min() - Eigen::Vector3d::Constant(0.2));
    grown.extend(bounds.max() + Eigen::Vector3d::Constant(0.2));
    std::size_t outside = 0;
    for (std::size_t i = 0; i < scan.size(); ++i) outside += !grown.contains(scan.position(i).cast<double>());
    EXPECT_LT(outside, scan.size() / 1000);
}

TEST(DepthScanner, BadParameters) {
    const sim::DepthScanner scanner(wall(2.0));
    sim::DepthScannerParams p;
    p.resolution = 1;
    EXPECT_THROW(scanner.scan({Pose()}, p), ParameterError);
    EXPECT_THROW(sim::DepthScanner(TriangleMesh{}), ParameterError);
}

TEST(ProceduralScenes, EightDeterministicRoomsThatTheScannerSees) {
    const auto names = sim::sceneNames();
    ASSERT_EQ(names.size(), 8u);
    double previous_area = 0;
    for (const auto& name : names) {
        const TriangleMesh room = sim::proceduralScene(name, 3);
        room.validate();
        Eigen::AlignedBox3d bounds;
        for (std::size_t i = 0; i < room.vertexCount(); ++i) bounds.extend(room.vertex(i).cast<double>());
        const double floor_area = bounds.sizes().x() * bounds.sizes().z();
        EXPECT_GE(bounds.sizes().x(), 3.0 - 1e-6) << name;
        EXPECT_LE(bounds.sizes().x(), 7.0 + 1e-6) << name;
        EXPECT_GE(floor_area, previous_area) << name;
        previous_area = floor_area;
        EXPECT_EQ(sim::proceduralScene(name, 3).vertices, room.vertices);
        EXPECT_NE(sim::proceduralScene(name, 4).vertices, room.vertices);
    }
    const TriangleMesh office = sim::proceduralScene("office");
    Eigen::AlignedBox3d bounds;
    for (std::size_t i = 0; i < office.vertexCount(); ++i) bounds.extend(office.vertex(i).cast<double>());
    const sim::DepthScanner scanner(office);
    sim::ScanStats stats;
    const PointCloud scan = scanner.scan(sim::roomWalk(bounds, 1.6, 3.0, 0.15), {}, &stats);
    EXPECT_GT(scan.size(), stats.rays / 2);  // a closed room: most rays return
    EXPECT_THROW(sim::proceduralScene("castle"), ParameterError);
}

TEST(SyntheticReconstruction, ProfilesSimilarityAndDeterminism) {
    const TriangleMesh room = sim::proceduralScene("office", 2);
    Eigen::AlignedBox3d bounds;
    for (std::size_t i = 0; i < room.vertexCount(); ++i) bounds.extend(room.vertex(i).cast<double>());
    const auto poses = sim::roomWalk(bounds, 1.6, 6.0, 0.15);
    sim::SyntheticReconstructionParams params;
    params.splats = 30000;
    params.pose_noise_m = 0.0;
    params.pose_noise_deg = 0.0;
    const auto mcmc = sim::synthesizeSplats(room, poses, sim::SplatProfile::Mcmc, params);
    const auto standard = sim::synthesizeSplats(room, poses, sim::SplatProfile::Standard, params);
    auto median = [](const GaussianCloud& g) {
        std::vector<float> rho(g.size());
        for (std::size_t i = 0; i < g.size(); ++i) rho[i] = g.anisotropy(i);
        std::nth_element(rho.begin(), rho.begin() + static_cast<std::ptrdiff_t>(rho.size() / 2), rho.end());
        return rho[rho.size() / 2];
    };
    EXPECT_NEAR(std::log10(median(mcmc.splats)), std::log10(0.12), 0.2);
    EXPECT_NEAR(std::log10(median(standard.splats)), std::log10(0.04), 0.2);
    // Standard reconstructions have far-field splats: beyond 10 m of the room, in world units.
    const Transform sfm_to_world = standard.world_to_sfm.inverse();
    std::size_t far = 0;
    for (std::size_t i = 0; i < standard.splats.size(); ++i)
        far += (sfm_to_world.apply(standard.splats.mean(i).cast<double>()) - bounds.center()).norm() > 10.0;
    EXPECT_GT(far, standard.splats.size() / 50);
    // Without pose noise the SfM poses are the true poses under the similarity, exactly.
    ASSERT_EQ(mcmc.estimated_poses.size(), poses.size());
    EXPECT_TRUE((mcmc.world_to_sfm * poses[7]).isApprox(mcmc.estimated_poses[7], 1e-9));
    EXPECT_EQ(sim::synthesizeSplats(room, poses, sim::SplatProfile::Mcmc, params).splats.means, mcmc.splats.means);
    const PointCloud dense = sim::synthesizeMeshSource(room, mcmc.world_to_sfm, sim::MeshSourceProfile::Dense);
    const PointCloud sparse = sim::synthesizeMeshSource(room, mcmc.world_to_sfm, sim::MeshSourceProfile::Sparse);
    EXPECT_GT(dense.size(), 5 * sparse.size());
}

TEST(ControlledBenchmark, ProtocolRecoversTheScaleAndScoresPoses) {
    eval::ControlledCase c;
    c.scene = "closet";
    c.splats = 20000;
    c.walk_seconds = 3.0;
    const eval::ControlledResult r = eval::runControlledCase(c);
    EXPECT_GT(r.scan_points, 100000u);
    EXPECT_NEAR(r.recovered_scale / r.true_scale, 1.0, 0.02);  // Sim(3) of the SfM trajectory
    // TLS-clique + VGICP on the closet lands well inside the paper's 5 cm / 5° success bounds.
    EXPECT_TRUE(r.success);
    EXPECT_LT(r.translation_error_m, 0.03);
    EXPECT_LT(r.rotation_error_deg, 2.0);
    const auto json = eval::toJson(r);
    EXPECT_EQ(json["method"], "tls+vgicp");
    EXPECT_EQ(eval::controlledMethods().size(), 7u);
}

namespace {

// The shape statistics synthetic_reconstruction.cpp's model is measured against.
struct ShapeStats {
    double rho_median = 0, needle_share = 0, round_share = 0, size_median_of_diagonal = 0;
};

ShapeStats shapeStats(const GaussianCloud& g) {
    std::vector<double> rho, size, x, y, z;
    std::size_t needles = 0, round = 0;
    for (std::size_t i = 0; i < g.size(); ++i) {
        Eigen::Vector3f s = g.sigma(i);
        std::sort(s.data(), s.data() + 3);
        rho.push_back(s[0] / s[2]);
        size.push_back(s[2]);
        round += rho.back() > 0.3;
        needles += rho.back() <= 0.3 && s[1] / s[2] < 0.3;
        x.push_back(g.mean(i).x()), y.push_back(g.mean(i).y()), z.push_back(g.mean(i).z());
    }
    auto quantile = [](std::vector<double> v, double q) {
        std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(q * static_cast<double>(v.size())), v.end());
        return v[static_cast<std::size_t>(q * static_cast<double>(v.size()))];
    };
    const double diagonal = std::sqrt(std::pow(quantile(x, 0.98) - quantile(x, 0.02), 2) + std::pow(quantile(y, 0.98) - quantile(y, 0.02), 2) +
                                      std::pow(quantile(z, 0.98) - quantile(z, 0.02), 2));
    const double n = static_cast<double>(g.size());
    return {quantile(rho, 0.5), static_cast<double>(needles) / n, static_cast<double>(round) / n, quantile(size, 0.5) / diagonal};
}

}  // namespace

// The standard profile's splats look like a real standard 3DGS file's: ρ, the share of needles
// and of round splats, and the splats' size against the scene's.
TEST(SyntheticReconstruction, StandardSplatsAreShapedLikeTheRealFile) {
    MRC_REQUIRE_SHARED_DATA("gaussians/biker.spz");
    const ShapeStats real = shapeStats(std::get<GaussianCloud>(io::load(test::sharedData("gaussians/biker.spz")).data));
    const TriangleMesh room = sim::proceduralScene("office", 1);
    Eigen::AlignedBox3d bounds;
    for (std::size_t i = 0; i < room.vertexCount(); ++i) bounds.extend(room.vertex(i).cast<double>());
    sim::SyntheticReconstructionParams params;
    params.splats = 30000;
    const ShapeStats model = shapeStats(sim::synthesizeSplats(room, sim::roomWalk(bounds, 1.6, 6.0, 0.15), sim::SplatProfile::Standard, params).splats);
    std::printf("rho median %.3f / %.3f, needles %.2f / %.2f, round %.3f / %.3f, size %.4f / %.4f of the diagonal (model / biker)\n",
                model.rho_median, real.rho_median, model.needle_share, real.needle_share, model.round_share, real.round_share,
                model.size_median_of_diagonal, real.size_median_of_diagonal);
    EXPECT_NEAR(std::log10(model.rho_median), std::log10(real.rho_median), 0.3);
    EXPECT_NEAR(model.needle_share, real.needle_share, 0.1);
    EXPECT_LT(model.round_share, 0.12);  // biker 4 %; the model's floaters and sky are roundish too
    EXPECT_NEAR(std::log10(model.size_median_of_diagonal), std::log10(real.size_median_of_diagonal), 0.3);
}
