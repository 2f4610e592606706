// The headset simulator through the system's OpenXR loader, as an application sees it: the
// loader finds it from its manifest, the session state machine runs in the specification's order,
// the compositor matches the specification's blending formulas pixel by pixel (EGL headless and
// GLX on the X display), profiles offer what the runtimes they mimic offer, and misuse returns
// the specification's errors.
#include "xr_client.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <X11/keysym.h>

#include <chrono>
#include <thread>
#include <cmath>
#include <cstring>
#include <fstream>

using namespace mrc::xrtest;

namespace {

const std::filesystem::path kTmp = MRC_TEST_TMP_DIR;

std::string name(Graphics g) { return g == Graphics::Egl ? "egl" : "glx"; }

bool haveDisplay() { return std::getenv("DISPLAY") && *std::getenv("DISPLAY"); }

// Skips GLX cases where no X server is reachable (the EGL run unsets DISPLAY on purpose).
#define MRC_REQUIRE_GRAPHICS(g)                                                                 \
    if ((g) == Graphics::Glx && !haveDisplay()) GTEST_SKIP() << "no X display: GLX needs one"

SimulatorEnvironment environment(const std::string& test, const std::string& profile = "quest-link", const std::string& script = {}) {
    SimulatorEnvironment env;
    env.profile = profile;
    env.script_json = script;
    env.dir = kTmp / "xr" / test;
    env.apply();
    return env;
}

// Runs the client to FOCUSED: create, begin, one empty frame.
void runToFocused(Client& c) {
    ASSERT_EQ(c.createSession(), XR_SUCCESS);
    c.pollStates();
    ASSERT_EQ(c.beginSession(), XR_SUCCESS);
    ASSERT_EQ(c.frame(nullptr), XR_SUCCESS);
    const auto states = c.pollStates();
    ASSERT_FALSE(states.empty());
    ASSERT_EQ(states.back(), XR_SESSION_STATE_FOCUSED);
}

cv::Vec3b pixel(const cv::Mat& image, int x, int y) {  // RGB, y from the top
    const cv::Vec3b bgr = image.at<cv::Vec3b>(y, x);
    return {bgr[2], bgr[1], bgr[0]};
}

cv::Mat readCapture(const SimulatorEnvironment& env, std::uint64_t frame, int eye) {
    const auto path = env.capture(frame, eye);
    cv::Mat m = cv::imread(path.string(), cv::IMREAD_COLOR);
    EXPECT_FALSE(m.empty()) << "no capture " << path;
    return m;
}

void expectColour(const cv::Vec3b& got, std::array<int, 3> want, int tolerance, const std::string& where) {
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(got[c], want[c], tolerance) << where << " channel " << c << " got (" << int(got[0]) << ", " << int(got[1]) << ", "
                                                << int(got[2]) << ")";
}

XrCompositionLayerProjectionView projectionView(const XrView& view, XrSwapchain swapchain, int x, int width, int height) {
    XrCompositionLayerProjectionView v{XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW};
    v.pose = view.pose;
    v.fov = view.fov;
    v.subImage.swapchain = swapchain;
    v.subImage.imageRect = {{x, 0}, {width, height}};
    return v;
}

class SimulatorGraphics : public ::testing::TestWithParam<Graphics> {};

}  // namespace

TEST(Simulator, LoaderFindsItAndProfilesOfferWhatTheirRuntimesOffer) {
    for (const std::string profile : {"quest-link", "wivrn", "vr-only"}) {
        environment("profiles-" + profile, profile);
        uint32_t count = 0;
        ASSERT_EQ(xrEnumerateInstanceExtensionProperties(nullptr, 0, &count, nullptr), XR_SUCCESS);
        std::vector<XrExtensionProperties> extensions(count, {XR_TYPE_EXTENSION_PROPERTIES});
        ASSERT_EQ(xrEnumerateInstanceExtensionProperties(nullptr, count, &count, extensions.data()), XR_SUCCESS);
        auto has = [&](const char* n) {
            return std::any_of(extensions.begin(), extensions.end(), [&](const auto& e) { return std::string(e.extensionName) == n; });
        };
        EXPECT_TRUE(has("XR_KHR_opengl_enable"));
        EXPECT_TRUE(has("XR_MNDX_egl_enable"));
        EXPECT_EQ(has("XR_FB_passthrough"), profile == "quest-link") << profile;
        EXPECT_EQ(has("XR_FB_spatial_entity"), profile == "quest-link") << profile;
        EXPECT_EQ(has("XR_FB_spatial_entity_storage"), profile == "quest-link") << profile;
        EXPECT_EQ(has("XR_FB_spatial_entity_query"), profile == "quest-link") << profile;

        Client c(Graphics::Egl, {});
        XrInstanceProperties properties{XR_TYPE_INSTANCE_PROPERTIES};
        ASSERT_EQ(xrGetInstanceProperties(c.instance, &properties), XR_SUCCESS);
        EXPECT_EQ(std::string(properties.runtimeName), "MR-Compare headset simulator (" + profile + ")");
        std::vector<XrEnvironmentBlendMode> modes(4);
        ASSERT_EQ(xrEnumerateEnvironmentBlendModes(c.instance, c.system, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, 4, &count, modes.data()),
                  XR_SUCCESS);
        modes.resize(count);
        if (profile == "wivrn")
            EXPECT_EQ(modes, (std::vector<XrEnvironmentBlendMode>{XR_ENVIRONMENT_BLEND_MODE_ALPHA_BLEND, XR_ENVIRONMENT_BLEND_MODE_OPAQUE}));
        else
            EXPECT_EQ(modes, std::vector<XrEnvironmentBlendMode>{XR_ENVIRONMENT_BLEND_MODE_OPAQUE});
        EXPECT_EQ(c.eye_width, 64u);
        EXPECT_EQ(c.eye_height, 64u);
    }
}

TEST(Simulator, TheManifestChoosesTheProfileWhenTheEnvironmentDoesNot) {
    auto env = environment("manifest-profile");
    unsetenv("MRC_XR_SIM_PROFILE");
    const std::string wivrn = std::string(MRC_XR_SIMULATOR_MANIFEST).replace(std::string(MRC_XR_SIMULATOR_MANIFEST).rfind(".json"), 5,
                                                                              "-wivrn.json");
    setenv("XR_RUNTIME_JSON", wivrn.c_str(), 1);
    Client c(Graphics::Egl, {});
    XrInstanceProperties properties{XR_TYPE_INSTANCE_PROPERTIES};
    ASSERT_EQ(xrGetInstanceProperties(c.instance, &properties), XR_SUCCESS);
    EXPECT_STREQ(properties.runtimeName, "MR-Compare headset simulator (wivrn)");
}

TEST(Simulator, APacedLoopKeepsTheDisplaysRate) {
    auto env = environment("paced");
    setenv("MRC_XR_SIM_REFRESH_HZ", "120", 1);
    Client c(Graphics::Egl, {});
    runToFocused(c);
    std::vector<XrTime> predicted;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < 24; ++i) {
        XrFrameState state{XR_TYPE_FRAME_STATE};
        ASSERT_EQ(xrWaitFrame(c.session, nullptr, &state), XR_SUCCESS);
        EXPECT_EQ(state.predictedDisplayPeriod, 8333333);
        predicted.push_back(state.predictedDisplayTime);
        ASSERT_EQ(xrBeginFrame(c.session, nullptr), XR_SUCCESS);
        XrFrameEndInfo end{XR_TYPE_FRAME_END_INFO};
        end.displayTime = state.predictedDisplayTime;
        end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
        ASSERT_EQ(xrEndFrame(c.session, &end), XR_SUCCESS);
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_GT(seconds, 23 * 0.00833 * 0.9) << "xrWaitFrame waits for the display";
    for (std::size_t i = 1; i < predicted.size(); ++i) {
        EXPECT_GT(predicted[i], predicted[i - 1]);
        EXPECT_EQ((predicted[i] - predicted[i - 1]) % 8333333, 0) << "display times fall on the refresh grid";
    }
}

// A frame late by a tenth of a second skips display slots; the fast frames after it wait for the
// display again, as on a real runtime, instead of running ahead of it (the display times stay
// within a period of the wall clock).
TEST(Simulator, AfterALateFrameTheLoopWaitsForTheDisplayAgain) {
    auto env = environment("late");
    setenv("MRC_XR_SIM_REFRESH_HZ", "120", 1);
    Client c(Graphics::Egl, {});
    runToFocused(c);
    auto frame = [&](std::chrono::milliseconds work) {
        XrFrameState state{XR_TYPE_FRAME_STATE};
        EXPECT_EQ(xrWaitFrame(c.session, nullptr, &state), XR_SUCCESS);
        EXPECT_EQ(xrBeginFrame(c.session, nullptr), XR_SUCCESS);
        std::this_thread::sleep_for(work);
        XrFrameEndInfo end{XR_TYPE_FRAME_END_INFO};
        end.displayTime = state.predictedDisplayTime;
        end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
        EXPECT_EQ(xrEndFrame(c.session, &end), XR_SUCCESS);
        return state.predictedDisplayTime;
    };
    const XrTime first = frame(std::chrono::milliseconds(0));
    const auto start = std::chrono::steady_clock::now();
    frame(std::chrono::milliseconds(100));  // late: about twelve slots missed
    XrTime last = 0;
    for (int i = 0; i < 24; ++i) last = frame(std::chrono::milliseconds(0));
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double display_s = (last - first) * 1e-9;
    EXPECT_LT(display_s, wall_s + 2 * 0.00834) << "the display times ran ahead of the wall clock";
    EXPECT_GT(wall_s, 0.1 + 23 * 0.00833 * 0.9) << "the fast frames after the late one waited for the display";
}

