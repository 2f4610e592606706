#include "mrc/registration/pose_constraint.h"

#include "occupancy.h"

#include "mrc/ann/kdtree.h"
#include "mrc/registration/preprocess.h"
#include "mrc/util/error.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>

namespace mrc::registration {

namespace {

struct Sums {
    Eigen::Matrix3d all = Eigen::Matrix3d::Zero(), in = Eigen::Matrix3d::Zero();
    std::size_t with_normal = 0, inliers = 0;
    Sums& operator+=(const Sums& o) {
        all += o.all;
        in += o.in;
        with_normal += o.with_normal;
        inliers += o.inliers;
        return *this;
    }
};

Message direction(const Eigen::Vector3d& d) {
    // Name it by its axis when it is within 18° of one ("the x axis"), else by its components.
    const Eigen::Vector3d a = d.cwiseAbs();
    int axis = 0;
    a.maxCoeff(&axis);
    if (a[axis] > 0.95) return sentence("Verdict", "the %1 axis").with(std::string(1, "xyz"[axis]));
    return sentence("Verdict", "(%1, %2, %3)").with(number(d.x(), 2), number(d.y(), 2), number(d.z(), 2));
}

// The best shift along each of `directions`, in steps of about a cell.
struct ShiftSearch {
    Eigen::Vector3d best_shift = Eigen::Vector3d::Zero();
    double best_share = 0, unshifted_share = 0;
};

ShiftSearch searchShifts(const std::vector<Eigen::Vector3f>& samples, const PointCloud& target, const Eigen::Matrix3d& directions,
                         double cell_m, double range_m) {
    const Occupancy occupancy(target, cell_m);
    // Steps of a cell (a peak of the profile is about two cells wide), at most 240 each way, over
    // no more than half the target's diagonal (an object 15 cm across needs no 1.5 m search).
    range_m = std::min(range_m, 0.5 * static_cast<double>(occupancy.bounds().diagonal().norm()));
    const int steps = std::clamp(static_cast<int>(std::ceil(range_m / cell_m)), 1, 240);
    const double step = range_m / steps;
    // Shares for every (direction, step), in parallel over the shifts.
    std::vector<double> shares(static_cast<std::size_t>(3 * (2 * steps + 1)));
    tbb::parallel_for(std::size_t(0), shares.size(), [&](std::size_t job) {
        const int axis = static_cast<int>(job / static_cast<std::size_t>(2 * steps + 1));
        const int k = static_cast<int>(job % static_cast<std::size_t>(2 * steps + 1)) - steps;
        shares[job] = occupancy.share(samples, (step * k * directions.col(axis)).cast<float>());
    });
    ShiftSearch out;
    out.unshifted_share = out.best_share = shares[static_cast<std::size_t>(steps)];
    for (int axis = 0; axis < 3; ++axis)
        for (int k = -steps; k <= steps; ++k) {
            // Shifts of up to two cells are the result's own basin.
            if (std::abs(k) <= 2) continue;
            const double share = shares[static_cast<std::size_t>(axis * (2 * steps + 1) + k + steps)];
            if (share > out.best_share) {
                out.best_share = share;
                out.best_shift = step * k * directions.col(axis);
            }
        }
    return out;
}

}  // namespace

PoseConstraint checkPoseConstraint(const PointCloud& source, const PointCloud& target, const Transform& source_to_target,
                                   double inlier_distance_m, const PoseConstraintParams& params) {
    if (params.normal_neighbours < 3) throw ParameterError("the pose constraint check needs at least 3 normal neighbours");
    if (!(inlier_distance_m > 0)) throw ParameterError("the pose constraint check needs a positive inlier distance");
    PoseConstraint out;
    const std::size_t n = source.size();
    if (n < static_cast<std::size_t>(params.normal_neighbours) || target.empty()) return out;

    // The sums are averages: a spatially even subsample (the fine clouds are in Morton order, so
    // every k-th point is spread over the whole cloud) gives them at a fraction of the cost.
    const std::size_t stride = std::max<std::size_t>(1, n / std::max<std::size_t>(1, params.samples));
    const ann::KdTree3 source_tree(source.positions);
    const ann::KdTree3 target_tree(target.positions);
    const Eigen::Matrix3d rotation = source_to_target.rotation().toRotationMatrix();
    const float limit2 = static_cast<float>(inlier_distance_m * inlier_distance_m);
    const float reach2 = static_cast<float>(limit2 * params.plane_reach * params.plane_reach);
    const int k = params.normal_neighbours;
    const Sums sums = tbb::parallel_deterministic_reduce(
        tbb::blocked_range<std::size_t>(0, (n + stride - 1) / stride, 256), Sums{},
        [&](const auto& range, Sums s) {
            std::vector<int> nn;
            std::vector<float> d2;
            for (std::size_t p = range.begin(); p < range.end(); ++p) {
                const std::size_t i = p * stride;
                source_tree.knn(&source.positions[3 * i], k, nn, d2);
                const Eigen::Vector3d normal = rotation * planeNormal(source, nn);
                if (normal.squaredNorm() < 0.5) continue;  // no plane there: it holds nothing
                const Eigen::Matrix3d outer = normal * normal.transpose();
                s.all += outer;
                ++s.with_normal;
                const Eigen::Vector3f q = source_to_target.apply(source.position(i).cast<double>()).cast<float>();
                target_tree.knn(q.data(), 1, nn, d2);
                // On the target: its nearest point within the inlier distance, or, within a few of
                // them, the point's own plane through it (a sparse scan, such as a LiDAR's rings
                // metres apart on a far floor, has surface between its points).
                if (nn.empty()) continue;
                const double off_plane = std::abs(normal.dot(q.cast<double>() - target.position(std::size_t(nn[0])).cast<double>()));
                if (d2[0] <= limit2 || (d2[0] <= reach2 && off_plane <= inlier_distance_m)) {
                    s.in += outer;
                    ++s.inliers;
                }
            }
            return s;
        },
        [](Sums a, const Sums& b) { return a += b; });
    // Fewer than a few dozen oriented points say nothing reliable about directions.
    if (sums.with_normal < 30 || sums.inliers == 0) return out;

    out.judged = true;
    const double count = static_cast<double>(sums.with_normal);
    const Eigen::Matrix3d all = sums.all / count, in = sums.in / count;
    out.inlier_share = static_cast<double>(sums.inliers) / count;

    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> held(in);
    out.held_share = std::max(0.0, held.eigenvalues()[0]);
    out.weakest_direction = held.eigenvectors().col(0);
    // Regularised, so a direction the source itself does not hold (a corridor's axis) reads as
    // "kept nothing of little" rather than dividing by zero; that case is the held share's to report.
    const double epsilon = 0.25 * params.min_held_share;
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix3d> kept(in, all + epsilon * Eigen::Matrix3d::Identity());
    out.kept_ratio = std::max(0.0, kept.eigenvalues()[0]) / out.inlier_share;
    out.kept_direction = kept.eigenvectors().col(0).normalized();

    // The shift search, along the principal directions of the inliers' constraint.
    std::vector<Eigen::Vector3f> samples;
    const std::size_t shift_stride = std::max<std::size_t>(1, n / std::max<std::size_t>(1, params.shift_samples));
    for (std::size_t i = 0; i < n; i += shift_stride)
        samples.push_back(source_to_target.apply(source.position(i).cast<double>()).cast<float>());
    // Cells of half the inlier distance: "near" is then within one half to one inlier distance.
    const ShiftSearch shifts = searchShifts(samples, target, held.eigenvectors(), 0.5 * inlier_distance_m, params.shift_search_m);
    out.unshifted_share = shifts.unshifted_share;
    out.shifted_share = shifts.best_share;
    out.best_shift_m = shifts.best_shift;

    if (shifts.best_share >= shifts.unshifted_share + params.min_shift_gain) {
        out.doubtful = true;
        const double distance = shifts.best_shift.norm();
        out.reason = sentence("Verdict",
                              "doubtful: moved %1 m along %2 it would lie on the target %3% instead of %4%: "
                              "the pose may have slid and stopped short")
                         .with(number(distance, 2), direction(shifts.best_shift / distance), percent(shifts.best_share),
                               percent(shifts.unshifted_share));
    } else if (out.held_share < params.min_held_share) {
        out.doubtful = true;
        const double offered = out.weakest_direction.dot(all * out.weakest_direction);
        if (offered < 2 * params.min_held_share) {
            out.reason = sentence("Verdict",
                                  "doubtful: the geometry barely holds the pose along %1 (%2% of the source faces that way): "
                                  "it may have slid along it (a corridor, a single wall, a floor)")
                             .with(direction(out.weakest_direction), percent(offered, 1));
        } else {
            out.reason = sentence("Verdict",
                                  "doubtful: the surfaces facing %1 lie off the target (%2% of the source faces that way, "
                                  "%3% of it on the target): the pose may have slid along them")
                             .with(direction(out.weakest_direction), percent(offered, 1), percent(out.held_share, 1));
        }
    } else if (out.kept_ratio < params.min_kept_ratio) {
        out.doubtful = true;
        out.reason = sentence("Verdict",
                              "doubtful: along %1 the inliers keep %2% of what the source's surfaces offer, while %3% of "
                              "the source lies on the target: the surfaces facing that way lie off it, as after a slide")
                         .with(direction(out.kept_direction), percent(out.kept_ratio * out.inlier_share), percent(out.inlier_share));
    }
    return out;
}

}  // namespace mrc::registration
