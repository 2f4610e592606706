#include "gl_binding.h"

namespace mrc::xrsim {

namespace {

// ---- EGL (XR_MNDX_egl_enable): a surfaceless context of the runtime's own -----------------

class EglBinding final : public GlBinding {
public:
    explicit EglBinding(const XrGraphicsBindingEGLMNDX& b) : display_(b.display), app_context_(b.context) {
        if (!b.getProcAddress || b.display == EGL_NO_DISPLAY || b.context == EGL_NO_CONTEXT)
            throw GlBindingError(XR_ERROR_GRAPHICS_DEVICE_INVALID,
                                 "XrGraphicsBindingEGLMNDX needs getProcAddress, a display and a context");
        EGLint config_id = 0;
        if (!eglQueryContext(display_, app_context_, EGL_CONFIG_ID, &config_id))
            throw GlBindingError(XR_ERROR_GRAPHICS_DEVICE_INVALID, "XrGraphicsBindingEGLMNDX: the context is not one of the display's");
        const EGLenum api = eglQueryAPI();
        eglBindAPI(EGL_OPENGL_API);
        for (const int minor : {5, 3}) {
            const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, minor,
                                         EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
            context_ = eglCreateContext(display_, b.config, app_context_, attributes);
            if (context_ != EGL_NO_CONTEXT) break;
        }
        eglBindAPI(api);
        if (context_ == EGL_NO_CONTEXT)
            throw GlBindingError(XR_ERROR_GRAPHICS_DEVICE_INVALID,
                                 "cannot create an OpenGL 4.3+ context sharing with the application's (EGL error " +
                                     std::to_string(eglGetError()) + ")");
    }
    ~EglBinding() override {
        if (eglGetCurrentContext() == context_) eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display_, context_);
    }

    class EglScope final : public Scope {
    public:
        EglScope(EGLDisplay display, EGLContext context)
            : display_(eglGetCurrentDisplay()), draw_(eglGetCurrentSurface(EGL_DRAW)), read_(eglGetCurrentSurface(EGL_READ)),
              context_(eglGetCurrentContext()), api_(eglQueryAPI()) {
            eglBindAPI(EGL_OPENGL_API);
            if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
                throw GlBindingError(XR_ERROR_RUNTIME_FAILURE, "eglMakeCurrent of the runtime's context failed");
        }
        ~EglScope() override {
            if (context_ != EGL_NO_CONTEXT) eglMakeCurrent(display_, draw_, read_, context_);
            else eglMakeCurrent(eglGetCurrentDisplay(), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            eglBindAPI(api_);
        }

    private:
        EGLDisplay display_;
        EGLSurface draw_, read_;
        EGLContext context_;
        EGLenum api_;
    };

