#include "mrc/eval/controlled_bench.h"
#include "mrc/registration/pipeline.h"
#include "mrc/sample/sample_scene.h"
#include "mrc/util/error.h"
#include "test_helpers.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

using namespace mrc;

namespace {

eval::ControlledBenchParams smallBench() {
    eval::ControlledBenchParams p;
    p.scenes = {"closet"};
    p.seeds = {1};
    p.profiles = {sim::SplatProfile::Mcmc};
    p.methods = {"vgicp", "tls+vgicp"};
    p.filters = {true, false};
    p.tau_values = {1.0, 1e-2};
    p.splats = 20000;
    p.walk_seconds = 4.5;
    return p;
}

std::string readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

TEST(ControlledBench, TableAndSweepHaveThePapersShape) {
    std::vector<std::string> lines;
    const eval::ControlledBenchReport report = eval::runControlledBench(smallBench(), [&](const std::string& line) {
        lines.push_back(line);
        return true;
    });
    ASSERT_EQ(report.table_runs.size(), 4u);  // 1 scene x 1 profile x 2 filter settings x 2 methods
    ASSERT_EQ(report.sweep_runs.size(), 3u);  // tau 1, 1e-2 and the median
    EXPECT_EQ(lines.size(), 7u);
    for (const auto& r : report.table_runs) {
        EXPECT_EQ(r.input.tau, 1.0);  // the table's filters are crop + density only
        if (r.input.method == "vgicp") {
            EXPECT_FALSE(r.success) << "a fine method alone cannot undo an arbitrary SfM frame";
        }
        if (r.input.method == "tls+vgicp" && r.input.filters) {
            EXPECT_TRUE(r.success) << r.translation_error_m << " m";
            EXPECT_LT(r.registration_error_m, 0.03);
        }
    }
    EXPECT_NEAR(std::log10(report.sweep_runs[2].tau_used), std::log10(0.12), 0.2);  // mcmc: median ρ near 0.12
    EXPECT_NEAR(report.sweep_runs[2].retention, 0.5, 0.05);

    const std::string table = eval::successTableMarkdown(report);
    EXPECT_NE(table.find("With radius crop + density filters"), std::string::npos);
    EXPECT_NE(table.find("Without filters"), std::string::npos);
    EXPECT_NE(table.find("| closet | MCMC |"), std::string::npos);
    EXPECT_NE(table.find("**0/1**"), std::string::npos);  // vgicp alone
    const std::string summary = eval::tauSweepSummary(report);
    EXPECT_NE(summary.find("tau auto"), std::string::npos);

    const std::string dir = test::tempDir("controlled_bench");
    eval::writeControlledBenchReport(report, dir);
    for (const char* name : {"success_table.md", "success_table.csv", "tau_sweep.csv", "summary.json", "tau_sweep_translation.png",
                             "tau_sweep_retention.png"}) {
        const std::string content = readAll(dir + "/" + name);
        EXPECT_GT(content.size(), 50u) << name;
        if (std::string(name).ends_with(".png")) {
            EXPECT_EQ(content.substr(1, 3), "PNG") << name;
        }
    }
    const auto summary_json = nlohmann::json::parse(readAll(dir + "/summary.json"));
    EXPECT_EQ(summary_json["success_table"]["filters"]["vgicp"]["runs"], 1);
    EXPECT_EQ(summary_json["tau_sweep"]["mcmc"].size(), 3u);

    // Any cell can be re-run alone from its JSON, with the same result (determinism).
    const auto& cell = report.table_runs[1];
    const std::string run_file = dir + "/runs/" + eval::runFileName(cell);
    ASSERT_TRUE(std::filesystem::exists(run_file)) << run_file;
    const eval::ControlledResult again = eval::runControlledCase(eval::controlledCaseFromJson(nlohmann::json::parse(readAll(run_file))));
    EXPECT_EQ(again.input.method, cell.input.method);
    EXPECT_EQ(again.success, cell.success);
    EXPECT_DOUBLE_EQ(again.translation_error_m, cell.translation_error_m);
}

TEST(ControlledBench, BadParametersAreRefused) {
    auto p = smallBench();
    p.scenes = {"attic"};
    EXPECT_THROW(eval::runControlledBench(p), ParameterError);
    p = smallBench();
    p.tau_values = {0.0};
    EXPECT_THROW(eval::runControlledBench(p), ParameterError);
    p = smallBench();
    p.methods = {};
    p.filters = {};
    EXPECT_THROW(eval::runControlledBench(p), ParameterError);
    EXPECT_THROW(eval::controlledCaseFromJson(nlohmann::json{{"scene", "closet"}}), ParameterError);
}

TEST(Pipeline, FiltersThatRemoveEverythingGiveAClearVerdict) {
    // The filters read an empty index list as "all": a threshold that keeps nothing must not
    // silently register the unfiltered source.
    const auto scene = sample::generateSampleScene({});
    auto params = registration::preset("paper-realworld");
    params.source.tau = 1e-7;  // the smallest allowed; the sample's splats are all rounder
    const auto result = registration::registerAssets(scene.reconstruction, scene.scan, params);
    EXPECT_FALSE(result.validity.valid);
    EXPECT_EQ(result.source_after_filters, 0u);
    ASSERT_FALSE(result.validity.reasons.empty());
    EXPECT_NE(result.validity.reasons[0].text().find("too few to register"), std::string::npos);
}

// Each room and each seed draws its own unknown SfM frame: seeded by the seed alone, every room of
// the table shared one rotation (105.25°) and one scale (0.412), and the table measured one draw.
TEST(ControlledBench, EachSceneAndSeedDrawsItsOwnSfmFrame) {
    auto prepare = [](const std::string& scene, std::uint64_t seed) {
        eval::ControlledSceneParams p;
        p.scene = scene;
        p.seed = seed;
        p.profile = sim::SplatProfile::Mcmc;
        p.splats = 5000;
        p.walk_seconds = 3.0;
        return eval::prepareControlledScene(p);
    };
    const auto closet = prepare("closet", 1), office = prepare("office", 1), closet2 = prepare("closet", 2);
    const auto closet_again = prepare("closet", 1);
    // The SfM frame's rotation and scale, recovered from each prepared scene's own truth.
    EXPECT_GT(closet.true_transform.rotationErrorDegrees(office.true_transform), 5.0);
    EXPECT_GT(closet.true_transform.rotationErrorDegrees(closet2.true_transform), 5.0);
    EXPECT_GT(std::abs(closet.true_scale / office.true_scale - 1.0), 0.01);
    EXPECT_GT(std::abs(closet.true_scale / closet2.true_scale - 1.0), 0.01);
    // And it stays deterministic: the same scene and seed give the same frame.
    EXPECT_LT(closet.true_transform.rotationErrorDegrees(closet_again.true_transform), 1e-9);
    EXPECT_DOUBLE_EQ(closet.true_scale, closet_again.true_scale);
}

// A real room mesh of the user's (the habitat test room, z up in its file) run with the same
// protocol: scanned along a walk, reconstructed, registered, judged; the cell names its file and
// re-runs alone from its JSON.
TEST(ControlledBench, ARoomMeshOfTheUsersIsABenchmarkScene) {
    MRC_REQUIRE_SHARED_DATA("meshes/habitat-simple_room.glb");
    auto p = smallBench();
    p.scenes.clear();
    p.scene_files = {test::sharedData("meshes/habitat-simple_room.glb")};
    p.methods = {"tls+vgicp"};
    p.filters = {true};
    p.tau_sweep = false;
    const eval::ControlledBenchReport report = eval::runControlledBench(p);
    ASSERT_EQ(report.table_runs.size(), 1u);
    const eval::ControlledResult& r = report.table_runs[0];
    EXPECT_EQ(r.input.scene, "habitat-simple_room");
    EXPECT_GT(r.scan_points, 10000u) << "the walk scanned the room";
    // This room's reconstruction barely holds the pose along one axis (1.5-1.8 % of its splats face
    // it), so the pipeline calls it doubtful, and the camera-pose errors of the 8 draws measured
    // were 1.7-16 cm: the protocol ran and judged; a success is up to the room.
    EXPECT_LT(r.translation_error_m, 0.25);
    EXPECT_LT(r.rotation_error_deg, 5.0);
    const nlohmann::json cell = eval::toJson(r);
    const std::string absolute = std::filesystem::absolute(p.scene_files[0]).lexically_normal().string();
    EXPECT_EQ(cell["scene_file"], absolute);
    const eval::ControlledCase again = eval::controlledCaseFromJson(cell);
    EXPECT_EQ(again.scene_file, absolute);
    // Not a mesh, or not there: said, with the file's name.
    p.scene_files = {test::sharedData("registration/pcl-bun0.pcd")};
    try {
        eval::runControlledBench(p);
        ADD_FAILURE() << "a point cloud is no scene";
    } catch (const ParameterError& e) {
        EXPECT_NE(std::string(e.what()).find("pcl-bun0.pcd"), std::string::npos) << e.what();
    }
    p.scene_files = {"no-such-room.glb"};
    EXPECT_THROW(eval::runControlledBench(p), ParameterError);
}

// Two things the default run got wrong, each for its own reason:
//   - the office, seed 3, standard 3DGS: its scan's cross-section is nearly square (2.72 x 2.65 m),
//     and the clique elected the room turned 180° about the diagonal between up and a wall's
//     normal, floor on the wall, with 39 % fitness and a valid verdict. The turn search puts it
//     back (turn_search.h).
//   - the hall: VGICP paired each point with every voxel of seven, and started at the truth
//     drifted 1.4° away from it (seed 1; 6.4 cm of camera error). Paired with the nearest voxel
//     it stays within 0.3°.
TEST(ControlledBench, ARoomTurnedOntoItsWallRegistersAndVgicpHoldsTheHallsTruePose) {
    eval::ControlledCase c;
    c.scene = "office";
    c.seed = 3;
    c.profile = sim::SplatProfile::Standard;
    c.splats = 60000;
    c.walk_seconds = 6.0;
    c.method = "tls+vgicp";
    c.filters = true;
    c.tau = 1.0;
    const eval::ControlledResult r = eval::runControlledCase(c);
    std::printf("office seed 3: %.2f cm %.2f deg valid %d\n", 100 * r.translation_error_m, r.rotation_error_deg, r.valid ? 1 : 0);
    EXPECT_TRUE(r.success) << 100 * r.translation_error_m << " cm " << r.rotation_error_deg << " deg";
    EXPECT_TRUE(r.valid);

    c.scene = "hall";
    c.seed = 1;
    const eval::PreparedControlledScene hall = eval::prepareControlledScene(c);
    registration::PipelineParams params = registration::preset("paper-replica");
    params.coarse = registration::CoarseMethod::None;
    params.turns.enabled = false;
    const registration::RegistrationResult held = registration::registerAssets(hall.source, hall.scan, params, hall.true_transform);
    const double drift_deg = held.transform.rotationErrorDegrees(hall.true_transform);
    std::printf("hall seed 1, VGICP from the truth: drifts %.2f deg, %.3f m\n", drift_deg, held.transform.translationErrorMetres(hall.true_transform));
    EXPECT_LT(drift_deg, 0.5);
}

// The verdict weighs the placements the turn and shift searches find elsewhere. The hall, seed 1:
// the clique's placement fitted 35 %, a half turn 61 % (upside down), a second half turn from
// there the truth's 68 %, which is kept. The hall, seed 3, without filters: its scan sees 5.4 ×
// 4.2 m of the 7 × 5 m hall, so only the turn whose profiles are laid over the scan's finds the
// truth. The office, seed 2, RANSAC without filters: 0.37 m off at 39 %, the shift search's place
// refines to 48 %: not clearly better, so doubtful rather than valid.
TEST(ControlledBench, PlacementsTheTurnAndShiftSearchesFindElsewhereAreWeighed) {
    eval::ControlledCase c;
    c.splats = 60000;
    c.walk_seconds = 6.0;
    c.tau = 1.0;
    c.profile = sim::SplatProfile::Standard;
    struct Cell {
        const char* scene;
        std::uint64_t seed;
        const char* method;
        bool filters;
        bool success, valid;
    };
    for (const Cell& cell : {Cell{"hall", 1, "tls+vgicp", true, true, true}, Cell{"hall", 3, "tls+vgicp", false, true, true},
                             Cell{"office", 2, "ransac+vgicp", false, false, false}}) {
        c.scene = cell.scene;
        c.seed = cell.seed;
        c.method = cell.method;
        c.filters = cell.filters;
        const eval::ControlledResult r = eval::runControlledCase(c);
        std::printf("%s seed %llu %s %s: %.2f cm %.2f deg, %s\n", cell.scene, static_cast<unsigned long long>(cell.seed), cell.method,
                    cell.filters ? "filters" : "no filters", 100 * r.translation_error_m, r.rotation_error_deg, r.valid ? "valid" : "not valid");
        EXPECT_EQ(r.success, cell.success) << cell.scene << " " << cell.seed << ": " << 100 * r.translation_error_m << " cm";
        EXPECT_EQ(r.valid, cell.valid) << cell.scene << " " << cell.seed;
        EXPECT_FALSE(!r.success && r.valid) << "a wrong placement called valid";
    }
}

// The three rooms that one attempt missed (cliques of 12 among the mutual matches, called
// unreliable): the coarse stage now runs again on every forward match, and all three register.
// Without that second pass the hall's stays unregistered.
TEST(ControlledBench, TooSmallACliqueAmongTheMutualMatchesIsTriedOnEveryForwardMatch) {
    eval::ControlledCase c;
    c.splats = 60000;
    c.walk_seconds = 6.0;
    c.method = "tls+vgicp";
    c.filters = true;
    struct Cell {
        const char* scene;
        std::uint64_t seed;
        sim::SplatProfile profile;
        double tau;
    };
    for (const Cell& cell : {Cell{"office", 1, sim::SplatProfile::Standard, 1.0}, Cell{"studio", 2, sim::SplatProfile::Standard, 1.0},
                             Cell{"hall", 3, sim::SplatProfile::Mcmc, -1.0}}) {
        c.scene = cell.scene;
        c.seed = cell.seed;
        c.profile = cell.profile;
        c.tau = cell.tau;
        const eval::PreparedControlledScene scene = eval::prepareControlledScene(c);
        const eval::ControlledResult r = eval::runControlled(scene, c);
        std::printf("%s seed %llu: %.2f cm %.2f deg, %s\n", cell.scene, static_cast<unsigned long long>(cell.seed), 100 * r.translation_error_m,
                    r.rotation_error_deg, r.valid ? "valid" : "not valid");
        EXPECT_TRUE(r.success) << cell.scene << " " << cell.seed << ": " << 100 * r.translation_error_m << " cm";
        EXPECT_TRUE(r.valid) << cell.scene << " " << cell.seed;
        if (std::string(cell.scene) != "hall") continue;
        registration::PipelineParams params = registration::preset("paper-replica");
        params.source.tau = cell.tau;
        params.features.match.one_way_when_unreliable = false;
        const registration::RegistrationResult mutual_only = registration::registerAssets(scene.source, scene.scan, params);
        EXPECT_FALSE(mutual_only.validity.valid) << "the mutual matches alone held a clique of " << mutual_only.tls.max_clique;
        params.features.match.one_way_when_unreliable = true;
        const registration::RegistrationResult both = registration::registerAssets(scene.source, scene.scan, params);
        EXPECT_TRUE(both.matching.one_way_after_small_clique);
        EXPECT_GT(both.tls.max_clique, mutual_only.tls.max_clique);
    }
}
