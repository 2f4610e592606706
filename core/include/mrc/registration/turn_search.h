// Would a turned placement fit better? A room is close to a box, and a box looks much the same
// turned by any of its symmetries: a half turn about a wall's normal, a quarter turn where two
// walls are alike, a half turn about the diagonal between two alike walls (which lays the floor
// on a wall). Features that see walls, floor and ceiling alike can elect such a turned clique:
// the bench's office, seed 3, came back 179.8° off with 39 % fitness, called valid, while the true
// pose fits 71 %. No shift shows it (pose_constraint.h), so the verdict also tries the turns.
//
// The turns are the 23 rotations of a cube, about the target's own axes (its two most common
// surface directions: walls and floor for a room) through the middle of its extent, applied to
// the result's placement; each also moved so that the turned source's middle meets the target's,
// and so that its profiles along the axes meet the target's. Each is scored cheaply, by the share of source samples near the target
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
    // Turns that score nearly as well as the result are handed back too, for the caller's doubt
    // check: a share up to this much below the result's.
    double doubt_share_margin = 0.05;
    int max_candidates = 2;              // the best-scoring ones, refined by the caller
    // Of those that only come near the result's share (for the doubt check), the best this many:
    // each costs a fine stage (75 ms on the bench's 10 x 8 m room).
    int max_doubt_candidates = 1;
    // Two variants of one turn this close at the source's middle are one candidate (the caller's
    // fine stage brings both to one place); the pipeline sets its correspondence distance.
    double same_placement_m = 0.0;
    int max_rounds = 3;                  // after a turn is taken the caller searches again from it
    // The caller takes a refined turn when its fitness beats the result's by this much (a share):
    // alike placements of a symmetric object stay as they were.
    double min_fitness_gain = 0.1;
    // Once a turn was taken, the registration's own placement is left behind, and of the turned
    // placements the best-fitting is kept: a later round takes a turn that beats the current one by
    // this much. The hall, seed 1: the clique's placement fitted 35 %, a half turn 61 % (upside
    // down), and a second half turn from there the truth's 68 %.
    double min_fitness_gain_after_turn = 0.02;
    // The verdict is doubtful when a turned (or, by the shift search, moved) placement, refined,
    // fits within a margin of the result (or better, by less than a gain that would take it): the
    // object looks alike there, and the fit cannot tell which placement is right. The margin is
    // half the result's misfit (1 - fitness), kept between these: at a high fitness a few points
    // of misfit tell placements apart, at a low one they do not. Measured: a bare box room at its
    // pose 99.8 %, turned 99.0 % (alike); the bench's 10 x 8 m furnished room 98.8 % against 94.2 %
    // turned, and a box with a table 99.8 % against 94.3 % (not alike); the hall, seed 1, upside
    // down 61 % against the truth's 68 %.
    double doubt_fitness_margin = 0.05;
    double doubt_fitness_margin_min = 0.02;
    // How far a turn's profile alignment may move it along each axis (a partial scan's middle lies
    // up to half the unseen part of the room from the room's own).
    double max_profile_shift_m = 1.5;
};

struct TurnCandidate {
    Transform transform;                 // source to target: the result's placement, turned
    double angle_deg = 0;                // the turn
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // unit, target frame
    double share = 0;                    // share of the samples near the target
};

// The doubt margin for a result of `fitness` (see TurnSearchParams::doubt_fitness_margin).
inline double doubtMargin(double fitness, const TurnSearchParams& params) {
    const double half_misfit = 0.5 * (1.0 - fitness);
    return half_misfit < params.doubt_fitness_margin_min ? params.doubt_fitness_margin_min
           : half_misfit > params.doubt_fitness_margin   ? params.doubt_fitness_margin
                                                          : half_misfit;
}

struct TurnSearch {
    bool searched = false;               // false: too few points or no surfaces to find axes from
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // the target's axes (columns)
    Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();  // the turns' centre, target frame
    double result_share = 0;             // the result's own share, by the same measure
    double best_share = 0;               // the best turn's, candidate or not
    // Best first, at most max_candidates: those that beat the result's share by min_share_gain
    // (to be taken), or come within doubt_share_margin of it (to be doubted).
    std::vector<TurnCandidate> candidates;
};

// `source` in its own frame, placed by `source_to_target`; `target` in the target frame.
TurnSearch searchTurns(const PointCloud& source, const PointCloud& target, const Transform& source_to_target,
                       double inlier_distance_m, const TurnSearchParams& params = {});

}  // namespace mrc::registration
