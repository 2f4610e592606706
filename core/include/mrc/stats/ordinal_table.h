// A tidy table (CSV, one rating per row) turned into an ordinal model's data, the way R's model
// formula `response ~ a + b + (1|group)` codes it: each fixed term a factor with treatment
// contrasts (its first level the reference, dummies for the rest), levels sorted as R sorts a
// factor's (numerically when every value is a number, else by text), response levels nobody used
// left out, rows with a missing value (empty or NA) in a used column left out (R's na.omit).
#pragma once

#include "mrc/stats/clmm.h"
#include "mrc/stats/inference.h"

#include <map>
#include <string>
#include <vector>

namespace mrc::stats {

struct Table {
    std::string source;                          // for messages: the file's path
    std::vector<std::string> columns;
    std::vector<std::vector<std::string>> rows;  // each as many cells as columns
};

// RFC 4180 CSV with a header line (quoted cells, "" inside quotes). A row with the wrong number
// of cells is refused with its line number.
Table readCsvTable(const std::string& path);

struct Factor {
    std::string name;
    std::vector<std::string> levels;  // the reference first
    std::vector<int> columns;         // β column of levels[1], levels[2], ...
};

struct OrdinalModel {
    OrdinalData data;
    std::string response, random;   // random empty: no random effect
    std::vector<Factor> factors;    // the fixed terms, in the formula's order
    std::size_t rows_dropped = 0;   // rows with a missing value
    std::string formula;            // "rating ~ temp + contact + (1|judge)"
    std::vector<Term> terms() const;
};

// `level_order`: column -> its levels in the order wanted (the first the reference), for a
// factor whose order means something (a study's conditions as its plan lists them); levels it
// does not name follow, sorted as R sorts them.
OrdinalModel buildOrdinalModel(const Table& table, const std::string& response, const std::vector<std::string>& fixed,
                               const std::string& random, const std::map<std::string, std::vector<std::string>>& level_order = {});

// Per level of one fixed term: the predicted probability of each response level, and the expected
// rating (the levels' values when they are numbers, else 1..K) with its delta-method SE and 95 %
// CI, by the definitions of emmeans' modes "prob" and "mean.class": at the random effect's mean (b = 0),
// the other fixed terms averaged over their levels with equal weights.
struct LevelPrediction {
    std::string level;
    std::vector<double> probabilities;  // per response level
    double expected = 0, expected_se = 0, ci_low = 0, ci_high = 0;
};
std::vector<LevelPrediction> predictLevels(const OrdinalModel& model, const ClmmFit& fit, const std::string& term);

}  // namespace mrc::stats
