// Closed-form least-squares alignment of corresponding point sets (Kabsch / Umeyama 1991).
#pragma once

#include "mrc/model/transform.h"

#include <Eigen/Core>

namespace mrc::registration {

// The rigid (or, with `with_scale`, similarity) transform T minimising Σ w_i |T(source_i) - target_i|².
// Columns are points; weights may be empty (all 1). Throws ParameterError for fewer than 3
// non-zero-weight pairs or degenerate (collinear) geometry.
Transform umeyama(const Eigen::Matrix3Xd& source, const Eigen::Matrix3Xd& target, const Eigen::VectorXd& weights = {},
                  bool with_scale = false);

// Rotation only, for translation-invariant measurements (vectors rather than points).
Eigen::Matrix3d kabschRotation(const Eigen::Matrix3Xd& source_vectors, const Eigen::Matrix3Xd& target_vectors,
                               const Eigen::VectorXd& weights = {});

}  // namespace mrc::registration
