// Instances, systems, view configurations, paths, events and the string functions.
#include "anchors.h"
#include "api_common.h"
#include "entry_points.h"
#include "profile.h"

#include <openxr/openxr_reflection.h>

#include <cmath>
#include <cstdio>
#include <time.h>

namespace mrc::xrsim {

XrTime nowNs() {
    timespec t{};
    clock_gettime(CLOCK_MONOTONIC, &t);
    return static_cast<XrTime>(t.tv_sec) * 1000000000LL + t.tv_nsec;
}

bool validPose(const XrPosef& p) {
    const double values[] = {p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w,
                             p.position.x,    p.position.y,    p.position.z};
    for (double v : values)
        if (!std::isfinite(v)) return false;
    const double norm = std::sqrt(values[0] * values[0] + values[1] * values[1] + values[2] * values[2] + values[3] * values[3]);
    return std::abs(norm - 1.0) < 0.01;
}

Eigen::Isometry3d toIsometry(const XrPosef& p) {
    Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
    m.linear() = Eigen::Quaterniond(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z).normalized().toRotationMatrix();
    m.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
    return m;
}

XrPosef toPosef(const Eigen::Isometry3d& m) {
    const Eigen::Quaterniond q(m.rotation());
    XrPosef p;
    p.orientation = {static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z()), static_cast<float>(q.w())};
    p.position = {static_cast<float>(m.translation().x()), static_cast<float>(m.translation().y()),
                  static_cast<float>(m.translation().z())};
    return p;
}

namespace {

// Well-formed semantic paths (specification 6.1): "/" then lower-case segments of a-z 0-9 - _ .,
// no empty, "." or ".." segment, no trailing slash.
bool wellFormedPath(const char* s) {
    if (!s || s[0] != '/') return false;
    const std::size_t n = std::strlen(s);
    if (n < 2 || n >= XR_MAX_PATH_LENGTH || s[n - 1] == '/') return false;
    std::size_t segment_start = 1;
    for (std::size_t i = 1; i <= n; ++i) {
        if (i == n || s[i] == '/') {
            const std::string seg(s + segment_start, i - segment_start);
            if (seg.empty() || seg == "." || seg == "..") return false;
            segment_start = i + 1;
            continue;
        }
        const char c = s[i];
        if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.')) return false;
    }
    return true;
}

}  // namespace

