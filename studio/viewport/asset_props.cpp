#include "viewport/asset_props.h"

#include "viewport/splat_prop.h"

#include "mrc/render/splat_style.h"

#include <vtkActor.h>
#include <vtkLookupTable.h>
#include <vtkMatrix4x4.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkNew.h>
#include <vtkProp3D.h>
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

// What an asset without per-vertex colours is drawn in: its first material, or neutral grey.
Eigen::Vector3f naturalColour(const AssetData& data) {
    if (const auto* mesh = std::get_if<TriangleMesh>(&data); mesh && !mesh->materials.empty())
        return mesh->materials.front().diffuse_color.cast<float>();
    return {0.85f, 0.85f, 0.85f};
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
        if (!cloud->hasColors()) actor->GetProperty()->SetColor(0.85, 0.85, 0.85);  // naturalColour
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

void applyAppearance(vtkProp* prop, const AssetData& data, const AssetAppearance& appearance) {
    if (auto* splats = SplatProp::SafeDownCast(prop)) {
        splats->setAppearance(appearance);
        return;
    }
    auto* actor = vtkActor::SafeDownCast(prop);
    if (!actor) return;
    const bool own = !appearance.single_colour && actor->GetMapper()->GetInput() &&
                     actor->GetMapper()->GetInput()->GetPointData()->GetScalars();
    actor->GetMapper()->SetScalarVisibility(own ? 1 : 0);
    if (appearance.single_colour) actor->GetProperty()->SetColor(appearance.colour[0], appearance.colour[1], appearance.colour[2]);
    else if (!own) {  // no per-vertex colours: the colour it was made with
        const Eigen::Vector3f c = naturalColour(data);
        actor->GetProperty()->SetColor(c.x(), c.y(), c.z());
    }
    actor->GetProperty()->SetPointSize(appearance.point_size_px);
    actor->GetProperty()->SetOpacity(appearance.opacity);
}

vtkSmartPointer<vtkLookupTable> rampLookupTable(double min, double max) {
    auto lut = vtkSmartPointer<vtkLookupTable>::New();
    lut->SetNumberOfTableValues(256);
    for (int i = 0; i < 256; ++i) {
        const Eigen::Vector3f c = render::colourRamp(static_cast<float>(i) / 255.0f);
        lut->SetTableValue(i, c.x(), c.y(), c.z(), 1.0);
    }
    lut->SetTableRange(min, max);
    lut->SetRange(min, max);
    return lut;
}

void setScalarColouring(vtkProp* prop, const AssetData& data, const AssetAppearance& appearance, const std::vector<float>* values,
                        float min, float max) {
    if (auto* splats = SplatProp::SafeDownCast(prop)) {
        splats->setScalarOverride(values ? *values : std::vector<float>{}, min, max);
        return;
    }
    auto* actor = vtkActor::SafeDownCast(prop);
    auto* poly = actor ? vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput()) : nullptr;
    if (!poly) return;
    auto* mapper = actor->GetMapper();
    if (!values || values->size() != static_cast<std::size_t>(poly->GetNumberOfPoints())) {
        poly->GetPointData()->RemoveArray("scalar-colouring");
        mapper->SetScalarModeToUsePointData();
        mapper->SetColorModeToDefault();
        applyAppearance(prop, data, appearance);
        return;
    }
    auto array = vtkSmartPointer<vtkFloatArray>::New();
    array->SetName("scalar-colouring");
    array->SetNumberOfTuples(static_cast<vtkIdType>(values->size()));
    std::copy(values->begin(), values->end(), array->GetPointer(0));
    poly->GetPointData()->AddArray(array);
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectColorArray("scalar-colouring");
    mapper->SetColorModeToMapScalars();
    mapper->SetLookupTable(rampLookupTable(min, max));
    mapper->SetScalarRange(min, max);
    mapper->UseLookupTableScalarRangeOff();
    mapper->ScalarVisibilityOn();
    actor->GetProperty()->SetOpacity(appearance.opacity);
}

void setPropTransform(vtkProp* prop, const Eigen::Matrix4d& m) {
    if (auto* splats = SplatProp::SafeDownCast(prop)) {
        splats->setModelTransform(m);  // the renderer's model transform: SH stay in the splats' frame
    } else if (auto* actor = vtkProp3D::SafeDownCast(prop)) {
        vtkNew<vtkMatrix4x4> matrix;
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) matrix->SetElement(r, c, m(r, c));
        actor->SetUserMatrix(matrix);
    }
}

}  // namespace mrc::studio
