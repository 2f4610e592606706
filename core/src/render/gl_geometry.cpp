#include "gl_geometry.h"

#include "mrc/util/error.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mrc::render::detail {
namespace {

GLuint arrayBuffer(const void* data, std::size_t bytes) {
    GLuint b = 0;
    glCreateBuffers(1, &b);
    glNamedBufferStorage(b, static_cast<GLsizeiptr>(std::max<std::size_t>(bytes, 4)), bytes ? data : nullptr, GL_DYNAMIC_STORAGE_BIT);
    return b;
}

void attach(GLuint vao, GLuint location, GLuint buffer, int components, GLenum type, bool normalised, GLsizei stride) {
    glVertexArrayVertexBuffer(vao, location, buffer, 0, stride);
    glVertexArrayAttribFormat(vao, location, components, type, normalised ? GL_TRUE : GL_FALSE, 0);
    glVertexArrayAttribBinding(vao, location, location);
    glEnableVertexArrayAttrib(vao, location);
}

}  // namespace

GLuint makeTexture(const Image& image) {
    if (image.empty() || image.width <= 0 || image.height <= 0) return 0;
    const GLenum format = image.channels == 4 ? GL_RGBA : image.channels == 3 ? GL_RGB : GL_RED;
    GLuint t = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &t);
    const int levels = 1 + static_cast<int>(std::log2(std::max(image.width, image.height)));
    glTextureStorage2D(t, levels, GL_RGBA8, image.width, image.height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // Images are stored top row first; OpenGL's t = 0 is the bottom row, as glTF and OBJ UVs expect.
    std::vector<std::uint8_t> flipped(image.pixels.size());
    const std::size_t row = static_cast<std::size_t>(image.width) * image.channels;
    for (int y = 0; y < image.height; ++y)
        std::copy_n(&image.pixels[static_cast<std::size_t>(image.height - 1 - y) * row], row, &flipped[static_cast<std::size_t>(y) * row]);
    glTextureSubImage2D(t, 0, 0, 0, image.width, image.height, format, GL_UNSIGNED_BYTE, flipped.data());
    if (image.channels == 1) {
        const GLint swizzle[] = {GL_RED, GL_RED, GL_RED, GL_ONE};
        glTextureParameteriv(t, GL_TEXTURE_SWIZZLE_RGBA, swizzle);
    }
    glGenerateTextureMipmap(t);
    glTextureParameteri(t, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(t, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    return t;
}

void GeometryObject::release() {
    const GLuint buffers[] = {positions, normals, colours, uvs, scalars, indices};
    glDeleteBuffers(6, buffers);
    if (!textures.empty()) glDeleteTextures(static_cast<GLsizei>(textures.size()), textures.data());
    glDeleteVertexArrays(1, &vao);
}

GeometryObject makeMeshObject(const TriangleMesh& mesh) {
    mesh.validate();
    GeometryObject o;
    o.vertex_count = mesh.vertexCount();
    glCreateVertexArrays(1, &o.vao);
    o.positions = arrayBuffer(mesh.vertices.data(), mesh.vertices.size() * sizeof(float));
    attach(o.vao, 0, o.positions, 3, GL_FLOAT, false, 12);
    o.has_normals = !mesh.normals.empty();
    if (o.has_normals) {
        o.normals = arrayBuffer(mesh.normals.data(), mesh.normals.size() * sizeof(float));
        attach(o.vao, 1, o.normals, 3, GL_FLOAT, false, 12);
    }
    o.has_colours = !mesh.colors.empty();
    if (o.has_colours) {
        o.colours = arrayBuffer(mesh.colors.data(), mesh.colors.size());
        attach(o.vao, 2, o.colours, 3, GL_UNSIGNED_BYTE, true, 3);
    }
    if (!mesh.uvs.empty()) {
        o.uvs = arrayBuffer(mesh.uvs.data(), mesh.uvs.size() * sizeof(float));
        attach(o.vao, 3, o.uvs, 2, GL_FLOAT, false, 8);
    }
    for (const Image& image : mesh.textures) o.textures.push_back(makeTexture(image));

    // Faces grouped by material into one index buffer, one draw range per material.
    const std::size_t faces = mesh.faceCount();
    std::vector<std::uint32_t> order(faces);
    std::iota(order.begin(), order.end(), 0u);
    auto material = [&](std::uint32_t f) { return mesh.face_materials.empty() ? -1 : mesh.face_materials[f]; };
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return material(a) < material(b); });
    std::vector<std::uint32_t> indices(3 * faces);
    for (std::size_t k = 0; k < faces; ++k) std::copy_n(&mesh.faces[3 * order[k]], 3, &indices[3 * k]);
    o.indices = arrayBuffer(indices.data(), indices.size() * sizeof(std::uint32_t));
    glVertexArrayElementBuffer(o.vao, o.indices);
    for (std::size_t k = 0; k < faces;) {
        const int m = material(order[k]);
        std::size_t end = k;
        while (end < faces && material(order[end]) == m) ++end;
        GeometryObject::DrawRange range;
        range.first_index = 3 * k;
        range.index_count = 3 * (end - k);
        if (m >= 0 && static_cast<std::size_t>(m) < mesh.materials.size()) {
            const Material& mat = mesh.materials[static_cast<std::size_t>(m)];
            range.colour = mat.diffuse_color;
            if (mat.diffuse_texture >= 0 && static_cast<std::size_t>(mat.diffuse_texture) < o.textures.size() && !mesh.uvs.empty())
                range.texture = o.textures[static_cast<std::size_t>(mat.diffuse_texture)];
        }
        o.ranges.push_back(range);
        k = end;
    }
    return o;
}

