#include "mrc/render/camera.h"

#include "mrc/util/error.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace mrc::render {

Eigen::Vector3d View::eyePosition() const {
    const Eigen::Matrix4d inverse = view.inverse();
    return inverse.block<3, 1>(0, 3);
}

Eigen::Matrix4d perspectiveFromFov(double left, double right, double down, double up, double near_m, double far_m) {
    const double l = std::tan(left), r = std::tan(right), d = std::tan(down), u = std::tan(up);
    Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
    p(0, 0) = 2.0 / (r - l);
    p(0, 2) = (r + l) / (r - l);
    p(1, 1) = 2.0 / (u - d);
    p(1, 2) = (u + d) / (u - d);
    p(2, 2) = -(far_m + near_m) / (far_m - near_m);
    p(2, 3) = -2.0 * far_m * near_m / (far_m - near_m);
    p(3, 2) = -1.0;
    return p;
}

Eigen::Matrix4d perspective(double fov_y_deg, double aspect, double near_m, double far_m) {
    const double half_y = 0.5 * fov_y_deg * M_PI / 180.0;
    const double half_x = std::atan(std::tan(half_y) * aspect);
    return perspectiveFromFov(-half_x, half_x, -half_y, half_y, near_m, far_m);
}

Eigen::Matrix4d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up) {
    const Eigen::Vector3d f = (target - eye).normalized();
    Eigen::Vector3d s = f.cross(up);
    if (s.norm() < 1e-9) s = f.unitOrthogonal();  // looking straight along `up`
    s.normalize();
    const Eigen::Vector3d u = s.cross(f);
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.block<1, 3>(0, 0) = s.transpose();
    m.block<1, 3>(1, 0) = u.transpose();
    m.block<1, 3>(2, 0) = -f.transpose();
    m(0, 3) = -s.dot(eye);
    m(1, 3) = -u.dot(eye);
    m(2, 3) = f.dot(eye);
    return m;
}

View autoView(const Eigen::AlignedBox3d& bounds, int width, int height, const Eigen::Vector3d& up) {
    View v;
    v.viewport = {0, 0, width, height};
    const Eigen::Vector3d centre = bounds.isEmpty() ? Eigen::Vector3d(Eigen::Vector3d::Zero()) : Eigen::Vector3d(bounds.center());
    const double radius = bounds.isEmpty() ? 1.0 : std::max(0.5 * bounds.diagonal().norm(), 1e-3);
    constexpr double fov_y_deg = kDefaultFovYDeg;
    const double distance = radius / std::sin(0.5 * fov_y_deg * M_PI / 180.0);
    // Front-above-right, in a frame where `up` is up: rotate the y-up offset onto `up`.
    const Eigen::Quaterniond to_up = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitY(), up.normalized());
    const Eigen::Vector3d eye = centre + distance * (to_up * defaultViewDirection());
    v.view = lookAt(eye, centre, up);
    v.projection = perspective(fov_y_deg, static_cast<double>(width) / height, std::max(distance - radius, distance * 1e-3) * 0.5,
                               (distance + radius) * 2.0);
    return v;
}

namespace {

Eigen::Vector3d vector3(const nlohmann::json& j, const char* name) {
    const auto& a = j.at(name);
    if (!a.is_array() || a.size() != 3) throw ParameterError(std::string("camera: '") + name + "' must be 3 numbers");
    Eigen::Vector3d v(a[0].get<double>(), a[1].get<double>(), a[2].get<double>());
    if (!v.allFinite()) throw ParameterError(std::string("camera: '") + name + "' is not finite");
    return v;
}

}  // namespace

View viewFromJson(const nlohmann::json& j, int width, int height) {
    try {
        View v;
        v.viewport = {0, 0, width, height};
        if (j.contains("view")) {
            const auto& m = j.at("view");
            if (!m.is_array() || m.size() != 16) throw ParameterError("camera: 'view' must be 16 numbers (row-major)");
            for (int k = 0; k < 16; ++k) v.view(k / 4, k % 4) = m[k].get<double>();
        } else {
            const Eigen::Vector3d eye = vector3(j, "eye"), target = vector3(j, "target");
            if ((target - eye).norm() < 1e-9) throw ParameterError("camera: 'eye' and 'target' coincide");
            const Eigen::Vector3d up = j.contains("up") ? vector3(j, "up") : Eigen::Vector3d::UnitY();
            v.view = lookAt(eye, target, up);
        }
        const double fov = j.value("fov_y_deg", 50.0), near_m = j.value("near_m", 0.05), far_m = j.value("far_m", 500.0);
        if (!(fov > 1 && fov < 179)) throw ParameterError("camera: 'fov_y_deg' must be in (1, 179)");
        if (!(near_m > 0 && far_m > near_m)) throw ParameterError("camera: need 0 < near_m < far_m");
        v.projection = perspective(fov, static_cast<double>(width) / height, near_m, far_m);
        if (!v.view.allFinite()) throw ParameterError("camera: the view matrix is not finite");
        return v;
    } catch (const nlohmann::json::exception& e) {
        throw ParameterError(std::string("camera: ") + e.what());
    }
}

}  // namespace mrc::render