TEST(Simulator, QuestThreeFiguresByDefault) {
    auto env = environment("defaults");
    unsetenv("MRC_XR_SIM_EYE_SIZE");
    Client c(Graphics::Egl, {});
    EXPECT_EQ(c.eye_width, 2064u);
    EXPECT_EQ(c.eye_height, 2208u);
    ASSERT_EQ(c.createSession(), XR_SUCCESS);
    const auto views = c.locateViews(1, c.view);
    EXPECT_NEAR(views[1].pose.position.x - views[0].pose.position.x, 0.063, 1e-6);  // IPD
    EXPECT_LT(views[0].fov.angleLeft, -views[0].fov.angleRight);  // wider towards the temple
    EXPECT_NEAR(views[0].fov.angleLeft, -views[1].fov.angleRight, 1e-6);
}

TEST(Simulator, SessionStatesInTheSpecificationsOrderFromStartToExit) {
    auto env = environment("states");
    Client c(Graphics::Egl, {});
    ASSERT_EQ(c.createSession(), XR_SUCCESS);
    EXPECT_EQ(c.pollStates(), (std::vector<XrSessionState>{XR_SESSION_STATE_IDLE, XR_SESSION_STATE_READY}));
    EXPECT_EQ(xrEndSession(c.session), XR_ERROR_SESSION_NOT_RUNNING);
    ASSERT_EQ(c.beginSession(), XR_SUCCESS);
    EXPECT_EQ(c.beginSession(), XR_ERROR_SESSION_RUNNING);
    XrFrameState state{XR_TYPE_FRAME_STATE};
    ASSERT_EQ(xrWaitFrame(c.session, nullptr, &state), XR_SUCCESS);
    EXPECT_FALSE(state.shouldRender);  // SYNCHRONIZED, not yet visible
    ASSERT_EQ(xrBeginFrame(c.session, nullptr), XR_SUCCESS);
    XrFrameEndInfo end{XR_TYPE_FRAME_END_INFO};
    end.displayTime = state.predictedDisplayTime;
    end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
    ASSERT_EQ(xrEndFrame(c.session, &end), XR_SUCCESS);
    EXPECT_EQ(c.pollStates(),
              (std::vector<XrSessionState>{XR_SESSION_STATE_SYNCHRONIZED, XR_SESSION_STATE_VISIBLE, XR_SESSION_STATE_FOCUSED}));
    XrTime last = state.predictedDisplayTime;
    for (int i = 0; i < 5; ++i) {
        ASSERT_EQ(c.frame(nullptr), XR_SUCCESS);
    }
    ASSERT_EQ(xrWaitFrame(c.session, nullptr, &state), XR_SUCCESS);
    EXPECT_TRUE(state.shouldRender);
    EXPECT_GT(state.predictedDisplayTime, last);
    EXPECT_EQ(state.predictedDisplayPeriod, 13888889);  // 72 Hz
    ASSERT_EQ(xrBeginFrame(c.session, nullptr), XR_SUCCESS);
    end.displayTime = state.predictedDisplayTime;
    ASSERT_EQ(xrEndFrame(c.session, &end), XR_SUCCESS);
    EXPECT_EQ(xrEndSession(c.session), XR_ERROR_SESSION_NOT_STOPPING);
    ASSERT_EQ(xrRequestExitSession(c.session), XR_SUCCESS);
    EXPECT_EQ(c.pollStates(),
              (std::vector<XrSessionState>{XR_SESSION_STATE_VISIBLE, XR_SESSION_STATE_SYNCHRONIZED, XR_SESSION_STATE_STOPPING}));
    ASSERT_EQ(xrEndSession(c.session), XR_SUCCESS);
    EXPECT_EQ(c.pollStates(), (std::vector<XrSessionState>{XR_SESSION_STATE_IDLE, XR_SESSION_STATE_EXITING}));
    EXPECT_EQ(xrWaitFrame(c.session, nullptr, &state), XR_ERROR_SESSION_NOT_RUNNING);
    EXPECT_EQ(xrDestroySession(c.session), XR_SUCCESS);
    EXPECT_EQ(xrDestroySession(c.session), XR_ERROR_HANDLE_INVALID);
    c.session = XR_NULL_HANDLE;
}

TEST(Simulator, AForcedLossEndsTheSessionAndANewOneStarts) {
    auto env = environment("loss", "quest-link", R"({"events": [{"frame": 4, "type": "lose_session"}]})");
    Client c(Graphics::Egl, {});
    runToFocused(c);
    XrResult r = XR_SUCCESS;
    int frames = 1;
    while (r == XR_SUCCESS && frames < 10) {
        r = c.frame(nullptr);
        ++frames;
    }
    EXPECT_EQ(frames, 5);  // frame 4's wait reports the loss
    EXPECT_EQ(r, XR_SESSION_LOSS_PENDING == r ? r : XR_ERROR_SESSION_LOST);
    EXPECT_EQ(c.pollStates(), std::vector<XrSessionState>{XR_SESSION_STATE_LOSS_PENDING});
    XrFrameState state{XR_TYPE_FRAME_STATE};
    EXPECT_EQ(xrWaitFrame(c.session, nullptr, &state), XR_ERROR_SESSION_LOST);
    EXPECT_EQ(xrBeginFrame(c.session, nullptr), XR_ERROR_SESSION_LOST);
    ASSERT_EQ(xrDestroySession(c.session), XR_SUCCESS);
    c.session = XR_NULL_HANDLE;
    // The headset comes back: a new session runs (the script's frame numbers start again).
    ASSERT_EQ(c.createSession(), XR_SUCCESS);
    EXPECT_EQ(c.pollStates(), (std::vector<XrSessionState>{XR_SESSION_STATE_IDLE, XR_SESSION_STATE_READY}));
}

class SimulatorGraphicsProfiles : public ::testing::TestWithParam<std::tuple<Graphics, std::string>> {};

