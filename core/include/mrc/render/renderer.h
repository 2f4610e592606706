// The OpenGL 4.5 renderer shared by the studio's viewports and the headset: splats, meshes and
// point clouds are uploaded once, moved by model transforms, restyled (colour mode, mask) without
// re-upload, and drawn for one or more views (stereo: one sort per frame from the centre eye,
// projection and SH per eye). Opaque geometry is drawn first with depth; splats are depth-tested
// against it and blended. Needs a current GL 4.3+ context with shader storage buffers.
#pragma once

#include "mrc/model/gaussian_cloud.h"
#include "mrc/model/point_cloud.h"
#include "mrc/model/triangle_mesh.h"
#include "mrc/render/camera.h"
#include "mrc/render/geometry_style.h"
#include "mrc/render/image.h"
#include "mrc/render/mask_layer.h"
#include "mrc/render/splat_style.h"

#include <memory>
#include <span>

namespace mrc::render {

using ObjectId = int;

// Where the per-frame depth sort runs. Auto times both on an object's first sort (the GPU on a
// 64 Ki-splat trial scaled by n log² n) and keeps the faster: the CPU radix sort wins on llvmpipe,
// a compute-shader bitonic sort on discrete GPUs.
enum class SortBackend { Auto, Cpu, Gpu };

struct FrameStats {
    bool sorted = false;       // false when the view had not changed and the last order was reused
    double sort_ms = 0.0;
    SortBackend sort_backend = SortBackend::Cpu;  // what the last sort used
    // Auto's first sort of an object measures both: the GPU trial scaled to the full count and the
    // CPU sort (ms); 0 on frames that made no such trial. Later sorts of that object use the faster.
    double auto_gpu_estimate_ms = 0.0, auto_cpu_ms = 0.0;
    std::size_t splats_drawn = 0;
};

class Renderer {
public:
    Renderer();  // compiles the shaders in the current context; throws mrc::Error with the log
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    ObjectId upload(const GaussianCloud& cloud);  // copies the cloud
    // Shares it instead (a scene's asset): no copy, and its SH bands are read in place where the
    // context allows. The cloud must not change while uploaded.
    ObjectId upload(std::shared_ptr<const GaussianCloud> cloud);
    ObjectId upload(const TriangleMesh& mesh);   // vertex colours or materials with their textures
    ObjectId upload(const PointCloud& cloud);
    void remove(ObjectId id);
    void setModelTransform(ObjectId id, const Eigen::Matrix4d& model_to_world);
    void setStyle(ObjectId id, const SplatStyle& style);        // a splat object: scalars and mask re-uploaded, splats not
    void setStyle(ObjectId id, const GeometryStyle& style);     // a mesh or point cloud
    void setVisible(ObjectId id, bool visible);
    void setLayer(ObjectId id, Layer layer);  // Reconstruction by default; Revealed shows only through the mask

    // The 3D Slider (see mask_layer.h). While set, render() draws both layers offscreen and
    // composites them through the mask into the bound framebuffer; without it, only the
    // reconstruction layer is drawn.
    void setMaskLayer(const MaskLayer& mask);  // throws ParameterError (no faces, λ outside [0, 1], texture without UVs)
    void setMaskPose(const Eigen::Matrix4d& model_to_world);  // moves the slider without re-upload
    void clearMaskLayer();

    // Draws every visible object into the currently bound framebuffer, one pass per view (the
    // caller clears). Premultiplied colour, alpha = coverage.
    void render(std::span<const View> views);
    // Renders into an offscreen float target and reads it back over `background`; the depth image
    // holds the opaque geometry's eye depth (splats do not write depth).
    RenderImage renderToImage(const View& view, const Eigen::Vector3f& background = Eigen::Vector3f::Zero());
    // Several views into one width x height image (stereo side by side, as a headset's swapchain
    // holds both eyes); each view's viewport places it.
    RenderImage renderToImage(std::span<const View> views, int width, int height,
                              const Eigen::Vector3f& background = Eigen::Vector3f::Zero());

    const FrameStats& lastFrame() const;
    // Cpu or Gpu forces one (Gpu throws ParameterError without compute shaders); Auto measures.
    void setSortBackend(SortBackend backend);
    bool hasGpuSort() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace mrc::render
