// Simulated within-subjects rating studies: every participant rates every condition on one
// ordinal item, from the model the analysis fits (clmm.h): a latent rating
//   condition effect + σ b_participant + logistic noise, cut at evenly spaced thresholds.
// For tests (our fit against R's on data neither side made) and for demos.
#pragma once

#include "mrc/stats/ordinal_table.h"

#include <cstdint>
#include <vector>

namespace mrc::stats {

struct SimulatedStudyParams {
    std::uint64_t seed = 1;
    int participants = 24;
    std::vector<double> condition_effects = {0.0, 0.4, 0.9, 1.5, 2.2};  // latent shifts, the first the reference
    int levels = 7;                      // a 7-point item
    double participant_sigma = 1.0;      // the random intercept's SD
    double threshold_spread = 4.0;       // thresholds evenly over ±spread/2 about the middle effect
    int repetitions = 1;                 // ratings per participant and condition
};

// Columns participant ("p01"...), condition ("c1"...), rating (1..levels).
Table simulateRatingStudy(const SimulatedStudyParams& params);

}  // namespace mrc::stats
