// One registration the user ran in the studio: what went in, what came out, and the residual map
// of the source's elements at the final pose.
#pragma once

#include "mrc/registration/pipeline.h"
#include "mrc/registration/residuals.h"

#include <QString>

namespace mrc::studio {

struct RegistrationRun {
    int id = 0;                          // 1, 2, ... in the order run
    int source_index = -1, target_index = -1;  // into the window's assets
    QString source_path, target_path;
    registration::PipelineParams params;
    Transform initial;                   // where the fine stage starts when there is no coarse stage (source to target)
    Transform placement_before;          // the source's placement in the world when the run started
    registration::RegistrationResult result;
    registration::Residuals residuals;   // per source element (splat, vertex, point), at result.transform
    registration::ResidualMode residual_mode = registration::ResidualMode::NearestPoint;

    QString methodText() const;          // "TLS-clique + VGICP"
};

// The run's residual map in `mode`, per source element at the run's result (distances clamped at 0.5 m).
void computeRunResiduals(RegistrationRun& run, const AssetData& source, const PointCloud& target, registration::ResidualMode mode);

}  // namespace mrc::studio
