// The graphics part of the headset mode (hello_xr's split): the eyes' image, one swapchain with both
// eyes side by side at the runtime's recommended size, in a format with 8-bit alpha (the slider's
// edge lives in alpha), and a depth buffer of the program's own.
#pragma once

#include "openxr_gl.h"

#include <vector>

namespace mrc::xr {

struct EyeTarget {
    XrSwapchain swapchain = XR_NULL_HANDLE;
    std::vector<XrSwapchainImageOpenGLKHR> images;
    GLuint fbo = 0, depth = 0;
    int eye_width = 0, height = 0;
};

// In the application's current context; throws XrFailure when the runtime has no such format.
EyeTarget makeEyeTarget(XrInstance instance, XrSession session, int eye_width, int height);
void destroyEyeTarget(EyeTarget& target);  // the GL objects (the swapchain goes with the session)

}  // namespace mrc::xr
