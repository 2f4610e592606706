#include "mrc/stats/inference.h"

#include "mrc/util/error.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

namespace mrc::stats {

namespace {

// The regularised lower incomplete gamma P(a, x): its series where it converges fast (x < a + 1),
// else 1 − the continued fraction of Q (Lentz's method).
double lowerGammaP(double a, double x) {
    if (x <= 0) return 0.0;
    const double log_prefix = a * std::log(x) - x - std::lgamma(a);
    if (x < a + 1) {
        double term = 1.0 / a, sum = term;
        for (int n = 1; n < 1000 && std::abs(term) > 1e-17 * std::abs(sum); ++n) {
            term *= x / (a + n);
            sum += term;
        }
        return std::min(1.0, sum * std::exp(log_prefix));
    }
    const double tiny = 1e-300;
    double b = x + 1 - a, c = 1 / tiny, d = 1 / b, h = d;
    for (int i = 1; i < 1000; ++i) {
        const double an = -i * (i - a);
        b += 2;
        d = an * d + b;
        if (std::abs(d) < tiny) d = tiny;
        c = b + an / c;
        if (std::abs(c) < tiny) c = tiny;
        d = 1 / d;
        const double delta = d * c;
        h *= delta;
        if (std::abs(delta - 1) < 1e-16) break;
    }
    return std::max(0.0, 1.0 - std::exp(log_prefix) * h);
}

// The regularised incomplete beta I_x(a, b) by its continued fraction (Lentz), using the
// symmetry I_x(a, b) = 1 − I_{1−x}(b, a) where the fraction converges slowly.
double incompleteBeta(double x, double a, double b) {
    if (x <= 0) return 0.0;
    if (x >= 1) return 1.0;
    if (x > (a + 1) / (a + b + 2)) return 1.0 - incompleteBeta(1 - x, b, a);
    const double log_prefix = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log(1 - x);
    const double tiny = 1e-300;
    double c = 1, d = 1 - (a + b) * x / (a + 1);
    if (std::abs(d) < tiny) d = tiny;
    d = 1 / d;
    double h = d;
    for (int m = 1; m < 1000; ++m) {
        for (int parity = 0; parity < 2; ++parity) {
            const double numerator = parity == 0 ? m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m))
                                                 : -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1));
            d = 1 + numerator * d;
            if (std::abs(d) < tiny) d = tiny;
            c = 1 + numerator / c;
            if (std::abs(c) < tiny) c = tiny;
            d = 1 / d;
            h *= d * c;
            if (parity == 1 && std::abs(d * c - 1) < 1e-16) return std::exp(log_prefix) * h / a;
        }
    }
    return std::exp(log_prefix) * h / a;
}

// Ranks 1..n, ties given their mean rank; `ties` set when any.
std::vector<double> ranks(const std::vector<double>& v, bool& ties) {
    std::vector<std::size_t> order(v.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
    std::vector<double> r(v.size());
    for (std::size_t i = 0; i < order.size();) {
        std::size_t j = i;
        while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
        if (j > i) ties = true;
        for (std::size_t k = i; k <= j; ++k) r[order[k]] = 0.5 * static_cast<double>(i + j) + 1.0;
        i = j + 1;
    }
    return r;
}

// The number of permutations of 1..n with each value of S = Σ (i − π(i))², by dynamic
// programming over which ranks are taken (2^n masks × the values of S): exact for n ≤ 12 in a
// few milliseconds where enumerating 12! permutations would take minutes.
std::vector<std::uint64_t> permutationCountsOfS(int n) {
    const int s_max = (n * n * n - n) / 3;
    const std::size_t masks = std::size_t(1) << n;
    std::vector<std::vector<std::uint64_t>> ways(masks);
    ways[0].assign(1, 1);
    for (std::size_t mask = 0; mask < masks; ++mask) {
        if (ways[mask].empty()) continue;
        const int i = __builtin_popcountll(mask);  // the next x-rank to place
        for (int j = 0; j < n; ++j) {
            if (mask >> j & 1) continue;
            const std::size_t next = mask | (std::size_t(1) << j);
            const int add = (i - j) * (i - j);
            std::vector<std::uint64_t>& to = ways[next];
            if (to.size() < ways[mask].size() + static_cast<std::size_t>(add))
                to.resize(std::min<std::size_t>(ways[mask].size() + static_cast<std::size_t>(add), static_cast<std::size_t>(s_max) + 1), 0);
            for (std::size_t s = 0; s < ways[mask].size(); ++s)
                if (ways[mask][s]) to[s + static_cast<std::size_t>(add)] += ways[mask][s];
        }
        if (mask + 1 < masks) std::vector<std::uint64_t>().swap(ways[mask]);  // no longer needed
    }
    std::vector<std::uint64_t> counts = ways[masks - 1];
    counts.resize(static_cast<std::size_t>(s_max) + 1, 0);
    return counts;
}

}  // namespace

