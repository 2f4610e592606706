#include "mrc/registration/matching.h"

#include "mrc/util/error.h"
#include "mrc/util/random.h"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <numeric>

namespace mrc::registration {

namespace {

pcl::PointCloud<pcl::FPFHSignature33>::Ptr toPcl(const std::vector<Fpfh>& features) {
    auto out = std::make_shared<pcl::PointCloud<pcl::FPFHSignature33>>();
    out->resize(features.size());
    for (std::size_t i = 0; i < features.size(); ++i)
        std::copy(features[i].begin(), features[i].end(), (*out)[i].histogram);
    return out;
}

struct Neighbour {
    int index = -1;
    float first = 0, second = 0;  // squared descriptor distances to the nearest and second nearest
};

// The k (1 or 2) nearest descriptors of the queries; only of those flagged in `wanted` when it
// is not empty (the others stay index -1).
std::vector<Neighbour> nearest(const std::vector<Fpfh>& queries, const pcl::KdTreeFLANN<pcl::FPFHSignature33>& tree,
                               int k, const std::vector<std::uint8_t>& wanted = {}) {
    std::vector<Neighbour> result(queries.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, queries.size(), 256), [&](const auto& range) {
        std::vector<int> indices(static_cast<std::size_t>(k));
        std::vector<float> squared(static_cast<std::size_t>(k));
        pcl::FPFHSignature33 q;
        for (std::size_t i = range.begin(); i < range.end(); ++i) {
            if (!wanted.empty() && !wanted[i]) continue;
            std::copy(queries[i].begin(), queries[i].end(), q.histogram);
            const int found = tree.nearestKSearch(q, k, indices, squared);
            if (found >= 1) result[i] = {indices[0], squared[0], found >= 2 ? squared[1] : std::numeric_limits<float>::max()};
        }
    });
    return result;
}

}  // namespace

Correspondences matchFeatures(const PointCloud& source, const std::vector<Fpfh>& source_features, const PointCloud& target,
                              const std::vector<Fpfh>& target_features, const MatchParams& params, MatchStats* stats) {
    if (source.size() != source_features.size() || target.size() != target_features.size())
        throw ParameterError("matching: one descriptor per point is needed");
    if (!(params.ratio > 0.0f && params.ratio <= 1.0f)) throw ParameterError("matching: the ratio must be in (0, 1]");
    if (!(params.search_epsilon >= 0.0f)) throw ParameterError("matching: the search epsilon must be >= 0");
    MatchStats local;
    MatchStats& s = stats ? *stats : local;
    s = {};
    Correspondences result;
    if (source.empty() || target.empty()) return result;

    pcl::KdTreeFLANN<pcl::FPFHSignature33> target_tree, source_tree;
    target_tree.setEpsilon(params.search_epsilon);
    source_tree.setEpsilon(params.search_epsilon);
    // The source tree (for the mutual check) is built while the forward search runs.
    std::vector<Neighbour> forward;
    tbb::parallel_invoke(
        [&] {
            target_tree.setInputCloud(toPcl(target_features));
            // The second nearest only serves the ratio test; a 2-nearest search prunes less than a 1-nearest.
            forward = nearest(source_features, target_tree, params.ratio < 1.0f ? 2 : 1);
        },
        [&] {
            if (params.mutual) source_tree.setInputCloud(toPcl(source_features));
        });
    std::vector<Neighbour> backward;
    if (params.mutual) {
        // The mutual check reads the backward match only of targets that some source point chose:
        // search from those alone (on the synthetic room, about half of the targets).
        std::vector<std::uint8_t> chosen(target.size(), 0);
        for (const Neighbour& n : forward)
            if (n.index >= 0) chosen[static_cast<std::size_t>(n.index)] = 1;
        backward = nearest(target_features, source_tree, 1, chosen);
    }
    struct Pair {
        std::uint32_t source, target;
        float distance;
    };
    std::vector<Pair> pairs, one_way;
    s.candidates = source.size();
    const float ratio2 = params.ratio * params.ratio;
    for (std::size_t i = 0; i < forward.size(); ++i) {
        const Neighbour& n = forward[i];
        if (n.index < 0) continue;
        if (params.ratio < 1.0f && !(n.first < ratio2 * n.second)) continue;
        ++s.after_ratio;
        const Pair pair{static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(n.index), n.first};
        if (params.mutual && backward[static_cast<std::size_t>(n.index)].index != static_cast<int>(i)) {
            one_way.push_back(pair);
            continue;
        }
        ++s.after_mutual;
        pairs.push_back(pair);
    }
    if (params.mutual && pairs.size() < params.min_mutual_matches && !one_way.empty()) {
        s.mutual_fallback = true;
        pairs.insert(pairs.end(), one_way.begin(), one_way.end());
    }
    if (params.tuple_test && pairs.size() >= 3) {
        // Keep the pairs that appear in random triples whose edge lengths agree within tuple_scale.
        Random random(params.seed);
        std::vector<std::uint8_t> accepted(pairs.size(), 0);
        const std::size_t trials = 100 * pairs.size();
        for (std::size_t t = 0; t < trials; ++t) {
            const std::size_t a = random.below(pairs.size()), b = random.below(pairs.size()), c = random.below(pairs.size());
            if (a == b || b == c || a == c) continue;
            bool ok = true;
            const std::size_t ids[3] = {a, b, c};
            for (int e = 0; e < 3 && ok; ++e) {
                const Pair& p = pairs[ids[e]];
                const Pair& q = pairs[ids[(e + 1) % 3]];
                const float ds = (source.position(p.source) - source.position(q.source)).norm();
                const float dt = (target.position(p.target) - target.position(q.target)).norm();
                ok = ds * params.tuple_scale < dt && dt < ds / params.tuple_scale;
            }
            if (ok) accepted[a] = accepted[b] = accepted[c] = 1;
        }
        std::vector<Pair> kept;
        for (std::size_t i = 0; i < pairs.size(); ++i)
            if (accepted[i]) kept.push_back(pairs[i]);
        pairs.swap(kept);
    }
    s.after_tuple = pairs.size();
    if (pairs.size() > params.max_correspondences) {
        std::nth_element(pairs.begin(), pairs.begin() + static_cast<std::ptrdiff_t>(params.max_correspondences), pairs.end(),
                         [](const Pair& a, const Pair& b) { return a.distance < b.distance; });
        pairs.resize(params.max_correspondences);
    }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.source < b.source; });
    s.kept = pairs.size();
    result.source.resize(3, static_cast<Eigen::Index>(pairs.size()));
    result.target.resize(3, static_cast<Eigen::Index>(pairs.size()));
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        result.source.col(static_cast<Eigen::Index>(i)) = source.position(pairs[i].source).cast<double>();
        result.target.col(static_cast<Eigen::Index>(i)) = target.position(pairs[i].target).cast<double>();
    }
    return result;
}

}  // namespace mrc::registration
