// The headset mode against the simulator, headless (GLX on the X server ctest runs in, small
// eyes): a scripted session on the demo sample with the slider at a known pose. The captured eyes
// must show the simulator's real world (the scan) inside the hemisphere and the reconstruction
// outside, as core/render draws the same views offscreen (PSNR >= 35 dB per region); inverted,
// the other way round. Once per profile: FB passthrough, ALPHA_BLEND, and the scan stand-in.
#include "xr_client.h"

#include "content.h"
#include "headset_program.h"
#include "slider.h"
#include "viewpoint_capture.h"

#include "mrc/io/load.h"
#include "mrc/io/world_import.h"
#include "mrc/model/scene.h"
#include "mrc/document/registration_document.h"
#include "mrc/eval/headset_viewpoints.h"
#include "mrc/render/camera.h"
#include "mrc/render/gl_context.h"
#include "mrc/render/renderer.h"
#include "mrc/sample/sample_scene.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>
#include <fstream>
#include <variant>

using namespace mrc;
using namespace mrc::xrtest;

namespace {

const std::filesystem::path kTmp = std::filesystem::path(MRC_TEST_TMP_DIR) / "headset";

struct Sample {
    std::string scan, reconstruction, transform;
};

const Sample& demoSample() {
    static const Sample s = [] {
        const auto dir = kTmp / "sample";
        std::filesystem::create_directories(dir);
        const sample::SampleScene scene = sample::generateSampleScene();
        const auto files = sample::writeSampleScene(scene, dir.string());
        const auto transform = dir / "ground_truth.txt";
        std::ofstream(transform) << document::matrixText(scene.reconstruction_to_scan, "reconstruction -> scan");
        return Sample{files.scan, files.reconstruction, transform.string()};
    }();
    return s;
}

// Standing at the back of the sample room looking at its far wall; the left hand ahead, lower left.
const char* kScript = R"({
  "keyframes": [{"frame": 0, "head": {"position": [2.0, 1.6, 2.8]}, "left": {"grip": {"position": [1.8, 1.4, 1.9]}}},
                {"frame": 6, "left": {"buttons": ["x"]}}, {"frame": 7, "left": {"buttons": []}}],
  "events": [{"frame": 12, "type": "request_exit"}],
  "capture": [5, 10]})";

double psnr(const std::vector<std::array<double, 3>>& a, const std::vector<std::array<double, 3>>& b) {
    double se = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        for (int c = 0; c < 3; ++c) se += (a[i][c] - b[i][c]) * (a[i][c] - b[i][c]);
    const double mse = se / (3.0 * std::max<std::size_t>(1, a.size()));
    return mse <= 0 ? 99.0 : 10 * std::log10(255.0 * 255.0 / mse);
}

double decode(double e) { return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4); }
double encode(double c) {
    c = std::clamp(c, 0.0, 1.0);
    return 255.0 * (c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055);
}

