// The paper's 3D Slider and its prototyped alternatives, as a mask for core/render's renderer:
//  - Hemisphere: a hemisphere that follows the left controller (position, yaw only, as in the
//    paper's prototype; the dome faces the user), radius on the left thumbstick; inside it the
//    real room, outside the reconstruction; inverted, the other way round;
//  - MiniWindow: a square cut-plane 25 cm in front of the hand, facing the user;
//  - Interchange: the whole view switches between the reconstruction and the room;
//  - Opacity: the reconstruction over the room at opacity λ, λ on the thumbstick.
// X on the left controller inverts (or switches, in Interchange), Y steps to the next mode.
#pragma once

#include "mrc/render/mask_layer.h"

#include <Eigen/Geometry>

#include <optional>
#include <string>

namespace mrc::xr {

enum class SliderMode { Hemisphere, MiniWindow, Interchange, Opacity };
std::string sliderModeName(SliderMode mode);

struct SliderInput {
    bool hand_tracked = false;
    Eigen::Isometry3d hand_in_stage = Eigen::Isometry3d::Identity();  // the left controller's grip
    Eigen::Vector3d head_in_stage = Eigen::Vector3d::Zero();
    float stick_y = 0.f;         // left thumbstick, -1..1
    bool invert_pressed = false; // went down this frame
    bool mode_pressed = false;
    double dt_s = 0.0;
};

class Slider {
public:
    static constexpr double kMinRadiusM = 0.1, kMaxRadiusM = 2.0;
    void update(const SliderInput& input);
    SliderMode mode = SliderMode::Hemisphere;
    double radius_m = 0.4;
    bool inverted = false;
    double opacity = 0.5;       // Opacity mode's λ
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // the mask's frame in STAGE
    // The mask to draw with, or none (Interchange); shape_changed says the renderer needs a new one.
    std::optional<render::MaskLayer> mask() const;
    bool hasMask() const { return mode != SliderMode::Interchange; }
    bool shape_changed = true;
    // Interchange and inversion decide which renderer layer the reconstruction is on: true =
    // Revealed (seen only through the mask), false = Reconstruction (everywhere but the mask).
    bool reconstructionOnRevealedLayer() const { return inverted && mode != SliderMode::Opacity; }
    bool reconstructionVisible() const { return mode != SliderMode::Interchange || !inverted; }
};

}  // namespace mrc::xr
