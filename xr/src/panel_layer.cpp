#include "panel_layer.h"

#include "platform_glx.h"

#include <stdexcept>
#include <string>

namespace mrc::xr {

namespace {

void check(XrResult r, const char* what) {
    if (XR_FAILED(r)) throw std::runtime_error(std::string(what) + " failed for the questionnaire panel (" + std::to_string(r) + ")");
}

}  // namespace

PanelLayer::PanelLayer(XrSession session, XrSpace world, int width_px, int height_px, float width_m, float height_m)
    : width_(width_px), height_(height_px) {
    XrSwapchainCreateInfo info{XR_TYPE_SWAPCHAIN_CREATE_INFO};
    info.usageFlags = XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT | XR_SWAPCHAIN_USAGE_TRANSFER_DST_BIT;
    info.format = GL_SRGB8_ALPHA8;  // QPainter's colours are sRGB values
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
    quad_.layerFlags = XR_COMPOSITION_LAYER_BLEND_TEXTURE_SOURCE_ALPHA_BIT;
    quad_.space = world;
    quad_.eyeVisibility = XR_EYE_VISIBILITY_BOTH;
    quad_.subImage.swapchain = swapchain_;
    quad_.subImage.imageRect = {{0, 0}, {width_px, height_px}};
    quad_.pose = {{0, 0, 0, 1}, {0, 0, 0}};
    quad_.size = {width_m, height_m};
}

PanelLayer::~PanelLayer() {
    if (swapchain_) xrDestroySwapchain(swapchain_);
}

void PanelLayer::setPose(const Eigen::Isometry3d& pose) {
    const Eigen::Quaterniond r(pose.linear());
    quad_.pose.orientation = {static_cast<float>(r.x()), static_cast<float>(r.y()), static_cast<float>(r.z()), static_cast<float>(r.w())};
    quad_.pose.position = {static_cast<float>(pose.translation().x()), static_cast<float>(pose.translation().y()),
                           static_cast<float>(pose.translation().z())};
}

void PanelLayer::upload(const QImage& image) {
    if (image.width() != width_ || image.height() != height_) throw std::runtime_error("the questionnaire panel's image has the wrong size");
    const QImage rows = image.convertToFormat(QImage::Format_RGBA8888_Premultiplied).mirrored();  // GL images start at the bottom row
    uint32_t index = 0;
    check(xrAcquireSwapchainImage(swapchain_, nullptr, &index), "xrAcquireSwapchainImage");
    XrSwapchainImageWaitInfo wait{XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO};
    wait.timeout = XR_INFINITE_DURATION;
    check(xrWaitSwapchainImage(swapchain_, &wait), "xrWaitSwapchainImage");
    glPixelStorei(GL_UNPACK_ROW_LENGTH, static_cast<int>(rows.bytesPerLine() / 4));
    glTextureSubImage2D(images_[index], 0, 0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rows.constBits());
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    check(xrReleaseSwapchainImage(swapchain_, nullptr), "xrReleaseSwapchainImage");
    uploaded_ = true;
}

const XrCompositionLayerBaseHeader* PanelLayer::layer() const {
    return uploaded_ ? reinterpret_cast<const XrCompositionLayerBaseHeader*>(&quad_) : nullptr;
}

}  // namespace mrc::xr
