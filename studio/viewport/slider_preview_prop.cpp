#include "viewport/slider_preview_prop.h"

#include "viewport/render_bridge.h"

#include "mrc/render/geometry_style.h"
#include "mrc/render/mask_layer.h"

#include <vtkObjectFactory.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include <Eigen/Geometry>

namespace mrc::studio {
namespace {

// Splats and coloured assets as they are; points without colours in `fallback` (orange for the
// reconstruction, blue for the scan, as the overlay), so one tells them apart through the slider.
render::ObjectId uploadAsset(render::Renderer& renderer, const std::shared_ptr<const AssetData>& data, const Eigen::Vector3f& fallback) {
    if (const auto* splats = std::get_if<GaussianCloud>(data.get()))
        return renderer.upload(std::shared_ptr<const GaussianCloud>(data, splats));  // shared with the scene, not copied
    render::ObjectId id = 0;
    bool coloured = false;
    if (const auto* mesh = std::get_if<TriangleMesh>(data.get())) {
        id = renderer.upload(*mesh);
        coloured = true;  // vertex colours or materials
    } else {
        const auto& points = std::get<PointCloud>(*data);
        id = renderer.upload(points);
        coloured = points.hasColors();
    }
    if (!coloured) {
        render::GeometryStyle style;
        style.mode = render::GeometryColour::Uniform;
        style.colour = fallback;
        renderer.setStyle(id, style);
    }
    return id;
}

}  // namespace

vtkStandardNewMacro(SliderPreviewProp);

SliderPreviewProp::SliderPreviewProp() = default;
SliderPreviewProp::~SliderPreviewProp() = default;

void SliderPreviewProp::setAssets(std::shared_ptr<const AssetData> reconstruction, const Eigen::Matrix4d& reconstruction_to_world,
                                  std::shared_ptr<const AssetData> revealed, const Eigen::Matrix4d& revealed_to_world) {
    reconstruction_ = std::move(reconstruction);
    revealed_ = std::move(revealed);
    reconstruction_to_world_ = reconstruction_to_world;
    revealed_to_world_ = revealed_to_world;
    Eigen::AlignedBox3d box;
    if (reconstruction_) box.extend(placedBounds(positionsOf(*reconstruction_), reconstruction_to_world_));
    if (revealed_) box.extend(placedBounds(positionsOf(*revealed_), revealed_to_world_));
    if (!box.isEmpty())
        for (int k = 0; k < 3; ++k) bounds_[2 * k] = box.min()[k], bounds_[2 * k + 1] = box.max()[k];
    upload_pending_ = true;
    Modified();
}

void SliderPreviewProp::setSlider(const Eigen::Vector3d& centre_m, double radius_m, float lambda) {
    centre_ = centre_m;
    radius_ = radius_m;
    lambda_ = lambda;
    mask_pending_ = true;
    Modified();
}

double* SliderPreviewProp::GetBounds() { return bounds_; }

void SliderPreviewProp::upload() {
    renderer_ = std::make_unique<render::Renderer>();  // a fresh one: the previous objects and mask go with it
    if (reconstruction_)
        renderer_->setModelTransform(uploadAsset(*renderer_, reconstruction_, render::kOverlaySourceColour), reconstruction_to_world_);
    if (revealed_) {
        const render::ObjectId id = uploadAsset(*renderer_, revealed_, render::kOverlayTargetColour);
        renderer_->setModelTransform(id, revealed_to_world_);
        renderer_->setLayer(id, render::Layer::Revealed);
    }
    upload_pending_ = false;
    mask_pending_ = true;
}

int SliderPreviewProp::RenderOverlay(vtkViewport* viewport) {
    auto* vtk_renderer = vtkRenderer::SafeDownCast(viewport);
    auto* window = vtk_renderer ? vtkOpenGLRenderWindow::SafeDownCast(vtk_renderer->GetRenderWindow()) : nullptr;
    if (!window || (!reconstruction_ && !revealed_)) return 0;
    if (!renderer_ || upload_pending_) upload();
    if (mask_pending_) {
        render::MaskLayer slider;
        slider.mesh = render::hemisphereMesh(radius_);
        slider.lambda = lambda_;
        renderer_->setMaskLayer(slider);
        mask_pending_ = false;
    }
    const render::View view = viewOf(vtk_renderer);
    // The hemisphere faces the camera, as the headset's faces the user.
    const Eigen::Vector3d towards_eye = (view.eyePosition() - centre_).normalized();
    const Eigen::Affine3d pose = Eigen::Translation3d(centre_) * Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), towards_eye);
    renderer_->setMaskPose(pose.matrix());
    renderer_->render(std::span<const render::View>(&view, 1));
    resynchroniseVtkState(window);
    return 1;
}

void SliderPreviewProp::ReleaseGraphicsResources(vtkWindow*) {
    renderer_.reset();
    upload_pending_ = true;
}

}  // namespace mrc::studio
