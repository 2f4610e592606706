#include "alignment/alignment_panel.h"

#include "app/main_window.h"
#include "widgets/units.h"

#include "mrc/registration/residuals.h"
#include "mrc/registration/umeyama.h"
#include "mrc/util/error.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileInfo>
#include <QGridLayout>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QUndoStack>
#include <QVBoxLayout>

#include "viewport/vtk_viewport.h"

#include <vtkActor.h>
#include <vtkBoxRepresentation.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkBoxWidget2.h>
#include <vtkCommand.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkProp.h>
#include <vtkProperty.h>
#include <vtkTransform.h>

#include <Eigen/Geometry>

namespace mrc::studio {
namespace {

constexpr int kNudgeMergeKey = 0x4e55;  // consecutive nudges are one undo step

QString pointText(const std::optional<Eigen::Vector3d>& p) {
    return p ? QStringLiteral("%1, %2, %3").arg(p->x(), 0, 'f', 3).arg(p->y(), 0, 'f', 3).arg(p->z(), 0, 'f', 3) : QStringLiteral("…");
}

}  // namespace

AlignmentPanel::AlignmentPanel(MainWindow* window, QWidget* parent) : QWidget(parent), window_(window) {
    auto* layout = new QVBoxLayout(this);
    help_ = new QLabel(this);
    help_->setWordWrap(true);
    layout->addWidget(help_);
    assets_label_ = new QLabel(this);
    assets_label_->setWordWrap(true);
    next_ = new QLabel(this);
    next_->setWordWrap(true);
    layout->addWidget(assets_label_);
    table_ = new QTableWidget(0, 4, this);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    layout->addWidget(next_);
    layout->addWidget(table_);
    auto* row = new QHBoxLayout;
    with_scale_ = new QCheckBox(this);
    solve_ = new QPushButton(this);
    remove_last_ = new QPushButton(this);
    clear_ = new QPushButton(this);
    layout->addWidget(with_scale_);  // a line of its own: the dock stays narrow enough for the 3D view
    row->addStretch(1);
    row->addWidget(remove_last_);
    row->addWidget(clear_);
    row->addWidget(solve_);
    layout->addLayout(row);
    solution_ = new QLabel(this);
    solution_->setWordWrap(true);
    layout->addWidget(solution_);

    nudge_box_ = new QGroupBox(this);
    auto* grid = new QGridLayout(nudge_box_);
    step_label_ = new QLabel(this);
    step_m_ = new QDoubleSpinBox(this);
    step_m_->setRange(0.0001, 10.0);
    step_m_->setDecimals(4);
    step_m_->setValue(0.01);
    step_deg_ = new QDoubleSpinBox(this);
    step_deg_->setRange(0.01, 90.0);
    step_deg_->setValue(0.5);
    grid->addWidget(step_label_, 0, 0);
    grid->addWidget(step_m_, 0, 1, 1, 3);
    grid->addWidget(step_deg_, 0, 4, 1, 3);
    const char* axes[3] = {"x", "y", "z"};
    for (int rotate = 0; rotate < 2; ++rotate)
        for (int axis = 0; axis < 3; ++axis)
            for (int sign = -1; sign <= 1; sign += 2) {
                auto* b = new QPushButton(QStringLiteral("%1%2%3").arg(rotate ? "↻" : "").arg(sign < 0 ? "−" : "+").arg(axes[axis]), this);
                b->setObjectName(QStringLiteral("nudge-%1-%2-%3").arg(rotate ? "rotate" : "move").arg(axes[axis]).arg(sign < 0 ? "minus" : "plus"));
                grid->addWidget(b, 1 + rotate, axis * 2 + (sign > 0 ? 1 : 0));
                connect(b, &QPushButton::clicked, this, [this, axis, sign, rotate] { nudge(axis, sign, rotate != 0); });
                nudge_buttons_.push_back(b);
            }
    show_handles_ = new QCheckBox(this);
    grid->addWidget(show_handles_, 3, 0, 1, 6);
    connect(show_handles_, &QCheckBox::toggled, this, &AlignmentPanel::setHandlesShown);
    layout->addWidget(nudge_box_);
    fit_ = new QLabel(this);
    fit_->setWordWrap(true);
    layout->addWidget(fit_);
    layout->addStretch(1);

    connect(solve_, &QPushButton::clicked, this, &AlignmentPanel::apply);
    connect(window_->undoStack(), &QUndoStack::indexChanged, this, [this] {
        if (handlesShown()) placeHandles();  // the handles follow an undone or redone move
    });
    connect(clear_, &QPushButton::clicked, this, &AlignmentPanel::clearPairs);
    connect(remove_last_, &QPushButton::clicked, this, [this] {
        if (pairs_.empty()) return;
        pairs_.pop_back();
        residuals_m_.clear();
        refreshTable();
        emit pairsChanged();
    });
    retranslate();
}

void AlignmentPanel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QWidget::changeEvent(event);
}