class HeadsetProfiles : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(HeadsetProfiles, TheSliderShowsTheRoomInsideAndTheReconstructionOutside) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "the headset mode's platform is GLX: it needs an X display";
    const std::string profile = GetParam();
    const Sample& s = demoSample();
    SimulatorEnvironment env;
    env.profile = profile;
    env.eye_size = "160x176";
    env.script_json = kScript;
    env.world = s.scan;
    env.dir = kTmp / profile;
    env.apply();
    xr::HeadsetOptions options;
    options.content = xr::loadContent({s.reconstruction}, s.transform, s.scan);
    options.log = env.dir / "session.jsonl";
    options.hud = false;  // compared pixel by pixel with the renderer: no panel in front
    ASSERT_TRUE(options.content.problems.empty());
    const xr::HeadsetResult result = xr::runHeadsetSession(std::move(options));
    ASSERT_TRUE(result.ok) << result.ended;
    EXPECT_EQ(result.composition, profile == "quest-link" ? "XR_FB_passthrough" : profile == "wivrn" ? "ALPHA_BLEND" : "scan stand-in");
    EXPECT_EQ(result.frames, 13u);

    // The views the session drew, from its log; the slider where the script put the hand.
    std::ifstream log(env.dir / "session.jsonl");
    nlohmann::json pose_line;
    std::vector<std::string> kinds;
    for (std::string line; std::getline(log, line);) {
        const auto j = nlohmann::json::parse(line);
        kinds.push_back(j["kind"]);
        if (j["kind"] == "pose" && pose_line.is_null()) pose_line = j;
    }
    ASSERT_FALSE(pose_line.is_null());
    EXPECT_NE(std::find(kinds.begin(), kinds.end(), "session"), kinds.end());
    EXPECT_EQ(kinds.back(), "end");
    EXPECT_NE(std::find(kinds.begin(), kinds.end(), "slider"), kinds.end()) << "the inversion is logged";

    render::HeadlessGlContext gl;
    const int w = 160, h = 176;
    for (const bool inverted : {false, true}) {
        // The reconstruction through the slider's mask; for the stand-in the app also draws the scan
        // on the revealed layer, so its reference does too.
        render::Renderer renderer, stand_in;
        const auto recon = io::loadIntoWorld(s.reconstruction);
        const auto scan = io::loadIntoWorld(s.scan);
        const Eigen::Matrix4d placement = document::readTransformFile(s.transform).matrix();
        for (render::Renderer* target : {&renderer, &stand_in}) {
            const render::ObjectId r = std::visit([&](const auto& d) { return target->upload(d); }, recon.data);
            target->setModelTransform(r, placement);
            if (inverted) target->setLayer(r, render::Layer::Revealed);
        }
        const render::ObjectId scan_object = std::visit([&](const auto& d) { return stand_in.upload(d); }, scan.data);
        stand_in.setLayer(scan_object, render::Layer::Revealed);
        xr::Slider slider;
        xr::SliderInput input;
        input.hand_tracked = true;
        input.hand_in_stage.translation() = Eigen::Vector3d(1.8, 1.4, 1.9);
        input.head_in_stage = Eigen::Vector3d(2.0, 1.6, 2.8);
        input.invert_pressed = inverted;
        slider.update(input);
        renderer.setMaskLayer(*slider.mask());
        stand_in.setMaskLayer(*slider.mask());
        // The simulator's real world, drawn as it draws it (over its grey).
        render::Renderer world_renderer;
        std::visit([&](const auto& d) { world_renderer.upload(d); }, scan.data);
        for (int eye : {0, 1}) {
            render::View view;
            const auto& e = pose_line["eyes"][eye];
            Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
            pose.linear() = Eigen::Quaterniond(e["orientation"][3], e["orientation"][0], e["orientation"][1], e["orientation"][2]).toRotationMatrix();
            pose.translation() = Eigen::Vector3d(e["position"][0], e["position"][1], e["position"][2]);
            const auto& f = pose_line["fov"][eye];
            view.view = pose.inverse().matrix();
            view.projection = render::perspectiveFromFov(f[0], f[1], f[2], f[3], 0.05, 100.0);
            view.viewport = {0, 0, w, h};
            const render::RenderImage ref = renderer.renderToImage(view);  // premultiplied over nothing
            const render::RenderImage stand_in_ref = stand_in.renderToImage(view);
            const render::RenderImage world = world_renderer.renderToImage(view, Eigen::Vector3f(0.18f, 0.18f, 0.2f));
            const cv::Mat capture = cv::imread(env.capture(inverted ? 10 : 5, eye).string(), cv::IMREAD_COLOR);
            ASSERT_EQ(capture.cols, w);
            // The reference composition: OPAQUE over black for the stand-in, otherwise over the room in linear light.
            std::vector<std::array<double, 3>> room_got, room_want, recon_got, recon_want, all_got, all_want;
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    const std::uint8_t* p = profile == "vr-only" ? stand_in_ref.pixel(x, y) : ref.pixel(x, y);
                    const std::uint8_t* q = world.pixel(x, y);
                    const cv::Vec3b c = capture.at<cv::Vec3b>(y, x);
                    const std::array<double, 3> got = {double(c[2]), double(c[1]), double(c[0])};
                    std::array<double, 3> want{};
                    const double a = p[3] / 255.0;
                    for (int k = 0; k < 3; ++k)
                        want[k] = profile == "vr-only" ? p[k] : encode(decode(p[k] / 255.0) + (1 - a) * decode(q[k] / 255.0));
                    all_got.push_back(got);
                    all_want.push_back(want);
                    if (a < 0.02 && profile != "vr-only") {
                        room_got.push_back(got);
                        room_want.push_back(want);
                    } else if (a > 0.98) {
                        recon_got.push_back(got);
                        recon_want.push_back(want);
                    }
                }
            const std::string where = profile + (inverted ? " inverted" : "") + (eye ? " right" : " left");
            ASSERT_GT(recon_got.size(), 1000u) << where;
            EXPECT_GE(psnr(recon_got, recon_want), 35.0) << where << ": the reconstruction";
            if (profile != "vr-only") {
                ASSERT_GT(room_got.size(), 1000u) << where;
                EXPECT_GE(psnr(room_got, room_want), 35.0) << where << ": the room";
            } else {
                EXPECT_GE(psnr(all_got, all_want), 35.0) << where << ": the stand-in view";
            }
            std::printf("%s: reconstruction %.1f dB (%zu px), room %.1f dB (%zu px)\n", where.c_str(), psnr(recon_got, recon_want),
                        recon_got.size(), psnr(room_got, room_want), room_got.size());
            // Where the hand is: the room (normal) or the reconstruction (inverted).
            const Eigen::Vector4d hand = view.projection * view.view * Eigen::Vector4d(1.8, 1.4, 1.9, 1.0);
            const int hx = static_cast<int>((hand.x() / hand.w() * 0.5 + 0.5) * w), hy = static_cast<int>((0.5 - hand.y() / hand.w() * 0.5) * h);
            ASSERT_TRUE(hx >= 4 && hx < w - 4 && hy >= 4 && hy < h - 4) << where;
            double hand_alpha = 0;  // the reconstruction's coverage around the hand (9 x 9 pixels)
            for (int dy = -4; dy <= 4; ++dy)
                for (int dx = -4; dx <= 4; ++dx) hand_alpha += ref.pixel(hx + dx, hy + dy)[3] / 255.0 / 81.0;
            if (inverted) EXPECT_GT(hand_alpha, 0.8) << where << ": the reconstruction inside the inverted hemisphere";
            else EXPECT_LT(hand_alpha, 0.1) << where << ": the room inside the hemisphere";
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Profiles, HeadsetProfiles, ::testing::Values("quest-link", "wivrn", "vr-only"), [](const auto& info) {
    std::string n = info.param;
    std::replace(n.begin(), n.end(), '-', '_');
    return n;
});

TEST(Headset, AMissingReconstructionIsReportedAndTheOthersShown) {
    const Sample& s = demoSample();
    const auto content = xr::loadContent({"/nonexistent/room.spz", s.reconstruction}, s.transform, "");
    ASSERT_EQ(content.reconstructions.size(), 1u);
    ASSERT_EQ(content.problems.size(), 1u);
    EXPECT_NE(content.problems[0].find("/nonexistent/room.spz"), std::string::npos) << content.problems[0];
    const auto none = xr::loadContent({"/nonexistent/a.ply"}, "", "");
    xr::HeadsetOptions options;
    options.content = none;
    options.log = kTmp / "missing" / "session.jsonl";
    std::filesystem::remove(options.log);
    const auto result = xr::runHeadsetSession(options);
    EXPECT_FALSE(result.ok);
    EXPECT_EQ(result.ended, "no reconstruction could be read");
    std::ifstream log(kTmp / "missing" / "session.jsonl");
    std::string first, last, line;
    std::getline(log, first);
    while (std::getline(log, line)) last = line;
    EXPECT_NE(first.find("\"kind\":\"problem\""), std::string::npos);
    EXPECT_NE(last.find("\"kind\":\"end\""), std::string::npos) << "the log is complete";
}

TEST(Headset, ALostSessionEndsCleanlyWithACompleteLog) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "the headset mode's platform is GLX: it needs an X display";
    const Sample& s = demoSample();
    SimulatorEnvironment env;
    env.eye_size = "64x64";
    env.script_json = R"({"events": [{"frame": 8, "type": "lose_session"}]})";
    env.world = s.scan;
    env.dir = kTmp / "lost";
    env.apply();
    xr::HeadsetOptions options;
    options.content = xr::loadContent({s.reconstruction}, s.transform, s.scan);
    options.log = env.dir / "session.jsonl";
    const auto result = xr::runHeadsetSession(std::move(options));
    EXPECT_FALSE(result.ok);
    EXPECT_NE(result.ended.find("lost the session"), std::string::npos) << result.ended;
    EXPECT_EQ(result.frames, 8u);
    std::ifstream log(env.dir / "session.jsonl");
    std::string last, line;
    while (std::getline(log, line)) last = line;
    EXPECT_NE(last.find("lost the session"), std::string::npos) << last;
}