double chiSquareUpperTail(double x, int df) {
    if (df < 1) throw ParameterError("a chi-square distribution needs at least one degree of freedom");
    return x <= 0 ? 1.0 : 1.0 - lowerGammaP(0.5 * df, 0.5 * x);
}

double twoSidedNormalP(double z) { return std::erfc(std::abs(z) / std::sqrt(2.0)); }

double twoSidedStudentP(double t, double df) {
    if (!(df > 0)) throw ParameterError("a t distribution needs positive degrees of freedom");
    return incompleteBeta(df / (df + t * t), 0.5 * df, 0.5);
}

std::vector<WaldTest> waldTests(const ClmmFit& fit, const std::vector<Term>& terms) {
    const Eigen::Index offset = fit.thresholds.size();
    std::vector<WaldTest> out;
    for (const Term& term : terms) {
        const auto n = static_cast<Eigen::Index>(term.columns.size());
        if (n == 0) throw ParameterError("the term '" + term.name + "' has no columns to test");
        Eigen::VectorXd b(n);
        Eigen::MatrixXd V(n, n);
        for (Eigen::Index i = 0; i < n; ++i) {
            const int ci = term.columns[static_cast<std::size_t>(i)];
            if (ci < 0 || ci >= fit.beta.size()) throw ParameterError("the term '" + term.name + "' names a column the fit lacks");
            b[i] = fit.beta[ci];
            for (Eigen::Index j = 0; j < n; ++j) V(i, j) = fit.covariance(offset + ci, offset + term.columns[static_cast<std::size_t>(j)]);
        }
        WaldTest w;
        w.term = term.name;
        w.df = static_cast<int>(n);
        w.chi_square = b.dot(V.ldlt().solve(b));
        w.p = chiSquareUpperTail(w.chi_square, w.df);
        out.push_back(w);
    }
    return out;
}

std::vector<double> benjaminiHochberg(const std::vector<double>& p) {
    const std::size_t m = p.size();
    std::vector<std::size_t> order(m);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
    std::vector<double> adjusted(m);
    double running = 1.0;
    for (std::size_t r = m; r-- > 0;) {
        running = std::min(running, std::min(1.0, static_cast<double>(m) * p[order[r]] / static_cast<double>(r + 1)));
        adjusted[order[r]] = running;
    }
    return adjusted;
}

std::vector<Contrast> pairwiseContrasts(const ClmmFit& fit, const std::vector<std::string>& levels, const std::vector<int>& columns) {
    if (levels.size() != columns.size() + 1)
        throw ParameterError("pairwise contrasts need one β column per level after the reference");
    const Eigen::Index offset = fit.thresholds.size();
    // Level k's effect: 0 for the reference, else β of its column.
    const auto column = [&](std::size_t k) { return k == 0 ? -1 : columns[k - 1]; };
    const Eigen::MatrixXd V = fit.covariance.block(offset, offset, fit.beta.size(), fit.beta.size());
    std::vector<Contrast> out;
    for (std::size_t a = 0; a < levels.size(); ++a)
        for (std::size_t b = a + 1; b < levels.size(); ++b) {
            Eigen::VectorXd L = Eigen::VectorXd::Zero(fit.beta.size());
            if (column(a) >= fit.beta.size() || column(b) >= fit.beta.size())
                throw ParameterError("a level's β column lies outside the fit");
            // "a − b" for a listed before b, as emmeans' pairs() lists them.
            if (column(a) >= 0) L[column(a)] += 1;
            if (column(b) >= 0) L[column(b)] -= 1;
            Contrast c;
            c.first = levels[a];
            c.second = levels[b];
            c.estimate = L.dot(fit.beta);
            c.se = std::sqrt(L.dot(V * L));
            c.z = c.estimate / c.se;
            c.p = twoSidedNormalP(c.z);
            c.odds_ratio = std::exp(c.estimate);
            c.ci_low = c.estimate - 1.959963984540054 * c.se;
            c.ci_high = c.estimate + 1.959963984540054 * c.se;
            out.push_back(c);
        }
    std::vector<double> p;
    for (const Contrast& c : out) p.push_back(c.p);
    const std::vector<double> adjusted = benjaminiHochberg(p);
    for (std::size_t i = 0; i < out.size(); ++i) out[i].p_adjusted = adjusted[i];
    return out;
}