void AlignmentPanel::retranslate() {
    help_->setText(tr("Double-click a point on the source, then the same point on the target; three or more pairs, spread "
                      "out, fix the pose. View > Side by side shows the two apart."));
    // The table holds each point in its asset's own frame (a pair stays right when the source moves);
    // the log and the status bar say where it was picked in the world.
    table_->setHorizontalHeaderLabels({tr("#"), tr("Source, own frame (m)"), tr("Target, own frame (m)"), tr("Residual (cm)")});
    with_scale_->setText(tr("With scale"));
    with_scale_->setToolTip(tr("Solve a similarity (for reconstructions of unknown scale) instead of a rigid transform"));
    solve_->setText(tr("Solve and apply"));
    remove_last_->setText(tr("Remove last"));
    clear_->setText(tr("Clear"));
    step_m_->setSuffix(unitSuffix("m"));
    step_deg_->setSuffix(unitSuffix("deg"));
    nudge_box_->setTitle(tr("Nudge the source (world axes: x right, y up, z towards the Front view; turns about the source's centre)"));
    step_label_->setText(tr("Step"));
    show_handles_->setText(tr("Move and turn with handles in the viewport"));
    setAssets(source_, target_);
}

void AlignmentPanel::setAssets(int source, int target) {
    if (source != source_ || target != target_) clearPairs();
    source_ = source;
    target_ = target;
    if (handlesShown()) placeHandles();
    const auto& assets = window_->assets();
    auto name = [&](int i) { return i >= 0 && i < static_cast<int>(assets.size()) ? QFileInfo(assets[static_cast<std::size_t>(i)].path).fileName() : tr("(none)"); };
    assets_label_->setText(tr("Moves %1 onto %2 (as chosen in the Registration panel)").arg(name(source_), name(target_)));
    next_->setText("<b>" + nextPickText().toHtmlEscaped() + "</b>");
    updateMarkers();
    updateFit();
}

QString AlignmentPanel::fitText() const { return fit_ ? fit_->text() : QString(); }

void AlignmentPanel::updateFit() {
    const auto& assets = window_->assets();
    if (!fit_ || source_ < 0 || target_ < 0 || source_ >= static_cast<int>(assets.size()) || target_ >= static_cast<int>(assets.size()) ||
        source_ == target_) {
        if (fit_) fit_->clear();
        return;
    }
    if (!isVisible()) return;  // measured when it can be seen (an animation moves the source many times a second)
    const StudioAsset& source = assets[static_cast<std::size_t>(source_)];
    const StudioAsset& target = assets[static_cast<std::size_t>(target_)];
    // An even sample of the source: a nudge answers in milliseconds on a million splats.
    const FloatArray& all = positionsOf(*source.data);
    const std::size_t n = all.size() / 3, stride = std::max<std::size_t>(1, n / 2000);
    FloatArray sample;
    for (std::size_t i = 0; i < n; i += stride) sample.insert(sample.end(), all.begin() + 3 * i, all.begin() + 3 * i + 3);
    registration::ResidualParams params;
    params.max_distance_m = 0.5f;
    const Transform source_to_target = Transform::fromMatrix(target.placement.matrix().inverse() * source.placement.matrix(), 1e-6);
    // A scan is measured against as it is; a mesh or splats as their points (asPointCloud copies).
    const auto* scan = std::get_if<PointCloud>(target.data.get());
    const PointCloud converted = scan ? PointCloud{} : asPointCloud(*target.data);
    const auto r = registration::computeResiduals(sample, source_to_target, scan ? *scan : converted, params);
    fit_->setText(tr("Fit at this pose: %L1 % of the source within 5 cm of the target, %L2 % within 2 cm, median %L3 cm (%L4 points)")
                      .arg(r.within_5cm * 100, 0, 'f', 1)
                      .arg(r.within_2cm * 100, 0, 'f', 1)
                      .arg(r.median_m * 100, 0, 'f', 2)
                      .arg(sample.size() / 3));
}

