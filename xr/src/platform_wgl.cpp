#include "platform_wgl.h"

#include "headset_program.h"  // requestHeadsetStop

#if __has_include(<epoxy/wgl.h>)
#include <epoxy/wgl.h>
#else
// libepoxy's public call (epoxy/wgl.h, which Debian's package does not ship): GL entry points are
// per context on Windows, so epoxy must hear of a wglMakeCurrent it did not make itself.
extern "C" void epoxy_handle_external_wglMakeCurrent(void);
#endif

#include <stdexcept>
#include <string>

namespace mrc::xr {

namespace {

// WGL_ARB_create_context and WGL_ARB_create_context_profile (the registry's wglext.h values).
constexpr int kWglContextMajorVersion = 0x2091;
constexpr int kWglContextMinorVersion = 0x2092;
constexpr int kWglContextProfileMask = 0x9126;
constexpr int kWglContextCoreProfileBit = 0x00000001;
using CreateContextAttribs = HGLRC(WINAPI*)(HDC, HGLRC, const int*);

constexpr wchar_t kWindowClass[] = L"MRCompareHeadsetGL";

std::string lastError(const char* what) {
    return std::string(what) + " failed (Windows error " + std::to_string(GetLastError()) + ")";
}

LRESULT CALLBACK windowProc(HWND window, UINT message, WPARAM w, LPARAM l) {
    if (message == WM_CLOSE) {  // the studio's Stop (QProcess::terminate), or the task manager's
        requestHeadsetStop();
        return 0;  // the session ends through OpenXR; the window goes with the platform
    }
    return DefWindowProcW(window, message, w, l);
}

bool makeCurrent(HDC dc, HGLRC context) {
    const bool ok = wglMakeCurrent(dc, context) != FALSE;
    epoxy_handle_external_wglMakeCurrent();
    return ok;
}

}  // namespace

WglPlatform::WglPlatform() {
    instance_ = GetModuleHandleW(nullptr);
    WNDCLASSEXW window_class{};
    window_class.cbSize = sizeof window_class;
    window_class.style = CS_OWNDC;  // one device context for the window's life, as WGL wants
    window_class.lpfnWndProc = windowProc;
    window_class.hInstance = instance_;
    window_class.lpszClassName = kWindowClass;
    if (!RegisterClassExW(&window_class) && GetLastError() != ERROR_CLASS_ALREADY_EXISTS)
        throw std::runtime_error(lastError("RegisterClassExW"));
    // Never shown: it only owns the device context the GL context is made current on.
    window_ = CreateWindowExW(0, kWindowClass, L"MR-Compare headset", WS_OVERLAPPEDWINDOW, 0, 0, 16, 16,
                              nullptr, nullptr, instance_, nullptr);
    if (!window_) throw std::runtime_error(lastError("CreateWindowExW"));
    dc_ = GetDC(window_);
    if (!dc_) throw std::runtime_error(lastError("GetDC"));

    PIXELFORMATDESCRIPTOR format{};
    format.nSize = sizeof format;
    format.nVersion = 1;
    format.dwFlags = PFD_DRAW_TO_WINDOW | PFD_SUPPORT_OPENGL | PFD_DOUBLEBUFFER;
    format.iPixelType = PFD_TYPE_RGBA;
    format.cColorBits = 24;
    format.cAlphaBits = 8;
    format.cDepthBits = 24;
    format.cStencilBits = 8;
    format.iLayerType = PFD_MAIN_PLANE;
    const int chosen = ChoosePixelFormat(dc_, &format);
    if (chosen == 0) throw std::runtime_error("the display has no 8-bit RGBA OpenGL pixel format");
    if (!SetPixelFormat(dc_, chosen, &format)) throw std::runtime_error(lastError("SetPixelFormat"));

    // A legacy context first: wglCreateContextAttribsARB is found only through a current one.
    HGLRC legacy = wglCreateContext(dc_);
    if (!legacy || !makeCurrent(dc_, legacy)) {
        if (legacy) wglDeleteContext(legacy);
        throw std::runtime_error("the graphics driver cannot create an OpenGL context (" +
                                 lastError("wglCreateContext") + ")");
    }
    const auto create = reinterpret_cast<CreateContextAttribs>(
        reinterpret_cast<void*>(wglGetProcAddress("wglCreateContextAttribsARB")));
    const int attributes[] = {
        kWglContextMajorVersion,   4, kWglContextMinorVersion, 5, kWglContextProfileMask,
        kWglContextCoreProfileBit, 0};
    context_ = create ? create(dc_, nullptr, attributes) : nullptr;
    makeCurrent(nullptr, nullptr);
    wglDeleteContext(legacy);
    if (!create)
        throw std::runtime_error(
            "the graphics driver has no WGL_ARB_create_context: no OpenGL 4.5 core context");
    if (!context_)
        throw std::runtime_error("cannot create an OpenGL 4.5 core context (update the graphics driver)");
    if (!makeCurrent(dc_, context_)) throw std::runtime_error(lastError("wglMakeCurrent"));
}

WglPlatform::~WglPlatform() {
    makeCurrent(nullptr, nullptr);
    if (context_) wglDeleteContext(context_);
    if (dc_) ReleaseDC(window_, dc_);
    if (window_) DestroyWindow(window_);
}

WglPlatform::GraphicsBinding WglPlatform::binding() const {
    GraphicsBinding b{XR_TYPE_GRAPHICS_BINDING_OPENGL_WIN32_KHR};
    b.hDC = dc_;
    b.hGLRC = context_;
    return b;
}

void WglPlatform::processMessages() {
    MSG message;
    while (PeekMessageW(&message, nullptr, 0, 0, PM_REMOVE)) {
        // QProcess::terminate also posts WM_CLOSE to the process's main thread, with no window.
        if (message.message == WM_CLOSE && message.hwnd == nullptr) requestHeadsetStop();
        TranslateMessage(&message);
        DispatchMessageW(&message);
    }
}

}  // namespace mrc::xr