TEST_P(SimulatorGraphicsProfiles, ProjectionLayersBlendAsTheSpecificationSays) {
    const Graphics g = std::get<0>(GetParam());
    const std::string profile = std::get<1>(GetParam());
    MRC_REQUIRE_GRAPHICS(g);
    // Frames 1..4 are captured: see below for what each submits.
    auto env = environment("blend-" + name(g) + "-" + profile, profile, R"({"capture": [1, 2, 3, 4]})");
    Client c(g, {});
    runToFocused(c);
    const int w = static_cast<int>(c.eye_width), h = static_cast<int>(c.eye_height);
    // One swapchain holds both eyes side by side (imageRect picks each eye's half).
    auto base = c.makeSwapchain(GL_RGBA8, 2 * w, h);
    auto top = c.makeSwapchain(GL_RGBA8, 2 * w, h);
    const std::array<std::uint8_t, 4> B = {30, 60, 200, 255};
    // Premultiplied: colour (0.4, 0.2, 0.1) at alpha 0.6; as straight colour it is the same bytes.
    const std::array<std::uint8_t, 4> T = {102, 51, 26, 153};
    c.paint(base, [&] { fillRect(0, 0, 2 * w, h, B); });
    c.paint(top, [&] {
        fillRect(0, 0, 2 * w, h, {0, 0, 0, 0});
        fillRect(0, h / 2, 2 * w, h - h / 2, T);  // the top half of each eye; the bottom half fully transparent
    });
    auto frameWith = [&](XrCompositionLayerFlags flags, bool top_first) {
        return c.frame([&](const Client::Frame& f) {
            static std::array<XrCompositionLayerProjectionView, 2> bv, tv;
            static XrCompositionLayerProjection bl{XR_TYPE_COMPOSITION_LAYER_PROJECTION}, tl{XR_TYPE_COMPOSITION_LAYER_PROJECTION};
            const auto views = c.locateViews(f.state.predictedDisplayTime, c.local);
            for (int eye : {0, 1}) {
                bv[eye] = projectionView(views[eye], base.handle, eye * w, w, h);
                tv[eye] = projectionView(views[eye], top.handle, eye * w, w, h);
            }
            bl = {XR_TYPE_COMPOSITION_LAYER_PROJECTION};
            bl.space = c.local;
            bl.viewCount = 2;
            bl.views = bv.data();
            tl = bl;
            tl.views = tv.data();
            tl.layerFlags = flags;
            if (top_first) return std::vector<const XrCompositionLayerBaseHeader*>{reinterpret_cast<XrCompositionLayerBaseHeader*>(&tl),
                                                                                   reinterpret_cast<XrCompositionLayerBaseHeader*>(&bl)};
            return std::vector<const XrCompositionLayerBaseHeader*>{reinterpret_cast<XrCompositionLayerBaseHeader*>(&bl),
                                                                    reinterpret_cast<XrCompositionLayerBaseHeader*>(&tl)};
        });
    };
    ASSERT_EQ(frameWith(0, false), XR_SUCCESS);                                                     // 1: alpha ignored
    ASSERT_EQ(frameWith(XR_COMPOSITION_LAYER_BLEND_TEXTURE_SOURCE_ALPHA_BIT, false), XR_SUCCESS);  // 2: premultiplied over
    ASSERT_EQ(frameWith(XR_COMPOSITION_LAYER_BLEND_TEXTURE_SOURCE_ALPHA_BIT | XR_COMPOSITION_LAYER_UNPREMULTIPLIED_ALPHA_BIT, false),
              XR_SUCCESS);                                                                          // 3: straight alpha
    ASSERT_EQ(frameWith(XR_COMPOSITION_LAYER_BLEND_TEXTURE_SOURCE_ALPHA_BIT, true), XR_SUCCESS);   // 4: order swapped

    const double b[3] = {B[0] / 255.0, B[1] / 255.0, B[2] / 255.0}, t[3] = {T[0] / 255.0, T[1] / 255.0, T[2] / 255.0};
    const double a = T[3] / 255.0;
    auto expected = [&](auto formula) {
        std::array<int, 3> e{};
        for (int k = 0; k < 3; ++k) e[k] = srgbByte(formula(k));
        return e;
    };
    for (int eye : {0, 1}) {
        const std::string where = name(g) + (eye == 0 ? " left" : " right");
        const cv::Mat f1 = readCapture(env, 1, eye), f2 = readCapture(env, 2, eye), f3 = readCapture(env, 3, eye), f4 = readCapture(env, 4, eye);
        ASSERT_EQ(f1.cols, w);
        const int x = w / 2, upper = h / 4, lower = 3 * h / 4;  // capture rows run top to bottom
        // 1: without SOURCE_ALPHA the top layer is opaque everywhere, its transparent half black.
        expectColour(pixel(f1, x, upper), expected([&](int k) { return t[k]; }), 2, where + " frame 1 upper");
        expectColour(pixel(f1, x, lower), {0, 0, 0}, 1, where + " frame 1 lower");
        // 2: premultiplied: c + (1 - a) * below.
        expectColour(pixel(f2, x, upper), expected([&](int k) { return t[k] + (1 - a) * b[k]; }), 2, where + " frame 2 upper");
        expectColour(pixel(f2, x, lower), expected([&](int k) { return b[k]; }), 2, where + " frame 2 lower");
        // 3: unpremultiplied: a * c + (1 - a) * below.
        expectColour(pixel(f3, x, upper), expected([&](int k) { return a * t[k] + (1 - a) * b[k]; }), 2, where + " frame 3 upper");
        // 4: layer 0 is drawn first, so the opaque base on top hides the other.
        expectColour(pixel(f4, x, upper), expected([&](int k) { return b[k]; }), 2, where + " frame 4 upper");
    }
}

TEST_P(SimulatorGraphics, QuadLayersArePlacedInTheirSpace) {
    const Graphics g = GetParam();
    MRC_REQUIRE_GRAPHICS(g);
    auto env = environment("quad-" + name(g), "vr-only", R"({"capture": [1]})");
    Client c(g, {});
    runToFocused(c);
    auto image = c.makeSwapchain(GL_RGBA8, 32, 32);
    c.paint(image, [&] { fillRect(0, 0, 32, 32, {250, 200, 20, 255}); });
    XrCompositionLayerQuad quad{XR_TYPE_COMPOSITION_LAYER_QUAD};
    quad.space = c.local;
    quad.eyeVisibility = XR_EYE_VISIBILITY_BOTH;
    quad.subImage.swapchain = image.handle;
    quad.subImage.imageRect = {{0, 0}, {32, 32}};
    quad.pose = {{0, 0, 0, 1}, {0.f, 0.f, -2.f}};  // 2 m ahead of LOCAL's origin (the head at the start)
    quad.size = {0.5f, 0.5f};
    ASSERT_EQ(c.frame([&](const Client::Frame&) { return std::vector<const XrCompositionLayerBaseHeader*>{
                          reinterpret_cast<XrCompositionLayerBaseHeader*>(&quad)}; }),
              XR_SUCCESS);
    const auto views = c.locateViews(1, c.local);
    const int w = static_cast<int>(c.eye_width), h = static_cast<int>(c.eye_height);
    for (int eye : {0, 1}) {
        const cv::Mat f = readCapture(env, 1, eye);
        const XrFovf& fov = views[eye].fov;
        const double ex = views[eye].pose.position.x;
        // Where the quad's edges project: x = ±0.25 m, 2 m away, seen from the eye.
        auto column = [&](double x_m) {
            const double tangent = (x_m - ex) / 2.0;
            return (tangent - std::tan(fov.angleLeft)) / (std::tan(fov.angleRight) - std::tan(fov.angleLeft)) * w;
        };
        auto row = [&](double y_m) {  // from the top
            const double tangent = y_m / 2.0;
            return (std::tan(fov.angleUp) - tangent) / (std::tan(fov.angleUp) - std::tan(fov.angleDown)) * h;
        };
        const int left = static_cast<int>(std::ceil(column(-0.25))), right = static_cast<int>(std::floor(column(0.25)));
        const int top = static_cast<int>(std::ceil(row(0.25))), bottom = static_cast<int>(std::floor(row(-0.25)));
        const int mid_y = (top + bottom) / 2, mid_x = (left + right) / 2;
        const std::array<int, 3> yellow = {srgbByte(250 / 255.0), srgbByte(200 / 255.0), srgbByte(20 / 255.0)};
        const std::string where = name(g) + (eye == 0 ? " left" : " right");
        expectColour(pixel(f, mid_x, mid_y), yellow, 2, where + " centre");
        expectColour(pixel(f, left + 1, mid_y), yellow, 2, where + " inside the left edge");
        expectColour(pixel(f, right - 1, mid_y), yellow, 2, where + " inside the right edge");
        expectColour(pixel(f, left - 2, mid_y), {0, 0, 0}, 1, where + " outside the left edge");
        expectColour(pixel(f, right + 2, mid_y), {0, 0, 0}, 1, where + " outside the right edge");
        expectColour(pixel(f, mid_x, top - 2), {0, 0, 0}, 1, where + " above");
        expectColour(pixel(f, mid_x, bottom + 2), {0, 0, 0}, 1, where + " below");
    }
}

TEST_P(SimulatorGraphics, PassthroughShowsTheRealWorldUnderTheProjectionLayer) {
    const Graphics g = GetParam();
    MRC_REQUIRE_GRAPHICS(g);
    auto env = environment("passthrough-" + name(g), "quest-link", R"({"capture": [1, 2, 3]})");
    Client c(g, {XR_FB_PASSTHROUGH_EXTENSION_NAME});
    runToFocused(c);
    auto create = c.function<PFN_xrCreatePassthroughFB>("xrCreatePassthroughFB");
    auto create_layer = c.function<PFN_xrCreatePassthroughLayerFB>("xrCreatePassthroughLayerFB");
    ASSERT_TRUE(create && create_layer);
    XrPassthroughCreateInfoFB pinfo{XR_TYPE_PASSTHROUGH_CREATE_INFO_FB};
    pinfo.flags = XR_PASSTHROUGH_IS_RUNNING_AT_CREATION_BIT_FB;
    XrPassthroughFB passthrough = XR_NULL_HANDLE;
    ASSERT_EQ(create(c.session, &pinfo, &passthrough), XR_SUCCESS);
    XrPassthroughFB second = XR_NULL_HANDLE;
    EXPECT_EQ(create(c.session, &pinfo, &second), XR_ERROR_FEATURE_ALREADY_CREATED_PASSTHROUGH_FB);
    XrPassthroughLayerCreateInfoFB linfo{XR_TYPE_PASSTHROUGH_LAYER_CREATE_INFO_FB};
    linfo.passthrough = passthrough;
    linfo.flags = XR_PASSTHROUGH_IS_RUNNING_AT_CREATION_BIT_FB;
    linfo.purpose = XR_PASSTHROUGH_LAYER_PURPOSE_RECONSTRUCTION_FB;
    XrPassthroughLayerFB layer = XR_NULL_HANDLE;
    ASSERT_EQ(create_layer(c.session, &linfo, &layer), XR_SUCCESS);

    const int w = static_cast<int>(c.eye_width), h = static_cast<int>(c.eye_height);
    auto overlay = c.makeSwapchain(GL_SRGB8_ALPHA8, 2 * w, h);
    c.paint(overlay, [&] {
        fillRect(0, 0, 2 * w, h, {0, 0, 0, 0});               // premultiplied transparent: passthrough shows
        fillRect(0, 0, 2 * w, h / 2, {200, 30, 30, 255});      // the bottom half of each eye: the "reconstruction"
    });
    XrCompositionLayerPassthroughFB pt{XR_TYPE_COMPOSITION_LAYER_PASSTHROUGH_FB};
    pt.layerHandle = layer;
    pt.flags = XR_COMPOSITION_LAYER_BLEND_TEXTURE_SOURCE_ALPHA_BIT;
    auto submit = [&](bool with_projection) {
        return c.frame([&](const Client::Frame& f) {
            static std::array<XrCompositionLayerProjectionView, 2> v;
            static XrCompositionLayerProjection p{XR_TYPE_COMPOSITION_LAYER_PROJECTION};
            const auto views = c.locateViews(f.state.predictedDisplayTime, c.local);
            for (int eye : {0, 1}) v[eye] = projectionView(views[eye], overlay.handle, eye * w, w, h);
            p = {XR_TYPE_COMPOSITION_LAYER_PROJECTION};
            p.space = c.local;
            p.viewCount = 2;
            p.views = v.data();
            p.layerFlags = XR_COMPOSITION_LAYER_BLEND_TEXTURE_SOURCE_ALPHA_BIT;
            std::vector<const XrCompositionLayerBaseHeader*> layers = {reinterpret_cast<XrCompositionLayerBaseHeader*>(&pt)};
            if (with_projection) layers.push_back(reinterpret_cast<XrCompositionLayerBaseHeader*>(&p));
            return layers;
        });
    };
    ASSERT_EQ(submit(false), XR_SUCCESS);  // 1: passthrough alone
    ASSERT_EQ(submit(true), XR_SUCCESS);   // 2: the reconstruction over it
    auto pause = c.function<PFN_xrPassthroughLayerPauseFB>("xrPassthroughLayerPauseFB");
    ASSERT_EQ(pause(layer), XR_SUCCESS);
    ASSERT_EQ(submit(true), XR_SUCCESS);   // 3: paused: black where the reconstruction is transparent
    for (int eye : {0, 1}) {
        const cv::Mat alone = readCapture(env, 1, eye), under = readCapture(env, 2, eye), paused = readCapture(env, 3, eye);
        cv::Scalar mean, deviation;
        cv::meanStdDev(alone, mean, deviation);
        EXPECT_GT(deviation[0] + deviation[1] + deviation[2], 10.0) << "the real world is not a flat colour";
        int same = 0, total = 0;
        for (int y = 0; y < h / 2 - 1; ++y)
            for (int x = 0; x < w; ++x, ++total) same += cv::norm(pixel(alone, x, y), pixel(under, x, y), cv::NORM_INF) <= 1;
        EXPECT_EQ(same, total) << "where the reconstruction is transparent, passthrough shows as it is";
        expectColour(pixel(under, w / 2, 3 * h / 4), {200, 30, 30}, 1, "the reconstruction covers passthrough");
        expectColour(pixel(paused, w / 2, h / 4), {0, 0, 0}, 1, "paused passthrough");
    }
}

