// Helpers every entry point uses: the runtime lock, handle lookup with the specification's
// errors, structure-type checks and the two-call idiom of xrEnumerate* and string outputs.
#pragma once

#include "compositor.h"
#include "objects.h"

#include <cstring>
#include <string>
#include <vector>

namespace mrc::xrsim {

#define MRC_XR_LOCK std::lock_guard<std::recursive_mutex> mrc_xr_lock(::mrc::xrsim::runtime().mutex)

// Looks a handle up; on failure returns XR_ERROR_HANDLE_INVALID from the calling function.
#define MRC_XR_GET(Type, var, handle, kind)                                                 \
    Type* var = ::mrc::xrsim::runtime().registry.get<Type>(::mrc::xrsim::id(handle), kind); \
    if (!var) return XR_ERROR_HANDLE_INVALID

#define MRC_XR_CHECK_TYPE(ptr, expected) \
    if (!(ptr)) return XR_ERROR_VALIDATION_FAILURE; \
    if ((ptr)->type != (expected)) return XR_ERROR_VALIDATION_FAILURE

// The two-call idiom (specification 2.11): capacity 0 asks for the count.
template <class T>
XrResult fillArray(std::uint32_t capacity, std::uint32_t* count, T* out, const std::vector<T>& items) {
    if (!count) return XR_ERROR_VALIDATION_FAILURE;
    *count = static_cast<std::uint32_t>(items.size());
    if (capacity == 0) return XR_SUCCESS;
    if (capacity < items.size()) return XR_ERROR_SIZE_INSUFFICIENT;
    if (!out) return XR_ERROR_VALIDATION_FAILURE;
    for (std::size_t i = 0; i < items.size(); ++i) out[i] = items[i];
    return XR_SUCCESS;
}

inline XrResult fillString(std::uint32_t capacity, std::uint32_t* count, char* out, const std::string& s) {
    if (!count) return XR_ERROR_VALIDATION_FAILURE;
    *count = static_cast<std::uint32_t>(s.size() + 1);
    if (capacity == 0) return XR_SUCCESS;
    if (capacity < s.size() + 1) return XR_ERROR_SIZE_INSUFFICIENT;
    if (!out) return XR_ERROR_VALIDATION_FAILURE;
    std::memcpy(out, s.c_str(), s.size() + 1);
    return XR_SUCCESS;
}

// Finds a structure of `type` in a next chain.
template <class T>
const T* findInChain(const void* next, XrStructureType type) {
    for (auto* p = static_cast<const XrBaseInStructure*>(next); p; p = p->next)
        if (p->type == type) return reinterpret_cast<const T*>(p);
    return nullptr;
}
template <class T>
T* findInChainOut(void* next, XrStructureType type) {
    for (auto* p = static_cast<XrBaseOutStructure*>(next); p; p = p->next)
        if (p->type == type) return reinterpret_cast<T*>(p);
    return nullptr;
}

bool validPose(const XrPosef& pose);  // finite, unit quaternion (within 1 %)
Eigen::Isometry3d toIsometry(const XrPosef& pose);
XrPosef toPosef(const Eigen::Isometry3d& m);

// The time now on the runtime's clock (CLOCK_MONOTONIC, ns), the clock of every XrTime it gives.
XrTime nowNs();

// Session helpers other files use.
void setSessionState(Session& session, XrSessionState state);
// The eyes' poses in STAGE and their fields of view, from the head where it is this frame.
std::array<EyeView, 2> eyeViews(const Session& session);
// A space's pose in STAGE now; false when it is not tracked (an unbound action, a lost controller).
bool spaceInStage(const Space& space, Eigen::Isometry3d& pose);

}  // namespace mrc::xrsim