    std::unique_ptr<Scope> useRuntimeContext() override { return std::make_unique<EglScope>(display_, context_); }
    bool applicationContextCurrent() const override { return eglGetCurrentContext() == app_context_; }
    std::string name() const override { return "EGL"; }

private:
    EGLDisplay display_;
    EGLContext app_context_;
    EGLContext context_ = EGL_NO_CONTEXT;
};

// ---- GLX (XR_KHR_opengl_enable, Xlib): a context of the runtime's own on a small pbuffer -------

class GlxBinding final : public GlBinding {
public:
    explicit GlxBinding(const XrGraphicsBindingOpenGLXlibKHR& b) : display_(b.xDisplay), app_context_(b.glxContext) {
        if (!display_ || !app_context_)
            throw GlBindingError(XR_ERROR_GRAPHICS_DEVICE_INVALID, "XrGraphicsBindingOpenGLXlibKHR needs xDisplay and glxContext");
        config_ = b.glxFBConfig;
        int config_id = 0;
        if (glXQueryContext(display_, app_context_, GLX_FBCONFIG_ID, &config_id) != 0)
            throw GlBindingError(XR_ERROR_GRAPHICS_DEVICE_INVALID, "XrGraphicsBindingOpenGLXlibKHR: glxContext is not a context of xDisplay");
        if (!config_) {  // Qt and SDL applications often leave it out; the context knows it
            const int attributes[] = {GLX_FBCONFIG_ID, config_id, 0};
            int count = 0;
            GLXFBConfig* configs = glXChooseFBConfig(display_, DefaultScreen(display_), attributes, &count);
            if (configs && count > 0) config_ = configs[0];
            if (configs) XFree(configs);
            if (!config_) throw GlBindingError(XR_ERROR_GRAPHICS_DEVICE_INVALID, "no GLXFBConfig for the application's context");
        }
        if (epoxy_has_glx_extension(display_, DefaultScreen(display_), "GLX_ARB_create_context_profile")) {
            for (const int minor : {5, 3}) {
                const int attributes[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 4, GLX_CONTEXT_MINOR_VERSION_ARB, minor,
                                          GLX_CONTEXT_PROFILE_MASK_ARB, GLX_CONTEXT_CORE_PROFILE_BIT_ARB, 0};
                context_ = glXCreateContextAttribsARB(display_, config_, app_context_, True, attributes);
                if (context_) break;
            }
        }
        if (!context_) context_ = glXCreateNewContext(display_, config_, GLX_RGBA_TYPE, app_context_, True);
        if (!context_) throw GlBindingError(XR_ERROR_GRAPHICS_DEVICE_INVALID, "cannot create a GLX context sharing with the application's");
        const int pbuffer_attributes[] = {GLX_PBUFFER_WIDTH, 16, GLX_PBUFFER_HEIGHT, 16, 0};
        pbuffer_ = glXCreatePbuffer(display_, config_, pbuffer_attributes);
        drawable_ = pbuffer_ ? pbuffer_ : b.glxDrawable;  // a config without pbuffers: the application's drawable
        if (!drawable_) throw GlBindingError(XR_ERROR_GRAPHICS_DEVICE_INVALID, "no GLX drawable for the runtime's context");
    }
    ~GlxBinding() override {
        if (glXGetCurrentContext() == context_) glXMakeContextCurrent(display_, 0, 0, nullptr);
        glXDestroyContext(display_, context_);
        if (pbuffer_) glXDestroyPbuffer(display_, pbuffer_);
    }

    class GlxScope final : public Scope {
    public:
        GlxScope(Display* display, GLXDrawable drawable, GLXContext context)
            : display_(glXGetCurrentDisplay()), draw_(glXGetCurrentDrawable()), read_(glXGetCurrentReadDrawable()),
              context_(glXGetCurrentContext()), own_display_(display) {
            if (!glXMakeContextCurrent(display, drawable, drawable, context))
                throw GlBindingError(XR_ERROR_RUNTIME_FAILURE, "glXMakeContextCurrent of the runtime's context failed");
        }
        ~GlxScope() override {
            if (context_) glXMakeContextCurrent(display_, draw_, read_, context_);
            else glXMakeContextCurrent(own_display_, 0, 0, nullptr);
        }

    private:
        Display* display_;
        GLXDrawable draw_, read_;
        GLXContext context_;
        Display* own_display_;
    };

    std::unique_ptr<Scope> useRuntimeContext() override { return std::make_unique<GlxScope>(display_, drawable_, context_); }
    std::unique_ptr<Scope> useRuntimeContextOn(unsigned long window) override {
        return std::make_unique<GlxScope>(display_, static_cast<GLXDrawable>(window), context_);
    }
    bool applicationContextCurrent() const override { return glXGetCurrentContext() == app_context_; }
    std::string name() const override { return "GLX"; }
    Display* xDisplay() const override { return display_; }
    GLXFBConfig fbConfig() const override { return config_; }

private:
    Display* display_;
    GLXContext app_context_;
    GLXFBConfig config_ = nullptr;
    GLXContext context_ = nullptr;
    GLXPbuffer pbuffer_ = 0;
    GLXDrawable drawable_ = 0;
};

}  // namespace

std::unique_ptr<GlBinding> makeGlxBinding(const XrGraphicsBindingOpenGLXlibKHR& binding) {
    return std::make_unique<GlxBinding>(binding);
}
std::unique_ptr<GlBinding> makeEglBinding(const XrGraphicsBindingEGLMNDX& binding) {
    return std::make_unique<EglBinding>(binding);
}

}  // namespace mrc::xrsim
