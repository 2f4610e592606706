#include "viewport/headset_mirror.h"

#include <QJsonArray>

#include <vtkActor.h>
#include <vtkConeSource.h>
#include <vtkCubeSource.h>
#include <vtkMatrix4x4.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

namespace mrc::studio {

namespace {

Eigen::Isometry3d poseOf(const QJsonValue& v) {
    const QJsonObject o = v.toObject();
    const QJsonArray p = o.value("position").toArray(), q = o.value("orientation").toArray();
    Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
    if (p.size() == 3) m.translation() = Eigen::Vector3d(p[0].toDouble(), p[1].toDouble(), p[2].toDouble());
    if (q.size() == 4) m.linear() = Eigen::Quaterniond(q[3].toDouble(), q[0].toDouble(), q[1].toDouble(), q[2].toDouble()).normalized().toRotationMatrix();
    return m;
}

vtkSmartPointer<vtkActor> actorFor(vtkAlgorithm* source, double r, double g, double b, double opacity) {
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputConnection(source->GetOutputPort());
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(r, g, b);
    actor->GetProperty()->SetOpacity(opacity);
    actor->PickableOff();  // the mirror is no point of the data
    return actor;
}

void place(vtkActor* actor, const Eigen::Matrix4d& m) {
    auto matrix = vtkSmartPointer<vtkMatrix4x4>::New();
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) matrix->SetElement(r, c, m(r, c));
    actor->SetUserMatrix(matrix);
}

}  // namespace

HeadsetMirror::HeadsetMirror(vtkRenderer* renderer) : renderer_(renderer) {
    vtkNew<vtkConeSource> cone;  // the head looks along its -z: the cone's tip behind, opening forwards
    cone->SetHeight(0.25);
    cone->SetRadius(0.1);
    cone->SetResolution(24);
    cone->SetDirection(0, 0, 1);
    cone->SetCenter(0, 0, -0.125);
    head_actor_ = actorFor(cone, 1.0, 0.75, 0.1, 0.9);
    vtkNew<vtkSphereSource> hand;
    hand->SetRadius(0.04);
    hand_actor_ = actorFor(hand, 0.2, 0.8, 1.0, 0.9);
}

HeadsetMirror::~HeadsetMirror() { hide(); }

bool HeadsetMirror::update(const QJsonObject& pose, const Eigen::Matrix4d& stage_to_world) {
    if (pose.value("kind").toString() != "pose") return false;
    const QJsonArray eyes = pose.value("eyes").toArray();
    if (eyes.size() != 2) return false;
    const Eigen::Isometry3d left = poseOf(eyes[0]), right = poseOf(eyes[1]);
    Eigen::Isometry3d head = left;
    head.translation() = 0.5 * (left.translation() + right.translation());
    place(head_actor_, stage_to_world * head.matrix());
    head_ = (stage_to_world * head.matrix()).block<3, 1>(0, 3);
    const bool hand_tracked = pose.value("left_hand").isObject();
    if (hand_tracked) place(hand_actor_, stage_to_world * poseOf(pose.value("left_hand")).matrix());
    const QJsonObject slider = pose.value("slider").toObject();
    const QString mode = slider.value("mode").toString();
    const double radius = slider.value("radius_m").toDouble(0.4);
    if (!slider_actor_ || radius != slider_radius_m_ || mode != slider_mode_) {
        if (slider_actor_ && renderer_->HasViewProp(slider_actor_)) renderer_->RemoveViewProp(slider_actor_);
        slider_actor_ = nullptr;
        if (mode == "hemisphere") {
            vtkNew<vtkSphereSource> dome;  // the hemisphere's dome faces the user (+z of its frame)
            dome->SetRadius(radius);
            dome->SetThetaResolution(32);
            dome->SetPhiResolution(16);
            dome->SetStartPhi(0);
            dome->SetEndPhi(90);
            slider_actor_ = actorFor(dome, 0.3, 1.0, 0.5, 0.35);
        } else if (mode == "mini-window") {
            vtkNew<vtkCubeSource> window;
            window->SetXLength(1.5 * radius);
            window->SetYLength(1.5 * radius);
            window->SetZLength(0.005);
            slider_actor_ = actorFor(window, 0.3, 1.0, 0.5, 0.35);
        }
        slider_radius_m_ = radius;
        slider_mode_ = mode;
    }
    const Eigen::Matrix4d slider_pose = stage_to_world * poseOf(slider.value("pose")).matrix();
    slider_ = slider_pose.block<3, 1>(0, 3);
    if (slider_actor_) place(slider_actor_, slider_pose);
    for (vtkActor* a : {head_actor_.Get(), hand_tracked ? hand_actor_.Get() : nullptr, slider_actor_.Get()})
        if (a && !renderer_->HasViewProp(a)) renderer_->AddViewProp(a);
    if (!hand_tracked && renderer_->HasViewProp(hand_actor_)) renderer_->RemoveViewProp(hand_actor_);
    visible_ = true;
    return true;
}

void HeadsetMirror::hide() {
    for (vtkActor* a : {head_actor_.Get(), hand_actor_.Get(), slider_actor_.Get()})
        if (a && renderer_->HasViewProp(a)) renderer_->RemoveViewProp(a);
    visible_ = false;
}

}  // namespace mrc::studio
