// A VTK render window inside a Qt 6 QOpenGLWidget (Debian's VTK Qt widget is Qt 5 only): the
// widget owns the GL context and VTK renders into its own framebuffers, which paintGL blits into
// the widget's framebuffer. Mouse and keys drive a trackball camera; axes show the orientation.
#pragma once

#include <QOpenGLWidget>

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <Eigen/Core>

#include <optional>
#include <vector>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkInteractorStyleTrackballCamera;
class vtkObject;
class vtkOrientationMarkerWidget;
class vtkRenderer;

namespace mrc::studio {

enum class StandardView { Iso, Top, Front };

class VtkViewport : public QOpenGLWidget {
    Q_OBJECT
public:
    explicit VtkViewport(QWidget* parent = nullptr);
    ~VtkViewport() override;

    vtkRenderer* renderer() const;
    vtkGenericOpenGLRenderWindow* renderWindow() const;
    vtkGenericRenderWindowInteractor* interactor() const;

    // The 3D point under a widget position (logical pixels): the nearest of VTK's actors (meshes,
    // points) and the splat props' visible centres; nullopt over empty space.
    std::optional<Eigen::Vector3d> pickPoint(const QPointF& position);

    void resetView();                         // frames everything visible
    void setStandardView(StandardView view);
    // Whether a double-click also makes the picked point the centre of rotation (off while picking
    // point pairs: the view must hold still between the two clicks of a pair).
    void setFlyToPicked(bool on) { fly_to_picked_ = on; }  // and frames it
    // Which world axis is up for the standard views: +y, or -y for RDF captures (INRIA PLY, COLMAP).
    // Shares `other`'s camera (juxtaposed viewports move together).
    void shareCamera(VtkViewport* other);

signals:
    void cameraChanged();  // after an interaction moved the camera
    void pointPicked(const Eigen::Vector3d& world_m);  // double-click on something

protected:
    void initializeGL() override;
    void resizeGL(int width, int height) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

private:
    void onWindowEvent(vtkObject* caller, unsigned long event, void* data);
    void forwardMouse(QMouseEvent* event, unsigned long vtk_event);

    vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
    vtkSmartPointer<vtkRenderer> renderer_;
    vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
    vtkSmartPointer<vtkInteractorStyleTrackballCamera> style_;
    vtkSmartPointer<vtkOrientationMarkerWidget> axes_;
    bool in_paint_ = false;
    std::vector<VtkViewport*> framed_with_;  // viewports sharing the camera
    bool fly_to_picked_ = true;
};

}  // namespace mrc::studio
