// A small OpenXR application of the tests' own: a plain OpenGL client through the system loader
// (not the headset mode), with a GLX context on the X display or a headless EGL one. It paints
// known colours into its swapchain images and submits them, so the simulator's captures can be
// checked pixel by pixel.
#pragma once

#ifndef XR_USE_GRAPHICS_API_OPENGL
#define XR_USE_GRAPHICS_API_OPENGL
#define XR_USE_PLATFORM_XLIB
#define XR_USE_PLATFORM_EGL
#endif
#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <epoxy/glx.h>
#include <openxr/openxr.h>
#include <openxr/openxr_platform.h>
#include "openxr_extensions.h"
#undef None
#undef Bool
#undef Status
#undef Success
#undef Always

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace mrc::xrtest {

enum class Graphics { Egl, Glx };

// The environment a test runs the simulator in (MRC_XR_SIM_* variables, set before the instance).
struct SimulatorEnvironment {
    std::string profile = "quest-link";
    std::string eye_size = "64x64";
    std::string script_json;        // written to a file when not empty
    std::filesystem::path dir;      // captures and the frame log go here
    std::string world;              // the real-world scene file
    bool validation_layer = false;  // run under XR_APILAYER_LUNARG_core_validation
    std::filesystem::path anchor_store;  // saved anchors; default DIR/anchors.json (never the user's own)
    void apply() const;
    std::filesystem::path validationLog() const { return dir / "validation.txt"; }
    std::filesystem::path frameLog() const { return dir / "frames.jsonl"; }
    std::filesystem::path capture(std::uint64_t frame, int eye) const;
};

class Client {
public:
    Client(Graphics graphics, std::vector<std::string> extensions);
    ~Client();
    Client(const Client&) = delete;
    Client& operator=(const Client&) = delete;

    XrInstance instance = XR_NULL_HANDLE;
    XrSystemId system = XR_NULL_SYSTEM_ID;
    XrSession session = XR_NULL_HANDLE;
    XrSpace local = XR_NULL_HANDLE, stage = XR_NULL_HANDLE, view = XR_NULL_HANDLE;
    std::uint32_t eye_width = 0, eye_height = 0;

    XrResult createSession();  // binds the client's context; creates LOCAL, STAGE and VIEW spaces
    // Events since the last call, session states in order.
    std::vector<XrSessionState> pollStates();
    std::vector<XrStructureType> pollEventTypes();
    XrResult beginSession();

    struct Swapchain {
        XrSwapchain handle = XR_NULL_HANDLE;
        std::uint32_t width = 0, height = 0;
        std::vector<GLuint> images;
    };
    Swapchain makeSwapchain(std::int64_t format, std::uint32_t width, std::uint32_t height, std::uint32_t array_size = 1);
    // Acquires, waits, lets `paint` fill the image (bound as GL_FRAMEBUFFER, viewport set), releases.
    void paint(Swapchain& swapchain, const std::function<void()>& paint);

    // One frame: wait, begin, `layers` builds what to submit, end. Returns xrEndFrame's result.
    struct Frame {
        XrFrameState state{XR_TYPE_FRAME_STATE};
        std::uint64_t index = 0;
    };
    XrResult frame(const std::function<std::vector<const XrCompositionLayerBaseHeader*>(const Frame&)>& layers,
                   XrEnvironmentBlendMode mode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE);
    std::uint64_t frames_done = 0;

    std::array<XrView, 2> locateViews(XrTime time, XrSpace space);
    template <class F>
    F function(const char* name) {
        PFN_xrVoidFunction f = nullptr;
        xrGetInstanceProcAddr(instance, name, &f);
        return reinterpret_cast<F>(f);
    }

    Graphics graphics;

private:
    void makeContext();
    // EGL
    EGLDisplay egl_display_ = EGL_NO_DISPLAY;
    EGLContext egl_context_ = EGL_NO_CONTEXT;
    // GLX
    Display* x_display_ = nullptr;
    GLXFBConfig glx_config_ = nullptr;
    GLXContext glx_context_ = nullptr;
    GLXPbuffer glx_pbuffer_ = 0;
    GLuint fbo_ = 0;
};

// Fills a rectangle of the bound framebuffer with an exact colour (bytes, no blending).
void fillRect(int x, int y, int width, int height, std::array<std::uint8_t, 4> rgba);
// The sRGB encoding of a linear value in [0, 1], as a byte.
int srgbByte(double linear);

}  // namespace mrc::xrtest
