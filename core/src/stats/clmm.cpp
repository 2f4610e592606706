#include "mrc/stats/clmm.h"

#include "mrc/util/error.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrc::stats {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// The log-likelihood's least curvature below which a parameter counts as not identified: data
// that a coefficient separates perfectly drive it towards infinity, where the likelihood is flat
// (the test's separated pair stops at β 36), while the wine fit's curvatures are of order 1.
constexpr double kMinCurvature = 1e-6;
// Below this σ a mixed fit that cannot find its optimum is taken to sit on the boundary σ = 0.
constexpr double kBoundarySigma = 0.05;
const double kLog2Pi = std::log(2.0 * M_PI);

double logistic(double u) { return u >= 0 ? 1.0 / (1.0 + std::exp(-u)) : std::exp(u) / (1.0 + std::exp(u)); }
double logisticDensity(double u) {
    const double e = std::exp(-std::abs(u));
    return e / ((1.0 + e) * (1.0 + e));
}

void check(const OrdinalData& d, bool needs_groups) {
    const std::size_t n = d.response.size();
    if (d.levels.size() < 2) throw ParameterError("an ordinal model needs at least two response levels in use");
    if (n == 0) throw ParameterError("an ordinal model needs observations");
    if (static_cast<std::size_t>(d.design.rows()) != n)
        throw ParameterError("the design has " + std::to_string(d.design.rows()) + " rows for " + std::to_string(n) + " observations");
    if (!d.design.allFinite()) throw ParameterError("the design holds a value that is not a number");
    for (const int y : d.response)
        if (y < 0 || y >= static_cast<int>(d.levels.size())) throw ParameterError("a response lies outside its levels");
    if (needs_groups) {
        if (d.group.size() != n) throw ParameterError("a mixed model needs a group for every observation");
        for (const int g : d.group)
            if (g < 0 || g >= static_cast<int>(d.groups.size())) throw ParameterError("an observation names no known group");
    }
    // A singular design (confounded terms: a coefficient that is a combination of the intercept, which
    // the thresholds carry, and the columns before it) has no unique estimate; a fit would print
    // numbers with huge SEs. R's clm leaves such a column undefined ("not defined because of
    // singularities"); we name it.
    const auto rank = [](const Eigen::MatrixXd& m) {
        Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(m);
        qr.setThreshold(1e-9);
        return qr.rank();
    };
    Eigen::MatrixXd columns(d.design.rows(), d.design.cols() + 1);
    columns << Eigen::VectorXd::Ones(d.design.rows()), d.design;
    if (rank(columns) == columns.cols()) return;
    columns.conservativeResize(Eigen::NoChange, 1);  // which column: added one at a time
    for (Eigen::Index j = 0; j < d.design.cols(); ++j) {
        columns.conservativeResize(Eigen::NoChange, j + 2);
        columns.col(j + 1) = d.design.col(j);
        if (rank(columns) < j + 2) {
            const std::string name = static_cast<std::size_t>(j) < d.coefficients.size() ? d.coefficients[static_cast<std::size_t>(j)] : "column " + std::to_string(j + 1);
            throw ParameterError("the design is singular: the coefficient " + name +
                                 " is a combination of the thresholds and the coefficients before it (confounded terms, or a level "
                                 "that occurs only with one level of another term); leave one of the confounded terms out");
        }
    }
}

// Per observation: the linear predictor xᵀβ and the two thresholds around its response.
struct Bounds {
    double upper, lower;  // θ_y − η and θ_{y−1} − η (±∞ at the ends)
};

std::vector<Bounds> bounds(const OrdinalData& d, const Eigen::VectorXd& theta, const Eigen::VectorXd& beta) {
    const Eigen::VectorXd eta = d.design.cols() ? Eigen::VectorXd(d.design * beta) : Eigen::VectorXd::Zero(d.design.rows());
    std::vector<Bounds> out(d.response.size());
    const int top = static_cast<int>(d.levels.size()) - 1;
    for (std::size_t i = 0; i < out.size(); ++i) {
        const int y = d.response[i];
        out[i].upper = y == top ? kInfinity : theta[y] - eta[static_cast<Eigen::Index>(i)];
        out[i].lower = y == 0 ? -kInfinity : theta[y - 1] - eta[static_cast<Eigen::Index>(i)];
    }
    return out;
}

