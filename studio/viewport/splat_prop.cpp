#include "viewport/splat_prop.h"

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>

#include <epoxy/gl.h>

namespace mrc::studio {
namespace {

Eigen::Matrix4d toEigen(vtkMatrix4x4* m) {
    Eigen::Matrix4d out;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) out(r, c) = m->GetElement(r, c);
    return out;
}

// The renderer changes GL state behind VTK's cache: tell VTK what it is now.
void resynchroniseVtkState(vtkOpenGLRenderWindow* window) {
    vtkOpenGLState* state = window->GetState();
    state->ResetGLBlendFuncState();
    state->ResetGLBlendEquationState();
    state->ResetGLDepthFuncState();
    state->ResetGLDepthMaskState();
    state->ResetGLViewportState();
    state->ResetGLCullFaceState();
    state->ResetGLActiveTexture();
    for (const unsigned int cap : {GL_BLEND, GL_DEPTH_TEST, GL_CULL_FACE, GL_SCISSOR_TEST}) state->ResetEnumState(cap);
    window->GetShaderCache()->ReleaseCurrentShader();
}

}  // namespace

vtkStandardNewMacro(SplatProp);

SplatProp::SplatProp() = default;
SplatProp::~SplatProp() = default;  // ReleaseGraphicsResources frees GL objects while the context lives

void SplatProp::setCloud(std::shared_ptr<const GaussianCloud> cloud) {
    cloud_ = std::move(cloud);
    upload_pending_ = true;
    Eigen::AlignedBox3d box;
    if (cloud_)
        for (std::size_t i = 0; i < cloud_->size(); ++i) box.extend(cloud_->mean(i).cast<double>());
    if (!box.isEmpty())
        for (int k = 0; k < 3; ++k) bounds_[2 * k] = box.min()[k], bounds_[2 * k + 1] = box.max()[k];
    Modified();
}

void SplatProp::setStyle(const render::SplatStyle& style) {
    style_ = style;
    style_pending_ = true;
    Modified();
}

void SplatProp::setModelTransform(const Eigen::Matrix4d& model_to_world) {
    model_ = model_to_world;
    Modified();
}

double* SplatProp::GetBounds() { return bounds_; }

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
        renderer_->setStyle(object_, style_);
        style_pending_ = false;
    }
    renderer_->setModelTransform(object_, model_);

    int width = 0, height = 0, x = 0, y = 0;
    vtk_renderer->GetTiledSizeAndOrigin(&width, &height, &x, &y);
    vtkCamera* camera = vtk_renderer->GetActiveCamera();
    render::View view;
    view.viewport = {x, y, width, height};
    view.view = toEigen(camera->GetModelViewTransformMatrix());
    view.projection = toEigen(camera->GetProjectionTransformMatrix(static_cast<double>(width) / std::max(height, 1), -1, 1));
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