TEST(Headset, ASessionRaisesNoErrorInTheKhronosValidationLayer) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "the headset mode's platform is GLX: it needs an X display";
    if (!std::filesystem::exists("/usr/share/openxr/1/api_layers/explicit.d/XrApiLayer_core_validation.x86_64-linux-gnu.json"))
        GTEST_SKIP() << "the Khronos core validation layer is not installed (Debian package openxr-layer-corevalidation)";
    const Sample& s = demoSample();
    // wivrn: Debian's 1.0.20 layer refuses XrCompositionLayerPassthroughFB in xrEndFrame (its checks
    // predate the type; docs/headset-simulator.md), so the FB path is left out here.
    SimulatorEnvironment env;
    env.profile = "wivrn";
    env.eye_size = "64x64";
    env.script_json = kScript;
    env.world = s.scan;
    env.dir = kTmp / "validation";
    env.validation_layer = true;
    env.apply();
    xr::HeadsetOptions options;
    options.content = xr::loadContent({s.reconstruction}, s.transform, s.scan);
    testing::internal::CaptureStdout();
    testing::internal::CaptureStderr();
    const auto result = xr::runHeadsetSession(std::move(options));
    const std::string out = testing::internal::GetCapturedStdout() + testing::internal::GetCapturedStderr();
    EXPECT_TRUE(result.ok) << result.ended;
    // The layer announces itself when the loader puts it in: proof that it watched.
    EXPECT_NE(out.find("Core Validation output type: text"), std::string::npos) << out;
    if (std::filesystem::exists(env.validationLog())) {  // the layer writes a file only when it has something to say
        std::ifstream in(env.validationLog());
        const std::string log((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        EXPECT_EQ(log.find("VALID_ERROR"), std::string::npos) << log.substr(0, 4000);
    }
}

namespace {

// The same state the session's slider reaches, for the references: presses replayed in order.
struct Press {
    bool mode = false, invert = false;
};

// Renders what the session should show for a slider state and a reconstruction, composed over
// the simulator's real world as its compositor does (linear light).
cv::Mat expectedView(const std::vector<const AssetData*>& reconstructions, std::size_t current, const Eigen::Matrix4d& placement,
                     const AssetData& world, const xr::Slider& slider, const render::View& view, int w, int h) {
    render::Renderer renderer;
    const render::ObjectId r = std::visit([&](const auto& d) { return renderer.upload(d); }, *reconstructions[current]);
    renderer.setModelTransform(r, placement);
    if (slider.reconstructionOnRevealedLayer()) renderer.setLayer(r, render::Layer::Revealed);
    renderer.setVisible(r, slider.reconstructionVisible());
    if (auto mask = slider.mask()) renderer.setMaskLayer(*mask);
    const render::RenderImage ref = renderer.renderToImage(view);
    render::Renderer world_renderer;
    std::visit([&](const auto& d) { world_renderer.upload(d); }, world);
    const render::RenderImage room = world_renderer.renderToImage(view, Eigen::Vector3f(0.18f, 0.18f, 0.2f));
    cv::Mat out(h, w, CV_8UC3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::uint8_t* p = ref.pixel(x, y);
            const std::uint8_t* q = room.pixel(x, y);
            const double a = p[3] / 255.0;
            cv::Vec3b& o = out.at<cv::Vec3b>(y, x);
            for (int k = 0; k < 3; ++k)
                o[2 - k] = static_cast<uchar>(std::lround(encode(decode(p[k] / 255.0) + (1 - a) * decode(q[k] / 255.0))));
        }
    return out;
}

double psnr(const cv::Mat& a, const cv::Mat& b) {
    double se = 0;
    for (int y = 0; y < a.rows; ++y)
        for (int x = 0; x < a.cols; ++x)
            for (int c = 0; c < 3; ++c) {
                const double d = double(a.at<cv::Vec3b>(y, x)[c]) - double(b.at<cv::Vec3b>(y, x)[c]);
                se += d * d;
            }
    const double mse = se / (3.0 * a.rows * a.cols);
    return mse <= 0 ? 99.0 : 10 * std::log10(255.0 * 255.0 / mse);
}

}  // namespace

TEST(Headset, EveryModeAndEveryReconstructionLooksAsTheRendererDrawsIt) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "the headset mode's platform is GLX: it needs an X display";
    const Sample& s = demoSample();
    // A second reconstruction of the same room (another seed), and the scan's points as a third.
    sample::SampleSceneParams other;
    other.seed = 11;
    const auto second = sample::writeSampleScene(sample::generateSampleScene(other), (kTmp / "sample-11").string()).reconstruction;
    SimulatorEnvironment env;
    env.profile = "quest-link";
    env.eye_size = "160x176";
    env.world = s.scan;
    env.dir = kTmp / "modes";
    // Y (left) steps the mode, X (left) inverts or switches, A (right) the next reconstruction.
    env.script_json = R"({
      "keyframes": [{"frame": 0, "head": {"position": [2.0, 1.6, 2.8]}, "left": {"grip": {"position": [1.8, 1.4, 1.9]}}},
        {"frame": 3, "left": {"buttons": ["y"]}}, {"frame": 4, "left": {"buttons": []}},
        {"frame": 7, "left": {"buttons": ["y"]}}, {"frame": 8, "left": {"buttons": []}},
        {"frame": 11, "left": {"buttons": ["x"]}}, {"frame": 12, "left": {"buttons": []}},
        {"frame": 15, "left": {"buttons": ["y"]}}, {"frame": 16, "left": {"buttons": []}},
        {"frame": 19, "right": {"buttons": ["a"]}}, {"frame": 20, "right": {"buttons": []}},
        {"frame": 23, "right": {"buttons": ["a"]}}, {"frame": 24, "right": {"buttons": []}}],
      "events": [{"frame": 28, "type": "request_exit"}],
      "capture": [2, 6, 10, 14, 18, 22, 26]})";
    env.apply();
    xr::HeadsetOptions options;
    options.content = xr::loadContent({s.reconstruction, second, s.scan}, s.transform, s.scan);
    options.log = env.dir / "session.jsonl";
    options.hud = false;
    ASSERT_EQ(options.content.reconstructions.size(), 3u);
    const auto result = xr::runHeadsetSession(std::move(options));
    ASSERT_TRUE(result.ok) << result.ended;

    std::ifstream log(env.dir / "session.jsonl");
    nlohmann::json pose_line;
    std::vector<std::string> switches, modes;
    for (std::string line; std::getline(log, line);) {
        const auto j = nlohmann::json::parse(line);
        if (j["kind"] == "pose" && pose_line.is_null()) pose_line = j;
        if (j["kind"] == "switch") switches.push_back(j["reconstruction"]);
        if (j["kind"] == "slider") modes.push_back(j["mode"].get<std::string>() + (j["inverted"].get<bool>() ? "+inverted" : ""));
    }
    EXPECT_EQ(switches, (std::vector<std::string>{second, s.scan}));
    EXPECT_EQ(modes, (std::vector<std::string>{"mini-window", "interchange", "interchange+inverted", "opacity+inverted"}));

    render::HeadlessGlContext gl;
    const auto a = io::loadIntoWorld(s.reconstruction), b = io::loadIntoWorld(second), c = io::loadIntoWorld(s.scan);
    const std::vector<const AssetData*> recons = {&a.data, &b.data, &c.data};
    const Eigen::Matrix4d placement = document::readTransformFile(s.transform).matrix();
    // The slider's state at each capture, replayed: (frame, presses before it, reconstruction).
    struct Step {
        int frame;
        Press press;
        std::size_t reconstruction;
        const char* what;
    };
    const std::vector<Step> steps = {{2, {}, 0, "hemisphere"},          {6, {true, false}, 0, "mini-window"},
                                     {10, {true, false}, 0, "interchange: the reconstruction"},
                                     {14, {false, true}, 0, "interchange: the room"}, {18, {true, false}, 0, "opacity 0.5"},
                                     {22, {}, 1, "opacity, the second reconstruction"}, {26, {}, 2, "opacity, the scan as a third"}};
    xr::Slider slider;
    xr::SliderInput input;
    input.hand_tracked = true;
    input.hand_in_stage.translation() = Eigen::Vector3d(1.8, 1.4, 1.9);
    input.head_in_stage = Eigen::Vector3d(2.0, 1.6, 2.8);
    std::vector<cv::Mat> captured, wanted;
    for (const Step& step : steps) {
        input.mode_pressed = step.press.mode;
        input.invert_pressed = step.press.invert;
        slider.update(input);
        for (int eye : {0, 1}) {
            render::View view;
            const auto& e = pose_line["eyes"][eye];
            Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
            pose.linear() = Eigen::Quaterniond(e["orientation"][3], e["orientation"][0], e["orientation"][1], e["orientation"][2]).toRotationMatrix();
            pose.translation() = Eigen::Vector3d(e["position"][0], e["position"][1], e["position"][2]);
            const auto& f = pose_line["fov"][eye];
            view.view = pose.inverse().matrix();
            view.projection = render::perspectiveFromFov(f[0], f[1], f[2], f[3], 0.05, 100.0);
            view.viewport = {0, 0, 160, 176};
            const cv::Mat want = expectedView(recons, step.reconstruction, placement, c.data, slider, view, 160, 176);
            const cv::Mat got = cv::imread(env.capture(step.frame, eye).string(), cv::IMREAD_COLOR);
            ASSERT_FALSE(got.empty()) << step.what;
            const double p = psnr(got, want);
            std::printf("%-40s %s eye: %.1f dB\n", step.what, eye ? "right" : "left", p);
            EXPECT_GE(p, 35.0) << step.what << (eye ? ", right eye" : ", left eye");
            if (eye == 0) {
                captured.push_back(got);
                wanted.push_back(want);
            }
        }
    }
    // Each step shows something else: its capture matches its own reference clearly better than
    // the step before's (so a mode or switch that did nothing would fail).
    for (std::size_t i = 1; i < captured.size(); ++i) {
        const double own = psnr(captured[i], wanted[i]), before = psnr(captured[i], wanted[i - 1]);
        EXPECT_GT(own - before, 3.0) << steps[i].what << ": " << own << " dB against its reference, " << before << " against "
                                     << steps[i - 1].what << "'s";
    }
}

