// XR_META_environment_depth: the headset's depth sensor, simulated. Each capture renders the
// real-world scene from both eyes at the sensor's resolution (320 x 320 per eye, as Quest 3's
// depth API gives), adds the noise of core/sim's Quest 3 scanner model (axial noise growing with
// distance and incidence, dropout, dragging across depth boundaries; sim/depth_scanner.h), and
// writes it into a runtime-owned swapchain of 2-layer GL_DEPTH_COMPONENT16 array textures with an
// infinite far plane (window depth d = 1 - nearZ / z; d = 1 where there is no return). New images
// come at the sensor's rate (30 Hz of predicted display time); acquiring returns the newest.
#include "api_common.h"
#include "entry_points.h"
#include "gl_binding.h"
#include "profile.h"
#include "world.h"

#include "mrc/sim/depth_scanner.h"

#include <cmath>
#include <limits>
#include <random>

namespace mrc::xrsim {

namespace {

constexpr std::uint32_t kDepthSize = 320;
constexpr std::uint32_t kDepthImages = 3;
constexpr double kDepthRateHz = 30.0;
constexpr float kNearZ = 0.1f;

struct DepthProvider : Object {
    DepthProvider() : Object(Kind::DepthProvider) {}
    Session* session = nullptr;
    bool running = false, hand_removal = false;
    std::uint64_t swapchain = 0;
};

struct DepthSwapchain : Object {
    DepthSwapchain() : Object(Kind::DepthSwapchain) {}
    ~DepthSwapchain() override {
        if (!session || !session->gl || textures.empty()) return;
        try {
            auto scope = session->gl->useRuntimeContext();
            glDeleteTextures(static_cast<GLsizei>(textures.size()), textures.data());
        } catch (const std::exception&) {
        }
    }
    Session* session = nullptr;
    std::vector<GLuint> textures;
    bool has_image = false;
    std::uint32_t newest = 0;
    XrTime captured_at = 0;
    std::uint64_t captures = 0;
    std::array<EyeView, 2> views{};  // of the newest image, in STAGE
};

// Noise as core/sim's scanner model has it, on a z image (rows bottom to top).
void addSensorNoise(std::vector<float>& z, std::uint32_t w, std::uint32_t h, const XrFovf& fov, std::uint64_t seed) {
    const sim::DepthScannerParams p;  // the paper's Quest 3 figures
    std::mt19937_64 random(seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    const double tl = std::tan(fov.angleLeft), tr = std::tan(fov.angleRight), td = std::tan(fov.angleDown), tu = std::tan(fov.angleUp);
    auto ray = [&](std::uint32_t x, std::uint32_t y) {
        return Eigen::Vector3d(tl + (x + 0.5) / w * (tr - tl), td + (y + 0.5) / h * (tu - td), -1.0);
    };
    auto point = [&](std::uint32_t x, std::uint32_t y) { return ray(x, y) * static_cast<double>(z[y * w + x]); };
    const std::vector<float> clean = z;
    for (std::uint32_t y = 0; y < h; ++y)
        for (std::uint32_t x = 0; x < w; ++x) {
            float& out = z[y * w + x];
            const float d = clean[y * w + x];
            if (!std::isfinite(d)) continue;
            const Eigen::Vector3d r = ray(x, y);
            const double range = d * r.norm();
            if (range > p.max_depth_m || uniform(random) < p.dropout) {
                out = std::numeric_limits<float>::infinity();
                continue;
            }
            double incidence = 0.0;
            if (x > 0 && y > 0 && x + 1 < w && y + 1 < h) {
                const float n4[] = {clean[y * w + x - 1], clean[y * w + x + 1], clean[(y - 1) * w + x], clean[(y + 1) * w + x]};
                if (std::all_of(std::begin(n4), std::end(n4), [](float v) { return std::isfinite(v); })) {
                    const Eigen::Vector3d normal = (point(x + 1, y) - point(x - 1, y)).cross(point(x, y + 1) - point(x, y - 1)).normalized();
                    incidence = std::acos(std::min(1.0, std::abs(normal.dot(r.normalized()))));
                    // Boundary dragging: where neighbours disagree, depth is pulled towards them.
                    double sum = 0, discrepancy = 0;
                    for (float v : n4) {
                        sum += v;
                        discrepancy = std::max(discrepancy, std::abs(static_cast<double>(v) - d));
                    }
                    if (discrepancy > p.drag_threshold_m) out = static_cast<float>(d + p.drag_intensity * (sum / 4 - d));
                }
            }
            const double sigma = sim::axialNoiseSigma(p, range, incidence);
            out = static_cast<float>(out + normal(random) * sigma * d / range);  // along the ray, as z
        }
}

DepthProvider* provider(XrEnvironmentDepthProviderMETA handle) {
    return runtime().registry.get<DepthProvider>(id(handle), Kind::DepthProvider);
}

}  // namespace

namespace api {

XrResult xrCreateEnvironmentDepthProviderMETA(XrSession session, const XrEnvironmentDepthProviderCreateInfoMETA* info,
                                              XrEnvironmentDepthProviderMETA* out) {
    MRC_XR_LOCK;
    MRC_XR_GET(Session, s, session, Kind::Session);
    MRC_XR_CHECK_TYPE(info, XR_TYPE_ENVIRONMENT_DEPTH_PROVIDER_CREATE_INFO_META);
    if (!out || info->createFlags != 0) return XR_ERROR_VALIDATION_FAILURE;
    if (!runtime().registry.children(s->handle, Kind::DepthProvider).empty()) return XR_ERROR_LIMIT_REACHED;  // one sensor
    auto object = std::make_unique<DepthProvider>();
    object->session = s;
    *out = handleOf<XrEnvironmentDepthProviderMETA>(runtime().registry.add(std::move(object), s->handle));
    return XR_SUCCESS;
}

XrResult xrDestroyEnvironmentDepthProviderMETA(XrEnvironmentDepthProviderMETA handle) {
    MRC_XR_LOCK;
    DepthProvider* p = provider(handle);
    if (!p) return XR_ERROR_HANDLE_INVALID;
    runtime().registry.destroy(p->handle);
    return XR_SUCCESS;
}

XrResult xrStartEnvironmentDepthProviderMETA(XrEnvironmentDepthProviderMETA handle) {
    MRC_XR_LOCK;
    DepthProvider* p = provider(handle);
    if (!p) return XR_ERROR_HANDLE_INVALID;
    if (p->running) return XR_ERROR_CALL_ORDER_INVALID;
    p->running = true;
    return XR_SUCCESS;
}

XrResult xrStopEnvironmentDepthProviderMETA(XrEnvironmentDepthProviderMETA handle) {
    MRC_XR_LOCK;
    DepthProvider* p = provider(handle);
    if (!p) return XR_ERROR_HANDLE_INVALID;
    if (!p->running) return XR_ERROR_CALL_ORDER_INVALID;
    p->running = false;
    return XR_SUCCESS;
}

XrResult xrSetEnvironmentDepthHandRemovalMETA(XrEnvironmentDepthProviderMETA handle, const XrEnvironmentDepthHandRemovalSetInfoMETA* info) {
    MRC_XR_LOCK;
    DepthProvider* p = provider(handle);
    if (!p) return XR_ERROR_HANDLE_INVALID;
    MRC_XR_CHECK_TYPE(info, XR_TYPE_ENVIRONMENT_DEPTH_HAND_REMOVAL_SET_INFO_META);
    p->hand_removal = info->enabled;  // the simulated room has no hands in it: removal is trivially done
    return XR_SUCCESS;
}

XrResult xrCreateEnvironmentDepthSwapchainMETA(XrEnvironmentDepthProviderMETA handle, const XrEnvironmentDepthSwapchainCreateInfoMETA* info,
                                               XrEnvironmentDepthSwapchainMETA* out) {
    MRC_XR_LOCK;
    DepthProvider* p = provider(handle);
    if (!p) return XR_ERROR_HANDLE_INVALID;
    MRC_XR_CHECK_TYPE(info, XR_TYPE_ENVIRONMENT_DEPTH_SWAPCHAIN_CREATE_INFO_META);
    if (!out || info->createFlags != 0) return XR_ERROR_VALIDATION_FAILURE;
    if (p->swapchain && runtime().registry.find(p->swapchain)) return XR_ERROR_LIMIT_REACHED;
    auto object = std::make_unique<DepthSwapchain>();
    object->session = p->session;
    try {
        auto scope = p->session->gl->useRuntimeContext();
        object->textures.resize(kDepthImages);
        glGenTextures(kDepthImages, object->textures.data());
        for (GLuint t : object->textures) {
            glBindTexture(GL_TEXTURE_2D_ARRAY, t);
            glTexStorage3D(GL_TEXTURE_2D_ARRAY, 1, GL_DEPTH_COMPONENT16, kDepthSize, kDepthSize, 2);
            glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
            glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        }
        glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
        glFlush();
    } catch (const std::exception& e) {
        logError(e.what());
        return XR_ERROR_RUNTIME_FAILURE;
    }
    p->swapchain = runtime().registry.add(std::move(object), p->handle);
    *out = handleOf<XrEnvironmentDepthSwapchainMETA>(p->swapchain);
    return XR_SUCCESS;
}

XrResult xrDestroyEnvironmentDepthSwapchainMETA(XrEnvironmentDepthSwapchainMETA handle) {
    MRC_XR_LOCK;
    auto* sc = runtime().registry.get<DepthSwapchain>(id(handle), Kind::DepthSwapchain);
    if (!sc) return XR_ERROR_HANDLE_INVALID;
    runtime().registry.destroy(sc->handle);
    return XR_SUCCESS;
}

XrResult xrEnumerateEnvironmentDepthSwapchainImagesMETA(XrEnvironmentDepthSwapchainMETA handle, uint32_t capacity, uint32_t* count,
                                                        XrSwapchainImageBaseHeader* images) {
    MRC_XR_LOCK;
    auto* sc = runtime().registry.get<DepthSwapchain>(id(handle), Kind::DepthSwapchain);
    if (!sc) return XR_ERROR_HANDLE_INVALID;
    if (!count) return XR_ERROR_VALIDATION_FAILURE;
    *count = kDepthImages;
    if (capacity == 0) return XR_SUCCESS;
    if (capacity < kDepthImages) return XR_ERROR_SIZE_INSUFFICIENT;
    if (!images) return XR_ERROR_VALIDATION_FAILURE;
    auto* gl = reinterpret_cast<XrSwapchainImageOpenGLKHR*>(images);
    for (std::uint32_t i = 0; i < kDepthImages; ++i) {
        if (gl[i].type != XR_TYPE_SWAPCHAIN_IMAGE_OPENGL_KHR) return XR_ERROR_VALIDATION_FAILURE;
        gl[i].image = sc->textures[i];
    }
    return XR_SUCCESS;
}

XrResult xrGetEnvironmentDepthSwapchainStateMETA(XrEnvironmentDepthSwapchainMETA handle, XrEnvironmentDepthSwapchainStateMETA* state) {
    MRC_XR_LOCK;
    auto* sc = runtime().registry.get<DepthSwapchain>(id(handle), Kind::DepthSwapchain);
    if (!sc) return XR_ERROR_HANDLE_INVALID;
    MRC_XR_CHECK_TYPE(state, XR_TYPE_ENVIRONMENT_DEPTH_SWAPCHAIN_STATE_META);
    state->width = state->height = kDepthSize;
    return XR_SUCCESS;
}

XrResult xrAcquireEnvironmentDepthImageMETA(XrEnvironmentDepthProviderMETA handle, const XrEnvironmentDepthImageAcquireInfoMETA* info,
                                            XrEnvironmentDepthImageMETA* image) {
    MRC_XR_LOCK;
    DepthProvider* p = provider(handle);
    if (!p) return XR_ERROR_HANDLE_INVALID;
    MRC_XR_CHECK_TYPE(info, XR_TYPE_ENVIRONMENT_DEPTH_IMAGE_ACQUIRE_INFO_META);
    MRC_XR_CHECK_TYPE(image, XR_TYPE_ENVIRONMENT_DEPTH_IMAGE_META);
    Space* base = runtime().registry.get<Space>(id(info->space), Kind::Space);
    if (!base || base->session != p->session) return XR_ERROR_HANDLE_INVALID;
    if (info->displayTime <= 0) return XR_ERROR_TIME_INVALID;
    auto* sc = runtime().registry.get<DepthSwapchain>(p->swapchain, Kind::DepthSwapchain);
    if (!sc) return XR_ERROR_CALL_ORDER_INVALID;  // no depth swapchain yet
    Session& s = *p->session;
    const XrTime period = static_cast<XrTime>(1e9 / kDepthRateHz);
    if (p->running && (!sc->has_image || info->displayTime - sc->captured_at >= period)) {
        try {
            auto scope = s.gl->useRuntimeContext();
            if (!s.world)
                s.world = std::make_shared<PassthroughWorld>(s.instance->settings.world, s.instance->settings.world_options,
                                                             s.instance->settings.eye_width, s.instance->settings.eye_height);
            const std::uint32_t next = sc->has_image ? (sc->newest + 1) % kDepthImages : 0;
            const auto eyes = eyeViews(s);
            for (int eye : {0, 1}) {
                std::vector<float> z = s.world->eyeDepth(eyes[eye], kDepthSize, kDepthSize);
                addSensorNoise(z, kDepthSize, kDepthSize, eyes[eye].fov, (sc->captures + 1) * 2654435761ull + eye);
                for (float& d : z) d = std::isfinite(d) && d > kNearZ ? 1.f - kNearZ / d : 1.f;
                glTextureSubImage3D(sc->textures[next], 0, 0, 0, eye, kDepthSize, kDepthSize, 1, GL_DEPTH_COMPONENT, GL_FLOAT, z.data());
            }
            glFinish();  // the application samples it in its own context
            sc->views = eyes;
            sc->newest = next;
            sc->has_image = true;
            sc->captured_at = info->displayTime;
            ++sc->captures;
        } catch (const std::exception& e) {
            logError(std::string("environment depth: ") + e.what());
            return XR_ERROR_RUNTIME_FAILURE;
        }
    }
    if (!sc->has_image) return XR_ENVIRONMENT_DEPTH_NOT_AVAILABLE_META;
    Eigen::Isometry3d base_pose;
    spaceInStage(*base, base_pose);
    image->swapchainIndex = sc->newest;
    image->nearZ = kNearZ;
    image->farZ = std::numeric_limits<float>::infinity();
    for (int eye : {0, 1}) {
        image->views[eye].type = XR_TYPE_ENVIRONMENT_DEPTH_IMAGE_VIEW_META;
        image->views[eye].fov = sc->views[eye].fov;
        image->views[eye].pose = toPosef(base_pose.inverse() * sc->views[eye].eye_in_stage);
    }
    return XR_SUCCESS;
}

}  // namespace api
}  // namespace mrc::xrsim
