#include "open3d_baseline.h"

#include <open3d/geometry/KDTreeSearchParam.h>
#include <open3d/geometry/PointCloud.h>
#include <open3d/pipelines/registration/FastGlobalRegistration.h>
#include <open3d/pipelines/registration/Feature.h>
#include <open3d/pipelines/registration/Registration.h>

#include <chrono>

namespace mrc::bench {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::shared_ptr<open3d::geometry::PointCloud> toOpen3d(const PointCloud& cloud) {
    auto out = std::make_shared<open3d::geometry::PointCloud>();
    out->points_.resize(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) out->points_[i] = cloud.position(i).cast<double>();
    return out;
}
}  // namespace

BaselineRun open3dPipeline(const PointCloud& source_cloud, const PointCloud& target_cloud, bool use_fgr,
                           const BaselineSettings& settings) {
    namespace reg = open3d::pipelines::registration;
    BaselineRun run;
    const auto start = Clock::now();
    auto source = toOpen3d(source_cloud)->VoxelDownSample(settings.voxel_m);
    auto target = toOpen3d(target_cloud)->VoxelDownSample(settings.voxel_m);
    const auto f0 = Clock::now();
    // As Open3D's global registration tutorial configures them: hybrid searches, at most 30
    // neighbours for normals and 100 for FPFH (a radius-only search took 6.2 s on the room).
    const open3d::geometry::KDTreeSearchParamHybrid normal_search(settings.normal_radius_m, 30);
    const open3d::geometry::KDTreeSearchParamHybrid fpfh_search(settings.fpfh_radius_m, 100);
    source->EstimateNormals(normal_search);
    target->EstimateNormals(normal_search);
    const auto source_fpfh = reg::ComputeFPFHFeature(*source, fpfh_search);
    const auto target_fpfh = reg::ComputeFPFHFeature(*target, fpfh_search);
    run.fpfh_seconds = since(f0);
    const auto c0 = Clock::now();
    reg::RegistrationResult coarse;
    if (use_fgr) {
        reg::FastGlobalRegistrationOption option;
        option.maximum_correspondence_distance_ = settings.fgr_distance_m;
        coarse = reg::FastGlobalRegistrationBasedOnFeatureMatching(*source, *target, *source_fpfh, *target_fpfh, option);
    } else {
        const reg::CorrespondenceCheckerBasedOnEdgeLength edge(0.9);
        const reg::CorrespondenceCheckerBasedOnDistance distance(settings.ransac_distance_m);
        coarse = reg::RegistrationRANSACBasedOnFeatureMatching(
            *source, *target, *source_fpfh, *target_fpfh, settings.mutual, settings.ransac_distance_m, reg::TransformationEstimationPointToPoint(false), 3,
            {edge, distance}, reg::RANSACConvergenceCriteria(100000, 0.999));
    }
    run.coarse_seconds = since(c0);
    const auto i0 = Clock::now();
    const auto fine = reg::RegistrationICP(*source, *target, settings.fine_distance_m, coarse.transformation_,
                                           reg::TransformationEstimationPointToPoint(false));
    run.fine_seconds = since(i0);
    run.total_seconds = since(start);
    run.transform = Transform::fromMatrix(fine.transformation_, 1e-4);
    return run;
}

}  // namespace mrc::bench
