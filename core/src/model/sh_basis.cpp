#include "mrc/model/sh_basis.h"

#include <Eigen/Dense>

#include <cmath>

namespace mrc {

std::array<float, 15> shBasis(int degree, const Eigen::Vector3f& d) {
    // The constants and signs of the 3DGS reference renderer (its SH_C1, SH_C2, SH_C3).
    constexpr float c1 = 0.4886025119029199f;
    constexpr std::array<float, 5> c2 = {1.0925484305920792f, -1.0925484305920792f, 0.31539156525252005f, -1.0925484305920792f,
                                         0.5462742152960396f};
    constexpr std::array<float, 7> c3 = {-0.5900435899266435f, 2.890611442640554f, -0.4570457994644658f, 0.3731763325901154f,
                                         -0.4570457994644658f, 1.445305721320277f, -0.5900435899266435f};
    const float x = d.x(), y = d.y(), z = d.z();
    std::array<float, 15> basis{};
    if (degree > 0) {
        basis[0] = -c1 * y;
        basis[1] = c1 * z;
        basis[2] = -c1 * x;
    }
    if (degree > 1) {
        const float xx = x * x, yy = y * y, zz = z * z;
        basis[3] = c2[0] * x * y;
        basis[4] = c2[1] * y * z;
        basis[5] = c2[2] * (2.0f * zz - xx - yy);
        basis[6] = c2[3] * x * z;
        basis[7] = c2[4] * (xx - yy);
        if (degree > 2) {
            basis[8] = c3[0] * y * (3.0f * xx - yy);
            basis[9] = c3[1] * x * y * z;
            basis[10] = c3[2] * y * (4.0f * zz - xx - yy);
            basis[11] = c3[3] * z * (2.0f * zz - 3.0f * xx - 3.0f * yy);
            basis[12] = c3[4] * x * (4.0f * zz - xx - yy);
            basis[13] = c3[5] * z * (xx - yy);
            basis[14] = c3[6] * x * (xx - 3.0f * yy);
        }
    }
    return basis;
}

Eigen::MatrixXd shRotationMatrix(int degree, const Eigen::Matrix3d& rotation) {
    const int k = (degree + 1) * (degree + 1) - 1;
    if (k <= 0) return Eigen::MatrixXd(0, 0);
    // Rotations keep each band to itself, so fitting f(Rᵀ d) on enough well-spread directions gives
    // the exact matrix (up to rounding): 64 points of a Fibonacci sphere, least squares.
    constexpr int kDirections = 64;
    Eigen::MatrixXd at_d(kDirections, k), at_turned(kDirections, k);
    const double golden = M_PI * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < kDirections; ++i) {
        const double y = 1.0 - 2.0 * (i + 0.5) / kDirections, r = std::sqrt(1.0 - y * y), phi = golden * i;
        const Eigen::Vector3d d(r * std::cos(phi), y, r * std::sin(phi));
        const auto b = shBasis(degree, d.cast<float>());
        const auto bt = shBasis(degree, (rotation.transpose() * d).cast<float>());
        for (int j = 0; j < k; ++j) at_d(i, j) = b[j], at_turned(i, j) = bt[j];
    }
    // Σ c'_j Y_j(d) = Σ c_j Y_j(Rᵀ d) for all d:  at_d · c' = at_turned · c.
    Eigen::MatrixXd m = at_d.colPivHouseholderQr().solve(at_turned);
    for (int i = 0; i < m.size(); ++i)
        if (std::abs(m.data()[i]) < 1e-6) m.data()[i] = 0.0;  // exact zeros off the band blocks
    return m;
}

}  // namespace mrc
