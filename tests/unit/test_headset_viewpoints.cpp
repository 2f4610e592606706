// Viewpoints captured in the headset (core/include/mrc/eval/headset_viewpoints.h): the file reads
// back as written and bad ones name the field; an eye becomes the pinhole camera that projects as
// OpenXR does; screenshots are timed by their names (or file dates) and go to the viewpoint whose
// window they fall in; eval viewpoints and eval render --viewpoints --screenshots on the CLI.
#include "test_helpers.h"

#include "mrc/cli/cli.h"
#include "mrc/eval/headset_viewpoints.h"
#include "mrc/eval/marker_error.h"
#include "mrc/eval/markers.h"
#include "mrc/render/gl_context.h"
#include "mrc/util/error.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/aruco.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <tuple>
#include <sstream>

namespace mrc::eval {
namespace {

namespace fs = std::filesystem;

// An eye whose pinhole is fx, fy, cx, cy at width x height (OpenCV's pixel centres).
HeadsetEye eyeWithIntrinsics(double fx, double fy, double cx, double cy, int width, int height) {
    HeadsetEye e;
    e.width = width;
    e.height = height;
    e.fov_left_rad = std::atan((-0.5 - cx) / fx);
    e.fov_right_rad = std::atan((width - 0.5 - cx) / fx);
    e.fov_up_rad = std::atan((cy + 0.5) / fy);
    e.fov_down_rad = -std::atan((height - 0.5 - cy) / fy);
    return e;
}

HeadsetViewpoint viewpointAt(const std::string& name, double start_s, double end_s) {
    HeadsetViewpoint v;
    v.name = name;
    v.eyes[0] = v.eyes[1] = eyeWithIntrinsics(600, 610, 322.5, 236.25, 640, 480);
    v.eyes[1].eye_to_scan.translation() = Eigen::Vector3d(0.063, 0, 0);
    v.start_unix_s = start_s;
    v.end_unix_s = end_s;
    return v;
}

// A screenshot's name as a Meta Quest writes it: the local time of `unix_s`.
std::string questName(double unix_s, const std::string& suffix = "") {
    const auto t = static_cast<std::time_t>(unix_s);
    std::tm tm{};
    localtime_r(&t, &tm);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &tm);
    return std::string("com.oculus.vrshell-") + stamp + suffix + ".jpg";
}

void writeImage(const fs::path& path, int width, int height) {
    ASSERT_TRUE(cv::imwrite(path.string(), cv::Mat(height, width, CV_8UC3, cv::Scalar(90, 120, 150))));
}

}  // namespace

TEST(HeadsetViewpoints, AFileReadsBackAsWritten) {
    const fs::path dir = test::tempDir("headset_viewpoints_io");
    HeadsetViewpointFile file;
    file.viewpoints.push_back(viewpointAt("viewpoint-001", 1798000000.25, 1798000003.5));
    HeadsetViewpoint second = viewpointAt("viewpoint-002", 1798000010, 1798000013);
    second.eyes[0].eye_to_scan.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, 1, 0.1).normalized()).toRotationMatrix();
    second.eyes[0].eye_to_scan.translation() = Eigen::Vector3d(1.5, 1.62, -0.75);
    second.moved_m = 0.004;
    second.turned_deg = 0.3;
    second.display_time_ns = 123456789012345;
    second.reconstruction = "/data/room.ply";
    file.viewpoints.push_back(second);
    writeHeadsetViewpoints(dir / "viewpoints.json", file);
    const HeadsetViewpointFile back = readHeadsetViewpoints(dir / "viewpoints.json");
    ASSERT_EQ(back.viewpoints.size(), 2u);
    const HeadsetViewpoint& b = back.viewpoints[1];
    EXPECT_EQ(b.name, "viewpoint-002");
    EXPECT_TRUE(b.eyes[0].eye_to_scan.isApprox(second.eyes[0].eye_to_scan, 1e-12));
    EXPECT_DOUBLE_EQ(b.eyes[1].fov_left_rad, second.eyes[1].fov_left_rad);
    EXPECT_EQ(b.eyes[0].width, 640);
    EXPECT_EQ(b.display_time_ns, 123456789012345);
    EXPECT_DOUBLE_EQ(b.moved_m, 0.004);
    EXPECT_EQ(b.reconstruction, "/data/room.ply");
    EXPECT_DOUBLE_EQ(back.viewpoints[0].start_unix_s, 1798000000.25);
    EXPECT_TRUE(isSteady(b));
    // The file names the screenshot by the time stamp a Quest puts in its name.
    const nlohmann::json j = nlohmann::json::parse(std::ifstream(dir / "viewpoints.json"));
    const std::string quest = questName(1798000000.25);
    EXPECT_EQ(j["viewpoints"][0]["screenshot_named"][0], quest.substr(quest.find('-') + 1, 15));
    second.moved_m = 0.02;
    EXPECT_FALSE(isSteady(second));
}