namespace api {

XrResult xrEnumerateApiLayerProperties(uint32_t capacity, uint32_t* count, XrApiLayerProperties* /*properties*/) {
    // A runtime has no layers; the loader answers this call itself, but a direct caller gets 0.
    if (!count) return XR_ERROR_VALIDATION_FAILURE;
    *count = 0;
    (void)capacity;
    return XR_SUCCESS;
}

XrResult xrEnumerateInstanceExtensionProperties(const char* layer, uint32_t capacity, uint32_t* count, XrExtensionProperties* out) {
    if (layer && *layer) return XR_ERROR_API_LAYER_NOT_PRESENT;
    Profile profile = Profile::QuestLink;
    try {
        profile = readSettings().profile;
    } catch (const std::exception& e) {
        logError(e.what());
        return XR_ERROR_RUNTIME_FAILURE;
    }
    const auto list = extensionsOf(profile);
    if (!count) return XR_ERROR_VALIDATION_FAILURE;
    *count = static_cast<uint32_t>(list.size());
    if (capacity == 0) return XR_SUCCESS;
    if (capacity < list.size()) return XR_ERROR_SIZE_INSUFFICIENT;
    for (std::size_t i = 0; i < list.size(); ++i) {
        if (out[i].type != XR_TYPE_EXTENSION_PROPERTIES) return XR_ERROR_VALIDATION_FAILURE;
        std::memcpy(out[i].extensionName, list[i].extensionName, XR_MAX_EXTENSION_NAME_SIZE);
        out[i].extensionVersion = list[i].extensionVersion;
    }
    return XR_SUCCESS;
}

XrResult xrCreateInstance(const XrInstanceCreateInfo* info, XrInstance* instance) {
    MRC_XR_LOCK;
    MRC_XR_CHECK_TYPE(info, XR_TYPE_INSTANCE_CREATE_INFO);
    if (!instance) return XR_ERROR_VALIDATION_FAILURE;
    if (info->createFlags != 0) return XR_ERROR_VALIDATION_FAILURE;
    if (info->applicationInfo.applicationName[0] == '\0') return XR_ERROR_NAME_INVALID;
    if (XR_VERSION_MAJOR(info->applicationInfo.apiVersion) != 1) return XR_ERROR_API_VERSION_UNSUPPORTED;
    if (info->enabledApiLayerCount > 0) return XR_ERROR_API_LAYER_NOT_PRESENT;  // layers live in the loader
    auto object = std::make_unique<Instance>();
    try {
        object->settings = readSettings();
        if (!object->settings.script.empty())
            object->script = InputScript::load(object->settings.script, object->settings.head_height_m);
    } catch (const std::exception& e) {
        logError(e.what());
        return XR_ERROR_INITIALIZATION_FAILED;
    }
    for (uint32_t i = 0; i < info->enabledExtensionCount; ++i) {
        const char* name = info->enabledExtensionNames ? info->enabledExtensionNames[i] : nullptr;
        if (!name || !offersExtension(object->settings.profile, name)) return XR_ERROR_EXTENSION_NOT_PRESENT;
        object->extensions.insert(name);
    }
    object->application_name = info->applicationInfo.applicationName;
    *instance = handleOf<XrInstance>(runtime().registry.add(std::move(object), 0));
    return XR_SUCCESS;
}

XrResult xrDestroyInstance(XrInstance instance) {
    MRC_XR_LOCK;
    MRC_XR_GET(Instance, inst, instance, Kind::Instance);
    runtime().registry.destroy(inst->handle);
    return XR_SUCCESS;
}

XrResult xrGetInstanceProperties(XrInstance instance, XrInstanceProperties* properties) {
    MRC_XR_LOCK;
    MRC_XR_GET(Instance, inst, instance, Kind::Instance);
    MRC_XR_CHECK_TYPE(properties, XR_TYPE_INSTANCE_PROPERTIES);
    properties->runtimeVersion = XR_MAKE_VERSION(0, 1, 0);
    std::snprintf(properties->runtimeName, XR_MAX_RUNTIME_NAME_SIZE, "MR-Compare headset simulator (%s)",
                  profileName(inst->settings.profile).c_str());
    return XR_SUCCESS;
}

XrResult xrPollEvent(XrInstance instance, XrEventDataBuffer* event) {
    MRC_XR_LOCK;
    MRC_XR_GET(Instance, inst, instance, Kind::Instance);
    MRC_XR_CHECK_TYPE(event, XR_TYPE_EVENT_DATA_BUFFER);
    runPendingRequests(*inst);
    if (inst->events.empty()) return XR_EVENT_UNAVAILABLE;
    *event = inst->events.front();
    inst->events.pop_front();
    return XR_SUCCESS;
}

XrResult xrResultToString(XrInstance instance, XrResult value, char buffer[XR_MAX_RESULT_STRING_SIZE]) {
    MRC_XR_LOCK;
    MRC_XR_GET(Instance, inst, instance, Kind::Instance);
    (void)inst;
    if (!buffer) return XR_ERROR_VALIDATION_FAILURE;
    const char* name = nullptr;
#define MRC_XR_RESULT_CASE(n, v) \
    if (value == v) name = #n;
    XR_LIST_ENUM_XrResult(MRC_XR_RESULT_CASE)
#undef MRC_XR_RESULT_CASE
    if (name) std::snprintf(buffer, XR_MAX_RESULT_STRING_SIZE, "%s", name);
    else std::snprintf(buffer, XR_MAX_RESULT_STRING_SIZE, value >= 0 ? "XR_UNKNOWN_SUCCESS_%d" : "XR_UNKNOWN_FAILURE_%d", value);
    return XR_SUCCESS;
}

XrResult xrStructureTypeToString(XrInstance instance, XrStructureType value, char buffer[XR_MAX_STRUCTURE_NAME_SIZE]) {
    MRC_XR_LOCK;
    MRC_XR_GET(Instance, inst, instance, Kind::Instance);
    (void)inst;
    if (!buffer) return XR_ERROR_VALIDATION_FAILURE;
    const char* name = nullptr;
#define MRC_XR_TYPE_CASE(n, v) \
    if (value == v) name = #n;
    XR_LIST_ENUM_XrStructureType(MRC_XR_TYPE_CASE)
#undef MRC_XR_TYPE_CASE
    if (name) std::snprintf(buffer, XR_MAX_STRUCTURE_NAME_SIZE, "%s", name);
    else std::snprintf(buffer, XR_MAX_STRUCTURE_NAME_SIZE, "XR_UNKNOWN_STRUCTURE_TYPE_%d", value);
    return XR_SUCCESS;
}

XrResult xrStringToPath(XrInstance instance, const char* path_string, XrPath* path) {
    MRC_XR_LOCK;
    MRC_XR_GET(Instance, inst, instance, Kind::Instance);
    if (!path_string || !path) return XR_ERROR_VALIDATION_FAILURE;
    if (!wellFormedPath(path_string)) return XR_ERROR_PATH_FORMAT_INVALID;
    *path = inst->paths.intern(path_string);
    return XR_SUCCESS;
}

XrResult xrPathToString(XrInstance instance, XrPath path, uint32_t capacity, uint32_t* count, char* buffer) {
    MRC_XR_LOCK;
    MRC_XR_GET(Instance, inst, instance, Kind::Instance);
    const std::string* s = inst->paths.find(path);
    if (!s) return XR_ERROR_PATH_INVALID;
    return fillString(capacity, count, buffer, *s);
}

XrResult xrGetSystem(XrInstance instance, const XrSystemGetInfo* info, XrSystemId* system) {
    MRC_XR_LOCK;
    MRC_XR_GET(Instance, inst, instance, Kind::Instance);
    MRC_XR_CHECK_TYPE(info, XR_TYPE_SYSTEM_GET_INFO);
    if (!system) return XR_ERROR_VALIDATION_FAILURE;
    if (info->formFactor == XR_FORM_FACTOR_HANDHELD_DISPLAY) return XR_ERROR_FORM_FACTOR_UNSUPPORTED;
    if (info->formFactor != XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY) return XR_ERROR_VALIDATION_FAILURE;
    inst->system_queried = true;
    *system = kSystemId;
    return XR_SUCCESS;
}

XrResult xrGetSystemProperties(XrInstance instance, XrSystemId system, XrSystemProperties* properties) {
    MRC_XR_LOCK;
    MRC_XR_GET(Instance, inst, instance, Kind::Instance);
    if (system != kSystemId) return XR_ERROR_SYSTEM_INVALID;
    MRC_XR_CHECK_TYPE(properties, XR_TYPE_SYSTEM_PROPERTIES);
    properties->systemId = kSystemId;
    properties->vendorId = 0x2833;  // Meta's USB vendor id, as the Quest's runtime reports
    std::snprintf(properties->systemName, XR_MAX_SYSTEM_NAME_SIZE, "MR-Compare simulated Meta Quest 3 (%s)",
                  profileName(inst->settings.profile).c_str());
    properties->graphicsProperties.maxSwapchainImageWidth = std::max(kMaxImageSize, inst->settings.eye_width);
    properties->graphicsProperties.maxSwapchainImageHeight = std::max(kMaxImageSize, inst->settings.eye_height);
    properties->graphicsProperties.maxLayerCount = kMaxLayerCount;
    properties->trackingProperties.orientationTracking = XR_TRUE;
    properties->trackingProperties.positionTracking = XR_TRUE;
    if (auto* pt = findInChainOut<XrSystemPassthroughPropertiesFB>(properties->next, XR_TYPE_SYSTEM_PASSTHROUGH_PROPERTIES_FB))
        pt->supportsPassthrough = inst->enabled(XR_FB_PASSTHROUGH_EXTENSION_NAME) ? XR_TRUE : XR_FALSE;
    if (auto* se = findInChainOut<XrSystemSpatialEntityPropertiesFB>(properties->next, XR_TYPE_SYSTEM_SPATIAL_ENTITY_PROPERTIES_FB))
        se->supportsSpatialEntity = inst->enabled(XR_FB_SPATIAL_ENTITY_EXTENSION_NAME) ? XR_TRUE : XR_FALSE;
    if (auto* d = findInChainOut<XrSystemEnvironmentDepthPropertiesMETA>(properties->next, XR_TYPE_SYSTEM_ENVIRONMENT_DEPTH_PROPERTIES_META)) {
        d->supportsEnvironmentDepth = inst->enabled(XR_META_ENVIRONMENT_DEPTH_EXTENSION_NAME) ? XR_TRUE : XR_FALSE;
        d->supportsHandRemoval = d->supportsEnvironmentDepth;
    }
    return XR_SUCCESS;
}

XrResult xrEnumerateEnvironmentBlendModes(XrInstance instance, XrSystemId system, XrViewConfigurationType type, uint32_t capacity,
                                          uint32_t* count, XrEnvironmentBlendMode* modes) {
    MRC_XR_LOCK;
    MRC_XR_GET(Instance, inst, instance, Kind::Instance);
    if (system != kSystemId) return XR_ERROR_SYSTEM_INVALID;
    if (type != XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO) return XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
    return fillArray(capacity, count, modes, blendModesOf(inst->settings.profile));
}

XrResult xrEnumerateViewConfigurations(XrInstance instance, XrSystemId system, uint32_t capacity, uint32_t* count,
                                       XrViewConfigurationType* types) {
    MRC_XR_LOCK;
    MRC_XR_GET(Instance, inst, instance, Kind::Instance);
    (void)inst;
    if (system != kSystemId) return XR_ERROR_SYSTEM_INVALID;
    return fillArray(capacity, count, types, std::vector<XrViewConfigurationType>{XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO});
}

XrResult xrGetViewConfigurationProperties(XrInstance instance, XrSystemId system, XrViewConfigurationType type,
                                          XrViewConfigurationProperties* properties) {
    MRC_XR_LOCK;
    MRC_XR_GET(Instance, inst, instance, Kind::Instance);
    (void)inst;
    if (system != kSystemId) return XR_ERROR_SYSTEM_INVALID;
    MRC_XR_CHECK_TYPE(properties, XR_TYPE_VIEW_CONFIGURATION_PROPERTIES);
    if (type != XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO) return XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
    properties->viewConfigurationType = type;
    properties->fovMutable = XR_FALSE;
    return XR_SUCCESS;
}

XrResult xrEnumerateViewConfigurationViews(XrInstance instance, XrSystemId system, XrViewConfigurationType type, uint32_t capacity,
                                           uint32_t* count, XrViewConfigurationView* views) {
    MRC_XR_LOCK;
    MRC_XR_GET(Instance, inst, instance, Kind::Instance);
    if (system != kSystemId) return XR_ERROR_SYSTEM_INVALID;
    if (type != XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO) return XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
    if (!count) return XR_ERROR_VALIDATION_FAILURE;
    *count = 2;
    if (capacity == 0) return XR_SUCCESS;
    if (capacity < 2) return XR_ERROR_SIZE_INSUFFICIENT;
    for (int i = 0; i < 2; ++i) {
        if (views[i].type != XR_TYPE_VIEW_CONFIGURATION_VIEW) return XR_ERROR_VALIDATION_FAILURE;
        views[i].recommendedImageRectWidth = inst->settings.eye_width;
        views[i].recommendedImageRectHeight = inst->settings.eye_height;
        views[i].maxImageRectWidth = std::max(kMaxImageSize, inst->settings.eye_width);
        views[i].maxImageRectHeight = std::max(kMaxImageSize, inst->settings.eye_height);
        views[i].recommendedSwapchainSampleCount = 1;
        views[i].maxSwapchainSampleCount = 1;
    }
    return XR_SUCCESS;
}

XrResult xrGetOpenGLGraphicsRequirementsKHR(XrInstance instance, XrSystemId system, XrGraphicsRequirementsOpenGLKHR* requirements) {
    MRC_XR_LOCK;
    MRC_XR_GET(Instance, inst, instance, Kind::Instance);
    if (system != kSystemId) return XR_ERROR_SYSTEM_INVALID;
    MRC_XR_CHECK_TYPE(requirements, XR_TYPE_GRAPHICS_REQUIREMENTS_OPENGL_KHR);
    requirements->minApiVersionSupported = XR_MAKE_VERSION(4, 3, 0);  // the compositor samples with 4.3 shaders
    requirements->maxApiVersionSupported = XR_MAKE_VERSION(4, 6, 0);
    inst->graphics_requirements_queried = true;
    return XR_SUCCESS;
}

XrResult xrConvertTimespecTimeToTimeKHR(XrInstance instance, const struct timespec* timespec_time, XrTime* time) {
    MRC_XR_LOCK;
    MRC_XR_GET(Instance, inst, instance, Kind::Instance);
    (void)inst;
    if (!timespec_time || !time) return XR_ERROR_VALIDATION_FAILURE;
    if (timespec_time->tv_sec < 0 || timespec_time->tv_nsec < 0 || timespec_time->tv_nsec >= 1000000000L) return XR_ERROR_TIME_INVALID;
    *time = static_cast<XrTime>(timespec_time->tv_sec) * 1000000000LL + timespec_time->tv_nsec;  // XrTime is CLOCK_MONOTONIC
    return XR_SUCCESS;
}

XrResult xrConvertTimeToTimespecTimeKHR(XrInstance instance, XrTime time, struct timespec* timespec_time) {
    MRC_XR_LOCK;
    MRC_XR_GET(Instance, inst, instance, Kind::Instance);
    (void)inst;
    if (!timespec_time) return XR_ERROR_VALIDATION_FAILURE;
    if (time <= 0) return XR_ERROR_TIME_INVALID;
    timespec_time->tv_sec = static_cast<time_t>(time / 1000000000LL);
    timespec_time->tv_nsec = static_cast<long>(time % 1000000000LL);
    return XR_SUCCESS;
}

}  // namespace api
}  // namespace mrc::xrsim
