#include "hud.h"

#include "openxr_gl.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <stdexcept>

namespace mrc::xr {

namespace {

std::string ascii(const std::string& s) {
    std::string out;
    for (unsigned char c : s) out += (c >= 32 && c < 127) ? static_cast<char>(c) : (c >= 0xC0 || c < 0x80 ? '?' : '\0');
    out.erase(std::remove(out.begin(), out.end(), '\0'), out.end());  // one '?' per UTF-8 character
    return out;
}

}  // namespace

Hud::Hud(XrInstance, XrSession session, XrSpace view_space)
    : swapchain_(session, GL_RGBA8 /* text needs no sRGB: white stays white */, kWidthPx, kHeightPx, "HUD") {
    quad_.layerFlags = XR_COMPOSITION_LAYER_BLEND_TEXTURE_SOURCE_ALPHA_BIT;
    quad_.space = view_space;
    quad_.eyeVisibility = XR_EYE_VISIBILITY_BOTH;
    quad_.subImage = swapchain_.subImage();
    quad_.pose = {{0, 0, 0, 1}, {0.f, -0.25f, -0.8f}};  // low in the view, out of the way of the slider
    quad_.size = {kWidthM, kHeightM};
}

void Hud::setLines(const std::vector<std::string>& lines) {
    if (drawn_ && lines == lines_) return;
    lines_ = lines;
    // Premultiplied: a dark, half-transparent panel, white text.
    cv::Mat image(kHeightPx, kWidthPx, CV_8UC4, cv::Scalar(9, 9, 12, 215));  // opaque enough to read over a bright wall
    int y = 44;
    for (std::size_t i = 0; i < lines.size() && i < 3; ++i, y += 48)
        cv::putText(image, ascii(lines[i]), {18, y}, cv::FONT_HERSHEY_SIMPLEX, i == 0 ? 1.1 : 0.9, cv::Scalar(255, 255, 255, 255), 2,
                    cv::LINE_AA);
    cv::flip(image, image, 0);  // GL images start at the bottom row
    swapchain_.upload(image.data, kWidthPx);
    drawn_ = true;
}

const XrCompositionLayerBaseHeader* Hud::layer() {
    return drawn_ ? reinterpret_cast<const XrCompositionLayerBaseHeader*>(&quad_) : nullptr;
}

}  // namespace mrc::xr
