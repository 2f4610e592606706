// The real spherical-harmonic basis of 3DGS (bands 1-3, the order GaussianCloud::sh_rest keeps),
// and turning a splat's coefficients with its splat: what a baked rotation needs so that
// view-dependent colour still comes from the same side of the object.
#pragma once

#include <Eigen/Core>

#include <array>

namespace mrc {

// Basis values beyond the DC term for a unit direction: 15 slots, the first (degree+1)²-1 filled.
std::array<float, 15> shBasis(int degree, const Eigen::Vector3f& direction);

// The matrix M (K×K, K = (degree+1)²-1, block-diagonal by band) with which coefficients c of f
// become c' = M c, the coefficients of f'(d) = f(Rᵀ d): the function turned by `rotation`.
Eigen::MatrixXd shRotationMatrix(int degree, const Eigen::Matrix3d& rotation);

}  // namespace mrc
