// What a VTK prop that draws with core/render needs from VTK: the view of the renderer's camera
// as core/render's View, and VTK's GL state cache told what the core renderer changed behind it.
#pragma once

#include "mrc/render/camera.h"

class vtkRenderer;
class vtkOpenGLRenderWindow;
class vtkMatrix4x4;

namespace mrc::studio {

Eigen::Matrix4d toEigen(vtkMatrix4x4* matrix);
render::View viewOf(vtkRenderer* renderer);                // viewport, view and projection of its camera
void resynchroniseVtkState(vtkOpenGLRenderWindow* window);  // after drawing with core/render

}  // namespace mrc::studio
