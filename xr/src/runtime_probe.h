// What the OpenXR loader finds on this machine: the loader's API version, the active runtime (if
// any), its extensions, and whether a head-mounted display is connected. The headset mode starts
// only when this says it can, and the studio shows this report otherwise.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace mrc::xr {

struct RuntimeProbe {
    std::string loader_api_version;           // "1.0.20"
    std::vector<std::string> api_layers;
    std::vector<std::string> extensions;      // instance extensions the runtime offers
    bool runtime_available = false;
    std::string runtime_name;                 // e.g. "Monado", "SteamVR/OpenXR"
    std::string runtime_version;
    bool hmd_available = false;
    std::string system_name;
    std::string problem;  // why the runtime or HMD is unavailable, in words, with the XrResult name
};

RuntimeProbe probeRuntime();
nlohmann::json toJson(const RuntimeProbe& probe);
std::string toText(const RuntimeProbe& probe);

}  // namespace mrc::xr
