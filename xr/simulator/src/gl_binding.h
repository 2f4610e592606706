// The application's OpenGL binding (GLX through XR_KHR_opengl_enable, or EGL through
// XR_MNDX_egl_enable) and a context of the runtime's own in the same share group: swapchain
// textures are made there (so the application sees them), and the compositor draws there. Every
// runtime GL call runs inside a ContextScope, which makes the runtime context current on the
// calling thread and restores the application's current context afterwards.
#pragma once

#include "openxr_includes.h"

#include <memory>
#include <stdexcept>
#include <string>

namespace mrc::xrsim {

class GlBinding {
public:
    virtual ~GlBinding() = default;
    class Scope {
    public:
        virtual ~Scope() = default;
    };
    [[nodiscard]] virtual std::unique_ptr<Scope> useRuntimeContext() = 0;
    // True when the application's context is current on this thread (fences go there).
    virtual bool applicationContextCurrent() const = 0;
    virtual std::string name() const = 0;  // "GLX" or "EGL"
    // The X display for the desktop window (GLX only); nullptr otherwise.
    virtual Display* xDisplay() const { return nullptr; }
    virtual GLXFBConfig fbConfig() const { return nullptr; }
    // Makes the runtime context current on `window` (GLX) for presenting; restores on scope end.
    virtual std::unique_ptr<Scope> useRuntimeContextOn(unsigned long /*window*/) { return useRuntimeContext(); }
};

// Both throw GlBindingError with what is wrong with the binding.
struct GlBindingError : std::runtime_error {
    GlBindingError(XrResult r, const std::string& what) : std::runtime_error(what), result(r) {}
    XrResult result;
};
std::unique_ptr<GlBinding> makeGlxBinding(const XrGraphicsBindingOpenGLXlibKHR& binding);
std::unique_ptr<GlBinding> makeEglBinding(const XrGraphicsBindingEGLMNDX& binding);

}  // namespace mrc::xrsim
