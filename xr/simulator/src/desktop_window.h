// The simulator's desktop window: the composited left eye, right eye or both, and the keyboard
// and mouse as the head and the two controllers (the legend under the picture lists the keys).
// It opens for GLX applications on the application's X display; headless EGL runs have none.
#pragma once

#include "devices.h"
#include "openxr_includes.h"

#include <array>
#include <chrono>
#include <memory>
#include <set>
#include <string>
#include <utility>

namespace mrc::xrsim {

class GlBinding;
class Compositor;

class DesktopWindow {
public:
    enum class Eyes { Left, Right, Both };
    // Throws std::runtime_error when the window cannot be made.
    DesktopWindow(GlBinding& gl, std::uint32_t eye_width, std::uint32_t eye_height, Eyes eyes, const std::string& title);
    ~DesktopWindow();
    DesktopWindow(const DesktopWindow&) = delete;
    DesktopWindow& operator=(const DesktopWindow&) = delete;

    // Reads the window's events into the devices (seconds since the last call move the head).
    // Returns false once the user asked to leave (Esc or the window's close button).
    bool pollInput(DeviceState& devices, double dt_s);
    void present(const Compositor& compositor);  // in no particular context; restores the caller's
    // P asks for a headset screenshot (capture.h); true once per press.
    bool takeScreenshotRequest() { return std::exchange(screenshot_requested_, false); }

private:
    void drawLegend();
    GlBinding& gl_;
    Display* display_;
    unsigned long window_ = 0, gl_window_ = 0, legend_ = 0;
    GLXWindow glx_window_ = 0;
    unsigned long colormap_ = 0;
    unsigned long delete_atom_ = 0;
    int width_ = 0, picture_height_ = 0, legend_height_ = 0;
    Eyes eyes_;
    GLuint read_fbo_ = 0;
    std::set<unsigned long> held_;  // keysyms held down
    bool dragging_look_ = false, dragging_hand_ = false;
    int last_x_ = 0, last_y_ = 0;
    double yaw_ = 0, pitch_ = 0;
    Eigen::Vector3d right_hand_offset_{0.2, -0.35, -0.35}, left_hand_offset_{-0.2, -0.35, -0.35};  // in the head's frame
    bool quit_ = false, screenshot_requested_ = false;
    std::string title_;
};

}  // namespace mrc::xrsim
