// Writing meshes: binary PLY (what MeshLab, CloudCompare and Blender read) and Wavefront OBJ
// (vertices, normals and per-vertex colours as the common "v x y z r g b" extension). Both write
// through a temporary file; materials and textures are not written (the geometry and its colours are).
#pragma once

#include "mrc/model/gaussian_cloud.h"
#include "mrc/model/point_cloud.h"
#include "mrc/model/triangle_mesh.h"

#include <string>

namespace mrc::io {

void writePlyMesh(const std::string& path, const TriangleMesh& mesh);
void writeObjMesh(const std::string& path, const TriangleMesh& mesh);

// The splats' centres as a point cloud: colour from the DC term, and `opacity` and `anisotropy`
// (ρ = min σ / max σ) as scalar fields, for tools that read points only (PCD, XYZ, a LiDAR viewer).
PointCloud splatCentres(const GaussianCloud& splats);

}  // namespace mrc::io
