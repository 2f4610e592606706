#include "mrc/model/transform.h"
#include "mrc/util/error.h"

#include <gtest/gtest.h>

using mrc::Transform;

TEST(Transform, QuaternionIsWxyzOrder) {
    // 90 deg about +z: w = cos 45, z = sin 45.
    const Transform t = Transform::fromWxyz({std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5)}, Eigen::Vector3d(1, 2, 3));
    const Eigen::Vector3d p = t.apply(Eigen::Vector3d(1, 0, 0));
    EXPECT_NEAR(p.x(), 1.0, 1e-12);  // (1,0,0) -> (0,1,0), then + (1,2,3)
    EXPECT_NEAR(p.y(), 3.0, 1e-12);
    EXPECT_NEAR(p.z(), 3.0, 1e-12);
    const auto q = t.quaternionWxyz();
    EXPECT_NEAR(q[0], std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(q[3], std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(q[1], 0.0, 1e-12);
}

TEST(Transform, MatrixRoundTripAndCanonicalSign) {
    const Transform t = Transform::fromWxyz({-0.5, 0.5, -0.5, 0.5}, Eigen::Vector3d(0.1, -0.2, 0.3));
    const Transform back = Transform::fromMatrix(t.matrix());
    EXPECT_TRUE(back.isApprox(t, 1e-12));
    EXPECT_GE(back.quaternionWxyz()[0], 0.0);  // -q and q are the same rotation; w >= 0 is reported
    EXPECT_NEAR(back.quaternionWxyz()[0], 0.5, 1e-12);
    EXPECT_NEAR(back.quaternionWxyz()[1], -0.5, 1e-12);
}

TEST(Transform, KnownMatrixEntries) {
    // 90 deg about +x maps y to z.
    const Transform t = Transform::fromQuaternionTranslation(
        Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX())), Eigen::Vector3d(0, 0, 5));
    const Eigen::Matrix4d m = t.matrix();
    EXPECT_NEAR(m(2, 1), 1.0, 1e-12);
    EXPECT_NEAR(m(1, 2), -1.0, 1e-12);
    EXPECT_NEAR(m(2, 3), 5.0, 1e-12);
    EXPECT_NEAR(m(3, 3), 1.0, 1e-12);
}

TEST(Transform, InverseAndComposition) {
    const Transform a = Transform::fromWxyz({0.9, 0.1, 0.3, -0.2}, Eigen::Vector3d(1, -2, 0.5), 1.7);
    const Transform b = Transform::fromWxyz({0.2, 0.7, 0.1, 0.4}, Eigen::Vector3d(-0.3, 0.0, 2.0));
    const Eigen::Vector3d p(0.3, -0.7, 2.2);
    EXPECT_TRUE((a * b).apply(p).isApprox(a.apply(b.apply(p)), 1e-12));
    EXPECT_TRUE((a * a.inverse()).isApprox(Transform(), 1e-12));
    EXPECT_NEAR(a.inverse().scale(), 1.0 / 1.7, 1e-12);
    EXPECT_TRUE(((a * b).matrix()).isApprox(a.matrix() * b.matrix(), 1e-12));
}

TEST(Transform, SimilarityFromMatrix) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topLeftCorner<3, 3>() = 2.5 * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const Transform t = Transform::fromMatrix(m);
    EXPECT_NEAR(t.scale(), 2.5, 1e-12);
    EXPECT_FALSE(t.isRigid());
}

TEST(Transform, RejectsNonRigidMatrices) {
    Eigen::Matrix4d reflection = Eigen::Matrix4d::Identity();
    reflection(2, 2) = -1;
    EXPECT_THROW(Transform::fromMatrix(reflection), mrc::ParameterError);
    Eigen::Matrix4d shear = Eigen::Matrix4d::Identity();
    shear(0, 1) = 0.5;
    EXPECT_THROW(Transform::fromMatrix(shear), mrc::ParameterError);
    Eigen::Matrix4d projective = Eigen::Matrix4d::Identity();
    projective(3, 0) = 0.1;
    EXPECT_THROW(Transform::fromMatrix(projective), mrc::ParameterError);
    Eigen::Matrix4d nan = Eigen::Matrix4d::Identity();
    nan(0, 3) = std::nan("");
    EXPECT_THROW(Transform::fromMatrix(nan), mrc::ParameterError);
    EXPECT_THROW(Transform::fromWxyz({0, 0, 0, 0}, Eigen::Vector3d::Zero()), mrc::ParameterError);
}

