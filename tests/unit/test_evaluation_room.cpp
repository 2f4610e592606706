// The objective evaluation end to end on a synthetic room: three textured walls with ArUco
// markers, seen from eight viewpoints. The "images" are renders of the room as it is; a
// reconstruction registered 2 cm / 1° off is rendered through `eval render` with that transform,
// and `eval aruco` recovers the displacement at every marker within 3 mm and the rotation within
// 0.2° over the room; `eval visual` ranks it and a blurred reconstruction below the exact one on
// every metric.
#include "test_helpers.h"

#include "mrc/cli/cli.h"
#include "mrc/eval/headset_viewpoints.h"
#include "mrc/eval/marker_error.h"
#include "mrc/eval/visual_consistency.h"
#include "mrc/render/gl_context.h"
#include "mrc/util/error.h"

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <opencv2/aruco.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace mrc::eval {
namespace {

namespace fs = std::filesystem;

constexpr double kPixelsPerMetre = 400;  // the walls' texture resolution
constexpr double kMarkerM = 0.25;

struct Wall {
    std::string name;
    Eigen::Vector3d bottom_left, right,
        up;  // the corner seen bottom-left from inside, and the wall's edges (m)
    std::vector<std::pair<int, Eigen::Vector2d>> markers;  // id, centre in metres from the bottom-left corner
    Eigen::Vector3d at(const Eigen::Vector2d& uv) const {
        return bottom_left + right.normalized() * uv.x() + up.normalized() * uv.y();
    }
};

// A wall's texture: smooth random structure (seeded), each marker on a white square, blurred by
// `blur_px` (0: sharp).
cv::Mat wallTexture(const Wall& w, int seed, double blur_px) {
    const int width = static_cast<int>(w.right.norm() * kPixelsPerMetre),
              height = static_cast<int>(w.up.norm() * kPixelsPerMetre);
    cv::Mat noise(height / 8, width / 8, CV_8UC3);
    cv::theRNG().state = static_cast<std::uint64_t>(seed);
    cv::randu(noise, cv::Scalar(40, 40, 40), cv::Scalar(215, 215, 215));
    cv::Mat texture;
    cv::resize(noise, texture, cv::Size(width, height), 0, 0, cv::INTER_CUBIC);
    const auto dictionary = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
    const int side = static_cast<int>(kMarkerM * kPixelsPerMetre), quiet = side / 4;
    for (const auto& [id, centre] : w.markers) {
        const int cx = static_cast<int>(centre.x() * kPixelsPerMetre),
                  cy = height - static_cast<int>(centre.y() * kPixelsPerMetre);
        cv::rectangle(
            texture,
            cv::Rect(cx - side / 2 - quiet, cy - side / 2 - quiet, side + 2 * quiet, side + 2 * quiet),
            cv::Scalar(255, 255, 255), cv::FILLED);
        cv::Mat marker;
        cv::aruco::drawMarker(dictionary, id, side, marker, 1);
        cv::cvtColor(marker, marker, cv::COLOR_GRAY2BGR);
        marker.copyTo(texture(cv::Rect(cx - side / 2, cy - side / 2, side, side)));
    }
    if (blur_px > 0) cv::GaussianBlur(texture, texture, cv::Size(0, 0), blur_px);
    return texture;
}

// The room as an OBJ with one textured quad per wall.
void writeRoom(const std::string& folder, const std::vector<Wall>& walls, double blur_px) {
    fs::create_directories(folder);
    std::ofstream obj(folder + "/room.obj"), mtl(folder + "/room.mtl");
    obj << "mtllib room.mtl\n";
    for (std::size_t k = 0; k < walls.size(); ++k) {
        const Wall& w = walls[k];
        cv::imwrite(folder + "/" + w.name + ".png", wallTexture(w, 7 + static_cast<int>(k), blur_px));
        mtl << "newmtl " << w.name << "\nKd 1 1 1\nmap_Kd " << w.name << ".png\n";
        const std::vector<Eigen::Vector3d> corners = {w.bottom_left, w.bottom_left + w.right,
                                                      w.bottom_left + w.right + w.up, w.bottom_left + w.up};
        for (const Eigen::Vector3d& v : corners) obj << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
        obj << "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl " << w.name << "\n";
        const int b = static_cast<int>(4 * k);
        obj << "f " << b + 1 << "/" << b + 1 << " " << b + 2 << "/" << b + 2 << " " << b + 3 << "/" << b + 3
            << "\n";
        obj << "f " << b + 1 << "/" << b + 1 << " " << b + 3 << "/" << b + 3 << " " << b + 4 << "/" << b + 4
            << "\n";
    }
}

// Front wall 2 m ahead (−z), side walls 1.5 m to the left and right; +y up.
std::vector<Wall> roomWalls() {
    return {
        {"front", {-1.5, -1, -2}, {3, 0, 0}, {0, 2, 0}, {{1, {0.8, 1.1}}, {2, {2.2, 0.9}}}},
        {"left", {-1.5, -1, 1}, {0, 0, -3}, {0, 2, 0}, {{3, {0.9, 1.0}}, {4, {2.1, 1.15}}}},
        {"right", {1.5, -1, -2}, {0, 0, 3}, {0, 2, 0}, {{5, {0.9, 1.05}}, {6, {2.1, 0.95}}}},
    };
}

// Eight viewpoints near the middle, turned about the vertical: OpenCV cameras (z forward, y down)
// to the room.
std::vector<Eigen::Isometry3d> roomCameras() {
    std::vector<Eigen::Isometry3d> cameras;
    const double yaws[] = {0, 25, -25, 55, -55, 80, -80, 10};
    for (int k = 0; k < 8; ++k) {
        const double yaw = yaws[k] * M_PI / 180;
        const Eigen::Vector3d d(-std::sin(yaw), 0, -std::cos(yaw)), up(0, 1, 0),
            centre(0.1 * (k % 3) - 0.1, 0.05 * (k % 2), 0.2);
        Eigen::Isometry3d camera_to_world = Eigen::Isometry3d::Identity();
        camera_to_world.linear() << d.cross(up), -up, d;
        camera_to_world.translation() = centre;
        cameras.push_back(camera_to_world);
    }
    return cameras;
}

// The registration error: 1° about a tilted axis and 1.97 cm, in the room's frame.
Eigen::Isometry3d registrationError() {
    Eigen::Isometry3d error = Eigen::Isometry3d::Identity();
    error.linear() = Eigen::AngleAxisd(M_PI / 180, Eigen::Vector3d(0.2, 1, 0.1).normalized()).toRotationMatrix();
    error.translation() = Eigen::Vector3d(0.012, -0.010, 0.012);
    return error;
}

void writeTransform(const std::string& path, const Eigen::Isometry3d& transform) {
    nlohmann::json rows = nlohmann::json::array();
    for (int r = 0; r < 4; ++r)
        rows.push_back({transform.matrix()(r, 0), transform.matrix()(r, 1), transform.matrix()(r, 2), transform.matrix()(r, 3)});
    test::writeText(path, nlohmann::json({{"matrix_row_major", rows}}).dump());
}

int runCli(const std::vector<std::string>& args, std::string* output = nullptr) {
    std::vector<const char*> argv;
    for (const auto& a : args) argv.push_back(a.c_str());
    std::ostringstream out, err;
    const int status = cli::run(static_cast<int>(argv.size()), argv.data(), out, err);
    if (output) *output = out.str() + err.str();
    EXPECT_EQ(status, 0) << err.str();
    return status;
}

TEST(EvaluationRoom, ArucoAndVisualConsistencyRecoverAKnownRegistrationError) {
    try {
        render::HeadlessGlContext probe;
    } catch (const Error& e) {
        GTEST_SKIP() << "no headless OpenGL here: " << e.what();
    }
    const std::string dir = test::tempDir("evaluation_room");
    const std::vector<Wall> walls = roomWalls();
    writeRoom(dir + "/room", walls, 0);
    writeRoom(dir + "/blurred", walls, 2.0);
    // Eight viewpoints near the middle, turned about the vertical.
    const double f = 520, cx = 319.5, cy = 239.5;
    test::writeText(dir + "/cameras.txt", "1 PINHOLE 640 480 520 520 319.5 239.5\n");
    std::ostringstream images;
    int k = 0;
    for (const Eigen::Isometry3d& camera_to_world : roomCameras()) {
        const Eigen::Isometry3d world_to_camera = camera_to_world.inverse();
        const Eigen::Quaterniond q(world_to_camera.linear());
        const Eigen::Vector3d& t = world_to_camera.translation();
        images << k + 1 << " " << q.w() << " " << q.x() << " " << q.y() << " " << q.z() << " " << t.x() << " "
               << t.y() << " " << t.z() << " 1 view" << k << ".jpg\n\n";
        ++k;
    }
    test::writeText(dir + "/images.txt", images.str());
    const Eigen::Isometry3d error = registrationError();
    writeTransform(dir + "/error.json", error);
    const auto render = [&](const std::string& folder, const std::string& out, const std::string& transform) {
        std::vector<std::string> args = {"mrcompare",
                                         "eval",
                                         "render",
                                         "--reconstruction",
                                         dir + "/" + folder + "/room.obj",
                                         "--cameras",
                                         dir + "/cameras.txt",
                                         "--images",
                                         dir + "/images.txt",
                                         "--out",
                                         dir + "/" + out,
                                         "--read-option",
                                         "units=m",
                                         "--read-option",
                                         "up=+y"};
        if (!transform.empty()) {
            args.push_back("--transform");
            args.push_back(transform);
        }
        runCli(args);
    };
    render("room", "images", "");                  // the room as seen
    render("room", "exact", "");                   // a reconstruction registered exactly
    render("room", "moved", dir + "/error.json");  // registered 2 cm / 1° off
    render("blurred", "blurred", "");              // a blurry reconstruction, registered exactly

    // eval aruco: each marker's displacement is the error's effect at its centre.
    CameraIntrinsics camera;
    camera.matrix << f, 0, cx, 0, f, cy, 0, 0, 1;
    MarkerErrorParams params;
    params.marker_size_m = kMarkerM;
    const MarkerErrorReport report =
        evaluateMarkerError(dir + "/images", dir + "/moved", camera, dir + "/aruco", params);
    std::map<int, double> expected_cm;
    for (const Wall& w : walls)
        for (const auto& [id, centre] : w.markers)
            expected_cm[id] = ((error * w.at(centre)) - w.at(centre)).norm() * 100;
    EXPECT_GE(report.markers.size(), 6u) << "every marker seen in some view";
    for (const MarkerSummary& m : report.markers) {
        EXPECT_NEAR(m.translation_mean_cm, expected_cm.at(m.marker), 0.3)
            << "marker " << m.marker << " (" << m.samples << " samples)";
        std::printf("marker %d: |dp| %.3f cm (expected %.3f), |dtheta| %.3f deg, %d samples\n", m.marker,
                    m.translation_mean_cm, expected_cm.at(m.marker), m.rotation_mean_deg, m.samples);
    }
    EXPECT_NEAR(report.room.rotation_mean_deg, 1.0, 0.2);
    std::printf("room: |dp| %.3f +- %.3f cm, |dtheta| %.3f +- %.3f deg over %d samples\n",
                report.room.translation_mean_cm, report.room.translation_sd_cm, report.room.rotation_mean_deg,
                report.room.rotation_sd_deg, report.room.samples);
    const MarkerErrorReport exact = evaluateMarkerError(dir + "/images", dir + "/exact", camera, "", params);
    EXPECT_LT(exact.room.translation_mean_cm, 1e-6);

    // eval visual: the exact reconstruction first on every metric, the moved and the blurred below it.
    const VisualReport visual = evaluateVisualConsistency(
        {{"exact", dir + "/exact"}, {"moved", dir + "/moved"}, {"blurred", dir + "/blurred"}},
        dir + "/images", "", dir + "/visual");
    const auto mean = [&](const std::string& r, const std::string& metric) {
        for (const auto& s : visual.summary)
            if (s.reconstruction == r && s.metric == metric) return s.mean;
        ADD_FAILURE() << "no " << metric << " for " << r;
        return std::nan("");
    };
    for (const char* worse : {"moved", "blurred"}) {
        EXPECT_LT(mean(worse, "psnr_db"), mean("exact", "psnr_db")) << worse;
        EXPECT_LT(mean(worse, "ssim"), mean("exact", "ssim")) << worse;
        EXPECT_GT(mean(worse, "flip"), mean("exact", "flip")) << worse;
        std::printf("%s: PSNR %.2f dB, SSIM %.4f, FLIP %.4f\n", worse, mean(worse, "psnr_db"),
                    mean(worse, "ssim"), mean(worse, "flip"));
    }
}

// The same room seen through the headset: the eight views captured as headset viewpoints (OpenXR
// eyes with the cameras' fields of view), their "screenshots" named by the time in each window.
// eval render --viewpoints --screenshots and eval aruco --viewpoints recover the same error as
// the COLMAP path.
TEST(EvaluationRoom, HeadsetViewpointsAndScreenshotsRecoverTheSameError) {
    try {
        render::HeadlessGlContext probe;
    } catch (const Error& e) {
        GTEST_SKIP() << "no headless OpenGL here: " << e.what();
    }
    const std::string dir = test::tempDir("evaluation_room_headset");
    const std::vector<Wall> walls = roomWalls();
    writeRoom(dir + "/room", walls, 0);
    const double f = 520, cx = 319.5, cy = 239.5;
    const double t0 = 1798030200;
    HeadsetViewpointFile file;
    int k = 0;
    for (const Eigen::Isometry3d& camera_to_world : roomCameras()) {
        HeadsetViewpoint v;
        v.name = "viewpoint-00" + std::to_string(k + 1);
        for (HeadsetEye& e : v.eyes) {
            e.eye_to_scan = camera_to_world;
            e.eye_to_scan.linear() = camera_to_world.linear() * Eigen::Vector3d(1, -1, -1).asDiagonal();  // OpenXR: y up, −z forward
            e.width = 640;
            e.height = 480;
            e.fov_left_rad = std::atan((-0.5 - cx) / f);
            e.fov_right_rad = std::atan((640 - 0.5 - cx) / f);
            e.fov_up_rad = std::atan((cy + 0.5) / f);
            e.fov_down_rad = -std::atan((480 - 0.5 - cy) / f);
        }
        v.start_unix_s = t0 + 10 * k;
        v.end_unix_s = v.start_unix_s + 3;
        file.viewpoints.push_back(v);
        ++k;
    }
    writeHeadsetViewpoints(dir + "/viewpoints.json", file);
    // The "headset's screenshots": the room from each viewpoint, renamed as a Quest names them.
    runCli({"mrcompare", "eval", "render", "--reconstruction", dir + "/room/room.obj", "--viewpoints", dir + "/viewpoints.json",
            "--out", dir + "/seen", "--read-option", "units=m", "--read-option", "up=+y"});
    fs::create_directories(dir + "/shots");
    for (const auto& v : file.viewpoints) {
        const auto t = static_cast<std::time_t>(v.start_unix_s + 1);
        std::tm tm{};
        localtime_r(&t, &tm);
        char name[64];
        std::strftime(name, sizeof name, "com.oculus.vrshell-%Y%m%d-%H%M%S.png", &tm);
        fs::copy_file(dir + "/seen/" + v.name + ".png", dir + "/shots/" + name);
    }
    writeTransform(dir + "/error.json", registrationError());
    runCli({"mrcompare", "eval", "render", "--reconstruction", dir + "/room/room.obj", "--transform", dir + "/error.json",
            "--viewpoints", dir + "/viewpoints.json", "--screenshots", dir + "/shots", "--out", dir + "/moved", "--read-option",
            "units=m", "--read-option", "up=+y"});
    runCli({"mrcompare", "eval", "aruco", "--images", dir + "/shots", "--renders", dir + "/moved", "--viewpoints",
            dir + "/viewpoints.json", "--marker-size", std::to_string(kMarkerM), "--out", dir + "/aruco"});
    const nlohmann::json summary = nlohmann::json::parse(std::ifstream(dir + "/aruco/summary.json"));
    std::map<int, double> expected_cm;
    const Eigen::Isometry3d error = registrationError();
    for (const Wall& w : walls)
        for (const auto& [id, centre] : w.markers) expected_cm[id] = ((error * w.at(centre)) - w.at(centre)).norm() * 100;
    ASSERT_GE(summary["markers"].size(), 6u) << summary.dump(2).substr(0, 2000);
    for (const auto& m : summary["markers"])
        EXPECT_NEAR(m["translation_mean_cm"].get<double>(), expected_cm.at(m["marker"].get<int>()), 0.3) << m.dump();
    EXPECT_NEAR(summary["room"]["rotation_mean_deg"].get<double>(), 1.0, 0.2);
    std::printf("through the headset's viewpoints: |dp| %.3f cm, |dtheta| %.3f deg over %d samples\n",
                summary["room"]["translation_mean_cm"].get<double>(), summary["room"]["rotation_mean_deg"].get<double>(),
                summary["room"]["samples"].get<int>());
}

}  // namespace
}  // namespace mrc::eval