GeometryObject makePointObject(const PointCloud& cloud) {
    cloud.validate();
    GeometryObject o;
    o.points = true;
    o.vertex_count = cloud.size();
    glCreateVertexArrays(1, &o.vao);
    o.positions = arrayBuffer(cloud.positions.data(), cloud.positions.size() * sizeof(float));
    attach(o.vao, 0, o.positions, 3, GL_FLOAT, false, 12);
    o.has_colours = cloud.hasColors();
    if (o.has_colours) {
        o.colours = arrayBuffer(cloud.colors.data(), cloud.colors.size());
        attach(o.vao, 2, o.colours, 3, GL_UNSIGNED_BYTE, true, 3);
    }
    return o;
}

void setGeometryStyle(GeometryObject& o, const GeometryStyle& style) {
    if (style.mode == GeometryColour::Scalar && style.scalar.size() != o.vertex_count)
        throw ParameterError("scalar colour needs one value per vertex (" + std::to_string(o.vertex_count) + "), got " +
                             std::to_string(style.scalar.size()));
    if (!(style.point_size > 0.0f) || !std::isfinite(style.point_size)) throw ParameterError("point size must be positive");
    if (style.mode == GeometryColour::Scalar) {
        glDeleteBuffers(1, &o.scalars);
        o.scalars = arrayBuffer(style.scalar.data(), style.scalar.size() * sizeof(float));
        attach(o.vao, 4, o.scalars, 1, GL_FLOAT, false, 4);
    }
    o.style = style;
    o.style.scalar.clear();  // on the GPU now
}

void drawGeometry(const GeometryObject& o, GlProgram& program, const View& view, const Eigen::Matrix4d& model) {
    const Eigen::Matrix4f model_view = (view.view * model).cast<float>();
    const Eigen::Matrix4f projection = view.projection.cast<float>();
    glUniformMatrix4fv(program.uniform("u_model_view"), 1, GL_FALSE, model_view.data());
    glUniformMatrix4fv(program.uniform("u_projection"), 1, GL_FALSE, projection.data());
    glUniform2f(program.uniform("u_viewport_size"), static_cast<float>(view.viewport.width), static_cast<float>(view.viewport.height));
    const int mode = o.style.mode == GeometryColour::Uniform ? 1 : o.style.mode == GeometryColour::Scalar ? 2 : 0;
    glUniform1i(program.uniform("u_colour_mode"), mode);
    glUniform1i(program.uniform("u_has_vertex_colour"), o.has_colours ? 1 : 0);
    glUniform1i(program.uniform("u_has_normal"), o.has_normals ? 1 : 0);
    glUniform1f(program.uniform("u_scalar_min"), o.style.scalar_min);
    glUniform1f(program.uniform("u_scalar_max"), o.style.scalar_max);
    glUniform1f(program.uniform("u_point_size"), o.style.point_size);
    glUniform1i(program.uniform("u_point_size_metres"), o.style.point_size_in_metres ? 1 : 0);
    glUniform1i(program.uniform("u_points"), o.points ? 1 : 0);
    glUniform1i(program.uniform("u_lit"), o.style.lit ? 1 : 0);
    glUniform1i(program.uniform("u_texture"), 0);
    glBindVertexArray(o.vao);
    if (o.points) {
        glUniform3fv(program.uniform("u_uniform_colour"), 1, o.style.colour.data());
        glUniform1i(program.uniform("u_has_texture"), 0);
        glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(o.vertex_count));
        return;
    }
    for (const GeometryObject::DrawRange& range : o.ranges) {
        const Eigen::Vector3f colour = o.style.mode == GeometryColour::Own ? range.colour : o.style.colour;
        glUniform3fv(program.uniform("u_uniform_colour"), 1, colour.data());
        const bool textured = range.texture && o.style.mode == GeometryColour::Own && !o.has_colours;
        glUniform1i(program.uniform("u_has_texture"), textured ? 1 : 0);
        if (textured) glBindTextureUnit(0, range.texture);
        glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(range.index_count), GL_UNSIGNED_INT,
                       reinterpret_cast<const void*>(range.first_index * sizeof(std::uint32_t)));
    }
}

}  // namespace mrc::render::detail
