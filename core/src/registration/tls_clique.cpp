#include "mrc/registration/tls_clique.h"

#include "mrc/registration/max_clique.h"
#include "mrc/registration/umeyama.h"
#include "mrc/util/error.h"

#include <algorithm>
#include <cmath>

namespace mrc::registration {

namespace {

// 1D truncated least squares by adaptive voting: the value whose ±bound window holds the most
// samples, refined as the mean of that window.
double votedValue(std::vector<double> values, double bound) {
    std::sort(values.begin(), values.end());
    std::size_t best_begin = 0, best_count = 0;
    for (std::size_t begin = 0, end = 0; begin < values.size(); ++begin) {
        while (end < values.size() && values[end] - values[begin] <= 2 * bound) ++end;
        if (end - begin > best_count) best_count = end - begin, best_begin = begin;
    }
    double sum = 0;
    for (std::size_t i = best_begin; i < best_begin + best_count; ++i) sum += values[i];
    return best_count ? sum / static_cast<double>(best_count) : 0.0;
}

// GNC-TLS rotation from translation-invariant measurement pairs u_k -> v_k.
Eigen::Matrix3d gncTlsRotation(const Eigen::Matrix3Xd& u, const Eigen::Matrix3Xd& v, double noise_bound,
                               const TlsCliqueParams::Gnc& gnc, int* iterations) {
    const Eigen::Index m = u.cols();
    Eigen::VectorXd weights = Eigen::VectorXd::Ones(m);
    Eigen::Matrix3d r = kabschRotation(u, v, weights);
    const double c2 = noise_bound * noise_bound;
    double max_residual = 0;
    for (Eigen::Index k = 0; k < m; ++k) max_residual = std::max(max_residual, (v.col(k) - r * u.col(k)).squaredNorm());
    double mu = 1.0 / (2.0 * max_residual / c2 - 1.0);
    if (!(mu > 0) || !std::isfinite(mu)) mu = 1e-6;  // all already inliers: one solve is enough
    double previous_cost = std::numeric_limits<double>::infinity();
    int i = 0;
    for (; i < gnc.max_iterations && max_residual > c2; ++i) {
        double cost = 0;
        for (Eigen::Index k = 0; k < m; ++k) {
            const double r2 = (v.col(k) - r * u.col(k)).squaredNorm();
            const double upper = (mu + 1.0) / mu * c2, lower = mu / (mu + 1.0) * c2;
            weights[k] = r2 >= upper ? 0.0 : r2 <= lower ? 1.0 : std::sqrt(c2 * mu * (mu + 1.0) / r2) - mu;
            cost += weights[k] * r2;
        }
        if (weights.sum() < 3.0) break;
        r = kabschRotation(u, v, weights);
        if (std::abs(cost - previous_cost) < gnc.cost_threshold) break;
        previous_cost = cost;
        mu *= gnc.factor;
    }
    if (iterations) *iterations = i;
    return r;
}

}  // namespace

CoarseEstimate estimateTlsClique(const Correspondences& c, const TlsCliqueParams& params, TlsCliqueReport* report) {
    if (!(params.noise_bound_m > 0)) throw ParameterError("TLS-clique: the noise bound must be positive");
    if (c.source.cols() != c.target.cols()) throw ParameterError("TLS-clique: source and target counts differ");
    TlsCliqueReport local;
    TlsCliqueReport& rep = report ? *report : local;
    rep = {};
    CoarseEstimate estimate;
    const std::size_t n = c.size();
    if (n < 3) {
        estimate.validity.reasons.push_back(sentence("Verdict", "%1 correspondences: at least 3 are needed").with(n));
        return estimate;
    }
    const double beta = params.noise_bound_m;

    // Scale first when asked: the TLS vote over length ratios of random pairs.
    double scale = 1.0;
    if (params.estimate_scale) {
        std::vector<double> ratios;
        for (std::size_t i = 0; i + 1 < n && ratios.size() < 20000; ++i)
            for (std::size_t j = i + 1; j < n && j < i + 8; ++j) {
                const double ds = (c.source.col(i) - c.source.col(j)).norm();
                if (ds > 4 * beta) ratios.push_back((c.target.col(i) - c.target.col(j)).norm() / ds);
            }
        if (!ratios.empty()) scale = votedValue(ratios, 0.02);
    }
    rep.scale = scale;

    // Consistency graph: i and j agree when their lengths agree within 2β (each end may err by β).
    const CompatibilityGraph graph = lengthConsistencyGraph(c, scale, 2 * beta);
    rep.graph_edges = graph.edgeCount();
    const CliqueResult clique = maxClique(graph, params.max_clique_time_s);
    rep.max_clique = clique.vertices.size();
    rep.clique_exact = clique.exact;
    const std::vector<std::uint32_t>& members = clique.vertices;
    if (members.size() < 3) {
        estimate.validity.reasons.push_back(sentence("Verdict", "max clique of %1: no consistent correspondences").with(members.size()));
        return estimate;
    }

    // Rotation from translation-invariant measurements between clique members.
    const std::size_t m = members.size();
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    for (std::size_t stride = 1; stride < m && pairs.size() < params.max_rotation_measurements; ++stride)
        for (std::size_t k = 0; k + stride < m && pairs.size() < params.max_rotation_measurements; k += stride)
            pairs.emplace_back(members[k], members[k + stride]);
    Eigen::Matrix3Xd u(3, static_cast<Eigen::Index>(pairs.size())), v(3, static_cast<Eigen::Index>(pairs.size()));
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        u.col(static_cast<Eigen::Index>(k)) = scale * (c.source.col(pairs[k].second) - c.source.col(pairs[k].first));
        v.col(static_cast<Eigen::Index>(k)) = c.target.col(pairs[k].second) - c.target.col(pairs[k].first);
    }
    const Eigen::Matrix3d rotation = gncTlsRotation(u, v, 2 * beta, params.gnc, &rep.gnc_iterations);

    // Translation: adaptive voting per component over the clique.
    Eigen::Vector3d translation;
    for (int axis = 0; axis < 3; ++axis) {
        std::vector<double> values;
        values.reserve(m);
        for (std::uint32_t i : members) values.push_back((c.target.col(i) - scale * rotation * c.source.col(i))[axis]);
        translation[axis] = votedValue(values, beta);
    }
    estimate.transform = Transform::fromQuaternionTranslation(Eigen::Quaterniond(rotation), translation, scale);
    for (std::size_t i = 0; i < n; ++i)
        if ((c.target.col(static_cast<Eigen::Index>(i)) - estimate.transform.apply(c.source.col(static_cast<Eigen::Index>(i)))).norm() <=
            std::sqrt(3.0) * beta)
            estimate.inliers.push_back(static_cast<std::uint32_t>(i));
    estimate.validity.valid = estimate.inliers.size() >= params.min_inliers;
    if (!estimate.validity.valid)
        estimate.validity.reasons.push_back(sentence("Verdict", "max clique of %1 and %2 inliers: the coarse stage is unreliable")
                                                .with(members.size(), estimate.inliers.size()));
    // An inexact clique (the exact search ran out of time) is a doubt only when it is small: a large
    // consistent set is reliable whether or not a larger one exists; the report's max_clique_exact
    // says which it was either way.
    if (!clique.exact && members.size() < 3 * params.min_inliers)
        estimate.validity.reasons.push_back(
            sentence("Verdict", "the clique search hit its time budget with a small clique (%1); a larger consistent set may exist")
                .with(members.size()));
    return estimate;
}

}  // namespace mrc::registration
