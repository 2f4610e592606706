// The controlled benchmark's evaluation protocol (the paper's): a procedural scene, a simulated
// headset scan along a walk, a synthetic reconstruction in an unknown SfM frame; the SfM
// trajectory is aligned to the truth by Umeyama Sim(3) only to recover the scale, the scaled
// reconstruction is registered to the scan, the estimated transform is applied to every estimated
// camera pose, and the per-pose errors decide success (<= 5 cm and <= 5 degrees).
#pragma once

#include "mrc/registration/pipeline.h"
#include "mrc/sim/synthetic_reconstruction.h"

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

namespace mrc::eval {

struct ControlledCase {
    std::string scene = "office";
    std::uint64_t seed = 1;
    sim::SplatProfile profile = sim::SplatProfile::Mcmc;
    std::string method = "tls+vgicp";   // "<coarse>+<fine>" or a fine method alone ("vgicp")
    bool filters = true;                // radius crop + density (the anisotropy filter follows tau)
    double tau = -1.0;                  // anisotropy threshold; negative = auto (median); 1 = off
    std::size_t splats = 60000;
    double walk_seconds = 6.0;
};

struct ControlledResult {
    ControlledCase input;
    bool success = false;
    bool valid = false;                 // the pipeline's own verdict
    double translation_error_m = 0.0;   // mean over the camera poses
    double rotation_error_deg = 0.0;
    double recovered_scale = 0.0, true_scale = 0.0;
    double retention = 0.0;             // share of the source kept by the filters
    double registration_seconds = 0.0;
    std::size_t scan_points = 0;
};

// The methods of the paper's table.
std::vector<std::string> controlledMethods();  // icp, gicp, vgicp, tls+vgicp, turbo+vgicp, ransac+vgicp, fgr+vgicp

ControlledResult runControlledCase(const ControlledCase& c);
nlohmann::json toJson(const ControlledResult& r);

}  // namespace mrc::eval
