// Shows the selected registration run in the main viewport: the source at the chosen pose (before,
// coarse, final, or animated between coarse and final), both in contrasting colours, the residual
// map with its colour bar, and the coarse stage's correspondences as line segments. Whatever it
// changes it undoes when the run is deselected: the assets keep the user's own look.
#pragma once

#include "registration/registration_panel.h"

#include <QObject>

#include <vtkSmartPointer.h>

class QVariantAnimation;
class vtkActor;
class vtkScalarBarActor;
class vtkSphereWidget2;
class vtkObject;

namespace mrc::studio {

class MainWindow;
class SliderPreviewProp;

class ResultView : public QObject {
    Q_OBJECT
public:
    explicit ResultView(MainWindow* window);
    ~ResultView() override;

    // null: nothing shown (the assets go back to their own look; the source stays where it is).
    void show(std::shared_ptr<const RegistrationRun> run, const ResultDisplay& display);
    std::shared_ptr<const RegistrationRun> run() const { return run_; }
    // The source-to-target transform shown now (animation included).
    Transform shownPose() const { return shown_; }
    std::size_t correspondencesDrawn() const { return correspondences_drawn_; }
    bool colourBarShown() const;
    bool sliderShown() const;
    SliderPreviewProp* sliderProp() const;
    vtkSphereWidget2* sliderWidget() const;

private:
    void restoreLooks();
    void placeSource(const Transform& source_to_target);
    void updateCorrespondences();
    void showSlider(bool on);
    void onSliderDragged(vtkObject*, unsigned long, void*);

    MainWindow* window_;
    std::shared_ptr<const RegistrationRun> run_;
    ResultDisplay display_;
    Transform shown_;
    QVariantAnimation* animation_ = nullptr;
    vtkSmartPointer<vtkActor> lines_;
    vtkSmartPointer<vtkScalarBarActor> colour_bar_;
    vtkSmartPointer<SliderPreviewProp> slider_prop_;
    vtkSmartPointer<vtkSphereWidget2> slider_widget_;
    std::vector<std::pair<int, bool>> hidden_for_slider_;  // assets the slider preview stands in for, and whether they were shown
    std::size_t correspondences_drawn_ = 0;
    int styled_source_ = -1, styled_target_ = -1;  // assets whose look this view changed
};

}  // namespace mrc::studio
