// Cameras and views for the renderer. Conventions are OpenGL's and OpenXR's: a view matrix maps
// world to eye space, where the eye looks along -z with y up; projections map eye space to clip
// space; window coordinates have their origin at the bottom-left corner of the viewport.
#pragma once

#include <Eigen/Geometry>

#include <nlohmann/json_fwd.hpp>

#include <vector>

namespace mrc::render {

struct Viewport {
    int x = 0, y = 0, width = 0, height = 0;  // pixels
};

// One eye (or the one desktop camera): asymmetric projections (headset FOVs) are fine.
struct View {
    Eigen::Matrix4d view = Eigen::Matrix4d::Identity();        // world -> eye
    Eigen::Matrix4d projection = Eigen::Matrix4d::Identity();  // eye -> clip
    Viewport viewport;
    Eigen::Vector3d eyePosition() const;                       // in world coordinates
};

// A symmetric perspective projection; fov_y_deg is the vertical field of view.
Eigen::Matrix4d perspective(double fov_y_deg, double aspect, double near_m, double far_m);
// From the four half-angles of an OpenXR XrFovf (left and down negative), radians.
Eigen::Matrix4d perspectiveFromFov(double angle_left, double angle_right, double angle_down, double angle_up, double near_m,
                                   double far_m);
Eigen::Matrix4d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up);

// The default view of every tool (the studio's Iso view, `render`'s auto camera, the reports):
// from front-above-right in the world's +y-up frame, 50° vertical field of view.
inline Eigen::Vector3d defaultViewDirection() { return Eigen::Vector3d(0.45, 0.35, 0.82).normalized(); }
constexpr double kDefaultFovYDeg = 50.0;

// A camera that frames `bounds` from the front-above diagonal at a 50 degree vertical FOV, with
// `up` up (-y for RDF captures such as INRIA PLY files).
View autoView(const Eigen::AlignedBox3d& bounds, int width, int height, const Eigen::Vector3d& up = Eigen::Vector3d::UnitY());

// {"eye": [x,y,z], "target": [x,y,z], "up": [0,1,0], "fov_y_deg": 50, "near_m": 0.05, "far_m": 500}
// (or {"view": 16 numbers row-major, "fov_y_deg": ...}); throws ParameterError naming the field.
View viewFromJson(const nlohmann::json& j, int width, int height);

}  // namespace mrc::render
