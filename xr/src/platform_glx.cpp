#include "platform_glx.h"

#include <stdexcept>

namespace mrc::xr {

GlxPlatform::GlxPlatform() {
    display_ = XOpenDisplay(nullptr);
    if (!display_) throw std::runtime_error("no X display (set DISPLAY, or run under xvfb-run)");
    const int attributes[] = {GLX_DRAWABLE_TYPE, GLX_PBUFFER_BIT | GLX_WINDOW_BIT, GLX_RENDER_TYPE, GLX_RGBA_BIT, GLX_RED_SIZE, 8,
                              GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8, GLX_ALPHA_SIZE, 8, GLX_DOUBLEBUFFER, True, 0};
    int count = 0;
    GLXFBConfig* configs = glXChooseFBConfig(display_, DefaultScreen(display_), attributes, &count);
    if (!configs || count == 0) throw std::runtime_error("the X display has no 8-bit RGBA GLX configuration");
    config_ = configs[0];
    XFree(configs);
    const int context_attributes[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 4, GLX_CONTEXT_MINOR_VERSION_ARB, 5, GLX_CONTEXT_PROFILE_MASK_ARB,
                                      GLX_CONTEXT_CORE_PROFILE_BIT_ARB, 0};
    context_ = glXCreateContextAttribsARB(display_, config_, nullptr, True, context_attributes);
    if (!context_) throw std::runtime_error("cannot create an OpenGL 4.5 core context on the X display");
    const int pbuffer_attributes[] = {GLX_PBUFFER_WIDTH, 16, GLX_PBUFFER_HEIGHT, 16, 0};
    pbuffer_ = glXCreatePbuffer(display_, config_, pbuffer_attributes);
    if (!glXMakeContextCurrent(display_, pbuffer_, pbuffer_, context_)) throw std::runtime_error("glXMakeContextCurrent failed");
}

GlxPlatform::~GlxPlatform() {
    if (!display_) return;
    glXMakeContextCurrent(display_, 0, 0, nullptr);
    if (context_) glXDestroyContext(display_, context_);
    if (pbuffer_) glXDestroyPbuffer(display_, pbuffer_);
    XCloseDisplay(display_);
}

XrGraphicsBindingOpenGLXlibKHR GlxPlatform::binding() const {
    XrGraphicsBindingOpenGLXlibKHR b{XR_TYPE_GRAPHICS_BINDING_OPENGL_XLIB_KHR};
    b.xDisplay = display_;
    b.glxFBConfig = config_;
    b.glxDrawable = pbuffer_;
    b.glxContext = context_;
    if (XVisualInfo* visual = glXGetVisualFromFBConfig(display_, config_)) {
        b.visualid = static_cast<uint32_t>(visual->visualid);
        XFree(visual);
    }
    return b;
}

}  // namespace mrc::xr
