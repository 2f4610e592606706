// A VTK prop that draws Gaussian splats with core/render inside a VTK scene: VTK draws its own
// actors (meshes, points, widgets) first, then this prop's splats are depth-tested against them
// with the VTK camera's view and projection. They are drawn in the overlay pass, on the frame
// buffer itself: VTK's translucent pass renders into its order-independent-transparency buffers,
// whose weighted blending is not the splats' back-to-front compositing.
#pragma once

#include "mrc/model/gaussian_cloud.h"
#include "mrc/render/renderer.h"
#include "scene/studio_asset.h"

#include <vtkProp.h>

#include <memory>
#include <optional>

class vtkRenderer;

namespace mrc::studio {

class SplatProp : public vtkProp {
public:
    static SplatProp* New();
    vtkTypeMacro(SplatProp, vtkProp)

    // The cloud is shared with the scene, not copied; uploaded on the next render.
    void setCloud(std::shared_ptr<const GaussianCloud> cloud);
    void setStyle(const render::SplatStyle& style);  // mask and colour mode, without re-upload
    // The user's single colour and opacity, on top of the style (a scalar colouring wins over the colour).
    void setAppearance(const AssetAppearance& appearance);
    // A per-splat value coloured with the ramp over [min, max] (a residual map), over everything
    // else; empty values: none.
    void setScalarOverride(std::vector<float> values, float min, float max);
    void setModelTransform(const Eigen::Matrix4d& model_to_world);

    double* GetBounds() override;
    int RenderOverlay(vtkViewport* viewport) override;
    void ReleaseGraphicsResources(vtkWindow* window) override;

    const render::FrameStats* lastFrame() const;

    // The world point of the front-most visible splat centre within `radius_px` of the display
    // point (VTK display coordinates, origin bottom left) in `renderer`'s view; nullopt when none.
    std::optional<Eigen::Vector3d> pick(vtkRenderer* renderer, double display_x, double display_y, double radius_px = 6.0) const;

protected:
    SplatProp();
    ~SplatProp() override;

private:
    std::shared_ptr<const GaussianCloud> cloud_;
    std::unique_ptr<render::Renderer> renderer_;  // lives in the VTK window's context
    render::ObjectId object_ = 0;
    bool upload_pending_ = false, style_pending_ = false;
    render::SplatStyle style_;
    AssetAppearance appearance_;
    std::vector<float> override_scalars_;
    float override_min_ = 0.0f, override_max_ = 1.0f;
    Eigen::Matrix4d model_ = Eigen::Matrix4d::Identity();
    double model_bounds_[6] = {-1, 1, -1, 1, -1, 1};
    double bounds_[6] = {-1, 1, -1, 1, -1, 1};  // in the world
};

}  // namespace mrc::studio
