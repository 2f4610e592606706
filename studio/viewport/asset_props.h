// VTK props for the scene's assets: splats through SplatProp (core/render), point clouds and meshes
// as VTK actors with their colours.
#pragma once

#include "mrc/model/scene.h"
#include "scene/studio_asset.h"

#include <vtkSmartPointer.h>

#include <memory>
#include <vector>

class vtkProp3D;
class vtkProp;
class vtkLookupTable;

namespace mrc::studio {

struct AssetProp {
    vtkSmartPointer<vtkProp> prop;
    std::size_t elements = 0;  // splats, points or triangles
};

AssetProp makeAssetProp(std::shared_ptr<const AssetData> data);

// Colour, point size and opacity onto a prop makeAssetProp made.
void applyAppearance(vtkProp* prop, const AssetData& data, const AssetAppearance& appearance);

// Colours a prop's elements (splats, points, mesh vertices) by one value each with the ramp over
// [min, max]; null values: back to its appearance.
void setScalarColouring(vtkProp* prop, const AssetData& data, const AssetAppearance& appearance, const std::vector<float>* values,
                        float min, float max);

// The ramp of render::colourRamp as a VTK lookup table (for colour bars and VTK actors).
vtkSmartPointer<vtkLookupTable> rampLookupTable(double min, double max);

// The placement (model-to-world transform) of a prop makeAssetProp made.
void setPropTransform(vtkProp* prop, const Eigen::Matrix4d& model_to_world);

}  // namespace mrc::studio