TEST(HeadsetViewpoints, ABadFileNamesTheField) {
    const fs::path dir = test::tempDir("headset_viewpoints_bad");
    HeadsetViewpointFile file;
    file.viewpoints.push_back(viewpointAt("viewpoint-001", 100, 103));
    writeHeadsetViewpoints(dir / "good.json", file);
    const nlohmann::json good = nlohmann::json::parse(std::ifstream(dir / "good.json"));
    struct Case {
        const char* what;
        std::function<void(nlohmann::json&)> spoil;
        const char* says;
    };
    const std::vector<Case> cases = {
        {"another format", [](nlohmann::json& j) { j["format"] = "colmap"; }, "not a headset viewpoint file"},
        {"a field of view of 95 degrees", [](nlohmann::json& j) { j["viewpoints"][0]["eyes"][0]["fov_rad"]["left"] = -1.66; },
         "viewpoints[0].eyes[0].fov_rad"},
        {"left and right swapped",
         [](nlohmann::json& j) {
             auto& f = j["viewpoints"][0]["eyes"][1]["fov_rad"];
             std::swap(f["left"], f["right"]);
         },
         "viewpoints[0].eyes[1].fov_rad"},
        {"no size", [](nlohmann::json& j) { j["viewpoints"][0]["eyes"][0]["size"] = {0, 480}; }, "viewpoints[0].eyes[0].size"},
        {"one eye", [](nlohmann::json& j) { j["viewpoints"][0]["eyes"].erase(1); }, "viewpoints[0].eyes"},
        {"a NaN position", [](nlohmann::json& j) { j["viewpoints"][0]["eyes"][0]["position"][1] = "nan"; },
         "viewpoints[0].eyes[0].position[1]"},
        {"no unit quaternion", [](nlohmann::json& j) { j["viewpoints"][0]["eyes"][0]["orientation"] = {0, 0, 0, 2}; },
         "viewpoints[0].eyes[0].orientation"},
        {"a window that ends first", [](nlohmann::json& j) { j["viewpoints"][0]["end_unix_s"] = 99; }, "viewpoints[0].end_unix_s"},
        {"a name that is a path", [](nlohmann::json& j) { j["viewpoints"][0]["name"] = "../x"; }, "viewpoints[0].name"},
        {"a name twice", [](nlohmann::json& j) { j["viewpoints"].push_back(j["viewpoints"][0]); }, "used twice"},
    };
    for (const Case& c : cases) {
        nlohmann::json j = good;
        c.spoil(j);
        const fs::path path = dir / "bad.json";
        test::writeText(path.string(), j.dump());
        try {
            readHeadsetViewpoints(path);
            ADD_FAILURE() << c.what << " was read";
        } catch (const FileError& e) {
            EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << c.what << ": " << e.what();
            EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
        }
    }
    test::writeText((dir / "truncated.json").string(), "{\"format\": \"mrcompare-headset-vie");
    EXPECT_THROW(readHeadsetViewpoints(dir / "truncated.json"), FileError);
    EXPECT_THROW(readHeadsetViewpoints(dir / "missing.json"), FileError);
}

