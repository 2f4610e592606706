// The "real world" the simulated headset's cameras see: a room scene (mesh, point cloud or 3DGS,
// read with core's loader into the world frame, which the simulator takes as its STAGE frame),
// rendered with core's renderer from each eye into an sRGB texture. It stands in for passthrough
// (XR_FB_passthrough, or the background of ALPHA_BLEND) and for the environment depth sensor.
// Without a scene file the world is a plain 4 x 2.6 x 5 m room, so passthrough is never blank.
#pragma once

#include "compositor.h"

#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace mrc::render {
class Renderer;
}

namespace mrc::xrsim {

struct PassthroughWorld {
    // In the runtime's context. Throws std::runtime_error naming the file when it cannot be read.
    PassthroughWorld(const std::filesystem::path& scene, const std::vector<std::string>& read_options, std::uint32_t width,
                     std::uint32_t height);
    ~PassthroughWorld();
    // Renders both eyes (sRGB colour and a depth texture with eye distance); returns the colour textures.
    std::array<GLuint, 2> render(const std::array<EyeView, 2>& eyes);
    // The distance along -z (eye-space z, m) the scene is at per pixel of a width x height view,
    // rows bottom to top; +infinity where nothing is (or only splats, which write no depth).
    std::vector<float> eyeDepth(const EyeView& view, std::uint32_t width, std::uint32_t height);
    std::string description;  // "habitat-simple_room.glb (mesh, 3 200 triangles)" or "the built-in room"
    std::uint32_t width, height;
    std::array<GLuint, 2> colour{}, depth{};
    std::array<GLuint, 2> fbo{};
    std::unique_ptr<render::Renderer> renderer;
    std::uint64_t rendered_frame = ~0ull;  // the frame the textures show
    GLuint depth_fbo = 0, depth_colour = 0, depth_target = 0;  // the depth sensor's view
    std::uint32_t depth_width = 0, depth_height = 0;
};

}  // namespace mrc::xrsim
