// Registration speed, accuracy and memory on a synthetic room (the Registration issue's setting:
// 1.5 M target points, σ 2 mm; 1.0 M source splats, σ 3 mm, 30° / 0.5 m apart), ours against
// PCL's classic pipeline (VoxelGrid, FPFHEstimationOMP, SampleConsensusPrerejective, GICP) on the
// same inputs, in the same run. Prints one table; run with ./mrc bench.
#include "heap_accounting.h"
#include "open3d_baseline.h"
#include "../common/shared_pair_settings.h"
#include "mrc/filters/filters.h"
#include "mrc/io/load.h"
#include "mrc/registration/residuals.h"
#include "mrc/document/registration_document.h"
#include "mrc/registration/max_clique.h"
#include "mrc/registration/pipeline.h"
#include "mrc/registration/preprocess.h"
#include "mrc/registration/tls_clique.h"
#include "mrc/sample/sample_scene.h"
#include "mrc/util/random.h"

#include <pcl/features/fpfh_omp.h>
#include <pcl/features/normal_3d_omp.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/registration/gicp.h>
#include <pcl/registration/sample_consensus_prerejective.h>
#include <pcl/search/kdtree.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <thread>

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct Errors {
    double rotation_deg, translation_mm;
};
Errors errors(const mrc::Transform& found, const mrc::Transform& truth) {
    return {found.rotationErrorDegrees(truth), 1000.0 * found.translationErrorMetres(truth)};
}

void printRow(const char* name, double seconds, Errors e) {
    std::printf("  %-44s %8.3f s   %7.3f deg  %8.2f mm\n", name, seconds, e.rotation_deg, e.translation_mm);
}

mrc::Transform pclPipeline(const mrc::PointCloud& source, const mrc::PointCloud& target, double& fpfh_s, double& ransac_s,
                           const mrc::bench::BaselineSettings& settings = {}) {
    using Cloud = pcl::PointCloud<pcl::PointNormal>;
    auto toPcl = [](const mrc::PointCloud& c) {
        auto out = std::make_shared<Cloud>();
        out->resize(c.size());
        for (std::size_t i = 0; i < c.size(); ++i) (*out)[i].getVector3fMap() = c.position(i);
        return out;
    };
    auto downsample = [&](const Cloud::Ptr& in) {
        pcl::VoxelGrid<pcl::PointNormal> grid;
        const auto leaf = static_cast<float>(settings.voxel_m);
        grid.setLeafSize(leaf, leaf, leaf);
        grid.setInputCloud(in);
        auto out = std::make_shared<Cloud>();
        grid.filter(*out);
        return out;
    };
    auto s = downsample(toPcl(source)), t = downsample(toPcl(target));
    const auto f0 = Clock::now();
    auto features = [&](const Cloud::Ptr& c) {
        // 0: every core, as ours and Open3D use (pinned to 2 before, which handicapped PCL on larger machines).
        pcl::NormalEstimationOMP<pcl::PointNormal, pcl::PointNormal> normals(0);
        normals.setInputCloud(c);
        normals.setRadiusSearch(settings.normal_radius_m);
        normals.compute(*c);
        pcl::FPFHEstimationOMP<pcl::PointNormal, pcl::PointNormal, pcl::FPFHSignature33> fpfh(0);
        fpfh.setInputCloud(c);
        fpfh.setInputNormals(c);
        fpfh.setRadiusSearch(settings.fpfh_radius_m);
        auto out = std::make_shared<pcl::PointCloud<pcl::FPFHSignature33>>();
        fpfh.compute(*out);
        return out;
    };
    auto sf = features(s), tf = features(t);
    fpfh_s = since(f0);
    const auto r0 = Clock::now();
    pcl::SampleConsensusPrerejective<pcl::PointNormal, pcl::PointNormal, pcl::FPFHSignature33> ransac;
    ransac.setInputSource(s);
    ransac.setSourceFeatures(sf);
    ransac.setInputTarget(t);
    ransac.setTargetFeatures(tf);
    ransac.setMaximumIterations(50000);
    ransac.setNumberOfSamples(3);
    ransac.setCorrespondenceRandomness(5);
    ransac.setSimilarityThreshold(0.9f);
    ransac.setMaxCorrespondenceDistance(static_cast<float>(settings.ransac_distance_m));
    ransac.setInlierFraction(0.25f);
    Cloud aligned;
    ransac.align(aligned);
    ransac_s = since(r0);
    pcl::GeneralizedIterativeClosestPoint<pcl::PointNormal, pcl::PointNormal> gicp;
    gicp.setInputSource(s);
    gicp.setInputTarget(t);
    gicp.setMaxCorrespondenceDistance(settings.fine_distance_m);
    gicp.align(aligned, ransac.getFinalTransformation());
    return mrc::Transform::fromMatrix(gicp.getFinalTransformation().cast<double>(), 1e-3);
}


