#include "mrc/model/apply_transform.h"

#include "mrc/model/sh_basis.h"

#include <cmath>

namespace mrc {

namespace {

void transformPoints(FloatArray& xyz, const Transform& t) {
    const Eigen::Matrix3f m = (t.scale() * t.rotationMatrix()).cast<float>();
    const Eigen::Vector3f shift = t.translation().cast<float>();
    for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) {
        Eigen::Map<Eigen::Vector3f> p(&xyz[i]);
        p = m * p + shift;
    }
}

void rotateVectors(FloatArray& xyz, const Transform& t) {
    const Eigen::Matrix3f r = t.rotationMatrix().cast<float>();
    for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) {
        Eigen::Map<Eigen::Vector3f> v(&xyz[i]);
        v = r * v;
    }
}

}  // namespace

void applyTransform(PointCloud& cloud, const Transform& transform) {
    transformPoints(cloud.positions, transform);
    rotateVectors(cloud.normals, transform);
}

void applyTransform(GaussianCloud& cloud, const Transform& transform) {
    transformPoints(cloud.means, transform);
    const Eigen::Quaternionf r = transform.rotation().cast<float>();
    const float log_scale = static_cast<float>(std::log(transform.scale()));
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        const Eigen::Quaternionf q = (r * cloud.rotation(i)).normalized();
        cloud.rotations[4 * i] = q.w();
        cloud.rotations[4 * i + 1] = q.x();
        cloud.rotations[4 * i + 2] = q.y();
        cloud.rotations[4 * i + 3] = q.z();
        for (int k = 0; k < 3; ++k) cloud.log_scales[3 * i + k] += log_scale;
    }
    // View-dependent colour turns with the splat: c' = M c per colour channel.
    const int k_count = shRestCoefficientCount(cloud.sh_degree);
    if (cloud.sh_degree == 0 || transform.rotation().angularDistance(Eigen::Quaterniond::Identity()) < 1e-12) return;
    const Eigen::MatrixXf m = shRotationMatrix(cloud.sh_degree, transform.rotationMatrix()).cast<float>();
    Eigen::MatrixXf turned(k_count, 3);
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        Eigen::Map<Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>> c(&cloud.sh_rest[i * k_count * 3], k_count, 3);
        turned.noalias() = m * c;
        c = turned;
    }
}

void applyTransform(TriangleMesh& mesh, const Transform& transform) {
    transformPoints(mesh.vertices, transform);
    rotateVectors(mesh.normals, transform);
}

void applyTransform(AssetData& data, const Transform& transform) {
    std::visit([&](auto& d) { applyTransform(d, transform); }, data);
}

}  // namespace mrc
