// The swapchain behind a quad layer whose image the program draws on the CPU (the HUD, the
// questionnaire panel): made once, and each new image uploaded into its next swapchain image.
#pragma once

#include <openxr/openxr.h>

#include <string>
#include <vector>

namespace mrc::xr {

class QuadSwapchain {
public:
    // format: a GL internal format (GL_RGBA8, GL_SRGB8_ALPHA8); what: names the layer in errors.
    // Throws std::runtime_error on an OpenXR failure.
    QuadSwapchain(XrSession session, long format, int width_px, int height_px, std::string what);
    ~QuadSwapchain();
    QuadSwapchain(const QuadSwapchain&) = delete;
    QuadSwapchain& operator=(const QuadSwapchain&) = delete;
    // RGBA bytes, the bottom row first (GL's order), row_pixels apart.
    void upload(const void* rgba, int row_pixels);
    XrSwapchainSubImage subImage() const;

private:
    void check(XrResult r, const char* call) const;
    XrSwapchain swapchain_ = XR_NULL_HANDLE;
    std::vector<unsigned> images_;
    int width_, height_;
    std::string what_;
};

}  // namespace mrc::xr
