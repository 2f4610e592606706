// The simulator's compositor: the specification's painter's algorithm (layer 0 first) in linear
// light (blending into sRGB targets), premultiplied "over" blending (colour + (1 - alpha) * below), projection layers
// reprojected by rotation to the display pose (as real runtimes' timewarp), quad layers placed in
// their space, and the passthrough layer from the simulated cameras. Then the environment blend:
// OPAQUE composites over black, ALPHA_BLEND over the real world. Output per eye is sRGB-encoded,
// what the headset's displays would show; the capture and the desktop window read it.
#pragma once

#include "openxr_includes.h"

#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <vector>

namespace mrc::xrsim {

struct EyeView {
    Eigen::Isometry3d eye_in_stage = Eigen::Isometry3d::Identity();
    XrFovf fov{};
};

struct LayerSource {  // one sub-image of a swapchain
    GLuint texture = 0;
    GLenum target = GL_TEXTURE_2D;
    std::uint32_t array_index = 0;
    XrRect2Di rect{};
    std::uint32_t width = 0, height = 0;  // of the swapchain image
    GLsync fence = nullptr;               // the application's release fence, waited on before sampling
};

struct CompositeLayer {
    enum class Type { Projection, Quad, Passthrough } type = Type::Projection;
    XrCompositionLayerFlags flags = 0;
    // Projection: one view per eye, its orientation in STAGE and its field of view.
    std::array<LayerSource, 2> views{};
    std::array<Eigen::Quaterniond, 2> view_orientation{Eigen::Quaterniond::Identity(), Eigen::Quaterniond::Identity()};
    std::array<XrFovf, 2> view_fov{};
    // Quad: the image, its pose in STAGE, its size (m) and which eyes see it.
    LayerSource quad{};
    Eigen::Isometry3d quad_in_stage = Eigen::Isometry3d::Identity();
    XrExtent2Df quad_size{1.f, 1.f};
    XrEyeVisibility visibility = XR_EYE_VISIBILITY_BOTH;
    // Passthrough: the opacity of the camera image (XrPassthroughStyleFB::textureOpacityFactor).
    float opacity = 1.f;
};

class Compositor {
public:
    Compositor(std::uint32_t eye_width, std::uint32_t eye_height);  // in the runtime's context; throws on a shader error
    ~Compositor();
    Compositor(const Compositor&) = delete;
    Compositor& operator=(const Compositor&) = delete;

    // world[eye]: the simulated camera image per eye (sRGB texture) or 0 where there is none.
    void composite(const std::vector<CompositeLayer>& layers, const std::array<EyeView, 2>& eyes,
                   XrEnvironmentBlendMode blend_mode, const std::array<GLuint, 2>& world);
    GLuint eyeTexture(int eye) const { return output_[eye]; }
    std::uint32_t width() const { return width_; }
    std::uint32_t height() const { return height_; }
    // The composited eye as 8-bit RGBA, rows top to bottom.
    std::vector<std::uint8_t> readEye(int eye) const;

private:
    void drawLayer(const CompositeLayer& layer, int eye, const EyeView& view, const std::array<GLuint, 2>& world);
    std::uint32_t width_, height_;
    GLuint program_ = 0, vao_ = 0;
    struct Uniforms {
        GLint mode = -1, opacity = -1, display_to_layer = -1, layer_fov = -1, eye_in_quad = -1, quad_size = -1, rect = -1;
        GLint use_array = -1, array_layer = -1, source_alpha = -1, unpremultiplied = -1, display_fov = -1;
    } u_;
    std::array<GLuint, 2> output_{};  // SRGB8_ALPHA8, what the displays show
    std::array<GLuint, 2> output_fbo_{};
};

}  // namespace mrc::xrsim
