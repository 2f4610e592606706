#include "passthrough_preview.h"

#include "openxr_util.h"
#include "platform_glx.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <vector>

namespace mrc::xr {


PreviewResult runPassthroughPreview() {
    PreviewResult result;
    XrInstance instance = XR_NULL_HANDLE;
    std::unique_ptr<GlxPlatform> platform_owner;  // outlives the instance: the runtime cleans up in its context
    try {
        platform_owner = std::make_unique<GlxPlatform>();
        GlxPlatform& platform = *platform_owner;
        const bool fb_passthrough = offered(XR_FB_PASSTHROUGH_EXTENSION_NAME);
        std::vector<const char*> extensions = {XR_KHR_OPENGL_ENABLE_EXTENSION_NAME};
        if (fb_passthrough) extensions.push_back(XR_FB_PASSTHROUGH_EXTENSION_NAME);
        XrInstanceCreateInfo info{XR_TYPE_INSTANCE_CREATE_INFO};
        std::strcpy(info.applicationInfo.applicationName, "mrcompare-xr");
        info.applicationInfo.apiVersion = XR_MAKE_VERSION(1, 0, 0);  // the 1.0.20 loader refuses 1.1
        info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
        info.enabledExtensionNames = extensions.data();
        check(instance, xrCreateInstance(&info, &instance), "xrCreateInstance");
        XrSystemGetInfo system_info{XR_TYPE_SYSTEM_GET_INFO};
        system_info.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
        XrSystemId system = XR_NULL_SYSTEM_ID;
        check(instance, xrGetSystem(instance, &system_info, &system), "xrGetSystem (is the headset connected?)");
        uint32_t count = 0;
        std::vector<XrEnvironmentBlendMode> modes(4);
        check(instance, xrEnumerateEnvironmentBlendModes(instance, system, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, 4, &count, modes.data()),
              "xrEnumerateEnvironmentBlendModes");
        modes.resize(count);
        const bool alpha_blend = std::find(modes.begin(), modes.end(), XR_ENVIRONMENT_BLEND_MODE_ALPHA_BLEND) != modes.end();
        result.passthrough = fb_passthrough ? "XR_FB_passthrough" : alpha_blend ? "ALPHA_BLEND" : "none";
        const XrEnvironmentBlendMode blend = !fb_passthrough && alpha_blend ? XR_ENVIRONMENT_BLEND_MODE_ALPHA_BLEND : XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
        std::array<XrViewConfigurationView, 2> views{{{XR_TYPE_VIEW_CONFIGURATION_VIEW}, {XR_TYPE_VIEW_CONFIGURATION_VIEW}}};
        check(instance, xrEnumerateViewConfigurationViews(instance, system, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, 2, &count, views.data()),
              "xrEnumerateViewConfigurationViews");
        XrGraphicsRequirementsOpenGLKHR requirements{XR_TYPE_GRAPHICS_REQUIREMENTS_OPENGL_KHR};
        check(instance, function<PFN_xrGetOpenGLGraphicsRequirementsKHR>(instance, "xrGetOpenGLGraphicsRequirementsKHR")(instance, system, &requirements),
              "xrGetOpenGLGraphicsRequirementsKHR");
        const XrGraphicsBindingOpenGLXlibKHR binding = platform.binding();
        XrSessionCreateInfo session_info{XR_TYPE_SESSION_CREATE_INFO};
        session_info.next = &binding;
        session_info.systemId = system;
        XrSession session = XR_NULL_HANDLE;
        check(instance, xrCreateSession(instance, &session_info, &session), "xrCreateSession");
        XrReferenceSpaceCreateInfo space_info{XR_TYPE_REFERENCE_SPACE_CREATE_INFO};
        space_info.referenceSpaceType = XR_REFERENCE_SPACE_TYPE_LOCAL;
        space_info.poseInReferenceSpace.orientation.w = 1.f;
        XrSpace local = XR_NULL_HANDLE;
        check(instance, xrCreateReferenceSpace(session, &space_info, &local), "xrCreateReferenceSpace");

        // One small transparent (or grey) image stretched over each eye's view: the projection layer.
        const int w = 64, h = 64;
        XrSwapchainCreateInfo sc_info{XR_TYPE_SWAPCHAIN_CREATE_INFO};
        sc_info.usageFlags = XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT;
        sc_info.format = GL_SRGB8_ALPHA8;
        sc_info.sampleCount = sc_info.faceCount = sc_info.arraySize = sc_info.mipCount = 1;
        sc_info.width = 2 * w;
        sc_info.height = h;
        XrSwapchain swapchain = XR_NULL_HANDLE;
        check(instance, xrCreateSwapchain(session, &sc_info, &swapchain), "xrCreateSwapchain");
        std::vector<XrSwapchainImageOpenGLKHR> images(3, {XR_TYPE_SWAPCHAIN_IMAGE_OPENGL_KHR});
        check(instance, xrEnumerateSwapchainImages(swapchain, 3, &count, reinterpret_cast<XrSwapchainImageBaseHeader*>(images.data())),
              "xrEnumerateSwapchainImages");
        GLuint fbo = 0;
        glGenFramebuffers(1, &fbo);

        XrPassthroughLayerFB passthrough_layer = XR_NULL_HANDLE;
        if (fb_passthrough) {
            XrPassthroughCreateInfoFB p{XR_TYPE_PASSTHROUGH_CREATE_INFO_FB};
            p.flags = XR_PASSTHROUGH_IS_RUNNING_AT_CREATION_BIT_FB;
            XrPassthroughFB passthrough = XR_NULL_HANDLE;
            check(instance, function<PFN_xrCreatePassthroughFB>(instance, "xrCreatePassthroughFB")(session, &p, &passthrough),
                  "xrCreatePassthroughFB");
            XrPassthroughLayerCreateInfoFB l{XR_TYPE_PASSTHROUGH_LAYER_CREATE_INFO_FB};
            l.passthrough = passthrough;
            l.flags = XR_PASSTHROUGH_IS_RUNNING_AT_CREATION_BIT_FB;
            l.purpose = XR_PASSTHROUGH_LAYER_PURPOSE_RECONSTRUCTION_FB;
            check(instance, function<PFN_xrCreatePassthroughLayerFB>(instance, "xrCreatePassthroughLayerFB")(session, &l, &passthrough_layer),
                  "xrCreatePassthroughLayerFB");
        }

        bool running = false, done = false;
        while (!done) {
            XrEventDataBuffer event{XR_TYPE_EVENT_DATA_BUFFER};
            while (xrPollEvent(instance, &event) == XR_SUCCESS) {
                if (event.type == XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED) {
                    const auto state = reinterpret_cast<XrEventDataSessionStateChanged*>(&event)->state;
                    if (state == XR_SESSION_STATE_READY) {
                        XrSessionBeginInfo begin{XR_TYPE_SESSION_BEGIN_INFO};
                        begin.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
                        check(instance, xrBeginSession(session, &begin), "xrBeginSession");
                        running = true;
                    } else if (state == XR_SESSION_STATE_STOPPING) {
                        check(instance, xrEndSession(session), "xrEndSession");
                        running = false;
                    } else if (state == XR_SESSION_STATE_EXITING || state == XR_SESSION_STATE_LOSS_PENDING) {
                        done = true;
                        if (state == XR_SESSION_STATE_LOSS_PENDING) result.error = "the runtime lost the session";
                    }
                } else if (event.type == XR_TYPE_EVENT_DATA_INSTANCE_LOSS_PENDING) {
                    done = true;
                    result.error = "the runtime is going away";
                }
                event = {XR_TYPE_EVENT_DATA_BUFFER};
            }
            if (!running || done) continue;
            XrFrameState frame{XR_TYPE_FRAME_STATE};
            check(instance, xrWaitFrame(session, nullptr, &frame), "xrWaitFrame");
            check(instance, xrBeginFrame(session, nullptr), "xrBeginFrame");
            std::vector<const XrCompositionLayerBaseHeader*> layers;
            XrCompositionLayerPassthroughFB pt{XR_TYPE_COMPOSITION_LAYER_PASSTHROUGH_FB};
            XrCompositionLayerProjection projection{XR_TYPE_COMPOSITION_LAYER_PROJECTION};
            std::array<XrCompositionLayerProjectionView, 2> projection_views{};
            if (frame.shouldRender) {
                uint32_t index = 0;
                check(instance, xrAcquireSwapchainImage(swapchain, nullptr, &index), "xrAcquireSwapchainImage");
                XrSwapchainImageWaitInfo wait{XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO};
                wait.timeout = XR_INFINITE_DURATION;
                check(instance, xrWaitSwapchainImage(swapchain, &wait), "xrWaitSwapchainImage");
                glBindFramebuffer(GL_FRAMEBUFFER, fbo);
                glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, images[index].image, 0);
                // Transparent where the room shows through; grey without passthrough.
                if (result.passthrough == "none") glClearColor(0.2f, 0.2f, 0.22f, 1.f);
                else glClearColor(0.f, 0.f, 0.f, 0.f);
                glClear(GL_COLOR_BUFFER_BIT);
                glBindFramebuffer(GL_FRAMEBUFFER, 0);
                check(instance, xrReleaseSwapchainImage(swapchain, nullptr), "xrReleaseSwapchainImage");
                XrViewLocateInfo locate{XR_TYPE_VIEW_LOCATE_INFO};
                locate.viewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
                locate.displayTime = frame.predictedDisplayTime;
                locate.space = local;
                XrViewState view_state{XR_TYPE_VIEW_STATE};
                std::array<XrView, 2> located{{{XR_TYPE_VIEW}, {XR_TYPE_VIEW}}};
                check(instance, xrLocateViews(session, &locate, &view_state, 2, &count, located.data()), "xrLocateViews");
                for (int eye : {0, 1}) {
                    projection_views[eye] = {XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW};
                    projection_views[eye].pose = located[eye].pose;
                    projection_views[eye].fov = located[eye].fov;
                    projection_views[eye].subImage.swapchain = swapchain;
                    projection_views[eye].subImage.imageRect = {{eye * w, 0}, {w, h}};
                }
                projection.space = local;
                projection.viewCount = 2;
                projection.views = projection_views.data();
                projection.layerFlags = XR_COMPOSITION_LAYER_BLEND_TEXTURE_SOURCE_ALPHA_BIT;
                if (passthrough_layer) {
                    pt.layerHandle = passthrough_layer;
                    layers.push_back(reinterpret_cast<XrCompositionLayerBaseHeader*>(&pt));
                }
                layers.push_back(reinterpret_cast<XrCompositionLayerBaseHeader*>(&projection));
            }
            XrFrameEndInfo end{XR_TYPE_FRAME_END_INFO};
            end.displayTime = frame.predictedDisplayTime;
            end.environmentBlendMode = blend;
            end.layerCount = static_cast<uint32_t>(layers.size());
            end.layers = layers.data();
            check(instance, xrEndFrame(session, &end), "xrEndFrame");
            ++result.frames;
        }
        glDeleteFramebuffers(1, &fbo);
        result.ran = result.error.empty();
    } catch (const std::exception& e) {
        result.error = e.what();
    }
    if (instance) xrDestroyInstance(instance);  // and everything made from it
    platform_owner.reset();
    return result;
}

}  // namespace mrc::xr
