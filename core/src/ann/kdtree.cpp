#include "mrc/ann/kdtree.h"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace mrc::ann {

struct KdTree3::Impl {
    pcl::KdTreeFLANN<pcl::PointXYZ> tree{false};  // unsorted radius results are faster
    std::vector<std::uint32_t> subset;
};

KdTree3::KdTree3(const FloatArray& xyz, const std::vector<std::uint32_t>& subset) : impl_(std::make_unique<Impl>()) {
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    const std::size_t n = subset.empty() ? xyz.size() / 3 : subset.size();
    cloud->resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t p = subset.empty() ? i : subset[i];
        (*cloud)[i] = pcl::PointXYZ(xyz[3 * p], xyz[3 * p + 1], xyz[3 * p + 2]);
    }
    impl_->subset = subset;
    if (n > 0) impl_->tree.setInputCloud(cloud);
}

KdTree3::~KdTree3() = default;

std::size_t KdTree3::size() const {
    return impl_->tree.getInputCloud() ? impl_->tree.getInputCloud()->size() : 0;
}

void KdTree3::knn(const float* query, int k, std::vector<int>& indices, std::vector<float>& squared) const {
    indices.clear();
    squared.clear();
    if (size() == 0 || k <= 0) return;
    const pcl::PointXYZ q(query[0], query[1], query[2]);
    indices.resize(static_cast<std::size_t>(k));
    squared.resize(static_cast<std::size_t>(k));
    const int found = impl_->tree.nearestKSearch(q, k, indices, squared);
    indices.resize(static_cast<std::size_t>(std::max(found, 0)));
    squared.resize(indices.size());
    if (!impl_->subset.empty())
        for (int& i : indices) i = static_cast<int>(impl_->subset[static_cast<std::size_t>(i)]);
}

void KdTree3::radius(const float* query, float radius_m, std::vector<int>& indices, std::vector<float>& squared) const {
    indices.clear();
    squared.clear();
    if (size() == 0) return;
    const pcl::PointXYZ q(query[0], query[1], query[2]);
    impl_->tree.radiusSearch(q, radius_m, indices, squared);
    if (!impl_->subset.empty())
        for (int& i : indices) i = static_cast<int>(impl_->subset[static_cast<std::size_t>(i)]);
}

}  // namespace mrc::ann
