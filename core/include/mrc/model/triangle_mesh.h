// A triangle mesh: what RealityScan and Polycam export, and what the scanner simulator ray-casts.
#pragma once

#include "mrc/util/large_array.h"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace mrc {

// An 8-bit image, rows top to bottom, channels interleaved.
struct Image {
    int width = 0;
    int height = 0;
    int channels = 0;  // 1, 3 (RGB) or 4 (RGBA)
    std::vector<std::uint8_t> pixels;
    std::string source;  // file path or "embedded:N" where it came from

    bool empty() const { return pixels.empty(); }
};

struct Material {
    std::string name;
    Eigen::Vector3f diffuse_color{0.8f, 0.8f, 0.8f};  // linear RGB in 0..1
    float opacity = 1.0f;
    int diffuse_texture = -1;  // index into TriangleMesh::textures, -1 when untextured
};

class TriangleMesh {
public:
    FloatArray vertices;          // 3 per vertex
    FloatArray normals;           // 3 per vertex, or empty
    FloatArray uvs;               // 2 per vertex, or empty
    LargeArray<std::uint8_t> colors;     // RGB, 3 per vertex, or empty
    LargeArray<std::uint32_t> faces;     // 3 vertex indices per triangle
    LargeArray<std::int32_t> face_materials;  // 1 per triangle (index into materials), or empty
    std::vector<Material> materials;
    std::vector<Image> textures;

    std::size_t vertexCount() const { return vertices.size() / 3; }
    std::size_t faceCount() const { return faces.size() / 3; }
    bool empty() const { return vertices.empty(); }

    Eigen::Map<const Eigen::Vector3f> vertex(std::size_t i) const { return Eigen::Map<const Eigen::Vector3f>(&vertices[3 * i]); }

    // Area-weighted per-vertex normals from the faces (replaces existing normals).
    void computeVertexNormals();
    double surfaceArea() const;

    void validate() const;  // throws mrc::Error on inconsistent sizes or out-of-range indices
    std::size_t memoryBytes() const;
};

}  // namespace mrc