TEST(Transform, UnityHandednessKnownValues) {
    // 90 deg about +y in a right-handed y-up frame maps +x to -z.
    const Transform rh = Transform::fromQuaternionTranslation(
        Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY())), Eigen::Vector3d(1, 2, 3));
    const Transform unity = rh.toUnity();
    // Position z is negated; a rotation about y becomes the opposite rotation: q (w,x,y,z) -> (w,-x,-y,z).
    EXPECT_NEAR(unity.translation().z(), -3.0, 1e-12);
    EXPECT_NEAR(unity.translation().x(), 1.0, 1e-12);
    const auto q = unity.quaternionWxyz();
    EXPECT_NEAR(q[0], std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(q[2], -std::sqrt(0.5), 1e-12);
    // The same physical motion: a point moved in RH, then flipped, equals the flipped point moved in Unity.
    const Eigen::Vector3d p(0.4, -1.1, 2.7);
    EXPECT_TRUE(mrc::pointToUnity(rh.apply(p)).isApprox(unity.apply(mrc::pointToUnity(p)), 1e-12));
    // Matrix form: M_unity = S M S with S = diag(1, 1, -1).
    const Eigen::Matrix4d S = Eigen::Vector4d(1, 1, -1, 1).asDiagonal();
    EXPECT_TRUE(unity.matrix().isApprox(S * rh.matrix() * S, 1e-12));
}

TEST(Transform, UnityRoundTrip) {
    const Transform t = Transform::fromWxyz({0.3, -0.4, 0.5, 0.7}, Eigen::Vector3d(-1.5, 0.25, 9.0));
    EXPECT_TRUE(Transform::fromUnity(t.toUnity()).isApprox(t, 1e-12));
}

TEST(Transform, RotationError) {
    const Transform a;
    const Transform b = Transform::fromQuaternionTranslation(
        Eigen::Quaterniond(Eigen::AngleAxisd(10.0 * M_PI / 180, Eigen::Vector3d(1, 1, 0).normalized())),
        Eigen::Vector3d(0.03, 0.04, 0));
    EXPECT_NEAR(a.rotationErrorDegrees(b), 10.0, 1e-9);
    EXPECT_NEAR(a.translationErrorMetres(b), 0.05, 1e-12);
}

TEST(Transform, BasisChangeZUpToYUp) {
    // z-up (x, y, z) -> y-up (x, z, -y): a rotation about z becomes one about y.
    Eigen::Matrix3d basis;
    basis << 1, 0, 0, 0, 0, 1, 0, -1, 0;
    const Transform about_z = Transform::fromQuaternionTranslation(
        Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ())), Eigen::Vector3d(1, 2, 3));
    const Transform y_up = about_z.inBasis(basis);
    const Eigen::AngleAxisd aa(y_up.rotation());
    EXPECT_NEAR(std::abs(aa.axis().y()), 1.0, 1e-12);
    EXPECT_TRUE(y_up.translation().isApprox(Eigen::Vector3d(1, 3, -2), 1e-12));
}

TEST(Transform, PrintedMatrixProjectsToTheNearestRotation) {
    // PCL's office pose as printed with four decimals: |RᵀR - I| is about 5e-5.
    Eigen::Matrix4d m;
    m << -0.6946, -0.7194, -0.0051, -3.6352, 0.7194, -0.6945, -0.0100, -2.3865, 0.0037, -0.0106, 0.9999, 0.7778, 0, 0, 0, 1;
    EXPECT_THROW(Transform::fromMatrix(m), mrc::ParameterError);
    const Transform t = Transform::fromMatrix(m, Transform::kPrintedMatrixTolerance);
    const Eigen::Matrix3d r = t.rotationMatrix();
    EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((r - m.topLeftCorner<3, 3>()).cwiseAbs().maxCoeff(), 2e-4);  // no more than the rounding
    EXPECT_DOUBLE_EQ(t.scale(), 1.0);
    Eigen::Matrix4d sheared = m;
    sheared(0, 1) += 0.01;
    EXPECT_THROW(Transform::fromMatrix(sheared, Transform::kPrintedMatrixTolerance), mrc::ParameterError);
}
