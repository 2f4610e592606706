#include "registration/result_view.h"

#include "app/main_window.h"
#include "viewport/asset_props.h"
#include "viewport/slider_preview_prop.h"
#include "viewport/vtk_viewport.h"

#include "mrc/render/geometry_style.h"

#include <QVariantAnimation>

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkLookupTable.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkCommand.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkSphereRepresentation.h>
#include <vtkSphereWidget2.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <Eigen/Geometry>

namespace mrc::studio {
namespace {

std::array<float, 3> asArray(const Eigen::Vector3f& c) { return {c.x(), c.y(), c.z()}; }

// Rigid interpolation between two poses: slerp of the rotation, lerp of the translation.
Transform between(const Transform& a, const Transform& b, double t) {
    const Eigen::Quaterniond qa(a.matrix().block<3, 3>(0, 0) / a.scale()), qb(b.matrix().block<3, 3>(0, 0) / b.scale());
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    const double scale = (1 - t) * a.scale() + t * b.scale();
    m.block<3, 3>(0, 0) = scale * qa.slerp(t, qb).toRotationMatrix();
    m.block<3, 1>(0, 3) = (1 - t) * a.translation() + t * b.translation();
    return Transform::fromMatrix(m, 1e-6);
}

}  // namespace

ResultView::ResultView(MainWindow* window) : QObject(window), window_(window) {
    animation_ = new QVariantAnimation(this);
    animation_->setStartValue(0.0);
    animation_->setEndValue(1.0);
    animation_->setDuration(1600);
    animation_->setEasingCurve(QEasingCurve::InOutSine);
    connect(animation_, &QVariantAnimation::valueChanged, this, [this](const QVariant& value) {
        if (run_) placeSource(between(run_->result.coarse_transform, run_->result.transform, value.toDouble()));
    });
    connect(animation_, &QVariantAnimation::finished, this, [this] {  // back and forth
        animation_->setDirection(animation_->direction() == QAbstractAnimation::Forward ? QAbstractAnimation::Backward
                                                                                       : QAbstractAnimation::Forward);
        if (display_.animate && run_) animation_->start();
    });
}

ResultView::~ResultView() = default;

bool ResultView::sliderShown() const { return slider_prop_ && window_->viewport()->renderer()->HasViewProp(slider_prop_); }
SliderPreviewProp* ResultView::sliderProp() const { return slider_prop_; }
vtkSphereWidget2* ResultView::sliderWidget() const { return slider_widget_; }

void ResultView::showSlider(bool on) {
    vtkRenderer* renderer = window_->viewport()->renderer();
    const auto& assets = window_->assets();
    for (const auto& [index, visible] : hidden_for_slider_)  // the assets' own props back, as the user left them
        if (index < static_cast<int>(assets.size())) assets[static_cast<std::size_t>(index)].prop->SetVisibility(visible ? 1 : 0);
    hidden_for_slider_.clear();
    if (slider_prop_) renderer->RemoveViewProp(slider_prop_);
    if (slider_widget_) slider_widget_->SetEnabled(0);
    if (!on || !run_) return;
    const StudioAsset& source = assets[static_cast<std::size_t>(run_->source_index)];
    const StudioAsset& target = assets[static_cast<std::size_t>(run_->target_index)];
    if (!slider_prop_) slider_prop_ = vtkSmartPointer<SliderPreviewProp>::New();
    slider_prop_->setAssets(source.data, source.placement.matrix(), target.data, target.placement.matrix());
    if (!slider_widget_) {
        slider_widget_ = vtkSmartPointer<vtkSphereWidget2>::New();
        auto* sphere = vtkSphereRepresentation::New();
        sphere->SetRepresentationToWireframe();
        sphere->SetThetaResolution(24);
        sphere->SetPhiResolution(12);
        sphere->HandleVisibilityOn();
        sphere->HandleTextOff();
        sphere->RadialLineOff();
        // Yellow and opaque enough to find against a white wall and a dark background alike.
        sphere->GetSphereProperty()->SetColor(1.0, 0.85, 0.1);
        sphere->GetSphereProperty()->SetOpacity(0.85);
        sphere->GetSphereProperty()->SetLineWidth(2.0);
        slider_widget_->SetRepresentation(sphere);
        sphere->Delete();
        slider_widget_->SetInteractor(window_->viewport()->interactor());
        slider_widget_->AddObserver(vtkCommand::InteractionEvent, this, &ResultView::onSliderDragged);
        // A first place: the middle of the target, a fifth of its size.
        double b[6];
        std::copy_n(slider_prop_->GetBounds(), 6, b);
        const Eigen::Vector3d centre(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]));
        const double radius = 0.2 * Eigen::Vector3d(b[1] - b[0], b[3] - b[2], b[5] - b[4]).norm();
        sphere = vtkSphereRepresentation::SafeDownCast(slider_widget_->GetRepresentation());
        sphere->SetCenter(const_cast<double*>(centre.data()));
        sphere->SetRadius(std::max(radius, 0.05));
    }
    auto* sphere = vtkSphereRepresentation::SafeDownCast(slider_widget_->GetRepresentation());
    Eigen::Vector3d centre;
    sphere->GetCenter(centre.data());
    slider_prop_->setSlider(centre, sphere->GetRadius(), display_.slider_inverted ? 1.0f : 0.0f);
    slider_widget_->SetEnabled(1);
    renderer->AddViewProp(slider_prop_);
    for (const int index : {run_->source_index, run_->target_index}) {
        vtkProp* prop = assets[static_cast<std::size_t>(index)].prop;
        hidden_for_slider_.emplace_back(index, prop->GetVisibility() != 0);
        prop->SetVisibility(0);
    }
}