QString AlignmentPanel::nextPickText() const {
    const auto& assets = window_->assets();
    if (source_ < 0 || target_ < 0 || source_ >= static_cast<int>(assets.size()) || target_ >= static_cast<int>(assets.size()))
        return tr("Choose a source and a target in the Registration panel first");
    const bool for_source = pairs_.empty() || pairs_.back().target;
    const QString name = QFileInfo(assets[static_cast<std::size_t>(for_source ? source_ : target_)].path).fileName();
    return for_source ? tr("Next: double-click a point on the source (%1)").arg(name) : tr("Next: double-click the same point on the target (%1)").arg(name);
}

void AlignmentPanel::updateMarkers() {
    vtkRenderer* renderer = window_->viewport()->renderer();
    if (!markers_) {
        markers_ = vtkSmartPointer<vtkActor>::New();
        auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
        markers_->SetMapper(mapper);
        markers_->GetProperty()->SetPointSize(11);
        markers_->GetProperty()->SetRenderPointsAsSpheres(true);
        markers_->PickableOff();  // a marker is no point of the data
    }
    const auto& assets = window_->assets();
    auto points = vtkSmartPointer<vtkPoints>::New();
    auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
    colours->SetNumberOfComponents(3);
    const auto add = [&](const std::optional<Eigen::Vector3d>& local, int asset, const unsigned char* rgb) {
        if (!local || asset < 0 || asset >= static_cast<int>(assets.size())) return;
        const Eigen::Vector3d world = (assets[static_cast<std::size_t>(asset)].placement.matrix() * local->homogeneous()).head<3>();
        points->InsertNextPoint(world.data());
        colours->InsertNextTypedTuple(rgb);
    };
    const unsigned char orange[3] = {245, 140, 40}, blue[3] = {50, 140, 245};
    for (const Pair& p : pairs_) {
        add(p.source, source_, orange);
        add(p.target, target_, blue);
    }
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    auto vertices = vtkSmartPointer<vtkCellArray>::New();
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i) vertices->InsertNextCell(1, &i);
    poly->SetVerts(vertices);
    poly->GetCellData()->SetScalars(colours);
    vtkPolyDataMapper::SafeDownCast(markers_->GetMapper())->SetInputData(poly);
    if (points->GetNumberOfPoints() > 0 && !renderer->HasViewProp(markers_)) renderer->AddViewProp(markers_);
    if (points->GetNumberOfPoints() == 0 && renderer->HasViewProp(markers_)) renderer->RemoveViewProp(markers_);
    window_->viewport()->update();
}

std::size_t AlignmentPanel::pairCount() const { return pairs_.size(); }

void AlignmentPanel::addPickedPoint(const Eigen::Vector3d& world) {
    const auto& assets = window_->assets();
    if (source_ < 0 || target_ < 0 || source_ >= static_cast<int>(assets.size()) || target_ >= static_cast<int>(assets.size())) return;
    // Into the asset's own frame: a pair stays right when the source moves afterwards.
    const bool for_source = pairs_.empty() || pairs_.back().target;
    const StudioAsset& asset = assets[static_cast<std::size_t>(for_source ? source_ : target_)];
    const Eigen::Vector3d local = (asset.placement.matrix().inverse() * world.homogeneous()).head<3>();
    if (for_source) pairs_.push_back({local, std::nullopt});
    else pairs_.back().target = local;
    residuals_m_.clear();
    refreshTable();
    next_->setText("<b>" + nextPickText().toHtmlEscaped() + "</b>");
    emit message(nextPickText());
    emit pairsChanged();
}

