// Would a turned placement fit better? A room is close to a box, and a box looks much the same
// turned by any of its symmetries: a half turn about a wall's normal, a quarter turn where two
// walls are alike, a half turn about the diagonal between two alike walls (which lays the floor
// on a wall). Features that see walls, floor and ceiling alike can elect such a turned clique:
// the bench's office, seed 3, came back 179.8° off with 39 % fitness, called valid, while the true
// pose fits 71 %. No shift shows it (pose_constraint.h), so the verdict also tries the turns.
//
// The turns are the 23 rotations of a cube, about the target's own axes (its two most common
// surface directions: walls and floor for a room) through the middle of its extent, applied to
// the result's placement; each also moved so that the turned source's middle meets the target's. Each is scored cheaply, by the share of source samples near the target
// (an occupancy lookup); those that beat the result clearly are handed back for the caller to
// refine and judge by its own fitness.
#pragma once

#include "mrc/model/point_cloud.h"
#include "mrc/model/transform.h"

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace mrc::registration {

struct TurnSearchParams {
    bool enabled = true;
    std::size_t samples = 2000;          // source points scored per turn, evenly spread
    std::size_t frame_samples = 1500;    // target points whose normals find its axes
    int normal_neighbours = 12;
    // A turn is a candidate when it puts a larger share of the source near the target than the
    // result does, by at least this much (near: within one to two inlier distances, loose enough
    // for a turn centre a few centimetres off the room's). Small, because the caller's refined
    // fitness decides: a box room with one table, turned onto its wall, scores 0.948 against the
    // truth's 1.0, yet refines to 0.81 against 0.99. Measured on the office, seed 3: the result
    // 0.43, the turn that undoes its error 0.84, the other 22 turns 0.00-0.61.
    double min_share_gain = 0.02;
    int max_candidates = 2;              // the best-scoring ones, refined by the caller
    int max_rounds = 3;                  // after a turn is taken the caller searches again from it
    // The caller takes a refined turn when its fitness beats the result's by this much (a share):
    // alike placements of a symmetric object stay as they were.
    double min_fitness_gain = 0.1;
};

struct TurnCandidate {
    Transform transform;                 // source to target: the result's placement, turned
    double angle_deg = 0;                // the turn
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // unit, target frame
    double share = 0;                    // share of the samples near the target
};

struct TurnSearch {
    bool searched = false;               // false: too few points or no surfaces to find axes from
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // the target's axes (columns)
    Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();  // the turns' centre, target frame
    double result_share = 0;             // the result's own share, by the same measure
    double best_share = 0;               // the best turn's, candidate or not
    std::vector<TurnCandidate> candidates;  // best first, at most max_candidates
};

// `source` in its own frame, placed by `source_to_target`; `target` in the target frame.
TurnSearch searchTurns(const PointCloud& source, const PointCloud& target, const Transform& source_to_target,
                       double inlier_distance_m, const TurnSearchParams& params = {});

}  // namespace mrc::registration
