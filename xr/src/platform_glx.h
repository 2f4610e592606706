// The platform part of the headset mode on Linux (hello_xr's split: platform, graphics,
// program): an X display and an OpenGL 4.5 core context made current on a small pbuffer. The
// application draws only into swapchain images, so it needs no window of its own; the runtime
// shows the headset's view (our simulator opens a desktop window for it).
#pragma once

#include "openxr_gl.h"

namespace mrc::xr {

class GlxPlatform {
public:
    using GraphicsBinding = XrGraphicsBindingOpenGLXlibKHR;
    GlxPlatform();  // throws std::runtime_error saying what is missing (no X display, no GL 4.5)
    ~GlxPlatform();
    GlxPlatform(const GlxPlatform&) = delete;
    GlxPlatform& operator=(const GlxPlatform&) = delete;
    GraphicsBinding binding() const;
    void processMessages() {}  // no window: signals (SIGTERM, SIGINT) ask the session to stop

private:
    Display* display_ = nullptr;
    GLXFBConfig config_ = nullptr;
    GLXContext context_ = nullptr;
    GLXPbuffer pbuffer_ = 0;
};

}  // namespace mrc::xr