TEST_P(SimulatorGraphics, AlphaBlendModeShowsTheRealWorldBehindOnWiVRn) {
    const Graphics g = GetParam();
    MRC_REQUIRE_GRAPHICS(g);
    auto env = environment("alpha-blend-" + name(g), "wivrn", R"({"capture": [1, 2]})");
    Client c(g, {});
    runToFocused(c);
    const int w = static_cast<int>(c.eye_width), h = static_cast<int>(c.eye_height);
    auto overlay = c.makeSwapchain(GL_RGBA8, 2 * w, h);
    c.paint(overlay, [&] {
        fillRect(0, 0, 2 * w, h, {0, 0, 0, 0});
        fillRect(0, 0, 2 * w, h / 2, {20, 200, 30, 255});
    });
    auto submit = [&](XrEnvironmentBlendMode mode) {
        return c.frame(
            [&](const Client::Frame& f) {
                static std::array<XrCompositionLayerProjectionView, 2> v;
                static XrCompositionLayerProjection p{XR_TYPE_COMPOSITION_LAYER_PROJECTION};
                const auto views = c.locateViews(f.state.predictedDisplayTime, c.local);
                for (int eye : {0, 1}) v[eye] = projectionView(views[eye], overlay.handle, eye * w, w, h);
                p = {XR_TYPE_COMPOSITION_LAYER_PROJECTION};
                p.space = c.local;
                p.viewCount = 2;
                p.views = v.data();
                p.layerFlags = XR_COMPOSITION_LAYER_BLEND_TEXTURE_SOURCE_ALPHA_BIT;
                return std::vector<const XrCompositionLayerBaseHeader*>{reinterpret_cast<XrCompositionLayerBaseHeader*>(&p)};
            },
            mode);
    };
    ASSERT_EQ(submit(XR_ENVIRONMENT_BLEND_MODE_ALPHA_BLEND), XR_SUCCESS);
    ASSERT_EQ(submit(XR_ENVIRONMENT_BLEND_MODE_OPAQUE), XR_SUCCESS);
    for (int eye : {0, 1}) {
        const cv::Mat blended = readCapture(env, 1, eye), opaque = readCapture(env, 2, eye);
        cv::Scalar mean, deviation;
        cv::meanStdDev(blended.rowRange(0, h / 2), mean, deviation);
        EXPECT_GT(mean[0] + mean[1] + mean[2], 30.0) << "the real world behind the transparent half";
        cv::meanStdDev(opaque.rowRange(0, h / 2), mean, deviation);
        EXPECT_LT(mean[0] + mean[1] + mean[2], 1.0) << "OPAQUE shows black behind it";
        const std::array<int, 3> green = {srgbByte(20 / 255.0), srgbByte(200 / 255.0), srgbByte(30 / 255.0)};
        expectColour(pixel(blended, w / 2, 3 * h / 4), green, 2, "opaque pixels cover the world");
    }
}

INSTANTIATE_TEST_SUITE_P(Graphics, SimulatorGraphics, ::testing::Values(Graphics::Egl, Graphics::Glx),
                         [](const auto& info) { return name(info.param); });
INSTANTIATE_TEST_SUITE_P(GraphicsAndProfiles, SimulatorGraphicsProfiles,
                         ::testing::Combine(::testing::Values(Graphics::Egl, Graphics::Glx),
                                            ::testing::Values(std::string("quest-link"), std::string("wivrn"), std::string("vr-only"))),
                         [](const auto& info) {
                             std::string n = name(std::get<0>(info.param)) + "_" + std::get<1>(info.param);
                             std::replace(n.begin(), n.end(), '-', '_');
                             return n;
                         });

