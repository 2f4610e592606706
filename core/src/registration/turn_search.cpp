#include "mrc/registration/turn_search.h"

#include "mrc/ann/kdtree.h"
#include "mrc/registration/preprocess.h"
#include "mrc/util/error.h"

#include "occupancy.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <tbb/parallel_for.h>

#include <algorithm>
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

    // Each turn twice: about the target's middle (a room's own symmetry), and then moved so that
    // the turned source's middle meets the target's (a wrong placement that is turned and shifted
    // at once: the bench's lounge, seed 3, came back turned 120° about a body diagonal through a
    // point 5 m from the room's middle).
    const std::vector<Eigen::Matrix3d> turns = cubeTurns();
    std::vector<TurnCandidate> scored(2 * turns.size());
    tbb::parallel_for(std::size_t(0), scored.size(), [&](std::size_t job) {
        const Eigen::Matrix3d rotation = out.axes * turns[job / 2] * out.axes.transpose();
        Eigen::Vector3d offset = out.centre_m - rotation * out.centre_m;
        std::vector<Eigen::Vector3f> turned(placed.size());
        const auto turn = [&] {
            for (std::size_t i = 0; i < placed.size(); ++i) turned[i] = (rotation * placed[i].cast<double>() + offset).cast<float>();
        };
        turn();
        if (job % 2) {
            offset += out.centre_m - extentMiddle(turned.size(), [&](std::size_t i) { return turned[i].cast<double>(); }, out.axes);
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
    for (const TurnCandidate& c : scored) {
        if (static_cast<int>(out.candidates.size()) >= params.max_candidates || c.share < out.result_share + params.min_share_gain) break;
        out.candidates.push_back(c);
    }
    return out;
}

}  // namespace mrc::registration
