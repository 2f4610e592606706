// Misuse of the simulator gets the specification's error codes, never a crash: invalid and
// destroyed handles, wrong structure types, calls out of order, unsupported formats and view
// counts, functions of extensions that were not enabled, bad input scripts.
#include "xr_client.h"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

using namespace mrc::xrtest;

namespace {

SimulatorEnvironment misuseEnvironment(const std::string& test, const std::string& script = {}) {
    SimulatorEnvironment env;
    env.profile = "vr-only";
    env.script_json = script;
    env.dir = std::filesystem::path(MRC_TEST_TMP_DIR) / "xr" / test;
    env.apply();
    return env;
}

XrFrameEndInfo emptyEnd(XrTime time) {
    XrFrameEndInfo end{XR_TYPE_FRAME_END_INFO};
    end.displayTime = time;
    end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
    return end;
}

}  // namespace

TEST(SimulatorMisuse, FrameCallsOutOfOrder) {
    misuseEnvironment("frame-order");
    Client c(Graphics::Egl, {});
    ASSERT_EQ(c.createSession(), XR_SUCCESS);
    XrFrameState state{XR_TYPE_FRAME_STATE};
    EXPECT_EQ(xrWaitFrame(c.session, nullptr, &state), XR_ERROR_SESSION_NOT_RUNNING);
    ASSERT_EQ(c.beginSession(), XR_SUCCESS);
    EXPECT_EQ(xrBeginFrame(c.session, nullptr), XR_ERROR_CALL_ORDER_INVALID);  // no xrWaitFrame yet
    auto end = emptyEnd(1);
    EXPECT_EQ(xrEndFrame(c.session, &end), XR_ERROR_CALL_ORDER_INVALID);      // no xrBeginFrame
    ASSERT_EQ(xrWaitFrame(c.session, nullptr, &state), XR_SUCCESS);
    ASSERT_EQ(xrBeginFrame(c.session, nullptr), XR_SUCCESS);
    end = emptyEnd(0);
    EXPECT_EQ(xrEndFrame(c.session, &end), XR_ERROR_TIME_INVALID);
    end = emptyEnd(state.predictedDisplayTime);
    end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_ALPHA_BLEND;  // vr-only has OPAQUE alone
    EXPECT_EQ(xrEndFrame(c.session, &end), XR_ERROR_ENVIRONMENT_BLEND_MODE_UNSUPPORTED);
    end = emptyEnd(state.predictedDisplayTime);
    EXPECT_EQ(xrEndFrame(c.session, &end), XR_SUCCESS);
    EXPECT_EQ(xrEndFrame(c.session, &end), XR_ERROR_CALL_ORDER_INVALID);  // ended twice
    ASSERT_EQ(xrWaitFrame(c.session, nullptr, &state), XR_SUCCESS);
    ASSERT_EQ(xrBeginFrame(c.session, nullptr), XR_SUCCESS);
    ASSERT_EQ(xrWaitFrame(c.session, nullptr, &state), XR_SUCCESS);
    EXPECT_EQ(xrBeginFrame(c.session, nullptr), XR_FRAME_DISCARDED);  // the previous frame was never ended
    end = emptyEnd(state.predictedDisplayTime);
    EXPECT_EQ(xrEndFrame(c.session, &end), XR_SUCCESS);
}

TEST(SimulatorMisuse, SwapchainImagesOutOfOrderAndBadFormats) {
    misuseEnvironment("swapchain-order");
    Client c(Graphics::Egl, {});
    ASSERT_EQ(c.createSession(), XR_SUCCESS);
    XrSwapchainCreateInfo info{XR_TYPE_SWAPCHAIN_CREATE_INFO};
    info.usageFlags = XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT;
    info.format = GL_RGB10_A2;  // not in the runtime's list
    info.sampleCount = 1;
    info.width = info.height = 16;
    info.faceCount = info.arraySize = info.mipCount = 1;
    XrSwapchain sc = XR_NULL_HANDLE;
    EXPECT_EQ(xrCreateSwapchain(c.session, &info, &sc), XR_ERROR_SWAPCHAIN_FORMAT_UNSUPPORTED);
    info.format = GL_RGBA8;
    info.sampleCount = 4;
    EXPECT_EQ(xrCreateSwapchain(c.session, &info, &sc), XR_ERROR_VALIDATION_FAILURE);  // max sample count is 1
    info.sampleCount = 1;
    info.type = XR_TYPE_SESSION_CREATE_INFO;
    EXPECT_EQ(xrCreateSwapchain(c.session, &info, &sc), XR_ERROR_VALIDATION_FAILURE);  // wrong structure type
    info.type = XR_TYPE_SWAPCHAIN_CREATE_INFO;
    ASSERT_EQ(xrCreateSwapchain(c.session, &info, &sc), XR_SUCCESS);
    EXPECT_EQ(xrReleaseSwapchainImage(sc, nullptr), XR_ERROR_CALL_ORDER_INVALID);  // nothing acquired
    XrSwapchainImageWaitInfo wait{XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO};
    wait.timeout = XR_INFINITE_DURATION;
    EXPECT_EQ(xrWaitSwapchainImage(sc, &wait), XR_ERROR_CALL_ORDER_INVALID);
    uint32_t index = 0;
    ASSERT_EQ(xrAcquireSwapchainImage(sc, nullptr, &index), XR_SUCCESS);
    EXPECT_EQ(xrReleaseSwapchainImage(sc, nullptr), XR_ERROR_CALL_ORDER_INVALID);  // not waited on
    ASSERT_EQ(xrWaitSwapchainImage(sc, &wait), XR_SUCCESS);
    ASSERT_EQ(xrReleaseSwapchainImage(sc, nullptr), XR_SUCCESS);
    for (int i = 0; i < 3; ++i) ASSERT_EQ(xrAcquireSwapchainImage(sc, nullptr, &index), XR_SUCCESS);
    EXPECT_EQ(xrAcquireSwapchainImage(sc, nullptr, &index), XR_ERROR_CALL_ORDER_INVALID);  // all three out
    ASSERT_EQ(xrDestroySwapchain(sc), XR_SUCCESS);
    EXPECT_EQ(xrAcquireSwapchainImage(sc, nullptr, &index), XR_ERROR_HANDLE_INVALID);
}

