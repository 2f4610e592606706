#include "mrc/model/point_cloud.h"

#include "mrc/util/compact.h"
#include "mrc/util/error.h"

namespace mrc {

void PointCloud::resize(std::size_t n, bool with_normals, bool with_colors) {
    positions.resize(3 * n);
    if (with_normals || hasNormals()) normals.resize(3 * n);
    if (with_colors || hasColors()) colors.resize(3 * n);
    for (auto& field : scalar_fields) field.values.resize(n);
}

const ScalarField* PointCloud::findScalarField(const std::string& name) const {
    for (const auto& field : scalar_fields)
        if (field.name == name) return &field;
    return nullptr;
}

ScalarField& PointCloud::addScalarField(const std::string& name) {
    if (findScalarField(name)) throw Error("point cloud already has a scalar field '" + name + "'");
    scalar_fields.push_back({name, FloatArray(size(), 0.0f)});
    return scalar_fields.back();
}

void PointCloud::compact(std::span<const std::uint8_t> keep) {
    if (keep.size() != size()) throw Error("point cloud: keep mask does not match the point count");
    compactRecords(positions, 3, keep);
    compactRecords(normals, 3, keep);
    compactRecords(colors, 3, keep);
    for (auto& field : scalar_fields) compactRecords(field.values, 1, keep);
}

void PointCloud::validate() const {
    if (positions.size() % 3 != 0) throw Error("point cloud: positions are not a multiple of 3 floats");
    const std::size_t n = size();
    if (!normals.empty() && normals.size() != 3 * n) throw Error("point cloud: normals do not match the point count");
    if (!colors.empty() && colors.size() != 3 * n) throw Error("point cloud: colours do not match the point count");
    for (const auto& field : scalar_fields)
        if (field.values.size() != n)
            throw Error("point cloud: scalar field '" + field.name + "' does not match the point count");
}

std::size_t PointCloud::memoryBytes() const {
    std::size_t bytes = positions.size() * sizeof(float) + normals.size() * sizeof(float) + colors.size();
    for (const auto& field : scalar_fields) bytes += field.values.size() * sizeof(float);
    return bytes;
}

}  // namespace mrc