TEST(Simulator, ScriptedControllersDriveActionsAndPoses) {
    auto env = environment("actions", "quest-link", R"({
      "keyframes": [
        {"frame": 0, "right": {"grip": {"position": [0.2, 1.2, -0.4]}, "trigger": 0.0}},
        {"frame": 4, "right": {"grip": {"position": [0.3, 1.1, -0.5], "yaw_deg": 90}, "trigger": 0.8, "thumbstick": [0.5, -1.0], "buttons": ["a"]},
                     "left": {"tracked": false}}
      ]})");
    Client c(Graphics::Egl, {});
    XrActionSet set = XR_NULL_HANDLE;
    XrActionSetCreateInfo set_info{XR_TYPE_ACTION_SET_CREATE_INFO};
    std::strcpy(set_info.actionSetName, "study");
    std::strcpy(set_info.localizedActionSetName, "Study");
    ASSERT_EQ(xrCreateActionSet(c.instance, &set_info, &set), XR_SUCCESS);
    XrPath left = 0, right = 0;
    xrStringToPath(c.instance, "/user/hand/left", &left);
    xrStringToPath(c.instance, "/user/hand/right", &right);
    const XrPath hands[] = {left, right};
    auto action = [&](const char* n, XrActionType type) {
        XrActionCreateInfo info{XR_TYPE_ACTION_CREATE_INFO};
        std::strcpy(info.actionName, n);
        std::strcpy(info.localizedActionName, n);
        info.actionType = type;
        info.countSubactionPaths = 2;
        info.subactionPaths = hands;
        XrAction a = XR_NULL_HANDLE;
        EXPECT_EQ(xrCreateAction(set, &info, &a), XR_SUCCESS) << n;
        return a;
    };
    const XrAction trigger = action("trigger", XR_ACTION_TYPE_FLOAT_INPUT), select = action("select", XR_ACTION_TYPE_BOOLEAN_INPUT),
                   stick = action("stick", XR_ACTION_TYPE_VECTOR2F_INPUT), grip = action("grip", XR_ACTION_TYPE_POSE_INPUT),
                   buzz = action("buzz", XR_ACTION_TYPE_VIBRATION_OUTPUT);
    auto path = [&](const char* s) {
        XrPath p = 0;
        EXPECT_EQ(xrStringToPath(c.instance, s, &p), XR_SUCCESS) << s;
        return p;
    };
    auto suggest = [&](const char* profile, std::vector<std::pair<XrAction, const char*>> bindings) {
        std::vector<XrActionSuggestedBinding> list;
        for (auto [a, b] : bindings) list.push_back({a, path(b)});
        XrInteractionProfileSuggestedBinding s{XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING};
        s.interactionProfile = path(profile);
        s.countSuggestedBindings = static_cast<uint32_t>(list.size());
        s.suggestedBindings = list.data();
        return xrSuggestInteractionProfileBindings(c.instance, &s);
    };
    // Applications suggest for several profiles; all the specification's are accepted.
    EXPECT_EQ(suggest("/interaction_profiles/khr/simple_controller",
                      {{select, "/user/hand/right/input/select/click"}, {grip, "/user/hand/right/input/grip/pose"}}),
              XR_SUCCESS);
    EXPECT_EQ(suggest("/interaction_profiles/valve/index_controller", {{trigger, "/user/hand/right/input/trigger/value"}}), XR_SUCCESS);
    EXPECT_EQ(suggest("/interaction_profiles/htc/vive_controller", {{trigger, "/user/hand/right/input/trigger/value"}}), XR_SUCCESS);
    EXPECT_EQ(suggest("/interaction_profiles/oculus/touch_controller",
                      {{trigger, "/user/hand/right/input/trigger/value"}, {select, "/user/hand/right/input/a/click"},
                       {stick, "/user/hand/right/input/thumbstick"}, {grip, "/user/hand/right/input/grip/pose"},
                       {grip, "/user/hand/left/input/grip/pose"}, {buzz, "/user/hand/right/output/haptic"}}),
              XR_SUCCESS);
    // Wrong ones are refused: a profile that does not exist, a component Touch has not.
    EXPECT_EQ(suggest("/interaction_profiles/oculus/touch_controler", {{trigger, "/user/hand/right/input/trigger/value"}}),
              XR_ERROR_PATH_UNSUPPORTED);
    EXPECT_EQ(suggest("/interaction_profiles/oculus/touch_controller", {{select, "/user/hand/right/input/x/click"}}),
              XR_ERROR_PATH_UNSUPPORTED);
    runToFocused(c);
    XrSessionActionSetsAttachInfo attach{XR_TYPE_SESSION_ACTION_SETS_ATTACH_INFO};
    attach.countActionSets = 1;
    attach.actionSets = &set;
    ASSERT_EQ(xrAttachSessionActionSets(c.session, &attach), XR_SUCCESS);
    EXPECT_EQ(xrAttachSessionActionSets(c.session, &attach), XR_ERROR_ACTIONSETS_ALREADY_ATTACHED);
    XrInteractionProfileState profile{XR_TYPE_INTERACTION_PROFILE_STATE};
    ASSERT_EQ(xrGetCurrentInteractionProfile(c.session, right, &profile), XR_SUCCESS);
    char text[128];
    uint32_t n = 0;
    ASSERT_EQ(xrPathToString(c.instance, profile.interactionProfile, sizeof text, &n, text), XR_SUCCESS);
    EXPECT_STREQ(text, "/interaction_profiles/oculus/touch_controller");

    XrActionSpaceCreateInfo space_info{XR_TYPE_ACTION_SPACE_CREATE_INFO};
    space_info.action = grip;
    space_info.subactionPath = right;
    space_info.poseInActionSpace.orientation.w = 1;
    XrSpace right_grip = XR_NULL_HANDLE, left_grip = XR_NULL_HANDLE;
    ASSERT_EQ(xrCreateActionSpace(c.session, &space_info, &right_grip), XR_SUCCESS);
    space_info.subactionPath = left;
    ASSERT_EQ(xrCreateActionSpace(c.session, &space_info, &left_grip), XR_SUCCESS);
    while (c.frames_done < 5) ASSERT_EQ(c.frame(nullptr), XR_SUCCESS);  // frame 4 is the keyframe
    XrActiveActionSet active{set, XR_NULL_PATH};
    XrActionsSyncInfo sync{XR_TYPE_ACTIONS_SYNC_INFO};
    sync.countActiveActionSets = 1;
    sync.activeActionSets = &active;
    ASSERT_EQ(xrSyncActions(c.session, &sync), XR_SUCCESS);
    XrActionStateGetInfo get{XR_TYPE_ACTION_STATE_GET_INFO};
    get.action = trigger;
    XrActionStateFloat f{XR_TYPE_ACTION_STATE_FLOAT};
    ASSERT_EQ(xrGetActionStateFloat(c.session, &get, &f), XR_SUCCESS);
    EXPECT_TRUE(f.isActive);
    EXPECT_FLOAT_EQ(f.currentState, 0.8f);
    get.action = select;
    XrActionStateBoolean b{XR_TYPE_ACTION_STATE_BOOLEAN};
    ASSERT_EQ(xrGetActionStateBoolean(c.session, &get, &b), XR_SUCCESS);
    EXPECT_TRUE(b.currentState);
    EXPECT_EQ(xrGetActionStateFloat(c.session, &get, &f), XR_ERROR_ACTION_TYPE_MISMATCH);
    get.action = stick;
    XrActionStateVector2f v{XR_TYPE_ACTION_STATE_VECTOR2F};
    ASSERT_EQ(xrGetActionStateVector2f(c.session, &get, &v), XR_SUCCESS);
    EXPECT_FLOAT_EQ(v.currentState.x, 0.5f);
    EXPECT_FLOAT_EQ(v.currentState.y, -1.0f);
    XrSpaceLocation location{XR_TYPE_SPACE_LOCATION};
    ASSERT_EQ(xrLocateSpace(right_grip, c.stage, 1, &location), XR_SUCCESS);
    EXPECT_TRUE(location.locationFlags & XR_SPACE_LOCATION_POSITION_TRACKED_BIT);
    EXPECT_NEAR(location.pose.position.x, 0.3f, 1e-5);
    EXPECT_NEAR(location.pose.position.y, 1.1f, 1e-5);
    EXPECT_NEAR(location.pose.position.z, -0.5f, 1e-5);
    EXPECT_NEAR(std::abs(location.pose.orientation.y), std::sqrt(0.5f), 1e-5);  // 90° about +y
    ASSERT_EQ(xrLocateSpace(left_grip, c.stage, 1, &location), XR_SUCCESS);
    EXPECT_EQ(location.locationFlags, 0u) << "the script took the left controller out of tracking";
    XrHapticActionInfo haptic{XR_TYPE_HAPTIC_ACTION_INFO};
    haptic.action = buzz;
    XrHapticVibration vibration{XR_TYPE_HAPTIC_VIBRATION};
    vibration.amplitude = 0.5f;
    vibration.duration = XR_MIN_HAPTIC_DURATION;
    EXPECT_EQ(xrApplyHapticFeedback(c.session, &haptic, reinterpret_cast<XrHapticBaseHeader*>(&vibration)), XR_SUCCESS);
    EXPECT_EQ(xrStopHapticFeedback(c.session, &haptic), XR_SUCCESS);
}

