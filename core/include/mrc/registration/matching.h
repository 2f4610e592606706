// Putative correspondences from descriptor matching.
#pragma once

#include "mrc/registration/estimates.h"
#include "mrc/registration/preprocess.h"

namespace mrc::registration {

struct MatchParams {
    bool mutual = true;                  // keep i <-> j only when each is the other's nearest
    // ... unless that leaves fewer than this: then every forward match is kept. Sparse clouds
    // (PCL's office keypoints, 0.3 m apart, no point with a twin) rarely match both ways: mutual
    // matching left 45 of their 1 239 matches and a wrong pose, all of them the right one. Dense
    // scans keep hundreds (the synthetic room: 493), where the fallback never applies.
    std::size_t min_mutual_matches = 100;
    // Lowe's test: nearest / second-nearest descriptor distance below this (1 = off). Off by
    // default, against the suggested 0.8: rooms are repetitive (walls, floor, ceiling),
    // and on the 1.5 M / 1.0 M synthetic room 0.8 left 15 correspondences and an invalid result,
    // while mutual matching alone gave 493 and a 0.5 mm result (tests/bench/bench_registration.cpp).
    float ratio = 1.0f;
    bool tuple_test = false;             // FGR's tuple test on random triples
    float tuple_scale = 0.95f;           // edge-length ratio the tuple test requires
    std::size_t max_correspondences = 10000;  // the best by descriptor distance are kept
    // Approximate nearest neighbours in descriptor space: a returned neighbour is within (1 + ε)
    // of the nearest. Measured on the synthetic room: ε = 1 halves matching time (0.26 -> 0.15 s)
    // and keeps 491 of 493 correspondences.
    float search_epsilon = 1.0f;
    std::uint64_t seed = 1;              // for the tuple test's sampling
};

struct MatchStats {
    std::size_t candidates = 0, after_ratio = 0, after_mutual = 0, after_tuple = 0, kept = 0;
    bool mutual_fallback = false;  // mutual matching left too few, and the forward matches were kept
};

Correspondences matchFeatures(const PointCloud& source, const std::vector<Fpfh>& source_features,
                              const PointCloud& target, const std::vector<Fpfh>& target_features,
                              const MatchParams& params = {}, MatchStats* stats = nullptr);

}  // namespace mrc::registration
