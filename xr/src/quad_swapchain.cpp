#include "quad_swapchain.h"

#include "openxr_gl.h"

#include <stdexcept>

namespace mrc::xr {

void QuadSwapchain::check(XrResult r, const char* call) const {
    if (XR_FAILED(r)) throw std::runtime_error(std::string(call) + " failed for the " + what_ + " (" + std::to_string(r) + ")");
}

QuadSwapchain::QuadSwapchain(XrSession session, long format, int width_px, int height_px, std::string what)
    : width_(width_px), height_(height_px), what_(std::move(what)) {
    XrSwapchainCreateInfo info{XR_TYPE_SWAPCHAIN_CREATE_INFO};
    info.usageFlags = XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT | XR_SWAPCHAIN_USAGE_TRANSFER_DST_BIT;
    info.format = format;
    info.sampleCount = info.faceCount = info.arraySize = info.mipCount = 1;
    info.width = static_cast<uint32_t>(width_px);
    info.height = static_cast<uint32_t>(height_px);
    check(xrCreateSwapchain(session, &info, &swapchain_), "xrCreateSwapchain");
    uint32_t count = 0;
    check(xrEnumerateSwapchainImages(swapchain_, 0, &count, nullptr), "xrEnumerateSwapchainImages");
    std::vector<XrSwapchainImageOpenGLKHR> images(count, {XR_TYPE_SWAPCHAIN_IMAGE_OPENGL_KHR});
    check(xrEnumerateSwapchainImages(swapchain_, count, &count, reinterpret_cast<XrSwapchainImageBaseHeader*>(images.data())),
          "xrEnumerateSwapchainImages");
    for (const auto& i : images) images_.push_back(i.image);
}

QuadSwapchain::~QuadSwapchain() {
    if (swapchain_) xrDestroySwapchain(swapchain_);
}

void QuadSwapchain::upload(const void* rgba, int row_pixels) {
    uint32_t index = 0;
    check(xrAcquireSwapchainImage(swapchain_, nullptr, &index), "xrAcquireSwapchainImage");
    XrSwapchainImageWaitInfo wait{XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO};
    wait.timeout = XR_INFINITE_DURATION;
    check(xrWaitSwapchainImage(swapchain_, &wait), "xrWaitSwapchainImage");
    glPixelStorei(GL_UNPACK_ROW_LENGTH, row_pixels);
    glTextureSubImage2D(images_[index], 0, 0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    check(xrReleaseSwapchainImage(swapchain_, nullptr), "xrReleaseSwapchainImage");
}

XrSwapchainSubImage QuadSwapchain::subImage() const {
    XrSwapchainSubImage sub{};
    sub.swapchain = swapchain_;
    sub.imageRect = {{0, 0}, {width_, height_}};
    return sub;
}

}  // namespace mrc::xr
