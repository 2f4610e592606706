#include "desktop_window.h"

#include "compositor.h"
#include "gl_binding.h"

#include <X11/Xutil.h>
#include <X11/keysym.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#undef None

namespace mrc::xrsim {

namespace {

constexpr int kPictureHeight = 540;  // pixels of the picture (both eyes side by side); the legend is below
constexpr int kLegendLine = 15;

const std::vector<std::string>& legend() {
    static const std::vector<std::string> lines = {
        "Head: W A S D move, Q E down / up, drag with the left mouse button to look, Home resets",
        "Right controller: Space trigger, V squeeze, N = A, M = B, arrow keys thumbstick, Right Ctrl stick click; right-drag / wheel move it",
        "Left controller: F trigger, C squeeze, Z = X, X = Y, Tab menu, I J K L thumbstick; Shift + right-drag / wheel move it",
        "1 left eye, 2 right eye, 3 both; P headset screenshot (left eye, into the capture folder); Esc or closing the window leaves the session",
    };
    return lines;
}

}  // namespace

DesktopWindow::DesktopWindow(GlBinding& gl, std::uint32_t eye_width, std::uint32_t eye_height, Eyes eyes, const std::string& title)
    : gl_(gl), display_(gl.xDisplay()), eyes_(eyes), title_(title) {
    if (!display_ || !gl.fbConfig()) throw std::runtime_error("the desktop window needs a GLX binding");
    XVisualInfo* visual = glXGetVisualFromFBConfig(display_, gl.fbConfig());
    if (!visual) throw std::runtime_error("the application's GLXFBConfig has no X visual for a window");
    picture_height_ = kPictureHeight;
    const double eye_aspect = static_cast<double>(eye_width) / eye_height;
    width_ = static_cast<int>(std::lround(2 * eye_aspect * picture_height_));
    legend_height_ = kLegendLine * static_cast<int>(legend().size() + 1);
    const ::Window root = RootWindow(display_, visual->screen);
    colormap_ = XCreateColormap(display_, root, visual->visual, AllocNone);
    XSetWindowAttributes attributes{};
    attributes.colormap = colormap_;
    attributes.background_pixel = BlackPixel(display_, visual->screen);
    attributes.border_pixel = 0;
    attributes.event_mask = KeyPressMask | KeyReleaseMask | ButtonPressMask | ButtonReleaseMask | PointerMotionMask | StructureNotifyMask |
                            ExposureMask | FocusChangeMask;
    window_ = XCreateWindow(display_, root, 0, 0, static_cast<unsigned>(width_), static_cast<unsigned>(picture_height_ + legend_height_), 0,
                            visual->depth, InputOutput, visual->visual, CWColormap | CWBackPixel | CWBorderPixel | CWEventMask,
                            &attributes);
    attributes.event_mask = 0;  // events go to the top window
    gl_window_ = XCreateWindow(display_, window_, 0, 0, static_cast<unsigned>(width_), static_cast<unsigned>(picture_height_), 0,
                               visual->depth, InputOutput, visual->visual, CWColormap | CWBackPixel | CWBorderPixel | CWEventMask,
                               &attributes);
    XFree(visual);
    legend_ = XCreateSimpleWindow(display_, window_, 0, picture_height_, static_cast<unsigned>(width_), static_cast<unsigned>(legend_height_), 0,
                                  WhitePixel(display_, DefaultScreen(display_)), 0x202020);
    XSelectInput(display_, legend_, ExposureMask);
    XStoreName(display_, window_, title_.c_str());
    Atom wm_delete = XInternAtom(display_, "WM_DELETE_WINDOW", False);
    delete_atom_ = wm_delete;
    XSetWMProtocols(display_, window_, &wm_delete, 1);
    XMapWindow(display_, gl_window_);
    XMapWindow(display_, legend_);
    XMapWindow(display_, window_);
    XFlush(display_);
    glx_window_ = glXCreateWindow(display_, gl.fbConfig(), gl_window_, nullptr);
    auto scope = gl_.useRuntimeContextOn(glx_window_);
    glGenFramebuffers(1, &read_fbo_);
}

DesktopWindow::~DesktopWindow() {
    try {
        auto scope = gl_.useRuntimeContext();
        glDeleteFramebuffers(1, &read_fbo_);
    } catch (const std::exception&) {
    }
    if (glx_window_) glXDestroyWindow(display_, glx_window_);
    if (window_) XDestroyWindow(display_, window_);
    if (colormap_) XFreeColormap(display_, colormap_);
    XFlush(display_);
}

void DesktopWindow::drawLegend() {
    GC gc = XCreateGC(display_, legend_, 0, nullptr);
    XSetForeground(display_, gc, 0xd8d8d8);
    XClearWindow(display_, legend_);
    int y = kLegendLine;
    for (const std::string& line : legend()) {
        XDrawString(display_, legend_, gc, 8, y, line.c_str(), static_cast<int>(line.size()));
        y += kLegendLine;
    }
    XFreeGC(display_, gc);
}

bool DesktopWindow::pollInput(DeviceState& devices, double dt_s) {
    while (XPending(display_)) {
        XEvent e;
        XNextEvent(display_, &e);
        if (e.xany.window != window_ && e.xany.window != legend_) continue;
        switch (e.type) {
        case KeyPress: {
            const KeySym key = XLookupKeysym(&e.xkey, 0);
            held_.insert(key);
            if (key == XK_Escape) quit_ = true;
            else if (key == XK_1) eyes_ = Eyes::Left;
            else if (key == XK_2) eyes_ = Eyes::Right;
            else if (key == XK_3) eyes_ = Eyes::Both;
            else if (key == XK_p) screenshot_requested_ = true;
            else if (key == XK_Home) {
                yaw_ = pitch_ = 0;
                devices.head.position = {0, 1.6, 0};  // where a session starts: the stage origin, standing
            }
            break;
        }
        case KeyRelease: {
            // X repeats keys as release + press pairs; a release followed at once by a press is a repeat.
            if (XEventsQueued(display_, QueuedAfterReading)) {
                XEvent next;
                XPeekEvent(display_, &next);
                if (next.type == KeyPress && next.xkey.time == e.xkey.time && next.xkey.keycode == e.xkey.keycode) break;
            }
            held_.erase(XLookupKeysym(&e.xkey, 0));
            break;
        }
        case ButtonPress:
            if (e.xbutton.button == Button1) dragging_look_ = true;
            if (e.xbutton.button == Button3) dragging_hand_ = true;
            if (e.xbutton.button == Button4 || e.xbutton.button == Button5) {  // the wheel: nearer or further
                Eigen::Vector3d& offset = (e.xbutton.state & ShiftMask) ? left_hand_offset_ : right_hand_offset_;
                offset.z() = std::min(-0.1, offset.z() + (e.xbutton.button == Button4 ? -0.05 : 0.05));
            }
            last_x_ = e.xbutton.x;
            last_y_ = e.xbutton.y;
            break;
        case ButtonRelease:
            if (e.xbutton.button == Button1) dragging_look_ = false;
            if (e.xbutton.button == Button3) dragging_hand_ = false;
            break;
        case MotionNotify: {
            const int dx = e.xmotion.x - last_x_, dy = e.xmotion.y - last_y_;
            last_x_ = e.xmotion.x;
            last_y_ = e.xmotion.y;
            if (dragging_look_) {
                yaw_ -= dx * 0.005;
                pitch_ = std::clamp(pitch_ - dy * 0.005, -1.5, 1.5);
            } else if (dragging_hand_) {  // right-drag moves the right controller, with Shift the left one
                Eigen::Vector3d& offset = (e.xmotion.state & ShiftMask) ? left_hand_offset_ : right_hand_offset_;
                offset.x() += dx * 0.002;
                offset.y() -= dy * 0.002;
            }
            break;
        }
        case Expose:
            if (e.xany.window == legend_) drawLegend();
            break;
        case ClientMessage:
            if (static_cast<unsigned long>(e.xclient.data.l[0]) == delete_atom_) quit_ = true;
            break;
        case FocusOut: held_.clear(); break;
        default: break;
        }
    }
    auto down = [&](KeySym k) { return held_.count(k) != 0; };
    // The head: walk in the heading's plane at 1 m/s, look with the mouse.
    const Eigen::Quaterniond heading(Eigen::AngleAxisd(yaw_, Eigen::Vector3d::UnitY()));
    Eigen::Vector3d move = Eigen::Vector3d::Zero();
    if (down(XK_w)) move.z() -= 1;
    if (down(XK_s)) move.z() += 1;
    if (down(XK_a)) move.x() -= 1;
    if (down(XK_d)) move.x() += 1;
    if (down(XK_e)) move.y() += 1;
    if (down(XK_q)) move.y() -= 1;
    devices.head.position += heading * move * (1.0 * dt_s);
    devices.head.orientation = heading * Eigen::Quaterniond(Eigen::AngleAxisd(pitch_, Eigen::Vector3d::UnitX()));
    // The controllers ride with the head (as hands do when one looks around), turned with its heading.
    const Eigen::Isometry3d head = [&] {
        Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
        m.linear() = heading.toRotationMatrix();
        m.translation() = devices.head.position;
        return m;
    }();
    auto& left = devices.hands[kLeft];
    auto& right = devices.hands[kRight];
    left.grip.position = head * left_hand_offset_;
    right.grip.position = head * right_hand_offset_;
    left.grip.orientation = right.grip.orientation = heading;
    left.tracked = right.tracked = true;
    right.trigger = down(XK_space) ? 1.f : 0.f;
    right.squeeze = down(XK_v) ? 1.f : 0.f;
    right.button_lower = down(XK_n);
    right.button_upper = down(XK_m);
    right.thumbstick_click = down(XK_Control_R);
    right.thumbstick = {static_cast<float>(down(XK_Right) - down(XK_Left)), static_cast<float>(down(XK_Up) - down(XK_Down))};
    left.trigger = down(XK_f) ? 1.f : 0.f;
    left.squeeze = down(XK_c) ? 1.f : 0.f;
    left.button_lower = down(XK_z);
    left.button_upper = down(XK_x);
    left.menu = down(XK_Tab);
    left.thumbstick = {static_cast<float>(down(XK_l) - down(XK_j)), static_cast<float>(down(XK_i) - down(XK_k))};
    return !quit_;
}

void DesktopWindow::present(const Compositor& compositor) {
    auto scope = gl_.useRuntimeContextOn(glx_window_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glViewport(0, 0, width_, picture_height_);
    glDisable(GL_FRAMEBUFFER_SRGB);  // the eyes are sRGB-encoded already: copy the bytes
    glClearColor(0.f, 0.f, 0.f, 1.f);
    glClear(GL_COLOR_BUFFER_BIT);
    const int w = static_cast<int>(compositor.width()), h = static_cast<int>(compositor.height());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, read_fbo_);
    auto blit = [&](int eye, int x0, int x1) {
        glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, compositor.eyeTexture(eye), 0);
        // Keep the eye's aspect inside [x0, x1).
        const double scale = std::min(static_cast<double>(x1 - x0) / w, static_cast<double>(picture_height_) / h);
        const int dw = static_cast<int>(w * scale), dh = static_cast<int>(h * scale);
        const int ox = x0 + (x1 - x0 - dw) / 2, oy = (picture_height_ - dh) / 2;
        glBlitFramebuffer(0, 0, w, h, ox, oy, ox + dw, oy + dh, GL_COLOR_BUFFER_BIT, GL_LINEAR);
    };
    if (eyes_ == Eyes::Both) {
        blit(0, 0, width_ / 2);
        blit(1, width_ / 2, width_);
    } else {
        blit(eyes_ == Eyes::Left ? 0 : 1, 0, width_);
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glXSwapBuffers(display_, glx_window_);
}

}  // namespace mrc::xrsim
