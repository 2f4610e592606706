// The two symbols the shared library exports: the loader's negotiation entry point and
// xrGetInstanceProcAddr, which answers from the list in entry_points.h. Functions of an extension
// the instance did not enable are XR_ERROR_FUNCTION_UNSUPPORTED, as the specification says.
#include "api_common.h"
#include "entry_points.h"
#include "loader_negotiation.h"

#include <cstring>

namespace mrc::xrsim {

namespace {

struct Entry {
    const char* name;
    PFN_xrVoidFunction function;
    const char* extension;  // nullptr for core functions
};

const std::vector<Entry>& table() {
    static const std::vector<Entry> entries = [] {
        std::vector<Entry> e;
#define MRC_XR_CORE_ENTRY(name) e.push_back({#name, reinterpret_cast<PFN_xrVoidFunction>(&api::name), nullptr});
#define MRC_XR_EXT_ENTRY(name, extension) e.push_back({#name, reinterpret_cast<PFN_xrVoidFunction>(&api::name), extension});
        MRC_XR_CORE_FUNCTIONS(MRC_XR_CORE_ENTRY)
        MRC_XR_EXTENSION_FUNCTIONS(MRC_XR_EXT_ENTRY)
#undef MRC_XR_CORE_ENTRY
#undef MRC_XR_EXT_ENTRY
        return e;
    }();
    return entries;
}

}  // namespace

namespace api {

XrResult xrGetInstanceProcAddr(XrInstance instance, const char* name, PFN_xrVoidFunction* function) {
    MRC_XR_LOCK;
    if (!name || !function) return XR_ERROR_VALIDATION_FAILURE;
    *function = nullptr;
    // Without an instance only these three may be asked for (specification 3.2).
    if (instance == XR_NULL_HANDLE) {
        for (const char* allowed : {"xrEnumerateInstanceExtensionProperties", "xrEnumerateApiLayerProperties", "xrCreateInstance"})
            if (std::strcmp(name, allowed) == 0)
                for (const Entry& e : table())
                    if (std::strcmp(e.name, name) == 0) {
                        *function = e.function;
                        return XR_SUCCESS;
                    }
        return XR_ERROR_HANDLE_INVALID;
    }
    const Instance* inst = runtime().registry.get<Instance>(id(instance), Kind::Instance);
    if (!inst) return XR_ERROR_HANDLE_INVALID;
    for (const Entry& e : table()) {
        if (std::strcmp(e.name, name) != 0) continue;
        bool enabled = !e.extension || inst->enabled(e.extension);
        // xrGetOpenGLGraphicsRequirementsKHR serves XR_MNDX_egl_enable too (its specification says so).
        if (!enabled && std::strcmp(name, "xrGetOpenGLGraphicsRequirementsKHR") == 0)
            enabled = inst->enabled(XR_MNDX_EGL_ENABLE_EXTENSION_NAME);
        if (!enabled) return XR_ERROR_FUNCTION_UNSUPPORTED;
        *function = e.function;
        return XR_SUCCESS;
    }
    return XR_ERROR_FUNCTION_UNSUPPORTED;
}

}  // namespace api
}  // namespace mrc::xrsim

extern "C" __attribute__((visibility("default"))) XrResult xrNegotiateLoaderRuntimeInterface(const XrNegotiateLoaderInfo* loader,
                                                                                          XrNegotiateRuntimeRequest* request) {
    if (!loader || !request || loader->structType != XR_LOADER_INTERFACE_STRUCT_LOADER_INFO ||
        loader->structVersion != XR_LOADER_INFO_STRUCT_VERSION || loader->structSize != sizeof(XrNegotiateLoaderInfo) ||
        request->structType != XR_LOADER_INTERFACE_STRUCT_RUNTIME_REQUEST || request->structVersion != XR_RUNTIME_INFO_STRUCT_VERSION ||
        request->structSize != sizeof(XrNegotiateRuntimeRequest))
        return XR_ERROR_INITIALIZATION_FAILED;
    if (loader->minInterfaceVersion > XR_CURRENT_LOADER_RUNTIME_VERSION || loader->maxInterfaceVersion < XR_CURRENT_LOADER_RUNTIME_VERSION)
        return XR_ERROR_INITIALIZATION_FAILED;
    // The runtime implements OpenXR 1.0; a loader that only takes 1.1 or later cannot use it.
    if (XR_VERSION_MAJOR(loader->minApiVersion) > 1 || XR_VERSION_MAJOR(loader->maxApiVersion) < 1)
        return XR_ERROR_INITIALIZATION_FAILED;
    request->runtimeInterfaceVersion = XR_CURRENT_LOADER_RUNTIME_VERSION;
    request->runtimeApiVersion = XR_MAKE_VERSION(1, 0, 20);
    request->getInstanceProcAddr = &mrc::xrsim::api::xrGetInstanceProcAddr;
    return XR_SUCCESS;
}