TEST(HeadsetViewpoints, AnEyeProjectsAsOpenXRDrawsIt) {
    // An asymmetric eye, turned and moved: a point's pixel by OpenXR's projection (tangents across
    // the field of view, edges half a pixel outside the outer pixel centres) and by the pinhole.
    HeadsetViewpoint v;
    v.name = "viewpoint-001";
    HeadsetEye& e = v.eyes[0];
    e.width = 2064;
    e.height = 2208;
    e.fov_left_rad = -0.9;
    e.fov_right_rad = 0.7;
    e.fov_down_rad = -0.85;
    e.fov_up_rad = 0.75;
    e.eye_to_scan.linear() = (Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitX())).toRotationMatrix();
    e.eye_to_scan.translation() = Eigen::Vector3d(1.2, 1.6, 0.4);
    v.eyes[1] = e;
    for (const int scale : {1, 2}) {
        const Viewpoint pinhole = viewpointOf(v, 0, "shot", e.width / scale, e.height / scale);
        for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.3, 1.9, -2.0), Eigen::Vector3d(-0.4, 0.8, -1.2), Eigen::Vector3d(1.0, 1.2, -3.0)}) {
            const Eigen::Vector3d q = e.eye_to_scan.inverse() * p;  // OpenXR's eye: looking along −z
            ASSERT_LT(q.z(), 0);
            const double tx = q.x() / -q.z(), ty = q.y() / -q.z();
            const double w = pinhole.width, h = pinhole.height;
            const double u = (tx - std::tan(e.fov_left_rad)) / (std::tan(e.fov_right_rad) - std::tan(e.fov_left_rad)) * w - 0.5;
            const double v_px = (std::tan(e.fov_up_rad) - ty) / (std::tan(e.fov_up_rad) - std::tan(e.fov_down_rad)) * h - 0.5;
            const Eigen::Vector3d c = pinhole.world_to_camera * p;  // OpenCV's camera: z forward, y down
            ASSERT_GT(c.z(), 0);
            EXPECT_NEAR(pinhole.fx * c.x() / c.z() + pinhole.cx, u, 1e-9);
            EXPECT_NEAR(pinhole.fy * c.y() / c.z() + pinhole.cy, v_px, 1e-9);
        }
    }
    // A screenshot of another aspect ratio is a crop: refused, saying both sizes.
    try {
        viewpointOf(v, 0, "wide", 1920, 1080);
        ADD_FAILURE() << "a 16:9 screenshot of a 2064x2208 eye was taken as the eye";
    } catch (const ParameterError& error) {
        EXPECT_NE(std::string(error.what()).find("1920x1080"), std::string::npos) << error.what();
        EXPECT_NE(std::string(error.what()).find("2064x2208"), std::string::npos) << error.what();
    }
}

TEST(HeadsetViewpoints, AScreenshotIsTimedByItsNameElseByItsFileDate) {
    const fs::path dir = test::tempDir("headset_viewpoints_times");
    const double t = 1798030212;  // a whole second
    const auto named = screenshotTime(dir / questName(t));
    EXPECT_TRUE(named.from_name);
    EXPECT_DOUBLE_EQ(named.start_unix_s, t);
    EXPECT_DOUBLE_EQ(named.end_unix_s, t + 1);
    // Android's underscore form names the same second.
    const std::string quest = questName(t);
    const std::string stamp = quest.substr(quest.find('-') + 1, 15);
    const auto android = screenshotTime(dir / ("Screenshot_" + stamp.substr(0, 8) + "_" + stamp.substr(9) + ".png"));
    EXPECT_TRUE(android.from_name);
    EXPECT_DOUBLE_EQ(android.start_unix_s, t);
    // No time in the name: the file's modification time.
    writeImage(dir / "IMG_0042.png", 8, 8);
    const auto set = std::chrono::file_clock::from_sys(std::chrono::system_clock::time_point(std::chrono::seconds(1798030300)));
    fs::last_write_time(dir / "IMG_0042.png", set);
    const auto dated = screenshotTime(dir / "IMG_0042.png");
    EXPECT_FALSE(dated.from_name);
    EXPECT_NEAR(dated.start_unix_s, 1798030300, 1e-6);
    EXPECT_THROW(screenshotTime(dir / "gone.png"), FileError);
}

