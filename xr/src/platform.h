// The headset mode's platform for this build: GlxPlatform on Linux, WglPlatform on Windows. Both
// make an OpenGL 4.5 core context current, give the OpenXR graphics binding for it
// (Platform::GraphicsBinding), and handle the window system's messages once a frame.
#pragma once

#ifdef _WIN32
#include "platform_wgl.h"
namespace mrc::xr {
using Platform = WglPlatform;
}
#else
#include "platform_glx.h"
namespace mrc::xr {
using Platform = GlxPlatform;
}
#endif
