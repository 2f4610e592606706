// One asset open in the studio: its data (shared with the viewport's prop and the filters), the
// prop that shows it, how it was imported and how the user wants it drawn.
#pragma once

#include "mrc/io/world_import.h"
#include "mrc/model/scene.h"
#include "mrc/model/transform.h"
#include "filters/live_filters.h"
#include "mrc/plugin/parameters.h"

#include <QString>

#include <vtkSmartPointer.h>

#include <array>
#include <memory>

class vtkProp;

namespace mrc::studio {

// How an asset is drawn; per asset, saved with the project.
struct AssetAppearance {
    bool single_colour = false;                    // one colour instead of the asset's own (SH, vertex colours)
    std::array<float, 3> colour{0.85f, 0.55f, 0.2f};  // linear RGB in [0, 1]
    float point_size_px = 2.0f;                    // point clouds
    float opacity = 1.0f;                          // [0, 1]; below 1 the asset is see-through (overlays)
};

struct StudioAsset {
    QString path, format, description;
    std::shared_ptr<const AssetData> data;
    plugin::ParameterValues import_options;  // what the importer was given (e.g. SPZ axes), and "up"
    io::ImportFrame import_frame;            // how the file came into the world frame (data is already there)
    AssetAppearance appearance;
    Transform placement;                     // model to world (a registration result moves the source)
    std::optional<FilterSettings> filters;   // splats: the Filters panel's settings, once touched
    vtkSmartPointer<vtkProp> prop;         // in the main viewport
    vtkSmartPointer<vtkProp> second_prop;  // in the second viewport (side by side), made on demand
    bool isReconstruction() const { return std::holds_alternative<GaussianCloud>(*data) || std::holds_alternative<TriangleMesh>(*data); }
    bool isPointCloud() const { return std::holds_alternative<PointCloud>(*data); }
};

}  // namespace mrc::studio
