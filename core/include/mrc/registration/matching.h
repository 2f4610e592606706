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
    // ... and when the coarse stage finds too small a consistent set among the mutual matches to
    // trust (registration/pipeline.cpp), it runs once more on every forward match. Mutual matching
    // thins the right matches too, and where descriptors are noisy it leaves too few of them: the
    // controlled benchmark's hall, seed 3, 3DGS-MCMC pruned at the median ρ kept 277 mutual of
    // 4 516 matches, a clique of 12 (unreliable) and no result; all 4 516 hold a clique of 39 and
    // register it within 3.2 cm.
    bool one_way_when_unreliable = true;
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
    // The coarse stage found too small a clique among the mutual matches and ran again on every
    // forward match (MatchParams::one_way_when_unreliable); `kept` is then the forward count.
    bool one_way_after_small_clique = false;
};

Correspondences matchFeatures(const PointCloud& source, const std::vector<Fpfh>& source_features,
                              const PointCloud& target, const std::vector<Fpfh>& target_features,
                              const MatchParams& params = {}, MatchStats* stats = nullptr);

}  // namespace mrc::registration
