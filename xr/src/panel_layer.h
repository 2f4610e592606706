// A quad layer fixed in the room (STAGE) showing an image the program draws on the CPU: the
// questionnaire panel. The image is uploaded only when it changed.
#pragma once

#include <Eigen/Geometry>
#include <QImage>
#include "quad_swapchain.h"

#include <openxr/openxr.h>

namespace mrc::xr {

class PanelLayer {
public:
    // In the application's current GL context; throws std::runtime_error on an OpenXR failure.
    PanelLayer(XrSession session, XrSpace world, int width_px, int height_px, float width_m, float height_m);
    void upload(const QImage& image);  // RGBA8888 premultiplied, width_px x height_px
    void setPose(const Eigen::Isometry3d& pose_in_world);
    const XrCompositionLayerBaseHeader* layer() const;  // nullptr before the first upload

private:
    QuadSwapchain swapchain_;
    XrCompositionLayerQuad quad_{XR_TYPE_COMPOSITION_LAYER_QUAD};
    int width_, height_;
    bool uploaded_ = false;
};

}  // namespace mrc::xr
