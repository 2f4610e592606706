// Synthetic reconstructions of a scene, standing in for what Nerfstudio (splatfacto,
// splatfacto-mcmc) or a photogrammetry app produces: a camera trajectory "estimated by SfM" (the
// true poses under an unknown similarity, plus pose noise) and a source in that SfM frame.
#pragma once

#include "mrc/model/gaussian_cloud.h"
#include "mrc/model/point_cloud.h"
#include "mrc/model/transform.h"
#include "mrc/model/triangle_mesh.h"

#include <cstdint>
#include <string>
#include <vector>

namespace mrc::sim {

// `standard`: shapes measured on the shared real 3DGS files (median ρ near 0.04, six in ten
// splats needles), stretched along the viewing ray and off the surface where weakly observed,
// floaters in front of the cameras and far-field "sky" splats beyond 10 m. `mcmc`: more
// isotropic (median ρ near 0.12), on the surface, no floaters. The measurements and the model's
// assumptions: synthetic_reconstruction.cpp and docs/controlled-benchmark.md.
enum class SplatProfile { Mcmc, Standard };
const char* toString(SplatProfile profile);
SplatProfile splatProfileFromString(const std::string& name);  // "mcmc", "standard"

// `dense`: photogrammetry-like vertices with holes and spikes; `sparse`: a distorted, sparse
// mobile-app-like mesh.
enum class MeshSourceProfile { Dense, Sparse };

struct SyntheticReconstructionParams {
    std::size_t splats = 200000;
    // SfM pose noise (in the world's metres). A well-covered COLMAP capture is good to a few mm and
    // a fraction of a degree; the per-pose error floor this sets (with the scale recovered from the
    // noisy trajectory) is about 1.5 cm, well under the 5 cm success bound.
    double pose_noise_m = 0.005;
    double pose_noise_deg = 0.2;
    double surface_noise_m = 0.004;   // splat centres off the surfaces
    // 3DGS only reconstructs what its cameras saw: surface splats are placed where a capture
    // camera on the trajectory (this field of view, this range) has an unoccluded view. Without
    // it, a room reconstruction carries hidden faces (under tables, behind shelves, unseen walls)
    // that no scan has, and on the controlled scenes FPFH matching fell from 30-45 % correct
    // correspondences to 2-5 %.
    bool visible_surfaces_only = true;
    double capture_field_of_view_deg = 110.0;  // a phone's wide camera
    double capture_max_distance_m = 8.0;
    double min_sfm_scale = 0.3, max_sfm_scale = 3.0;  // the unknown SfM scale is drawn in this range
    std::uint64_t seed = 1;
};

struct SyntheticReconstruction {
    Transform world_to_sfm;            // the ground-truth similarity
    std::vector<Pose> estimated_poses; // camera to SfM frame, noisy
    GaussianCloud splats;              // in the SfM frame (convention RDF-free: y up like the world)
};

SyntheticReconstruction synthesizeSplats(const TriangleMesh& scene, const std::vector<Pose>& true_poses, SplatProfile profile,
                                         const SyntheticReconstructionParams& params = {});

// Mesh-vertex sources in the same SfM frame as `world_to_sfm`.
PointCloud synthesizeMeshSource(const TriangleMesh& scene, const Transform& world_to_sfm, MeshSourceProfile profile,
                                std::uint64_t seed = 1);

}  // namespace mrc::sim
