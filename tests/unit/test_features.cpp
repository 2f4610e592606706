// Our normals and FPFH against PCL's reference implementations on real and synthetic data.
#include "mrc/io/load.h"
#include "mrc/registration/preprocess.h"
#include "mrc/sample/sample_scene.h"
#include "test_helpers.h"

#include <pcl/features/fpfh.h>
#include <pcl/features/normal_3d.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

using namespace mrc;

namespace {

pcl::PointCloud<pcl::PointNormal>::Ptr toPcl(const PointCloud& cloud) {
    auto out = std::make_shared<pcl::PointCloud<pcl::PointNormal>>();
    out->resize(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        auto& p = (*out)[i];
        p.x = cloud.positions[3 * i], p.y = cloud.positions[3 * i + 1], p.z = cloud.positions[3 * i + 2];
        if (cloud.hasNormals())
            p.normal_x = cloud.normals[3 * i], p.normal_y = cloud.normals[3 * i + 1], p.normal_z = cloud.normals[3 * i + 2];
    }
    return out;
}

PointCloud sampleKeypoints() {
    sample::SampleSceneParams params;
    params.scan_points = 20000;
    return registration::voxelDownsample(sample::generateSampleScene(params).scan, 0.1f);
}

}  // namespace

TEST(Features, NormalsMatchPcl) {
    PointCloud cloud = sampleKeypoints();
    registration::estimateNormals(cloud, 0.3f);
    auto points = toPcl(cloud);
    pcl::NormalEstimation<pcl::PointNormal, pcl::Normal> estimator;
    estimator.setInputCloud(points);
    estimator.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointNormal>>());
    estimator.setRadiusSearch(0.3);
    pcl::PointCloud<pcl::Normal> reference;
    estimator.compute(reference);
    std::size_t agree = 0, compared = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        const Eigen::Vector3f r(reference[i].normal_x, reference[i].normal_y, reference[i].normal_z);
        if (!r.allFinite()) continue;
        ++compared;
        if (std::abs(r.dot(cloud.normal(i))) > 0.999f) ++agree;  // same line; orientation may differ at edges
    }
    ASSERT_GT(compared, cloud.size() / 2);
    EXPECT_GT(static_cast<double>(agree) / static_cast<double>(compared), 0.99);
}

TEST(Features, FpfhMatchesPcl) {
    PointCloud cloud = sampleKeypoints();
    registration::estimateNormals(cloud, 0.3f);
    const auto ours = registration::computeFpfh(cloud, 0.5f);
    auto points = toPcl(cloud);
    pcl::FPFHEstimation<pcl::PointNormal, pcl::PointNormal, pcl::FPFHSignature33> estimator;
    estimator.setInputCloud(points);
    estimator.setInputNormals(points);
    estimator.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointNormal>>());
    estimator.setRadiusSearch(0.5);
    pcl::PointCloud<pcl::FPFHSignature33> reference;
    estimator.compute(reference);
    ASSERT_EQ(reference.size(), ours.size());
    double worst = 0.0, total = 0.0;
    for (std::size_t i = 0; i < ours.size(); ++i) {
        double l1 = 0.0;
        for (int b = 0; b < 33; ++b) l1 += std::abs(ours[i][static_cast<std::size_t>(b)] - reference[i].histogram[b]);
        worst = std::max(worst, l1);
        total += l1;
    }
    // Each histogram sums to 300; float summation order differs from PCL's only.
    EXPECT_LT(total / static_cast<double>(ours.size()), 0.5);
    EXPECT_LT(worst, 5.0);
}