TEST(Simulator, AFullSessionRaisesNoErrorInTheKhronosValidationLayer) {
    if (!std::filesystem::exists("/usr/share/openxr/1/api_layers/explicit.d/XrApiLayer_core_validation.x86_64-linux-gnu.json"))
        GTEST_SKIP() << "the Khronos core validation layer is not installed (Debian package openxr-layer-corevalidation)";
    // GLX: Debian's 1.0.20 layer is built without XR_USE_PLATFORM_EGL and calls an EGL binding an
    // invalid next chain.
    MRC_REQUIRE_GRAPHICS(Graphics::Glx);
    auto env = environment("validation", "quest-link", R"({"capture": [2], "events": [{"frame": 6, "type": "request_exit"}]})");
    env.validation_layer = true;
    env.apply();
    {
        Client c(Graphics::Glx, {XR_FB_PASSTHROUGH_EXTENSION_NAME});
        runToFocused(c);
        auto create = c.function<PFN_xrCreatePassthroughFB>("xrCreatePassthroughFB");
        auto create_layer = c.function<PFN_xrCreatePassthroughLayerFB>("xrCreatePassthroughLayerFB");
        ASSERT_TRUE(create && create_layer);
        XrPassthroughCreateInfoFB pinfo{XR_TYPE_PASSTHROUGH_CREATE_INFO_FB};
        pinfo.flags = XR_PASSTHROUGH_IS_RUNNING_AT_CREATION_BIT_FB;
        XrPassthroughFB passthrough = XR_NULL_HANDLE;
        ASSERT_EQ(create(c.session, &pinfo, &passthrough), XR_SUCCESS);
        XrPassthroughLayerCreateInfoFB linfo{XR_TYPE_PASSTHROUGH_LAYER_CREATE_INFO_FB};
        linfo.passthrough = passthrough;
        linfo.flags = XR_PASSTHROUGH_IS_RUNNING_AT_CREATION_BIT_FB;
        linfo.purpose = XR_PASSTHROUGH_LAYER_PURPOSE_RECONSTRUCTION_FB;
        XrPassthroughLayerFB layer = XR_NULL_HANDLE;
        ASSERT_EQ(create_layer(c.session, &linfo, &layer), XR_SUCCESS);
        const int w = static_cast<int>(c.eye_width), h = static_cast<int>(c.eye_height);
        auto colour = c.makeSwapchain(GL_SRGB8_ALPHA8, 2 * w, h);
        auto quad_image = c.makeSwapchain(GL_RGBA8, 16, 16);
        bool exiting = false;
        for (int i = 0; i < 20 && !exiting; ++i) {
            c.paint(colour, [&] { fillRect(0, 0, w, h, {90, 10, 10, 200}); });
            c.paint(quad_image, [&] { fillRect(0, 0, 16, 16, {10, 90, 10, 255}); });
            const XrResult r = c.frame([&](const Client::Frame& f) {
                static std::array<XrCompositionLayerProjectionView, 2> v;
                static XrCompositionLayerProjection p;
                static XrCompositionLayerQuad q;
                const auto views = c.locateViews(f.state.predictedDisplayTime, c.stage);
                for (int eye : {0, 1}) v[eye] = projectionView(views[eye], colour.handle, eye * w, w, h);
                p = {XR_TYPE_COMPOSITION_LAYER_PROJECTION};
                p.space = c.stage;
                p.viewCount = 2;
                p.views = v.data();
                p.layerFlags = XR_COMPOSITION_LAYER_BLEND_TEXTURE_SOURCE_ALPHA_BIT | XR_COMPOSITION_LAYER_UNPREMULTIPLIED_ALPHA_BIT;
                q = {XR_TYPE_COMPOSITION_LAYER_QUAD};
                q.space = c.view;
                q.eyeVisibility = XR_EYE_VISIBILITY_BOTH;
                q.subImage.swapchain = quad_image.handle;
                q.subImage.imageRect = {{0, 0}, {16, 16}};
                q.pose = {{0, 0, 0, 1}, {0, -0.2f, -1.f}};
                q.size = {0.3f, 0.2f};
                if (!f.state.shouldRender) return std::vector<const XrCompositionLayerBaseHeader*>{};
                // Not the passthrough layer: the 1.0.20 layer's checks of xrEndFrame predate
                // XrCompositionLayerPassthroughFB and refuse its type (the other tests submit it).
                return std::vector<const XrCompositionLayerBaseHeader*>{reinterpret_cast<XrCompositionLayerBaseHeader*>(&p),
                                                                        reinterpret_cast<XrCompositionLayerBaseHeader*>(&q)};
            });
            ASSERT_EQ(r, XR_SUCCESS);
            for (XrSessionState s : c.pollStates())
                if (s == XR_SESSION_STATE_STOPPING) exiting = true;
        }
        ASSERT_TRUE(exiting) << "the script's request_exit at frame 6";
        ASSERT_EQ(xrEndSession(c.session), XR_SUCCESS);
        EXPECT_EQ(c.pollStates(), (std::vector<XrSessionState>{XR_SESSION_STATE_IDLE, XR_SESSION_STATE_EXITING}));
        auto destroy_layer = c.function<PFN_xrDestroyPassthroughLayerFB>("xrDestroyPassthroughLayerFB");
        auto destroy = c.function<PFN_xrDestroyPassthroughFB>("xrDestroyPassthroughFB");
        EXPECT_EQ(destroy_layer(layer), XR_SUCCESS);
        EXPECT_EQ(destroy(passthrough), XR_SUCCESS);
        // One deliberate mistake, so the log proves the layer was there and watching.
        EXPECT_NE(xrGetSystemProperties(c.instance, c.system, nullptr), XR_SUCCESS);
    }
    std::ifstream in(env.validationLog());
    ASSERT_TRUE(in) << "the validation layer wrote no log: was it loaded? " << env.validationLog();
    const std::string log((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::size_t errors = 0;
    for (std::size_t at = log.find("VALID_ERROR"); at != std::string::npos; at = log.find("VALID_ERROR", at + 1)) ++errors;
    EXPECT_EQ(errors, 1u) << log.substr(0, 4000);
    EXPECT_NE(log.find("VUID-xrGetSystemProperties-properties-parameter"), std::string::npos) << log.substr(0, 4000);
    EXPECT_TRUE(std::filesystem::exists(env.capture(2, 0)));
}

TEST(Simulator, TheDesktopWindowShowsBothEyesAndTakesTheKeyboard) {
    MRC_REQUIRE_GRAPHICS(Graphics::Glx);
    auto env = environment("window", "quest-link");
    setenv("MRC_XR_SIM_WINDOW", "both", 1);
    setenv("MRC_XR_SIM_EYE_SIZE", "320x352", 1);
    Client c(Graphics::Glx, {XR_FB_PASSTHROUGH_EXTENSION_NAME});
    runToFocused(c);
    auto create = c.function<PFN_xrCreatePassthroughFB>("xrCreatePassthroughFB");
    auto create_layer = c.function<PFN_xrCreatePassthroughLayerFB>("xrCreatePassthroughLayerFB");
    XrPassthroughCreateInfoFB pinfo{XR_TYPE_PASSTHROUGH_CREATE_INFO_FB};
    pinfo.flags = XR_PASSTHROUGH_IS_RUNNING_AT_CREATION_BIT_FB;
    XrPassthroughFB passthrough = XR_NULL_HANDLE;
    ASSERT_EQ(create(c.session, &pinfo, &passthrough), XR_SUCCESS);
    XrPassthroughLayerCreateInfoFB linfo{XR_TYPE_PASSTHROUGH_LAYER_CREATE_INFO_FB};
    linfo.passthrough = passthrough;
    linfo.flags = XR_PASSTHROUGH_IS_RUNNING_AT_CREATION_BIT_FB;
    XrPassthroughLayerFB layer = XR_NULL_HANDLE;
    ASSERT_EQ(create_layer(c.session, &linfo, &layer), XR_SUCCESS);
    XrCompositionLayerPassthroughFB pt{XR_TYPE_COMPOSITION_LAYER_PASSTHROUGH_FB};
    pt.layerHandle = layer;
    auto submit = [&] {
        return c.frame([&](const Client::Frame&) {
            return std::vector<const XrCompositionLayerBaseHeader*>{reinterpret_cast<XrCompositionLayerBaseHeader*>(&pt)};
        });
    };
    ASSERT_EQ(submit(), XR_SUCCESS);
    // The window is the simulator's: find it on the display by its title.
    Display* display = XOpenDisplay(nullptr);
    ASSERT_NE(display, nullptr);
    ::Window root_return, parent, *children = nullptr, window = 0;
    unsigned count = 0;
    XQueryTree(display, DefaultRootWindow(display), &root_return, &parent, &children, &count);
    for (unsigned i = 0; i < count; ++i) {
        char* title = nullptr;
        if (XFetchName(display, children[i], &title) && title) {
            if (std::string(title).find("MR-Compare headset simulator (quest-link)") == 0) window = children[i];
            XFree(title);
        }
    }
    if (children) XFree(children);
    ASSERT_NE(window, 0u) << "no simulator window on the display";
    XrSpaceLocation before{XR_TYPE_SPACE_LOCATION}, after{XR_TYPE_SPACE_LOCATION};
    ASSERT_EQ(xrLocateSpace(c.view, c.stage, 1, &before), XR_SUCCESS);
    // Hold W for a while: the head walks forward (-z).
    XEvent key{};
    key.xkey.type = KeyPress;
    key.xkey.display = display;
    key.xkey.window = window;
    key.xkey.root = DefaultRootWindow(display);
    key.xkey.keycode = XKeysymToKeycode(display, XK_w);
    key.xkey.same_screen = True;
    XSendEvent(display, window, True, KeyPressMask, &key);
    XFlush(display);
    // Frames until the head has walked 0.2 m (the X server delivers the key when it does; a loaded
    // machine takes longer), 15 s at most.
    // The press is sent again every half second, as a keyboard's auto-repeat does: a press that
    // arrives before the window has asked for key events (a loaded machine) is lost otherwise.
    const auto start = std::chrono::steady_clock::now();
    auto last_press = start;
    for (;;) {
        ASSERT_EQ(submit(), XR_SUCCESS);
        ASSERT_EQ(xrLocateSpace(c.view, c.stage, 1, &after), XR_SUCCESS);
        if (after.pose.position.z < before.pose.position.z - 0.2f) break;
        if (std::chrono::steady_clock::now() - start > std::chrono::seconds(15)) break;
        if (std::chrono::steady_clock::now() - last_press > std::chrono::milliseconds(500)) {
            XSendEvent(display, window, True, KeyPressMask, &key);
            XFlush(display);
            last_press = std::chrono::steady_clock::now();
        }
    }
    key.xkey.type = KeyRelease;
    key.xkey.time = 1;
    XSendEvent(display, window, True, KeyReleaseMask, &key);
    XFlush(display);
    ASSERT_EQ(submit(), XR_SUCCESS);
    ASSERT_EQ(submit(), XR_SUCCESS);
    ASSERT_EQ(xrLocateSpace(c.view, c.stage, 1, &after), XR_SUCCESS);
    EXPECT_LT(after.pose.position.z, before.pose.position.z - 0.2f) << "W walks forward at 1 m/s";
    EXPECT_NEAR(after.pose.position.x, before.pose.position.x, 1e-4);

    // What a user sees: the screen grabbed from the X server (both eyes, the legend below).
    XWindowAttributes a{};
    XGetWindowAttributes(display, window, &a);
    XImage* image = XGetImage(display, window, 0, 0, static_cast<unsigned>(a.width), static_cast<unsigned>(a.height), AllPlanes, ZPixmap);
    ASSERT_NE(image, nullptr);
    cv::Mat shot(a.height, a.width, CV_8UC3);
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const unsigned long p = XGetPixel(image, x, y);
            shot.at<cv::Vec3b>(y, x) = {static_cast<uchar>(p & 0xff), static_cast<uchar>((p >> 8) & 0xff), static_cast<uchar>((p >> 16) & 0xff)};
        }
    XDestroyImage(image);
    cv::imwrite((env.dir / "window.png").string(), shot);
    cv::Scalar mean, deviation;
    cv::meanStdDev(shot.rowRange(0, a.height / 2).colRange(0, a.width / 2), mean, deviation);
    EXPECT_GT(deviation[0] + deviation[1] + deviation[2], 10.0) << "the left eye shows the room";
    cv::meanStdDev(shot.rowRange(0, a.height / 2).colRange(a.width / 2, a.width), mean, deviation);
    EXPECT_GT(deviation[0] + deviation[1] + deviation[2], 10.0) << "the right eye shows the room";
    // Esc leaves: the session goes to STOPPING as when the user quits from the headset.
    key.xkey.type = KeyPress;
    key.xkey.keycode = XKeysymToKeycode(display, XK_Escape);
    XSendEvent(display, window, True, KeyPressMask, &key);
    XFlush(display);
    c.pollStates();
    std::vector<XrSessionState> states;
    const auto esc = std::chrono::steady_clock::now();
    while (states.empty() && std::chrono::steady_clock::now() - esc < std::chrono::seconds(15)) {  // delivered when it is
        ASSERT_EQ(submit(), XR_SUCCESS);
        states = c.pollStates();
    }
    ASSERT_FALSE(states.empty());
    EXPECT_EQ(states.back(), XR_SESSION_STATE_STOPPING);
    XCloseDisplay(display);
}

namespace {

// Polls until an event of `type` arrives (the simulator completes requests at the next poll or frame).
XrEventDataBuffer waitForEvent(Client& c, XrStructureType type) {
    for (int i = 0; i < 20; ++i) {
        XrEventDataBuffer e{XR_TYPE_EVENT_DATA_BUFFER};
        while (xrPollEvent(c.instance, &e) == XR_SUCCESS) {
            if (e.type == type) return e;
            e = {XR_TYPE_EVENT_DATA_BUFFER};
        }
        c.frame(nullptr);
    }
    ADD_FAILURE() << "no event of type " << type;
    return {};
}

XrSpaceLocation locate(XrSpace space, XrSpace base) {
    XrSpaceLocation l{XR_TYPE_SPACE_LOCATION};
    EXPECT_EQ(xrLocateSpace(space, base, 1, &l), XR_SUCCESS);
    return l;
}

std::vector<std::string> anchorExtensions() {
    return {XR_FB_SPATIAL_ENTITY_EXTENSION_NAME, XR_FB_SPATIAL_ENTITY_STORAGE_EXTENSION_NAME, XR_FB_SPATIAL_ENTITY_QUERY_EXTENSION_NAME};
}

}  // namespace

TEST(Simulator, AnchorsSurviveASecondSessionAndMoveWhereTheScriptPutsThem) {
    auto env = environment("anchors");
    const auto store = env.dir / "anchors.json";
    XrUuidEXT uuid{};
    {  // Session 1: an anchor half a metre right and a metre ahead of where the head started; saved.
        Client c(Graphics::Egl, anchorExtensions());
        runToFocused(c);
        auto create = c.function<PFN_xrCreateSpatialAnchorFB>("xrCreateSpatialAnchorFB");
        auto save = c.function<PFN_xrSaveSpaceFB>("xrSaveSpaceFB");
        ASSERT_TRUE(create && save);
        XrSpatialAnchorCreateInfoFB info{XR_TYPE_SPATIAL_ANCHOR_CREATE_INFO_FB};
        info.space = c.local;
        info.poseInSpace = {{0, 0, 0, 1}, {0.5f, 0.f, -1.f}};
        info.time = 1;
        XrAsyncRequestIdFB request = 0;
        ASSERT_EQ(create(c.session, &info, &request), XR_SUCCESS);
        const auto created = waitForEvent(c, XR_TYPE_EVENT_DATA_SPATIAL_ANCHOR_CREATE_COMPLETE_FB);
        const auto& done = *reinterpret_cast<const XrEventDataSpatialAnchorCreateCompleteFB*>(&created);
        EXPECT_EQ(done.requestId, request);
        ASSERT_EQ(done.result, XR_SUCCESS);
        uuid = done.uuid;
        const auto where = locate(done.space, c.stage);
        EXPECT_NEAR(where.pose.position.x, 0.5f, 1e-5);
        EXPECT_NEAR(where.pose.position.y, 1.6f, 1e-5);
        EXPECT_NEAR(where.pose.position.z, -1.f, 1e-5);
        // Saving needs an anchor: a reference space is not storable.
        XrSpaceSaveInfoFB save_info{XR_TYPE_SPACE_SAVE_INFO_FB};
        save_info.space = c.stage;
        save_info.location = XR_SPACE_STORAGE_LOCATION_LOCAL_FB;
        save_info.persistenceMode = XR_SPACE_PERSISTENCE_MODE_INDEFINITE_FB;
        EXPECT_EQ(save(c.session, &save_info, &request), XR_ERROR_SPACE_COMPONENT_NOT_SUPPORTED_FB);
        save_info.space = done.space;
        ASSERT_EQ(save(c.session, &save_info, &request), XR_SUCCESS);
        const auto saved = waitForEvent(c, XR_TYPE_EVENT_DATA_SPACE_SAVE_COMPLETE_FB);
        EXPECT_EQ(reinterpret_cast<const XrEventDataSpaceSaveCompleteFB*>(&saved)->result, XR_SUCCESS);
    }
    ASSERT_TRUE(std::filesystem::exists(store));
    EXPECT_EQ(std::filesystem::status(store).permissions() & std::filesystem::perms::all,
              std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
    {  // Session 2: re-localisation puts the room 2 cm further along x; the query finds the anchor there.
        char uuid_text[37];
        std::snprintf(uuid_text, sizeof uuid_text, "%02x%02x%02x%02x-%02x%02x-%02x%02x-%02x%02x-%02x%02x%02x%02x%02x%02x", uuid.data[0],
                      uuid.data[1], uuid.data[2], uuid.data[3], uuid.data[4], uuid.data[5], uuid.data[6], uuid.data[7], uuid.data[8],
                      uuid.data[9], uuid.data[10], uuid.data[11], uuid.data[12], uuid.data[13], uuid.data[14], uuid.data[15]);
        const auto script = env.dir / "second.json";
        std::ofstream(script) << R"({"events": [{"frame": 0, "type": "move_anchor", "anchor": ")" << uuid_text
                              << R"(", "translation_m": [0.02, 0, 0]}]})";
        setenv("MRC_XR_SIM_SCRIPT", script.c_str(), 1);
        Client c(Graphics::Egl, anchorExtensions());
        runToFocused(c);
        auto query = c.function<PFN_xrQuerySpacesFB>("xrQuerySpacesFB");
        auto retrieve = c.function<PFN_xrRetrieveSpaceQueryResultsFB>("xrRetrieveSpaceQueryResultsFB");
        auto erase = c.function<PFN_xrEraseSpaceFB>("xrEraseSpaceFB");
        auto get_uuid = c.function<PFN_xrGetSpaceUuidFB>("xrGetSpaceUuidFB");
        XrSpaceUuidFilterInfoFB filter{XR_TYPE_SPACE_UUID_FILTER_INFO_FB};
        filter.uuidCount = 1;
        filter.uuids = &uuid;
        XrSpaceQueryInfoFB q{XR_TYPE_SPACE_QUERY_INFO_FB};
        q.queryAction = XR_SPACE_QUERY_ACTION_LOAD_FB;
        q.maxResultCount = 10;
        q.filter = reinterpret_cast<const XrSpaceFilterInfoBaseHeaderFB*>(&filter);
        XrAsyncRequestIdFB request = 0;
        ASSERT_EQ(query(c.session, reinterpret_cast<const XrSpaceQueryInfoBaseHeaderFB*>(&q), &request), XR_SUCCESS);
        waitForEvent(c, XR_TYPE_EVENT_DATA_SPACE_QUERY_RESULTS_AVAILABLE_FB);
        XrSpaceQueryResultsFB results{XR_TYPE_SPACE_QUERY_RESULTS_FB};
        ASSERT_EQ(retrieve(c.session, request, &results), XR_SUCCESS);
        ASSERT_EQ(results.resultCountOutput, 1u);
        std::vector<XrSpaceQueryResultFB> list(results.resultCountOutput);
        results.resultCapacityInput = static_cast<uint32_t>(list.size());
        results.results = list.data();
        ASSERT_EQ(retrieve(c.session, request, &results), XR_SUCCESS);
        EXPECT_EQ(std::memcmp(list[0].uuid.data, uuid.data, 16), 0);
        XrUuidEXT again{};
        ASSERT_EQ(get_uuid(list[0].space, &again), XR_SUCCESS);
        EXPECT_EQ(std::memcmp(again.data, uuid.data, 16), 0);
        const auto where = locate(list[0].space, c.stage);
        EXPECT_NEAR(where.pose.position.x, 0.52f, 1e-5) << "moved 2 cm by the script";
        EXPECT_NEAR(where.pose.position.z, -1.f, 1e-5);
        // Erased, it is gone for the next query.
        XrSpaceEraseInfoFB e{XR_TYPE_SPACE_ERASE_INFO_FB};
        e.space = list[0].space;
        e.location = XR_SPACE_STORAGE_LOCATION_LOCAL_FB;
        ASSERT_EQ(erase(c.session, &e, &request), XR_SUCCESS);
        const auto erased = waitForEvent(c, XR_TYPE_EVENT_DATA_SPACE_ERASE_COMPLETE_FB);
        EXPECT_EQ(reinterpret_cast<const XrEventDataSpaceEraseCompleteFB*>(&erased)->result, XR_SUCCESS);
        ASSERT_EQ(query(c.session, reinterpret_cast<const XrSpaceQueryInfoBaseHeaderFB*>(&q), &request), XR_SUCCESS);
        const auto complete = waitForEvent(c, XR_TYPE_EVENT_DATA_SPACE_QUERY_COMPLETE_FB);
        EXPECT_EQ(reinterpret_cast<const XrEventDataSpaceQueryCompleteFB*>(&complete)->result, XR_SUCCESS);
        results = {XR_TYPE_SPACE_QUERY_RESULTS_FB};
        EXPECT_NE(retrieve(c.session, request, &results), XR_SUCCESS) << "nothing was found";
    }
}

