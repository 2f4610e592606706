// PCL's normal and FPFH estimation are the reference implementations; they live in this one
// translation unit so their templates are compiled once.
#include "mrc/registration/preprocess.h"

#include "mrc/util/error.h"
#include "mrc/util/voxel_grid.h"

#include <pcl/features/fpfh_omp.h>
#include <pcl/features/normal_3d_omp.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include <tbb/info.h>

namespace mrc::registration {

namespace {

pcl::PointCloud<pcl::PointNormal>::Ptr toPcl(const PointCloud& cloud) {
    auto out = std::make_shared<pcl::PointCloud<pcl::PointNormal>>();
    out->resize(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        auto& p = (*out)[i];
        p.x = cloud.positions[3 * i];
        p.y = cloud.positions[3 * i + 1];
        p.z = cloud.positions[3 * i + 2];
        if (cloud.hasNormals()) {
            p.normal_x = cloud.normals[3 * i];
            p.normal_y = cloud.normals[3 * i + 1];
            p.normal_z = cloud.normals[3 * i + 2];
        }
    }
    return out;
}

int threads() { return std::max(1, tbb::info::default_concurrency()); }

}  // namespace

PointCloud voxelDownsample(const PointCloud& cloud, float voxel_m) {
    if (!(voxel_m > 0) || !std::isfinite(voxel_m)) throw ParameterError("voxel size must be a positive number of metres");
    const float inverse = 1.0f / voxel_m;
    VoxelTable table(cloud.size() / 8 + 16);
    std::vector<Eigen::Vector4d> sums;  // x y z count
    std::vector<Eigen::Vector3d> normal_sums;
    std::vector<Eigen::Vector3d> colour_sums;
    const bool normals = cloud.hasNormals(), colours = cloud.hasColors();
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        const Eigen::Vector3f p = cloud.position(i);
        const std::uint32_t slot = table.insert(voxelKey(voxelOf(p, inverse)));
        if (slot == sums.size()) {
            sums.emplace_back(Eigen::Vector4d::Zero());
            if (normals) normal_sums.emplace_back(Eigen::Vector3d::Zero());
            if (colours) colour_sums.emplace_back(Eigen::Vector3d::Zero());
        }
        sums[slot] += Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
        if (normals) normal_sums[slot] += cloud.normal(i).cast<double>();
        if (colours)
            colour_sums[slot] += Eigen::Vector3d(cloud.colors[3 * i], cloud.colors[3 * i + 1], cloud.colors[3 * i + 2]);
    }
    PointCloud out;
    out.positions.resize(3 * sums.size());
    if (normals) out.normals.resize(3 * sums.size());
    if (colours) out.colors.resize(3 * sums.size());
    for (std::size_t v = 0; v < sums.size(); ++v) {
        const Eigen::Vector3d c = sums[v].head<3>() / sums[v].w();
        for (int k = 0; k < 3; ++k) out.positions[3 * v + k] = static_cast<float>(c[k]);
        if (normals) {
            const Eigen::Vector3d n = normal_sums[v].norm() > 0 ? normal_sums[v].normalized() : Eigen::Vector3d::UnitZ();
            for (int k = 0; k < 3; ++k) out.normals[3 * v + k] = static_cast<float>(n[k]);
        }
        if (colours)
            for (int k = 0; k < 3; ++k) out.colors[3 * v + k] = static_cast<std::uint8_t>(colour_sums[v][k] / sums[v].w() + 0.5);
    }
    return out;
}

void estimateNormals(PointCloud& cloud, float radius_m, const Eigen::Vector3f& viewpoint) {
    if (!(radius_m > 0)) throw ParameterError("normal radius must be a positive number of metres");
    auto points = toPcl(cloud);
    pcl::NormalEstimationOMP<pcl::PointNormal, pcl::PointNormal> estimator(static_cast<unsigned>(threads()));
    estimator.setInputCloud(points);
    estimator.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointNormal>>(false));
    estimator.setRadiusSearch(radius_m);
    estimator.setViewPoint(viewpoint.x(), viewpoint.y(), viewpoint.z());
    pcl::PointCloud<pcl::PointNormal> normals;
    estimator.compute(normals);
    cloud.normals.resize(3 * cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        Eigen::Vector3f n(normals[i].normal_x, normals[i].normal_y, normals[i].normal_z);
        if (!n.allFinite() || n.norm() < 0.5f) n = Eigen::Vector3f::UnitZ();  // too few neighbours
        for (int k = 0; k < 3; ++k) cloud.normals[3 * i + k] = n[k];
    }
}

std::vector<Fpfh> computeFpfh(const PointCloud& cloud, float radius_m) {
    if (!cloud.hasNormals()) throw ParameterError("FPFH needs normals: estimate them first");
    if (!(radius_m > 0)) throw ParameterError("FPFH radius must be a positive number of metres");
    auto points = toPcl(cloud);
    pcl::FPFHEstimationOMP<pcl::PointNormal, pcl::PointNormal, pcl::FPFHSignature33> estimator(
        static_cast<unsigned>(threads()));
    estimator.setInputCloud(points);
    estimator.setInputNormals(points);
    estimator.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointNormal>>(false));
    estimator.setRadiusSearch(radius_m);
    pcl::PointCloud<pcl::FPFHSignature33> features;
    estimator.compute(features);
    std::vector<Fpfh> out(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i)
        for (int b = 0; b < 33; ++b) {
            const float v = features[i].histogram[b];
            out[i][static_cast<std::size_t>(b)] = std::isfinite(v) ? v : 0.0f;
        }
    return out;
}

}  // namespace mrc::registration
