// TLS-clique coarse registration (after TEASER++, Yang et al. 2020): a consistency graph of
// pairwise-invariant lengths under a noise bound, its maximum clique as the inlier candidates,
// graduated non-convexity with a truncated least squares cost for the rotation, and adaptive
// voting for each translation component. Deterministic; memory O(N²/8) bytes.
#pragma once

#include "mrc/registration/estimates.h"

namespace mrc::registration {

struct TlsCliqueParams {
    double noise_bound_m = 0.1;          // β: the largest error of an inlier correspondence (paper: 0.1 m)
    double max_clique_time_s = 0.2;      // budget of the exact clique search; the heuristic clique otherwise
    struct Gnc {
        double factor = 1.4;             // μ's division factor per iteration (TEASER++'s default)
        int max_iterations = 100;
        double cost_threshold = 1e-6;    // stop when the cost changes less than this
    } gnc;
    bool estimate_scale = false;         // TLS scale from length ratios (off: metric reconstructions)
    // A clique this small is consistent with chance: in pure noise, random triplets agree often
    // enough for cliques of 5-8 (measured in tests/unit/test_registration.cpp), so below 10 the
    // result is flagged invalid.
    std::size_t min_inliers = 10;
    std::size_t max_rotation_measurements = 4000;  // TIMs between clique members used by GNC
};

struct TlsCliqueReport {
    std::size_t graph_edges = 0;
    std::size_t max_clique = 0;
    bool clique_exact = false;
    int gnc_iterations = 0;
    double scale = 1.0;
};

CoarseEstimate estimateTlsClique(const Correspondences& correspondences, const TlsCliqueParams& params = {},
                                 TlsCliqueReport* report = nullptr);

}  // namespace mrc::registration