// The clique search of TLS-clique alone: the consistency graph, then the maximum clique.
void printCliqueSearch(const char* what, const mrc::Correspondences& c, const mrc::registration::TlsCliqueParams& tls) {
    const auto g0 = Clock::now();
    const auto graph = mrc::registration::lengthConsistencyGraph(c, 1.0, 2.0 * tls.noise_bound_m);
    const double graph_s = since(g0);
    const auto q0 = Clock::now();
    const auto clique = mrc::registration::maxClique(graph, tls.max_clique_time_s);
    std::printf("    max clique of %s %zu correspondences: graph %.4f s, clique %zu (%s, max core %zu) %.4f s\n", what, c.size(),
                graph_s, clique.vertices.size(), clique.exact ? "exact" : "budget ran out", clique.max_core, since(q0));
}

// A baseline that lost the pose is no speed reference: the ratio against the fastest of those
// (seconds, pose) that came within 2° / 0.2 m of the reference.
void printRatioAgainstThoseThatFound(double ours_s, const mrc::Transform& reference,
                                     std::initializer_list<std::pair<double, mrc::Transform>> baselines) {
    double fastest_found = std::numeric_limits<double>::infinity();
    for (const auto& [seconds, found] : baselines)
        if (found.rotationErrorDegrees(reference) < 2.0 && found.translationErrorMetres(reference) < 0.2)
            fastest_found = std::min(fastest_found, seconds);
    if (std::isfinite(fastest_found))
        std::printf("       against the fastest baseline within 2 deg / 0.2 m of the reference: %.1fx\n", fastest_found / ours_s);
    else
        std::printf("       no baseline came within 2 deg / 0.2 m of the reference\n");
}

// A real pair from ../shared/data/registration with its reference pose; ours and the baselines
// run with the same settings.
struct SharedPair {
    const char* name;
    std::string source, target, reference;  // file names in the folder
    mrc::registration::PipelineParams ours;
    mrc::bench::BaselineSettings baselines;
};

