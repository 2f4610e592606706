#include "mrc/registration/max_clique.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <bit>
#include <chrono>

namespace mrc::registration {

CompatibilityGraph::CompatibilityGraph(std::size_t vertices)
    : n_(vertices), words_((vertices + 63) / 64), bits_(vertices * ((vertices + 63) / 64), 0) {}

void CompatibilityGraph::connect(std::size_t a, std::size_t b) {
    if (a == b) return;
    row(a)[b >> 6] |= std::uint64_t(1) << (b & 63);
    row(b)[a >> 6] |= std::uint64_t(1) << (a & 63);
}

namespace {

// In-place transpose of a 64x64 bit matrix, bit c of word r being element (r, c).
void transpose64(std::uint64_t a[64]) {
    std::uint64_t mask = 0x00000000FFFFFFFFull;
    for (int j = 32; j != 0; j >>= 1, mask ^= mask << j)
        for (int k = 0; k < 64; k = ((k | j) + 1) & ~j) {
            const std::uint64_t t = ((a[k] >> j) ^ a[k | j]) & mask;
            a[k] ^= t << j;
            a[k | j] ^= t;
        }
}

}  // namespace

void CompatibilityGraph::mirrorUpperTriangle() {
    const std::size_t blocks = words_;
    std::uint64_t block[64];
    for (std::size_t bi = 0; bi < blocks; ++bi)
        for (std::size_t bj = bi; bj < blocks; ++bj) {
            // Block (bi, bj): rows 64 bi .. , columns 64 bj ..; its transpose goes to block (bj, bi).
            for (std::size_t r = 0; r < 64; ++r) {
                const std::size_t row_index = bi * 64 + r;
                block[r] = row_index < n_ ? row(row_index)[bj] : 0;
            }
            transpose64(block);
            for (std::size_t r = 0; r < 64; ++r) {
                const std::size_t row_index = bj * 64 + r;
                if (row_index < n_) row(row_index)[bi] |= block[r];
            }
        }
}

std::size_t CompatibilityGraph::degree(std::size_t a) const {
    std::size_t d = 0;
    const std::uint64_t* r = row(a);
    for (std::size_t w = 0; w < words_; ++w) d += static_cast<std::size_t>(std::popcount(r[w]));
    return d;
}

std::size_t CompatibilityGraph::edgeCount() const {
    std::size_t total = 0;
    for (std::size_t a = 0; a < n_; ++a) total += degree(a);
    return total / 2;
}

CompatibilityGraph lengthConsistencyGraph(const Correspondences& c, double scale, double max_difference_m) {
    const std::size_t n = c.size();
    // Rows are filled 64 columns at a time from structure-of-arrays floats, so the distance
    // tests vectorise; each thread writes only its own rows, and only columns after the row (the
    // upper triangle), which mirrorUpperTriangle then completes.
    CompatibilityGraph graph(n);
    std::vector<float> soa(6 * n);
    for (std::size_t j = 0; j < n; ++j)
        for (int k = 0; k < 3; ++k) {
            soa[k * n + j] = static_cast<float>(scale * c.source(k, static_cast<Eigen::Index>(j)));
            soa[(3 + k) * n + j] = static_cast<float>(c.target(k, static_cast<Eigen::Index>(j)));
        }
    const float bound = static_cast<float>(max_difference_m);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 64), [&](const auto& range) {
        for (std::size_t i = range.begin(); i < range.end(); ++i) {
            std::uint64_t* row = graph.row(i);
            const float ax = soa[i], ay = soa[n + i], az = soa[2 * n + i];
            const float bx = soa[3 * n + i], by = soa[4 * n + i], bz = soa[5 * n + i];
            for (std::size_t block = i / 64 * 64; block < n; block += 64) {
                const std::size_t end = std::min(n, block + 64);
                std::uint8_t ok[64] = {0};
                for (std::size_t j = block; j < end; ++j) {
                    const float sx = ax - soa[j], sy = ay - soa[n + j], sz = az - soa[2 * n + j];
                    const float tx = bx - soa[3 * n + j], ty = by - soa[4 * n + j], tz = bz - soa[5 * n + j];
                    const float ds = std::sqrt(sx * sx + sy * sy + sz * sz), dt = std::sqrt(tx * tx + ty * ty + tz * tz);
                    ok[j - block] = std::abs(ds - dt) <= bound;
                }
                std::uint64_t bits = 0;
                for (std::size_t k = 0; k < end - block; ++k) bits |= std::uint64_t(ok[k]) << k;
                row[block >> 6] = bits;
            }
            row[i >> 6] &= ~((std::uint64_t(2) << (i & 63)) - 1);  // keep columns after i only
        }
    });
    graph.mirrorUpperTriangle();
    return graph;
}

namespace {

using Clock = std::chrono::steady_clock;

class Search {
public:
    Search(const CompatibilityGraph& g, Clock::time_point deadline) : g_(g), deadline_(deadline) {}

