// The headset session mirrored in the studio's 3D view, from the poses it reports over its line
// (10 Hz): the user's head as a small view cone, the left hand, and the 3D Slider's hemisphere
// (or the mini-window) where it is in the room. STAGE is the scan's frame; `stage_to_world` puts it
// where the scan is in the studio.
#pragma once

#include <vtkSmartPointer.h>

#include <Eigen/Geometry>

#include <QJsonObject>

class vtkActor;
class vtkRenderer;

namespace mrc::studio {

class HeadsetMirror {
public:
    explicit HeadsetMirror(vtkRenderer* renderer);
    ~HeadsetMirror();
    // A "pose" line of the session (docs/headset.md); false when it is not one.
    bool update(const QJsonObject& pose, const Eigen::Matrix4d& stage_to_world);
    void hide();
    bool visible() const { return visible_; }
    Eigen::Vector3d headPosition() const { return head_; }   // world, m
    Eigen::Vector3d sliderCentre() const { return slider_; } // world, m

private:
    vtkRenderer* renderer_;
    vtkSmartPointer<vtkActor> head_actor_, hand_actor_, slider_actor_;
    double slider_radius_m_ = -1.0;
    QString slider_mode_;
    Eigen::Vector3d head_ = Eigen::Vector3d::Zero(), slider_ = Eigen::Vector3d::Zero();
    bool visible_ = false;
};

}  // namespace mrc::studio