// log p for one observation shifted by s = σ b, with its first and second derivatives in s.
struct LogP {
    double value, first, second;
};
LogP logP(const Bounds& b, double s) {
    const double a = b.upper - s, c = b.lower - s;
    const double Fa = std::isinf(a) ? 1.0 : logistic(a), Fc = std::isinf(c) ? 0.0 : logistic(c);
    // Far in the upper tail F(a) − F(c) cancels: take it from the survival function there.
    const double p = c > 0 ? (logistic(-c) - (std::isinf(a) ? 0.0 : logistic(-a))) : Fa - Fc;
    const double fa = std::isinf(a) ? 0.0 : logisticDensity(a), fc = std::isinf(c) ? 0.0 : logisticDensity(c);
    const double dfa = std::isinf(a) ? 0.0 : fa * (1.0 - 2.0 * Fa), dfc = std::isinf(c) ? 0.0 : fc * (1.0 - 2.0 * Fc);
    if (!(p > 0)) return {-kInfinity, 0.0, 0.0};
    const double dp = -(fa - fc);    // dp/ds
    const double d2p = dfa - dfc;    // d²p/ds²
    return {std::log(p), dp / p, (d2p * p - dp * dp) / (p * p)};
}

// One group's h(b) = −Σ log p_j(σ b) + b²/2 + ½ log 2π, its minimum b̂ and the curvature there.
struct Mode {
    double b = 0, h = 0, curvature = 1;
};
double groupH(const std::vector<const Bounds*>& obs, double sigma, double b) {
    double h = 0.5 * b * b + 0.5 * kLog2Pi;
    for (const Bounds* o : obs) h -= logP(*o, sigma * b).value;
    return h;
}
Mode groupMode(const std::vector<const Bounds*>& obs, double sigma, double tolerance) {
    Mode m;
    for (int iteration = 0; iteration < 100; ++iteration) {
        double gradient = m.b, curvature = 1.0;
        for (const Bounds* o : obs) {
            const LogP l = logP(*o, sigma * m.b);
            gradient -= sigma * l.first;
            curvature -= sigma * sigma * l.second;
        }
        m.curvature = curvature;
        if (std::abs(gradient) < tolerance) break;
        double step = gradient / std::max(curvature, 1e-12);
        // Newton; a long step is halved until h falls (a guard far from the mode: h is convex in
        // b for the logistic link). A short one is taken as it is: near the mode h's change is
        // below its rounding, and halving there stalled the iterate 1e-8 short of the mode,
        // which showed as jumps of 1e-10 in the likelihood and 1e-5 in its gradient.
        if (std::abs(step) > 1e-4) {
            const double before = groupH(obs, sigma, m.b);
            for (int halving = 0; halving < 30; ++halving, step *= 0.5)
                if (groupH(obs, sigma, m.b - step) <= before) break;
        }
        m.b -= step;
        if (std::abs(step) < 1e-15 * (1.0 + std::abs(m.b))) break;
    }
    m.h = groupH(obs, sigma, m.b);
    double curvature = 1.0;
    for (const Bounds* o : obs) curvature -= sigma * sigma * logP(*o, sigma * m.b).second;
    m.curvature = curvature;
    return m;
}

// The optimiser's parameters: θ_1, δ_2.., β, [log σ]; θ_k = θ_{k−1} + e^{δ_k}.
struct Layout {
    int thresholds, coefficients;
    bool random;
    int size() const { return thresholds + coefficients + (random ? 1 : 0); }
};
void unpack(const Layout& l, const Eigen::VectorXd& x, Eigen::VectorXd& theta, Eigen::VectorXd& beta, double& sigma) {
    theta.resize(l.thresholds);
    theta[0] = x[0];
    for (int k = 1; k < l.thresholds; ++k) theta[k] = theta[k - 1] + std::exp(x[k]);
    beta = x.segment(l.thresholds, l.coefficients);
    sigma = l.random ? std::exp(x[l.thresholds + l.coefficients]) : 0.0;
}
Eigen::VectorXd pack(const Layout& l, const Eigen::VectorXd& theta, const Eigen::VectorXd& beta, double sigma) {
    Eigen::VectorXd x(l.size());
    x[0] = theta[0];
    for (int k = 1; k < l.thresholds; ++k) x[k] = std::log(std::max(theta[k] - theta[k - 1], 1e-8));
    x.segment(l.thresholds, l.coefficients) = beta;
    if (l.random) x[l.thresholds + l.coefficients] = std::log(sigma);
    return x;
}

