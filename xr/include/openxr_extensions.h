// OpenXR extensions that Debian's 1.0.20 headers predate, declared from the specification
// (registry names, values and layouts) behind the headers' own guards, so a newer openxr.h wins.
// Functions are fetched with xrGetInstanceProcAddr like every extension function.
#pragma once

#include <openxr/openxr.h>

extern "C" {

// ---- XR_EXT_uuid (the UUID type the FB spatial entity extensions use) ----------------------------
#ifndef XR_UUID_SIZE_EXT
#define XR_UUID_SIZE_EXT 16
typedef struct XrUuidEXT {
    uint8_t data[XR_UUID_SIZE_EXT];
} XrUuidEXT;
#endif

// ---- XR_FB_spatial_entity (extension 114) ---------------------------------------------------------
#ifndef XR_FB_spatial_entity
#define XR_FB_spatial_entity 1
#define XR_FB_spatial_entity_SPEC_VERSION 1
#define XR_FB_SPATIAL_ENTITY_EXTENSION_NAME "XR_FB_spatial_entity"
typedef uint64_t XrAsyncRequestIdFB;
static const XrResult XR_ERROR_SPACE_COMPONENT_NOT_SUPPORTED_FB = (XrResult)-1000113000;
static const XrResult XR_ERROR_SPACE_COMPONENT_NOT_ENABLED_FB = (XrResult)-1000113001;
static const XrResult XR_ERROR_SPACE_COMPONENT_STATUS_PENDING_FB = (XrResult)-1000113002;
static const XrResult XR_ERROR_SPACE_COMPONENT_STATUS_ALREADY_SET_FB = (XrResult)-1000113003;
typedef enum XrSpaceComponentTypeFB {
    XR_SPACE_COMPONENT_TYPE_LOCATABLE_FB = 0,
    XR_SPACE_COMPONENT_TYPE_STORABLE_FB = 1,
    XR_SPACE_COMPONENT_TYPE_MAX_ENUM_FB = 0x7FFFFFFF
} XrSpaceComponentTypeFB;
static const XrStructureType XR_TYPE_SPACE_COMPONENT_STATUS_FB = (XrStructureType)1000113001;
static const XrStructureType XR_TYPE_SPATIAL_ANCHOR_CREATE_INFO_FB = (XrStructureType)1000113003;
static const XrStructureType XR_TYPE_SYSTEM_SPATIAL_ENTITY_PROPERTIES_FB = (XrStructureType)1000113004;
static const XrStructureType XR_TYPE_EVENT_DATA_SPATIAL_ANCHOR_CREATE_COMPLETE_FB = (XrStructureType)1000113005;
static const XrStructureType XR_TYPE_EVENT_DATA_SPACE_SET_STATUS_COMPLETE_FB = (XrStructureType)1000113006;
static const XrStructureType XR_TYPE_SPACE_COMPONENT_STATUS_SET_INFO_FB = (XrStructureType)1000113007;
typedef struct XrSystemSpatialEntityPropertiesFB {
    XrStructureType type;
    const void* XR_MAY_ALIAS next;
    XrBool32 supportsSpatialEntity;
} XrSystemSpatialEntityPropertiesFB;
typedef struct XrSpatialAnchorCreateInfoFB {
    XrStructureType type;
    const void* XR_MAY_ALIAS next;
    XrSpace space;
    XrPosef poseInSpace;
    XrTime time;
} XrSpatialAnchorCreateInfoFB;
typedef struct XrSpaceComponentStatusSetInfoFB {
    XrStructureType type;
    const void* XR_MAY_ALIAS next;
    XrSpaceComponentTypeFB componentType;
    XrBool32 enabled;
    XrDuration timeout;
} XrSpaceComponentStatusSetInfoFB;
typedef struct XrSpaceComponentStatusFB {
    XrStructureType type;
    void* XR_MAY_ALIAS next;
    XrBool32 enabled;
    XrBool32 changePending;
} XrSpaceComponentStatusFB;
typedef struct XrEventDataSpatialAnchorCreateCompleteFB {
    XrStructureType type;
    const void* XR_MAY_ALIAS next;
    XrAsyncRequestIdFB requestId;
    XrResult result;
    XrSpace space;
    XrUuidEXT uuid;
} XrEventDataSpatialAnchorCreateCompleteFB;
typedef struct XrEventDataSpaceSetStatusCompleteFB {
    XrStructureType type;
    const void* XR_MAY_ALIAS next;
    XrAsyncRequestIdFB requestId;
    XrResult result;
    XrSpace space;
    XrUuidEXT uuid;
    XrSpaceComponentTypeFB componentType;
    XrBool32 enabled;
} XrEventDataSpaceSetStatusCompleteFB;
typedef XrResult(XRAPI_PTR* PFN_xrCreateSpatialAnchorFB)(XrSession session, const XrSpatialAnchorCreateInfoFB* info,
                                                         XrAsyncRequestIdFB* requestId);
typedef XrResult(XRAPI_PTR* PFN_xrGetSpaceUuidFB)(XrSpace space, XrUuidEXT* uuid);
typedef XrResult(XRAPI_PTR* PFN_xrEnumerateSpaceSupportedComponentsFB)(XrSpace space, uint32_t componentTypeCapacityInput,
                                                                       uint32_t* componentTypeCountOutput,
                                                                       XrSpaceComponentTypeFB* componentTypes);
typedef XrResult(XRAPI_PTR* PFN_xrSetSpaceComponentStatusFB)(XrSpace space, const XrSpaceComponentStatusSetInfoFB* info,
                                                             XrAsyncRequestIdFB* requestId);
typedef XrResult(XRAPI_PTR* PFN_xrGetSpaceComponentStatusFB)(XrSpace space, XrSpaceComponentTypeFB componentType,
                                                             XrSpaceComponentStatusFB* status);
#endif

// ---- XR_FB_spatial_entity_query (extension 157) ---------------------------------------------------
#ifndef XR_FB_spatial_entity_query
#define XR_FB_spatial_entity_query 1
#define XR_FB_spatial_entity_query_SPEC_VERSION 1
#define XR_FB_SPATIAL_ENTITY_QUERY_EXTENSION_NAME "XR_FB_spatial_entity_query"
typedef enum XrSpaceQueryActionFB { XR_SPACE_QUERY_ACTION_LOAD_FB = 0, XR_SPACE_QUERY_ACTION_MAX_ENUM_FB = 0x7FFFFFFF } XrSpaceQueryActionFB;
static const XrStructureType XR_TYPE_SPACE_QUERY_INFO_FB = (XrStructureType)1000156001;
static const XrStructureType XR_TYPE_SPACE_QUERY_RESULTS_FB = (XrStructureType)1000156002;
static const XrStructureType XR_TYPE_SPACE_STORAGE_LOCATION_FILTER_INFO_FB = (XrStructureType)1000156003;
static const XrStructureType XR_TYPE_SPACE_COMPONENT_FILTER_INFO_FB = (XrStructureType)1000156052;
static const XrStructureType XR_TYPE_SPACE_UUID_FILTER_INFO_FB = (XrStructureType)1000156054;
static const XrStructureType XR_TYPE_EVENT_DATA_SPACE_QUERY_RESULTS_AVAILABLE_FB = (XrStructureType)1000156103;
static const XrStructureType XR_TYPE_EVENT_DATA_SPACE_QUERY_COMPLETE_FB = (XrStructureType)1000156104;
typedef struct XrSpaceQueryInfoBaseHeaderFB {
    XrStructureType type;
    const void* XR_MAY_ALIAS next;
} XrSpaceQueryInfoBaseHeaderFB;
typedef struct XrSpaceFilterInfoBaseHeaderFB {
    XrStructureType type;
    const void* XR_MAY_ALIAS next;
} XrSpaceFilterInfoBaseHeaderFB;
typedef struct XrSpaceQueryInfoFB {
    XrStructureType type;
    const void* XR_MAY_ALIAS next;
    XrSpaceQueryActionFB queryAction;
    uint32_t maxResultCount;
    XrDuration timeout;
    const XrSpaceFilterInfoBaseHeaderFB* filter;
    const XrSpaceFilterInfoBaseHeaderFB* excludeFilter;
} XrSpaceQueryInfoFB;
typedef struct XrSpaceUuidFilterInfoFB {
    XrStructureType type;
    const void* XR_MAY_ALIAS next;
    uint32_t uuidCount;
    XrUuidEXT* uuids;
} XrSpaceUuidFilterInfoFB;
typedef struct XrSpaceComponentFilterInfoFB {
    XrStructureType type;
    const void* XR_MAY_ALIAS next;
    XrSpaceComponentTypeFB componentType;
} XrSpaceComponentFilterInfoFB;
typedef struct XrSpaceQueryResultFB {
    XrSpace space;
    XrUuidEXT uuid;
} XrSpaceQueryResultFB;
typedef struct XrSpaceQueryResultsFB {
    XrStructureType type;
    void* XR_MAY_ALIAS next;
    uint32_t resultCapacityInput;
    uint32_t resultCountOutput;
    XrSpaceQueryResultFB* results;
} XrSpaceQueryResultsFB;
typedef struct XrEventDataSpaceQueryResultsAvailableFB {
    XrStructureType type;
    const void* XR_MAY_ALIAS next;
    XrAsyncRequestIdFB requestId;
} XrEventDataSpaceQueryResultsAvailableFB;
typedef struct XrEventDataSpaceQueryCompleteFB {
    XrStructureType type;
    const void* XR_MAY_ALIAS next;
    XrAsyncRequestIdFB requestId;
    XrResult result;
} XrEventDataSpaceQueryCompleteFB;
typedef XrResult(XRAPI_PTR* PFN_xrQuerySpacesFB)(XrSession session, const XrSpaceQueryInfoBaseHeaderFB* info,
                                                 XrAsyncRequestIdFB* requestId);
typedef XrResult(XRAPI_PTR* PFN_xrRetrieveSpaceQueryResultsFB)(XrSession session, XrAsyncRequestIdFB requestId,
                                                               XrSpaceQueryResultsFB* results);
#endif

// ---- XR_FB_spatial_entity_storage (extension 159) -------------------------------------------------
#ifndef XR_FB_spatial_entity_storage
#define XR_FB_spatial_entity_storage 1
#define XR_FB_spatial_entity_storage_SPEC_VERSION 1
#define XR_FB_SPATIAL_ENTITY_STORAGE_EXTENSION_NAME "XR_FB_spatial_entity_storage"
typedef enum XrSpaceStorageLocationFB {
    XR_SPACE_STORAGE_LOCATION_INVALID_FB = 0,
    XR_SPACE_STORAGE_LOCATION_LOCAL_FB = 1,
    XR_SPACE_STORAGE_LOCATION_CLOUD_FB = 2,
    XR_SPACE_STORAGE_LOCATION_MAX_ENUM_FB = 0x7FFFFFFF
} XrSpaceStorageLocationFB;
typedef enum XrSpacePersistenceModeFB {
    XR_SPACE_PERSISTENCE_MODE_INVALID_FB = 0,
    XR_SPACE_PERSISTENCE_MODE_INDEFINITE_FB = 1,
    XR_SPACE_PERSISTENCE_MODE_MAX_ENUM_FB = 0x7FFFFFFF
} XrSpacePersistenceModeFB;
static const XrStructureType XR_TYPE_SPACE_SAVE_INFO_FB = (XrStructureType)1000158000;
static const XrStructureType XR_TYPE_SPACE_ERASE_INFO_FB = (XrStructureType)1000158001;
static const XrStructureType XR_TYPE_EVENT_DATA_SPACE_SAVE_COMPLETE_FB = (XrStructureType)1000158106;
static const XrStructureType XR_TYPE_EVENT_DATA_SPACE_ERASE_COMPLETE_FB = (XrStructureType)1000158107;
typedef struct XrSpaceStorageLocationFilterInfoFB {  // XR_FB_spatial_entity_query, with storage's type
    XrStructureType type;
    const void* XR_MAY_ALIAS next;
    XrSpaceStorageLocationFB location;
} XrSpaceStorageLocationFilterInfoFB;
typedef struct XrSpaceSaveInfoFB {
    XrStructureType type;
    const void* XR_MAY_ALIAS next;
    XrSpace space;
    XrSpaceStorageLocationFB location;
    XrSpacePersistenceModeFB persistenceMode;
} XrSpaceSaveInfoFB;
typedef struct XrSpaceEraseInfoFB {
    XrStructureType type;
    const void* XR_MAY_ALIAS next;
    XrSpace space;
    XrSpaceStorageLocationFB location;
} XrSpaceEraseInfoFB;
typedef struct XrEventDataSpaceSaveCompleteFB {
    XrStructureType type;
    const void* XR_MAY_ALIAS next;
    XrAsyncRequestIdFB requestId;
    XrResult result;
    XrSpace space;
    XrUuidEXT uuid;
    XrSpaceStorageLocationFB location;
} XrEventDataSpaceSaveCompleteFB;
typedef struct XrEventDataSpaceEraseCompleteFB {
    XrStructureType type;
    const void* XR_MAY_ALIAS next;
    XrAsyncRequestIdFB requestId;
    XrResult result;
    XrSpace space;
    XrUuidEXT uuid;
    XrSpaceStorageLocationFB location;
} XrEventDataSpaceEraseCompleteFB;
typedef XrResult(XRAPI_PTR* PFN_xrSaveSpaceFB)(XrSession session, const XrSpaceSaveInfoFB* info, XrAsyncRequestIdFB* requestId);
typedef XrResult(XRAPI_PTR* PFN_xrEraseSpaceFB)(XrSession session, const XrSpaceEraseInfoFB* info, XrAsyncRequestIdFB* requestId);
#endif

}  // extern "C"

