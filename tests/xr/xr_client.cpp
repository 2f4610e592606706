#include "xr_client.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <thread>

namespace mrc::xrtest {

namespace {

void check(XrResult r, const char* what) {
    if (XR_FAILED(r)) throw std::runtime_error(std::string(what) + " failed: " + std::to_string(r));
}

void setOrUnset(const char* name, const std::string& value) {
    if (value.empty()) unsetenv(name);
    else setenv(name, value.c_str(), 1);
}

}  // namespace

std::filesystem::path SimulatorEnvironment::capture(std::uint64_t frame, int eye) const {
    char name[64];
    std::snprintf(name, sizeof name, "frame-%06llu-%s.png", static_cast<unsigned long long>(frame), eye == 0 ? "left" : "right");
    return dir / "captures" / name;
}

void SimulatorEnvironment::apply() const {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    setenv("XR_RUNTIME_JSON", MRC_XR_SIMULATOR_MANIFEST, 1);
    setenv("MRC_XR_SIM_PROFILE", profile.c_str(), 1);
    setenv("MRC_XR_SIM_EYE_SIZE", eye_size.c_str(), 1);
    setenv("MRC_XR_SIM_REFRESH_HZ", "unpaced", 1);
    setenv("MRC_XR_SIM_WINDOW", "off", 1);
    setenv("MRC_XR_SIM_CAPTURE_DIR", (dir / "captures").c_str(), 1);
    setenv("MRC_XR_SIM_FRAME_LOG", frameLog().c_str(), 1);
    setOrUnset("MRC_XR_SIM_WORLD", world);
    setenv("MRC_XR_SIM_ANCHORS", (anchor_store.empty() ? dir / "anchors.json" : anchor_store).c_str(), 1);
    if (!script_json.empty()) {
        const auto path = dir / "script.json";
        std::ofstream(path) << script_json;
        setenv("MRC_XR_SIM_SCRIPT", path.c_str(), 1);
    } else {
        unsetenv("MRC_XR_SIM_SCRIPT");
    }
    if (validation_layer) {
        setenv("XR_ENABLE_API_LAYERS", "XR_APILAYER_LUNARG_core_validation", 1);
        setenv("XR_CORE_VALIDATION_EXPORT_TYPE", "text", 1);
        setenv("XR_CORE_VALIDATION_FILE_NAME", validationLog().c_str(), 1);
    } else {
        unsetenv("XR_ENABLE_API_LAYERS");
        unsetenv("XR_CORE_VALIDATION_EXPORT_TYPE");
        unsetenv("XR_CORE_VALIDATION_FILE_NAME");
    }
}

int srgbByte(double c) {
    c = std::clamp(c, 0.0, 1.0);
    const double e = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
    return static_cast<int>(std::lround(e * 255.0));
}

void fillRect(int x, int y, int width, int height, std::array<std::uint8_t, 4> rgba) {
    glEnable(GL_SCISSOR_TEST);
    glScissor(x, y, width, height);
    glClearColor(rgba[0] / 255.f, rgba[1] / 255.f, rgba[2] / 255.f, rgba[3] / 255.f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
}

Client::Client(Graphics g, std::vector<std::string> extensions) : graphics(g) {
    makeContext();
    extensions.push_back(g == Graphics::Egl ? XR_MNDX_EGL_ENABLE_EXTENSION_NAME : XR_KHR_OPENGL_ENABLE_EXTENSION_NAME);
    std::vector<const char*> names;
    for (const auto& e : extensions) names.push_back(e.c_str());
    XrInstanceCreateInfo info{XR_TYPE_INSTANCE_CREATE_INFO};
    std::strcpy(info.applicationInfo.applicationName, "mrc_xr_simulator_tests");
    info.applicationInfo.apiVersion = XR_MAKE_VERSION(1, 0, 0);  // the 1.0.20 loader refuses 1.1
    info.enabledExtensionCount = static_cast<uint32_t>(names.size());
    info.enabledExtensionNames = names.data();
    check(xrCreateInstance(&info, &instance), "xrCreateInstance");
    XrSystemGetInfo system_info{XR_TYPE_SYSTEM_GET_INFO};
    system_info.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
    check(xrGetSystem(instance, &system_info, &system), "xrGetSystem");
    uint32_t count = 0;
    std::array<XrViewConfigurationView, 2> views{{{XR_TYPE_VIEW_CONFIGURATION_VIEW}, {XR_TYPE_VIEW_CONFIGURATION_VIEW}}};
    check(xrEnumerateViewConfigurationViews(instance, system, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, 2, &count, views.data()),
          "xrEnumerateViewConfigurationViews");
    eye_width = views[0].recommendedImageRectWidth;
    eye_height = views[0].recommendedImageRectHeight;
}

Client::~Client() {
    if (fbo_) glDeleteFramebuffers(1, &fbo_);
    if (instance) xrDestroyInstance(instance);  // destroys the session, spaces and swapchains
    if (graphics == Graphics::Egl) {
        eglMakeCurrent(egl_display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(egl_display_, egl_context_);
    } else if (x_display_) {
        glXMakeContextCurrent(x_display_, 0, 0, nullptr);
        glXDestroyContext(x_display_, glx_context_);
        glXDestroyPbuffer(x_display_, glx_pbuffer_);
        XCloseDisplay(x_display_);
    }
}

void Client::makeContext() {
    if (graphics == Graphics::Egl) {
        egl_display_ = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (!eglInitialize(egl_display_, nullptr, nullptr)) throw std::runtime_error("eglInitialize (surfaceless) failed");
        eglBindAPI(EGL_OPENGL_API);
        const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5, EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                     EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
        egl_context_ = eglCreateContext(egl_display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
        if (egl_context_ == EGL_NO_CONTEXT) throw std::runtime_error("eglCreateContext failed");
        eglMakeCurrent(egl_display_, EGL_NO_SURFACE, EGL_NO_SURFACE, egl_context_);
        return;
    }
    // Xvfb shared by parallel tests has refused a connection now and then (seen once in 330
    // tests at -j2): a few tries a tenth of a second apart before calling it missing.
    for (int attempt = 0; attempt < 20 && !x_display_; ++attempt) {
        x_display_ = XOpenDisplay(nullptr);
        if (!x_display_) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    if (!x_display_) throw std::runtime_error("no X display (run under xvfb-run)");
    const int attributes[] = {GLX_DRAWABLE_TYPE, GLX_PBUFFER_BIT | GLX_WINDOW_BIT, GLX_RENDER_TYPE, GLX_RGBA_BIT, GLX_RED_SIZE, 8,
                              GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8, GLX_ALPHA_SIZE, 8, GLX_DOUBLEBUFFER, True, 0};
    int n = 0;
    GLXFBConfig* configs = glXChooseFBConfig(x_display_, DefaultScreen(x_display_), attributes, &n);
    if (!configs || n == 0) throw std::runtime_error("no GLX framebuffer configuration");
    glx_config_ = configs[0];
    XFree(configs);
    const int context_attributes[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 4, GLX_CONTEXT_MINOR_VERSION_ARB, 5, GLX_CONTEXT_PROFILE_MASK_ARB,
                                      GLX_CONTEXT_CORE_PROFILE_BIT_ARB, 0};
    glx_context_ = glXCreateContextAttribsARB(x_display_, glx_config_, nullptr, True, context_attributes);
    if (!glx_context_) throw std::runtime_error("glXCreateContextAttribsARB failed");
    const int pbuffer_attributes[] = {GLX_PBUFFER_WIDTH, 32, GLX_PBUFFER_HEIGHT, 32, 0};
    glx_pbuffer_ = glXCreatePbuffer(x_display_, glx_config_, pbuffer_attributes);
    glXMakeContextCurrent(x_display_, glx_pbuffer_, glx_pbuffer_, glx_context_);
}

XrResult Client::createSession() {
    XrGraphicsRequirementsOpenGLKHR requirements{XR_TYPE_GRAPHICS_REQUIREMENTS_OPENGL_KHR};
    auto get_requirements = function<PFN_xrGetOpenGLGraphicsRequirementsKHR>("xrGetOpenGLGraphicsRequirementsKHR");
    if (!get_requirements) return XR_ERROR_FUNCTION_UNSUPPORTED;
    check(get_requirements(instance, system, &requirements), "xrGetOpenGLGraphicsRequirementsKHR");
    XrGraphicsBindingEGLMNDX egl{XR_TYPE_GRAPHICS_BINDING_EGL_MNDX};
    XrGraphicsBindingOpenGLXlibKHR glx{XR_TYPE_GRAPHICS_BINDING_OPENGL_XLIB_KHR};
    XrSessionCreateInfo info{XR_TYPE_SESSION_CREATE_INFO};
    info.systemId = system;
    if (graphics == Graphics::Egl) {
        egl.getProcAddress = eglGetProcAddress;
        egl.display = egl_display_;
        egl.config = EGL_NO_CONFIG_KHR;
        egl.context = egl_context_;
        info.next = &egl;
    } else {
        glx.xDisplay = x_display_;
        glx.glxFBConfig = glx_config_;
        glx.glxDrawable = glx_pbuffer_;
        glx.glxContext = glx_context_;
        XVisualInfo* visual = glXGetVisualFromFBConfig(x_display_, glx_config_);
        glx.visualid = visual ? static_cast<uint32_t>(visual->visualid) : 0;
        if (visual) XFree(visual);
        info.next = &glx;
    }
    const XrResult r = xrCreateSession(instance, &info, &session);
    if (XR_FAILED(r)) return r;
    for (auto [type, space] : {std::pair{XR_REFERENCE_SPACE_TYPE_LOCAL, &local}, std::pair{XR_REFERENCE_SPACE_TYPE_STAGE, &stage},
                               std::pair{XR_REFERENCE_SPACE_TYPE_VIEW, &view}}) {
        XrReferenceSpaceCreateInfo s{XR_TYPE_REFERENCE_SPACE_CREATE_INFO};
        s.referenceSpaceType = type;
        s.poseInReferenceSpace.orientation.w = 1.f;
        check(xrCreateReferenceSpace(session, &s, space), "xrCreateReferenceSpace");
    }
    glGenFramebuffers(1, &fbo_);
    return r;
}

std::vector<XrSessionState> Client::pollStates() {
    std::vector<XrSessionState> states;
    XrEventDataBuffer event{XR_TYPE_EVENT_DATA_BUFFER};
    while (xrPollEvent(instance, &event) == XR_SUCCESS) {
        if (event.type == XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED)
            states.push_back(reinterpret_cast<XrEventDataSessionStateChanged*>(&event)->state);
        event = {XR_TYPE_EVENT_DATA_BUFFER};
    }
    return states;
}

std::vector<XrStructureType> Client::pollEventTypes() {
    std::vector<XrStructureType> types;
    XrEventDataBuffer event{XR_TYPE_EVENT_DATA_BUFFER};
    while (xrPollEvent(instance, &event) == XR_SUCCESS) {
        types.push_back(event.type);
        event = {XR_TYPE_EVENT_DATA_BUFFER};
    }
    return types;
}

XrResult Client::beginSession() {
    XrSessionBeginInfo info{XR_TYPE_SESSION_BEGIN_INFO};
    info.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
    return xrBeginSession(session, &info);
}

Client::Swapchain Client::makeSwapchain(std::int64_t format, std::uint32_t width, std::uint32_t height, std::uint32_t array_size) {
    Swapchain sc;
    XrSwapchainCreateInfo info{XR_TYPE_SWAPCHAIN_CREATE_INFO};
    info.usageFlags = XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT | XR_SWAPCHAIN_USAGE_SAMPLED_BIT;
    info.format = format;
    info.sampleCount = 1;
    info.width = width;
    info.height = height;
    info.faceCount = 1;
    info.arraySize = array_size;
    info.mipCount = 1;
    check(xrCreateSwapchain(session, &info, &sc.handle), "xrCreateSwapchain");
    uint32_t count = 0;
    check(xrEnumerateSwapchainImages(sc.handle, 0, &count, nullptr), "xrEnumerateSwapchainImages");
    std::vector<XrSwapchainImageOpenGLKHR> images(count, {XR_TYPE_SWAPCHAIN_IMAGE_OPENGL_KHR});
    check(xrEnumerateSwapchainImages(sc.handle, count, &count, reinterpret_cast<XrSwapchainImageBaseHeader*>(images.data())),
          "xrEnumerateSwapchainImages");
    for (const auto& i : images) sc.images.push_back(i.image);
    sc.width = width;
    sc.height = height;
    return sc;
}

void Client::paint(Swapchain& sc, const std::function<void()>& paint) {
    uint32_t index = 0;
    check(xrAcquireSwapchainImage(sc.handle, nullptr, &index), "xrAcquireSwapchainImage");
    XrSwapchainImageWaitInfo wait{XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO};
    wait.timeout = XR_INFINITE_DURATION;
    check(xrWaitSwapchainImage(sc.handle, &wait), "xrWaitSwapchainImage");
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, sc.images[index], 0);
    glViewport(0, 0, static_cast<GLsizei>(sc.width), static_cast<GLsizei>(sc.height));
    glDisable(GL_FRAMEBUFFER_SRGB);
    paint();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    check(xrReleaseSwapchainImage(sc.handle, nullptr), "xrReleaseSwapchainImage");
}

XrResult Client::frame(const std::function<std::vector<const XrCompositionLayerBaseHeader*>(const Frame&)>& layers,
                       XrEnvironmentBlendMode mode) {
    Frame f;
    f.index = frames_done;
    XrResult r = xrWaitFrame(session, nullptr, &f.state);
    if (XR_FAILED(r)) return r;
    ++frames_done;
    r = xrBeginFrame(session, nullptr);
    if (XR_FAILED(r)) return r;
    const auto list = layers ? layers(f) : std::vector<const XrCompositionLayerBaseHeader*>{};
    XrFrameEndInfo end{XR_TYPE_FRAME_END_INFO};
    end.displayTime = f.state.predictedDisplayTime;
    end.environmentBlendMode = mode;
    end.layerCount = static_cast<uint32_t>(list.size());
    end.layers = list.data();
    return xrEndFrame(session, &end);
}

std::array<XrView, 2> Client::locateViews(XrTime time, XrSpace space) {
    std::array<XrView, 2> views{{{XR_TYPE_VIEW}, {XR_TYPE_VIEW}}};
    XrViewLocateInfo info{XR_TYPE_VIEW_LOCATE_INFO};
    info.viewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
    info.displayTime = time;
    info.space = space;
    XrViewState state{XR_TYPE_VIEW_STATE};
    uint32_t count = 0;
    check(xrLocateViews(session, &info, &state, 2, &count, views.data()), "xrLocateViews");
    return views;
}

}  // namespace mrc::xrtest