// Central differences of f: the gradient with step h, the Hessian with step h.
template <typename F>
Eigen::VectorXd gradientOf(F&& f, const Eigen::VectorXd& x, double h) {
    Eigen::VectorXd g(x.size());
    for (Eigen::Index i = 0; i < x.size(); ++i) {
        Eigen::VectorXd a = x, b = x;
        a[i] += h;
        b[i] -= h;
        g[i] = (f(a) - f(b)) / (2 * h);
    }
    return g;
}
template <typename F>
Eigen::MatrixXd hessianOf(F&& f, const Eigen::VectorXd& x, double h) {
    const Eigen::Index n = x.size();
    Eigen::MatrixXd H(n, n);
    const double f0 = f(x);
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = i; j < n; ++j) {
            double value;
            if (i == j) {
                Eigen::VectorXd a = x, b = x;
                a[i] += h;
                b[i] -= h;
                value = (f(a) - 2 * f0 + f(b)) / (h * h);
            } else {
                Eigen::VectorXd pp = x, pm = x, mp = x, mm = x;
                pp[i] += h, pp[j] += h;
                pm[i] += h, pm[j] -= h;
                mp[i] -= h, mp[j] += h;
                mm[i] -= h, mm[j] -= h;
                value = (f(pp) - f(pm) - f(mp) + f(mm)) / (4 * h * h);
            }
            H(i, j) = H(j, i) = value;
        }
    return H;
}

// Damped Newton on f with finite-difference derivatives: a handful of parameters and a cheap,
// smooth f (a study's likelihood), where a few dozen evaluations per step cost nothing.
struct Minimum {
    Eigen::VectorXd x;
    double value = 0;
    bool converged = false;
    int iterations = 0;
    double gradient_norm = 0;
};
template <typename F>
Minimum minimise(F&& f, Eigen::VectorXd x, const ClmmParams& p) {
    Minimum m;
    double fx = f(x);
    if (!std::isfinite(fx)) throw ParameterError("the ordinal model's starting values give an impossible likelihood");
    double lambda = 1e-3;
    for (m.iterations = 0; m.iterations < p.max_iterations; ++m.iterations) {
        const Eigen::VectorXd g = gradientOf(f, x, 1e-5);
        m.gradient_norm = g.cwiseAbs().maxCoeff();
        if (m.gradient_norm < p.gradient_tolerance) {
            m.converged = true;
            break;
        }
        const Eigen::MatrixXd H = hessianOf(f, x, 1e-4);
        bool improved = false;
        for (int tries = 0; tries < 40 && !improved; ++tries) {
            Eigen::MatrixXd damped = H;
            damped.diagonal().array() += lambda * (1.0 + H.diagonal().array().abs());
            const Eigen::LDLT<Eigen::MatrixXd> solver(damped);
            Eigen::VectorXd step = solver.solve(-g);
            if (solver.info() != Eigen::Success || !step.allFinite() || step.dot(g) >= 0) step = -g / (1.0 + lambda);
            const double fn = f(x + step);
            if (std::isfinite(fn) && fn <= fx) {
                x += step;
                improved = true;
                fx = fn;
                lambda = std::max(lambda * 0.2, 1e-10);
            } else {
                lambda *= 10;
            }
        }
        if (!improved) break;  // no step lowers f: at a minimum as far as f's precision goes
    }
    m.x = x;
    m.value = fx;
    if (!m.converged) m.gradient_norm = gradientOf(f, x, 1e-5).cwiseAbs().maxCoeff();
    m.converged = m.converged || m.gradient_norm < 100 * p.gradient_tolerance;
    return m;
}

