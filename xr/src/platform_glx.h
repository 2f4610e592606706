// The platform part of the headset mode on Linux (hello_xr's split: platform, graphics,
// program): an X display and an OpenGL 4.5 core context made current on a small pbuffer. The
// application draws only into swapchain images, so it needs no window of its own; the runtime
// shows the headset's view (our simulator opens a desktop window for it).
#pragma once

#ifndef XR_USE_GRAPHICS_API_OPENGL
#define XR_USE_GRAPHICS_API_OPENGL
#endif
#ifndef XR_USE_PLATFORM_XLIB
#define XR_USE_PLATFORM_XLIB
#endif
#include <epoxy/gl.h>
#include <epoxy/glx.h>
#include <openxr/openxr.h>
#include <openxr/openxr_platform.h>
#undef None
#undef Bool
#undef Status
#undef Success
#undef Always

namespace mrc::xr {

class GlxPlatform {
public:
    GlxPlatform();  // throws std::runtime_error saying what is missing (no X display, no GL 4.5)
    ~GlxPlatform();
    GlxPlatform(const GlxPlatform&) = delete;
    GlxPlatform& operator=(const GlxPlatform&) = delete;
    XrGraphicsBindingOpenGLXlibKHR binding() const;

private:
    Display* display_ = nullptr;
    GLXFBConfig config_ = nullptr;
    GLXContext context_ = nullptr;
    GLXPbuffer pbuffer_ = 0;
};

}  // namespace mrc::xr
