#include "mrc/model/triangle_mesh.h"

#include "mrc/util/error.h"

#include <Eigen/Geometry>

namespace mrc {

void TriangleMesh::computeVertexNormals() {
    std::vector<Eigen::Vector3f> accumulated(vertexCount(), Eigen::Vector3f::Zero());
    for (std::size_t f = 0; f < faceCount(); ++f) {
        const std::uint32_t a = faces[3 * f], b = faces[3 * f + 1], c = faces[3 * f + 2];
        // The cross product's length is twice the area: larger faces weigh more.
        const Eigen::Vector3f n = (vertex(b) - vertex(a)).cross(vertex(c) - vertex(a));
        accumulated[a] += n;
        accumulated[b] += n;
        accumulated[c] += n;
    }
    normals.resize(3 * vertexCount());
    for (std::size_t v = 0; v < accumulated.size(); ++v) {
        const Eigen::Vector3f n = accumulated[v].norm() > 0 ? accumulated[v].normalized() : Eigen::Vector3f::UnitZ();
        normals[3 * v] = n.x();
        normals[3 * v + 1] = n.y();
        normals[3 * v + 2] = n.z();
    }
}

double TriangleMesh::surfaceArea() const {
    double area = 0.0;
    for (std::size_t f = 0; f < faceCount(); ++f) {
        const Eigen::Vector3d a = vertex(faces[3 * f]).cast<double>();
        const Eigen::Vector3d b = vertex(faces[3 * f + 1]).cast<double>();
        const Eigen::Vector3d c = vertex(faces[3 * f + 2]).cast<double>();
        area += 0.5 * (b - a).cross(c - a).norm();
    }
    return area;
}

void TriangleMesh::validate() const {
    const std::size_t n = vertexCount();
    if (vertices.size() % 3 != 0) throw Error("mesh: vertex array is not a multiple of 3 floats");
    if (!normals.empty() && normals.size() != 3 * n) throw Error("mesh: normals do not match the vertex count");
    if (!uvs.empty() && uvs.size() != 2 * n) throw Error("mesh: UVs do not match the vertex count");
    if (!colors.empty() && colors.size() != 3 * n) throw Error("mesh: colours do not match the vertex count");
    if (faces.size() % 3 != 0) throw Error("mesh: face array is not a multiple of 3 indices");
    for (std::size_t i = 0; i < faces.size(); ++i)
        if (faces[i] >= n) throw Error("mesh: face " + std::to_string(i / 3) + " references vertex " +
                                       std::to_string(faces[i]) + " of " + std::to_string(n));
    if (!face_materials.empty() && face_materials.size() != faceCount())
        throw Error("mesh: face materials do not match the face count");
    for (std::int32_t m : face_materials)
        if (m < -1 || m >= static_cast<std::int32_t>(materials.size())) throw Error("mesh: face material out of range");
    for (const auto& material : materials)
        if (material.diffuse_texture >= static_cast<int>(textures.size())) throw Error("mesh: texture index out of range");
}

std::size_t TriangleMesh::memoryBytes() const {
    std::size_t bytes = sizeof(float) * (vertices.size() + normals.size() + uvs.size()) + colors.size() +
                        sizeof(std::uint32_t) * faces.size() + sizeof(std::int32_t) * face_materials.size();
    for (const auto& texture : textures) bytes += texture.pixels.size();
    return bytes;
}

}  // namespace mrc
