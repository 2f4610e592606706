#include "mrc/render/mask_layer.h"

#include "mrc/util/error.h"

#include <cmath>

namespace mrc::render {
namespace {

void addVertex(TriangleMesh& m, const Eigen::Vector3d& p, double u, double v) {
    for (int k = 0; k < 3; ++k) m.vertices.push_back(static_cast<float>(p[k]));
    m.uvs.push_back(static_cast<float>(u));
    m.uvs.push_back(static_cast<float>(v));
}

void addQuad(TriangleMesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    for (std::uint32_t i : {a, b, c, a, c, d}) m.faces.push_back(i);
}

}  // namespace

TriangleMesh hemisphereMesh(double radius_m, int segments) {
    if (!(radius_m > 0) || !std::isfinite(radius_m)) throw ParameterError("hemisphere radius must be positive");
    if (segments < 3 || segments > 1024) throw ParameterError("hemisphere segments must be 3..1024");
    TriangleMesh m;
    const int rings = std::max(2, segments / 4);
    for (int r = 0; r <= rings; ++r) {
        const double elevation = 0.5 * M_PI * r / rings;  // 0 at the rim, π/2 at the pole
        for (int s = 0; s <= segments; ++s) {
            const double azimuth = 2.0 * M_PI * s / segments;
            const Eigen::Vector3d p(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
            addVertex(m, radius_m * p, static_cast<double>(s) / segments, static_cast<double>(r) / rings);
        }
    }
    const auto index = [&](int r, int s) { return static_cast<std::uint32_t>(r * (segments + 1) + s); };
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) addQuad(m, index(r, s), index(r, s + 1), index(r + 1, s + 1), index(r + 1, s));
    return m;
}

TriangleMesh planeMesh(double half_size_m) {
    if (!(half_size_m > 0) || !std::isfinite(half_size_m)) throw ParameterError("plane size must be positive");
    TriangleMesh m;
    const double h = half_size_m;
    addVertex(m, {-h, -h, 0}, 0, 0);
    addVertex(m, {h, -h, 0}, 1, 0);
    addVertex(m, {h, h, 0}, 1, 1);
    addVertex(m, {-h, h, 0}, 0, 1);
    addQuad(m, 0, 1, 2, 3);
    return m;
}

TriangleMesh boxMesh(const Eigen::Vector3d& e) {
    if (!(e.minCoeff() > 0) || !e.allFinite()) throw ParameterError("box extents must be positive");
    TriangleMesh m;
    // Six faces with their own corners so that each carries the full texture.
    for (int axis = 0; axis < 3; ++axis)
        for (const double side : {-1.0, 1.0}) {
            const int u_axis = (axis + 1) % 3, v_axis = (axis + 2) % 3;
            const auto first = static_cast<std::uint32_t>(m.vertexCount());
            for (const auto& [u, v] : {std::pair{0, 0}, std::pair{1, 0}, std::pair{1, 1}, std::pair{0, 1}}) {
                Eigen::Vector3d p;
                p[axis] = side * e[axis];
                p[u_axis] = (2.0 * u - 1.0) * e[u_axis];
                p[v_axis] = (2.0 * v - 1.0) * e[v_axis];
                addVertex(m, p, u, v);
            }
            addQuad(m, first, first + 1, first + 2, first + 3);
        }
    return m;
}

}  // namespace mrc::render