TEST(Simulator, EnvironmentDepthReprojectsOntoTheRealWorldWithinTheNoiseModel) {
    auto env = environment("depth");
    Client c(Graphics::Egl, {XR_META_ENVIRONMENT_DEPTH_EXTENSION_NAME});
    XrSystemEnvironmentDepthPropertiesMETA depth_props{XR_TYPE_SYSTEM_ENVIRONMENT_DEPTH_PROPERTIES_META};
    XrSystemProperties props{XR_TYPE_SYSTEM_PROPERTIES};
    props.next = &depth_props;
    ASSERT_EQ(xrGetSystemProperties(c.instance, c.system, &props), XR_SUCCESS);
    EXPECT_TRUE(depth_props.supportsEnvironmentDepth);
    runToFocused(c);
    auto create = c.function<PFN_xrCreateEnvironmentDepthProviderMETA>("xrCreateEnvironmentDepthProviderMETA");
    auto start = c.function<PFN_xrStartEnvironmentDepthProviderMETA>("xrStartEnvironmentDepthProviderMETA");
    auto create_swapchain = c.function<PFN_xrCreateEnvironmentDepthSwapchainMETA>("xrCreateEnvironmentDepthSwapchainMETA");
    auto enumerate = c.function<PFN_xrEnumerateEnvironmentDepthSwapchainImagesMETA>("xrEnumerateEnvironmentDepthSwapchainImagesMETA");
    auto state_of = c.function<PFN_xrGetEnvironmentDepthSwapchainStateMETA>("xrGetEnvironmentDepthSwapchainStateMETA");
    auto acquire = c.function<PFN_xrAcquireEnvironmentDepthImageMETA>("xrAcquireEnvironmentDepthImageMETA");
    ASSERT_TRUE(create && start && create_swapchain && enumerate && state_of && acquire);
    XrEnvironmentDepthProviderCreateInfoMETA pinfo{XR_TYPE_ENVIRONMENT_DEPTH_PROVIDER_CREATE_INFO_META};
    XrEnvironmentDepthProviderMETA provider = XR_NULL_HANDLE;
    ASSERT_EQ(create(c.session, &pinfo, &provider), XR_SUCCESS);
    XrEnvironmentDepthSwapchainCreateInfoMETA sinfo{XR_TYPE_ENVIRONMENT_DEPTH_SWAPCHAIN_CREATE_INFO_META};
    XrEnvironmentDepthSwapchainMETA swapchain = XR_NULL_HANDLE;
    ASSERT_EQ(create_swapchain(provider, &sinfo, &swapchain), XR_SUCCESS);
    XrEnvironmentDepthSwapchainStateMETA state{XR_TYPE_ENVIRONMENT_DEPTH_SWAPCHAIN_STATE_META};
    ASSERT_EQ(state_of(swapchain, &state), XR_SUCCESS);
    EXPECT_EQ(state.width, 320u);
    uint32_t count = 0;
    ASSERT_EQ(enumerate(swapchain, 0, &count, nullptr), XR_SUCCESS);
    std::vector<XrSwapchainImageOpenGLKHR> images(count, {XR_TYPE_SWAPCHAIN_IMAGE_OPENGL_KHR});
    ASSERT_EQ(enumerate(swapchain, count, &count, reinterpret_cast<XrSwapchainImageBaseHeader*>(images.data())), XR_SUCCESS);
    XrEnvironmentDepthImageAcquireInfoMETA ainfo{XR_TYPE_ENVIRONMENT_DEPTH_IMAGE_ACQUIRE_INFO_META};
    ainfo.space = c.stage;
    ainfo.displayTime = 1;
    XrEnvironmentDepthImageMETA image{XR_TYPE_ENVIRONMENT_DEPTH_IMAGE_META};
    EXPECT_EQ(acquire(provider, &ainfo, &image), XR_ENVIRONMENT_DEPTH_NOT_AVAILABLE_META) << "not started yet";
    ASSERT_EQ(start(provider), XR_SUCCESS);
    XrFrameState frame{XR_TYPE_FRAME_STATE};
    ASSERT_EQ(xrWaitFrame(c.session, nullptr, &frame), XR_SUCCESS);
    ainfo.displayTime = frame.predictedDisplayTime;
    ASSERT_EQ(acquire(provider, &ainfo, &image), XR_SUCCESS);
    const uint32_t first = image.swapchainIndex;
    ASSERT_EQ(acquire(provider, &ainfo, &image), XR_SUCCESS);
    EXPECT_EQ(image.swapchainIndex, first) << "the sensor runs at 30 Hz: the same image within a frame";
    ainfo.displayTime = frame.predictedDisplayTime + 40'000'000;  // 40 ms later
    XrEnvironmentDepthImageMETA later{XR_TYPE_ENVIRONMENT_DEPTH_IMAGE_META};
    ASSERT_EQ(acquire(provider, &ainfo, &later), XR_SUCCESS);
    EXPECT_NE(later.swapchainIndex, first);
    EXPECT_FLOAT_EQ(image.nearZ, 0.1f);
    EXPECT_TRUE(std::isinf(image.farZ));
    const auto eyes = c.locateViews(frame.predictedDisplayTime, c.stage);
    std::size_t valid = 0, total = 0, inside = 0;
    std::vector<double> residuals;
    for (int eye : {0, 1}) {
        EXPECT_NEAR(image.views[eye].pose.position.x, eyes[eye].pose.position.x, 1e-5);
        std::vector<float> depth(320 * 320);
        glGetTextureSubImage(images[first].image, 0, 0, 0, eye, 320, 320, 1, GL_DEPTH_COMPONENT, GL_FLOAT,
                             static_cast<GLsizei>(depth.size() * sizeof(float)), depth.data());
        const XrFovf& f = image.views[eye].fov;
        const XrPosef& pose = image.views[eye].pose;
        const Eigen::Quaternionf q(pose.orientation.w, pose.orientation.x, pose.orientation.y, pose.orientation.z);
        const Eigen::Vector3f origin(pose.position.x, pose.position.y, pose.position.z);
        for (int y = 0; y < 320; ++y)
            for (int x = 0; x < 320; ++x, ++total) {
                const float d = depth[y * 320 + x];
                if (d >= 1.f) continue;
                ++valid;
                const float z = image.nearZ / (1.f - d);
                const Eigen::Vector3f ray(std::tan(f.angleLeft) + (x + 0.5f) / 320 * (std::tan(f.angleRight) - std::tan(f.angleLeft)),
                                          std::tan(f.angleDown) + (y + 0.5f) / 320 * (std::tan(f.angleUp) - std::tan(f.angleDown)), -1.f);
                const Eigen::Vector3f p = origin + q * (ray * z);
                // The built-in room: walls at x = ±2, z = -3 and 2, floor 0, ceiling 2.6.
                const double residual = std::min({std::abs(p.x() + 2.0), std::abs(p.x() - 2.0), std::abs(p.z() + 3.0),
                                                  std::abs(p.z() - 2.0), std::abs(double(p.y())), std::abs(p.y() - 2.6)});
                residuals.push_back(residual);
                const double range = (ray * z).norm();
                // The model's worst axial sigma at that range (grazing), five of them, plus 16-bit steps.
                const double sigma = 0.002 * range * range + 0.0015 * (1 + 0.08 * range * range) * 1.8;
                const double step = z * z / image.nearZ / 65535.0;
                inside += residual <= 5 * sigma + step;
            }
    }
    const double valid_share = static_cast<double>(valid) / total;
    EXPECT_GT(valid_share, 0.98) << "dropout is 0.5 %; the room fills the view";
    EXPECT_LT(valid_share, 1.0) << "some returns drop out";
    EXPECT_GT(static_cast<double>(inside) / valid, 0.99);
    std::nth_element(residuals.begin(), residuals.begin() + residuals.size() / 2, residuals.end());
    const double median = residuals[residuals.size() / 2];
    std::printf("environment depth: %.2f %% valid, %.2f %% within 5 sigma, median residual %.2f mm\n", 100.0 * valid_share,
                100.0 * inside / valid, 1000 * median);
    EXPECT_LT(median, 0.02);
    EXPECT_GT(median, 0.0005) << "the depth is noisy, as a sensor's";
}