TEST(Headset, AStudioProjectBringsItsReconstructionsPlacedRelativeToTheScan) {
    const Sample& s = demoSample();
    const Transform truth = document::readTransformFile(s.transform);
    // As the studio saves it after registering: the scan moved a little in the studio's world (its
    // placement), the reconstruction registered onto it (placement = scan placement · truth).
    const Transform scan_placement = Transform::fromQuaternionTranslation(Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY())),
                                                                          Eigen::Vector3d(1, 0, -2));
    const Transform recon_placement = Transform::fromMatrix(scan_placement.matrix() * truth.matrix());
    nlohmann::json project = {{"schema", "mrcompare.project/1"},
                              {"assets",
                               {{{"path", "/moved/away/reconstruction.ply"}, {"relative_path", "sample/reconstruction.ply"},
                                 {"placement", mrc::toJson(recon_placement)}, {"import_options", nlohmann::json::object()}},
                                {{"path", s.scan}, {"placement", mrc::toJson(scan_placement)}}}},
                              {"runs", {{{"id", 1}, {"source", 0}, {"target", 1}}}},
                              {"selected_run", 0}};
    const auto path = kTmp / "room.mrcproj";
    std::ofstream(path) << project.dump(2);
    const xr::Content content = xr::loadProjectContent(path.string());
    ASSERT_TRUE(content.problems.empty()) << content.problems[0];
    ASSERT_EQ(content.reconstructions.size(), 1u);
    ASSERT_EQ(content.scan.size(), 1u);
    EXPECT_TRUE(content.reconstructions[0].model_to_stage.isApprox(truth.matrix(), 1e-9)) << "STAGE is the scan's frame";
    EXPECT_TRUE(content.scan[0].model_to_stage.isApprox(Eigen::Matrix4d::Identity(), 1e-9));
    std::ofstream(kTmp / "broken.mrcproj") << R"({"schema": "mrcompare.project/1", "assets": [)";
    try {
        xr::loadProjectContent((kTmp / "broken.mrcproj").string());
        ADD_FAILURE() << "a truncated project was read";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("broken.mrcproj"), std::string::npos) << e.what();
    }
}

