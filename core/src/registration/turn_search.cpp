#include "mrc/registration/turn_search.h"

#include "mrc/ann/kdtree.h"
#include "mrc/registration/preprocess.h"
#include "mrc/util/error.h"

#include "occupancy.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace mrc::registration {

namespace {

// The target's two most common surface directions (each the normal with the most others within
// 10° of it, either sign; the second among those within 10° of square to the first) and their
// cross product. For a room: the floor's and the longest walls' normals.
bool targetAxes(const PointCloud& target, const TurnSearchParams& params, Eigen::Matrix3d& axes) {
    const ann::KdTree3 tree(target.positions);
    const std::size_t stride = std::max<std::size_t>(1, target.size() / std::max<std::size_t>(1, params.frame_samples));
    std::vector<Eigen::Vector3d> normals;
    std::vector<int> nn;
    std::vector<float> d2;
    for (std::size_t i = 0; i < target.size(); i += stride) {
        tree.knn(&target.positions[3 * i], params.normal_neighbours, nn, d2);
        const Eigen::Vector3d n = planeNormal(target, nn);
        if (n.squaredNorm() > 0.5) normals.push_back(n.normalized());
    }
    if (normals.size() < 30) return false;
    const double within = std::cos(10.0 * M_PI / 180.0), square = std::sin(10.0 * M_PI / 180.0);
    std::vector<std::size_t> support(normals.size());
    auto mostCommon = [&](const Eigen::Vector3d* orthogonal_to) -> const Eigen::Vector3d* {
        tbb::parallel_for(std::size_t(0), normals.size(), [&](std::size_t i) {
            support[i] = 0;
            if (orthogonal_to && std::abs(normals[i].dot(*orthogonal_to)) > square) return;
            for (const Eigen::Vector3d& m : normals) support[i] += std::abs(m.dot(normals[i])) >= within;
        });
        const auto best = std::max_element(support.begin(), support.end());
        return *best ? &normals[static_cast<std::size_t>(best - support.begin())] : nullptr;
    };
    // Each axis is then the mean direction of the normals within 10° of the one picked: a single
    // normal is a few degrees off, and a half turn about an axis 3° off moves a room's far wall
    // by 10 cm.
    const auto meanDirection = [&](const Eigen::Vector3d& picked) {
        Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
        for (const Eigen::Vector3d& m : normals)
            if (std::abs(m.dot(picked)) >= within) scatter += m * m.transpose();
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
        const Eigen::Vector3d d = solver.eigenvectors().col(2);
        return d.dot(picked) < 0 ? Eigen::Vector3d(-d) : d;
    };
    const Eigen::Vector3d a = meanDirection(*mostCommon(nullptr));
    const Eigen::Vector3d* second = mostCommon(&a);
    // A single plane: any direction square to it serves, the turns about it are tried all the same.
    Eigen::Vector3d b = a.unitOrthogonal();
    if (second) {
        const Eigen::Vector3d d = meanDirection(*second);
        b = (d - d.dot(a) * a).normalized();
    }
    axes.col(0) = a;
    axes.col(1) = b;
    axes.col(2) = a.cross(b);
    return true;
}

// The middle of the 2-98 % extent of `points` along each axis: the centre a room's symmetries
// turn about, whatever its furniture or the scan's density does to its centroid.
template <typename Position>
Eigen::Vector3d extentMiddle(std::size_t count, Position&& position, const Eigen::Matrix3d& axes) {
    Eigen::Vector3d middle;
    std::vector<double> along(count);
    for (int k = 0; k < 3; ++k) {
        for (std::size_t i = 0; i < count; ++i) along[i] = axes.col(k).dot(position(i));
        const auto lo = along.begin() + static_cast<std::ptrdiff_t>(along.size() * 2 / 100);
        const auto hi = along.begin() + static_cast<std::ptrdiff_t>(along.size() * 98 / 100);
        std::nth_element(along.begin(), lo, along.end());
        const double low = *lo;
        std::nth_element(along.begin(), hi, along.end());
        middle[k] = 0.5 * (low + *hi);
    }
    return axes * middle;
}

// Along each of the target's axes, the shift that lays the turned source's profile (how many of
// its points lie at each height, or at each distance along a wall's normal) best over the
// target's: a room's floor, ceiling and walls are the profiles' peaks, so a partial scan's walls
// meet the reconstruction's own, where the extents' middles differ by what the scan did not see
// (the hall, seed 3: 5.4 × 4.2 m seen of 7 × 5 m, and a turn about the scan's middle missing the
// right one by 0.23 m). Bins of one inlier distance; shifts up to max_shift_m.
class AxisProfiles {
public:
    AxisProfiles(const PointCloud& target, const Eigen::Matrix3d& axes, double bin_m, double max_shift_m, std::size_t samples)
        : axes_(axes), bin_m_(bin_m), max_shift_bins_(static_cast<int>(std::ceil(max_shift_m / bin_m))) {
        const std::size_t stride = std::max<std::size_t>(1, target.size() / std::max<std::size_t>(1, samples));
        for (int k = 0; k < 3; ++k) {
            std::vector<double> along;
            for (std::size_t i = 0; i < target.size(); i += stride) along.push_back(axes.col(k).dot(target.position(i).cast<double>()));
            const auto [lo, hi] = std::minmax_element(along.begin(), along.end());
            origin_[k] = *lo;
            target_[k] = histogram(along, origin_[k], static_cast<int>(std::ceil((*hi - *lo) / bin_m_)) + 1);
        }
    }
    Eigen::Vector3d bestShift(const std::vector<Eigen::Vector3f>& points) const {
        Eigen::Vector3d shift = Eigen::Vector3d::Zero();
        std::vector<double> along(points.size());
        for (int k = 0; k < 3; ++k) {
            for (std::size_t i = 0; i < points.size(); ++i) along[i] = axes_.col(k).dot(points[i].cast<double>());
            // The source's bins on the target's grid, from max_shift_bins_ below the target's start.
            const double start = origin_[k] - max_shift_bins_ * bin_m_;
            const int size = static_cast<int>(target_[k].size()) + 2 * max_shift_bins_;
            const std::vector<double> source = histogram(along, start, size);
            double best = -1.0;
            int best_shift = 0;
            for (int d = -max_shift_bins_; d <= max_shift_bins_; ++d) {  // source moved by d bins
                double score = 0.0;
                for (std::size_t b = 0; b < target_[k].size(); ++b) {
                    const int j = static_cast<int>(b) + max_shift_bins_ - d;
                    if (j >= 0 && j < size) score += std::min(target_[k][b], source[static_cast<std::size_t>(j)]);
                }
                if (score > best + 1e-12 || (std::abs(score - best) <= 1e-12 && std::abs(d) < std::abs(best_shift))) {
                    best = score;
                    best_shift = d;
                }
            }
            shift += axes_.col(k) * (best_shift * bin_m_);
        }
        return shift;
    }

private:
    // Shares per bin (summing to 1), so profiles of different sizes compare.
    std::vector<double> histogram(const std::vector<double>& along, double start, int bins) const {
        std::vector<double> h(static_cast<std::size_t>(std::max(1, bins)), 0.0);
        if (along.empty()) return h;
        const double w = 1.0 / static_cast<double>(along.size());
        for (double a : along) {
            const long b = std::lround((a - start) / bin_m_);
            if (b >= 0 && b < static_cast<long>(h.size())) h[static_cast<std::size_t>(b)] += w;
        }
        return h;
    }
    Eigen::Matrix3d axes_;
    double bin_m_;
    int max_shift_bins_;
    std::array<double, 3> origin_{};
    std::array<std::vector<double>, 3> target_;
};

// The 23 turns of a cube, as signed permutation matrices with determinant +1 (the identity left out).
std::vector<Eigen::Matrix3d> cubeTurns() {
    std::vector<Eigen::Matrix3d> turns;
    const int permutations[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (const auto& p : permutations)
        for (int signs = 0; signs < 8; ++signs) {
            Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
            for (int row = 0; row < 3; ++row) m(row, p[row]) = (signs >> row & 1) ? -1.0 : 1.0;
            if (m.determinant() > 0 && !m.isIdentity()) turns.push_back(m);
        }
    return turns;
}

}  // namespace

TurnSearch searchTurns(const PointCloud& source, const PointCloud& target, const Transform& source_to_target,
                       double inlier_distance_m, const TurnSearchParams& params) {
    if (!(inlier_distance_m > 0)) throw ParameterError("the turn search needs a positive inlier distance");
    TurnSearch out;
    if (!params.enabled || source.size() < 30 || target.size() < static_cast<std::size_t>(std::max(30, params.normal_neighbours)))
        return out;
    if (!targetAxes(target, params, out.axes)) return out;
    out.searched = true;
    out.centre_m = extentMiddle(target.size(), [&](std::size_t i) { return target.position(i).cast<double>(); }, out.axes);

    std::vector<Eigen::Vector3f> placed;
    const std::size_t stride = std::max<std::size_t>(1, source.size() / std::max<std::size_t>(1, params.samples));
    for (std::size_t i = 0; i < source.size(); i += stride)
        placed.push_back(source_to_target.apply(source.position(i).cast<double>()).cast<float>());
    // Cells of an inlier distance: "near" is within one to two of them.
    const Occupancy occupancy(target, inlier_distance_m);
    out.result_share = occupancy.share(placed, Eigen::Vector3f::Zero());

    // Each turn three times: about the target's middle (a room's own symmetry); moved so that the
    // turned source's middle meets the target's (a wrong placement that is turned and shifted at
    // once: the bench's lounge, seed 3, came back turned 120° about a body diagonal through a point
    // 5 m from the room's middle); and moved so that its profiles along the axes meet the target's
    // (AxisProfiles: a partial scan, whose middle is not the room's).
    const std::vector<Eigen::Matrix3d> turns = cubeTurns();
    const AxisProfiles profiles(target, out.axes, inlier_distance_m, params.max_profile_shift_m, 20000);
    std::vector<TurnCandidate> scored(3 * turns.size());
    tbb::parallel_for(std::size_t(0), scored.size(), [&](std::size_t job) {
        const Eigen::Matrix3d rotation = out.axes * turns[job / 3] * out.axes.transpose();
        Eigen::Vector3d offset = out.centre_m - rotation * out.centre_m;
        std::vector<Eigen::Vector3f> turned(placed.size());
        const auto turn = [&] {
            for (std::size_t i = 0; i < placed.size(); ++i) turned[i] = (rotation * placed[i].cast<double>() + offset).cast<float>();
        };
        turn();
        if (job % 3 == 1) {
            offset += out.centre_m - extentMiddle(turned.size(), [&](std::size_t i) { return turned[i].cast<double>(); }, out.axes);
            turn();
        } else if (job % 3 == 2) {
            offset += profiles.bestShift(turned);
            turn();
        }
        const Eigen::AngleAxisd angle_axis(rotation);
        TurnCandidate& c = scored[job];
        c.transform = Transform::fromQuaternionTranslation(Eigen::Quaterniond(rotation), offset) * source_to_target;
        c.angle_deg = angle_axis.angle() * 180.0 / M_PI;
        c.axis = angle_axis.axis();
        c.share = occupancy.share(turned, Eigen::Vector3f::Zero());
    });
    std::sort(scored.begin(), scored.end(), [](const TurnCandidate& a, const TurnCandidate& b) { return a.share > b.share; });
    out.best_share = scored.front().share;
    // One turn reached by two of its variants a little apart is one candidate: the fine stage
    // would bring both to the same place (within same_placement_m at the source's middle).
    Eigen::Vector3d middle = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3f& p : placed) middle += p.cast<double>();
    middle /= static_cast<double>(placed.size());
    const Eigen::Vector3d source_middle = source_to_target.inverse().apply(middle);
    const double same_m = std::max(params.same_placement_m, 2.0 * inlier_distance_m);
    int doubt_only = 0;  // candidates that do not beat the result's share, only come near it
    for (const TurnCandidate& c : scored) {
        if (static_cast<int>(out.candidates.size()) >= params.max_candidates || c.share < out.result_share - params.doubt_share_margin) break;
        if (c.share < out.result_share + params.min_share_gain && doubt_only >= params.max_doubt_candidates) break;
        const bool repeated = std::any_of(out.candidates.begin(), out.candidates.end(), [&](const TurnCandidate& o) {
            return o.transform.rotationErrorDegrees(c.transform) < 1.0 &&
                   (o.transform.apply(source_middle) - c.transform.apply(source_middle)).norm() < same_m;
        });
        if (repeated) continue;
        out.candidates.push_back(c);
        doubt_only += c.share < out.result_share + params.min_share_gain ? 1 : 0;
    }
    return out;
}

}  // namespace mrc::registration