    // Core numbers and a degeneracy order (vertices removed lowest degree first), by Batagelj and
    // Zaversnik's O(edges) bin sort: four arrays of n, no lists per degree. (Degree buckets of
    // pushed entries, as before, wrote millions of stale entries on 5 000 correspondences, and on
    // a first call their fresh memory cost 35 ms of page faults.)
    void cores(std::vector<std::size_t>& core, std::vector<std::uint32_t>& order) const {
        const std::size_t n = g_.size();
        std::vector<std::uint32_t> degree(n), position(n), bin_start;
        std::uint32_t max_degree = 0;
        for (std::size_t v = 0; v < n; ++v) max_degree = std::max(max_degree, degree[v] = static_cast<std::uint32_t>(g_.degree(v)));
        bin_start.assign(max_degree + 2, 0);
        for (std::size_t v = 0; v < n; ++v) ++bin_start[degree[v] + 1];
        for (std::size_t d = 1; d < bin_start.size(); ++d) bin_start[d] += bin_start[d - 1];
        order.assign(n, 0);  // vertices sorted by current degree
        {
            std::vector<std::uint32_t> fill(bin_start.begin(), bin_start.end() - 1);
            for (std::size_t v = 0; v < n; ++v) {
                position[v] = fill[degree[v]]++;
                order[position[v]] = static_cast<std::uint32_t>(v);
            }
        }
        core.assign(n, 0);
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint32_t v = order[i];  // the lowest current degree left
            core[v] = degree[v];
            const std::uint64_t* r = g_.row(v);
            for (std::size_t w = 0; w < g_.words(); ++w)
                for (std::uint64_t bits = r[w]; bits; bits &= bits - 1) {
                    const std::uint32_t u = static_cast<std::uint32_t>(w * 64 + static_cast<std::size_t>(std::countr_zero(bits)));
                    if (degree[u] <= degree[v]) continue;  // removed already, or not above v's degree
                    // Move u to the front of its degree's bin, then shrink that bin by one.
                    const std::uint32_t du = degree[u], front = bin_start[du], first = order[front];
                    if (first != u) {
                        std::swap(order[front], order[position[u]]);
                        position[first] = position[u];
                        position[u] = front;
                    }
                    ++bin_start[du];
                    --degree[u];
                }
        }
    }

    // Branch and bound over candidate set P (a bitset), growing clique C.
    void expand(std::vector<std::uint32_t>& clique, std::vector<std::uint64_t> candidates) {
        if (timedOut()) return;
        // Greedy colouring of the candidates gives, per vertex, a bound on the clique size it can reach.
        std::vector<std::uint32_t> order;
        std::vector<std::uint32_t> colour;
        colourSort(candidates, order, colour);
        for (std::size_t k = order.size(); k-- > 0;) {
            if (clique.size() + colour[k] <= best_.size()) return;
            const std::uint32_t v = order[k];
            clique.push_back(v);
            std::vector<std::uint64_t> next(g_.words());
            bool any = false;
            const std::uint64_t* r = g_.row(v);
            for (std::size_t w = 0; w < g_.words(); ++w) any |= (next[w] = candidates[w] & r[w]) != 0;
            if (!any) {
                if (clique.size() > best_.size()) best_ = clique;
            } else {
                expand(clique, std::move(next));
            }
            clique.pop_back();
            candidates[v >> 6] &= ~(std::uint64_t(1) << (v & 63));
            if (timedOut()) return;
        }
    }

    bool timedOut() {
        if ((++steps_ & 255) == 0 && Clock::now() > deadline_) timed_out_ = true;
        return timed_out_;
    }

    std::vector<std::uint32_t> best_;
    bool timed_out_ = false;

private:
    void colourSort(const std::vector<std::uint64_t>& candidates, std::vector<std::uint32_t>& order,
                    std::vector<std::uint32_t>& colour) const {
        std::vector<std::uint64_t> uncoloured = candidates;
        std::uint32_t c = 0;
        bool remaining = true;
        while (remaining) {
            ++c;
            std::vector<std::uint64_t> available = uncoloured;
            remaining = false;
            for (std::size_t w = 0; w < g_.words(); ++w) {
                while (available[w]) {
                    const int bit = std::countr_zero(available[w]);
                    const std::size_t v = w * 64 + static_cast<std::size_t>(bit);
                    available[w] &= ~(std::uint64_t(1) << bit);
                    uncoloured[w] &= ~(std::uint64_t(1) << bit);
                    const std::uint64_t* r = g_.row(v);
                    for (std::size_t x = w; x < g_.words(); ++x) available[x] &= ~r[x];
                    order.push_back(static_cast<std::uint32_t>(v));
                    colour.push_back(c);
                }
            }
            for (std::uint64_t word : uncoloured) remaining |= word != 0;
        }
    }