std::vector<std::string> compactLetters(std::size_t levels, const std::vector<std::vector<double>>& p, double alpha) {
    // Columns are sets of levels sharing a letter; start with one holding every level.
    std::vector<std::vector<bool>> columns = {std::vector<bool>(levels, true)};
    for (std::size_t i = 0; i < levels; ++i)
        for (std::size_t j = i + 1; j < levels; ++j) {
            if (!(p.at(i).at(j) < alpha)) continue;
            // Insert: a column holding both splits into one without j and one without i.
            std::vector<std::vector<bool>> next;
            for (const auto& c : columns) {
                if (c[i] && c[j]) {
                    auto without_j = c, without_i = c;
                    without_j[j] = false;
                    without_i[i] = false;
                    next.push_back(without_j);
                    next.push_back(without_i);
                } else {
                    next.push_back(c);
                }
            }
            // Absorb: drop a column contained in another (the first of equal ones kept).
            std::vector<std::vector<bool>> kept;
            for (std::size_t a = 0; a < next.size(); ++a) {
                bool absorbed = false;
                for (std::size_t b = 0; b < next.size() && !absorbed; ++b) {
                    if (a == b) continue;
                    bool subset = true;
                    for (std::size_t k = 0; k < levels && subset; ++k) subset = !next[a][k] || next[b][k];
                    const bool equal = subset && next[a] == next[b];
                    absorbed = subset && (!equal || b < a);
                }
                if (!absorbed) kept.push_back(next[a]);
            }
            columns = kept;
        }
    // Letters by each column's first member, a, b, ...
    std::sort(columns.begin(), columns.end(), [&](const auto& a, const auto& b) {
        const auto first = [&](const std::vector<bool>& c) { return std::find(c.begin(), c.end(), true) - c.begin(); };
        return first(a) < first(b);
    });
    std::vector<std::string> out(levels);
    for (std::size_t c = 0; c < columns.size(); ++c)
        for (std::size_t k = 0; k < levels; ++k)
            if (columns[c][k]) out[k] += static_cast<char>('a' + static_cast<int>(c % 26));
    return out;
}

std::vector<double> bestFirstRanks(const std::vector<double>& values, bool higher_is_better) {
    for (const double v : values)
        if (!std::isfinite(v)) throw ParameterError("ranks: a value is not a number");
    std::vector<double> keyed = values;
    if (higher_is_better)
        for (double& v : keyed) v = -v;
    bool ties = false;
    return ranks(keyed, ties);
}

std::vector<double> rankDifferences(const std::vector<double>& subjective, bool subjective_higher_is_better,
                                    const std::vector<double>& objective, bool objective_higher_is_better) {
    if (subjective.size() != objective.size())
        throw ParameterError("ΔRank needs a subjective and an objective value for every reconstruction");
    const std::vector<double> s = bestFirstRanks(subjective, subjective_higher_is_better);
    const std::vector<double> o = bestFirstRanks(objective, objective_higher_is_better);
    std::vector<double> out(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) out[i] = s[i] - o[i];
    return out;
}

Spearman spearman(const std::vector<double>& x, const std::vector<double>& y) {
    if (x.size() != y.size()) throw ParameterError("Spearman's rho needs as many y values as x values");
    if (x.size() < 3) throw ParameterError("Spearman's rho needs at least three pairs");
    for (std::size_t i = 0; i < x.size(); ++i)
        if (!std::isfinite(x[i]) || !std::isfinite(y[i])) throw ParameterError("Spearman's rho: a value is not a number");
    bool ties = false;
    const std::vector<double> rx = ranks(x, ties), ry = ranks(y, ties);
    const double n = static_cast<double>(x.size());
    Spearman out;
    // ρ as the Pearson correlation of the ranks (equal to 1 − 6S/(n³ − n) without ties).
    const double mean = (n + 1) / 2;
    double sxy = 0, sxx = 0, syy = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sxy += (rx[i] - mean) * (ry[i] - mean);
        sxx += (rx[i] - mean) * (rx[i] - mean);
        syy += (ry[i] - mean) * (ry[i] - mean);
        out.s += (rx[i] - ry[i]) * (rx[i] - ry[i]);
    }
    if (!(sxx > 0) || !(syy > 0)) throw ParameterError("Spearman's rho is undefined when one variable is constant");
    out.rho = sxy / std::sqrt(sxx * syy);
    if (!ties && x.size() <= 12) {
        // Two-sided: twice the smaller tail of S's permutation distribution, at most 1.
        const std::vector<std::uint64_t> counts = permutationCountsOfS(static_cast<int>(x.size()));
        const auto s = static_cast<std::size_t>(std::llround(out.s));
        double total = 0, lower = 0, upper = 0;
        for (std::size_t v = 0; v < counts.size(); ++v) {
            const double c = static_cast<double>(counts[v]);
            total += c;
            if (v <= s) lower += c;
            if (v >= s) upper += c;
        }
        out.p = std::min(1.0, 2.0 * std::min(lower, upper) / total);
        out.exact = true;
    } else {
        // R's approximation with ties: t = ρ √((n − 2) / (1 − ρ²)) on n − 2 degrees of freedom.
        const double r = std::clamp(out.rho, -1.0, 1.0);
        out.p = std::abs(r) >= 1.0 ? 0.0 : twoSidedStudentP(r * std::sqrt((n - 2) / (1 - r * r)), n - 2);
    }
    return out;
}

}  // namespace mrc::stats
