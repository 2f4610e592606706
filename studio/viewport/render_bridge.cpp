#include "viewport/render_bridge.h"

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>

#include <epoxy/gl.h>

#include <algorithm>

namespace mrc::studio {

Eigen::Matrix4d toEigen(vtkMatrix4x4* m) {
    Eigen::Matrix4d out;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) out(r, c) = m->GetElement(r, c);
    return out;
}

render::View viewOf(vtkRenderer* renderer) {
    int width = 0, height = 0, x = 0, y = 0;
    renderer->GetTiledSizeAndOrigin(&width, &height, &x, &y);
    vtkCamera* camera = renderer->GetActiveCamera();
    render::View view;
    view.viewport = {x, y, width, height};
    view.view = toEigen(camera->GetModelViewTransformMatrix());
    view.projection = toEigen(camera->GetProjectionTransformMatrix(static_cast<double>(width) / std::max(height, 1), -1, 1));
    return view;
}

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

}  // namespace mrc::studio
