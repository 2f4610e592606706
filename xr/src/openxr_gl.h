// OpenXR with OpenGL, on this machine's window system: the one place that says which platform
// the headset mode binds to (Xlib/GLX on Linux, Win32/WGL on Windows) before the OpenXR platform
// header. Files that need GL or the OpenXR graphics types include this, never the platform.
#pragma once

#ifndef XR_USE_GRAPHICS_API_OPENGL
#define XR_USE_GRAPHICS_API_OPENGL
#endif

#ifdef _WIN32
#ifndef XR_USE_PLATFORM_WIN32
#define XR_USE_PLATFORM_WIN32
#endif
#ifndef WIN32_LEAN_AND_MEAN
#define WIN32_LEAN_AND_MEAN
#endif
#ifndef NOMINMAX
#define NOMINMAX
#endif
#include <epoxy/gl.h>
#include <unknwn.h>  // IUnknown, which openxr_platform.h's Win32 part names (WIN32_LEAN_AND_MEAN leaves it out)
#include <windows.h>
#else
#ifndef XR_USE_PLATFORM_XLIB
#define XR_USE_PLATFORM_XLIB
#endif
#include <epoxy/gl.h>
#include <epoxy/glx.h>
#endif

#include <openxr/openxr.h>
#include <openxr/openxr_platform.h>

#ifndef _WIN32
// Xlib's macros are names in Qt, Eigen and our own code.
#undef None
#undef Bool
#undef Status
#undef Success
#undef Always
#endif