TEST(HeadsetViewpoints, EachScreenshotGoesToTheViewpointItWasTakenIn) {
    const double t0 = 1798030200;
    std::vector<HeadsetViewpoint> viewpoints = {viewpointAt("viewpoint-001", t0 + 0.4, t0 + 3.4),
                                                viewpointAt("viewpoint-002", t0 + 10.2, t0 + 13.2),
                                                viewpointAt("viewpoint-003", t0 + 20.7, t0 + 23.7)};
    viewpoints[1].moved_m = 0.03;  // unsteady
    const fs::path a = questName(t0 + 2), extra = questName(t0 + 3, "-2"), b = questName(t0 + 11), stray = questName(t0 + 40);
    const ScreenshotMatch match = matchScreenshots(viewpoints, {stray, b, extra, a});
    ASSERT_EQ(match.screenshot_of.size(), 3u);
    EXPECT_EQ(match.screenshot_of[0], a) << "the one nearest the window's middle";
    EXPECT_EQ(match.screenshot_of[1], b);
    EXPECT_FALSE(match.screenshot_of[2].has_value());
    ASSERT_EQ(match.unmatched.size(), 1u);
    EXPECT_EQ(match.unmatched[0], stray);
    std::string notes;
    for (const auto& n : match.notes) notes += n + "\n";
    EXPECT_NE(notes.find(extra.string() + " was also taken in viewpoint-001"), std::string::npos) << notes;
    EXPECT_NE(notes.find("viewpoint-002 moved 3.0 cm"), std::string::npos) << notes;
    // A headset clock 30 s behind the computer's: the offset brings its names into the windows.
    const ScreenshotMatch late = matchScreenshots(viewpoints, {questName(t0 + 2 - 30)}, 1.0, 30.0);
    EXPECT_TRUE(late.screenshot_of[0].has_value());
    EXPECT_FALSE(matchScreenshots(viewpoints, {questName(t0 + 2 - 30)}).screenshot_of[0].has_value());
    // A second outside the window: within the default second's tolerance, not with none.
    EXPECT_TRUE(matchScreenshots(viewpoints, {questName(t0 + 4.5)}).screenshot_of[0].has_value());
    EXPECT_FALSE(matchScreenshots(viewpoints, {questName(t0 + 4.5)}, 0.0).screenshot_of[0].has_value());
    EXPECT_THROW(matchScreenshots(viewpoints, {}, -1.0), ParameterError);
}