TEST(Headset, AnAnchoredTransformFollowsItsAnchorIntoTheNextSession) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "the headset mode's platform is GLX: it needs an X display";
    const Sample& s = demoSample();
    const Transform truth = document::readTransformFile(s.transform);
    const auto store = kTmp / "anchor-store.json";
    std::filesystem::remove(store);
    auto lastContentFrame = [](const std::filesystem::path& log_path) {
        std::ifstream log(log_path);
        Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
        bool seen = false;
        for (std::string line; std::getline(log, line);) {
            const auto j = nlohmann::json::parse(line);
            if (j["kind"] != "pose") continue;
            const auto& p = j["content_frame"];
            frame.linear() = Eigen::Quaterniond(p["orientation"][3], p["orientation"][0], p["orientation"][1], p["orientation"][2]).toRotationMatrix();
            frame.translation() = Eigen::Vector3d(p["position"][0], p["position"][1], p["position"][2]);
            seen = true;
        }
        EXPECT_TRUE(seen) << "no pose line in " << log_path;
        return frame;
    };
    std::string uuid;
    {  // First session: an anchor made and saved at the scan's origin; the content lands on the truth.
        SimulatorEnvironment env;
        env.eye_size = "64x64";
        env.script_json = R"({"events": [{"frame": 10, "type": "request_exit"}]})";
        env.world = s.scan;
        env.dir = kTmp / "anchor-1";
        env.anchor_store = store;
        env.apply();
        xr::HeadsetOptions options;
        options.content = xr::loadContent({s.reconstruction}, s.transform, s.scan);
        options.log = env.dir / "session.jsonl";
        options.create_anchor = true;
        const auto result = xr::runHeadsetSession(std::move(options));
        ASSERT_TRUE(result.ok) << result.ended;
        ASSERT_EQ(result.created_anchor.size(), 36u) << "a UUID was saved";
        uuid = result.created_anchor;
        const Eigen::Matrix4d placed = lastContentFrame(env.dir / "session.jsonl").matrix() * truth.matrix();
        EXPECT_LT((placed.block<3, 1>(0, 3) - truth.matrix().block<3, 1>(0, 3)).norm(), 0.001);
    }
    // The export anchored to it: the same transform, the anchor's UUID.
    const auto anchored = kTmp / "anchored.registration.json";
    std::ofstream(anchored) << nlohmann::json{{"transform", mrc::toJson(truth)},
                                              {"anchor", {{"kind", "spatial_anchor"}, {"name", "room"}, {"uuid", uuid}, {"up_axis", "+y"}}}}
                                   .dump(2);
    {  // Second session: re-localisation moved the anchor 2 cm and 1°; the reconstruction goes with it.
        SimulatorEnvironment env;
        env.eye_size = "64x64";
        env.script_json = std::string(R"({"events": [{"frame": 0, "type": "move_anchor", "anchor": ")") + uuid +
                          R"(", "translation_m": [0.02, 0, 0], "yaw_deg": 1}, {"frame": 12, "type": "request_exit"}]})";
        env.world = s.scan;
        env.dir = kTmp / "anchor-2";
        env.anchor_store = store;
        env.apply();
        xr::HeadsetOptions options;
        options.content = xr::loadContent({s.reconstruction}, anchored.string(), s.scan);
        EXPECT_EQ(options.content.anchor_uuid, uuid);
        options.log = env.dir / "session.jsonl";
        const auto result = xr::runHeadsetSession(std::move(options));
        ASSERT_TRUE(result.ok) << result.ended;
        EXPECT_TRUE(result.anchored);
        Eigen::Isometry3d moved = Eigen::Isometry3d::Identity();
        moved.linear() = Eigen::AngleAxisd(M_PI / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
        moved.translation() = Eigen::Vector3d(0.02, 0, 0);
        const Eigen::Matrix4d want = moved.matrix() * truth.matrix();
        const Eigen::Matrix4d placed = lastContentFrame(env.dir / "session.jsonl").matrix() * truth.matrix();
        // Every point of the room within 1 mm: compare the corners of the sample room.
        for (const Eigen::Vector4d corner : {Eigen::Vector4d(0, 0, 0, 1), Eigen::Vector4d(4, 2.6, 3, 1), Eigen::Vector4d(4, 0, 0, 1)})
            EXPECT_LT(((placed - want) * corner).norm(), 0.001);
        EXPECT_GT(((placed - truth.matrix()) * Eigen::Vector4d(0, 0, 0, 1)).norm(), 0.015) << "it moved with the anchor";
    }
    {  // An anchor this headset does not have: one line, and the content in STAGE.
        SimulatorEnvironment env;
        env.eye_size = "64x64";
        env.script_json = R"({"events": [{"frame": 8, "type": "request_exit"}]})";
        env.dir = kTmp / "anchor-3";
        env.anchor_store = kTmp / "anchor-3-store.json";
        env.apply();
        xr::HeadsetOptions options;
        options.content = xr::loadContent({s.reconstruction}, anchored.string(), "");
        options.log = env.dir / "session.jsonl";
        testing::internal::CaptureStdout();
        const auto result = xr::runHeadsetSession(std::move(options));
        const std::string out = testing::internal::GetCapturedStdout();
        EXPECT_TRUE(result.ok) << result.ended;
        EXPECT_FALSE(result.anchored);
        EXPECT_NE(out.find("was not found in this headset"), std::string::npos) << out;
    }
}

