// One asset open in the studio: its data (shared with the viewport's prop and the filters), the
// prop that shows it, and what core said about the file.
#pragma once

#include "mrc/model/scene.h"

#include <QString>

#include <vtkSmartPointer.h>

#include <memory>

class vtkProp;

namespace mrc::studio {

struct StudioAsset {
    QString path, format, description;
    std::shared_ptr<const AssetData> data;
    vtkSmartPointer<vtkProp> prop;         // in the main viewport
    vtkSmartPointer<vtkProp> second_prop;  // in the second viewport (side by side), made on demand
    bool isReconstruction() const { return std::holds_alternative<GaussianCloud>(*data) || std::holds_alternative<TriangleMesh>(*data); }
};

}  // namespace mrc::studio