    const CompatibilityGraph& g_;
    Clock::time_point deadline_;
    std::size_t steps_ = 0;
};

}  // namespace

namespace {

// The graph with vertex v renamed to rank[v]. The search colours candidates greedily in index
// order, and that colouring bounds the clique it can still find: numbering the vertices of the
// highest cores first (BBMC's initial order) makes the bound far tighter than the input's order.
CompatibilityGraph renumbered(const CompatibilityGraph& graph, const std::vector<std::uint32_t>& rank) {
    CompatibilityGraph out(graph.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, graph.size(), 64), [&](const auto& range) {
        for (std::size_t v = range.begin(); v < range.end(); ++v) {
            std::uint64_t* to = out.row(rank[v]);
            const std::uint64_t* from = graph.row(v);
            for (std::size_t w = 0; w < graph.words(); ++w)
                for (std::uint64_t bits = from[w]; bits; bits &= bits - 1) {
                    const std::uint32_t u = rank[w * 64 + static_cast<std::size_t>(std::countr_zero(bits))];
                    to[u >> 6] |= std::uint64_t(1) << (u & 63);
                }
        }
    });
    return out;
}

}  // namespace

CliqueResult maxClique(const CompatibilityGraph& input, double time_budget_s) {
    CliqueResult result;
    const std::size_t n = input.size();
    if (n == 0) return result;
    const auto deadline = Clock::now() + std::chrono::microseconds(static_cast<long>(time_budget_s * 1e6));
    std::vector<std::size_t> input_core;
    std::vector<std::uint32_t> order;  // degeneracy order: lowest core removed first
    Search(input, deadline).cores(input_core, order);
    result.max_core = *std::max_element(input_core.begin(), input_core.end());

    // From here on vertex x is the input's vertex order[n - 1 - x]: the last removed (highest
    // core) is 0, and a vertex's later neighbours in the degeneracy order have smaller numbers.
    std::vector<std::uint32_t> rank(n);
    for (std::size_t i = 0; i < n; ++i) rank[order[i]] = static_cast<std::uint32_t>(n - 1 - i);
    const CompatibilityGraph graph = renumbered(input, rank);
    std::vector<std::size_t> core(n);
    for (std::size_t v = 0; v < n; ++v) core[rank[v]] = input_core[v];
    Search search(graph, deadline);
    auto finish = [&](bool exact) {
        for (std::uint32_t x : search.best_) result.vertices.push_back(order[n - 1 - x]);
        std::sort(result.vertices.begin(), result.vertices.end());
        result.exact = exact;
        return result;
    };

    // Greedy start: from each of the highest-core vertices, add neighbours by decreasing core
    // (increasing number). The candidates (common neighbours so far) are kept as a bitset.
    std::vector<std::uint64_t> candidates(graph.words());
    for (std::uint32_t v = 0; v < std::min<std::size_t>(n, 16); ++v) {
        if (core[v] + 1 <= search.best_.size()) break;
        std::vector<std::uint32_t> clique = {v};
        std::copy(graph.row(v), graph.row(v) + graph.words(), candidates.begin());
        for (std::uint32_t u = 0; u < n; ++u) {
            if (!((candidates[u >> 6] >> (u & 63)) & 1)) continue;
            clique.push_back(u);
            const std::uint64_t* r = graph.row(u);
            for (std::size_t w = 0; w < graph.words(); ++w) candidates[w] &= r[w];
        }
        if (clique.size() > search.best_.size()) search.best_ = clique;
    }
    // A clique as large as the degeneracy bound (max core + 1) is maximum: no search needed.
    if (search.best_.size() >= result.max_core + 1) return finish(true);

    // Exact search: each vertex with its neighbours that come later in the degeneracy order (here:
    // smaller numbers; each clique is found from its earliest vertex), skipping cores that
    // cannot beat the best.
    for (std::uint32_t v = 0; v < n && !search.timed_out_; ++v) {
        if (core[v] + 1 <= search.best_.size()) continue;
        std::fill(candidates.begin(), candidates.end(), 0);
        const std::uint64_t* r = graph.row(v);
        bool any = false;
        for (std::size_t w = 0; w <= (v >> 6); ++w) {
            std::uint64_t bits = r[w];
            if (w == (v >> 6)) bits &= (std::uint64_t(1) << (v & 63)) - 1;  // numbers below v only
            for (; bits; bits &= bits - 1) {
                const std::size_t u = w * 64 + static_cast<std::size_t>(std::countr_zero(bits));
                if (core[u] + 1 > search.best_.size()) {
                    candidates[w] |= std::uint64_t(1) << (u & 63);
                    any = true;
                }
            }
        }
        std::vector<std::uint32_t> clique = {v};
        if (!any) {
            if (search.best_.empty()) search.best_ = clique;
            continue;
        }
        search.expand(clique, candidates);
    }
    return finish(!search.timed_out_);
}

}  // namespace mrc::registration