TEST(Headset, TheHudNamesTheReconstructionAndTheMode) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "the headset mode's platform is GLX: it needs an X display";
    const Sample& s = demoSample();
    SimulatorEnvironment env;
    env.eye_size = "320x352";
    env.world = s.scan;
    env.dir = kTmp / "hud";
    env.script_json = R"({
      "keyframes": [{"frame": 0, "head": {"position": [2.0, 1.6, 2.8]}, "left": {"grip": {"position": [1.8, 1.4, 1.9]}}},
        {"frame": 3, "right": {"buttons": ["a"]}}, {"frame": 4, "right": {"buttons": []}},
        {"frame": 6, "left": {"buttons": ["y"]}}, {"frame": 7, "left": {"buttons": []}}],
      "events": [{"frame": 10, "type": "request_exit"}], "capture": [2, 5, 9]})";
    env.apply();
    xr::HeadsetOptions options;
    options.content = xr::loadContent({s.reconstruction, s.scan}, s.transform, s.scan);
    const auto result = xr::runHeadsetSession(std::move(options));
    ASSERT_TRUE(result.ok) << result.ended;
    // The panel sits 0.8 m ahead, 0.25 m down, 0.5 x 0.104 m: its rows and columns in the left eye.
    const cv::Mat a = cv::imread(env.capture(2, 0).string()), b = cv::imread(env.capture(5, 0).string()),
                  c = cv::imread(env.capture(9, 0).string());
    ASSERT_FALSE(a.empty() || b.empty() || c.empty());
    const double tl = std::tan(54 * M_PI / 180), tr = std::tan(40 * M_PI / 180), tu = std::tan(47 * M_PI / 180), td = std::tan(52.5 * M_PI / 180);
    const double eye_x = -0.0315;  // the left eye sees the panel a little to the right
    auto column = [&](double x) { return static_cast<int>((((x - eye_x) / 0.8) + tl) / (tl + tr) * 320); };
    auto row = [&](double y) { return static_cast<int>((tu - y / 0.8) / (tu + td) * 352); };
    const cv::Rect panel(cv::Point(column(-0.23), row(-0.205)), cv::Point(column(0.23), row(-0.295)));
    cv::imwrite((env.dir / "panel.png").string(), a(panel));
    // A dark panel with light text: dark on the whole, with bright strokes.
    cv::Mat grey;
    cv::cvtColor(a(panel), grey, cv::COLOR_BGR2GRAY);
    cv::Scalar mean, deviation;
    cv::meanStdDev(grey, mean, deviation);
    EXPECT_LT(mean[0], 110.0) << "the panel's dark background";
    double brightest = 0;
    cv::minMaxLoc(grey, nullptr, &brightest);
    EXPECT_GT(brightest, 150.0) << "light text on it";
    auto differing = [&](const cv::Mat& x, const cv::Mat& y) {
        int n = 0;
        for (int r = panel.y; r < panel.y + panel.height; ++r)
            for (int q = panel.x; q < panel.x + panel.width; ++q) n += cv::norm(x.at<cv::Vec3b>(r, q), y.at<cv::Vec3b>(r, q), cv::NORM_INF) > 60;
        return n;
    };
    EXPECT_GT(differing(a, b), 20) << "the next reconstruction's name";
    EXPECT_GT(differing(b, c), 20) << "the next mode";
}

TEST(Headset, WithoutItsStudioTheSessionGoesOn) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "the headset mode's platform is GLX: it needs an X display";
    const Sample& s = demoSample();
    SimulatorEnvironment env;
    env.eye_size = "64x64";
    env.script_json = R"({"events": [{"frame": 10, "type": "request_exit"}]})";
    env.dir = kTmp / "no-studio";
    env.apply();
    xr::HeadsetOptions options;
    options.content = xr::loadContent({s.reconstruction}, s.transform, "");
    options.log = env.dir / "session.jsonl";
    options.studio_socket = (env.dir / "no-such-studio.socket").string();
    const auto result = xr::runHeadsetSession(std::move(options));
    EXPECT_TRUE(result.ok) << result.ended;
    EXPECT_EQ(result.frames, 11u);
    std::ifstream log(env.dir / "session.jsonl");
    const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("cannot reach the studio"), std::string::npos) << text.substr(0, 2000);
}

TEST(Headset, ReCentreHereMovesTheScansOriginToTheFeet) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "the headset mode's platform is GLX: it needs an X display";
    const Sample& s = demoSample();
    SimulatorEnvironment env;
    env.eye_size = "64x64";
    env.script_json = R"({
      "keyframes": [{"frame": 0, "head": {"position": [1.0, 1.6, 1.0], "yaw_deg": 90}},
                    {"frame": 5, "right": {"buttons": ["thumbstick"]}}, {"frame": 6, "right": {"buttons": []}}],
      "events": [{"frame": 9, "type": "request_exit"}]})";
    env.dir = kTmp / "recenter";
    env.apply();
    xr::HeadsetOptions options;
    options.content = xr::loadContent({s.reconstruction}, s.transform, "");
    options.log = env.dir / "session.jsonl";
    const auto result = xr::runHeadsetSession(std::move(options));
    ASSERT_TRUE(result.ok) << result.ended;
    std::ifstream log(env.dir / "session.jsonl");
    nlohmann::json recenter;
    for (std::string line; std::getline(log, line);) {
        const auto j = nlohmann::json::parse(line);
        if (j["kind"] == "recenter") recenter = j;
    }
    ASSERT_FALSE(recenter.is_null()) << "the right thumbstick click re-centres";
    const auto& p = recenter["content_frame"];
    EXPECT_NEAR(p["position"][0].get<double>(), 1.0, 1e-4);
    EXPECT_NEAR(p["position"][1].get<double>(), 0.0, 1e-9) << "on the floor";
    EXPECT_NEAR(p["position"][2].get<double>(), 1.0, 1e-4);
    EXPECT_NEAR(std::abs(p["orientation"][1].get<double>()), std::sin(M_PI / 4), 1e-4) << "turned to the heading (90 deg)";
}

