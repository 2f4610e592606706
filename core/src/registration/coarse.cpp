#include "mrc/registration/coarse.h"

#include "mrc/registration/max_clique.h"
#include "mrc/registration/umeyama.h"
#include "mrc/util/error.h"
#include "mrc/util/random.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <bit>
#include <cmath>

namespace mrc::registration {

namespace {

std::vector<std::uint32_t> inliersOf(const Correspondences& c, const Transform& t, double distance) {
    std::vector<std::uint32_t> inliers;
    const double d2 = distance * distance;
    for (Eigen::Index i = 0; i < c.source.cols(); ++i)
        if ((c.target.col(i) - t.apply(c.source.col(i))).squaredNorm() <= d2) inliers.push_back(static_cast<std::uint32_t>(i));
    return inliers;
}

Transform fitSubset(const Correspondences& c, const std::vector<std::uint32_t>& subset) {
    Eigen::Matrix3Xd s(3, static_cast<Eigen::Index>(subset.size())), t(3, static_cast<Eigen::Index>(subset.size()));
    for (std::size_t k = 0; k < subset.size(); ++k) {
        s.col(static_cast<Eigen::Index>(k)) = c.source.col(subset[k]);
        t.col(static_cast<Eigen::Index>(k)) = c.target.col(subset[k]);
    }
    return umeyama(s, t);
}

void judge(CoarseEstimate& e, std::size_t min_inliers, const char* method) {
    e.validity.valid = e.inliers.size() >= min_inliers;
    if (!e.validity.valid)
        e.validity.reasons.push_back(sentence("Verdict", "%1: %2 inliers: the coarse stage is unreliable").with(method, e.inliers.size()));
}

void checkInput(const Correspondences& c, const char* method) {
    if (c.source.cols() != c.target.cols()) throw ParameterError(std::string(method) + ": source and target counts differ");
}

}  // namespace

CoarseEstimate estimateTurboClique(const Correspondences& c, const TurboCliqueParams& p) {
    checkInput(c, "TurboClique");
    if (!(p.compatibility_m > 0) || !(p.inlier_threshold_m > 0) || p.pivots == 0)
        throw ParameterError("TurboClique: thresholds must be positive and at least one pivot is needed");
    CoarseEstimate best;
    const std::size_t n = c.size();
    if (n < 3) {
        best.validity.reasons.push_back(sentence("Verdict", "%1: at least 3 correspondences are needed").with("TurboClique"));
        return best;
    }
    // Hard compatibility C as a bitset graph.
    const CompatibilityGraph graph = lengthConsistencyGraph(c, 1.0, p.compatibility_m);
    // Second-order compatibility SC² = (C·C) ⊙ C: common neighbours of compatible pairs, computed
    // only on C's edges (the sparse structure) by popcounts of row intersections.
    auto sc2 = [&](std::size_t i, std::size_t j) {
        const std::uint64_t* a = graph.row(i);
        const std::uint64_t* b = graph.row(j);
        std::uint32_t count = 0;
        for (std::size_t w = 0; w < graph.words(); ++w) count += static_cast<std::uint32_t>(std::popcount(a[w] & b[w]));
        return count;
    };
    struct Edge {
        std::uint32_t i, j, score;
    };
    std::vector<std::vector<Edge>> per_row(n);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 16), [&](const auto& range) {
        for (std::size_t i = range.begin(); i < range.end(); ++i) {
            const std::uint64_t* row = graph.row(i);
            for (std::size_t w = 0; w < graph.words(); ++w)
                for (std::uint64_t bits = row[w]; bits; bits &= bits - 1) {
                    const std::size_t j = w * 64 + static_cast<std::size_t>(std::countr_zero(bits));
                    if (j > i) per_row[i].push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), sc2(i, j)});
                }
        }
    });
    std::vector<Edge> edges;
    for (auto& row : per_row) edges.insert(edges.end(), row.begin(), row.end());
    if (edges.empty()) {
        best.validity.reasons.push_back(sentence("Verdict", "%1: no compatible pair of correspondences").with("TurboClique"));
        return best;
    }
    const std::size_t k = std::min(p.pivots, edges.size());
    std::partial_sort(edges.begin(), edges.begin() + static_cast<std::ptrdiff_t>(k), edges.end(),
                      [](const Edge& a, const Edge& b) { return a.score > b.score || (a.score == b.score && a.i < b.i); });
    // One 3-clique per pivot edge: the common neighbour with the highest SC² towards both ends.
    std::vector<CoarseEstimate> hypotheses(k);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, k, 8), [&](const auto& range) {
        for (std::size_t e = range.begin(); e < range.end(); ++e) {
            const Edge& pivot = edges[e];
            const std::uint64_t* a = graph.row(pivot.i);
            const std::uint64_t* b = graph.row(pivot.j);
            std::int64_t third = -1;
            std::uint32_t third_score = 0;
            for (std::size_t w = 0; w < graph.words(); ++w)
                for (std::uint64_t bits = a[w] & b[w]; bits; bits &= bits - 1) {
                    const std::size_t m = w * 64 + static_cast<std::size_t>(std::countr_zero(bits));
                    const std::uint32_t score = sc2(pivot.i, m) + sc2(pivot.j, m);
                    if (third < 0 || score > third_score) third = static_cast<std::int64_t>(m), third_score = score;
                }
            if (third < 0) continue;
            try {
                const Transform t = fitSubset(c, {pivot.i, pivot.j, static_cast<std::uint32_t>(third)});
                hypotheses[e].transform = t;
                hypotheses[e].inliers = inliersOf(c, t, p.inlier_threshold_m);
            } catch (const ParameterError&) {
                // Collinear triple: no hypothesis.
            }
        }
    });
    for (auto& h : hypotheses)
        if (h.inliers.size() > best.inliers.size()) best = std::move(h);
    // Reweighted refinement: refit on the inliers, recount, repeat while the set grows.
    for (int it = 0; it < p.refinement_iterations && best.inliers.size() >= 3; ++it) {
        const Transform refit = fitSubset(c, best.inliers);
        auto inliers = inliersOf(c, refit, p.inlier_threshold_m);
        if (inliers.size() < best.inliers.size()) break;
        const bool same = inliers == best.inliers;
        best.transform = refit;
        best.inliers = std::move(inliers);
        if (same) break;
    }
    judge(best, p.min_inliers, "TurboClique");
    return best;
}