void ResultView::onSliderDragged(vtkObject*, unsigned long, void*) {
    auto* sphere = vtkSphereRepresentation::SafeDownCast(slider_widget_->GetRepresentation());
    Eigen::Vector3d centre;
    sphere->GetCenter(centre.data());
    slider_prop_->setSlider(centre, sphere->GetRadius(), display_.slider_inverted ? 1.0f : 0.0f);
    window_->viewport()->update();
}

bool ResultView::colourBarShown() const { return colour_bar_ && window_->viewport()->renderer()->HasViewProp(colour_bar_); }

void ResultView::restoreLooks() {
    for (const int index : {styled_source_, styled_target_}) {
        if (index < 0 || index >= static_cast<int>(window_->assets().size())) continue;
        const StudioAsset& asset = window_->assets()[static_cast<std::size_t>(index)];
        for (vtkProp* prop : {asset.prop.Get(), asset.second_prop.Get()})
            if (prop) setScalarColouring(prop, *asset.data, asset.appearance, nullptr, 0, 1);
    }
    styled_source_ = styled_target_ = -1;
}

void ResultView::placeSource(const Transform& source_to_target) {
    shown_ = source_to_target;
    const auto& assets = window_->assets();
    const Transform world = Transform::fromMatrix(
        assets.at(static_cast<std::size_t>(run_->target_index)).placement.matrix() * source_to_target.matrix(), 1e-6);
    window_->setAssetPlacement(run_->source_index, world);
    updateCorrespondences();
}

