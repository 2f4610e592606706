// The desktop 3D Slider: the registered reconstruction drawn everywhere except inside a
// hemisphere facing the camera, where the scan (or another asset) shows instead: the comparison
// the headset gives, previewed in the viewport. One core renderer holds both layers and the mask.
#pragma once

#include "mrc/model/scene.h"
#include "mrc/render/renderer.h"

#include <vtkProp.h>

#include <memory>

namespace mrc::studio {

class SliderPreviewProp : public vtkProp {
public:
    static SliderPreviewProp* New();
    vtkTypeMacro(SliderPreviewProp, vtkProp)

    // The reconstruction (drawn) and the revealed asset (only through the slider), each placed.
    void setAssets(std::shared_ptr<const AssetData> reconstruction, const Eigen::Matrix4d& reconstruction_to_world,
                   std::shared_ptr<const AssetData> revealed, const Eigen::Matrix4d& revealed_to_world);
    void setSlider(const Eigen::Vector3d& centre_m, double radius_m, float lambda = 0.0f);  // λ 1: inverted
    Eigen::Vector3d sliderCentre() const { return centre_; }
    double sliderRadius() const { return radius_; }

    double* GetBounds() override;
    int RenderOverlay(vtkViewport* viewport) override;
    void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
    SliderPreviewProp();
    ~SliderPreviewProp() override;

private:
    void upload();

    std::shared_ptr<const AssetData> reconstruction_, revealed_;
    Eigen::Matrix4d reconstruction_to_world_ = Eigen::Matrix4d::Identity(), revealed_to_world_ = Eigen::Matrix4d::Identity();
    std::unique_ptr<render::Renderer> renderer_;
    bool upload_pending_ = false, mask_pending_ = false;
    Eigen::Vector3d centre_ = Eigen::Vector3d::Zero();
    double radius_ = 0.5;
    float lambda_ = 0.0f;
    double bounds_[6] = {-1, 1, -1, 1, -1, 1};
};

}  // namespace mrc::studio
