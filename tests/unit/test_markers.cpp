// ArUco markers (core/include/mrc/eval/markers.h) on the real photos of OpenCV's tutorials
// (../shared/data/images/aruco): exactly the ids OpenCV's own test expects, unrefined corners
// within its 1 px of the test's gold, SUBPIX corners within 0.5 px of OpenCV 4.6's.
#include "test_helpers.h"

#include "mrc/cli/cli.h"
#include "mrc/eval/markers.h"
#include "mrc/util/error.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace mrc::eval {
namespace {

using nlohmann::json;

json references() {
    std::ifstream in(test::sharedData("images/aruco/detections_opencv46.json"));
    return json::parse(in);
}

std::string dictionaryFor(const json& image) {
    const std::string d = image["dictionary"];
    return d.find(".yml") != std::string::npos ? test::sharedData("images/aruco/" + d) : d;
}

double worstCornerDistance(const MarkerDetections& found, const json& reference) {
    double worst = 0;
    for (const auto& m : found.markers) {
        const json& corners = reference.at(std::to_string(m.id));
        for (int c = 0; c < 4; ++c)
            worst = std::max(
                worst,
                std::max(
                    std::fabs(m.corners[static_cast<std::size_t>(c)].x() - corners[c][0].get<double>()),
                    std::fabs(m.corners[static_cast<std::size_t>(c)].y() - corners[c][1].get<double>())));
    }
    return worst;
}

TEST(Markers, TheTutorialPhotosGiveOpenCvsIdsAndCorners) {
    MRC_REQUIRE_SHARED_DATA("images/aruco/detections_opencv46.json");
    const json ref = references();
    for (const auto& [name, image] : ref["images"].items()) {
        std::vector<int> expected = image["ids"].get<std::vector<int>>();
        for (const CornerRefinement refinement : {CornerRefinement::None, CornerRefinement::Subpix}) {
            MarkerDetectionParams params;
            params.dictionary = dictionaryFor(image);
            params.refinement = refinement;
            const MarkerDetections found = detectMarkers(test::sharedData("images/aruco/" + name), params);
            std::vector<int> ids;
            for (const auto& m : found.markers) ids.push_back(m.id);
            EXPECT_EQ(ids, expected) << name << " " << cornerRefinementName(refinement);
            EXPECT_EQ(found.width, image["width"].get<int>());
            if (refinement == CornerRefinement::None) {
                EXPECT_LE(worstCornerDistance(found, image["gold_corners_from_test"]), 1.0 + 1e-9) << name;
                EXPECT_LE(worstCornerDistance(found, image["opencv46_corners_unrefined"]), 1e-3) << name;
            } else {
                const double d = worstCornerDistance(found, image["opencv46_corners_subpix"]);
                EXPECT_LE(d, 0.5) << name;
                std::printf("%s: %zu markers, SUBPIX corners within %.4f px of OpenCV 4.6's\n", name.c_str(),
                            found.markers.size(), d);
            }
        }
    }
}

TEST(Markers, BadInputIsNamed) {
    MRC_REQUIRE_SHARED_DATA("images/aruco/singlemarkersoriginal.jpg");
    const std::string photo = test::sharedData("images/aruco/singlemarkersoriginal.jpg");
    MarkerDetectionParams params;
    params.dictionary = "DICT_9X9_1";
    try {
        detectMarkers(photo, params);
        ADD_FAILURE() << "an unknown dictionary was used";
    } catch (const ParameterError& e) {
        EXPECT_NE(std::string(e.what()).find("unknown dictionary 'DICT_9X9_1'"), std::string::npos)
            << e.what();
    }
    const std::string dir = test::tempDir("markers_bad");
    test::writeText(dir + "/not.yml", "%YAML:1.0\nsomething: 1\n");
    params.dictionary = dir + "/not.yml";
    EXPECT_THROW(detectMarkers(photo, params), FileError);
    params.dictionary = "DICT_6X6_250";
    test::writeText(dir + "/broken.jpg", "not a JPEG");
    EXPECT_THROW(detectMarkers(dir + "/broken.jpg", params), FileError);
    // The wrong dictionary: nothing found, and the command says how many candidates it rejected.
    params.dictionary = "DICT_4X4_50";
    const MarkerDetections none = detectMarkers(test::sharedData("images/aruco/choriginal.jpg"), params);
    EXPECT_TRUE(none.markers.empty());
    EXPECT_GT(none.rejected, 0);
    EXPECT_THROW(cornerRefinementFromName("fancy"), ParameterError);
}

TEST(Markers, TheCommandListsWhatItFinds) {
    MRC_REQUIRE_SHARED_DATA("images/aruco/singlemarkersoriginal.jpg");
    const std::string photo = test::sharedData("images/aruco/singlemarkersoriginal.jpg"),
                      missing = test::tempDir("markers_cli") + "/none.jpg";
    std::ostringstream out, err;
    const char* argv[] = {"mrcompare",   "--json",        "eval",         "markers",
                          photo.c_str(), missing.c_str(), "--dictionary", "DICT_6X6_250"};
    EXPECT_EQ(cli::run(8, argv, out, err), 1);  // one image could not be read
    EXPECT_NE(err.str().find("none.jpg: no such file"), std::string::npos) << err.str();
    const json doc = json::parse(out.str());
    ASSERT_EQ(doc["images"].size(), 2u);
    EXPECT_EQ(doc["images"][0]["markers"].size(), 6u);
    EXPECT_EQ(doc["images"][0]["markers"][0]["id"], 23);
    EXPECT_TRUE(doc["images"][1].contains("error"));
}

}  // namespace
}  // namespace mrc::eval

