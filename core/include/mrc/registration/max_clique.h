// Maximum clique of a compatibility graph (TEASER++'s inlier selection): bitset adjacency, so
// 10 000 correspondences take 12.5 MB instead of TEASER's O(N²) edge lists; k-core pruning; an
// exact branch and bound with colouring bounds under a time budget, starting from a greedy
// heuristic so a time-out still returns a large clique.
#pragma once

#include "mrc/registration/estimates.h"

#include <cstdint>
#include <vector>

namespace mrc::registration {

class CompatibilityGraph {
public:
    explicit CompatibilityGraph(std::size_t vertices);
    void connect(std::size_t a, std::size_t b);
    bool connected(std::size_t a, std::size_t b) const { return (row(a)[b >> 6] >> (b & 63)) & 1; }
    std::size_t size() const { return n_; }
    std::size_t words() const { return words_; }
    const std::uint64_t* row(std::size_t a) const { return bits_.data() + a * words_; }
    std::uint64_t* row(std::size_t a) { return bits_.data() + a * words_; }
    std::size_t degree(std::size_t a) const;
    // Completes a graph whose edges were written only as row a, column b > a (so rows can be
    // filled in parallel without sharing words): copies them to row b, column a by 64x64 bit-block
    // transposes.
    void mirrorUpperTriangle();
    std::size_t edgeCount() const;

private:
    std::size_t n_, words_;
    std::vector<std::uint64_t> bits_;
};

struct CliqueResult {
    std::vector<std::uint32_t> vertices;  // sorted
    bool exact = false;                   // false when the time budget ran out first
    std::size_t max_core = 0;             // the graph's degeneracy (an upper bound is max_core + 1)
};

// Matches i and j are consistent when the lengths |s_i - s_j| (times `scale`) and |t_i - t_j|
// differ by at most `max_difference_m`: the pairwise-invariant test of TEASER++ and TurboReg.
CompatibilityGraph lengthConsistencyGraph(const Correspondences& correspondences, double scale, double max_difference_m);

CliqueResult maxClique(const CompatibilityGraph& graph, double time_budget_s = 0.2);

}  // namespace mrc::registration
