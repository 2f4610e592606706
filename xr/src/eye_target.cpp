#include "eye_target.h"

#include "openxr_util.h"

#include <algorithm>

namespace mrc::xr {

EyeTarget makeEyeTarget(XrInstance instance, XrSession session, int eye_width, int height) {
    uint32_t count = 0;
    check(instance, xrEnumerateSwapchainFormats(session, 0, &count, nullptr), "xrEnumerateSwapchainFormats");
    std::vector<int64_t> formats(count);
    check(instance, xrEnumerateSwapchainFormats(session, count, &count, formats.data()), "xrEnumerateSwapchainFormats");
    // 8-bit alpha or better, never RGB10_A2: the slider's edge lives in alpha. sRGB first, so the
    // renderer's sRGB-encoded values are stored as they are and shown right.
    int64_t format = 0;
    for (int64_t wanted : {GL_SRGB8_ALPHA8, GL_RGBA8, GL_RGBA16F})
        if (!format && std::find(formats.begin(), formats.end(), wanted) != formats.end()) format = wanted;
    if (!format) throw XrFailure("the runtime offers no swapchain format with 8-bit alpha (SRGB8_ALPHA8, RGBA8, RGBA16F)", XR_ERROR_SWAPCHAIN_FORMAT_UNSUPPORTED);
    EyeTarget t;
    t.eye_width = eye_width;
    t.height = height;
    XrSwapchainCreateInfo info{XR_TYPE_SWAPCHAIN_CREATE_INFO};
    info.usageFlags = XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT | XR_SWAPCHAIN_USAGE_SAMPLED_BIT;
    info.format = format;
    info.sampleCount = info.faceCount = info.arraySize = info.mipCount = 1;
    info.width = static_cast<uint32_t>(2 * eye_width);
    info.height = static_cast<uint32_t>(height);
    check(instance, xrCreateSwapchain(session, &info, &t.swapchain), "xrCreateSwapchain");
    check(instance, xrEnumerateSwapchainImages(t.swapchain, 0, &count, nullptr), "xrEnumerateSwapchainImages");
    t.images.assign(count, {XR_TYPE_SWAPCHAIN_IMAGE_OPENGL_KHR});
    check(instance, xrEnumerateSwapchainImages(t.swapchain, count, &count, reinterpret_cast<XrSwapchainImageBaseHeader*>(t.images.data())),
          "xrEnumerateSwapchainImages");
    glGenFramebuffers(1, &t.fbo);
    glGenTextures(1, &t.depth);
    glBindTexture(GL_TEXTURE_2D, t.depth);
    glTexStorage2D(GL_TEXTURE_2D, 1, GL_DEPTH_COMPONENT32F, 2 * eye_width, height);
    glBindTexture(GL_TEXTURE_2D, 0);
    return t;
}

void destroyEyeTarget(EyeTarget& t) {
    if (t.fbo) glDeleteFramebuffers(1, &t.fbo);
    if (t.depth) glDeleteTextures(1, &t.depth);
    t.fbo = t.depth = 0;
}

}  // namespace mrc::xr
