// Every OpenXR function the simulator implements, as one list: the declarations here and the
// table xrGetInstanceProcAddr answers from (dispatch.cpp) are both made from it, so they cannot
// drift apart. Extension functions carry the extension that must be enabled to get them.
#pragma once

#include "openxr_extensions.h"
#include "openxr_includes.h"

#include <type_traits>

#define MRC_XR_CORE_FUNCTIONS(_)                                                                         \
    _(xrGetInstanceProcAddr) _(xrEnumerateApiLayerProperties) _(xrEnumerateInstanceExtensionProperties) \
    _(xrCreateInstance) _(xrDestroyInstance) _(xrGetInstanceProperties) _(xrPollEvent)                    \
    _(xrResultToString) _(xrStructureTypeToString) _(xrGetSystem) _(xrGetSystemProperties)              \
    _(xrEnumerateEnvironmentBlendModes) _(xrCreateSession) _(xrDestroySession)                          \
    _(xrEnumerateReferenceSpaces) _(xrCreateReferenceSpace) _(xrGetReferenceSpaceBoundsRect)            \
    _(xrCreateActionSpace) _(xrLocateSpace) _(xrDestroySpace) _(xrEnumerateViewConfigurations)          \
    _(xrGetViewConfigurationProperties) _(xrEnumerateViewConfigurationViews)                            \
    _(xrEnumerateSwapchainFormats) _(xrCreateSwapchain) _(xrDestroySwapchain)                           \
    _(xrEnumerateSwapchainImages) _(xrAcquireSwapchainImage) _(xrWaitSwapchainImage)                    \
    _(xrReleaseSwapchainImage) _(xrBeginSession) _(xrEndSession) _(xrRequestExitSession)                \
    _(xrWaitFrame) _(xrBeginFrame) _(xrEndFrame) _(xrLocateViews) _(xrStringToPath) _(xrPathToString)     \
    _(xrCreateActionSet) _(xrDestroyActionSet) _(xrCreateAction) _(xrDestroyAction)                     \
    _(xrSuggestInteractionProfileBindings) _(xrAttachSessionActionSets)                                 \
    _(xrGetCurrentInteractionProfile) _(xrGetActionStateBoolean) _(xrGetActionStateFloat)               \
    _(xrGetActionStateVector2f) _(xrGetActionStatePose) _(xrSyncActions)                                \
    _(xrEnumerateBoundSourcesForAction) _(xrGetInputSourceLocalizedName) _(xrApplyHapticFeedback)       \
    _(xrStopHapticFeedback)

#define MRC_XR_EXTENSION_FUNCTIONS(_)                                                   \
    _(xrGetOpenGLGraphicsRequirementsKHR, XR_KHR_OPENGL_ENABLE_EXTENSION_NAME)          \
    _(xrConvertTimespecTimeToTimeKHR, XR_KHR_CONVERT_TIMESPEC_TIME_EXTENSION_NAME)      \
    _(xrConvertTimeToTimespecTimeKHR, XR_KHR_CONVERT_TIMESPEC_TIME_EXTENSION_NAME)      \
    _(xrCreatePassthroughFB, XR_FB_PASSTHROUGH_EXTENSION_NAME)                          \
    _(xrDestroyPassthroughFB, XR_FB_PASSTHROUGH_EXTENSION_NAME)                         \
    _(xrPassthroughStartFB, XR_FB_PASSTHROUGH_EXTENSION_NAME)                           \
    _(xrPassthroughPauseFB, XR_FB_PASSTHROUGH_EXTENSION_NAME)                           \
    _(xrCreatePassthroughLayerFB, XR_FB_PASSTHROUGH_EXTENSION_NAME)                     \
    _(xrDestroyPassthroughLayerFB, XR_FB_PASSTHROUGH_EXTENSION_NAME)                    \
    _(xrPassthroughLayerPauseFB, XR_FB_PASSTHROUGH_EXTENSION_NAME)                      \
    _(xrPassthroughLayerResumeFB, XR_FB_PASSTHROUGH_EXTENSION_NAME)                     \
    _(xrPassthroughLayerSetStyleFB, XR_FB_PASSTHROUGH_EXTENSION_NAME)                   \
    _(xrCreateGeometryInstanceFB, XR_FB_PASSTHROUGH_EXTENSION_NAME)                     \
    _(xrDestroyGeometryInstanceFB, XR_FB_PASSTHROUGH_EXTENSION_NAME)                    \
    _(xrGeometryInstanceSetTransformFB, XR_FB_PASSTHROUGH_EXTENSION_NAME)                \
    _(xrCreateSpatialAnchorFB, XR_FB_SPATIAL_ENTITY_EXTENSION_NAME)                     \
    _(xrGetSpaceUuidFB, XR_FB_SPATIAL_ENTITY_EXTENSION_NAME)                            \
    _(xrEnumerateSpaceSupportedComponentsFB, XR_FB_SPATIAL_ENTITY_EXTENSION_NAME)       \
    _(xrSetSpaceComponentStatusFB, XR_FB_SPATIAL_ENTITY_EXTENSION_NAME)                 \
    _(xrGetSpaceComponentStatusFB, XR_FB_SPATIAL_ENTITY_EXTENSION_NAME)                 \
    _(xrSaveSpaceFB, XR_FB_SPATIAL_ENTITY_STORAGE_EXTENSION_NAME)                       \
    _(xrEraseSpaceFB, XR_FB_SPATIAL_ENTITY_STORAGE_EXTENSION_NAME)                      \
    _(xrQuerySpacesFB, XR_FB_SPATIAL_ENTITY_QUERY_EXTENSION_NAME)                       \
    _(xrRetrieveSpaceQueryResultsFB, XR_FB_SPATIAL_ENTITY_QUERY_EXTENSION_NAME)              \
    _(xrCreateEnvironmentDepthProviderMETA, XR_META_ENVIRONMENT_DEPTH_EXTENSION_NAME)         \
    _(xrDestroyEnvironmentDepthProviderMETA, XR_META_ENVIRONMENT_DEPTH_EXTENSION_NAME)        \
    _(xrStartEnvironmentDepthProviderMETA, XR_META_ENVIRONMENT_DEPTH_EXTENSION_NAME)          \
    _(xrStopEnvironmentDepthProviderMETA, XR_META_ENVIRONMENT_DEPTH_EXTENSION_NAME)           \
    _(xrCreateEnvironmentDepthSwapchainMETA, XR_META_ENVIRONMENT_DEPTH_EXTENSION_NAME)        \
    _(xrDestroyEnvironmentDepthSwapchainMETA, XR_META_ENVIRONMENT_DEPTH_EXTENSION_NAME)       \
    _(xrEnumerateEnvironmentDepthSwapchainImagesMETA, XR_META_ENVIRONMENT_DEPTH_EXTENSION_NAME) \
    _(xrGetEnvironmentDepthSwapchainStateMETA, XR_META_ENVIRONMENT_DEPTH_EXTENSION_NAME)      \
    _(xrAcquireEnvironmentDepthImageMETA, XR_META_ENVIRONMENT_DEPTH_EXTENSION_NAME)           \
    _(xrSetEnvironmentDepthHandRemovalMETA, XR_META_ENVIRONMENT_DEPTH_EXTENSION_NAME)

namespace mrc::xrsim::api {
#define MRC_XR_DECLARE(name, ...) std::remove_pointer_t<PFN_##name> name;
MRC_XR_CORE_FUNCTIONS(MRC_XR_DECLARE)
MRC_XR_EXTENSION_FUNCTIONS(MRC_XR_DECLARE)
#undef MRC_XR_DECLARE
}  // namespace mrc::xrsim::api