// Skipped with a message when the data is absent.
void compareOnSharedPair(const SharedPair& pair) {
    const std::string dir = MRC_SHARED_DATA_DIR "/registration/";
    if (!std::filesystem::exists(dir + pair.source)) {
        std::printf("\n%s: not found in %s, skipped.\n", pair.name, dir.c_str());
        return;
    }
    const auto source = std::get<mrc::PointCloud>(mrc::io::load(dir + pair.source).data);
    const auto target = std::get<mrc::PointCloud>(mrc::io::load(dir + pair.target).data);
    const mrc::Transform reference = mrc::document::readTransformFile(dir + pair.reference);
    const auto o0 = Clock::now();
    const auto ours = mrc::registration::registerAssets(source, target, pair.ours);
    const double ours_s = since(o0);
    double fpfh = 0, ransac = 0;
    const auto p0 = Clock::now();
    const mrc::Transform pcl_found = pclPipeline(source, target, fpfh, ransac, pair.baselines);
    const double pcl_s = since(p0);
    const auto o3d_ransac = mrc::bench::open3dPipeline(source, target, false, pair.baselines);
    const auto o3d_fgr = mrc::bench::open3dPipeline(source, target, true, pair.baselines);
    std::printf("\n%s (%zu / %zu points), against its reference pose:\n", pair.name, source.size(), target.size());
    // A judge that needs no reference: how far the moved source lies from the target's local
    // planes, over all points (median, and the share within 2 cm).
    auto printRowWithResiduals = [&](const char* name, double seconds, const mrc::Transform& found) {
        mrc::registration::ResidualParams residual_params;
        residual_params.mode = mrc::registration::ResidualMode::LocalPlane;
        const auto r = mrc::registration::computeResiduals(source.positions, found, target, residual_params);
        printRow(name, seconds, errors(found, reference));
        std::printf("      point-to-plane residual: median %.2f mm, within 2 cm %.1f %%\n", 1000.0 * r.median_m, 100.0 * r.within_2cm);
    };
    printRowWithResiduals(ours.validity.valid ? "ours (valid)" : "ours (INVALID)", ours_s, ours.transform);
    printRowWithResiduals("PCL: VoxelGrid + FPFH + RANSAC-prerejective + GICP", pcl_s, pcl_found);
    printRowWithResiduals("Open3D 0.16: FPFH + RANSAC + ICP", o3d_ransac.total_seconds, o3d_ransac.transform);
    printRowWithResiduals("Open3D 0.16: FPFH + FGR + ICP", o3d_fgr.total_seconds, o3d_fgr.transform);
    printRowWithResiduals("the reference pose itself", 0.0, reference);
    // Only baselines that found the pose count for the ratio: a fast wrong answer is no reference.
    std::printf("Ratio (goal: >= 3x):\n");
    printRatioAgainstThoseThatFound(ours_s, reference, {{pcl_s, pcl_found}, {o3d_ransac.total_seconds, o3d_ransac.transform},
                                                        {o3d_fgr.total_seconds, o3d_fgr.transform}});
}

// small_gicp's outdoor LiDAR pair with the paper's settings; PCL's office keypoint pair with the
// settings of tests/unit/test_pipeline.cpp (radii scaled to its 0.3 m keypoint spacing).
void compareOnSharedPairs() {
    compareOnSharedPair({"Shared LiDAR pair (small_gicp)", "smallgicp-source.ply", "smallgicp-target.ply",
                         "smallgicp-T_target_source.txt", mrc::registration::preset("paper-realworld"), {}});
    SharedPair office{"PCL office keypoint pair", "pcl-office1_keypoints.pcd", "pcl-office2_keypoints.pcd",
                      "pcl-office1_to_office2.txt", mrc::test::officeKeypointParams(), {}};
    office.baselines = {.voxel_m = 0.05, .normal_radius_m = 3.0, .fpfh_radius_m = 6.0, .mutual = false,  // as ours
                        .ransac_distance_m = 0.3, .fgr_distance_m = 0.3, .fine_distance_m = 0.5};
    compareOnSharedPair(office);
}

// The same room, furnished alike, at 6 x 5 and 10 x 8 m (the paper's 10 m crop holds both), 2.8 m
// high, with no flags (the auto preset): end to end against the 0.5 s goal, with the keypoint
// budget and without it (features.max_keypoints = 0), same run.
void largerRooms(mrc::sample::SampleSceneParams params) {
    std::printf("\nLarger furnished rooms, no flags (1.5 M scan points, 1.0 M splats, 2.8 m high), mean of 3:\n");
    for (const auto& [width, depth] : {std::pair{6.0, 5.0}, std::pair{10.0, 8.0}}) {
        params.room_width_m = width;
        params.room_depth_m = depth;
        params.room_height_m = 2.8;
        const auto scene = mrc::sample::generateSampleScene(params);
        for (const std::size_t budget : {mrc::registration::preset("auto").features.max_keypoints, std::size_t(0)}) {
            mrc::registration::PipelineParams p = mrc::registration::preset("auto");
            p.features.max_keypoints = budget;
            double seconds = 0;
            mrc::registration::RegistrationResult r;
            constexpr int kRuns = 3;
            for (int i = 0; i < kRuns; ++i) {
                r = mrc::registration::registerAssets(scene.reconstruction, scene.scan, p);
                seconds += r.total_seconds / kRuns;
            }
            double features_s = 0;
            for (const auto& t : r.timings)
                if (t.stage == "features" || t.stage == "match") features_s += t.seconds;
            const Errors e = errors(r.transform, scene.reconstruction_to_scan);
            std::printf("  %4.0f x %.0f m, %s: %.3f s (goal <= 0.5 s; features + matching %.3f s), %zu / %zu keypoints, "
                        "%zu / %zu described, clique %zu, %s, %.3f deg / %.2f mm\n",
                        width, depth, budget ? "keypoint budget" : "all keypoints  ", seconds, features_s, r.source_keypoints,
                        r.target_keypoints, r.described_keypoints.first, r.described_keypoints.second, r.tls.max_clique,
                        r.validity.valid ? "valid" : "INVALID", e.rotation_deg, e.translation_mm);
        }
    }
}

}  // namespace