TEST(HeadsetViewpoints, EvalViewpointsPairsTheScreenshotsAndWritesTheirCamera) {
    const fs::path dir = test::tempDir("headset_viewpoints_cli");
    const double t0 = 1798030200;
    HeadsetViewpointFile file;
    file.viewpoints = {viewpointAt("viewpoint-001", t0 + 0.4, t0 + 3.4), viewpointAt("viewpoint-002", t0 + 10.2, t0 + 13.2)};
    writeHeadsetViewpoints(dir / "viewpoints.json", file);
    fs::create_directories(dir / "shots");
    writeImage(dir / "shots" / questName(t0 + 1), 1280, 960);  // the eye's image at twice its size
    writeImage(dir / "shots" / questName(t0 + 60), 1280, 960);  // in no window
    std::ostringstream out, err;
    const std::string file_arg = (dir / "viewpoints.json").string(), shots = (dir / "shots").string(),
                      camera = (dir / "camera.yml").string();
    const char* argv[] = {"mrcompare", "eval", "viewpoints", file_arg.c_str(), "--screenshots", shots.c_str(), "--camera-out", camera.c_str()};
    EXPECT_EQ(cli::run(8, argv, out, err), 1) << "a viewpoint without its screenshot fails the check";
    EXPECT_NE(out.str().find("2 viewpoints captured"), std::string::npos) << out.str();
    EXPECT_NE(out.str().find("<- " + questName(t0 + 1) + " (1280x960)"), std::string::npos) << out.str();
    EXPECT_NE(out.str().find("no screenshot in its window"), std::string::npos) << out.str();
    EXPECT_NE(out.str().find("Taken in no viewpoint's window: " + questName(t0 + 60)), std::string::npos) << out.str();
    // The camera is the screenshot's: the eye's pinhole at twice the size.
    const CameraIntrinsics k = readOpenCvCamera(camera);
    EXPECT_NEAR(k.matrix(0, 0), 1200, 1e-6);
    EXPECT_NEAR(k.matrix(1, 1), 1220, 1e-6);
    EXPECT_NEAR(k.matrix(0, 2), (322.5 + 0.5) * 2 - 0.5, 1e-6);
    EXPECT_NEAR(k.matrix(1, 2), (236.25 + 0.5) * 2 - 0.5, 1e-6);
    // Without screenshots: the list alone, exit 0; --camera-out then needs them.
    std::ostringstream out2, err2;
    const char* list[] = {"mrcompare", "eval", "viewpoints", file_arg.c_str(), "--json"};
    ASSERT_EQ(cli::run(5, list, out2, err2), 0) << err2.str();
    const auto j = nlohmann::json::parse(out2.str());
    ASSERT_EQ(j["viewpoints"].size(), 2u);
    EXPECT_EQ(j["viewpoints"][1]["name"], "viewpoint-002");
    EXPECT_EQ(j["viewpoints"][0]["eye_size"], nlohmann::json({640, 480}));
    std::ostringstream out3, err3;
    const char* no_shots[] = {"mrcompare", "eval", "viewpoints", file_arg.c_str(), "--camera-out", camera.c_str()};
    EXPECT_NE(cli::run(6, no_shots, out3, err3), 0);
    EXPECT_NE(err3.str().find("--camera-out needs --screenshots"), std::string::npos) << err3.str();
    // A screenshot of another aspect ratio: one clear line.
    writeImage(dir / "shots" / questName(t0 + 11), 1920, 1080);
    std::ostringstream out4, err4;
    const char* wide[] = {"mrcompare", "eval", "viewpoints", file_arg.c_str(), "--screenshots", shots.c_str()};
    EXPECT_NE(cli::run(6, wide, out4, err4), 0);
    EXPECT_NE(err4.str().find("another aspect ratio"), std::string::npos) << err4.str();
}

