// Camera trajectories and their alignment, as the evaluation protocol of the paper (and evo) does
// it: associate poses by timestamp, fit a Sim(3) (Umeyama) of the estimate onto the reference to
// recover the unknown scale of a monocular or SfM trajectory, and report the absolute pose error.
#pragma once

#include "mrc/model/transform.h"

#include <string>
#include <utility>
#include <vector>

namespace mrc::eval {

struct StampedPose {
    double time_s = 0.0;
    Pose pose;  // camera to world
};
using Trajectory = std::vector<StampedPose>;

// TUM RGB-D format: "timestamp tx ty tz qx qy qz qw" a line, '#' comments. Throws FileError
// naming the line for anything else (a zero quaternion included).
Trajectory readTumTrajectory(const std::string& path);

// Pairs (reference index, estimate index): for each pose of the shorter trajectory the nearest
// stamp of the other, kept when within `max_difference_s` (evo's rule).
std::vector<std::pair<std::size_t, std::size_t>> associate(const Trajectory& reference, const Trajectory& estimate,
                                                           double max_difference_s = 0.01);

struct TrajectoryAlignment {
    Transform estimate_to_reference;  // Sim(3) (or SE(3) without scale)
    std::size_t pairs = 0;
    double ape_rmse_m = 0.0;          // RMS distance of aligned camera centres
    double ape_max_m = 0.0;
};

// Throws ParameterError with fewer than 3 associated pairs.
TrajectoryAlignment alignTrajectories(const Trajectory& reference, const Trajectory& estimate, bool with_scale = true,
                                      double max_difference_s = 0.01);

// Errors of one estimated pose against the true one: camera-centre distance and the angle of the
// relative rotation.
struct PoseError {
    double translation_m = 0.0;
    double rotation_deg = 0.0;
};
PoseError poseError(const Pose& estimate, const Pose& truth);

}  // namespace mrc::eval
