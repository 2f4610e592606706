#include "viewport/splat_prop.h"

#include "viewport/render_bridge.h"

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>

#include <epoxy/gl.h>

namespace mrc::studio {

vtkStandardNewMacro(SplatProp);

SplatProp::SplatProp() = default;
SplatProp::~SplatProp() = default;  // ReleaseGraphicsResources frees GL objects while the context lives

void SplatProp::setCloud(std::shared_ptr<const GaussianCloud> cloud) {
    cloud_ = std::move(cloud);
    upload_pending_ = true;
    const Eigen::AlignedBox3d box = cloud_ ? placedBounds(cloud_->means) : Eigen::AlignedBox3d();
    if (!box.isEmpty())
        for (int k = 0; k < 3; ++k) model_bounds_[2 * k] = box.min()[k], model_bounds_[2 * k + 1] = box.max()[k];
    Modified();
}

void SplatProp::setStyle(const render::SplatStyle& style) {
    style_ = style;
    style_pending_ = true;
    Modified();
}

void SplatProp::setAppearance(const AssetAppearance& appearance) {
    appearance_ = appearance;
    style_pending_ = true;
    Modified();
}

void SplatProp::setScalarOverride(std::vector<float> values, float min, float max) {
    override_scalars_ = std::move(values);
    override_min_ = min;
    override_max_ = max;
    style_pending_ = true;
    Modified();
}

void SplatProp::setModelTransform(const Eigen::Matrix4d& model_to_world) {
    model_ = model_to_world;
    Modified();
}

double* SplatProp::GetBounds() {
    // The cloud's box in the world: the corners of its model-frame box moved by the model transform.
    Eigen::AlignedBox3d world;
    for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector4d p(model_bounds_[corner & 1 ? 1 : 0], model_bounds_[corner & 2 ? 3 : 2], model_bounds_[corner & 4 ? 5 : 4], 1.0);
        world.extend((model_ * p).head<3>());
    }
    for (int k = 0; k < 3; ++k) bounds_[2 * k] = world.min()[k], bounds_[2 * k + 1] = world.max()[k];
    return bounds_;
}

std::optional<Eigen::Vector3d> SplatProp::pick(vtkRenderer* renderer, double display_x, double display_y, double radius_px) const {
    if (!cloud_ || !const_cast<SplatProp*>(this)->GetVisibility()) return std::nullopt;  // VTK getters are not const
    int width = 0, height = 0, x0 = 0, y0 = 0;
    renderer->GetTiledSizeAndOrigin(&width, &height, &x0, &y0);
    vtkCamera* camera = renderer->GetActiveCamera();
    const Eigen::Matrix4d view = toEigen(camera->GetModelViewTransformMatrix());
    const Eigen::Matrix4d projection = toEigen(camera->GetProjectionTransformMatrix(static_cast<double>(width) / std::max(height, 1), -1, 1));
    const Eigen::Matrix4f clip_from_model = (projection * view * model_).cast<float>();
    const bool hide_masked = !style_.mask.empty() && style_.mask_effect == render::MaskEffect::Hide;
    const float r2 = static_cast<float>(radius_px * radius_px);
    const float px = static_cast<float>(display_x - x0), py = static_cast<float>(display_y - y0);
    struct Candidate {
        std::size_t index;
        float depth, distance2;  // view depth (clip w), squared screen distance
    };
    std::vector<Candidate> candidates;
    // Every centre projected: a few milliseconds for a million splats, and exact, unlike a depth
    // read-back (splats write no depth).
    for (std::size_t i = 0; i < cloud_->size(); ++i) {
        if (hide_masked && style_.mask[i]) continue;
        if (cloud_->alpha(i) * appearance_.opacity < 0.1f) continue;  // near-transparent splats are not what one clicks on
        const Eigen::Vector4f c = clip_from_model * Eigen::Vector4f(cloud_->means[3 * i], cloud_->means[3 * i + 1], cloud_->means[3 * i + 2], 1.0f);
        if (!(c.w() > 0.0f) || c.z() < -c.w()) continue;  // behind the camera or the near plane
        const float sx = (c.x() / c.w() * 0.5f + 0.5f) * static_cast<float>(width) - px;
        const float sy = (c.y() / c.w() * 0.5f + 0.5f) * static_cast<float>(height) - py;
        const float d2 = sx * sx + sy * sy;
        if (d2 <= r2) candidates.push_back({i, c.w(), d2});
    }
    if (candidates.empty()) return std::nullopt;
    // The front surface: splats within a splat's size (or 1 % of the depth) of the front-most one;
    // of those, the one nearest the cursor.
    const auto front = std::min_element(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) { return a.depth < b.depth; });
    const float thickness = std::max(0.01f * front->depth, 3.0f * cloud_->sigma(front->index).maxCoeff());  // σ of a surfel's normal is 0
    std::size_t best = front->index;
    float best_d2 = front->distance2;
    for (const Candidate& c : candidates)
        if (c.depth <= front->depth + thickness && c.distance2 < best_d2) best = c.index, best_d2 = c.distance2;
    return (model_ * cloud_->mean(best).cast<double>().homogeneous()).head<3>();
}

int SplatProp::RenderOverlay(vtkViewport* viewport) {
    auto* vtk_renderer = vtkRenderer::SafeDownCast(viewport);
    auto* window = vtk_renderer ? vtkOpenGLRenderWindow::SafeDownCast(vtk_renderer->GetRenderWindow()) : nullptr;
    if (!cloud_ || !window) return 0;
    if (!renderer_) renderer_ = std::make_unique<render::Renderer>();
    if (upload_pending_) {
        if (object_) renderer_->remove(object_);
        object_ = renderer_->upload(cloud_);
        upload_pending_ = false;
        style_pending_ = true;
    }
    if (style_pending_) {
        render::SplatStyle style = style_;
        style.opacity = appearance_.opacity;
        if (appearance_.single_colour && style.mode == render::ColourMode::Sh) {
            style.mode = render::ColourMode::Tint;
            style.tint = Eigen::Vector3f(appearance_.colour[0], appearance_.colour[1], appearance_.colour[2]);
        }
        if (!override_scalars_.empty() && override_scalars_.size() == cloud_->size()) {
            style.mode = render::ColourMode::Scalar;
            style.scalar = override_scalars_;
            style.scalar_min = override_min_;
            style.scalar_max = override_max_;
        }
        renderer_->setStyle(object_, style);
        style_pending_ = false;
    }
    renderer_->setModelTransform(object_, model_);

    const render::View view = viewOf(vtk_renderer);
    renderer_->render(std::span<const render::View>(&view, 1));
    resynchroniseVtkState(window);
    return 1;
}

void SplatProp::ReleaseGraphicsResources(vtkWindow*) {
    renderer_.reset();
    object_ = 0;
    upload_pending_ = cloud_ != nullptr;
}

const render::FrameStats* SplatProp::lastFrame() const { return renderer_ ? &renderer_->lastFrame() : nullptr; }

}  // namespace mrc::studio
