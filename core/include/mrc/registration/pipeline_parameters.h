// The pipeline's parameters as self-describing, named values (plugin::ParameterSpec): the studio
// builds its Registration panel from them, projects save them, and any front end can set one by
// name ("tls.noise_bound_m") without knowing PipelineParams' layout. Defaults are PipelineParams'
// own (the paper's), read from a default-constructed struct so the two cannot drift apart.
#pragma once

#include "mrc/plugin/parameters.h"
#include "mrc/registration/pipeline.h"

#include <vector>

namespace mrc::registration {

// Every tunable parameter except the methods (coarse, fine.method), which are separate choices.
std::vector<plugin::ParameterSpec> pipelineParameterSpecs();

// The values of `params` under the spec names.
plugin::ParameterValues pipelineParameterValues(const PipelineParams& params);

// Sets each given value on `params`; throws ParameterError for an unknown name, a wrong type or a
// value out of its range (validated against the specs first).
void applyPipelineParameters(PipelineParams& params, const plugin::ParameterValues& values);

}  // namespace mrc::registration
