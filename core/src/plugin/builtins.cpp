#include "mrc/io/load.h"
#include "mrc/metrics/image_metrics.h"
#include "mrc/plugin/registry.h"

namespace mrc::registration {
void registerBuiltinEstimators(plugin::Registry& registry);
}

namespace mrc::plugin {

void registerBuiltins(Registry& registry) {
    io::registerBuiltinFormats(registry);
    metrics::registerBuiltinMetrics(registry);
    registration::registerBuiltinEstimators(registry);
}

}  // namespace mrc::plugin