void AlignmentPanel::addPair(const Eigen::Vector3d& source_m, const Eigen::Vector3d& target_m) {
    if (!pairs_.empty() && !pairs_.back().target) pairs_.pop_back();  // an open pair gives way
    pairs_.push_back({source_m, target_m});
    residuals_m_.clear();
    refreshTable();
    emit pairsChanged();
}

std::vector<AlignmentPanel::PointPair> AlignmentPanel::pairs() const {
    std::vector<PointPair> out;
    for (const Pair& p : pairs_) out.emplace_back(p.source, p.target);
    return out;
}

void AlignmentPanel::setPairs(const std::vector<PointPair>& pairs) {
    pairs_.clear();
    for (const auto& [s, t] : pairs)
        if (s) pairs_.push_back({s, t});  // a pair starts at its source point
    residuals_m_.clear();
    refreshTable();
}

void AlignmentPanel::clearPairs() {
    pairs_.clear();
    residuals_m_.clear();
    if (solution_) solution_->clear();
    if (table_) refreshTable();
    emit pairsChanged();
}

std::optional<Transform> AlignmentPanel::solve() {
    std::vector<const Pair*> complete;
    for (const Pair& p : pairs_)
        if (p.source && p.target) complete.push_back(&p);
    if (complete.size() < 3) {
        solution_->setText(tr("Pick at least three pairs (%1 so far).").arg(complete.size()));
        return std::nullopt;
    }
    Eigen::Matrix3Xd s(3, static_cast<Eigen::Index>(complete.size())), t(3, static_cast<Eigen::Index>(complete.size()));
    for (std::size_t i = 0; i < complete.size(); ++i) {
        s.col(static_cast<Eigen::Index>(i)) = *complete[i]->source;
        t.col(static_cast<Eigen::Index>(i)) = *complete[i]->target;
    }
    try {
        const Transform solved = registration::umeyama(s, t, {}, with_scale_->isChecked());
        residuals_m_.clear();
        double sum2 = 0;
        for (std::size_t i = 0; i < complete.size(); ++i) {
            residuals_m_.push_back((solved.apply(*complete[i]->source) - *complete[i]->target).norm());
            sum2 += residuals_m_.back() * residuals_m_.back();
        }
        solution_->setText(tr("RMS of the pairs %L1 cm%2").arg(std::sqrt(sum2 / static_cast<double>(complete.size())) * 100, 0, 'f', 2)
                               .arg(with_scale_->isChecked() ? tr(", scale %L1").arg(solved.scale(), 0, 'f', 4) : QString()));
        refreshTable();
        return solved;
    } catch (const Error& e) {
        solution_->setText(tr("Cannot solve: %1").arg(QString::fromStdString(e.what())));
        return std::nullopt;
    }
}

bool AlignmentPanel::apply() {
    const std::optional<Transform> solved = solve();
    if (!solved) return false;
    const auto& assets = window_->assets();
    const Transform after = Transform::fromMatrix(assets[static_cast<std::size_t>(target_)].placement.matrix() * solved->matrix(), 1e-6);
    window_->moveAsset(source_, after, tr("Align by %n point pair(s)", nullptr, static_cast<int>(residuals_m_.size())));
    emit message(tr("Aligned by point pairs: %1").arg(solution_->text()));
    return true;
}

