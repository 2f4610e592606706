// Rigid and similarity transforms in metres. A registration result, an asset's import transform and
// a camera pose are all one of these: p' = scale * R * p + t.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>

namespace mrc {

class Transform {
public:
    Transform() = default;  // identity

    // From a 4x4 homogeneous matrix. Accepts rotation times a positive uniform scale in the upper
    // 3x3 and (0 0 0 1) as the last row; anything else (shear, reflection, projective row, NaN)
    // throws ParameterError. `tolerance` bounds |RᵀR - I| after removing the scale; within it the
    // rotation is the nearest one to the given 3x3 (SVD projection), and a scale within it of 1 is 1.
    static Transform fromMatrix(const Eigen::Matrix4d& matrix, double tolerance = 1e-5);
    // The tolerance for matrices a person or another tool wrote as text: four printed decimals
    // (PCL's test poses, for one) leave |RᵀR - I| near 1e-4, which is still a 0.006° rotation.
    static constexpr double kPrintedMatrixTolerance = 1e-3;
    // From a quaternion (normalised here; a zero or non-finite quaternion throws) and a translation.
    static Transform fromQuaternionTranslation(const Eigen::Quaterniond& rotation, const Eigen::Vector3d& translation_m,
                                               double scale = 1.0);
    // Quaternion given explicitly in (w, x, y, z) order.
    static Transform fromWxyz(const std::array<double, 4>& wxyz, const Eigen::Vector3d& translation_m, double scale = 1.0);

    const Eigen::Quaterniond& rotation() const { return rotation_; }
    const Eigen::Vector3d& translation() const { return translation_; }
    double scale() const { return scale_; }
    bool isRigid(double tolerance = 1e-12) const { return std::abs(scale_ - 1.0) <= tolerance; }

    Eigen::Matrix3d rotationMatrix() const { return rotation_.toRotationMatrix(); }
    Eigen::Matrix4d matrix() const;
    // Unit quaternion in (w, x, y, z) order with w >= 0 (the canonical sign).
    std::array<double, 4> quaternionWxyz() const;

    Transform inverse() const;
    Transform operator*(const Transform& rhs) const;  // (a * b).apply(p) == a.apply(b.apply(p))
    Eigen::Vector3d apply(const Eigen::Vector3d& point) const { return scale_ * (rotation_ * point) + translation_; }

    // Rotation angle between the two rotations, degrees; distance between translations, metres.
    double rotationErrorDegrees(const Transform& other) const;
    double translationErrorMetres(const Transform& other) const { return (translation_ - other.translation_).norm(); }

    // Conversions between a right-handed, y-up frame (OpenXR, OpenGL: x right, y up, z back) and
    // Unity's left-handed frame (x right, y up, z forward). Both negate z: M_unity = S M S with
    // S = diag(1, 1, -1); as a quaternion (w, x, y, z) -> (w, -x, -y, z). The map is its own inverse.
    Transform toUnity() const;
    static Transform fromUnity(const Transform& unity);

    // The same motion expressed in another basis: B * M * B⁻¹ for an orthonormal, right-handed B
    // (e.g. z-up to y-up).
    Transform inBasis(const Eigen::Matrix3d& basis) const;

    bool isApprox(const Transform& other, double tolerance = 1e-9) const;

private:
    Eigen::Quaterniond rotation_ = Eigen::Quaterniond::Identity();
    Eigen::Vector3d translation_ = Eigen::Vector3d::Zero();
    double scale_ = 1.0;
};

// A pose is a transform from a local frame (a camera, an asset) into its parent frame.
using Pose = Transform;

// A point in Unity's convention from a right-handed y-up one, and back (negate z).
inline Eigen::Vector3d pointToUnity(const Eigen::Vector3d& p) { return {p.x(), p.y(), -p.z()}; }
inline Eigen::Vector3d pointFromUnity(const Eigen::Vector3d& p) { return {p.x(), p.y(), -p.z()}; }

}  // namespace mrc
