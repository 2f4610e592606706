// Does the part of the source that lies on the target pin the pose down? A fitness share cannot
// tell: a room that slid half a metre along its walls keeps its floor, ceiling and the walls
// parallel to the slide on the scan, so two thirds of it still "fit". What gives the slide away is
// that the surfaces which would stop it — the walls facing the slide — are exactly the ones that
// no longer lie on the target.
//
// For a translation t, a source point on the target with unit normal n holds the pose by n·t (the
// point-to-plane residual's derivative). Summed over the inliers, C_in = (1/N) Σ n nᵀ says how
// firmly each direction is held; over every source point, C_all = (1/N) Σ n nᵀ says how firmly it
// could be. Two readings of them:
//   - held share:  the smallest eigenvalue of C_in, the share of the source that faces the least
//     held direction and lies on the target. Near 0 the pose can slide that way (a corridor, or a
//     room whose facing walls are off the scan).
//   - kept ratio:  the smallest generalised eigenvalue of C_in v = r C_all v, the fraction of the
//     source's own constraint along v that the inliers keep, against the overall fitness. Much
//     below it, the surfaces facing v are the ones off the target: the signature of a slide.
// A slide can also stop where a moved wall meets another surface of the target (the sample room,
// slid 0.45 m until its wall met the front of its shelf): the facing surfaces are then partly "on"
// the target, and the two readings above soften. So the check also looks for a better place: the
// share of the source on the target for shifts along each principal direction of C_in (a 1-D
// profile from a voxel occupancy of the target, on a subsample). A shift that puts clearly more of
// the source on the target than the result does means the result is a local minimum.
// Translation only: rotations of a room are held by the same walls at a lever arm, and no
// rotation-only ambiguity (a round room, a sphere) is in the product's data.
#pragma once

#include "mrc/model/point_cloud.h"
#include "mrc/model/transform.h"
#include "mrc/util/message.h"

#include <Eigen/Core>

#include <string>

namespace mrc::registration {

struct PoseConstraintParams {
    // Normals from the k nearest source points (k-nearest rather than a radius, so that the check
    // works at any spacing: room scans, keypoint sets 0.3 m apart, LiDAR).
    int normal_neighbours = 12;
    // The constraint sums are taken on this many source points, evenly spread (their averages do
    // not need all of them: on the bench room's 14.5 k fine points all of them cost 75 ms).
    std::size_t samples = 2000;
    // Doubtful when fewer than this share of the source faces the least held direction and lies on
    // the target. Measured (docs/registration-result.md): correct results hold their weakest
    // direction with 0.06 (the small_gicp LiDAR pair) to 0.29 (closed rooms); a box room slid
    // 0.1-0.5 m 0.008-0.012; a 12 m corridor 0.0005.
    double min_held_share = 0.04;
    // Doubtful when the inliers keep less than this fraction of the source's own constraint along
    // some direction, relative to the inlier share. Correct results 0.63-0.97; slid box rooms
    // 0.05-0.1; the sample room slid onto its shelf 0.34 (which the shift search catches).
    double min_kept_ratio = 0.2;
    // The shift search: how far along each direction (m), on how many source points, and how much
    // larger a share of the source on the target a shift must give to make the result doubtful.
    double shift_search_m = 1.0;  // the paper's scale; auto scales it with the other lengths
    // A source point whose nearest target point is farther than the inlier distance, but within
    // this many of them, is on the target when its own plane passes within the inlier distance of
    // that point (sparse scans; see checkPoseConstraint).
    double plane_reach = 4.0;
    std::size_t shift_samples = 2000;
    double min_shift_gain = 0.1;
};

struct PoseConstraint {
    bool judged = false;                // false: too few points with normals to judge
    Eigen::Vector3d weakest_direction = Eigen::Vector3d::UnitX();  // unit, target frame: least held by the inliers
    double held_share = 0;              // smallest eigenvalue of C_in (see above)
    double kept_ratio = 0;              // smallest generalised eigenvalue, divided by the inlier share
    Eigen::Vector3d kept_direction = Eigen::Vector3d::UnitX();     // its direction, target frame
    double inlier_share = 0;            // share of source points within the inlier distance
    // The shift search's best shift (target frame, m; zero when the result is the best place) and
    // the share of the source near the target there and at the result, by the occupancy measure.
    Eigen::Vector3d best_shift_m = Eigen::Vector3d::Zero();
    double shifted_share = 0, unshifted_share = 0;
    // The pipeline's fine refinement from the best shift, when that lay far and nearly as well
    // (its fitness; -1 when not refined), and whether it became the result.
    double refined_shift_fitness = -1;
    bool shift_taken = false;
    bool doubtful = false;
    Message reason;                     // why, in a user's words, when doubtful
};

// `source` in its own frame, moved by `source_to_target`; `target` in the target frame. A source
// point is an inlier when its nearest target point lies within `inlier_distance_m`.
PoseConstraint checkPoseConstraint(const PointCloud& source, const PointCloud& target, const Transform& source_to_target,
                                   double inlier_distance_m, const PoseConstraintParams& params = {});

}  // namespace mrc::registration
