// The OpenXR headers with every platform and graphics binding the simulator implements: OpenGL
// through GLX (XR_KHR_opengl_enable, Xlib) and through EGL (XR_MNDX_egl_enable). GL, GLX and EGL
// come from libepoxy, which resolves GL entry points for whichever context is current.
#pragma once

#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <epoxy/glx.h>

#ifndef XR_USE_GRAPHICS_API_OPENGL
#define XR_USE_GRAPHICS_API_OPENGL
#endif
#ifndef XR_USE_PLATFORM_XLIB
#define XR_USE_PLATFORM_XLIB
#endif
#ifndef XR_USE_PLATFORM_EGL
#define XR_USE_PLATFORM_EGL
#endif
#ifndef XR_USE_TIMESPEC
#define XR_USE_TIMESPEC
#endif
#include <time.h>
#ifndef XR_NO_PROTOTYPES
#define XR_NO_PROTOTYPES  // the runtime defines its own entry points; it must not see the loader's
#endif
#include <openxr/openxr.h>
#include <openxr/openxr_platform.h>

// X11 defines these as macros; they collide with ordinary C++ names.
#undef None
#undef Bool
#undef Status
#undef Success
#undef Always
