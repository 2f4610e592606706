#include "mrc/io/mesh_writers.h"

#include "mrc/util/atomic_file.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <ostream>

namespace mrc::io {
namespace {

template <typename T>
void put(std::ostream& out, T value) {
    out.write(reinterpret_cast<const char*>(&value), sizeof value);  // little-endian hosts (x86, ARM)
}

}  // namespace

void writePlyMesh(const std::string& path, const TriangleMesh& mesh) {
    mesh.validate();
    const bool normals = !mesh.normals.empty(), colours = !mesh.colors.empty();
    writeFileAtomically(path, [&](std::ostream& out) {
        out << "ply\nformat binary_little_endian 1.0\ncomment written by MR-Compare Studio (metres, +y up)\n"
            << "element vertex " << mesh.vertexCount() << "\nproperty float x\nproperty float y\nproperty float z\n";
        if (normals) out << "property float nx\nproperty float ny\nproperty float nz\n";
        if (colours) out << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
        out << "element face " << mesh.faceCount() << "\nproperty list uchar uint vertex_indices\nend_header\n";
        for (std::size_t i = 0; i < mesh.vertexCount(); ++i) {
            for (int k = 0; k < 3; ++k) put(out, mesh.vertices[3 * i + k]);
            if (normals)
                for (int k = 0; k < 3; ++k) put(out, mesh.normals[3 * i + k]);
            if (colours)
                for (int k = 0; k < 3; ++k) put(out, mesh.colors[3 * i + k]);
        }
        for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
            put(out, std::uint8_t{3});
            for (int k = 0; k < 3; ++k) put(out, mesh.faces[3 * f + k]);
        }
    });
}

void writeObjMesh(const std::string& path, const TriangleMesh& mesh) {
    mesh.validate();
    const bool normals = !mesh.normals.empty(), colours = !mesh.colors.empty();
    writeFileAtomically(path, [&](std::ostream& out) {
        out << "# written by MR-Compare Studio (metres, +y up)\n" << std::setprecision(9);
        for (std::size_t i = 0; i < mesh.vertexCount(); ++i) {
            out << "v " << mesh.vertices[3 * i] << ' ' << mesh.vertices[3 * i + 1] << ' ' << mesh.vertices[3 * i + 2];
            if (colours)
                out << ' ' << mesh.colors[3 * i] / 255.0 << ' ' << mesh.colors[3 * i + 1] / 255.0 << ' ' << mesh.colors[3 * i + 2] / 255.0;
            out << '\n';
        }
        if (normals)
            for (std::size_t i = 0; i < mesh.vertexCount(); ++i)
                out << "vn " << mesh.normals[3 * i] << ' ' << mesh.normals[3 * i + 1] << ' ' << mesh.normals[3 * i + 2] << '\n';
        for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
            out << 'f';
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t v = mesh.faces[3 * f + k] + 1;  // OBJ counts from 1
                out << ' ' << v;
                if (normals) out << "//" << v;
            }
            out << '\n';
        }
    });
}

PointCloud splatCentres(const GaussianCloud& splats) {
    PointCloud cloud;
    cloud.resize(splats.size(), false, true);
    ScalarField opacity{"opacity", FloatArray(splats.size())}, anisotropy{"anisotropy", FloatArray(splats.size())};
    for (std::size_t i = 0; i < splats.size(); ++i) {
        for (int k = 0; k < 3; ++k) cloud.positions[3 * i + k] = splats.means[3 * i + k];
        const Eigen::Vector3f c = splats.dcColor(i);
        for (int k = 0; k < 3; ++k) cloud.colors[3 * i + k] = static_cast<std::uint8_t>(std::lround(std::clamp(c[k], 0.0f, 1.0f) * 255.0f));
        opacity.values[i] = splats.alpha(i);
        anisotropy.values[i] = splats.anisotropy(i);
    }
    cloud.scalar_fields = {std::move(opacity), std::move(anisotropy)};
    return cloud;
}

}  // namespace mrc::io
