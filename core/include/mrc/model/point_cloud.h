// A point cloud: what depth scans, laser scans and registration sources are.
#pragma once

#include "mrc/util/large_array.h"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace mrc {

// A named per-point value (intensity, confidence, curvature, a PLY property we do not interpret).
struct ScalarField {
    std::string name;
    FloatArray values;  // one per point
};

// Positions are stored contiguously as x0 y0 z0 x1 y1 z1 ... in metres (unless the asset's units
// say otherwise), so they can be handed to PCL, Embree or OpenGL without copying. Normals and colours
// are either empty or hold exactly one entry per point.
class PointCloud {
public:
    FloatArray positions;               // 3 per point
    FloatArray normals;                 // 3 per point, or empty
    LargeArray<std::uint8_t> colors;    // RGB, 3 per point, or empty
    std::vector<ScalarField> scalar_fields;

    std::size_t size() const { return positions.size() / 3; }
    bool empty() const { return positions.empty(); }
    bool hasNormals() const { return !normals.empty(); }
    bool hasColors() const { return !colors.empty(); }

    Eigen::Map<const Eigen::Vector3f> position(std::size_t i) const { return Eigen::Map<const Eigen::Vector3f>(&positions[3 * i]); }
    Eigen::Map<Eigen::Vector3f> position(std::size_t i) { return Eigen::Map<Eigen::Vector3f>(&positions[3 * i]); }
    Eigen::Map<const Eigen::Vector3f> normal(std::size_t i) const { return Eigen::Map<const Eigen::Vector3f>(&normals[3 * i]); }

    // Positions as a 3xN matrix view (column i is point i).
    Eigen::Map<const Eigen::Matrix3Xf> positionMatrix() const {
        return Eigen::Map<const Eigen::Matrix3Xf>(positions.data(), 3, static_cast<Eigen::Index>(size()));
    }

    void resize(std::size_t n, bool with_normals = false, bool with_colors = false);
    void addPoint(const Eigen::Vector3f& p) {
        positions.push_back(p.x());
        positions.push_back(p.y());
        positions.push_back(p.z());
    }

    const ScalarField* findScalarField(const std::string& name) const;
    ScalarField& addScalarField(const std::string& name);  // sized to size(), zero-filled

    // Keeps point i where keep[i] != 0, preserving order, in place (keep.size() == size()).
    void compact(std::span<const std::uint8_t> keep);

    // Throws mrc::Error when array sizes disagree (a loader bug or a hand-built cloud gone wrong).
    void validate() const;
    // Bytes held by the arrays (what loading costs).
    std::size_t memoryBytes() const;
};

}  // namespace mrc
