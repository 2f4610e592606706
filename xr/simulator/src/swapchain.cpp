// Swapchains: GL textures made in the runtime's context (same share group as the application's),
// in the runtime's preferred order of formats, with the acquire / wait / release rules of the
// specification and a fence at release so the compositor samples finished images.
#include "api_common.h"
#include "entry_points.h"
#include "gl_binding.h"
#include "profile.h"

#include <algorithm>

namespace mrc::xrsim {

namespace {

constexpr std::uint32_t kImageCount = 3;

// Colour with real alpha first (the headset mode needs alpha for the slider), then depth.
const std::vector<int64_t>& formats() {
    static const std::vector<int64_t> list = {GL_SRGB8_ALPHA8, GL_RGBA8, GL_RGBA16F, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32F};
    return list;
}

bool isDepth(int64_t f) { return f == GL_DEPTH_COMPONENT24 || f == GL_DEPTH_COMPONENT32F; }

}  // namespace

Swapchain::~Swapchain() {
    if (!session || !session->gl || textures.empty()) return;
    try {
        auto scope = session->gl->useRuntimeContext();
        for (void* f : release_fences)
            if (f) glDeleteSync(static_cast<GLsync>(f));
        glDeleteTextures(static_cast<GLsizei>(textures.size()), textures.data());
    } catch (const std::exception& e) {
        logError(std::string("destroying a swapchain: ") + e.what());
    }
}

namespace api {

XrResult xrEnumerateSwapchainFormats(XrSession session, uint32_t capacity, uint32_t* count, int64_t* out) {
    MRC_XR_LOCK;
    MRC_XR_GET(Session, s, session, Kind::Session);
    (void)s;
    return fillArray(capacity, count, out, formats());
}

XrResult xrCreateSwapchain(XrSession session, const XrSwapchainCreateInfo* info, XrSwapchain* swapchain) {
    MRC_XR_LOCK;
    MRC_XR_GET(Session, s, session, Kind::Session);
    MRC_XR_CHECK_TYPE(info, XR_TYPE_SWAPCHAIN_CREATE_INFO);
    if (!swapchain) return XR_ERROR_VALIDATION_FAILURE;
    if (s->loss_pending) return XR_ERROR_SESSION_LOST;
    if (std::find(formats().begin(), formats().end(), info->format) == formats().end()) return XR_ERROR_SWAPCHAIN_FORMAT_UNSUPPORTED;
    if (info->createFlags & ~(XR_SWAPCHAIN_CREATE_PROTECTED_CONTENT_BIT | XR_SWAPCHAIN_CREATE_STATIC_IMAGE_BIT))
        return XR_ERROR_VALIDATION_FAILURE;
    if (info->createFlags & XR_SWAPCHAIN_CREATE_PROTECTED_CONTENT_BIT) return XR_ERROR_FEATURE_UNSUPPORTED;
    const std::uint32_t max_size = std::max({kMaxImageSize, s->instance->settings.eye_width, s->instance->settings.eye_height});
    if (info->width == 0 || info->height == 0 || info->width > max_size || info->height > max_size) return XR_ERROR_VALIDATION_FAILURE;
    if (info->sampleCount != 1 || info->faceCount != 1 || info->arraySize == 0 || info->mipCount == 0)
        return XR_ERROR_VALIDATION_FAILURE;
    const bool depth = isDepth(info->format);
    if (depth && (info->usageFlags & XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT)) return XR_ERROR_VALIDATION_FAILURE;
    auto object = std::make_unique<Swapchain>();
    object->session = s;
    object->info = *info;
    object->info.next = nullptr;
    object->is_depth = depth;
    object->target = info->arraySize > 1 ? GL_TEXTURE_2D_ARRAY : GL_TEXTURE_2D;
    const std::uint32_t count = (info->createFlags & XR_SWAPCHAIN_CREATE_STATIC_IMAGE_BIT) ? 1 : kImageCount;
    object->textures.resize(count);
    object->images.resize(count);
    object->release_fences.assign(count, nullptr);
    try {
        auto scope = s->gl->useRuntimeContext();
        glGenTextures(static_cast<GLsizei>(count), object->textures.data());
        for (GLuint t : object->textures) {
            glBindTexture(object->target, t);
            if (object->target == GL_TEXTURE_2D_ARRAY)
                glTexStorage3D(GL_TEXTURE_2D_ARRAY, static_cast<GLsizei>(info->mipCount), static_cast<GLenum>(info->format),
                               static_cast<GLsizei>(info->width), static_cast<GLsizei>(info->height), static_cast<GLsizei>(info->arraySize));
            else
                glTexStorage2D(GL_TEXTURE_2D, static_cast<GLsizei>(info->mipCount), static_cast<GLenum>(info->format),
                               static_cast<GLsizei>(info->width), static_cast<GLsizei>(info->height));
            glTexParameteri(object->target, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
            glTexParameteri(object->target, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            glTexParameteri(object->target, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
            glTexParameteri(object->target, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        }
        glBindTexture(object->target, 0);
        if (glGetError() != GL_NO_ERROR) {
            glDeleteTextures(static_cast<GLsizei>(count), object->textures.data());
            object->textures.clear();
            return XR_ERROR_OUT_OF_MEMORY;
        }
        glFlush();  // the application's context must see the textures before it binds them
    } catch (const std::exception& e) {
        logError(e.what());
        object->textures.clear();
        return XR_ERROR_RUNTIME_FAILURE;
    }
    *swapchain = handleOf<XrSwapchain>(runtime().registry.add(std::move(object), s->handle));
    return XR_SUCCESS;
}

XrResult xrDestroySwapchain(XrSwapchain swapchain) {
    MRC_XR_LOCK;
    MRC_XR_GET(Swapchain, sc, swapchain, Kind::Swapchain);
    runtime().registry.destroy(sc->handle);
    return XR_SUCCESS;
}

XrResult xrEnumerateSwapchainImages(XrSwapchain swapchain, uint32_t capacity, uint32_t* count, XrSwapchainImageBaseHeader* images) {
    MRC_XR_LOCK;
    MRC_XR_GET(Swapchain, sc, swapchain, Kind::Swapchain);
    if (!count) return XR_ERROR_VALIDATION_FAILURE;
    *count = static_cast<uint32_t>(sc->textures.size());
    if (capacity == 0) return XR_SUCCESS;
    if (capacity < sc->textures.size()) return XR_ERROR_SIZE_INSUFFICIENT;
    if (!images) return XR_ERROR_VALIDATION_FAILURE;
    auto* gl = reinterpret_cast<XrSwapchainImageOpenGLKHR*>(images);
    for (std::size_t i = 0; i < sc->textures.size(); ++i) {
        if (gl[i].type != XR_TYPE_SWAPCHAIN_IMAGE_OPENGL_KHR) return XR_ERROR_VALIDATION_FAILURE;
        gl[i].image = sc->textures[i];
    }
    return XR_SUCCESS;
}

XrResult xrAcquireSwapchainImage(XrSwapchain swapchain, const XrSwapchainImageAcquireInfo* info, uint32_t* index) {
    MRC_XR_LOCK;
    MRC_XR_GET(Swapchain, sc, swapchain, Kind::Swapchain);
    if (info && info->type != XR_TYPE_SWAPCHAIN_IMAGE_ACQUIRE_INFO) return XR_ERROR_VALIDATION_FAILURE;
    if (!index) return XR_ERROR_VALIDATION_FAILURE;
    if (sc->session->loss_pending) return XR_ERROR_SESSION_LOST;
    if (sc->acquired_order.size() >= sc->images.size()) return XR_ERROR_CALL_ORDER_INVALID;  // all images already out
    // A static swapchain is acquired once in its life.
    if ((sc->info.createFlags & XR_SWAPCHAIN_CREATE_STATIC_IMAGE_BIT) && sc->last_released) return XR_ERROR_CALL_ORDER_INVALID;
    const std::uint32_t i = sc->next_acquire;
    sc->next_acquire = (i + 1) % static_cast<std::uint32_t>(sc->images.size());
    sc->images[i] = {true, false};
    sc->acquired_order.push_back(i);
    *index = i;
    return XR_SUCCESS;
}

XrResult xrWaitSwapchainImage(XrSwapchain swapchain, const XrSwapchainImageWaitInfo* info) {
    MRC_XR_LOCK;
    MRC_XR_GET(Swapchain, sc, swapchain, Kind::Swapchain);
    MRC_XR_CHECK_TYPE(info, XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO);
    if (sc->session->loss_pending) return XR_ERROR_SESSION_LOST;
    // The oldest acquired image that is not yet waited on (specification 10.1.3).
    for (std::uint32_t i : sc->acquired_order) {
        if (sc->images[i].waited) continue;
        sc->images[i].waited = true;  // the compositor is done with it at once: composition is synchronous
        return XR_SUCCESS;
    }
    return XR_ERROR_CALL_ORDER_INVALID;
}

XrResult xrReleaseSwapchainImage(XrSwapchain swapchain, const XrSwapchainImageReleaseInfo* info) {
    MRC_XR_LOCK;
    MRC_XR_GET(Swapchain, sc, swapchain, Kind::Swapchain);
    if (info && info->type != XR_TYPE_SWAPCHAIN_IMAGE_RELEASE_INFO) return XR_ERROR_VALIDATION_FAILURE;
    if (sc->session->loss_pending) return XR_ERROR_SESSION_LOST;
    if (sc->acquired_order.empty()) return XR_ERROR_CALL_ORDER_INVALID;
    const std::uint32_t i = sc->acquired_order.front();
    if (!sc->images[i].waited) return XR_ERROR_CALL_ORDER_INVALID;  // released before it was waited on
    sc->acquired_order.pop_front();
    sc->images[i] = {false, false};
    // The application rendered into it in its own context: fence there, the compositor waits on it.
    // Without its context current (it may render on another thread) the runtime's context finishes.
    GlBinding& gl = *sc->session->gl;
    if (gl.applicationContextCurrent()) {
        if (sc->release_fences[i]) glDeleteSync(static_cast<GLsync>(sc->release_fences[i]));
        sc->release_fences[i] = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    } else {
        try {
            auto scope = gl.useRuntimeContext();
            if (sc->release_fences[i]) glDeleteSync(static_cast<GLsync>(sc->release_fences[i]));
            sc->release_fences[i] = nullptr;
            glFinish();
        } catch (const std::exception& e) {
            logError(e.what());
            return XR_ERROR_RUNTIME_FAILURE;
        }
    }
    sc->last_released = i;
    return XR_SUCCESS;
}

}  // namespace api
}  // namespace mrc::xrsim