TEST(HeadsetViewpoints, EvalRenderDrawsEachScreenshotsViewAtItsSize) {
    try {
        render::HeadlessGlContext probe;
    } catch (const Error& e) {
        GTEST_SKIP() << "no headless OpenGL here: " << e.what();
    }
    const fs::path dir = test::tempDir("headset_viewpoints_render");
    // The marker quad of EvalRender's test: 0.3 m, 1.5 m in front of the origin, facing +z.
    cv::Mat marker, canvas(360, 360, CV_8UC1, cv::Scalar(255));
    cv::aruco::drawMarker(cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50), 5, 240, marker, 1);
    marker.copyTo(canvas(cv::Rect(60, 60, 240, 240)));
    cv::imwrite((dir / "marker.png").string(), canvas);
    test::writeText((dir / "quad.mtl").string(), "newmtl m\nKd 1 1 1\nmap_Kd marker.png\n");
    test::writeText((dir / "quad.obj").string(),
                    "mtllib quad.mtl\nv -0.15 -0.15 -1.5\nv 0.15 -0.15 -1.5\nv 0.15 0.15 -1.5\nv -0.15 0.15 -1.5\n"
                    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl m\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n");
    // Two viewpoints: the eye at the origin looking along −z (OpenXR's identity), and one moved and
    // turned 10° to the left.
    const double t0 = 1798030200;
    HeadsetViewpointFile file;
    file.viewpoints = {viewpointAt("viewpoint-001", t0 + 0.4, t0 + 3.4), viewpointAt("viewpoint-002", t0 + 10.2, t0 + 13.2)};
    file.viewpoints[1].eyes[0].eye_to_scan.linear() = Eigen::AngleAxisd(10 * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
    file.viewpoints[1].eyes[0].eye_to_scan.translation() = Eigen::Vector3d(-0.05, 0.02, -0.1);
    writeHeadsetViewpoints(dir / "viewpoints.json", file);
    fs::create_directories(dir / "shots");
    const std::string first = questName(t0 + 1), second = questName(t0 + 12);
    writeImage(dir / "shots" / first, 1280, 960);
    writeImage(dir / "shots" / second, 320, 240);
    const std::string obj = (dir / "quad.obj").string(), vp = (dir / "viewpoints.json").string(), shots = (dir / "shots").string(),
                      renders = (dir / "renders").string();
    std::ostringstream out, err;
    const char* argv[] = {"mrcompare", "eval", "render", "--reconstruction", obj.c_str(), "--viewpoints", vp.c_str(),
                          "--screenshots", shots.c_str(), "--out", renders.c_str(), "--read-option", "units=m", "--read-option", "up=+y"};
    ASSERT_EQ(cli::run(15, argv, out, err), 0) << err.str();
    EXPECT_NE(out.str().find("2 views rendered"), std::string::npos) << out.str();
    const Eigen::Vector3d corners[4] = {{-0.1, 0.1, -1.5}, {0.1, 0.1, -1.5}, {0.1, -0.1, -1.5}, {-0.1, -0.1, -1.5}};
    for (const auto& [shot, index, scale] : {std::tuple<std::string, int, double>{first, 0, 2.0}, {second, 1, 0.5}}) {
        const fs::path render = fs::path(renders) / (fs::path(shot).stem().string() + ".png");
        const cv::Mat image = cv::imread(render.string(), cv::IMREAD_UNCHANGED);
        ASSERT_FALSE(image.empty()) << render;
        EXPECT_EQ(image.cols, static_cast<int>(640 * scale));
        const MarkerDetections found = detectMarkers(render.string(), MarkerDetectionParams{});
        ASSERT_EQ(found.markers.size(), 1u) << shot;
        // The eye's pinhole scaled to the screenshot, through the OpenXR pose.
        const Eigen::Isometry3d& eye = file.viewpoints[static_cast<std::size_t>(index)].eyes[0].eye_to_scan;
        double worst = 0;
        for (int c = 0; c < 4; ++c) {
            const Eigen::Vector3d q = eye.inverse() * corners[c];
            const Eigen::Vector2d uv(scale * (600 * q.x() / -q.z() + 322.5 + 0.5) - 0.5, scale * (610 * -q.y() / -q.z() + 236.25 + 0.5) - 0.5);
            worst = std::max(worst, (found.markers[0].corners[static_cast<std::size_t>(c)] - uv).norm());
        }
        std::printf("%s: the marker's corners within %.3f px of the eye's projection\n", shot.c_str(), worst);
        EXPECT_LT(worst, 0.5 * std::max(1.0, scale)) << shot;
    }
    // --screenshots without --viewpoints, and two sources of viewpoints: refused.
    std::ostringstream o2, e2;
    const char* lonely[] = {"mrcompare", "eval", "render", "--reconstruction", obj.c_str(), "--screenshots", shots.c_str(), "--out", renders.c_str()};
    EXPECT_NE(cli::run(9, lonely, o2, e2), 0);
    EXPECT_NE(e2.str().find("give both"), std::string::npos) << e2.str();
    std::ostringstream o3, e3;
    const char* both[] = {"mrcompare", "eval", "render", "--reconstruction", obj.c_str(), "--viewpoints", vp.c_str(),
                          "--trajectory", vp.c_str(), "--out", renders.c_str()};
    EXPECT_NE(cli::run(11, both, o3, e3), 0);
    EXPECT_NE(e3.str().find("give one"), std::string::npos) << e3.str();
}

}  // namespace mrc::eval