ClmmFit fit(const OrdinalData& data, const ClmmParams& params, bool random) {
    check(data, random);
    const Layout layout{static_cast<int>(data.levels.size()) - 1, static_cast<int>(data.design.cols()), random};
    const int nodes = random ? std::max(1, params.quadrature_nodes) : 1;
    // Start: thresholds at the logits of the cumulative shares, β = 0, σ = 1 (log σ = 0); a mixed
    // model starts from its fixed-effects fit, as ordinal does.
    Eigen::VectorXd theta(layout.thresholds), beta = Eigen::VectorXd::Zero(layout.coefficients);
    {
        std::vector<double> counts(data.levels.size(), 0.0);
        for (const int y : data.response) counts[static_cast<std::size_t>(y)] += 1;
        double cumulative = 0;
        const double n = static_cast<double>(data.response.size());
        for (int k = 0; k < layout.thresholds; ++k) {
            cumulative += counts[static_cast<std::size_t>(k)];
            const double share = std::clamp(cumulative / n, 1e-3, 1 - 1e-3);
            theta[k] = std::log(share / (1 - share));
        }
        for (int k = 1; k < layout.thresholds; ++k) theta[k] = std::max(theta[k], theta[k - 1] + 1e-3);
    }
    double sigma = 1.0;
    if (random) {
        const ClmmFit fixed = fit(data, params, false);
        theta = fixed.thresholds;
        beta = fixed.beta;
    }
    const auto objective = [&](const Eigen::VectorXd& x) {
        Eigen::VectorXd t, b;
        double s;
        unpack(layout, x, t, b, s);
        return negativeLogLikelihood(data, t, b, s, nodes, params.mode_tolerance);
    };
    const Minimum m = minimise(objective, pack(layout, theta, beta, sigma), params);

    ClmmFit out;
    unpack(layout, m.x, out.thresholds, out.beta, out.sigma);
    out.log_likelihood = -m.value;
    const int k = layout.size();
    out.aic = -2 * out.log_likelihood + 2 * k;
    out.iterations = m.iterations;
    out.gradient_norm = m.gradient_norm;
    out.converged = m.converged;
    // Standard errors in (θ, β, log σ), as ordinal reports them.
    const auto natural = [&](const Eigen::VectorXd& z) {
        const Eigen::VectorXd t = z.head(layout.thresholds), b = z.segment(layout.thresholds, layout.coefficients);
        for (int j = 1; j < layout.thresholds; ++j)
            if (!(t[j] > t[j - 1])) return kInfinity;
        return negativeLogLikelihood(data, t, b, random ? std::exp(z[k - 1]) : 0.0, nodes, params.mode_tolerance);
    };
    Eigen::VectorXd z(k);
    z.head(layout.thresholds) = out.thresholds;
    z.segment(layout.thresholds, layout.coefficients) = out.beta;
    if (random) z[k - 1] = std::log(out.sigma);
    const Eigen::MatrixXd H = hessianOf(natural, z, params.hessian_step);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(H);
    const double smallest = eigen.eigenvalues().minCoeff(), largest = eigen.eigenvalues().maxCoeff();
    out.hessian_condition = smallest > 0 ? largest / smallest : kInfinity;
    out.covariance = smallest > kMinCurvature ? Eigen::MatrixXd(H.inverse()) : Eigen::MatrixXd::Constant(k, k, std::nan(""));
    const Eigen::VectorXd se = out.covariance.diagonal().cwiseSqrt();
    out.threshold_se = se.head(layout.thresholds);
    out.beta_se = se.segment(layout.thresholds, layout.coefficients);
    if (random) out.log_sigma_se = se[k - 1];
    if (!out.converged) {
        out.message = "the fit did not converge: the largest gradient component is " + std::to_string(out.gradient_norm) +
                      " after " + std::to_string(out.iterations) + " iterations";
    } else if (!(smallest > kMinCurvature)) {
        out.converged = false;
        out.message = "the likelihood is flat at the optimum: a parameter is not identified (a condition or level that "
                      "separates the answers perfectly, or too few answers to tell)";
    }
    return out;
}

}  // namespace

