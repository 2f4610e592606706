// The simulated devices: a head and two Touch-like controllers, their poses in the STAGE frame
// (floor origin, +y up, metres; the same frame the "real world" scene is placed in) and their
// buttons and axes. Filled each frame from the input script or from the desktop window.
#pragma once

#include <Eigen/Geometry>

#include <array>

namespace mrc::xrsim {

struct Pose {
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Isometry3d isometry() const {
        Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
        m.linear() = orientation.normalized().toRotationMatrix();
        m.translation() = position;
        return m;
    }
    static Pose from(const Eigen::Isometry3d& m) {
        Pose p;
        p.orientation = Eigen::Quaterniond(m.rotation()).normalized();
        p.position = m.translation();
        return p;
    }
};

enum Hand { kLeft = 0, kRight = 1 };

struct ControllerState {
    bool tracked = true;
    Pose grip;                    // the palm; aim is grip tilted down by kAimPitchRad (as Touch controllers)
    float trigger = 0.f, squeeze = 0.f;
    Eigen::Vector2f thumbstick = Eigen::Vector2f::Zero();
    bool thumbstick_click = false;
    bool button_lower = false;    // X on the left, A on the right
    bool button_upper = false;    // Y on the left, B on the right
    bool menu = false;            // the left controller's menu button
    float haptic_amplitude = 0.f;  // last vibration the application asked for (0 when stopped)
    Pose aim() const;
};

struct DeviceState {
    Pose head;  // the centre between the eyes
    std::array<ControllerState, 2> hands;
    static DeviceState standing(double head_height_m);  // at the stage origin, looking along -z
};

}  // namespace mrc::xrsim
