// The other coarse estimators on putative correspondences: TurboClique (after TurboReg, Yan et
// al. 2025, whose public code is CUDA only), RANSAC with prerejection (PCL's
// SampleConsensusPrerejective) and Fast Global Registration (Zhou et al. 2016). Deterministic for
// a seed.
#pragma once

#include "mrc/registration/estimates.h"

#include <cstdint>

namespace mrc::registration {

struct TurboCliqueParams {
    double compatibility_m = 0.1;      // τ_c: |d_source - d_target| below this makes two matches compatible
    std::size_t pivots = 1000;         // top-K pivot edges by second-order compatibility
    double inlier_threshold_m = 0.1;   // a match within this of the hypothesis counts as an inlier
    int refinement_iterations = 10;    // reweighted Kabsch on the best hypothesis
    std::size_t min_inliers = 10;      // fewer: invalid (as TLS-clique)
};

struct RansacParams {
    int iterations = 200;                   // paper's practical setting (robust preset: 100 000)
    double inlier_distance_m = 0.25;        // paper: 0.25 m correspondence distance
    double min_sample_distance_m = 0.05;    // paper: 0.05 m between sampled points
    double edge_similarity = 0.9;           // prerejection: sampled edge lengths agree to this ratio
    std::uint64_t seed = 42;
    std::size_t min_inliers = 10;
};

struct FgrParams {
    double division_factor = 1.4;           // graduated non-convexity (FGR's default)
    int iterations = 64;                    // FGR's default
    double max_correspondence_m = 0.025;    // the final scale of the Geman-McClure kernel
    std::size_t min_inliers = 10;
};

CoarseEstimate estimateTurboClique(const Correspondences& correspondences, const TurboCliqueParams& params = {});
CoarseEstimate estimateRansac(const Correspondences& correspondences, const RansacParams& params = {});
CoarseEstimate estimateFgr(const Correspondences& correspondences, const FgrParams& params = {});

}  // namespace mrc::registration
