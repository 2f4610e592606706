#include "mrc/registration/umeyama.h"

#include "mrc/util/error.h"

#include <Eigen/SVD>

namespace mrc::registration {

namespace {

Eigen::Matrix3d rotationFromCovariance(const Eigen::Matrix3d& covariance, Eigen::Vector3d* singular = nullptr,
                                       Eigen::Matrix3d* sign = nullptr) {
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d s = Eigen::Matrix3d::Identity();
    if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0) s(2, 2) = -1;  // no reflections
    if (singular) *singular = svd.singularValues();
    if (sign) *sign = s;
    return svd.matrixU() * s * svd.matrixV().transpose();
}

}  // namespace

Eigen::Matrix3d kabschRotation(const Eigen::Matrix3Xd& source, const Eigen::Matrix3Xd& target, const Eigen::VectorXd& weights) {
    if (source.cols() != target.cols()) throw ParameterError("Kabsch: point sets differ in size");
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (Eigen::Index i = 0; i < source.cols(); ++i)
        covariance += (weights.size() ? weights[i] : 1.0) * target.col(i) * source.col(i).transpose();
    return rotationFromCovariance(covariance);
}

Transform umeyama(const Eigen::Matrix3Xd& source, const Eigen::Matrix3Xd& target, const Eigen::VectorXd& weights,
                  bool with_scale) {
    const Eigen::Index n = source.cols();
    if (n != target.cols()) throw ParameterError("Umeyama: point sets differ in size");
    if (weights.size() && weights.size() != n) throw ParameterError("Umeyama: one weight per pair is needed");
    double total = 0.0;
    Eigen::Index used = 0;
    Eigen::Vector3d mean_s = Eigen::Vector3d::Zero(), mean_t = Eigen::Vector3d::Zero();
    for (Eigen::Index i = 0; i < n; ++i) {
        const double w = weights.size() ? weights[i] : 1.0;
        if (!(w >= 0.0)) throw ParameterError("Umeyama: weights must be non-negative");
        if (w == 0.0) continue;
        total += w;
        ++used;
        mean_s += w * source.col(i);
        mean_t += w * target.col(i);
    }
    if (used < 3 || !(total > 0)) throw ParameterError("Umeyama: at least 3 weighted point pairs are needed");
    mean_s /= total;
    mean_t /= total;
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    double variance_s = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
        const double w = weights.size() ? weights[i] : 1.0;
        const Eigen::Vector3d ds = source.col(i) - mean_s, dt = target.col(i) - mean_t;
        covariance += w * dt * ds.transpose();
        variance_s += w * ds.squaredNorm();
    }
    covariance /= total;
    variance_s /= total;
    Eigen::Vector3d singular;
    Eigen::Matrix3d sign;
    const Eigen::Matrix3d r = rotationFromCovariance(covariance, &singular, &sign);
    if (singular[1] < 1e-12 * std::max(1.0, singular[0]))
        throw ParameterError("Umeyama: the points are collinear or coincide; the rotation is undetermined");
    const double scale = with_scale ? (singular.asDiagonal() * sign).trace() / variance_s : 1.0;
    if (!(scale > 0) || !std::isfinite(scale)) throw ParameterError("Umeyama: degenerate scale");
    return Transform::fromQuaternionTranslation(Eigen::Quaterniond(r), mean_t - scale * (r * mean_s), scale);
}

}  // namespace mrc::registration
