// Moving data by a transform: points (and normals), splats (means, orientations, and sizes when
// the transform scales; view-dependent colour turns too) and meshes.
#pragma once

#include "mrc/model/scene.h"

namespace mrc {

void applyTransform(PointCloud& cloud, const Transform& transform);
void applyTransform(GaussianCloud& cloud, const Transform& transform);  // SH coefficients turn with the splats
void applyTransform(TriangleMesh& mesh, const Transform& transform);
void applyTransform(AssetData& data, const Transform& transform);

}  // namespace mrc