TEST(SimulatorMisuse, BadLayers) {
    misuseEnvironment("layers");
    Client c(Graphics::Egl, {});
    ASSERT_EQ(c.createSession(), XR_SUCCESS);
    ASSERT_EQ(c.beginSession(), XR_SUCCESS);
    auto never_released = c.makeSwapchain(GL_RGBA8, 16, 16);
    auto released = c.makeSwapchain(GL_RGBA8, 16, 16);
    c.paint(released, [] { fillRect(0, 0, 16, 16, {1, 2, 3, 255}); });
    XrFrameState state{XR_TYPE_FRAME_STATE};
    std::array<XrCompositionLayerProjectionView, 2> views{};
    for (auto& v : views) {
        v = {XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW};
        v.pose = {{0, 0, 0, 1}, {0, 0, 0}};
        v.fov = {-0.5f, 0.5f, 0.5f, -0.5f};
        v.subImage.swapchain = released.handle;
        v.subImage.imageRect = {{0, 0}, {16, 16}};
    }
    XrCompositionLayerProjection layer{XR_TYPE_COMPOSITION_LAYER_PROJECTION};
    layer.space = c.local;
    layer.viewCount = 2;
    layer.views = views.data();
    const XrCompositionLayerBaseHeader* list[] = {reinterpret_cast<XrCompositionLayerBaseHeader*>(&layer)};
    auto endWith = [&](auto change) {
        EXPECT_EQ(xrWaitFrame(c.session, nullptr, &state), XR_SUCCESS);
        EXPECT_EQ(xrBeginFrame(c.session, nullptr), XR_SUCCESS);
        auto copy = layer;
        auto view_copy = views;
        copy.views = view_copy.data();
        change(copy, view_copy);
        const XrCompositionLayerBaseHeader* l[] = {reinterpret_cast<XrCompositionLayerBaseHeader*>(&copy)};
        auto end = emptyEnd(state.predictedDisplayTime);
        end.layerCount = 1;
        end.layers = l;
        const XrResult r = xrEndFrame(c.session, &end);
        if (XR_FAILED(r)) {  // a refused frame stays open: end it empty
            auto empty = emptyEnd(state.predictedDisplayTime);
            EXPECT_EQ(xrEndFrame(c.session, &empty), XR_SUCCESS);
        }
        return r;
    };
    using Views = std::array<XrCompositionLayerProjectionView, 2>;
    EXPECT_EQ(endWith([](XrCompositionLayerProjection& l, Views&) { l.viewCount = 1; }), XR_ERROR_VALIDATION_FAILURE);
    EXPECT_EQ(endWith([&](XrCompositionLayerProjection&, Views& v) { v[0].subImage.swapchain = never_released.handle; }),
              XR_ERROR_LAYER_INVALID);
    EXPECT_EQ(endWith([](XrCompositionLayerProjection&, Views& v) { v[1].subImage.imageRect = {{8, 8}, {16, 16}}; }),
              XR_ERROR_SWAPCHAIN_RECT_INVALID);
    EXPECT_EQ(endWith([](XrCompositionLayerProjection&, Views& v) { v[1].pose.orientation = {0, 0, 0, 0}; }), XR_ERROR_POSE_INVALID);
    EXPECT_EQ(endWith([](XrCompositionLayerProjection&, Views& v) { v[0].subImage.imageArrayIndex = 1; }), XR_ERROR_VALIDATION_FAILURE);
    EXPECT_EQ(endWith([](XrCompositionLayerProjection& l, Views&) { l.space = reinterpret_cast<XrSpace>(0x7777); }), XR_ERROR_HANDLE_INVALID);
    EXPECT_EQ(endWith([](XrCompositionLayerProjection& l, Views&) { l.type = XR_TYPE_COMPOSITION_LAYER_CUBE_KHR; }), XR_ERROR_LAYER_INVALID);
    EXPECT_EQ(endWith([](XrCompositionLayerProjection&, Views&) {}), XR_SUCCESS);
    (void)list;
}

