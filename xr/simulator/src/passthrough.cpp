// XR_FB_passthrough: one passthrough feature per session, started and paused; layers of purpose
// RECONSTRUCTION resumed and paused, with a style (opacity). The image is the simulated cameras'
// view of the "real world" scene (world.h), drawn where the application puts the layer.
// Projected passthrough needs geometry from XR_FB_triangle_mesh, which is not offered, so no
// geometry instance can be made.
#include "api_common.h"
#include "entry_points.h"

#include <cmath>

namespace mrc::xrsim {

namespace {

void passthroughStateChanged(Session& s, XrPassthroughStateChangedFlagsFB flags) {
    XrEventDataBuffer buffer{};
    auto* e = reinterpret_cast<XrEventDataPassthroughStateChangedFB*>(&buffer);
    e->type = XR_TYPE_EVENT_DATA_PASSTHROUGH_STATE_CHANGED_FB;
    e->flags = flags;
    pushEvent(*s.instance, buffer);
}

}  // namespace

namespace api {

XrResult xrCreatePassthroughFB(XrSession session, const XrPassthroughCreateInfoFB* info, XrPassthroughFB* out) {
    MRC_XR_LOCK;
    MRC_XR_GET(Session, s, session, Kind::Session);
    MRC_XR_CHECK_TYPE(info, XR_TYPE_PASSTHROUGH_CREATE_INFO_FB);
    if (!out) return XR_ERROR_VALIDATION_FAILURE;
    if (!s->instance->enabled(XR_FB_PASSTHROUGH_EXTENSION_NAME)) return XR_ERROR_FUNCTION_UNSUPPORTED;
    if (s->loss_pending) return XR_ERROR_SESSION_LOST;
    if (info->flags & ~static_cast<XrPassthroughFlagsFB>(XR_PASSTHROUGH_IS_RUNNING_AT_CREATION_BIT_FB)) return XR_ERROR_VALIDATION_FAILURE;
    if (s->passthrough && runtime().registry.find(s->passthrough)) return XR_ERROR_FEATURE_ALREADY_CREATED_PASSTHROUGH_FB;
    auto object = std::make_unique<Passthrough>();
    object->session = s;
    object->running = (info->flags & XR_PASSTHROUGH_IS_RUNNING_AT_CREATION_BIT_FB) != 0;
    s->passthrough = runtime().registry.add(std::move(object), s->handle);
    passthroughStateChanged(*s, 0);  // the cameras are ready at once (no XR_PASSTHROUGH_STATE_CHANGED_NON_RECOVERABLE_ERROR_BIT)
    *out = handleOf<XrPassthroughFB>(s->passthrough);
    return XR_SUCCESS;
}

XrResult xrDestroyPassthroughFB(XrPassthroughFB passthrough) {
    MRC_XR_LOCK;
    MRC_XR_GET(Passthrough, p, passthrough, Kind::Passthrough);
    p->session->passthrough = 0;
    runtime().registry.destroy(p->handle);  // its layers go with it
    return XR_SUCCESS;
}

XrResult xrPassthroughStartFB(XrPassthroughFB passthrough) {
    MRC_XR_LOCK;
    MRC_XR_GET(Passthrough, p, passthrough, Kind::Passthrough);
    p->running = true;
    return XR_SUCCESS;
}

XrResult xrPassthroughPauseFB(XrPassthroughFB passthrough) {
    MRC_XR_LOCK;
    MRC_XR_GET(Passthrough, p, passthrough, Kind::Passthrough);
    p->running = false;
    return XR_SUCCESS;
}

XrResult xrCreatePassthroughLayerFB(XrSession session, const XrPassthroughLayerCreateInfoFB* info, XrPassthroughLayerFB* out) {
    MRC_XR_LOCK;
    MRC_XR_GET(Session, s, session, Kind::Session);
    MRC_XR_CHECK_TYPE(info, XR_TYPE_PASSTHROUGH_LAYER_CREATE_INFO_FB);
    if (!out) return XR_ERROR_VALIDATION_FAILURE;
    MRC_XR_GET(Passthrough, p, info->passthrough, Kind::Passthrough);
    if (p->session != s) return XR_ERROR_HANDLE_INVALID;
    if (info->flags & ~static_cast<XrPassthroughFlagsFB>(XR_PASSTHROUGH_IS_RUNNING_AT_CREATION_BIT_FB)) return XR_ERROR_VALIDATION_FAILURE;
    if (info->purpose == XR_PASSTHROUGH_LAYER_PURPOSE_PROJECTED_FB) return XR_ERROR_FEATURE_UNSUPPORTED;  // needs XR_FB_triangle_mesh
    if (info->purpose != XR_PASSTHROUGH_LAYER_PURPOSE_RECONSTRUCTION_FB) return XR_ERROR_VALIDATION_FAILURE;
    auto object = std::make_unique<PassthroughLayer>();
    object->passthrough = p;
    object->running = (info->flags & XR_PASSTHROUGH_IS_RUNNING_AT_CREATION_BIT_FB) != 0;
    *out = handleOf<XrPassthroughLayerFB>(runtime().registry.add(std::move(object), p->handle));
    return XR_SUCCESS;
}

XrResult xrDestroyPassthroughLayerFB(XrPassthroughLayerFB layer) {
    MRC_XR_LOCK;
    MRC_XR_GET(PassthroughLayer, l, layer, Kind::PassthroughLayer);
    runtime().registry.destroy(l->handle);
    return XR_SUCCESS;
}

XrResult xrPassthroughLayerPauseFB(XrPassthroughLayerFB layer) {
    MRC_XR_LOCK;
    MRC_XR_GET(PassthroughLayer, l, layer, Kind::PassthroughLayer);
    l->running = false;
    return XR_SUCCESS;
}

XrResult xrPassthroughLayerResumeFB(XrPassthroughLayerFB layer) {
    MRC_XR_LOCK;
    MRC_XR_GET(PassthroughLayer, l, layer, Kind::PassthroughLayer);
    l->running = true;
    return XR_SUCCESS;
}

XrResult xrPassthroughLayerSetStyleFB(XrPassthroughLayerFB layer, const XrPassthroughStyleFB* style) {
    MRC_XR_LOCK;
    MRC_XR_GET(PassthroughLayer, l, layer, Kind::PassthroughLayer);
    MRC_XR_CHECK_TYPE(style, XR_TYPE_PASSTHROUGH_STYLE_FB);
    if (!std::isfinite(style->textureOpacityFactor) || style->textureOpacityFactor < 0.f || style->textureOpacityFactor > 1.f)
        return XR_ERROR_VALIDATION_FAILURE;
    l->opacity = style->textureOpacityFactor;
    l->edge_colour = {style->edgeColor.r, style->edgeColor.g, style->edgeColor.b, style->edgeColor.a};
    return XR_SUCCESS;
}

XrResult xrCreateGeometryInstanceFB(XrSession session, const XrGeometryInstanceCreateInfoFB* info, XrGeometryInstanceFB* out) {
    MRC_XR_LOCK;
    MRC_XR_GET(Session, s, session, Kind::Session);
    (void)s;
    MRC_XR_CHECK_TYPE(info, XR_TYPE_GEOMETRY_INSTANCE_CREATE_INFO_FB);
    if (!out) return XR_ERROR_VALIDATION_FAILURE;
    return XR_ERROR_HANDLE_INVALID;  // no XrTriangleMeshFB can exist without XR_FB_triangle_mesh
}

XrResult xrDestroyGeometryInstanceFB(XrGeometryInstanceFB instance) {
    (void)instance;
    return XR_ERROR_HANDLE_INVALID;
}

XrResult xrGeometryInstanceSetTransformFB(XrGeometryInstanceFB instance, const XrGeometryInstanceTransformFB* transformation) {
    (void)instance;
    (void)transformation;
    return XR_ERROR_HANDLE_INVALID;
}

}  // namespace api
}  // namespace mrc::xrsim
