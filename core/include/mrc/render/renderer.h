// The OpenGL 4.5 splat renderer shared by the studio's viewports and the headset: objects are
// uploaded once, moved by model transforms, restyled (colour mode, mask) without re-upload, and
// drawn for one or more views (stereo: one sort per frame from the centre eye, projection and SH
// per eye). Needs a current GL 4.3+ context with shader storage buffers.
#pragma once

#include "mrc/model/gaussian_cloud.h"
#include "mrc/render/camera.h"
#include "mrc/render/image.h"
#include "mrc/render/splat_style.h"

#include <memory>
#include <span>

namespace mrc::render {

using ObjectId = int;

struct FrameStats {
    bool sorted = false;       // false when the view had not changed and the last order was reused
    double sort_ms = 0.0;
    std::size_t splats_drawn = 0;
};

class Renderer {
public:
    Renderer();  // compiles the shaders in the current context; throws mrc::Error with the log
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    ObjectId upload(const GaussianCloud& cloud);
    void remove(ObjectId id);
    void setModelTransform(ObjectId id, const Eigen::Matrix4d& model_to_world);
    void setStyle(ObjectId id, const SplatStyle& style);  // scalars and mask re-uploaded, splats not
    void setVisible(ObjectId id, bool visible);

    // Draws every visible object into the currently bound framebuffer, one pass per view (the
    // caller clears). Premultiplied colour, alpha = coverage.
    void render(std::span<const View> views);
    // Renders into an offscreen float target and reads it back over `background`.
    RenderImage renderToImage(const View& view, const Eigen::Vector3f& background = Eigen::Vector3f::Zero());

    const FrameStats& lastFrame() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace mrc::render
