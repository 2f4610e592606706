// Putative correspondences from descriptor matching.
#pragma once

#include "mrc/registration/estimates.h"
#include "mrc/registration/preprocess.h"

namespace mrc::registration {

struct MatchParams {
    bool mutual = true;                  // keep i <-> j only when each is the other's nearest
    float ratio = 0.8f;                  // Lowe's test: nearest / second-nearest distance below this (1 = off)
    bool tuple_test = false;             // FGR's tuple test on random triples
    float tuple_scale = 0.95f;           // edge-length ratio the tuple test requires
    std::size_t max_correspondences = 10000;  // the best by descriptor distance are kept
    std::uint64_t seed = 1;              // for the tuple test's sampling
};

struct MatchStats {
    std::size_t candidates = 0, after_ratio = 0, after_mutual = 0, after_tuple = 0, kept = 0;
};

Correspondences matchFeatures(const PointCloud& source, const std::vector<Fpfh>& source_features,
                              const PointCloud& target, const std::vector<Fpfh>& target_features,
                              const MatchParams& params = {}, MatchStats* stats = nullptr);

}  // namespace mrc::registration
