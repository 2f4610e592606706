#include "mrc/stats/simulate.h"

#include "mrc/util/error.h"
#include "mrc/util/random.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mrc::stats {

Table simulateRatingStudy(const SimulatedStudyParams& p) {
    if (p.participants < 1 || p.levels < 2 || p.condition_effects.empty() || p.repetitions < 1)
        throw ParameterError("a simulated study needs participants, conditions and at least two rating levels");
    Random random(p.seed * 7919 + 11);
    double middle = 0;
    for (const double e : p.condition_effects) middle += e / static_cast<double>(p.condition_effects.size());
    std::vector<double> thresholds;
    for (int k = 1; k < p.levels; ++k)
        thresholds.push_back(middle + p.threshold_spread * (static_cast<double>(k) / p.levels - 0.5));
    Table t;
    t.source = "simulated study (seed " + std::to_string(p.seed) + ")";
    t.columns = {"participant", "condition", "rating"};
    for (int i = 0; i < p.participants; ++i) {
        const double b = random.normal(0, p.participant_sigma);
        char participant[16];
        std::snprintf(participant, sizeof participant, "p%02d", i + 1);
        for (std::size_t c = 0; c < p.condition_effects.size(); ++c)
            for (int r = 0; r < p.repetitions; ++r) {
                const double u = std::clamp(random.uniform(), 1e-12, 1 - 1e-12);
                const double latent = p.condition_effects[c] + b + std::log(u / (1 - u));  // logistic noise
                int rating = 1;
                while (rating < p.levels && latent > thresholds[static_cast<std::size_t>(rating - 1)]) ++rating;
                std::string condition = "c";  // appended, not "c" + ...: GCC 12 warns falsely (-Wrestrict) on that
                condition += std::to_string(c + 1);
                t.rows.push_back({participant, condition, std::to_string(rating)});
            }
    }
    return t;
}

}  // namespace mrc::stats
