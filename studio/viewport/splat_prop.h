// A VTK prop that draws Gaussian splats with core/render inside a VTK scene: VTK draws its own
// actors (meshes, points, widgets) first, then this prop's splats are depth-tested against them
// with the VTK camera's view and projection. They are drawn in the overlay pass, on the frame
// buffer itself: VTK's translucent pass renders into its order-independent-transparency buffers,
// whose weighted blending is not the splats' back-to-front compositing.
#pragma once

#include "mrc/model/gaussian_cloud.h"
#include "mrc/render/renderer.h"

#include <vtkProp.h>

#include <memory>

namespace mrc::studio {

class SplatProp : public vtkProp {
public:
    static SplatProp* New();
    vtkTypeMacro(SplatProp, vtkProp)

    // The cloud is shared with the scene, not copied; uploaded on the next render.
    void setCloud(std::shared_ptr<const GaussianCloud> cloud);
    void setStyle(const render::SplatStyle& style);  // mask and colour mode, without re-upload
    void setModelTransform(const Eigen::Matrix4d& model_to_world);

    double* GetBounds() override;
    int RenderOverlay(vtkViewport* viewport) override;
    void ReleaseGraphicsResources(vtkWindow* window) override;

    const render::FrameStats* lastFrame() const;

protected:
    SplatProp();
    ~SplatProp() override;

private:
    std::shared_ptr<const GaussianCloud> cloud_;
    std::unique_ptr<render::Renderer> renderer_;  // lives in the VTK window's context
    render::ObjectId object_ = 0;
    bool upload_pending_ = false, style_pending_ = false;
    render::SplatStyle style_;
    Eigen::Matrix4d model_ = Eigen::Matrix4d::Identity();
    double bounds_[6] = {-1, 1, -1, 1, -1, 1};
};

}  // namespace mrc::studio
