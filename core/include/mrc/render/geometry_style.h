// How opaque meshes and point clouds are coloured and sized in the renderer.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace mrc::render {

enum class GeometryColour {
    Own,      // vertex colours; else the material colour (× its texture) for meshes, `colour` for points
    Uniform,  // `colour` everywhere
    Scalar,   // the colour ramp over a per-vertex value (a residual distance, a scalar field)
};

// The contrasting pair of a source-over-target overlay (the studio's, the report's, the 3D Slider
// preview's): the source orange, the target blue.
inline const Eigen::Vector3f kOverlaySourceColour{0.95f, 0.55f, 0.15f};
inline const Eigen::Vector3f kOverlayTargetColour{0.2f, 0.55f, 0.95f};

struct GeometryStyle {
    GeometryColour mode = GeometryColour::Own;
    Eigen::Vector3f colour{0.75f, 0.75f, 0.75f};
    std::vector<float> scalar;                    // one per vertex / point in Scalar mode
    float scalar_min = 0.0f, scalar_max = 1.0f;
    float point_size = 2.0f;                      // pixels, or metres with point_size_in_metres
    bool point_size_in_metres = false;
    bool lit = true;                              // headlight shading of meshes
};

}  // namespace mrc::render
