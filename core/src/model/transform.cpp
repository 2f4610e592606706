#include "mrc/model/transform.h"

#include "mrc/util/error.h"

#include <Eigen/SVD>

#include <cmath>
#include <sstream>

namespace mrc {

namespace {
const Eigen::Matrix3d kFlipZ = Eigen::Vector3d(1.0, 1.0, -1.0).asDiagonal();
}

Transform Transform::fromMatrix(const Eigen::Matrix4d& matrix, double tolerance) {
    if (!matrix.allFinite()) throw ParameterError("transform matrix has NaN or infinite entries");
    if ((matrix.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > tolerance)
        throw ParameterError("transform matrix's last row is not (0 0 0 1)");
    const Eigen::Matrix3d linear = matrix.topLeftCorner<3, 3>();
    const double det = linear.determinant();
    if (!(det > 0.0)) throw ParameterError("transform matrix is a reflection or singular (determinant <= 0)");
    const double scale = std::cbrt(det);
    const Eigen::Matrix3d r = linear / scale;
    const double orthogonality_error = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (orthogonality_error > tolerance) {
        std::ostringstream message;
        message << "transform matrix is not a rotation times a uniform scale (|RᵀR - I| = " << orthogonality_error << ")";
        throw ParameterError(message.str());
    }
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Transform t;
    t.rotation_ = Eigen::Quaterniond(Eigen::Matrix3d(svd.matrixU() * svd.matrixV().transpose())).normalized();
    t.translation_ = matrix.topRightCorner<3, 1>();
    t.scale_ = std::abs(scale - 1.0) <= tolerance ? 1.0 : scale;  // within the rounding, rigid
    return t;
}

Transform Transform::fromQuaternionTranslation(const Eigen::Quaterniond& rotation, const Eigen::Vector3d& translation_m,
                                               double scale) {
    const double norm = rotation.norm();
    if (!std::isfinite(norm) || norm < 1e-12) throw ParameterError("rotation quaternion is zero or not finite");
    if (!translation_m.allFinite()) throw ParameterError("translation is not finite");
    if (!(scale > 0.0) || !std::isfinite(scale)) throw ParameterError("scale must be a positive finite number");
    Transform t;
    t.rotation_ = rotation.normalized();
    t.translation_ = translation_m;
    t.scale_ = scale;
    return t;
}

Transform Transform::fromWxyz(const std::array<double, 4>& wxyz, const Eigen::Vector3d& translation_m, double scale) {
    return fromQuaternionTranslation(Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]), translation_m, scale);
}

Eigen::Matrix4d Transform::matrix() const {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topLeftCorner<3, 3>() = scale_ * rotationMatrix();
    m.topRightCorner<3, 1>() = translation_;
    return m;
}

std::array<double, 4> Transform::quaternionWxyz() const {
    const double sign = rotation_.w() < 0.0 ? -1.0 : 1.0;
    return {sign * rotation_.w(), sign * rotation_.x(), sign * rotation_.y(), sign * rotation_.z()};
}

Transform Transform::inverse() const {
    Transform t;
    t.rotation_ = rotation_.conjugate();
    t.scale_ = 1.0 / scale_;
    t.translation_ = -(t.scale_ * (t.rotation_ * translation_));
    return t;
}

Transform Transform::operator*(const Transform& rhs) const {
    Transform t;
    t.rotation_ = (rotation_ * rhs.rotation_).normalized();
    t.scale_ = scale_ * rhs.scale_;
    t.translation_ = scale_ * (rotation_ * rhs.translation_) + translation_;
    return t;
}

double Transform::rotationErrorDegrees(const Transform& other) const {
    const double angle = rotation_.angularDistance(other.rotation_);
    return angle * 180.0 / M_PI;
}

Transform Transform::toUnity() const {
    Transform t;
    t.rotation_ = Eigen::Quaterniond(rotation_.w(), -rotation_.x(), -rotation_.y(), rotation_.z());
    t.translation_ = kFlipZ * translation_;
    t.scale_ = scale_;
    return t;
}

Transform Transform::fromUnity(const Transform& unity) { return unity.toUnity(); }

Transform Transform::inBasis(const Eigen::Matrix3d& basis) const {
    if ((basis.transpose() * basis - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-9 || basis.determinant() < 0)
        throw ParameterError("basis change must be a rotation (orthonormal, right-handed)");
    Transform t;
    t.rotation_ = Eigen::Quaterniond(basis * rotationMatrix() * basis.transpose()).normalized();
    t.translation_ = basis * translation_;
    t.scale_ = scale_;
    return t;
}

bool Transform::isApprox(const Transform& other, double tolerance) const {
    return (matrix() - other.matrix()).cwiseAbs().maxCoeff() <= tolerance;
}

}  // namespace mrc
