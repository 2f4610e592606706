// The 3D Slider's mask layer: a mesh (hemisphere, plane, box) with UVs and a grayscale texture T.
// Where the mesh covers the image, the reconstruction is cut away by
// α = (1 − λ)·T(u,v) + λ·(1 − T(u,v)) and the revealed layer shows through — on the desktop
// whatever objects are put on the revealed layer (scan points, a photo on a plane, another
// reconstruction); in the headset nothing, so the output alpha lets passthrough in.
#pragma once

#include "mrc/model/triangle_mesh.h"

#include <Eigen/Core>

namespace mrc::render {

enum class Layer { Reconstruction, Revealed };

struct MaskLayer {
    TriangleMesh mesh;                 // with UVs when `texture` is given
    Image texture;                     // T from its first channel (0..255 -> 0..1); empty: T = 1
    float lambda = 0.0f;               // 0: α = T; 1: inverted, α = 1 − T; in between, a blend
    Eigen::Matrix4d model = Eigen::Matrix4d::Identity();  // the slider's pose in the world
};

// Slider shapes with UVs, in their own frame (metres): a hemisphere of `radius_m` over the
// z = 0 plane bulging towards +z (u around, v from the rim to the pole), a square plane in z = 0,
// and an axis-aligned box; each face set to be seen from both sides.
TriangleMesh hemisphereMesh(double radius_m, int segments = 48);
TriangleMesh planeMesh(double half_size_m);
TriangleMesh boxMesh(const Eigen::Vector3d& half_extent_m);

// The formula, for one texel (mask.frag mirrors it).
inline float maskAlpha(float t, float lambda) { return (1.0f - lambda) * t + lambda * (1.0f - t); }

}  // namespace mrc::render