// The registration error at markers, on synthetic views: markers printed on planes at known poses
// in front of a camera, drawn by their exact homography; the "render" shows the same markers moved
// by a known 2 cm and 1° (the reconstruction's registration error). eval aruco recovers each
// marker's displacement within 3 mm, and the rotation within 0.2° over the room (0.6° a sample).
#include "mrc/eval/marker_error.h"

#include <Eigen/Geometry>
#include <opencv2/aruco.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace mrc::eval {
namespace {

struct PlacedMarker {
    int id;
    Eigen::Isometry3d pose;  // marker to camera: x right, y up on the marker, z out of it towards the camera
};

// The view of markers of side s (metres) through camera K, 1280 x 960, grey background.
cv::Mat drawView(const std::vector<PlacedMarker>& markers, double s, const Eigen::Matrix3d& K) {
    cv::Mat view(960, 1280, CV_8UC3, cv::Scalar(140, 140, 140));
    const auto dictionary = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
    for (const PlacedMarker& m : markers) {
        constexpr int side = 240, margin = 60;  // the marker's pixels and its white quiet zone
        cv::Mat marker, canvas(side + 2 * margin, side + 2 * margin, CV_8UC1, cv::Scalar(255));
        cv::aruco::drawMarker(dictionary, m.id, side, marker, 1);
        marker.copyTo(canvas(cv::Rect(margin, margin, side, side)));
        cv::cvtColor(canvas, canvas, cv::COLOR_GRAY2BGR);
        // Canvas pixel (u, v) to the marker's plane: X = ((u - margin) / side - 0.5) s, Y = (0.5 - (v -
        // margin) / side) s.
        Eigen::Matrix3d A;
        A << s / side, 0, -s / 2 - margin * s / side, 0, -s / side, s / 2 + margin * s / side, 0, 0, 1;
        // OpenCV's camera looks along +z with y down; the marker's frame has y up and z towards the camera.
        Eigen::Matrix3d Rt;
        const Eigen::Matrix3d R = m.pose.linear();
        Rt.col(0) = R.col(0);
        Rt.col(1) = R.col(1);
        Rt.col(2) = m.pose.translation();
        const Eigen::Matrix3d H = K * Rt * A;
        cv::Mat h, warped, mask;
        cv::eigen2cv(H, h);
        cv::warpPerspective(canvas, warped, h, view.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                            cv::Scalar(0, 0, 0));
        cv::warpPerspective(cv::Mat(canvas.size(), CV_8UC1, cv::Scalar(255)), mask, h, view.size(),
                            cv::INTER_NEAREST);
        warped.copyTo(view, mask);
    }
    return view;
}

// A marker facing the camera (its z towards it: the camera frame's −z), turned a little.
Eigen::Isometry3d facing(const Eigen::Vector3d& at, double yaw_deg, double pitch_deg) {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX())
                     .toRotationMatrix() *  // y up, z to the camera in OpenCV's frame
                 Eigen::AngleAxisd(yaw_deg * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix() *
                 Eigen::AngleAxisd(pitch_deg * M_PI / 180, Eigen::Vector3d::UnitX()).toRotationMatrix();
    p.translation() = at;
    return p;
}

TEST(MarkerError, RecoversAKnownRegistrationErrorAtEachMarker) {
    const std::string dir = test::tempDir("marker_error");
    std::filesystem::create_directories(dir + "/images");
    std::filesystem::create_directories(dir + "/renders");
    Eigen::Matrix3d K;
    K << 1000, 0, 640, 0, 1000, 480, 0, 0, 1;
    const double s = 0.2;
    // The reconstruction's error: 2 cm and 1° about a tilted axis, in the camera's frame.
    Eigen::Isometry3d error = Eigen::Isometry3d::Identity();
    error.linear() =
        Eigen::AngleAxisd(1.0 * M_PI / 180, Eigen::Vector3d(0.3, 1, 0.2).normalized()).toRotationMatrix();
    error.translation() = Eigen::Vector3d(0.016, -0.008, 0.009);  // 1.99 cm
    std::map<int, double> expected_cm;
    for (int view = 0; view < 3; ++view) {
        std::vector<PlacedMarker> room = {{3, facing({-0.35 + 0.05 * view, -0.1, 1.0}, 15, -5)},
                                          {7, facing({0.05, 0.15, 1.2 - 0.05 * view}, -10 + 5 * view, 10)},
                                          {11, facing({0.4, -0.05, 1.1}, -20, 0)}};
        std::vector<PlacedMarker> moved = room;
        for (auto& m : moved) m.pose = error * m.pose;
        for (const auto& m : room)
            expected_cm[m.id * 10 + view] =
                ((error * m.pose).translation() - m.pose.translation()).norm() * 100;
        const std::string name = "view" + std::to_string(view) + ".png";
        cv::imwrite(dir + "/images/" + name, drawView(room, s, K));
        cv::imwrite(dir + "/renders/" + name, drawView(moved, s, K));
    }
    CameraIntrinsics camera;
    camera.matrix = K;
    MarkerErrorParams params;
    params.marker_size_m = s;
    const MarkerErrorReport report =
        evaluateMarkerError(dir + "/images", dir + "/renders", camera, dir + "/out", params);
    EXPECT_TRUE(report.problems.empty()) << report.problems.front();
    ASSERT_EQ(report.samples.size(), 9u);
    for (const MarkerSample& sample : report.samples) {
        const int view = sample.view.back() - '0';
        EXPECT_NEAR(sample.translation_cm, expected_cm.at(sample.marker * 10 + view), 0.3)
            << sample.view << " marker " << sample.marker;
        // One marker's orientation from its four corners is the least certain part: a tenth of a
        // pixel at a corner turns a 20 cm marker at 1 m by some tenths of a degree (IPPE on a
        // nearly frontal square); the room's mean is what the table reports.
        EXPECT_NEAR(sample.rotation_deg, 1.0, 0.6) << sample.view << " marker " << sample.marker;
    }
    ASSERT_EQ(report.markers.size(), 3u);
    EXPECT_EQ(report.markers[0].marker, 3);
    EXPECT_EQ(report.markers[0].samples, 3);
    EXPECT_NEAR(report.room.rotation_mean_deg, 1.0, 0.2);
    std::printf("room: |dp| %.3f +- %.3f cm, |dtheta| %.3f +- %.3f deg over %d samples\n",
                report.room.translation_mean_cm, report.room.translation_sd_cm, report.room.rotation_mean_deg,
                report.room.rotation_sd_deg, report.room.samples);
    for (const char* f : {"samples.csv", "markers.csv", "summary.md", "summary.json"})
        EXPECT_TRUE(std::filesystem::exists(dir + "/out/" + f)) << f;

    // A marker missing from one render is listed, not dropped silently; a render without its image too.
    std::vector<PlacedMarker> partial = {{3, facing({-0.35, -0.1, 1.0}, 15, -5)}};
    cv::imwrite(dir + "/renders/view0.png", drawView(partial, s, K));
    cv::imwrite(dir + "/renders/extra.png", drawView(partial, s, K));
    const MarkerErrorReport again =
        evaluateMarkerError(dir + "/images", dir + "/renders", camera, "", params);
    std::string all;
    for (const auto& p : again.problems) all += p + "\n";
    EXPECT_NE(all.find("view view0: marker 7 is in the image, not in the render"), std::string::npos) << all;
    EXPECT_NE(all.find("extra.png: no image named extra"), std::string::npos) << all;
    EXPECT_EQ(again.samples.size(), 7u);
}

TEST(MarkerError, ReadsOpenCvsCameraFilesAndNamesBadOnes) {
    MRC_REQUIRE_SHARED_DATA("images/aruco/tutorial_camera_params.yml");
    const CameraIntrinsics camera =
        readOpenCvCamera(test::sharedData("images/aruco/tutorial_camera_params.yml"));
    EXPECT_DOUBLE_EQ(camera.matrix(0, 0), 628.158);
    EXPECT_DOUBLE_EQ(camera.matrix(1, 2), 260.908);
    ASSERT_EQ(camera.distortion.size(), 5u);
    EXPECT_DOUBLE_EQ(camera.distortion[0], 0.0995485);
    const std::string dir = test::tempDir("marker_camera");
    test::writeText(dir + "/bad.yml", "%YAML:1.0\nsomething: 3\n");
    try {
        readOpenCvCamera(dir + "/bad.yml");
        ADD_FAILURE() << "a file without a camera matrix was read";
    } catch (const FileError& e) {
        EXPECT_NE(std::string(e.what()).find("camera_matrix: expected a 3x3 matrix"), std::string::npos)
            << e.what();
    }
    EXPECT_THROW(readOpenCvCamera(dir + "/none.yml"), FileError);
}

}  // namespace
}  // namespace mrc::eval

