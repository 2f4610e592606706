// Moving data by a transform: points (and normals), splats (means, orientations, and sizes when
// the transform scales) and meshes.
#pragma once

#include "mrc/model/scene.h"

namespace mrc {

void applyTransform(PointCloud& cloud, const Transform& transform);
void applyTransform(GaussianCloud& cloud, const Transform& transform);  // SH stays in the splat frame: rotate view dirs when rendering
void applyTransform(TriangleMesh& mesh, const Transform& transform);
void applyTransform(AssetData& data, const Transform& transform);

}  // namespace mrc