void ResultView::show(std::shared_ptr<const RegistrationRun> run, const ResultDisplay& display) {
    // Dragging the thinning slider changes only the lines: redraw those, not the looks and poses
    // (on a million splats each of those re-uploads styles).
    ResultDisplay lines_only = display_;
    lines_only.correspondences = display.correspondences;
    lines_only.correspondence_percent = display.correspondence_percent;
    if (run && run == run_ && lines_only == display) {
        display_ = display;
        updateCorrespondences();
        window_->viewport()->update();
        return;
    }
    animation_->stop();
    showSlider(false);
    restoreLooks();
    vtkRenderer* renderer = window_->viewport()->renderer();
    if (lines_) renderer->RemoveViewProp(lines_);
    if (colour_bar_) renderer->RemoveViewProp(colour_bar_);
    correspondences_drawn_ = 0;
    run_ = run;
    display_ = display;
    const auto& assets = window_->assets();
    if (!run_ || run_->source_index >= static_cast<int>(assets.size()) || run_->target_index >= static_cast<int>(assets.size())) {
        run_ = nullptr;
        window_->viewport()->update();
        return;
    }
    const StudioAsset& source = assets[static_cast<std::size_t>(run_->source_index)];
    const StudioAsset& target = assets[static_cast<std::size_t>(run_->target_index)];
    styled_source_ = run_->source_index;
    styled_target_ = run_->target_index;

    // Looks: residuals on the source (over the contrasting colours), contrasting colours otherwise.
    AssetAppearance source_look = source.appearance, target_look = target.appearance;
    const bool residuals = display.residual_map && run_->residuals.distance_m.size() == positionsOf(*source.data).size() / 3;
    if (display.overlay_colours) {
        source_look.single_colour = target_look.single_colour = true;
        source_look.colour = asArray(render::kOverlaySourceColour);
        target_look.colour = asArray(render::kOverlayTargetColour);
    }
    if (residuals) {  // the ramp's blue is not to be mistaken for the target: faint grey under a residual map
        target_look.single_colour = true;
        target_look.colour = {0.75f, 0.75f, 0.75f};
        target_look.opacity = std::min(target_look.opacity, 0.25f);  // the residuals show through the scan's points
        target_look.point_size_px = 1.0f;
    }
    for (vtkProp* prop : {source.prop.Get(), source.second_prop.Get()})
        if (prop) {
            applyAppearance(prop, *source.data, source_look);
            setScalarColouring(prop, *source.data, source_look, residuals ? &run_->residuals.distance_m : nullptr, 0.0f,
                               static_cast<float>(display.residual_range_m));
        }
    for (vtkProp* prop : {target.prop.Get(), target.second_prop.Get()})
        if (prop) applyAppearance(prop, *target.data, target_look);
    if (residuals) {
        if (!colour_bar_) {
            colour_bar_ = vtkSmartPointer<vtkScalarBarActor>::New();
            colour_bar_->SetNumberOfLabels(5);
            colour_bar_->SetMaximumWidthInPixels(90);
            colour_bar_->SetPosition(0.88, 0.08);
            colour_bar_->SetWidth(0.1);
            colour_bar_->SetHeight(0.75);
            colour_bar_->GetLabelTextProperty()->SetFontSize(12);
            colour_bar_->GetTitleTextProperty()->SetFontSize(12);
        }
        colour_bar_->SetLookupTable(rampLookupTable(0.0, display.residual_range_m * 100.0));
        colour_bar_->SetTitle(tr("cm").toUtf8().constData());
        renderer->AddViewProp(colour_bar_);
    }

    switch (display.pose) {
        case ResultDisplay::Pose::Before:
            shown_ = Transform::fromMatrix(target.placement.matrix().inverse() * run_->placement_before.matrix(), 1e-6);
            window_->setAssetPlacement(run_->source_index, run_->placement_before);
            updateCorrespondences();
            break;
        case ResultDisplay::Pose::Coarse: placeSource(run_->result.coarse_transform); break;
        case ResultDisplay::Pose::Final: placeSource(run_->result.transform); break;
        case ResultDisplay::Pose::AsPlaced: updateCorrespondences(); break;  // moved since (undo, a nudge): left where it is
    }
    if (display.animate) {
        animation_->setDirection(QAbstractAnimation::Forward);
        animation_->start();
    }
    showSlider(display.slider);  // at the pose just set
    window_->viewport()->update();
}

void ResultView::updateCorrespondences() {
    vtkRenderer* renderer = window_->viewport()->renderer();
    if (lines_) renderer->RemoveViewProp(lines_);
    correspondences_drawn_ = 0;
    const auto& pairs = run_->result.coarse_correspondences;
    if (!display_.correspondences || pairs.size() == 0) return;
    const auto& assets = window_->assets();
    const Eigen::Matrix4d target_world = assets.at(static_cast<std::size_t>(run_->target_index)).placement.matrix();
    const Eigen::Matrix4d source_world = target_world * shown_.matrix();
    std::vector<std::uint8_t> inlier(pairs.size(), 0);
    for (const std::uint32_t i : run_->result.coarse_inlier_indices)
        if (i < inlier.size()) inlier[i] = 1;
    auto points = vtkSmartPointer<vtkPoints>::New();
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
    colours->SetNumberOfComponents(3);
    // Thinning keeps every k-th pair, so a given share always shows the same pairs.
    const std::size_t step = static_cast<std::size_t>(std::max(1, 100 / std::max(1, display_.correspondence_percent)));
    for (std::size_t i = 0; i < pairs.size(); i += step) {
        const Eigen::Vector3d s = (source_world * pairs.source.col(static_cast<Eigen::Index>(i)).homogeneous()).head<3>();
        const Eigen::Vector3d t = (target_world * pairs.target.col(static_cast<Eigen::Index>(i)).homogeneous()).head<3>();
        const vtkIdType ids[2] = {points->InsertNextPoint(s.data()), points->InsertNextPoint(t.data())};
        cells->InsertNextCell(2, ids);
        // Outliers in magenta: red would vanish on the orange source.
        const unsigned char green[3] = {40, 200, 70}, magenta[3] = {220, 40, 200};
        colours->InsertNextTypedTuple(inlier[i] ? green : magenta);
        ++correspondences_drawn_;
    }
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetLines(cells);
    poly->GetCellData()->SetScalars(colours);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(poly);
    mapper->SetScalarModeToUseCellData();
    lines_ = vtkSmartPointer<vtkActor>::New();
    lines_->SetMapper(mapper);
    lines_->GetProperty()->SetLineWidth(1.5f);
    lines_->PickableOff();
    renderer->AddViewProp(lines_);
}

}  // namespace mrc::studio