CoarseEstimate estimateRansac(const Correspondences& c, const RansacParams& p) {
    checkInput(c, "RANSAC");
    if (p.iterations < 1 || !(p.inlier_distance_m > 0) || !(p.edge_similarity > 0 && p.edge_similarity <= 1))
        throw ParameterError("RANSAC: iterations >= 1, a positive inlier distance and a similarity in (0, 1] are needed");
    CoarseEstimate best;
    const std::size_t n = c.size();
    if (n < 3) {
        best.validity.reasons.push_back(sentence("Verdict", "%1: at least 3 correspondences are needed").with("RANSAC"));
        return best;
    }
    Random random(p.seed);
    for (int it = 0; it < p.iterations; ++it) {
        std::uint32_t s[3];
        for (auto& v : s) v = static_cast<std::uint32_t>(random.below(n));
        if (s[0] == s[1] || s[1] == s[2] || s[0] == s[2]) continue;
        bool accept = true;
        for (int e = 0; e < 3 && accept; ++e) {
            const double ds = (c.source.col(s[e]) - c.source.col(s[(e + 1) % 3])).norm();
            const double dt = (c.target.col(s[e]) - c.target.col(s[(e + 1) % 3])).norm();
            // Prerejection: too-close samples and dissimilar edge lengths cannot give a good pose.
            accept = ds >= p.min_sample_distance_m && std::min(ds, dt) >= p.edge_similarity * std::max(ds, dt);
        }
        if (!accept) continue;
        try {
            const Transform t = fitSubset(c, {s[0], s[1], s[2]});
            auto inliers = inliersOf(c, t, p.inlier_distance_m);
            if (inliers.size() > best.inliers.size()) {
                best.transform = t;
                best.inliers = std::move(inliers);
            }
        } catch (const ParameterError&) {
        }
    }
    if (best.inliers.size() >= 3) {
        best.transform = fitSubset(c, best.inliers);
        best.inliers = inliersOf(c, best.transform, p.inlier_distance_m);
    }
    judge(best, p.min_inliers, "RANSAC");
    return best;
}

CoarseEstimate estimateFgr(const Correspondences& c, const FgrParams& p) {
    checkInput(c, "FGR");
    if (!(p.division_factor > 1) || p.iterations < 1 || !(p.max_correspondence_m > 0))
        throw ParameterError("FGR: a division factor above 1, iterations >= 1 and a positive distance are needed");
    CoarseEstimate estimate;
    const Eigen::Index n = c.source.cols();
    if (n < 3) {
        estimate.validity.reasons.push_back(sentence("Verdict", "%1: at least 3 correspondences are needed").with("FGR"));
        return estimate;
    }
    // The Geman-McClure scale μ starts at the scene's squared size and shrinks by the factor every
    // four iterations until it reaches the final correspondence distance.
    Eigen::Vector3d lo = c.target.rowwise().minCoeff(), hi = c.target.rowwise().maxCoeff();
    double mu = (hi - lo).squaredNorm();
    const double mu_final = p.max_correspondence_m * p.max_correspondence_m;
    Transform t;
    Eigen::VectorXd weights(n);
    for (int it = 0; it < p.iterations; ++it) {
        for (Eigen::Index i = 0; i < n; ++i) {
            const double r2 = (c.target.col(i) - t.apply(c.source.col(i))).squaredNorm();
            const double l = mu / (mu + r2);
            weights[i] = l * l;  // the line process of the Geman-McClure penalty
        }
        try {
            t = umeyama(c.source, c.target, weights);
        } catch (const ParameterError&) {
            break;
        }
        if (it % 4 == 3 && mu > mu_final) mu = std::max(mu / p.division_factor, mu_final);
    }
    estimate.transform = t;
    estimate.inliers = inliersOf(c, t, std::sqrt(mu_final) * 4.0);
    judge(estimate, p.min_inliers, "FGR");
    return estimate;
}

}  // namespace mrc::registration
