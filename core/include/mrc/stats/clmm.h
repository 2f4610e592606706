// Cumulative link models for ordinal ratings, as R's `ordinal` package fits them (clm, clmm):
//
//   P(Y ≤ k | b_g) = F(θ_k − xᵀβ − σ b_g),   b_g ~ N(0, 1),   F the logistic distribution,
//
// with ordered thresholds θ_1 < … < θ_{K−1}, no intercept (the thresholds are the intercepts),
// and one random intercept b_g per group (a study's participant). Without groups (clm) σ = 0.
// The likelihood integrates each group's b out by the Laplace approximation (ordinal's default)
// or by adaptive Gauss–Hermite quadrature with a chosen number of nodes (ordinal's nAGQ):
//
//   h_g(b) = −Σ_{j in g} log p_j(b) + b²/2 + ½ log 2π,  b̂_g its minimum, D_g = h_g''(b̂_g),
//   Laplace:  −log L_g ≈ h_g(b̂_g) + ½ log D_g − ½ log 2π
//   AGQ(n):   L_g = √(2/D_g) Σ_k w_k e^{x_k²} e^{−h_g(b̂_g + √(2/D_g) x_k)}   (Gauss–Hermite x_k, w_k)
//
// The fit maximises the log-likelihood over (θ, β, log σ), the thresholds kept in order by
// θ_k = θ_{k−1} + e^{δ_k}, starting from the fixed-effects fit with log σ = 0 as ordinal does.
// Standard errors come from the inverse of a finite-difference Hessian of −log L in
// (θ, β, log σ), as ordinal's: the SE of σ is on the log scale.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace mrc::stats {

struct OrdinalData {
    std::vector<int> response;             // per observation: its level, 0 .. levels.size() − 1
    Eigen::MatrixXd design;                // observations × coefficients (no intercept column)
    std::vector<int> group;                // per observation: 0 .. groups − 1 (empty: no random effect)
    std::vector<std::string> levels;       // the response's levels in order (each used at least once)
    std::vector<std::string> coefficients; // names of the design's columns ("tempwarm")
    std::vector<std::string> groups;       // names of the groups ("1", "2", ...)
};

struct ClmmParams {
    // 1: the Laplace approximation (ordinal's default); n > 1: adaptive Gauss–Hermite quadrature
    // with n nodes (ordinal's nAGQ = n). Ignored without groups.
    int quadrature_nodes = 1;
    // The outer optimisation stops when the gradient's largest component (in the optimiser's
    // parameters) is below this; its central differences (step 1e-5) are good to about 1e-9.
    // ordinal's own bound is 1e-4.
    double gradient_tolerance = 1e-7;
    int max_iterations = 200;
    // Each group's mode b̂ is solved by Newton to this gradient (ordinal stops at 1e-4, which
    // shows in its last digits; see ../shared/data/study/README.md).
    double mode_tolerance = 1e-12;
    double hessian_step = 1e-4;  // central differences for the standard errors, as ordinal takes them
};

struct ClmmFit {
    Eigen::VectorXd thresholds, threshold_se;   // θ_1 .. θ_{K−1}
    Eigen::VectorXd beta, beta_se;              // per coefficient
    double sigma = 0.0;                         // 0 for clm
    double log_sigma_se = 0.0;                  // the SE of log σ
    double log_likelihood = 0.0;
    double aic = 0.0;                           // −2 log L + 2 (K − 1 + p + [groups])
    Eigen::MatrixXd covariance;                 // over (θ, β, log σ), the inverse Hessian of −log L
    bool converged = false;
    int iterations = 0;
    double gradient_norm = 0.0;                 // the largest gradient component at the end
    double hessian_condition = 0.0;             // its largest over smallest eigenvalue
    // A mixed fit whose σ went to its boundary 0: the fixed-effects fit (σ = 0, converged) is given,
    // with `message` saying so; covariance then spans (θ, β) only.
    bool sigma_at_zero = false;
    std::string message;                        // why it did not converge (or the boundary), in a user's words
};

// The fixed-effects model (ordinal's clm); `data.group` is ignored.
ClmmFit fitClm(const OrdinalData& data, const ClmmParams& params = {});
// The mixed model (ordinal's clmm) with one random intercept per group; needs data.group.
ClmmFit fitClmm(const OrdinalData& data, const ClmmParams& params = {});

// The negative log-likelihood at (θ, β, σ): what the fits minimise, for checks and profiles.
double negativeLogLikelihood(const OrdinalData& data, const Eigen::VectorXd& thresholds, const Eigen::VectorXd& beta,
                             double sigma, int quadrature_nodes = 1, double mode_tolerance = 1e-12);

// Gauss–Hermite nodes and weights for ∫ e^{−x²} f(x) dx (Golub–Welsch), ascending nodes.
void gaussHermite(int nodes, std::vector<double>& x, std::vector<double>& w);

}  // namespace mrc::stats
