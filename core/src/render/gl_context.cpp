#include "mrc/render/gl_context.h"

#include "mrc/util/error.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

namespace mrc::render {

struct HeadlessGlContext::Impl {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
};

namespace {

std::string eglErrorText(const char* what) {
    char buffer[96];
    std::snprintf(buffer, sizeof buffer, "%s failed (EGL error 0x%04x)", what, static_cast<unsigned>(eglGetError()));
    return buffer;
}

}  // namespace

HeadlessGlContext::HeadlessGlContext() : impl_(std::make_unique<Impl>()) {
    if (!epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless") &&
        !epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_platform_base"))
        throw Error("headless OpenGL: EGL has no surfaceless platform (install libegl-mesa0)");
    impl_->display = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (impl_->display == EGL_NO_DISPLAY || !eglInitialize(impl_->display, &major, &minor))
        throw Error("headless OpenGL: " + eglErrorText("eglInitialize on the surfaceless platform"));
    if (!eglBindAPI(EGL_OPENGL_API)) throw Error("headless OpenGL: " + eglErrorText("eglBindAPI(OpenGL)"));
    for (const int minor_version : {5, 3}) {  // 4.5 first; 4.3 has everything the renderer needs
        const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, minor_version,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
        impl_->context = eglCreateContext(impl_->display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
        if (impl_->context != EGL_NO_CONTEXT) break;
    }
    if (impl_->context == EGL_NO_CONTEXT) {
        const std::string reason = eglErrorText("creating an OpenGL 4.3+ core context");
        eglTerminate(impl_->display);
        throw Error("headless OpenGL: " + reason);
    }
    makeCurrent();
}

HeadlessGlContext::~HeadlessGlContext() {
    eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(impl_->display, impl_->context);
    eglTerminate(impl_->display);
}

void HeadlessGlContext::makeCurrent() {
    if (!eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, impl_->context))
        throw Error("headless OpenGL: " + eglErrorText("eglMakeCurrent"));
}

std::string HeadlessGlContext::renderer() const { return reinterpret_cast<const char*>(glGetString(GL_RENDERER)); }
std::string HeadlessGlContext::version() const { return reinterpret_cast<const char*>(glGetString(GL_VERSION)); }

}  // namespace mrc::render
