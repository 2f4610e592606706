// The small heads-up panel in front of the user: which reconstruction is shown (its study letter,
// A, B, ..., its file name), the slider's mode, and any problem worth knowing in the headset (no
// passthrough, an anchor not found). A quad layer in VIEW space, its image redrawn only when the
// text changes (OpenCV's Hershey font: ASCII; other characters show as '?').
#pragma once

#include "quad_swapchain.h"

#include <openxr/openxr.h>

#include <string>
#include <vector>

namespace mrc::xr {

class Hud {
public:
    static constexpr int kWidthPx = 768, kHeightPx = 160;
    static constexpr float kWidthM = 0.5f, kHeightM = 0.104f;  // 0.8 m ahead: about 35° wide
    // In the application's current GL context; throws std::runtime_error on an OpenXR failure.
    Hud(XrInstance instance, XrSession session, XrSpace view_space);
    void setLines(const std::vector<std::string>& lines);  // redraws when they changed
    const XrCompositionLayerBaseHeader* layer();            // nullptr until the first drawing
    const std::vector<std::string>& lines() const { return lines_; }

private:
    QuadSwapchain swapchain_;
    XrCompositionLayerQuad quad_{XR_TYPE_COMPOSITION_LAYER_QUAD};
    std::vector<std::string> lines_;
    bool drawn_ = false;
};

}  // namespace mrc::xr
