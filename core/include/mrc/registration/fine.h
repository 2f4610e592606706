// Fine registration from an initial pose: ICP (point-to-point, point-to-plane), GICP (Segal et al.
// 2009) and VGICP (Koide et al. 2021), one Levenberg-Marquardt loop on SE(3) with the residual
// and its information matrix chosen by the method. Multi-threaded; every iteration is recorded.
#pragma once

#include "mrc/model/point_cloud.h"
#include "mrc/registration/estimates.h"

#include <atomic>
#include <functional>

namespace mrc::registration {

enum class FineMethod { IcpPointToPoint, IcpPointToPlane, Gicp, Vgicp };
const char* toString(FineMethod method);
FineMethod fineMethodFromString(const std::string& name);  // "icp", "icp-plane", "gicp", "vgicp"

struct FineParams {
    FineMethod method = FineMethod::Vgicp;
    double max_correspondence_m = 0.2;   // paper: 0.2 m
    double voxel_resolution_m = 0.3;     // VGICP's voxel size (paper: 0.3 m)
    int covariance_neighbours = 20;      // k for per-point covariances (GICP, VGICP) and target normals (icp-plane)
    int max_iterations = 300;            // paper: at most 300
    // Converged when an update rotates less than this (0.017°) and moves less than the next
    // (0.3 mm): 6x below the registration goal of 0.1° / 2 mm, and stricter than small_gicp's
    // 0.1° / 1 mm. At 1e-4 each the last iterations chased association noise: on the synthetic
    // room's 0.05 m clouds 10 linearisations instead of 3, at the same error (0.02°, 0.8 mm).
    double rotation_epsilon_rad = 3e-4;
    double translation_epsilon_m = 3e-4;
    double initial_lambda = 1e-6;        // Levenberg-Marquardt damping start
    // VGICP, once converged, runs on from there with pairs up to this fraction of the
    // correspondence distance only (0 or 1: no such pass). A voxel mean up to 0.2 m away pairs a
    // point of a surface the scan did not see with another surface's voxel, and where the scan
    // covers the room in part those pulls do not cancel: the controlled bench's hall, seed 3,
    // MCMC, refined from the true pose, settled 5.7 cm off at 0.2 m and 1.4 cm off when polished
    // at 0.1 m (GICP: 0.7 cm).
    double polish_correspondence_factor = 0.5;
};

// Called after each iteration; return false to cancel (the result so far is returned, marked invalid).
using FineProgress = std::function<bool(int iteration, const FineIteration&)>;

FineEstimate refine(const PointCloud& source, const PointCloud& target, const Transform& initial,
                    const FineParams& params = {}, const FineProgress& progress = {});

}  // namespace mrc::registration
