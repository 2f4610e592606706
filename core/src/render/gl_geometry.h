// GPU copies of opaque meshes (per-material draw ranges, textures) and point clouds, and their
// draw call; the renderer owns them.
#pragma once

#include "gl_program.h"
#include "mrc/model/point_cloud.h"
#include "mrc/model/triangle_mesh.h"
#include "mrc/render/camera.h"
#include "mrc/render/geometry_style.h"

#include <epoxy/gl.h>

#include <vector>

namespace mrc::render::detail {

struct GeometryObject {
    struct DrawRange {
        std::size_t first_index = 0, index_count = 0;
        Eigen::Vector3f colour{0.8f, 0.8f, 0.8f};
        GLuint texture = 0;  // 0 = untextured
    };
    bool points = false;
    std::size_t vertex_count = 0;
    GLuint vao = 0, positions = 0, normals = 0, colours = 0, uvs = 0, scalars = 0, indices = 0;
    bool has_normals = false, has_colours = false;
    std::vector<DrawRange> ranges;  // meshes: one per material
    std::vector<GLuint> textures;
    GeometryStyle style;

    void release();
};

GeometryObject makeMeshObject(const TriangleMesh& mesh);
GLuint makeTexture(const Image& image);  // RGBA8 with mipmaps, rows flipped to GL's bottom-up; 0 when empty
GeometryObject makePointObject(const PointCloud& cloud);
void setGeometryStyle(GeometryObject& object, const GeometryStyle& style);  // throws ParameterError
void drawGeometry(const GeometryObject& object, GlProgram& program, const View& view, const Eigen::Matrix4d& model);

}  // namespace mrc::render::detail