// ---- XR_META_environment_depth (extension 292) ----------------------------------------------------
extern "C" {
#ifndef XR_META_environment_depth
#define XR_META_environment_depth 1
XR_DEFINE_HANDLE(XrEnvironmentDepthProviderMETA)
XR_DEFINE_HANDLE(XrEnvironmentDepthSwapchainMETA)
#define XR_META_environment_depth_SPEC_VERSION 1
#define XR_META_ENVIRONMENT_DEPTH_EXTENSION_NAME "XR_META_environment_depth"
static const XrStructureType XR_TYPE_ENVIRONMENT_DEPTH_PROVIDER_CREATE_INFO_META = (XrStructureType)1000291000;
static const XrStructureType XR_TYPE_ENVIRONMENT_DEPTH_SWAPCHAIN_CREATE_INFO_META = (XrStructureType)1000291001;
static const XrStructureType XR_TYPE_ENVIRONMENT_DEPTH_SWAPCHAIN_STATE_META = (XrStructureType)1000291002;
static const XrStructureType XR_TYPE_ENVIRONMENT_DEPTH_IMAGE_ACQUIRE_INFO_META = (XrStructureType)1000291003;
static const XrStructureType XR_TYPE_ENVIRONMENT_DEPTH_IMAGE_VIEW_META = (XrStructureType)1000291004;
static const XrStructureType XR_TYPE_ENVIRONMENT_DEPTH_IMAGE_META = (XrStructureType)1000291005;
static const XrStructureType XR_TYPE_ENVIRONMENT_DEPTH_HAND_REMOVAL_SET_INFO_META = (XrStructureType)1000291006;
static const XrStructureType XR_TYPE_SYSTEM_ENVIRONMENT_DEPTH_PROPERTIES_META = (XrStructureType)1000291007;
static const XrResult XR_ENVIRONMENT_DEPTH_NOT_AVAILABLE_META = (XrResult)1000291000;  // a success code: no image yet
typedef XrFlags64 XrEnvironmentDepthProviderCreateFlagsMETA;
typedef XrFlags64 XrEnvironmentDepthSwapchainCreateFlagsMETA;
typedef struct XrEnvironmentDepthProviderCreateInfoMETA {
    XrStructureType type;
    const void* XR_MAY_ALIAS next;
    XrEnvironmentDepthProviderCreateFlagsMETA createFlags;
} XrEnvironmentDepthProviderCreateInfoMETA;
typedef struct XrEnvironmentDepthSwapchainCreateInfoMETA {
    XrStructureType type;
    const void* XR_MAY_ALIAS next;
    XrEnvironmentDepthSwapchainCreateFlagsMETA createFlags;
} XrEnvironmentDepthSwapchainCreateInfoMETA;
typedef struct XrEnvironmentDepthSwapchainStateMETA {
    XrStructureType type;
    void* XR_MAY_ALIAS next;
    uint32_t width;
    uint32_t height;
} XrEnvironmentDepthSwapchainStateMETA;
typedef struct XrEnvironmentDepthImageAcquireInfoMETA {
    XrStructureType type;
    const void* XR_MAY_ALIAS next;
    XrSpace space;
    XrTime displayTime;
} XrEnvironmentDepthImageAcquireInfoMETA;
typedef struct XrEnvironmentDepthImageViewMETA {
    XrStructureType type;
    const void* XR_MAY_ALIAS next;
    XrFovf fov;
    XrPosef pose;
} XrEnvironmentDepthImageViewMETA;
typedef struct XrEnvironmentDepthImageMETA {
    XrStructureType type;
    const void* XR_MAY_ALIAS next;
    uint32_t swapchainIndex;
    float nearZ;
    float farZ;
    XrEnvironmentDepthImageViewMETA views[2];
} XrEnvironmentDepthImageMETA;
typedef struct XrEnvironmentDepthHandRemovalSetInfoMETA {
    XrStructureType type;
    const void* XR_MAY_ALIAS next;
    XrBool32 enabled;
} XrEnvironmentDepthHandRemovalSetInfoMETA;
typedef struct XrSystemEnvironmentDepthPropertiesMETA {
    XrStructureType type;
    void* XR_MAY_ALIAS next;
    XrBool32 supportsEnvironmentDepth;
    XrBool32 supportsHandRemoval;
} XrSystemEnvironmentDepthPropertiesMETA;
typedef XrResult(XRAPI_PTR* PFN_xrCreateEnvironmentDepthProviderMETA)(XrSession session, const XrEnvironmentDepthProviderCreateInfoMETA* createInfo,
                                                                      XrEnvironmentDepthProviderMETA* environmentDepthProvider);
typedef XrResult(XRAPI_PTR* PFN_xrDestroyEnvironmentDepthProviderMETA)(XrEnvironmentDepthProviderMETA environmentDepthProvider);
typedef XrResult(XRAPI_PTR* PFN_xrStartEnvironmentDepthProviderMETA)(XrEnvironmentDepthProviderMETA environmentDepthProvider);
typedef XrResult(XRAPI_PTR* PFN_xrStopEnvironmentDepthProviderMETA)(XrEnvironmentDepthProviderMETA environmentDepthProvider);
typedef XrResult(XRAPI_PTR* PFN_xrCreateEnvironmentDepthSwapchainMETA)(XrEnvironmentDepthProviderMETA environmentDepthProvider,
                                                                       const XrEnvironmentDepthSwapchainCreateInfoMETA* createInfo,
                                                                       XrEnvironmentDepthSwapchainMETA* swapchain);
typedef XrResult(XRAPI_PTR* PFN_xrDestroyEnvironmentDepthSwapchainMETA)(XrEnvironmentDepthSwapchainMETA swapchain);
typedef XrResult(XRAPI_PTR* PFN_xrEnumerateEnvironmentDepthSwapchainImagesMETA)(XrEnvironmentDepthSwapchainMETA swapchain, uint32_t imageCapacityInput,
                                                                                uint32_t* imageCountOutput, XrSwapchainImageBaseHeader* images);
typedef XrResult(XRAPI_PTR* PFN_xrGetEnvironmentDepthSwapchainStateMETA)(XrEnvironmentDepthSwapchainMETA swapchain,
                                                                         XrEnvironmentDepthSwapchainStateMETA* state);
typedef XrResult(XRAPI_PTR* PFN_xrAcquireEnvironmentDepthImageMETA)(XrEnvironmentDepthProviderMETA environmentDepthProvider,
                                                                    const XrEnvironmentDepthImageAcquireInfoMETA* acquireInfo,
                                                                    XrEnvironmentDepthImageMETA* environmentDepthImage);
typedef XrResult(XRAPI_PTR* PFN_xrSetEnvironmentDepthHandRemovalMETA)(XrEnvironmentDepthProviderMETA environmentDepthProvider,
                                                                      const XrEnvironmentDepthHandRemovalSetInfoMETA* setInfo);
#endif
}  // extern "C"
