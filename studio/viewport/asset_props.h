// VTK props for the scene's assets: splats through SplatProp (core/render), point clouds and meshes
// as VTK actors with their colours.
#pragma once

#include "mrc/model/scene.h"

#include <vtkSmartPointer.h>

#include <memory>

class vtkProp3D;
class vtkProp;

namespace mrc::studio {

struct AssetProp {
    vtkSmartPointer<vtkProp> prop;
    std::size_t elements = 0;  // splats, points or triangles
};

AssetProp makeAssetProp(std::shared_ptr<const AssetData> data);

}  // namespace mrc::studio
