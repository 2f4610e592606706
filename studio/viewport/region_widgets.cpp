#include "viewport/region_widgets.h"

#include "viewport/vtk_viewport.h"

#include <vtkBoxRepresentation.h>
#include <vtkBoxWidget2.h>
#include <vtkCommand.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkSphereRepresentation.h>
#include <vtkSphereWidget2.h>

namespace mrc::studio {

RegionWidgets::RegionWidgets(VtkViewport* viewport) : QObject(viewport), viewport_(viewport) {
    sphere_ = vtkSmartPointer<vtkSphereWidget2>::New();
    auto* sphere = vtkSphereRepresentation::New();
    sphere->SetRepresentationToWireframe();
    sphere->SetThetaResolution(32);
    sphere->SetPhiResolution(16);
    sphere->HandleVisibilityOn();  // the handle on the surface sets the radius
    sphere->HandleTextOff();
    sphere->RadialLineOff();
    sphere->GetSphereProperty()->SetColor(0.95, 0.75, 0.2);
    sphere->GetSphereProperty()->SetOpacity(0.6);
    sphere_->SetRepresentation(sphere);
    sphere->Delete();
    sphere_->SetInteractor(viewport->interactor());
    sphere_->AddObserver(vtkCommand::EndInteractionEvent, this, &RegionWidgets::onSphereDragged);

    box_ = vtkSmartPointer<vtkBoxWidget2>::New();
    auto* box = vtkBoxRepresentation::New();
    box->SetPlaceFactor(1.0);
    box->GetOutlineProperty()->SetColor(0.3, 0.8, 0.95);
    box_->SetRepresentation(box);
    box->Delete();
    box_->RotationEnabledOff();  // the region stays axis-aligned in the reconstruction's frame
    box_->SetInteractor(viewport->interactor());
    box_->AddObserver(vtkCommand::EndInteractionEvent, this, &RegionWidgets::onBoxDragged);
}

RegionWidgets::~RegionWidgets() = default;
vtkSphereWidget2* RegionWidgets::sphereWidget() const { return sphere_; }
vtkBoxWidget2* RegionWidgets::boxWidget() const { return box_; }

void RegionWidgets::show(const BaseFilterSettings& settings, const Eigen::Matrix4d& model_to_world) {
    model_to_world_ = model_to_world;
    scale_ = model_to_world.block<3, 1>(0, 0).norm();
    auto* sphere = vtkSphereRepresentation::SafeDownCast(sphere_->GetRepresentation());
    Eigen::Vector3d centre = (model_to_world * settings.crop_centre_m.homogeneous()).head<3>();
    sphere->SetCenter(centre.data());
    sphere->SetRadius(settings.crop_radius_m * scale_);
    sphere_->SetEnabled(settings.crop ? 1 : 0);

    auto* box = vtkBoxRepresentation::SafeDownCast(box_->GetRepresentation());
    if (!settings.box_m.isEmpty()) {
        // Placed on the world box of its corners: exact when the placement is a pure translation
        // and scale, which is all the studio's placements are before registration (rotated placements
        // show the enclosing box).
        Eigen::AlignedBox3d world;
        for (int corner = 0; corner < 8; ++corner)
            world.extend((model_to_world * settings.box_m.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)).homogeneous()).head<3>());
        double bounds[6] = {world.min().x(), world.max().x(), world.min().y(), world.max().y(), world.min().z(), world.max().z()};
        box->PlaceWidget(bounds);
    }
    box_->SetEnabled(settings.box ? 1 : 0);
    viewport_->update();
}

void RegionWidgets::hide() {
    sphere_->SetEnabled(0);
    box_->SetEnabled(0);
    viewport_->update();
}

bool RegionWidgets::sphereShown() const { return sphere_->GetEnabled() != 0; }
bool RegionWidgets::boxShown() const { return box_->GetEnabled() != 0; }

Eigen::Vector3d RegionWidgets::sphereCentre() const {
    Eigen::Vector3d world;
    vtkSphereRepresentation::SafeDownCast(sphere_->GetRepresentation())->GetCenter(world.data());
    return (model_to_world_.inverse() * world.homogeneous()).head<3>();
}

double RegionWidgets::sphereRadius() const {
    return vtkSphereRepresentation::SafeDownCast(sphere_->GetRepresentation())->GetRadius() / scale_;
}

Eigen::AlignedBox3d RegionWidgets::box() const {
    vtkNew<vtkPolyData> hexahedron;
    vtkBoxRepresentation::SafeDownCast(box_->GetRepresentation())->GetPolyData(hexahedron);
    Eigen::AlignedBox3d model;
    const Eigen::Matrix4d world_to_model = model_to_world_.inverse();
    for (vtkIdType i = 0; i < 8 && i < hexahedron->GetNumberOfPoints(); ++i) {  // the first 8 are the corners
        Eigen::Vector3d p;
        hexahedron->GetPoint(i, p.data());
        model.extend((world_to_model * p.homogeneous()).head<3>());
    }
    return model;
}

void RegionWidgets::onSphereDragged(vtkObject*, unsigned long, void*) { emit sphereMoved(sphereCentre(), sphereRadius()); }
void RegionWidgets::onBoxDragged(vtkObject*, unsigned long, void*) { emit boxMoved(box()); }

}  // namespace mrc::studio
