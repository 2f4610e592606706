// Small helpers every OpenXR program part uses: results as text and as exceptions, extension
// functions by name, what the runtime offers, poses as Eigen transforms and JSON, UUIDs as text.
#pragma once

#include "openxr_extensions.h"
#include "openxr_gl.h"

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>

namespace mrc::xr {

struct XrFailure : std::runtime_error {
    XrFailure(const std::string& what, XrResult r) : std::runtime_error(what), result(r) {}
    XrResult result;
};

std::string resultName(XrInstance instance, XrResult r);
// Throws XrFailure("what: XR_ERROR_...") when r is a failure.
void check(XrInstance instance, XrResult r, const char* what);

template <class F>
F function(XrInstance instance, const char* name) {
    PFN_xrVoidFunction f = nullptr;
    check(instance, xrGetInstanceProcAddr(instance, name, &f), name);
    return reinterpret_cast<F>(f);
}

bool offered(const char* extension);  // the active runtime lists it
Eigen::Isometry3d isometry(const XrPosef& pose);
nlohmann::json poseJson(const Eigen::Isometry3d& pose);  // {"position": [..], "orientation": [x, y, z, w]}
std::string uuidText(const XrUuidEXT& uuid);             // 8-4-4-4-12 lower-case hex
bool uuidFromText(const std::string& text, XrUuidEXT& uuid);

}  // namespace mrc::xr
