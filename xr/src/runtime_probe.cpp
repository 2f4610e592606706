#include "runtime_probe.h"

#include <openxr/openxr.h>

#include <cstdlib>
#include <cstring>
#include <sstream>

namespace mrc::xr {

namespace {

std::string versionString(XrVersion version) {
    return std::to_string(XR_VERSION_MAJOR(version)) + "." + std::to_string(XR_VERSION_MINOR(version)) + "." +
           std::to_string(XR_VERSION_PATCH(version));
}

std::string resultName(XrInstance instance, XrResult result) {
    char name[XR_MAX_RESULT_STRING_SIZE] = {0};
    if (instance != XR_NULL_HANDLE && XR_SUCCEEDED(xrResultToString(instance, result, name))) return name;
    switch (result) {
        case XR_ERROR_RUNTIME_UNAVAILABLE: return "XR_ERROR_RUNTIME_UNAVAILABLE";
        case XR_ERROR_RUNTIME_FAILURE: return "XR_ERROR_RUNTIME_FAILURE";
        case XR_ERROR_INSTANCE_LOST: return "XR_ERROR_INSTANCE_LOST";
        case XR_ERROR_FORM_FACTOR_UNAVAILABLE: return "XR_ERROR_FORM_FACTOR_UNAVAILABLE";
        case XR_ERROR_FORM_FACTOR_UNSUPPORTED: return "XR_ERROR_FORM_FACTOR_UNSUPPORTED";
        default: return "XrResult " + std::to_string(static_cast<int>(result));
    }
}

}  // namespace

RuntimeProbe probeRuntime() {
    // The loader prints its own errors to stderr when no runtime is installed; our report says the
    // same in words. XR_LOADER_DEBUG=error (or verbose) set by the user still shows them.
#ifdef _WIN32
    if (!std::getenv("XR_LOADER_DEBUG")) _putenv_s("XR_LOADER_DEBUG", "none");
#else
    ::setenv("XR_LOADER_DEBUG", "none", 0);
#endif
    RuntimeProbe probe;
    probe.loader_api_version = versionString(XR_CURRENT_API_VERSION);

    uint32_t layer_count = 0;
    if (XR_SUCCEEDED(xrEnumerateApiLayerProperties(0, &layer_count, nullptr)) && layer_count > 0) {
        std::vector<XrApiLayerProperties> layers(layer_count, {XR_TYPE_API_LAYER_PROPERTIES});
        if (XR_SUCCEEDED(xrEnumerateApiLayerProperties(layer_count, &layer_count, layers.data())))
            for (const auto& layer : layers) probe.api_layers.emplace_back(layer.layerName);
    }

    uint32_t extension_count = 0;
    XrResult result = xrEnumerateInstanceExtensionProperties(nullptr, 0, &extension_count, nullptr);
    if (XR_FAILED(result)) {
        probe.problem = "no OpenXR runtime is active (" + resultName(XR_NULL_HANDLE, result) +
                        "): install one (Monado, SteamVR, Meta Quest Link) and make it the active runtime";
        return probe;
    }
    std::vector<XrExtensionProperties> extensions(extension_count, {XR_TYPE_EXTENSION_PROPERTIES});
    xrEnumerateInstanceExtensionProperties(nullptr, extension_count, &extension_count, extensions.data());
    for (const auto& extension : extensions) probe.extensions.emplace_back(extension.extensionName);

    XrInstanceCreateInfo create_info{XR_TYPE_INSTANCE_CREATE_INFO};
    std::strncpy(create_info.applicationInfo.applicationName, "MR-Compare Studio probe", XR_MAX_APPLICATION_NAME_SIZE - 1);
    std::strncpy(create_info.applicationInfo.engineName, "MR-Compare", XR_MAX_ENGINE_NAME_SIZE - 1);
    create_info.applicationInfo.applicationVersion = 1;
    create_info.applicationInfo.apiVersion = XR_CURRENT_API_VERSION;
    XrInstance instance = XR_NULL_HANDLE;
    result = xrCreateInstance(&create_info, &instance);
    if (XR_FAILED(result)) {
        probe.problem = "the OpenXR runtime refused an instance (" + resultName(XR_NULL_HANDLE, result) + ")";
        return probe;
    }
    probe.runtime_available = true;
    XrInstanceProperties properties{XR_TYPE_INSTANCE_PROPERTIES};
    if (XR_SUCCEEDED(xrGetInstanceProperties(instance, &properties))) {
        probe.runtime_name = properties.runtimeName;
        probe.runtime_version = versionString(properties.runtimeVersion);
    }
    XrSystemGetInfo system_info{XR_TYPE_SYSTEM_GET_INFO};
    system_info.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
    XrSystemId system = XR_NULL_SYSTEM_ID;
    result = xrGetSystem(instance, &system_info, &system);
    if (XR_SUCCEEDED(result)) {
        probe.hmd_available = true;
        XrSystemProperties system_properties{XR_TYPE_SYSTEM_PROPERTIES};
        if (XR_SUCCEEDED(xrGetSystemProperties(instance, system, &system_properties)))
            probe.system_name = system_properties.systemName;
    } else {
        probe.problem = "no head-mounted display is connected (" + resultName(instance, result) + ")";
    }
    xrDestroyInstance(instance);
    return probe;
}

nlohmann::json toJson(const RuntimeProbe& probe) {
    return {{"loader_api_version", probe.loader_api_version},
            {"api_layers", probe.api_layers},
            {"runtime_available", probe.runtime_available},
            {"runtime_name", probe.runtime_name},
            {"runtime_version", probe.runtime_version},
            {"extensions", probe.extensions},
            {"hmd_available", probe.hmd_available},
            {"system_name", probe.system_name},
            {"problem", probe.problem}};
}

std::string toText(const RuntimeProbe& probe) {
    std::ostringstream out;
    out << "OpenXR loader API " << probe.loader_api_version << "\n";
    out << "API layers: " << (probe.api_layers.empty() ? "none" : "") << "\n";
    for (const auto& layer : probe.api_layers) out << "  " << layer << "\n";
    if (!probe.runtime_available) {
        out << "Runtime: unavailable\n";
    } else {
        out << "Runtime: " << probe.runtime_name << " " << probe.runtime_version << "\n";
        out << "Extensions (" << probe.extensions.size() << "):\n";
        for (const auto& extension : probe.extensions) out << "  " << extension << "\n";
        out << "Headset: " << (probe.hmd_available ? probe.system_name : "none") << "\n";
    }
    if (!probe.problem.empty()) out << "Problem: " << probe.problem << "\n";
    return out.str();
}

}  // namespace mrc::xr
