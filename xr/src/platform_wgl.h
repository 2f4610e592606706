// The platform part of the headset mode on Windows (hello_xr's split: platform, graphics,
// program): a hidden window's device context and an OpenGL 4.5 core context made current on it.
// As on Linux the application draws only into swapchain images; the runtime (Meta Quest Link,
// SteamVR) shows the headset's view. The window also receives WM_CLOSE, which is how the studio's
// Stop (QProcess::terminate) reaches a Windows process: it asks the session to end as the user
// leaving would.
//
// Compiled only on Windows. Not run here: there is no Windows machine, and so no test of it runs
// in ./mrc test beyond a syntax check with MinGW (xr.windows_sources_compile).
#pragma once

#include "openxr_gl.h"

namespace mrc::xr {

class WglPlatform {
  public:
    using GraphicsBinding = XrGraphicsBindingOpenGLWin32KHR;
    WglPlatform();  // throws std::runtime_error saying what failed (no pixel format, no GL 4.5)
    ~WglPlatform();
    WglPlatform(const WglPlatform&) = delete;
    WglPlatform& operator=(const WglPlatform&) = delete;
    GraphicsBinding binding() const;
    // Once a frame: the hidden window's messages (WM_CLOSE asks the session to stop).
    void processMessages();

  private:
    HINSTANCE instance_ = nullptr;
    HWND window_ = nullptr;
    HDC dc_ = nullptr;
    HGLRC context_ = nullptr;
};

}  // namespace mrc::xr
