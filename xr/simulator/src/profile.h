// What each profile offers an application: instance extensions, environment blend modes and the
// display it simulates. Only extensions the simulator implements are ever listed.
#pragma once

#include "openxr_includes.h"
#include "settings.h"

#include <string>
#include <vector>

namespace mrc::xrsim {

constexpr XrSystemId kSystemId = 1;
constexpr std::uint32_t kMaxLayerCount = 16;  // the specification's minimum
constexpr std::uint32_t kMaxImageSize = 8192;  // room for both Quest 3 eyes side by side (2 x 2064)

std::vector<XrExtensionProperties> extensionsOf(Profile profile);
bool offersExtension(Profile profile, const std::string& name);
std::vector<XrEnvironmentBlendMode> blendModesOf(Profile profile);
// Quest 3's per-eye field of view, approximately (published as 110° x 96° for both eyes; the
// eyes' fields are mirror images, wider towards the temple).
XrFovf eyeFov(int eye);

}  // namespace mrc::xrsim
