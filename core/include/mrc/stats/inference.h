// Tests on a fitted cumulative link model and the rank statistics of the study report, each as R
// computes it (the R equivalents in docs/study-statistics.md):
//   - Wald χ² per term of an additive model (Type II; with no interactions each term is tested
//     given all the others), χ² = β_Tᵀ V_T⁻¹ β_T on the term's df columns;
//   - pairwise contrasts of one factor's levels on the latent scale (emmeans' "latent" mode):
//     estimate β_a − β_b (the reference level's β is 0), SE √(L V Lᵀ), z, two-sided normal p,
//     odds ratio e^estimate, 95 % CI; p adjusted by Benjamini–Hochberg over the family;
//   - compact letter displays (multcompView's insert-and-absorb, Piepho 2004, without his sweep);
//   - Spearman's ρ with the exact permutation p-value (any n ≤ 12, ties excepted).
#pragma once

#include "mrc/stats/clmm.h"

#include <string>
#include <vector>

namespace mrc::stats {

struct Term {
    std::string name;          // "temp"
    std::vector<int> columns;  // its columns in the fit's β
};

struct WaldTest {
    std::string term;
    int df = 0;
    double chi_square = 0.0, p = 1.0;
};

// The covariance's β block is taken from fit.covariance (θ first, then β).
std::vector<WaldTest> waldTests(const ClmmFit& fit, const std::vector<Term>& terms);

struct Contrast {
    std::string first, second;  // "warm - cold": first minus second
    double estimate = 0, se = 0, z = 0, p = 1, p_adjusted = 1, odds_ratio = 1, ci_low = 0, ci_high = 0;
};

// Every pair of a factor's levels. `levels` lists the reference level first; `columns[k]` is the
// β column of levels[k + 1].
std::vector<Contrast> pairwiseContrasts(const ClmmFit& fit, const std::vector<std::string>& levels, const std::vector<int>& columns);

// Benjamini–Hochberg: p̃_(i) = min over k ≥ i of min(1, m p_(k) / k), in the input's order.
std::vector<double> benjaminiHochberg(const std::vector<double>& p);

// Letters per level (in the given order, which should be sorted by estimate, as cld does):
// levels that share a letter do not differ at `alpha`. `p` is looked up per pair (i < j) as
// p[i][j].
std::vector<std::string> compactLetters(std::size_t levels, const std::vector<std::vector<double>>& p, double alpha = 0.05);

struct Spearman {
    double rho = 0.0;
    double s = 0.0;            // Σ d² of the ranks
    double p = 1.0;            // two-sided
    bool exact = false;        // the permutation distribution; else the t approximation (ties, n > 12)
};
Spearman spearman(const std::vector<double>& x, const std::vector<double>& y);

// Ranks with 1 the best: by value, highest first when `higher_is_better` (a rating of realism),
// lowest first otherwise (a registration error); ties share their mean rank, as R's rank().
std::vector<double> bestFirstRanks(const std::vector<double>& values, bool higher_is_better);

// ΔRank per reconstruction: its subjective rank minus its objective rank (both best-first):
// negative where participants rank it better than the metric does.
std::vector<double> rankDifferences(const std::vector<double>& subjective, bool subjective_higher_is_better,
                                    const std::vector<double>& objective, bool objective_higher_is_better);

// Distribution tails: P(χ²_df > x) and P(|Z| > |z|).
double chiSquareUpperTail(double x, int df);
double twoSidedNormalP(double z);
// Student t's two-sided tail P(|T_df| > |t|).
double twoSidedStudentP(double t, double df);

}  // namespace mrc::stats
