#include "openxr_util.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <vector>

namespace mrc::xr {

std::string resultName(XrInstance instance, XrResult r) {
    char name[XR_MAX_RESULT_STRING_SIZE] = "";
    if (!instance || XR_FAILED(xrResultToString(instance, r, name))) std::snprintf(name, sizeof name, "XrResult %d", r);
    return name;
}

void check(XrInstance instance, XrResult r, const char* what) {
    if (XR_FAILED(r)) throw XrFailure(std::string(what) + ": " + resultName(instance, r), r);
}

bool offered(const char* extension) {
    uint32_t count = 0;
    if (XR_FAILED(xrEnumerateInstanceExtensionProperties(nullptr, 0, &count, nullptr))) return false;
    std::vector<XrExtensionProperties> list(count, {XR_TYPE_EXTENSION_PROPERTIES});
    xrEnumerateInstanceExtensionProperties(nullptr, count, &count, list.data());
    return std::any_of(list.begin(), list.end(), [&](const auto& e) { return std::strcmp(e.extensionName, extension) == 0; });
}

Eigen::Isometry3d isometry(const XrPosef& p) {
    Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
    m.linear() = Eigen::Quaterniond(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z).normalized().toRotationMatrix();
    m.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
    return m;
}

nlohmann::json poseJson(const Eigen::Isometry3d& m) {
    const Eigen::Quaterniond q(m.rotation());
    return {{"position", {m.translation().x(), m.translation().y(), m.translation().z()}}, {"orientation", {q.x(), q.y(), q.z(), q.w()}}};
}


std::string uuidText(const XrUuidEXT& u) {
    char s[37];
    std::snprintf(s, sizeof s, "%02x%02x%02x%02x-%02x%02x-%02x%02x-%02x%02x-%02x%02x%02x%02x%02x%02x", u.data[0], u.data[1], u.data[2],
                  u.data[3], u.data[4], u.data[5], u.data[6], u.data[7], u.data[8], u.data[9], u.data[10], u.data[11], u.data[12],
                  u.data[13], u.data[14], u.data[15]);
    return s;
}

bool uuidFromText(const std::string& text, XrUuidEXT& u) {
    std::string hex;
    for (char c : text)
        if (c != '-') hex += c;
    if (hex.size() != 32) return false;
    for (int i = 0; i < 16; ++i) {
        try {
            u.data[i] = static_cast<uint8_t>(std::stoi(hex.substr(2 * i, 2), nullptr, 16));
        } catch (const std::exception&) {
            return false;
        }
    }
    return true;
}

}  // namespace mrc::xr