int main() {
    // MRC_BENCH_SHARED_PAIRS_ONLY=1: only the shared real pairs (ours and the baselines).
    if (std::getenv("MRC_BENCH_SHARED_PAIRS_ONLY")) {
        compareOnSharedPairs();
        return 0;
    }
    mrc::sample::SampleSceneParams params;
    params.scan_points = 1'500'000;
    params.scan_noise_m = 0.002;
    params.splats = 1'000'000;
    params.splat_position_noise_m = 0.003;
    params.offset_rotation_deg = 30.0;
    params.offset_translation_m = 0.5;
    std::printf("Generating the synthetic room (1.5 M scan points, 1.0 M splats, 30 deg / 0.5 m apart)...\n");
    const auto scene = mrc::sample::generateSampleScene(params);
    const mrc::Transform& truth = scene.reconstruction_to_scan;
    const std::size_t input_bytes = scene.scan.memoryBytes() + scene.reconstruction.memoryBytes();

    const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    std::printf("\nStage timings, ours (%u threads; PCL and Open3D get the same cores):\n", threads);
    const auto d0 = Clock::now();
    const mrc::PointCloud merged = [&] {
        mrc::PointCloud m = scene.scan;
        const auto centres = mrc::filters::gaussianCentres(scene.reconstruction, {});
        m.positions.insert(m.positions.end(), centres.positions.begin(), centres.positions.end());
        m.colors.clear();
        return m;
    }();
    const double merge_s = since(d0);
    const auto ds0 = Clock::now();
    const auto down = mrc::registration::voxelDownsample(merged, 0.1f);
    std::printf("  downsampling %zu points to %zu: %.3f s (goal <= 0.060 s)\n", merged.size(), down.size(), since(ds0));
    (void)merge_s;

    // Synthetic correspondences in a room-sized box, the first 60 % outliers.
    auto syntheticCorrespondences = [&](int count) {
        mrc::Random random(3);
        mrc::Correspondences c;
        c.source.resize(3, count);
        c.target.resize(3, count);
        for (int i = 0; i < count; ++i) {
            const Eigen::Vector3d p(random.uniform(0, 5), random.uniform(0, 3), random.uniform(0, 4));
            c.source.col(i) = p;
            c.target.col(i) = i < count * 3 / 5 ? Eigen::Vector3d(random.uniform(0, 5), random.uniform(0, 3), random.uniform(0, 4))
                                                : truth.apply(p);
        }
        return c;
    };
    // TLS-clique alone on 5 000 synthetic correspondences.
    {
        const mrc::Correspondences c = syntheticCorrespondences(5000);
        const auto t0 = Clock::now();
        mrc::registration::estimateTlsClique(c);
        const double first_s = since(t0);
        const auto t1 = Clock::now();
        mrc::registration::estimateTlsClique(c);
        std::printf("  TLS-clique on 5 000 correspondences: %.3f s (goal <= 0.050 s; the first call %.3f s)\n", since(t1), first_s);
        printCliqueSearch("5 000 synthetic", c, {});
    }
    // Bounded memory where TEASER++ needs O(N²) (50 GB at 30 000): time and peak heap.
    for (const int count : {10000, 30000}) {
        const mrc::Correspondences c = syntheticCorrespondences(count);
        const std::size_t heap_before = startPeakMeasurement();
        const auto t0 = Clock::now();
        const auto estimate = mrc::registration::estimateTlsClique(c);
        const double seconds = since(t0);
        std::printf("  TLS-clique on %d correspondences: %.3f s, peak heap %.1f MB (goal for 10 000: < 1 s, < 1 GB), "
                    "error %.3f deg, %s\n", count, seconds, static_cast<double>(g_peak.load() - heap_before) / 1e6,
                    estimate.transform.rotationErrorDegrees(truth), estimate.validity.valid ? "valid" : "INVALID");
    }

    // The τ slider: re-filtering 1 M splats for a new τ.
    {
        const auto b0 = Clock::now();
        const mrc::filters::AnisotropyIndex index(scene.reconstruction, {});
        const double build_s = since(b0);
        std::vector<std::uint8_t> mask;
        const auto k0 = Clock::now();
        int changes = 0;
        for (float tau = 1e-4f; tau < 1.0f; tau *= 1.5f, ++changes) index.keptMask(tau, mask);
        std::printf("  anisotropy index of 1 M splats: built once in %.3f s; a new tau costs %.2f ms (goal <= 16 ms)\n",
                    build_s, 1000.0 * since(k0) / changes);
    }

    // MRC_BENCH_PROFILE_PIPELINE=N: only the pipeline, N times (for perf record), then stop.
    if (const char* repeat = std::getenv("MRC_BENCH_PROFILE_PIPELINE")) {
        for (int i = 0; i < std::atoi(repeat); ++i) {
            const auto r = mrc::registration::registerAssets(scene.reconstruction, scene.scan, mrc::registration::preset("paper-realworld"));
            std::printf("run %d: %.3f s\n", i, r.total_seconds);
        }
        return 0;
    }
    const std::size_t before = startPeakMeasurement();
    const mrc::registration::PipelineParams pipeline = mrc::registration::preset("paper-realworld");
    const auto o0 = Clock::now();
    const auto result = mrc::registration::registerAssets(scene.reconstruction, scene.scan, pipeline);
    const double ours_s = since(o0);
    const double peak_ratio = static_cast<double>(g_peak.load() - before) / static_cast<double>(input_bytes);
    for (const auto& stage : result.timings) std::printf("  %-10s %.3f s\n", stage.stage.c_str(), stage.seconds);
    std::printf("  fine stage: iterations %.3f s, covariances and voxel map %.3f s (%zu iterations)\n",
                result.fine_iteration_seconds, result.fine_preparation_seconds, result.fine_history.size());
    std::printf("  VGICP from the coarse pose on the pipeline's fine clouds (%.2f m voxels), covariances included: "
                "%.3f s (goal <= 0.030 s)\n", pipeline.fine_voxel_m, result.fine_iteration_seconds + result.fine_preparation_seconds);
    std::printf("  end to end %.3f s (goal <= 0.5 s), error %.3f deg / %.2f mm (goal <= 0.1 deg / 2 mm)\n", ours_s,
                errors(result.transform, truth).rotation_deg, errors(result.transform, truth).translation_mm);
    {
        // VGICP alone from the coarse pose, on the fine-stage clouds (covariances included).
        const auto source = mrc::registration::voxelDownsample(mrc::filters::gaussianCentres(scene.reconstruction, {}), 0.05f);
        const auto target = mrc::registration::voxelDownsample(scene.scan, 0.05f);
        const auto v0 = Clock::now();
        const auto fine = mrc::registration::refine(source, target, result.coarse_transform, pipeline.fine);
        std::printf("  VGICP from the coarse pose on 0.05 m clouds (%zu / %zu points): %.3f s in all: iterations %.3f s, "
                    "covariances and voxel map %.3f s\n", source.size(), target.size(), since(v0), fine.iteration_seconds,
                    fine.preparation_seconds);
    }
    printCliqueSearch("the room's", result.coarse_correspondences, pipeline.tls);
    std::printf("  verdict: %s; %zu -> %zu source points after filters (tau %.2e), %zu correspondences, clique %zu\n",
                result.validity.valid ? "valid" : "INVALID", result.source_points, result.source_after_filters,
                static_cast<double>(result.tau_used), result.correspondences, result.tls.max_clique);
    std::printf("  peak heap during registration: %.2f x the input clouds (goal <= 2)\n", peak_ratio);
    {
        // The auto preset (the default) against the fixed paper preset, same room, same run: on a
        // room auto chooses the paper's values, so the difference is its measurement (goal: <= 5 %).
        double fixed_s = 0, auto_s = 0, measure_s = 0;
        constexpr int kRuns = 3;
        for (int i = 0; i < kRuns; ++i) {
            fixed_s += mrc::registration::registerAssets(scene.reconstruction, scene.scan, pipeline).total_seconds / kRuns;
            const auto automatic = mrc::registration::registerAssets(scene.reconstruction, scene.scan, mrc::registration::preset("auto"));
            auto_s += automatic.total_seconds / kRuns;
            for (const auto& stage : automatic.timings)
                if (stage.stage == "scale") measure_s += stage.seconds / kRuns;
            if (i == 0) std::printf("  auto: %s\n", automatic.scale.explanation.text().c_str());
        }
        std::printf("  auto against the fixed preset, mean of %d: %.3f s against %.3f s; the measurement %.3f s = %.1f %% of auto's "
                    "total (goal <= 5 %%)\n", kRuns, auto_s, fixed_s, measure_s, 100.0 * measure_s / auto_s);
    }

    largerRooms(params);
    if (std::getenv("MRC_BENCH_OURS_ONLY")) return 0;  // quick turns while tuning: no baselines

    // The baselines start from the points our filters leave (their filtering is not timed; ours is).
    struct {
        mrc::PointCloud source, target;
    } const filtered{mrc::registration::sourcePointsAfterFilters(scene.reconstruction, pipeline.source),
                     mrc::registration::targetPointsAfterFilters(scene.scan, pipeline.target)};
    std::printf("\nBaselines' input, as our filters leave it: %zu source / %zu target points\n", filtered.source.size(),
                filtered.target.size());
    double pcl_fpfh = 0, pcl_ransac = 0;
    const auto p0 = Clock::now();
    const mrc::Transform pcl_found = pclPipeline(filtered.source, filtered.target, pcl_fpfh, pcl_ransac);
    const double pcl_s = since(p0);

    const auto open3d_ransac = mrc::bench::open3dPipeline(filtered.source, filtered.target, false);
    const auto open3d_fgr = mrc::bench::open3dPipeline(filtered.source, filtered.target, true);

    std::printf("\nEnd to end on the same room:                            time      rotation   translation\n");
    printRow("ours: filters + FPFH + TLS-clique + VGICP", ours_s, errors(result.transform, truth));
    printRow("PCL: VoxelGrid + FPFH + RANSAC-prerejective + GICP", pcl_s, errors(pcl_found, truth));
    printRow("Open3D 0.16: FPFH + RANSAC + ICP", open3d_ransac.total_seconds, errors(open3d_ransac.transform, truth));
    printRow("Open3D 0.16: FPFH + FGR + ICP", open3d_fgr.total_seconds, errors(open3d_fgr.transform, truth));
    std::printf("  PCL stages: FPFH %.3f s, RANSAC %.3f s\n", pcl_fpfh, pcl_ransac);
    std::printf("  Open3D stages: FPFH %.3f s, RANSAC %.3f s / FGR %.3f s, ICP %.3f s\n", open3d_ransac.fpfh_seconds,
                open3d_ransac.coarse_seconds, open3d_fgr.coarse_seconds, open3d_ransac.fine_seconds);
    // Only baselines that found the pose count for the ratio: a fast wrong answer is no reference.
    std::printf("\nRatio, end to end (goal: >= 3x):\n");
    printRatioAgainstThoseThatFound(ours_s, truth, {{pcl_s, pcl_found}, {open3d_ransac.total_seconds, open3d_ransac.transform},
                                                    {open3d_fgr.total_seconds, open3d_fgr.transform}});
    compareOnSharedPairs();
    return 0;
}
