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

// `mcmc`: clean, strongly anisotropic (median ρ near 5e-4). `standard`: median ρ near 5e-2, more
// near-spherical splats, floaters in the room and far-field "sky" splats beyond 10 m.
enum class SplatProfile { Mcmc, Standard };
const char* toString(SplatProfile profile);
SplatProfile splatProfileFromString(const std::string& name);  // "mcmc", "standard"

// `dense`: photogrammetry-like vertices with holes and spikes; `sparse`: a distorted, sparse
// mobile-app-like mesh.
enum class MeshSourceProfile { Dense, Sparse };

struct SyntheticReconstructionParams {
    std::size_t splats = 200000;
    double pose_noise_m = 0.01;       // SfM camera-centre noise (in the world's metres)
    double pose_noise_deg = 0.5;
    double surface_noise_m = 0.004;   // splat centres off the surfaces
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
