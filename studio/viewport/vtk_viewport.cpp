#include "viewport/vtk_viewport.h"

#include "mrc/render/camera.h"

#include "viewport/splat_prop.h"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

#include <vtkAxesActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOrientationMarkerWidget.h>
#include <vtkPointPicker.h>
#include <vtkPropCollection.h>
#include <vtkPropPicker.h>
#include <vtkRenderer.h>

namespace mrc::studio {

VtkViewport::VtkViewport(QWidget* parent) : QOpenGLWidget(parent) {
    window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
    renderer_ = vtkSmartPointer<vtkRenderer>::New();
    renderer_->SetBackground(0.11, 0.12, 0.14);
    renderer_->SetBackground2(0.22, 0.24, 0.28);
    renderer_->GradientBackgroundOn();
    window_->AddRenderer(renderer_);
    interactor_ = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
    style_ = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
    interactor_->SetInteractorStyle(style_);
    interactor_->SetRenderWindow(window_);
    interactor_->EnableRenderOff();  // paintGL renders; interaction only asks for an update()
    for (const unsigned long event : {vtkCommand::WindowMakeCurrentEvent, vtkCommand::WindowIsCurrentEvent, vtkCommand::WindowFrameEvent})
        window_->AddObserver(event, this, &VtkViewport::onWindowEvent);
    setMouseTracking(false);
    setFocusPolicy(Qt::StrongFocus);
}

VtkViewport::~VtkViewport() {
    // Free VTK's (and the splat props') GL objects while the context still exists.
    makeCurrent();
    window_->Finalize();
    doneCurrent();
}

vtkRenderer* VtkViewport::renderer() const { return renderer_; }
vtkGenericOpenGLRenderWindow* VtkViewport::renderWindow() const { return window_; }
vtkGenericRenderWindowInteractor* VtkViewport::interactor() const { return interactor_; }

std::optional<Eigen::Vector3d> VtkViewport::pickPoint(const QPointF& position) {
    const double ratio = devicePixelRatioF();
    const double x = position.x() * ratio, y = (height() - position.y()) * ratio;
    vtkCamera* camera = renderer_->GetActiveCamera();
    Eigen::Vector3d eye;
    camera->GetPosition(eye.data());
    std::optional<Eigen::Vector3d> best;
    auto consider = [&](const Eigen::Vector3d& p) {
        if (!best || (p - eye).squaredNorm() < (*best - eye).squaredNorm()) best = p;
    };
    // VTK's actors by a hardware pick of their surfaces, points within a few pixels by a point pick.
    makeCurrent();
    vtkNew<vtkPropPicker> surface;
    if (surface->Pick(x, y, 0, renderer_) && surface->GetViewProp()) {
        Eigen::Vector3d p;
        surface->GetPickPosition(p.data());
        consider(p);
    } else {
        vtkNew<vtkPointPicker> points;
        points->SetTolerance(4.0 / std::max(1.0, std::hypot(width() * ratio, height() * ratio)));
        if (points->Pick(x, y, 0, renderer_) && points->GetPointId() >= 0) {
            Eigen::Vector3d p;
            points->GetPickPosition(p.data());
            consider(p);
        }
    }
    doneCurrent();
    vtkPropCollection* props = renderer_->GetViewProps();
    props->InitTraversal();
    while (vtkProp* prop = props->GetNextProp())
        if (auto* splats = SplatProp::SafeDownCast(prop))
            if (const auto p = splats->pick(renderer_, x, y, 6.0 * ratio)) consider(*p);
    return best;
}

void VtkViewport::onWindowEvent(vtkObject*, unsigned long event, void* data) {
    switch (event) {
        case vtkCommand::WindowMakeCurrentEvent:
            // The context with its own surface: QOpenGLWidget::makeCurrent() would also rebind the
            // widget's framebuffer behind VTK's state cache, and frames would go black.
            if (context()) context()->makeCurrent(context()->surface());
            break;
        case vtkCommand::WindowIsCurrentEvent:
            *static_cast<bool*>(data) = context() && QOpenGLContext::currentContext() == context();
            break;
        case vtkCommand::WindowFrameEvent:
            if (!in_paint_) update();
            break;
        default: break;
    }
}

void VtkViewport::initializeGL() {
    window_->SetOwnContext(0);
    window_->SetReadyForRendering(true);
    window_->SetForceMaximumHardwareLineWidth(1);
    window_->SetFrameBlitModeToNoBlit();  // paintGL blits into the widget's framebuffer itself
    window_->OpenGLInitContext();
    if (!axes_) {
        axes_ = vtkSmartPointer<vtkOrientationMarkerWidget>::New();
        vtkNew<vtkAxesActor> axes;
        axes_->SetOrientationMarker(axes);
        axes_->SetInteractor(interactor_);
        axes_->SetViewport(0.0, 0.0, 0.16, 0.22);
        axes_->SetEnabled(1);
        axes_->InteractiveOff();
    }
}

void VtkViewport::resizeGL(int width, int height) {
    const double ratio = devicePixelRatioF();
    const int w = static_cast<int>(width * ratio), h = static_cast<int>(height * ratio);
    interactor_->UpdateSize(w, h);
    window_->SetSize(w, h);
}

void VtkViewport::paintGL() {
    // Near and far from this viewport's own props: a camera shared with another viewport was
    // last clipped for that one's.
    renderer_->ResetCameraClippingRange();
    in_paint_ = true;
    window_->Render();
    in_paint_ = false;
    QOpenGLExtraFunctions* f = context()->extraFunctions();
    f->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
    const GLenum target = GL_COLOR_ATTACHMENT0;
    f->glDrawBuffers(1, &target);
    const int* size = window_->GetRenderFramebuffer()->GetLastSize();
    const double ratio = devicePixelRatioF();
    const int w = static_cast<int>(width() * ratio), h = static_cast<int>(height() * ratio);
    window_->BlitDisplayFramebuffer(0, 0, 0, size[0], size[1], 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_LINEAR);
    // Opaque alpha, or Mesa composites the widget with what lies behind it.
    f->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    f->glClearColor(0, 0, 0, 1);
    f->glClear(GL_COLOR_BUFFER_BIT);
    f->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

void VtkViewport::resetView() {
    double bounds[6];
    renderer_->ComputeVisiblePropBounds(bounds);
    for (VtkViewport* other : framed_with_)  // juxtaposed viewports frame everything they show
        if (other->isVisible()) {
            double more[6];
            other->renderer()->ComputeVisiblePropBounds(more);
            if (more[0] <= more[1])
                for (int k = 0; k < 3; ++k) {
                    bounds[2 * k] = bounds[0] <= bounds[1] ? std::min(bounds[2 * k], more[2 * k]) : more[2 * k];
                    bounds[2 * k + 1] = bounds[0] <= bounds[1] ? std::max(bounds[2 * k + 1], more[2 * k + 1]) : more[2 * k + 1];
                }
        }
    if (bounds[0] <= bounds[1]) renderer_->ResetCamera(bounds);
    else renderer_->ResetCamera();
    update();
    emit cameraChanged();
}

void VtkViewport::shareCamera(VtkViewport* other) {
    renderer_->SetActiveCamera(other->renderer()->GetActiveCamera());
    framed_with_.push_back(other);
    other->framed_with_.push_back(this);
}

void VtkViewport::setStandardView(StandardView view) {
    vtkCamera* camera = renderer_->GetActiveCamera();
    // Every asset is in the world frame (+y up), so the views are the same for every file, and
    // Iso is the direction `mrcompare render` and the reports look from.
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewAngle(render::kDefaultFovYDeg);
    switch (view) {
        case StandardView::Iso: {
            const Eigen::Vector3d d = render::defaultViewDirection();
            camera->SetPosition(d.x(), d.y(), d.z());
            camera->SetViewUp(0, 1, 0);
            break;
        }
        case StandardView::Top:
            camera->SetPosition(0, 1, 0);
            camera->SetViewUp(0, 0, -1);
            break;
        case StandardView::Front:
            camera->SetPosition(0, 0, 1);
            camera->SetViewUp(0, 1, 0);
            break;
    }
    resetView();
}

void VtkViewport::forwardMouse(QMouseEvent* event, unsigned long vtk_event) {
    const double ratio = devicePixelRatioF();
    const QPointF p = event->position();
    interactor_->SetEventInformationFlipY(static_cast<int>(p.x() * ratio), static_cast<int>(p.y() * ratio),
                                          (event->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                          (event->modifiers() & Qt::ShiftModifier) ? 1 : 0);
    interactor_->InvokeEvent(vtk_event, event);
    update();
    if (vtk_event == vtkCommand::MouseMoveEvent && event->buttons() != Qt::NoButton) emit cameraChanged();
    if (vtk_event != vtkCommand::MouseMoveEvent) emit cameraChanged();
}

void VtkViewport::mousePressEvent(QMouseEvent* event) {
    switch (event->button()) {
        case Qt::LeftButton: forwardMouse(event, vtkCommand::LeftButtonPressEvent); break;
        case Qt::MiddleButton: forwardMouse(event, vtkCommand::MiddleButtonPressEvent); break;
        case Qt::RightButton: forwardMouse(event, vtkCommand::RightButtonPressEvent); break;
        default: break;
    }
}

void VtkViewport::mouseReleaseEvent(QMouseEvent* event) {
    switch (event->button()) {
        case Qt::LeftButton: forwardMouse(event, vtkCommand::LeftButtonReleaseEvent); break;
        case Qt::MiddleButton: forwardMouse(event, vtkCommand::MiddleButtonReleaseEvent); break;
        case Qt::RightButton: forwardMouse(event, vtkCommand::RightButtonReleaseEvent); break;
        default: break;
    }
}

void VtkViewport::mouseMoveEvent(QMouseEvent* event) { forwardMouse(event, vtkCommand::MouseMoveEvent); }

void VtkViewport::mouseDoubleClickEvent(QMouseEvent* event) {
    // Fly to the picked point: it becomes the centre of rotation.
    if (const auto picked = pickPoint(event->position())) {
        if (fly_to_picked_) {
            renderer_->GetActiveCamera()->SetFocalPoint(picked->data());
            renderer_->ResetCameraClippingRange();
        }
        emit pointPicked(*picked);
    }
    update();
    emit cameraChanged();
}

void VtkViewport::wheelEvent(QWheelEvent* event) {
    const double ratio = devicePixelRatioF();
    const QPointF p = event->position();
    interactor_->SetEventInformationFlipY(static_cast<int>(p.x() * ratio), static_cast<int>(p.y() * ratio));
    interactor_->InvokeEvent(event->angleDelta().y() > 0 ? vtkCommand::MouseWheelForwardEvent : vtkCommand::MouseWheelBackwardEvent,
                             event);
    update();
    emit cameraChanged();
}

}  // namespace mrc::studio
