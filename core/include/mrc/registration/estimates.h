// What coarse and fine registration estimators take and give. Shared by the built-in estimators
// and the plugin interface.
#pragma once

#include "mrc/model/transform.h"
#include "mrc/util/message.h"

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace mrc {

// Putative matches: column i of `source` is believed to correspond to column i of `target`.
struct Correspondences {
    Eigen::Matrix3Xd source;
    Eigen::Matrix3Xd target;
    std::size_t size() const { return static_cast<std::size_t>(source.cols()); }
};

// A verdict with its reasons, e.g. "max clique of 4: the coarse stage is unreliable".
// `doubtful`: the checks passed but the result cannot be told apart from a wrong one (e.g. a room
// slid along its walls); such a result is not valid either, and its reasons say why.
struct Validity {
    bool valid = false;
    bool doubtful = false;
    std::vector<Message> reasons;  // sentences in context "Verdict" (mrc/util/message.h)
};
// The reason a run the user stopped gives, and how to tell it (also from a document).
inline Message cancelledReason() { return sentence("Verdict", "cancelled"); }
inline bool isCancelledReason(const Message& reason) { return reason.english() == "cancelled"; }
// "valid", "doubtful" or "invalid": the result document's verdict.status.
inline const char* verdictStatus(const Validity& v) { return v.valid ? "valid" : v.doubtful ? "doubtful" : "invalid"; }

struct CoarseEstimate {
    Transform transform;                 // maps source into target
    std::vector<std::uint32_t> inliers;  // indices into the correspondences
    Validity validity;
};

struct FineIteration {
    double cost = 0.0;
    std::size_t inliers = 0;
    double step_norm = 0.0;  // size of the update (rotation rad and translation m combined)
};

struct FineEstimate {
    Transform transform;  // maps source into target
    std::vector<FineIteration> history;
    bool converged = false;
    Validity validity;
    // Wall time of the preparation (per-point covariances, the voxel map) and of the iterations.
    double preparation_seconds = 0, iteration_seconds = 0;
};

}  // namespace mrc
