// The CPU reference renderer: a plain, readable rasteriser of exactly the model the GL renderer
// draws (same projection, extent, falloff, SH and back-to-front order of centre depths),
// composited per pixel in double precision. The oracle for the GL path's tests, and the fallback
// where no GL is available.
#pragma once

#include "mrc/model/gaussian_cloud.h"
#include "mrc/render/camera.h"
#include "mrc/render/image.h"
#include "mrc/render/splat_style.h"

namespace mrc::render {

struct CpuRenderOptions {
    Eigen::Vector3f background{0.0f, 0.0f, 0.0f};
};

// `model` maps the cloud's frame to the world. The image has the view's viewport size.
RenderImage renderSplatsCpu(const GaussianCloud& cloud, const Eigen::Matrix4d& model, const View& view, const SplatStyle& style = {},
                            const CpuRenderOptions& options = {});

}  // namespace mrc::render