void gaussHermite(int nodes, std::vector<double>& x, std::vector<double>& w) {
    if (nodes < 1) throw ParameterError("Gauss-Hermite quadrature needs at least one node");
    // Golub-Welsch: the Jacobi matrix of the Hermite polynomials (weight e^{−x²}) has zero diagonal
    // and off-diagonals √(k/2); its eigenvalues are the nodes, the weights √π times the squared
    // first components of its eigenvectors.
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(nodes, nodes);
    for (int k = 1; k < nodes; ++k) J(k, k - 1) = J(k - 1, k) = std::sqrt(0.5 * k);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(J);
    x.resize(static_cast<std::size_t>(nodes));
    w.resize(static_cast<std::size_t>(nodes));
    for (int k = 0; k < nodes; ++k) {
        x[static_cast<std::size_t>(k)] = solver.eigenvalues()[k];
        const double v = solver.eigenvectors()(0, k);
        w[static_cast<std::size_t>(k)] = std::sqrt(M_PI) * v * v;
    }
}

double negativeLogLikelihood(const OrdinalData& data, const Eigen::VectorXd& thresholds, const Eigen::VectorXd& beta, double sigma,
                             int quadrature_nodes, double mode_tolerance) {
    const std::vector<Bounds> b = bounds(data, thresholds, beta);
    if (!(sigma > 0) || data.group.empty()) {
        double nll = 0;
        for (const Bounds& o : b) nll -= logP(o, 0.0).value;
        return nll;
    }
    std::vector<std::vector<const Bounds*>> members(data.groups.size());
    for (std::size_t i = 0; i < b.size(); ++i) members[static_cast<std::size_t>(data.group[i])].push_back(&b[i]);
    std::vector<double> x, w;
    if (quadrature_nodes > 1) gaussHermite(quadrature_nodes, x, w);
    double nll = 0;
    for (const auto& obs : members) {
        if (obs.empty()) continue;
        const Mode m = groupMode(obs, sigma, mode_tolerance);
        if (!std::isfinite(m.h) || !(m.curvature > 0)) return kInfinity;
        if (quadrature_nodes <= 1) {
            nll += m.h + 0.5 * std::log(m.curvature) - 0.5 * kLog2Pi;
            continue;
        }
        // Adaptive Gauss-Hermite about the mode, summed relative to e^{−h(b̂)} for range.
        const double K = std::sqrt(2.0 / m.curvature);
        double sum = 0;
        for (std::size_t k = 0; k < x.size(); ++k)
            sum += w[k] * std::exp(x[k] * x[k] - (groupH(obs, sigma, m.b + K * x[k]) - m.h));
        nll += m.h - std::log(K * sum);
    }
    return nll;
}

ClmmFit fitClm(const OrdinalData& data, const ClmmParams& params) { return fit(data, params, false); }

ClmmFit fitClmm(const OrdinalData& data, const ClmmParams& params) {
    if (data.group.empty()) throw ParameterError("a mixed model needs a group (a participant) for every observation");
    ClmmFit mixed = fit(data, params, true);
    if (mixed.converged || !(mixed.sigma < kBoundarySigma)) return mixed;
    // σ ran to its boundary at 0 (participants no more alike than strangers): log σ has no finite
    // optimum, so the Hessian is flat in it. The model there is the fixed-effects one; when that
    // fits as well, it is the answer (R's clmm returns the same estimates with NaN SEs).
    ClmmFit fixed = fit(data, params, false);
    if (!fixed.converged || fixed.log_likelihood < mixed.log_likelihood - 1e-4) return mixed;
    fixed.sigma_at_zero = true;
    fixed.aic += 2;  // σ is still a parameter of the model, as R counts it
    fixed.log_sigma_se = std::nan("");
    fixed.message = "the participants' variance is estimated at zero (a boundary fit): the estimates are those of the fixed-effects model (R's clm)";
    return fixed;
}

}  // namespace mrc::stats