TEST(Headset, AnOnTheFlyScanRegistersTheReconstruction) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "the headset mode's platform is GLX: it needs an X display";
    const Sample& s = demoSample();
    const Transform truth = document::readTransformFile(s.transform);
    SimulatorEnvironment env;
    env.eye_size = "64x64";
    env.world = s.scan;  // the simulated depth sensor sees the sample's room
    env.dir = kTmp / "scan";
    // A walk through the sample room with the right trigger held from frame 2 to 80: look left to
    // right, turn round, step forward.
    env.script_json = R"({
      "keyframes": [{"frame": 0, "head": {"position": [2.0, 1.5, 2.6], "yaw_deg": -50}},
                    {"frame": 2, "right": {"trigger": 1.0}},
                    {"frame": 40, "head": {"position": [2.0, 1.5, 2.6], "yaw_deg": 50}},
                    {"frame": 60, "head": {"position": [2.0, 1.5, 2.6], "yaw_deg": 170, "pitch_deg": -20}},
                    {"frame": 80, "head": {"position": [2.0, 1.5, 1.0], "yaw_deg": 260, "pitch_deg": -10}, "right": {"trigger": 1.0}},
                    {"frame": 81, "right": {"trigger": 0.0}}],
      "events": [{"frame": 20000, "type": "request_exit"}]})";
    env.apply();
    xr::HeadsetOptions options;
    options.content = xr::loadContent({s.reconstruction}, "", "");  // not registered yet: the scan will do it
    options.log = env.dir / "session.jsonl";
    options.scan_folder = env.dir / "scans";
    options.hud = false;
    // Ends the session once the scan's registration is reported (the loop never waits for it).
    std::atomic<bool> watching{true};
    std::thread watcher([&] {
        while (watching) {
            std::ifstream log(env.dir / "session.jsonl");
            const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
            if (text.find("\"state\":\"done\"") != std::string::npos) {
                xr::requestHeadsetStop();
                return;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
    });
    const auto result = xr::runHeadsetSession(std::move(options));
    watching = false;
    watcher.join();
    ASSERT_TRUE(result.ok) << result.ended;
    std::ifstream log(env.dir / "session.jsonl");
    nlohmann::json done;
    for (std::string line; std::getline(log, line);) {
        const auto j = nlohmann::json::parse(line);
        if (j["kind"] == "scan" && j["state"] == "done") done = j;
    }
    ASSERT_FALSE(done.is_null()) << "the scan was registered";
    ASSERT_EQ(done.value("verdict", ""), "valid") << done.dump();
    EXPECT_GT(done["points"].get<int>(), 10000);
    EXPECT_TRUE(std::filesystem::exists(done["file"].get<std::string>()));
    // The Quest scan format too, reading back to the same points.
    const auto quest = io::load(done["quest_file"].get<std::string>());
    ASSERT_TRUE(std::holds_alternative<PointCloud>(quest.data));
    EXPECT_EQ(std::get<PointCloud>(quest.data).size(), done["points"].get<std::size_t>());
    const Transform got = transformFromJson(done["transform"]);
    const Eigen::Matrix3d dr = got.rotation().toRotationMatrix() * truth.rotation().toRotationMatrix().transpose();
    const double angle_deg = Eigen::AngleAxisd(dr).angle() * 180.0 / M_PI;
    const double offset_m = (got.apply(Eigen::Vector3d(2, 1.3, 1.5)) - truth.apply(Eigen::Vector3d(2, 1.3, 1.5))).norm();
    std::printf("on-the-fly scan: %d points, %.2f cm and %.3f deg from the truth at the room's centre\n", done["points"].get<int>(),
                100 * offset_m, angle_deg);
    EXPECT_LT(offset_m, 0.02);
    EXPECT_LT(angle_deg, 1.0);
}

namespace {

class ViewpointProfiles : public ::testing::TestWithParam<std::string> {};

}  // namespace

// The right grip records an evaluation viewpoint and opens a window of passthrough alone: the
// headset's screenshot taken in it (the simulator's, named by the time as a Quest names it) shows
// the room as the recorded eye sees it, with no reconstruction and no HUD, and is matched to its
// viewpoint by its time. Under the Khronos
// validation layer where it can watch (wivrn: its 1.0.20 checks refuse the FB passthrough layer).
TEST_P(ViewpointProfiles, AViewpointsScreenshotShowsTheRecordedViewOfTheRoomAlone) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "the headset mode's platform is GLX: it needs an X display";
    const bool validation = GetParam() == "wivrn";
    if (validation && !std::filesystem::exists("/usr/share/openxr/1/api_layers/explicit.d/XrApiLayer_core_validation.x86_64-linux-gnu.json"))
        GTEST_SKIP() << "the Khronos core validation layer is not installed (Debian package openxr-layer-corevalidation)";
    const Sample& s = demoSample();
    SimulatorEnvironment env;
    env.profile = GetParam();
    env.eye_size = "64x72";
    env.world = s.scan;
    env.dir = kTmp / ("viewpoint-" + GetParam());
    env.validation_layer = validation;
    // Unpaced: the simulator's display time goes 1/72 s a frame whatever the machine's speed, so
    // the 1 s window of the viewpoint taken at frame 10 ends at frame 82, and the screenshot at
    // frame 40 lies inside it (on the wall clock too, which its name is read by).
    env.script_json = R"({
      "keyframes": [{"frame": 0, "head": {"position": [2.0, 1.6, 2.8], "yaw_deg": 10, "pitch_deg": -5}, "left": {"grip": {"position": [1.8, 1.4, 1.9]}}},
                    {"frame": 9, "right": {"squeeze": 0.0}}, {"frame": 10, "right": {"squeeze": 1.0}}, {"frame": 11, "right": {"squeeze": 0.0}}],
      "events": [{"frame": 108, "type": "request_exit"}],
      "capture": [5, 40, 100], "screenshots": [40]})";
    env.apply();
    xr::HeadsetOptions options;
    options.content = xr::loadContent({s.reconstruction}, s.transform, s.scan);
    options.log = env.dir / "session.jsonl";
    options.viewpoints_file = env.dir / "viewpoints.json";
    options.viewpoint_hold_s = 1.0;
    options.hud = true;  // shown outside the windows; the screenshot must not have it
    testing::internal::CaptureStdout();
    testing::internal::CaptureStderr();
    const auto result = xr::runHeadsetSession(std::move(options));
    const std::string out = testing::internal::GetCapturedStdout() + testing::internal::GetCapturedStderr();
    ASSERT_TRUE(result.ok) << result.ended << "\n" << out;
    EXPECT_NE(out.find("viewpoint-001: passthrough alone for 1.0 s"), std::string::npos) << out;

    std::vector<nlohmann::json> recorded;
    std::ifstream log(env.dir / "session.jsonl");
    for (std::string line; std::getline(log, line);) {
        const auto j = nlohmann::json::parse(line);
        if (j["kind"] == "viewpoint" && j["state"] == "recorded") recorded.push_back(j);
    }
    ASSERT_EQ(recorded.size(), 1u) << out;
    EXPECT_TRUE(recorded[0]["steady"].get<bool>()) << recorded[0].dump();

    const eval::HeadsetViewpointFile file = eval::readHeadsetViewpoints(env.dir / "viewpoints.json");
    ASSERT_EQ(file.viewpoints.size(), 1u);
    const eval::HeadsetViewpoint& v = file.viewpoints[0];
    EXPECT_EQ(v.name, "viewpoint-001");
    EXPECT_EQ(v.eyes[0].width, 64);
    EXPECT_EQ(v.eyes[0].height, 72);
    EXPECT_GT(v.end_unix_s, v.start_unix_s);
    EXPECT_NEAR((v.eyes[1].eye_to_scan.translation() - v.eyes[0].eye_to_scan.translation()).norm(), 0.063, 1e-3) << "the IPD";

    // The simulator's screenshot, copied off the "headset" into a folder of its own.
    std::vector<std::filesystem::path> shots;
    for (const auto& entry : std::filesystem::directory_iterator(env.dir / "captures"))
        if (entry.path().filename().string().rfind("com.mrcompare.simulator-", 0) == 0) shots.push_back(entry.path());
    ASSERT_EQ(shots.size(), 1u);
    std::filesystem::create_directories(env.dir / "shots");
    std::filesystem::copy_file(shots[0], env.dir / "shots" / shots[0].filename());
    const eval::ScreenshotViewpoints paired = eval::screenshotViewpoints(file, env.dir / "shots");
    ASSERT_EQ(paired.viewpoint_names, std::vector<std::string>{"viewpoint-001"});
    EXPECT_TRUE(paired.match.unmatched.empty());

    // The room alone from the recorded eye, as eval render draws it, against the screenshot, and
    // against the frames before and after the window (the reconstruction and the HUD shown).
    render::HeadlessGlContext gl;
    const auto world = io::loadIntoWorld(s.scan);
    render::Renderer renderer;
    std::visit([&](const auto& d) { renderer.upload(d); }, world.data);
    const render::RenderImage room = renderer.renderToImage(eval::viewOf(paired.viewpoints[0]), Eigen::Vector3f(0.18f, 0.18f, 0.2f));
    cv::Mat want(room.height, room.width, CV_8UC3);
    for (int y = 0; y < room.height; ++y)
        for (int x = 0; x < room.width; ++x) {
            const std::uint8_t* p = room.pixel(x, y);
            want.at<cv::Vec3b>(y, x) = cv::Vec3b(p[2], p[1], p[0]);
        }
    const cv::Mat screenshot = cv::imread((env.dir / "shots" / shots[0].filename()).string(), cv::IMREAD_COLOR);
    ASSERT_EQ(screenshot.cols, 64);
    const double in_window = psnr(screenshot, want);
    const double before = psnr(cv::imread(env.capture(5, 0).string(), cv::IMREAD_COLOR), want);
    const double after = psnr(cv::imread(env.capture(100, 0).string(), cv::IMREAD_COLOR), want);
    std::printf("%s: the screenshot against the room alone from viewpoint-001: %.1f dB; the frames before and after its window: "
                "%.1f and %.1f dB\n",
                GetParam().c_str(), in_window, before, after);
    EXPECT_GE(in_window, 35.0);
    EXPECT_LT(before, in_window - 6.0) << "before the window the reconstruction and the HUD are shown";
    EXPECT_LT(after, in_window - 6.0) << "after it they come back";
    if (validation) {
        EXPECT_NE(out.find("Core Validation output type: text"), std::string::npos) << "the layer watched";
        if (std::filesystem::exists(env.validationLog())) {  // written only when the layer has something to say
            std::ifstream in(env.validationLog());
            const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            EXPECT_EQ(text.find("VALID_ERROR"), std::string::npos) << text.substr(0, 4000);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Profiles, ViewpointProfiles, ::testing::Values("quest-link", "wivrn"), [](const auto& info) {
    std::string name = info.param;
    name.erase(std::remove(name.begin(), name.end(), '-'), name.end());
    return name;
});

// The viewpoint recorder alone, with views it is handed: the eyes go into the scan's frame (the
// content frame taken out), the window lasts its display time, a move during it is recorded as
// unsteady, the file keeps earlier viewpoints and their numbering, and a file that is no viewpoint
// file is left alone.
TEST(ViewpointCapture, RecordsTheEyesInTheScansFrameAndAMoveDuringTheWindow) {
    const std::filesystem::path dir = kTmp / "viewpoint-capture";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    auto views = [](double x) {
        std::array<XrView, 2> v{{{XR_TYPE_VIEW}, {XR_TYPE_VIEW}}};
        for (int eye : {0, 1}) {
            v[eye].pose.orientation = {0.f, 0.f, 0.f, 1.f};
            v[eye].pose.position = {static_cast<float>(x + 0.063 * eye), 1.6f, 2.0f};
            v[eye].fov = {-0.9f, 0.8f, 0.75f, -0.85f};  // XrFovf: left, right, up, down
        }
        return v;
    };
    Eigen::Isometry3d content = Eigen::Isometry3d::Identity();  // the scan's frame 1 m along x in STAGE
    content.translation() = Eigen::Vector3d(1.0, 0.0, 0.0);
    const std::filesystem::path file = dir / "viewpoints.json";
    {
        xr::ViewpointCapture capture(file, 1.0);
        ASSERT_TRUE(capture.unusable().empty());
        EXPECT_EQ(capture.begin(views(0.0), content, 1'000'000'000, 64, 72, "room.ply"), "viewpoint-001");
        EXPECT_TRUE(capture.holding());
        EXPECT_FALSE(capture.update(views(0.0), 1'500'000'000).has_value());
        EXPECT_FALSE(capture.update(views(0.004), 1'900'000'000).has_value());
        const auto steady = capture.update(views(0.004), 2'000'000'000);  // 1 s of display time
        ASSERT_TRUE(steady.has_value());
        EXPECT_TRUE(eval::isSteady(*steady));
        EXPECT_NEAR(steady->moved_m, 0.004, 1e-6);
        EXPECT_NEAR(steady->eyes[0].eye_to_scan.translation().x(), -1.0, 1e-6) << "in the scan's frame, not STAGE";
        EXPECT_EQ(capture.begin(views(0.0), content, 3'000'000'000, 64, 72, "room.ply"), "viewpoint-002");
        const auto moved = capture.update(views(0.03), 4'000'000'000);
        ASSERT_TRUE(moved.has_value());
        EXPECT_FALSE(eval::isSteady(*moved));
    }  // waits for the last write
    {
        xr::ViewpointCapture again(file, 1.0);  // a later session adds to the file
        EXPECT_EQ(again.begin(views(0.0), Eigen::Isometry3d::Identity(), 1, 64, 72, ""), "viewpoint-003");
        ASSERT_TRUE(again.update(views(0.0), 1'000'000'001).has_value());
    }
    const eval::HeadsetViewpointFile written = eval::readHeadsetViewpoints(file);
    ASSERT_EQ(written.viewpoints.size(), 3u);
    EXPECT_EQ(written.viewpoints[1].name, "viewpoint-002");
    EXPECT_NEAR(written.viewpoints[1].moved_m, 0.03, 1e-6);
    EXPECT_NEAR(written.viewpoints[0].eyes[0].fov_left_rad, -0.9, 1e-6);
    EXPECT_EQ(written.viewpoints[0].eyes[0].width, 64);

    const std::filesystem::path other = dir / "notes.json";
    std::ofstream(other) << "{\"my\": \"notes\"}";
    const xr::ViewpointCapture refused(other, 1.0);
    EXPECT_NE(refused.unusable().find("notes.json"), std::string::npos) << refused.unusable();
    std::ifstream kept(other);
    EXPECT_EQ(std::string((std::istreambuf_iterator<char>(kept)), std::istreambuf_iterator<char>()), "{\"my\": \"notes\"}");
}
