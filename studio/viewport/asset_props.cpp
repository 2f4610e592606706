#include "viewport/asset_props.h"

#include "viewport/splat_prop.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkUnsignedCharArray.h>

namespace mrc::studio {
namespace {

vtkSmartPointer<vtkPoints> points(const FloatArray& xyz) {
    auto array = vtkSmartPointer<vtkFloatArray>::New();
    array->SetNumberOfComponents(3);
    array->SetNumberOfTuples(static_cast<vtkIdType>(xyz.size() / 3));
    std::copy(xyz.begin(), xyz.end(), array->GetPointer(0));
    auto p = vtkSmartPointer<vtkPoints>::New();
    p->SetData(array);
    return p;
}

vtkSmartPointer<vtkUnsignedCharArray> colours(const LargeArray<std::uint8_t>& rgb) {
    auto c = vtkSmartPointer<vtkUnsignedCharArray>::New();
    c->SetNumberOfComponents(3);
    c->SetName("colours");
    c->SetNumberOfTuples(static_cast<vtkIdType>(rgb.size() / 3));
    std::copy(rgb.begin(), rgb.end(), c->GetPointer(0));
    return c;
}

vtkSmartPointer<vtkActor> actorFor(vtkPolyData* data) {
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(data);
    mapper->SetScalarModeToUsePointData();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    return actor;
}

}  // namespace

AssetProp makeAssetProp(std::shared_ptr<const AssetData> data) {
    AssetProp out;
    if (const auto* cloud = std::get_if<GaussianCloud>(data.get())) {
        auto prop = vtkSmartPointer<SplatProp>::New();
        prop->setCloud(std::shared_ptr<const GaussianCloud>(data, cloud));  // aliasing: keeps the asset alive
        out.prop = prop;
        out.elements = cloud->size();
    } else if (const auto* cloud = std::get_if<PointCloud>(data.get())) {
        auto poly = vtkSmartPointer<vtkPolyData>::New();
        poly->SetPoints(points(cloud->positions));
        auto vertices = vtkSmartPointer<vtkCellArray>::New();
        for (vtkIdType i = 0; i < static_cast<vtkIdType>(cloud->size()); ++i) vertices->InsertNextCell(1, &i);
        poly->SetVerts(vertices);
        if (cloud->hasColors()) poly->GetPointData()->SetScalars(colours(cloud->colors));
        auto actor = actorFor(poly);
        actor->GetProperty()->SetPointSize(2.0f);
        if (!cloud->hasColors()) actor->GetProperty()->SetColor(0.85, 0.85, 0.85);
        out.prop = actor;
        out.elements = cloud->size();
    } else {
        const auto& mesh = std::get<TriangleMesh>(*data);
        auto poly = vtkSmartPointer<vtkPolyData>::New();
        poly->SetPoints(points(mesh.vertices));
        auto polys = vtkSmartPointer<vtkCellArray>::New();
        for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
            const vtkIdType ids[3] = {mesh.faces[3 * f], mesh.faces[3 * f + 1], mesh.faces[3 * f + 2]};
            polys->InsertNextCell(3, ids);
        }
        poly->SetPolys(polys);
        if (!mesh.colors.empty()) poly->GetPointData()->SetScalars(colours(mesh.colors));
        auto actor = actorFor(poly);
        if (mesh.colors.empty() && !mesh.materials.empty()) {
            const auto& c = mesh.materials.front().diffuse_color;
            actor->GetProperty()->SetColor(c.x(), c.y(), c.z());
        }
        out.prop = actor;
        out.elements = mesh.faceCount();
    }
    return out;
}

}  // namespace mrc::studio