TEST(SimulatorMisuse, HandlesAndExtensionsThatWereNotEnabled) {
    misuseEnvironment("handles");
    Client c(Graphics::Egl, {});
    PFN_xrVoidFunction f = nullptr;
    // vr-only offers no passthrough; and even where offered, an extension not enabled has no functions.
    EXPECT_EQ(xrGetInstanceProcAddr(c.instance, "xrCreatePassthroughFB", &f), XR_ERROR_FUNCTION_UNSUPPORTED);
    EXPECT_EQ(f, nullptr);
    EXPECT_EQ(xrGetInstanceProcAddr(c.instance, "xrNoSuchFunction", &f), XR_ERROR_FUNCTION_UNSUPPORTED);
    ASSERT_EQ(c.createSession(), XR_SUCCESS);
    XrReferenceSpaceCreateInfo info{XR_TYPE_REFERENCE_SPACE_CREATE_INFO};
    info.referenceSpaceType = XR_REFERENCE_SPACE_TYPE_UNBOUNDED_MSFT;
    info.poseInReferenceSpace.orientation.w = 1;
    XrSpace space = XR_NULL_HANDLE;
    EXPECT_EQ(xrCreateReferenceSpace(c.session, &info, &space), XR_ERROR_REFERENCE_SPACE_UNSUPPORTED);
    info.referenceSpaceType = XR_REFERENCE_SPACE_TYPE_STAGE;
    info.poseInReferenceSpace.orientation.w = 0.5f;
    EXPECT_EQ(xrCreateReferenceSpace(c.session, &info, &space), XR_ERROR_POSE_INVALID);
    XrExtent2Df bounds{};
    EXPECT_EQ(xrGetReferenceSpaceBoundsRect(c.session, XR_REFERENCE_SPACE_TYPE_STAGE, &bounds), XR_SUCCESS);
    EXPECT_GT(bounds.width, 1.f);
    EXPECT_EQ(xrGetReferenceSpaceBoundsRect(c.session, XR_REFERENCE_SPACE_TYPE_LOCAL, &bounds), XR_SPACE_BOUNDS_UNAVAILABLE);
    XrSpaceLocation location{XR_TYPE_SPACE_LOCATION};
    ASSERT_EQ(xrDestroySpace(c.view), XR_SUCCESS);
    EXPECT_EQ(xrLocateSpace(c.view, c.local, 1, &location), XR_ERROR_HANDLE_INVALID);
    XrPath path = XR_NULL_PATH;
    EXPECT_EQ(xrStringToPath(c.instance, "/user/hand//left", &path), XR_ERROR_PATH_FORMAT_INVALID);
    EXPECT_EQ(xrStringToPath(c.instance, "/User/Hand", &path), XR_ERROR_PATH_FORMAT_INVALID);
    char buffer[8];
    uint32_t n = 0;
    EXPECT_EQ(xrPathToString(c.instance, 12345, sizeof buffer, &n, buffer), XR_ERROR_PATH_INVALID);
    ASSERT_EQ(xrStringToPath(c.instance, "/user/hand/left", &path), XR_SUCCESS);
    EXPECT_EQ(xrPathToString(c.instance, path, sizeof buffer, &n, buffer), XR_ERROR_SIZE_INSUFFICIENT);
    EXPECT_EQ(n, 16u);
    // A second session while one exists: one headset, one session.
    XrSession second = XR_NULL_HANDLE;
    XrSessionCreateInfo sinfo{XR_TYPE_SESSION_CREATE_INFO};
    sinfo.systemId = c.system;
    EXPECT_NE(xrCreateSession(c.instance, &sinfo, &second), XR_SUCCESS);
}

TEST(SimulatorMisuse, ABadInputScriptIsRefusedNamingTheField) {
    misuseEnvironment("bad-script", R"({"keyframes": [{"frame": 0, "head": {"position": [0, "high", 0]}}]})");
    XrInstanceCreateInfo info{XR_TYPE_INSTANCE_CREATE_INFO};
    std::strcpy(info.applicationInfo.applicationName, "misuse");
    info.applicationInfo.apiVersion = XR_MAKE_VERSION(1, 0, 0);
    XrInstance instance = XR_NULL_HANDLE;
    testing::internal::CaptureStderr();
    const XrResult r = xrCreateInstance(&info, &instance);
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_EQ(r, XR_ERROR_INITIALIZATION_FAILED);
    EXPECT_NE(err.find("keyframes[0].head.position[1]: expected a number"), std::string::npos) << err;
    EXPECT_NE(err.find("script.json"), std::string::npos) << err;
    setenv("MRC_XR_SIM_PROFILE", "quest-3", 1);
    testing::internal::CaptureStderr();
    EXPECT_NE(xrCreateInstance(&info, &instance), XR_SUCCESS);
    const std::string err2 = testing::internal::GetCapturedStderr();
    EXPECT_NE(err2.find("MRC_XR_SIM_PROFILE is \"quest-3\"; expected quest-link, wivrn or vr-only"), std::string::npos) << err2;
}
