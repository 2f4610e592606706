// The Filters panel's regions as handles in the viewport: a sphere for the radius crop (drag the
// centre, pull the surface for the radius) and a box for the region of interest (drag faces).
// Regions live in the reconstruction's own frame and are drawn where its placement puts them; a
// finished drag reports the region back in that frame.
#pragma once

#include "filters/live_filters.h"

#include <QObject>

#include <vtkSmartPointer.h>

#include <Eigen/Geometry>

class vtkObject;
class vtkSphereWidget2;
class vtkBoxWidget2;

namespace mrc::studio {

class VtkViewport;

class RegionWidgets : public QObject {
    Q_OBJECT
public:
    explicit RegionWidgets(VtkViewport* viewport);
    ~RegionWidgets() override;

    // What the widgets show: which regions are on, where (model frame), and the placement.
    void show(const BaseFilterSettings& settings, const Eigen::Matrix4d& model_to_world);
    void hide();

    // As a finished drag would leave them (model frame): for tests and the panel's round trip.
    Eigen::Vector3d sphereCentre() const;
    double sphereRadius() const;
    Eigen::AlignedBox3d box() const;
    bool sphereShown() const;
    bool boxShown() const;
    vtkSphereWidget2* sphereWidget() const;
    vtkBoxWidget2* boxWidget() const;

signals:
    void sphereMoved(const Eigen::Vector3d& centre_m, double radius_m);
    void boxMoved(const Eigen::AlignedBox3d& box_m);

private:
    void onSphereDragged(vtkObject*, unsigned long, void*);
    void onBoxDragged(vtkObject*, unsigned long, void*);

    VtkViewport* viewport_;
    vtkSmartPointer<vtkSphereWidget2> sphere_;
    vtkSmartPointer<vtkBoxWidget2> box_;
    Eigen::Matrix4d model_to_world_ = Eigen::Matrix4d::Identity();
    double scale_ = 1.0;  // of the placement, for the radius
};

}  // namespace mrc::studio
