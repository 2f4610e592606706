#include "mrc/eval/viewpoints.h"

#include "mrc/eval/trajectory.h"
#include "mrc/util/error.h"
#include "mrc/util/text_file.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

namespace mrc::eval {

namespace {

struct ColmapCamera {
    int width = 0, height = 0;
    double fx = 0, fy = 0, cx = 0, cy = 0;
    bool distortion = false;
};

// Lines that are not comments (and, unless keep_blank, not empty), with their numbers.
std::vector<std::pair<int, std::string>> dataLines(const std::string& path, bool keep_blank = false) {
    std::vector<std::pair<int, std::string>> lines;
    std::istringstream in(readTextFile(path));
    int number = 0;
    for (std::string line; std::getline(in, line);) {
        ++number;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        const auto first = line.find_first_not_of(" \t");
        if (first == std::string::npos ? !keep_blank : line[first] == '#') continue;
        lines.emplace_back(number, line);
    }
    return lines;
}

}  // namespace

std::vector<Viewpoint> readColmapViewpoints(const std::string& cameras_txt, const std::string& images_txt) {
    std::map<int, ColmapCamera> cameras;
    for (const auto& [number, line] : dataLines(cameras_txt)) {
        std::istringstream words(line);
        int id = 0;
        std::string model;
        ColmapCamera c;
        std::vector<double> p;
        words >> id >> model >> c.width >> c.height;
        for (double v; words >> v;) p.push_back(v);
        const auto need = [&, n = number](std::size_t count) {
            if (p.size() < count)
                throw FileError(cameras_txt,
                                model + " needs " + std::to_string(count) + " parameters, the line has " +
                                    std::to_string(p.size()),
                                FileLocation::atLine(n));
        };
        if (!words.eof() || c.width <= 0 || c.height <= 0)
            throw FileError(cameras_txt, "expected CAMERA_ID MODEL WIDTH HEIGHT PARAMS...",
                            FileLocation::atLine(number));
        if (model == "SIMPLE_PINHOLE" || model == "SIMPLE_RADIAL" || model == "RADIAL") {
            need(3);
            c.fx = c.fy = p[0];
            c.cx = p[1];
            c.cy = p[2];
            c.distortion = model != "SIMPLE_PINHOLE";
        } else if (model == "PINHOLE" || model == "OPENCV" || model == "FULL_OPENCV") {
            need(4);
            c.fx = p[0];
            c.fy = p[1];
            c.cx = p[2];
            c.cy = p[3];
            c.distortion = model != "PINHOLE";
        } else {
            throw FileError(
                cameras_txt,
                "camera model " + model +
                    " is not supported (SIMPLE_PINHOLE, PINHOLE, SIMPLE_RADIAL, RADIAL, OPENCV, FULL_OPENCV)",
                FileLocation::atLine(number));
        }
        if (!(c.fx > 0 && c.fy > 0))
            throw FileError(cameras_txt, "the focal length must be positive", FileLocation::atLine(number));
        cameras[id] = c;
    }
    std::vector<Viewpoint> views;
    // Each image takes two lines, its pose and then its 2-D points (possibly an empty line).
    const auto lines = dataLines(images_txt, true);
    for (std::size_t k = 0; k < lines.size(); ++k) {
        const auto& [number, line] = lines[k];
        if (line.find_first_not_of(" \t") == std::string::npos)
            continue;  // blank lines between or after images
        ++k;           // its points line
        std::istringstream words(line);
        int image_id = 0, camera_id = 0;
        double qw, qx, qy, qz, tx, ty, tz;
        std::string name;
        if (!(words >> image_id >> qw >> qx >> qy >> qz >> tx >> ty >> tz >> camera_id >> name))
            throw FileError(images_txt, "expected IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME",
                            FileLocation::atLine(number));
        const auto camera = cameras.find(camera_id);
        if (camera == cameras.end())
            throw FileError(images_txt,
                            "image " + name + " names camera " + std::to_string(camera_id) + ", which " +
                                cameras_txt + " does not have",
                            FileLocation::atLine(number));
        const Eigen::Quaterniond q(qw, qx, qy, qz);
        if (!(std::fabs(q.norm() - 1.0) < 1e-3))
            throw FileError(images_txt, "the rotation quaternion is not a unit quaternion",
                            FileLocation::atLine(number));
        Viewpoint v;
        v.name = std::filesystem::path(name).stem().string();
        v.width = camera->second.width;
        v.height = camera->second.height;
        v.fx = camera->second.fx;
        v.fy = camera->second.fy;
        v.cx = camera->second.cx;
        v.cy = camera->second.cy;
        v.had_distortion = camera->second.distortion;
        v.world_to_camera.linear() = q.normalized().toRotationMatrix();
        v.world_to_camera.translation() = Eigen::Vector3d(tx, ty, tz);
        views.push_back(v);
    }
    if (views.empty())
        throw FileError(images_txt, "no images (IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME)");
    return views;
}

std::vector<Viewpoint> readTumViewpoints(const std::string& trajectory, int width, int height, double fx,
                                         double fy, double cx, double cy) {
    if (width <= 0 || height <= 0 || !(fx > 0) || !(fy > 0))
        throw ParameterError("the intrinsics need a positive size and focal lengths");
    std::vector<Viewpoint> views;
    for (const StampedPose& pose : readTumTrajectory(trajectory)) {
        Viewpoint v;
        char name[48];
        std::snprintf(name, sizeof name, "%.6f", pose.time_s);
        v.name = name;
        v.width = width;
        v.height = height;
        v.fx = fx;
        v.fy = fy;
        v.cx = cx;
        v.cy = cy;
        v.world_to_camera = Eigen::Isometry3d(pose.pose.inverse().matrix());
        views.push_back(v);
    }
    if (views.empty()) throw FileError(trajectory, "no poses (timestamp tx ty tz qx qy qz qw)");
    return views;
}

render::View viewOf(const Viewpoint& v, double near_m, double far_m) {
    render::View view;
    // OpenCV's camera (y down, z forward) to the renderer's eye (y up, looking along −z).
    Eigen::Matrix4d flip = Eigen::Matrix4d::Identity();
    flip(1, 1) = flip(2, 2) = -1;
    view.view = flip * v.world_to_camera.matrix();
    // The image's edges lie half a pixel outside the first and last pixel centres.
    const double left = (-0.5 - v.cx) / v.fx, right = (v.width - 0.5 - v.cx) / v.fx;
    const double up = (v.cy + 0.5) / v.fy, down = -(v.height - 0.5 - v.cy) / v.fy;
    view.projection = render::perspectiveFromFov(std::atan(left), std::atan(right), std::atan(down),
                                                 std::atan(up), near_m, far_m);
    view.viewport = {0, 0, v.width, v.height};
    return view;
}

}  // namespace mrc::eval
