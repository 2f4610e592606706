#include "profile.h"

#include "openxr_extensions.h"

#include <cmath>
#include <cstring>

namespace mrc::xrsim {

namespace {

XrExtensionProperties extension(const char* name, std::uint32_t version) {
    XrExtensionProperties p{XR_TYPE_EXTENSION_PROPERTIES};
    std::strncpy(p.extensionName, name, XR_MAX_EXTENSION_NAME_SIZE - 1);
    p.extensionVersion = version;
    return p;
}

double radians(double degrees) { return degrees * M_PI / 180.0; }

}  // namespace

std::vector<XrExtensionProperties> extensionsOf(Profile profile) {
    std::vector<XrExtensionProperties> list = {
        extension(XR_KHR_OPENGL_ENABLE_EXTENSION_NAME, XR_KHR_opengl_enable_SPEC_VERSION),
        extension(XR_MNDX_EGL_ENABLE_EXTENSION_NAME, XR_MNDX_egl_enable_SPEC_VERSION),
        extension(XR_KHR_CONVERT_TIMESPEC_TIME_EXTENSION_NAME, XR_KHR_convert_timespec_time_SPEC_VERSION),
    };
    if (profile == Profile::QuestLink) {
        list.push_back(extension(XR_FB_PASSTHROUGH_EXTENSION_NAME, XR_FB_passthrough_SPEC_VERSION));
        list.push_back(extension(XR_FB_SPATIAL_ENTITY_EXTENSION_NAME, XR_FB_spatial_entity_SPEC_VERSION));
        list.push_back(extension(XR_FB_SPATIAL_ENTITY_STORAGE_EXTENSION_NAME, XR_FB_spatial_entity_storage_SPEC_VERSION));
        list.push_back(extension(XR_FB_SPATIAL_ENTITY_QUERY_EXTENSION_NAME, XR_FB_spatial_entity_query_SPEC_VERSION));
        list.push_back(extension(XR_META_ENVIRONMENT_DEPTH_EXTENSION_NAME, XR_META_environment_depth_SPEC_VERSION));
    }
    return list;
}

bool offersExtension(Profile profile, const std::string& name) {
    for (const auto& e : extensionsOf(profile))
        if (name == e.extensionName) return true;
    return false;
}

std::vector<XrEnvironmentBlendMode> blendModesOf(Profile profile) {
    switch (profile) {
    case Profile::WiVRn: return {XR_ENVIRONMENT_BLEND_MODE_ALPHA_BLEND, XR_ENVIRONMENT_BLEND_MODE_OPAQUE};
    case Profile::QuestLink:
    case Profile::VrOnly: return {XR_ENVIRONMENT_BLEND_MODE_OPAQUE};
    }
    return {XR_ENVIRONMENT_BLEND_MODE_OPAQUE};
}

XrFovf eyeFov(int eye) {
    // Degrees: 54 towards the temple and 40 towards the nose;
    // 47 up, 52.5 down, which keeps 2064 x 2208 pixels square.
    const double outer = radians(54.0), inner = radians(40.0);
    XrFovf f{};
    f.angleLeft = static_cast<float>(eye == 0 ? -outer : -inner);
    f.angleRight = static_cast<float>(eye == 0 ? inner : outer);
    f.angleUp = static_cast<float>(radians(47.0));
    f.angleDown = static_cast<float>(-radians(52.5));
    return f;
}

}  // namespace mrc::xrsim
