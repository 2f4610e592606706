#include "slider.h"

#include <algorithm>
#include <cmath>

namespace mrc::xr {

std::string sliderModeName(SliderMode mode) {
    switch (mode) {
    case SliderMode::Hemisphere: return "hemisphere";
    case SliderMode::MiniWindow: return "mini-window";
    case SliderMode::Interchange: return "interchange";
    case SliderMode::Opacity: return "opacity";
    }
    return "?";
}

void Slider::update(const SliderInput& in) {
    if (in.mode_pressed) {
        mode = static_cast<SliderMode>((static_cast<int>(mode) + 1) % 4);
        shape_changed = true;
    }
    if (in.invert_pressed) {
        inverted = !inverted;
        shape_changed = true;
    }
    // The thumbstick: radius at 0.5 m/s, or opacity at 0.5/s.
    const double rate = static_cast<double>(in.stick_y) * in.dt_s * 0.5;
    if (mode == SliderMode::Opacity && rate != 0.0) {
        opacity = std::clamp(opacity + rate, 0.0, 1.0);
        shape_changed = true;
    } else if ((mode == SliderMode::Hemisphere || mode == SliderMode::MiniWindow) && rate != 0.0) {
        radius_m = std::clamp(radius_m + rate, kMinRadiusM, kMaxRadiusM);
        shape_changed = true;
    }
    if (mode == SliderMode::Opacity) {
        pose = Eigen::Isometry3d::Identity();
        pose.translation() = in.head_in_stage;  // a box around the viewer: everything is "inside"
        return;
    }
    if (!in.hand_tracked) return;  // keep the last pose while the controller is lost
    // Yaw only: the dome's +z turns towards the user, upright whatever the wrist does.
    Eigen::Vector3d towards_user = in.head_in_stage - in.hand_in_stage.translation();
    towards_user.y() = 0.0;
    const double yaw = towards_user.squaredNorm() > 1e-8 ? std::atan2(towards_user.x(), towards_user.z()) : 0.0;
    pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()).toRotationMatrix();
    pose.translation() = in.hand_in_stage.translation();
    if (mode == SliderMode::MiniWindow) pose.translation() += pose.linear() * Eigen::Vector3d(0, 0, -0.25);
}

std::optional<render::MaskLayer> Slider::mask() const {
    render::MaskLayer layer;
    switch (mode) {
    case SliderMode::Interchange: return std::nullopt;
    case SliderMode::Hemisphere: layer.mesh = render::hemisphereMesh(radius_m); break;
    case SliderMode::MiniWindow: layer.mesh = render::planeMesh(radius_m * 0.75); break;
    case SliderMode::Opacity:
        // α = 1 − λ inside: out = reconstruction · λ + room · (1 − λ).
        layer.mesh = render::boxMesh(Eigen::Vector3d::Constant(50.0));
        layer.lambda = static_cast<float>(opacity);
        break;
    }
    layer.model = pose.matrix();
    return layer;
}

}  // namespace mrc::xr