// eval render: a textured quad with an ArUco marker in the room, seen from two COLMAP viewpoints;
// the marker found in each render sits where the pinhole model puts its corners (0.5 px), so the
// renders share the images' pixel grid, and eval aruco against the same renders reads 0 error.
#include "mrc/eval/viewpoints.h"
#include "mrc/render/gl_context.h"

namespace mrc::eval {
namespace {

TEST(EvalRender, RendersLandOnThePinholeModelsPixels) {
    try {
        render::HeadlessGlContext probe;
    } catch (const Error& e) {
        GTEST_SKIP() << "no headless OpenGL here: " << e.what();
    }
    const std::string dir = test::tempDir("eval_render");
    // The marker's texture: the black square in [60, 300) of a 360-pixel white canvas.
    cv::Mat marker, canvas(360, 360, CV_8UC1, cv::Scalar(255));
    cv::aruco::drawMarker(cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50), 5, 240, marker, 1);
    marker.copyTo(canvas(cv::Rect(60, 60, 240, 240)));
    cv::imwrite(dir + "/marker.png", canvas);
    // A 0.3 m quad 1.5 m in front of the origin, facing +z, +y up: the marker's square spans ±0.1 m.
    test::writeText(dir + "/quad.mtl", "newmtl m\nKd 1 1 1\nmap_Kd marker.png\n");
    test::writeText(
        dir + "/quad.obj",
        "mtllib quad.mtl\nv -0.15 -0.15 -1.5\nv 0.15 -0.15 -1.5\nv 0.15 0.15 -1.5\nv -0.15 0.15 -1.5\n"
        "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl m\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n");
    test::writeText(dir + "/cameras.txt",
                    "# CAMERA_ID MODEL WIDTH HEIGHT PARAMS\n1 PINHOLE 640 480 600 610 322.5 236.25\n");
    // View a: at the origin looking along −z (OpenCV's camera turned 180° about x); view b: moved
    // and turned 12° about the vertical.
    Eigen::Isometry3d a = Eigen::Isometry3d::Identity(), b = Eigen::Isometry3d::Identity();
    a.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
    b.linear() = Eigen::AngleAxisd(12 * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix() * a.linear();
    b.translation() = Eigen::Vector3d(0.05, -0.03, 0.1);
    std::ostringstream images;
    int k = 1;
    for (const auto* pose : {&a, &b}) {
        const Eigen::Quaterniond q(pose->linear());
        images << k << " " << q.w() << " " << q.x() << " " << q.y() << " " << q.z() << " "
               << pose->translation().x() << " " << pose->translation().y() << " " << pose->translation().z()
               << " 1 " << (k == 1 ? "a.jpg" : "b.jpg") << "\n\n";
        ++k;
    }
    test::writeText(dir + "/images.txt", images.str());
    std::ostringstream out, err;
    const std::string obj = dir + "/quad.obj", cameras = dir + "/cameras.txt", poses = dir + "/images.txt",
                      renders = dir + "/renders";
    const char* argv[] = {"mrcompare",     "eval",          "render",   "--reconstruction", obj.c_str(),
                          "--cameras",     cameras.c_str(), "--images", poses.c_str(),      "--out",
                          renders.c_str(), "--read-option", "units=m",  "--read-option",    "up=+y"};
    ASSERT_EQ(cli::run(15, argv, out, err), 0) << err.str();
    EXPECT_NE(out.str().find("2 views rendered"), std::string::npos) << out.str();
    const Eigen::Vector3d corners_world[4] = {
        {-0.1, 0.1, -1.5}, {0.1, 0.1, -1.5}, {0.1, -0.1, -1.5}, {-0.1, -0.1, -1.5}};
    MarkerDetectionParams params;
    for (const auto& [name, pose] : {std::pair<const char*, const Eigen::Isometry3d*>{"a", &a}, {"b", &b}}) {
        const MarkerDetections found = detectMarkers(renders + "/" + name + ".png", params);
        ASSERT_EQ(found.markers.size(), 1u) << name;
        EXPECT_EQ(found.markers[0].id, 5);
        double worst = 0;
        for (int c = 0; c < 4; ++c) {
            const Eigen::Vector3d p = *pose * corners_world[c];
            const Eigen::Vector2d uv(600 * p.x() / p.z() + 322.5, 610 * p.y() / p.z() + 236.25);
            worst = std::max(worst, (found.markers[0].corners[static_cast<std::size_t>(c)] - uv).norm());
        }
        EXPECT_LT(worst, 0.5) << name;
        std::printf("view %s: the rendered marker's corners within %.3f px of the pinhole model\n", name,
                    worst);
        // Outside the quad nothing is drawn: alpha 0 there.
        const cv::Mat rgba = cv::imread(renders + "/" + name + ".png", cv::IMREAD_UNCHANGED);
        ASSERT_EQ(rgba.channels(), 4);
        EXPECT_EQ(rgba.at<cv::Vec4b>(5, 5)[3], 0);
        const Eigen::Vector3d centre = *pose * Eigen::Vector3d(0, 0, -1.5);  // the quad's middle
        EXPECT_EQ(rgba.at<cv::Vec4b>(static_cast<int>(610 * centre.y() / centre.z() + 236.25),
                                     static_cast<int>(600 * centre.x() / centre.z() + 322.5))[3],
                  255);
    }
    // The same viewpoints as a TUM trajectory (camera to world) with the intrinsics: the same renders.
    {
        std::ostringstream tum;
        tum.precision(17);
        int stamp = 1;
        for (const auto* pose : {&a, &b}) {
            const Eigen::Isometry3d camera_to_world = pose->inverse();
            const Eigen::Quaterniond q(camera_to_world.linear());
            tum << stamp++ << " " << camera_to_world.translation().x() << " "
                << camera_to_world.translation().y() << " " << camera_to_world.translation().z() << " "
                << q.x() << " " << q.y() << " " << q.z() << " " << q.w() << "\n";
        }
        test::writeText(dir + "/poses.tum", tum.str());
        const std::string trajectory = dir + "/poses.tum", tum_renders = dir + "/tum_renders";
        const char* tum_argv[] = {"mrcompare",
                                  "eval",
                                  "render",
                                  "--reconstruction",
                                  obj.c_str(),
                                  "--trajectory",
                                  trajectory.c_str(),
                                  "--intrinsics",
                                  "600,610,322.5,236.25",
                                  "--size",
                                  "640x480",
                                  "--out",
                                  tum_renders.c_str(),
                                  "--read-option",
                                  "units=m",
                                  "--read-option",
                                  "up=+y"};
        std::ostringstream tum_out, tum_err;
        ASSERT_EQ(cli::run(17, tum_argv, tum_out, tum_err), 0) << tum_err.str();
        for (const auto& [colmap, tum_name] :
             {std::pair<const char*, const char*>{"a", "1.000000"}, {"b", "2.000000"}}) {
            const cv::Mat x = cv::imread(renders + "/" + colmap + ".png", cv::IMREAD_UNCHANGED),
                          y = cv::imread(tum_renders + "/" + tum_name + ".png", cv::IMREAD_UNCHANGED);
            ASSERT_FALSE(y.empty()) << tum_name;
            cv::Mat difference;
            cv::absdiff(x, y, difference);
            double largest = 0;
            cv::minMaxLoc(difference.reshape(1), nullptr, &largest);
            EXPECT_LE(largest, 1.0) << colmap << " against " << tum_name;
        }
    }
    // The renders against themselves as images: no error at the marker.
    CameraIntrinsics camera;
    camera.matrix << 600, 0, 322.5, 0, 610, 236.25, 0, 0, 1;
    MarkerErrorParams marker_params;
    const MarkerErrorReport same = evaluateMarkerError(renders, renders, camera, "", marker_params);
    EXPECT_EQ(same.room.samples, 2);
    EXPECT_LT(same.room.translation_mean_cm, 1e-6);
    // A viewpoint file that names a camera it lacks, one clear line.
    test::writeText(dir + "/bad_images.txt", "1 1 0 0 0 0 0 0 7 x.jpg\n\n");
    try {
        readColmapViewpoints(cameras, dir + "/bad_images.txt");
        ADD_FAILURE() << "a missing camera was accepted";
    } catch (const FileError& e) {
        EXPECT_NE(std::string(e.what()).find("image x.jpg names camera 7"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace mrc::eval
