// Sessions: creation with an OpenGL binding, the state machine (IDLE -> READY -> SYNCHRONIZED ->
// VISIBLE -> FOCUSED, and back through STOPPING -> IDLE -> EXITING, or LOSS_PENDING), the frame
// loop (xrWaitFrame pacing, xrBeginFrame, xrEndFrame with layer validation and composition) and
// xrLocateViews.
#include "anchors.h"
#include "api_common.h"
#include "capture.h"
#include "desktop_window.h"
#include "entry_points.h"
#include "gl_binding.h"
#include "profile.h"
#include "world.h"

#include <algorithm>
#include <cmath>
#include <thread>

namespace mrc::xrsim {

namespace {

const char* stateName(XrSessionState s) {
    switch (s) {
    case XR_SESSION_STATE_IDLE: return "IDLE";
    case XR_SESSION_STATE_READY: return "READY";
    case XR_SESSION_STATE_SYNCHRONIZED: return "SYNCHRONIZED";
    case XR_SESSION_STATE_VISIBLE: return "VISIBLE";
    case XR_SESSION_STATE_FOCUSED: return "FOCUSED";
    case XR_SESSION_STATE_STOPPING: return "STOPPING";
    case XR_SESSION_STATE_LOSS_PENDING: return "LOSS_PENDING";
    case XR_SESSION_STATE_EXITING: return "EXITING";
    default: return "UNKNOWN";
    }
}

XrTime periodNs(const Session& s) {
    const double hz = s.instance->settings.refresh_hz > 0 ? s.instance->settings.refresh_hz : 72.0;
    return static_cast<XrTime>(std::llround(1e9 / hz));
}

// The runtime side of an exit (the user left from the headset's menu, or the application asked):
// down through VISIBLE and SYNCHRONIZED to STOPPING.
void beginStopping(Session& s) {
    if (s.state == XR_SESSION_STATE_FOCUSED) setSessionState(s, XR_SESSION_STATE_VISIBLE);
    if (s.state == XR_SESSION_STATE_VISIBLE) setSessionState(s, XR_SESSION_STATE_SYNCHRONIZED);
    if (s.state == XR_SESSION_STATE_READY) setSessionState(s, XR_SESSION_STATE_SYNCHRONIZED);
    if (s.state == XR_SESSION_STATE_SYNCHRONIZED) setSessionState(s, XR_SESSION_STATE_STOPPING);
}

void referenceSpaceChanged(Session& s, XrReferenceSpaceType type, const Eigen::Isometry3d& old_to_new) {
    XrEventDataBuffer buffer{};
    auto* e = reinterpret_cast<XrEventDataReferenceSpaceChangePending*>(&buffer);
    e->type = XR_TYPE_EVENT_DATA_REFERENCE_SPACE_CHANGE_PENDING;
    e->session = handleOf<XrSession>(s.handle);
    e->referenceSpaceType = type;
    e->changeTime = s.last_predicted_ns;
    e->poseValid = XR_TRUE;
    e->poseInPreviousSpace = toPosef(old_to_new);
    pushEvent(*s.instance, buffer);
}

nlohmann::json spaceName(std::uint64_t handle) {
    const Space* sp = runtime().registry.get<Space>(handle, Kind::Space);
    if (!sp) return nullptr;
    if (sp->type == Space::Type::Anchor) return "anchor:" + sp->uuid;
    if (sp->type == Space::Type::Action) {
        const Action* a = runtime().registry.get<Action>(sp->action, Kind::Action);
        return "action:" + (a ? a->name : std::string("?"));
    }
    switch (sp->reference) {
    case XR_REFERENCE_SPACE_TYPE_VIEW: return "VIEW";
    case XR_REFERENCE_SPACE_TYPE_LOCAL: return "LOCAL";
    default: return "STAGE";
    }
}

// Validates one sub-image and describes it for the compositor; XR_SUCCESS or the layer's error.
XrResult subImage(const Session& s, const XrSwapchainSubImage& sub, LayerSource& out, nlohmann::json& log) {
    Swapchain* sc = runtime().registry.get<Swapchain>(id(sub.swapchain), Kind::Swapchain);
    if (!sc || sc->session != &s) return XR_ERROR_HANDLE_INVALID;
    if (!sc->last_released) return XR_ERROR_LAYER_INVALID;  // nothing was ever released into it
    if (sc->is_depth) return XR_ERROR_LAYER_INVALID;
    const auto& r = sub.imageRect;
    if (r.extent.width <= 0 || r.extent.height <= 0 || r.offset.x < 0 || r.offset.y < 0 ||
        static_cast<std::uint64_t>(r.offset.x) + r.extent.width > sc->info.width ||
        static_cast<std::uint64_t>(r.offset.y) + r.extent.height > sc->info.height)
        return XR_ERROR_SWAPCHAIN_RECT_INVALID;
    if (sub.imageArrayIndex >= sc->info.arraySize) return XR_ERROR_VALIDATION_FAILURE;
    const std::uint32_t image = *sc->last_released;
    out.texture = sc->textures[image];
    out.target = sc->target;
    out.array_index = sub.imageArrayIndex;
    out.rect = r;
    out.width = sc->info.width;
    out.height = sc->info.height;
    out.fence = static_cast<GLsync>(sc->release_fences[image]);
    log = {{"swapchain", sc->handle}, {"image", image}, {"rect", {r.offset.x, r.offset.y, r.extent.width, r.extent.height}},
           {"array_index", sub.imageArrayIndex}};
    return XR_SUCCESS;
}

XrResult layerSpace(const Session& s, XrSpace handle, Eigen::Isometry3d& pose) {
    Space* sp = runtime().registry.get<Space>(id(handle), Kind::Space);
    if (!sp || sp->session != &s) return XR_ERROR_HANDLE_INVALID;
    spaceInStage(*sp, pose);  // an untracked space keeps its last pose: the layer is still drawn
    return XR_SUCCESS;
}

// Turns the submitted layers into compositor layers, checking each as the specification asks.
XrResult readLayers(Session& s, const XrFrameEndInfo& info, std::vector<CompositeLayer>& layers, nlohmann::json& log) {
    if (info.layerCount > kMaxLayerCount) return XR_ERROR_LAYER_LIMIT_EXCEEDED;
    if (info.layerCount > 0 && !info.layers) return XR_ERROR_VALIDATION_FAILURE;
    for (std::uint32_t i = 0; i < info.layerCount; ++i) {
        const XrCompositionLayerBaseHeader* base = info.layers[i];
        if (!base) return XR_ERROR_LAYER_INVALID;
        CompositeLayer layer;
        nlohmann::json entry;
        if (base->type == XR_TYPE_COMPOSITION_LAYER_PROJECTION) {
            const auto* p = reinterpret_cast<const XrCompositionLayerProjection*>(base);
            if (p->viewCount != 2 || !p->views) return XR_ERROR_VALIDATION_FAILURE;
            Eigen::Isometry3d space;
            if (XrResult r = layerSpace(s, p->space, space); XR_FAILED(r)) return r;
            layer.type = CompositeLayer::Type::Projection;
            layer.flags = p->layerFlags;
            entry = {{"type", "projection"}, {"flags", p->layerFlags}, {"space", spaceName(id(p->space))}};
            for (int eye : {0, 1}) {
                const XrCompositionLayerProjectionView& v = p->views[eye];
                if (v.type != XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW) return XR_ERROR_VALIDATION_FAILURE;
                if (!validPose(v.pose)) return XR_ERROR_POSE_INVALID;
                nlohmann::json sub;
                if (XrResult r = subImage(s, v.subImage, layer.views[eye], sub); XR_FAILED(r)) return r;
                layer.view_orientation[eye] = Eigen::Quaterniond((space * toIsometry(v.pose)).rotation());
                layer.view_fov[eye] = v.fov;
                entry["views"].push_back(sub);
            }
        } else if (base->type == XR_TYPE_COMPOSITION_LAYER_QUAD) {
            const auto* q = reinterpret_cast<const XrCompositionLayerQuad*>(base);
            if (!validPose(q->pose)) return XR_ERROR_POSE_INVALID;
            if (!(q->size.width > 0) || !(q->size.height > 0) || !std::isfinite(q->size.width) || !std::isfinite(q->size.height))
                return XR_ERROR_VALIDATION_FAILURE;
            if (q->eyeVisibility > XR_EYE_VISIBILITY_RIGHT) return XR_ERROR_VALIDATION_FAILURE;
            Eigen::Isometry3d space;
            if (XrResult r = layerSpace(s, q->space, space); XR_FAILED(r)) return r;
            layer.type = CompositeLayer::Type::Quad;
            layer.flags = q->layerFlags;
            layer.quad_in_stage = space * toIsometry(q->pose);
            layer.quad_size = q->size;
            layer.visibility = q->eyeVisibility;
            nlohmann::json sub;
            if (XrResult r = subImage(s, q->subImage, layer.quad, sub); XR_FAILED(r)) return r;
            entry = {{"type", "quad"}, {"flags", q->layerFlags}, {"space", spaceName(id(q->space))}, {"sub_image", sub},
                     {"size_m", {q->size.width, q->size.height}}, {"eye_visibility", static_cast<int>(q->eyeVisibility)}};
        } else if (base->type == XR_TYPE_COMPOSITION_LAYER_PASSTHROUGH_FB && s.instance->enabled(XR_FB_PASSTHROUGH_EXTENSION_NAME)) {
            const auto* pt = reinterpret_cast<const XrCompositionLayerPassthroughFB*>(base);
            PassthroughLayer* pl = runtime().registry.get<PassthroughLayer>(id(pt->layerHandle), Kind::PassthroughLayer);
            if (!pl || pl->passthrough->session != &s) return XR_ERROR_HANDLE_INVALID;
            layer.type = CompositeLayer::Type::Passthrough;
            layer.flags = pt->flags;
            // A paused layer, or passthrough stopped, shows nothing (the layer is skipped).
            layer.opacity = pl->running && pl->passthrough->running ? pl->opacity : 0.f;
            entry = {{"type", "passthrough_fb"}, {"flags", pt->flags}, {"running", pl->running && pl->passthrough->running},
                     {"opacity", pl->opacity}};
            if (layer.opacity <= 0.f) {
                log.push_back(entry);
                continue;
            }
        } else {
            return XR_ERROR_LAYER_INVALID;  // cube, cylinder, equirect: extensions this runtime does not offer
        }
        log.push_back(entry);
        layers.push_back(layer);
    }
    return XR_SUCCESS;
}

}  // namespace

void setSessionState(Session& s, XrSessionState state) {
    s.state = state;
    XrEventDataBuffer buffer{};
    auto* e = reinterpret_cast<XrEventDataSessionStateChanged*>(&buffer);
    e->type = XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED;
    e->session = handleOf<XrSession>(s.handle);
    e->state = state;
    e->time = s.last_predicted_ns ? s.last_predicted_ns : nowNs();
    pushEvent(*s.instance, buffer);
    if (s.frame_log) s.frame_log->write({{"kind", "state"}, {"state", stateName(state)}, {"frame", s.frames_waited}});
}

std::array<EyeView, 2> eyeViews(const Session& s) {
    std::array<EyeView, 2> eyes;
    const Eigen::Isometry3d head = s.devices.head.isometry();
    for (int eye : {0, 1}) {
        Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
        offset.translation().x() = (eye == 0 ? -0.5 : 0.5) * s.instance->settings.ipd_m;
        eyes[eye].eye_in_stage = head * offset;
        eyes[eye].fov = eyeFov(eye);
    }
    return eyes;
}

Session::Session() : Object(Kind::Session) {}

Session::~Session() {
    // GL objects die in the runtime's context; the binding goes last.
    window.reset();
    if (gl && (compositor || world)) {
        try {
            auto scope = gl->useRuntimeContext();
            compositor.reset();
            world.reset();
        } catch (const std::exception& e) {
            logError(std::string("destroying a session: ") + e.what());
        }
    }
    if (instance && instance->session == handle) instance->session = 0;
}

namespace api {

XrResult xrCreateSession(XrInstance instance, const XrSessionCreateInfo* info, XrSession* session) {
    MRC_XR_LOCK;
    MRC_XR_GET(Instance, inst, instance, Kind::Instance);
    MRC_XR_CHECK_TYPE(info, XR_TYPE_SESSION_CREATE_INFO);
    if (!session) return XR_ERROR_VALIDATION_FAILURE;
    if (info->systemId != kSystemId || !inst->system_queried) return XR_ERROR_SYSTEM_INVALID;
    if (info->createFlags != 0) return XR_ERROR_VALIDATION_FAILURE;
    if (inst->session) return XR_ERROR_LIMIT_REACHED;  // one session at a time, as on a headset
    const auto* glx = findInChain<XrGraphicsBindingOpenGLXlibKHR>(info->next, XR_TYPE_GRAPHICS_BINDING_OPENGL_XLIB_KHR);
    const auto* egl = findInChain<XrGraphicsBindingEGLMNDX>(info->next, XR_TYPE_GRAPHICS_BINDING_EGL_MNDX);
    if (glx && !inst->enabled(XR_KHR_OPENGL_ENABLE_EXTENSION_NAME)) glx = nullptr;
    if (egl && !inst->enabled(XR_MNDX_EGL_ENABLE_EXTENSION_NAME)) egl = nullptr;
    if (!glx && !egl) return XR_ERROR_GRAPHICS_DEVICE_INVALID;  // no binding of an enabled graphics extension
    if (!inst->graphics_requirements_queried) return XR_ERROR_GRAPHICS_REQUIREMENTS_CALL_MISSING;
    auto object = std::make_unique<Session>();
    object->instance = inst;
    try {
        object->gl = glx ? makeGlxBinding(*glx) : makeEglBinding(*egl);
        auto scope = object->gl->useRuntimeContext();
        GLint major = 0, minor = 0;
        glGetIntegerv(GL_MAJOR_VERSION, &major);
        glGetIntegerv(GL_MINOR_VERSION, &minor);
        if (major * 10 + minor < 45) throw GlBindingError(XR_ERROR_GRAPHICS_DEVICE_INVALID, "the compositor needs OpenGL 4.5");
        object->compositor = std::make_unique<Compositor>(inst->settings.eye_width, inst->settings.eye_height);
    } catch (const GlBindingError& e) {
        logError(e.what());
        return e.result;
    } catch (const std::exception& e) {
        logError(e.what());
        return XR_ERROR_RUNTIME_FAILURE;
    }
    if (!inst->settings.frame_log.empty()) {
        try {
            object->frame_log = std::make_unique<FrameLog>(inst->settings.frame_log);
        } catch (const std::exception& e) {
            logError(e.what());
            return XR_ERROR_RUNTIME_FAILURE;
        }
    }
    const WindowMode mode = inst->settings.window;
    if (object->gl->xDisplay() && (mode == WindowMode::Left || mode == WindowMode::Right || mode == WindowMode::Both ||
                                   (mode == WindowMode::Auto && !inst->script))) {
        try {
            const auto eyes = mode == WindowMode::Left ? DesktopWindow::Eyes::Left
                              : mode == WindowMode::Right ? DesktopWindow::Eyes::Right
                                                          : DesktopWindow::Eyes::Both;
            object->window = std::make_unique<DesktopWindow>(*object->gl, inst->settings.eye_width, inst->settings.eye_height, eyes,
                                                             "MR-Compare headset simulator (" + profileName(inst->settings.profile) +
                                                                 "): " + inst->application_name);
        } catch (const std::exception& e) {
            logError(std::string("no desktop window: ") + e.what());  // the session runs on without one
        }
    }
    object->devices = inst->script ? inst->script->at(0) : DeviceState::standing(inst->settings.head_height_m);
    object->last_input = std::chrono::steady_clock::now();
    // LOCAL starts where the head is, turned to its heading, at eye height (specification 7.1).
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
    local.translation() = object->devices.head.position;
    const Eigen::Vector3d forward = object->devices.head.orientation * Eigen::Vector3d(0, 0, -1);
    local.linear() = Eigen::AngleAxisd(std::atan2(-forward.x(), -forward.z()), Eigen::Vector3d::UnitY()).toRotationMatrix();
    object->local_in_stage = local;
    Session* s = object.get();
    const std::uint64_t handle = runtime().registry.add(std::move(object), inst->handle);
    inst->session = handle;
    if (s->frame_log)
        s->frame_log->write({{"kind", "session"}, {"application", inst->application_name}, {"profile", profileName(inst->settings.profile)},
                             {"graphics", s->gl->name()}, {"eye_size", {inst->settings.eye_width, inst->settings.eye_height}},
                             {"refresh_hz", inst->settings.refresh_hz}});
    setSessionState(*s, XR_SESSION_STATE_IDLE);
    setSessionState(*s, XR_SESSION_STATE_READY);
    *session = handleOf<XrSession>(handle);
    return XR_SUCCESS;
}

XrResult xrDestroySession(XrSession session) {
    MRC_XR_LOCK;
    MRC_XR_GET(Session, s, session, Kind::Session);
    runtime().registry.destroy(s->handle);
    return XR_SUCCESS;
}

XrResult xrBeginSession(XrSession session, const XrSessionBeginInfo* info) {
    MRC_XR_LOCK;
    MRC_XR_GET(Session, s, session, Kind::Session);
    MRC_XR_CHECK_TYPE(info, XR_TYPE_SESSION_BEGIN_INFO);
    if (s->loss_pending) return XR_ERROR_SESSION_LOST;
    if (info->primaryViewConfigurationType != XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO)
        return XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
    if (s->running) return XR_ERROR_SESSION_RUNNING;
    if (s->state != XR_SESSION_STATE_READY) return XR_ERROR_SESSION_NOT_READY;
    s->running = true;
    s->view_configuration = info->primaryViewConfigurationType;
    s->time_origin_ns = nowNs();
    s->clock_start = std::chrono::steady_clock::now();
    s->frames_waited = 0;
    s->frame_waited = s->frame_begun = false;
    return XR_SUCCESS;
}

XrResult xrEndSession(XrSession session) {
    MRC_XR_LOCK;
    MRC_XR_GET(Session, s, session, Kind::Session);
    if (s->loss_pending) return XR_ERROR_SESSION_LOST;
    if (!s->running) return XR_ERROR_SESSION_NOT_RUNNING;
    if (s->state != XR_SESSION_STATE_STOPPING) return XR_ERROR_SESSION_NOT_STOPPING;
    s->running = false;
    s->frame_waited = s->frame_begun = false;
    setSessionState(*s, XR_SESSION_STATE_IDLE);
    if (s->exit_requested) setSessionState(*s, XR_SESSION_STATE_EXITING);
    else setSessionState(*s, XR_SESSION_STATE_READY);  // the headset is still on: ready to run again
    return XR_SUCCESS;
}

XrResult xrRequestExitSession(XrSession session) {
    MRC_XR_LOCK;
    MRC_XR_GET(Session, s, session, Kind::Session);
    if (s->loss_pending) return XR_ERROR_SESSION_LOST;
    if (!s->running) return XR_ERROR_SESSION_NOT_RUNNING;
    s->exit_requested = true;
    beginStopping(*s);
    return XR_SUCCESS;
}

XrResult xrWaitFrame(XrSession session, const XrFrameWaitInfo* info, XrFrameState* state) {
    std::unique_lock<std::recursive_mutex> lock(runtime().mutex);
    MRC_XR_GET(Session, s, session, Kind::Session);
    if (info && info->type != XR_TYPE_FRAME_WAIT_INFO) return XR_ERROR_VALIDATION_FAILURE;
    MRC_XR_CHECK_TYPE(state, XR_TYPE_FRAME_STATE);
    if (s->loss_pending) return XR_ERROR_SESSION_LOST;
    if (!s->running) return XR_ERROR_SESSION_NOT_RUNNING;
    const std::uint64_t frame = s->frames_waited;
    const XrTime period = periodNs(*s);
    XrTime predicted = s->time_origin_ns + static_cast<XrTime>(frame + 1) * period;
    // Monotonic and on the refresh grid: after a late frame skipped slots, the next display is the
    // slot after the last one given (last + 1 would leave the grid).
    if (s->last_predicted_ns > 0 && predicted <= s->last_predicted_ns) predicted = s->last_predicted_ns + period;
    if (s->instance->settings.refresh_hz > 0) {
        // Paced: return one period before the frame's display; a late application skips to the next
        // slot. Decided after the grid step above, so that an application that was late once and is
        // fast again waits as on a real runtime instead of running ahead of the display.
        const XrTime now = nowNs();
        while (predicted <= now) predicted += period;
        const XrTime wake = predicted - period;
        if (wake > now) {
            const std::uint64_t handle = s->handle;
            lock.unlock();  // other threads (xrPollEvent, input) go on while this one sleeps
            std::this_thread::sleep_for(std::chrono::nanoseconds(wake - now));
            lock.lock();
            s = runtime().registry.get<Session>(handle, Kind::Session);
            if (!s) return XR_ERROR_HANDLE_INVALID;
        }
    }
    s->last_predicted_ns = predicted;
    s->frames_waited = frame + 1;
    s->frame_waited = true;
    runPendingRequests(*s->instance);
    // Where the devices are at this frame, and what the script makes happen.
    if (s->instance->script) {
        s->devices = s->instance->script->at(frame);
        for (const ScriptEvent& e : s->instance->script->eventsAt(frame)) {
            if (e.type == ScriptEvent::Type::LoseSession) {
                s->loss_pending = true;
                setSessionState(*s, XR_SESSION_STATE_LOSS_PENDING);
            } else if (e.type == ScriptEvent::Type::RequestExit) {
                s->exit_requested = true;
                beginStopping(*s);
            } else if (e.type == ScriptEvent::Type::MoveAnchor) {
                moveAnchors(*s, e.anchor, e.translation_m, e.yaw_deg);
            } else if (e.type == ScriptEvent::Type::ResetReferenceSpace) {
                Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
                local.translation() = s->devices.head.position;
                const Eigen::Vector3d f = s->devices.head.orientation * Eigen::Vector3d(0, 0, -1);
                local.linear() = Eigen::AngleAxisd(std::atan2(-f.x(), -f.z()), Eigen::Vector3d::UnitY()).toRotationMatrix();
                referenceSpaceChanged(*s, XR_REFERENCE_SPACE_TYPE_LOCAL, s->local_in_stage.inverse() * local);
                s->local_in_stage = local;
            }
        }
    }
    if (s->window) {
        const auto now = std::chrono::steady_clock::now();
        const double dt = std::min(0.1, std::chrono::duration<double>(now - s->last_input).count());
        s->last_input = now;
        DeviceState ignored = s->devices;
        const bool stay = s->window->pollInput(s->instance->script ? ignored : s->devices, dt);
        if (!stay && !s->exit_requested) {  // the user left from the window, as from a headset's menu
            s->exit_requested = true;
            beginStopping(*s);
        }
    }
    if (s->state == XR_SESSION_STATE_READY) setSessionState(*s, XR_SESSION_STATE_SYNCHRONIZED);
    state->predictedDisplayTime = predicted;
    state->predictedDisplayPeriod = period;
    state->shouldRender = (s->state == XR_SESSION_STATE_VISIBLE || s->state == XR_SESSION_STATE_FOCUSED) ? XR_TRUE : XR_FALSE;
    if (s->loss_pending) return XR_SESSION_LOSS_PENDING;
    return XR_SUCCESS;
}

XrResult xrBeginFrame(XrSession session, const XrFrameBeginInfo* info) {
    MRC_XR_LOCK;
    MRC_XR_GET(Session, s, session, Kind::Session);
    if (info && info->type != XR_TYPE_FRAME_BEGIN_INFO) return XR_ERROR_VALIDATION_FAILURE;
    if (s->loss_pending) return XR_ERROR_SESSION_LOST;
    if (!s->running) return XR_ERROR_SESSION_NOT_RUNNING;
    if (!s->frame_waited) return XR_ERROR_CALL_ORDER_INVALID;
    s->frame_waited = false;
    s->frame_index = s->frames_waited - 1;
    if (s->frame_begun) return XR_FRAME_DISCARDED;  // the previous frame was never ended
    s->frame_begun = true;
    return XR_SUCCESS;
}

XrResult xrEndFrame(XrSession session, const XrFrameEndInfo* info) {
    MRC_XR_LOCK;
    MRC_XR_GET(Session, s, session, Kind::Session);
    MRC_XR_CHECK_TYPE(info, XR_TYPE_FRAME_END_INFO);
    if (s->loss_pending) return XR_ERROR_SESSION_LOST;
    if (!s->running) return XR_ERROR_SESSION_NOT_RUNNING;
    if (!s->frame_begun) return XR_ERROR_CALL_ORDER_INVALID;
    if (info->displayTime <= 0) return XR_ERROR_TIME_INVALID;
    const auto modes = blendModesOf(s->instance->settings.profile);
    if (std::find(modes.begin(), modes.end(), info->environmentBlendMode) == modes.end())
        return XR_ERROR_ENVIRONMENT_BLEND_MODE_UNSUPPORTED;
    std::vector<CompositeLayer> layers;
    nlohmann::json layer_log = nlohmann::json::array();
    if (XrResult r = readLayers(*s, *info, layers, layer_log); XR_FAILED(r)) return r;
    s->frame_begun = false;
    const std::uint64_t frame = s->frame_index;
    ++s->frames_ended;

    const bool visible = s->state == XR_SESSION_STATE_VISIBLE || s->state == XR_SESSION_STATE_FOCUSED;
    const bool capture = s->instance->script && s->instance->script->captures(frame) && !s->instance->settings.capture_dir.empty();
    nlohmann::json captured = nlohmann::json::array();
    std::string line_screenshot;
    double compose_ms = 0.0;
    const auto compose_start = std::chrono::steady_clock::now();
    try {
        auto scope = s->gl->useRuntimeContext();
        const auto eyes = eyeViews(*s);
        std::array<GLuint, 2> world{};
        const bool needs_world =
            info->environmentBlendMode == XR_ENVIRONMENT_BLEND_MODE_ALPHA_BLEND ||
            std::any_of(layers.begin(), layers.end(), [](const CompositeLayer& l) { return l.type == CompositeLayer::Type::Passthrough; });
        if (needs_world) {
            if (!s->world)
                s->world = std::make_shared<PassthroughWorld>(s->instance->settings.world, s->instance->settings.world_options,
                                                              s->instance->settings.eye_width, s->instance->settings.eye_height);
            world = s->world->render(eyes);
        }
        s->compositor->composite(visible ? layers : std::vector<CompositeLayer>{}, eyes, info->environmentBlendMode, world);
        if (s->instance->settings.synchronous_frames) glFinish();
        compose_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - compose_start).count();
        if (s->window) s->window->present(*s->compositor);
        const bool screenshot = (s->instance->script && s->instance->script->screenshots(frame)) ||
                                (s->window && s->window->takeScreenshotRequest());
        if (screenshot) {
            const auto dir = s->instance->settings.capture_dir.empty() ? std::filesystem::current_path() : s->instance->settings.capture_dir;
            line_screenshot = writeHeadsetScreenshot(dir, s->compositor->readEye(0), s->compositor->width(), s->compositor->height()).string();
        }
        if (capture) {
            for (int eye : {0, 1})
                captured.push_back(writeEyeCapture(s->instance->settings.capture_dir, frame, eye, s->compositor->readEye(eye),
                                                   s->compositor->width(), s->compositor->height())
                                       .string());
        }
    } catch (const std::exception& e) {
        logError(std::string("composing frame ") + std::to_string(frame) + ": " + e.what());
        return XR_ERROR_RUNTIME_FAILURE;
    }
    if (s->frame_log) {
        nlohmann::json line = {{"kind", "frame"},
                               {"frame", frame},
                               {"display_time_ns", info->displayTime},
                               {"predicted_display_time_ns", s->last_predicted_ns},
                               {"blend_mode", info->environmentBlendMode == XR_ENVIRONMENT_BLEND_MODE_ALPHA_BLEND ? "ALPHA_BLEND" : "OPAQUE"},
                               {"state", stateName(s->state)},
                               {"layers", layer_log}};
        // Wall time of the composition (and of the passthrough cameras); with MRC_XR_SIM_SYNC=1 it
        // includes the GPU's work, otherwise only its submission.
        line["compose_ms"] = compose_ms;
        if (!captured.empty()) line["captures"] = captured;
        if (!line_screenshot.empty()) line["screenshot"] = line_screenshot;
        s->frame_log->write(line);
    }
    // The first frame the application ends makes the session visible and, with input, focused.
    if (s->state == XR_SESSION_STATE_SYNCHRONIZED && !s->exit_requested) {
        setSessionState(*s, XR_SESSION_STATE_VISIBLE);
        setSessionState(*s, XR_SESSION_STATE_FOCUSED);
    }
    return XR_SUCCESS;
}

XrResult xrLocateViews(XrSession session, const XrViewLocateInfo* info, XrViewState* view_state, uint32_t capacity, uint32_t* count,
                       XrView* views) {
    MRC_XR_LOCK;
    MRC_XR_GET(Session, s, session, Kind::Session);
    MRC_XR_CHECK_TYPE(info, XR_TYPE_VIEW_LOCATE_INFO);
    MRC_XR_CHECK_TYPE(view_state, XR_TYPE_VIEW_STATE);
    if (!count) return XR_ERROR_VALIDATION_FAILURE;
    if (info->viewConfigurationType != XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO) return XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
    if (info->displayTime <= 0) return XR_ERROR_TIME_INVALID;
    Space* base = runtime().registry.get<Space>(id(info->space), Kind::Space);
    if (!base || base->session != s) return XR_ERROR_HANDLE_INVALID;
    *count = 2;
    if (capacity == 0) return XR_SUCCESS;
    if (capacity < 2) return XR_ERROR_SIZE_INSUFFICIENT;
    if (!views) return XR_ERROR_VALIDATION_FAILURE;
    for (uint32_t i = 0; i < 2; ++i)
        if (views[i].type != XR_TYPE_VIEW) return XR_ERROR_VALIDATION_FAILURE;
    Eigen::Isometry3d base_pose;
    const bool tracked = spaceInStage(*base, base_pose);
    const auto eyes = eyeViews(*s);
    for (int eye : {0, 1}) {
        views[eye].pose = toPosef(base_pose.inverse() * eyes[eye].eye_in_stage);
        views[eye].fov = eyes[eye].fov;
    }
    view_state->viewStateFlags = tracked ? (XR_VIEW_STATE_ORIENTATION_VALID_BIT | XR_VIEW_STATE_POSITION_VALID_BIT |
                                            XR_VIEW_STATE_ORIENTATION_TRACKED_BIT | XR_VIEW_STATE_POSITION_TRACKED_BIT)
                                         : 0;
    return XR_SUCCESS;
}

}  // namespace api
}  // namespace mrc::xrsim