void AlignmentPanel::nudge(int axis, double sign, bool rotate) {
    const auto& assets = window_->assets();
    if (source_ < 0 || source_ >= static_cast<int>(assets.size())) return;
    const StudioAsset& asset = assets[static_cast<std::size_t>(source_)];
    Eigen::Matrix4d step = Eigen::Matrix4d::Identity();
    const Eigen::Vector3d direction = Eigen::Vector3d::Unit(axis);
    if (rotate) {
        // About the source's centre, so it turns in place.
        const FloatArray& xyz = positionsOf(*asset.data);
        Eigen::Vector3d centre = Eigen::Vector3d::Zero();
        const std::size_t n = xyz.size() / 3;
        for (std::size_t i = 0; i < n; ++i) centre += Eigen::Vector3d(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
        if (n) centre /= static_cast<double>(n);
        centre = (asset.placement.matrix() * centre.homogeneous()).head<3>();
        const Eigen::Matrix3d r = Eigen::AngleAxisd(sign * step_deg_->value() * M_PI / 180.0, direction).toRotationMatrix();
        step.block<3, 3>(0, 0) = r;
        step.block<3, 1>(0, 3) = centre - r * centre;
    } else {
        step.block<3, 1>(0, 3) = sign * step_m_->value() * direction;
    }
    window_->moveAsset(source_, Transform::fromMatrix(step * asset.placement.matrix(), 1e-6), tr("Nudge"), kNudgeMergeKey);
}

bool AlignmentPanel::handlesShown() const { return handles_ && handles_->GetEnabled(); }
vtkBoxWidget2* AlignmentPanel::handles() const { return handles_; }

void AlignmentPanel::setHandlesShown(bool on) {
    if (show_handles_->isChecked() != on) {
        const QSignalBlocker block(show_handles_);
        show_handles_->setChecked(on);
    }
    if (!on) {
        if (handles_) handles_->SetEnabled(0);
        window_->viewport()->update();
        return;
    }
    if (!handles_) {
        handles_ = vtkSmartPointer<vtkBoxWidget2>::New();
        auto* box = vtkBoxRepresentation::New();
        box->SetPlaceFactor(1.0);
        box->GetOutlineProperty()->SetColor(0.95, 0.55, 0.15);
        handles_->SetRepresentation(box);
        box->Delete();
        handles_->ScalingEnabledOff();  // a placement is rigid: move (centre handle) and turn (drag a face) only
        handles_->MoveFacesEnabledOff();
        handles_->SetInteractor(window_->viewport()->interactor());
        handles_->AddObserver(vtkCommand::EndInteractionEvent, this, &AlignmentPanel::onHandlesDragged);
    }
    placeHandles();
    handles_->SetEnabled(1);
    window_->viewport()->update();
}

void AlignmentPanel::placeHandles() {
    const auto& assets = window_->assets();
    if (!handles_ || source_ < 0 || source_ >= static_cast<int>(assets.size())) return;
    const StudioAsset& asset = assets[static_cast<std::size_t>(source_)];
    placement_at_handles_ = asset.placement;
    double bounds[6];
    std::copy_n(asset.prop->GetBounds(), 6, bounds);  // in the world, as placed
    vtkBoxRepresentation::SafeDownCast(handles_->GetRepresentation())->PlaceWidget(bounds);
}

void AlignmentPanel::onHandlesDragged(vtkObject*, unsigned long, void*) {
    // The box's motion since it was placed, applied to the source's placement then.
    vtkNew<vtkTransform> motion;
    vtkBoxRepresentation::SafeDownCast(handles_->GetRepresentation())->GetTransform(motion);
    Eigen::Matrix4d m;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m(r, c) = motion->GetMatrix()->GetElement(r, c);
    window_->moveAsset(source_, Transform::fromMatrix(m * placement_at_handles_.matrix(), 1e-6), tr("Move with handles"));
    placeHandles();
}

void AlignmentPanel::refreshTable() {
    table_->setRowCount(static_cast<int>(pairs_.size()));
    std::size_t complete = 0;
    for (std::size_t i = 0; i < pairs_.size(); ++i) {
        const Pair& p = pairs_[i];
        QString residual;
        if (p.source && p.target) {
            if (complete < residuals_m_.size()) residual = QString::number(residuals_m_[complete] * 100, 'f', 2);
            ++complete;
        }
        const QStringList cells = {QString::number(i + 1), pointText(p.source), pointText(p.target), residual};
        for (int c = 0; c < cells.size(); ++c) table_->setItem(static_cast<int>(i), c, new QTableWidgetItem(cells[c]));
    }
    if (next_) next_->setText("<b>" + nextPickText().toHtmlEscaped() + "</b>");
    updateMarkers();
}

}  // namespace mrc::studio
