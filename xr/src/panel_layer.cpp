#include "panel_layer.h"

#include "openxr_gl.h"

#include <stdexcept>

namespace mrc::xr {

PanelLayer::PanelLayer(XrSession session, XrSpace world, int width_px, int height_px, float width_m, float height_m)
    : swapchain_(session, GL_SRGB8_ALPHA8 /* QPainter's colours are sRGB values */, width_px, height_px, "questionnaire panel"),
      width_(width_px), height_(height_px) {
    quad_.layerFlags = XR_COMPOSITION_LAYER_BLEND_TEXTURE_SOURCE_ALPHA_BIT;
    quad_.space = world;
    quad_.eyeVisibility = XR_EYE_VISIBILITY_BOTH;
    quad_.subImage = swapchain_.subImage();
    quad_.pose = {{0, 0, 0, 1}, {0, 0, 0}};
    quad_.size = {width_m, height_m};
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
    swapchain_.upload(rows.constBits(), static_cast<int>(rows.bytesPerLine() / 4));
    uploaded_ = true;
}

const XrCompositionLayerBaseHeader* PanelLayer::layer() const {
    return uploaded_ ? reinterpret_cast<const XrCompositionLayerBaseHeader*>(&quad_) : nullptr;
}

}  // namespace mrc::xr
