#include "registration/registration_panel.h"

#include "app/engine_text.h"
#include "registration/registration_runner.h"
#include "widgets/units.h"
#include "widgets/wheel_guard.h"
#include "registration/result_charts.h"
#include "widgets/parameter_editor.h"

#include "mrc/registration/auto_scale.h"
#include "mrc/registration/pipeline_parameters.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QResizeEvent>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSlider>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include <cmath>

namespace mrc::studio {
namespace {

// The results table's verdict column.
QString verdictCell(const Validity& v) {
    return v.doubtful ? RegistrationPanel::tr("doubtful")
           : !v.valid ? RegistrationPanel::tr("invalid")
           : v.reasons.empty() ? RegistrationPanel::tr("valid")
                               : RegistrationPanel::tr("valid, with warnings");
}

// A verdict status as the result document writes it ("valid", "doubtful", "invalid").
QString statusName(const std::string& status) {
    if (status == "valid") return RegistrationPanel::tr("valid");
    if (status == "doubtful") return RegistrationPanel::tr("doubtful");
    if (status == "invalid") return RegistrationPanel::tr("invalid");
    return QString::fromStdString(status);
}

// Preset values survive the editor's rounding: only what the user changed is applied.
bool sameValue(const plugin::ParameterValue& a, const plugin::ParameterValue& b) {
    if (const auto* x = std::get_if<double>(&a)) return std::abs(*x - std::get<double>(b)) <= 1e-9 * std::max(1.0, std::abs(*x)) + 0.5e-4;
    return a == b;
}

QString stageName(const QString& stage) {
    if (stage == "scale") return RegistrationPanel::tr("Measuring the clouds' scale");
    if (stage == "filter") return RegistrationPanel::tr("Filtering");
    if (stage == "downsample") return RegistrationPanel::tr("Downsampling");
    if (stage == "features") return RegistrationPanel::tr("Computing features");
    if (stage == "match") return RegistrationPanel::tr("Matching");
    if (stage == "coarse") return RegistrationPanel::tr("Coarse alignment");
    if (stage == "fine") return RegistrationPanel::tr("Fine alignment");
    if (stage == "verdict") return RegistrationPanel::tr("Checking the result");
    if (stage == "residuals") return RegistrationPanel::tr("Residual map");
    return stage;
}

int stageNumber(const QString& stage) {
    const QStringList order = {"scale", "filter", "downsample", "features", "match", "coarse", "fine", "verdict", "residuals"};
    return std::max(0, static_cast<int>(order.indexOf(stage)));
}

}  // namespace

RegistrationPanel::RegistrationPanel(QWidget* parent) : QWidget(parent) {
    runner_ = new RegistrationRunner(this);
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    source_label_ = new QLabel(this);
    source_ = new QComboBox(this);
    form->addRow(source_label_, source_);
    target_label_ = new QLabel(this);
    target_ = new QComboBox(this);
    form->addRow(target_label_, target_);
    preset_label_ = new QLabel(this);
    preset_ = new QComboBox(this);
    for (const auto& name : registration::presetNames()) preset_->addItem(QString::fromStdString(name));
    form->addRow(preset_label_, preset_);
    coarse_label_ = new QLabel(this);
    coarse_ = new QComboBox(this);
    for (const char* m : {"tls", "turbo", "ransac", "fgr", "none"}) coarse_->addItem(QString(), QString::fromLatin1(m));
    form->addRow(coarse_label_, coarse_);
    fine_label_ = new QLabel(this);
    fine_ = new QComboBox(this);
    for (const char* m : {"vgicp", "gicp", "icp", "icp-plane", "none"}) fine_->addItem(QString(), QString::fromLatin1(m));
    form->addRow(fine_label_, fine_);
    layout->addLayout(form);
    use_filters_ = new QCheckBox(this);
    layout->addWidget(use_filters_);
    parameters_toggle_ = new QToolButton(this);
    parameters_toggle_->setCheckable(true);
    parameters_toggle_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    parameters_toggle_->setArrowType(Qt::RightArrow);
    layout->addWidget(parameters_toggle_);
    parameters_ = new ParameterEditor(this);
    auto* scroll = new QScrollArea(this);
    scroll->setWidget(parameters_);
    scroll->setWidgetResizable(true);
    scroll->setMinimumHeight(220);
    parameters_area_ = scroll;
    parameters_area_->hide();
    layout->addWidget(parameters_area_);

    auto* buttons = new QHBoxLayout;
    run_ = new QPushButton(this);
    refine_ = new QPushButton(this);
    cancel_ = new QPushButton(this);
    cancel_->setEnabled(false);
    buttons->addWidget(run_, 1);
    buttons->addWidget(refine_);
    buttons->addWidget(cancel_);
    layout->addLayout(buttons);
    progress_ = new QProgressBar(this);
    progress_->setRange(0, 8);
    progress_->setValue(0);
    stage_ = new QLabel(this);
    layout->addWidget(progress_);
    layout->addWidget(stage_);

    results_ = new QTableWidget(0, 6, this);
    results_->setSelectionBehavior(QAbstractItemView::SelectRows);
    results_->setSelectionMode(QAbstractItemView::SingleSelection);
    results_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    results_->verticalHeader()->hide();
    results_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    results_->horizontalHeader()->setStretchLastSection(true);
    results_->setMinimumHeight(90);
    layout->addWidget(results_);
    verdict_ = new QLabel(this);
    verdict_->setWordWrap(true);
    verdict_->setTextFormat(Qt::RichText);
    verdict_->setMargin(6);
    layout->addWidget(verdict_);
    metrics_ = new QLabel(this);
    metrics_->setWordWrap(true);
    metrics_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(metrics_);
    // Auto's lengths for the selected run, and a way to keep them for the next runs.
    scale_ = new QLabel(this);
    scale_->setWordWrap(true);
    scale_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(scale_);
    pin_scale_ = new QPushButton(this);
    pin_scale_->setEnabled(false);
    layout->addWidget(pin_scale_);
    convergence_ = new ConvergencePlot(this);
    histogram_ = new ResidualHistogram(this);
    layout->addWidget(convergence_);
    layout->addWidget(histogram_);

    display_box_ = new QGroupBox(this);
    auto* display = new QFormLayout(display_box_);
    pose_label_ = new QLabel(this);
    pose_ = new QComboBox(this);
    pose_->addItems({QString(), QString(), QString(), QString()});
    pose_->setCurrentIndex(2);
    animate_ = new QCheckBox(this);
    display->addRow(pose_label_, pose_);
    display->addRow(animate_);
    overlay_ = new QCheckBox(this);
    overlay_->setChecked(display_.overlay_colours);
    display->addRow(overlay_);
    auto* residual_row = new QHBoxLayout;
    residual_map_ = new QCheckBox(this);
    residual_range_ = new QDoubleSpinBox(this);
    residual_range_->setRange(0.1, 100.0);
    residual_range_->setValue(display_.residual_range_m * 100);
    residual_mode_ = new QComboBox(this);
    residual_mode_->addItems({QString(), QString()});
    residual_row->addWidget(residual_map_, 1);
    residual_row->addWidget(residual_range_);
    display->addRow(residual_row);
    display->addRow(residual_mode_);  // a row of its own: beside the range it widened the dock
    auto* pairs_row = new QHBoxLayout;
    correspondences_ = new QCheckBox(this);
    thinning_ = new QSlider(Qt::Horizontal, this);
    thinning_->setRange(1, 100);
    thinning_->setValue(display_.correspondence_percent);
    pairs_row->addWidget(correspondences_);
    pairs_row->addWidget(thinning_, 1);
    display->addRow(pairs_row);
    auto* slider_row = new QHBoxLayout;
    slider_ = new QCheckBox(this);
    slider_inverted_ = new QCheckBox(this);
    slider_row->addWidget(slider_, 1);
    slider_row->addWidget(slider_inverted_);
    display->addRow(slider_row);
    layout->addWidget(display_box_);

    export_box_ = new QGroupBox(this);
    auto* anchor_form = new QFormLayout(export_box_);
    anchor_kind_label_ = new QLabel(this);
    anchor_kind_ = new QComboBox(this);
    anchor_kind_->addItem(QString(), "scan_frame");
    anchor_kind_->addItem(QString(), "spatial_anchor");
    anchor_form->addRow(anchor_kind_label_, anchor_kind_);
    anchor_name_label_ = new QLabel(this);
    anchor_name_ = new QLineEdit("scan", this);
    anchor_form->addRow(anchor_name_label_, anchor_name_);
    anchor_uuid_label_ = new QLabel(this);
    anchor_uuid_ = new QLineEdit(this);
    anchor_uuid_->setPlaceholderText("xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx");
    anchor_form->addRow(anchor_uuid_label_, anchor_uuid_);
    auto* export_row = new QHBoxLayout;
    export_ = new QPushButton(this);
    report_ = new QPushButton(this);
    point_pairs_ = new QPushButton(this);
    export_row->addWidget(export_);
    export_row->addWidget(report_);
    anchor_form->addRow(export_row);
    anchor_form->addRow(point_pairs_);
    layout->addWidget(export_box_);
    layout->addStretch(1);
    // The dock keeps the width the 3D view leaves it (380 px on a 1400 px window): combos size to a
    // short text, not to their longest item ("None (start from the current pose)"), which made the
    // panel wider than the dock and hid its right edge (the verdict's end, the Verdict column).
    for (QComboBox* combo : findChildren<QComboBox*>()) {
        combo->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        combo->setMinimumContentsLength(10);
    }

    connect(preset_, &QComboBox::currentIndexChanged, this, &RegistrationPanel::loadPreset);
    for (QComboBox* picker : {source_, target_})
        connect(picker, &QComboBox::currentIndexChanged, this, [this] { emit assetsChosen(sourceIndex(), targetIndex()); });
    connect(parameters_toggle_, &QToolButton::toggled, this, [this](bool open) {
        parameters_area_->setVisible(open);
        parameters_toggle_->setArrowType(open ? Qt::DownArrow : Qt::RightArrow);
    });
    connect(run_, &QPushButton::clicked, this, &RegistrationPanel::run);
    connect(refine_, &QPushButton::clicked, this, &RegistrationPanel::refineFromCurrentPose);
    connect(cancel_, &QPushButton::clicked, this, &RegistrationPanel::cancel);
    connect(runner_, &RegistrationRunner::stageChanged, this, [this](const QString& stage, double) {
        progress_->setValue(stageNumber(stage));
        stage_->setText(stageName(stage));
    });
    connect(runner_, &RegistrationRunner::finished, this, [this](std::shared_ptr<RegistrationRun> run) {
        run_->setEnabled(true);
        refine_->setEnabled(true);
        cancel_->setEnabled(false);
        progress_->setValue(progress_->maximum());
        const auto& reasons = run->result.validity.reasons;
        if (!run->result.validity.valid && std::any_of(reasons.begin(), reasons.end(), mrc::isCancelledReason)) {
            stage_->setText(tr("Cancelled"));
            progress_->setValue(0);
            emit message(tr("Registration cancelled."));
            return;
        }
        stage_->setText(tr("Done in %L1 s").arg(run->result.total_seconds, 0, 'f', 2));
        addRun(run);
        emit runFinished(static_cast<int>(runs_.size()) - 1);
        selectRun(static_cast<int>(runs_.size()) - 1);
    });
    connect(runner_, &RegistrationRunner::failed, this, [this](const QString& text) {
        run_->setEnabled(true);
        refine_->setEnabled(true);
        cancel_->setEnabled(false);
        progress_->setValue(0);
        stage_->setText(tr("Failed: %1").arg(text));
        emit message(tr("Registration failed: %1").arg(text));
    });
    connect(results_, &QTableWidget::itemSelectionChanged, this, [this] {
        const int index = selectedRun();
        if (index >= 0 && display_.residual_map) ensureResiduals(*runs_[static_cast<std::size_t>(index)]);  // a project's run keeps none
        showRun(index);
        if (index >= 0) emit runSelected(index);
    });
    connect(pose_, &QComboBox::currentIndexChanged, this, &RegistrationPanel::emitDisplay);
    for (QCheckBox* box : {animate_, overlay_, residual_map_, correspondences_, slider_, slider_inverted_}) connect(box, &QCheckBox::toggled, this, &RegistrationPanel::emitDisplay);
    connect(residual_range_, &QDoubleSpinBox::valueChanged, this, [this] {
        emitDisplay();
        showRun(selectedRun());
    });
    connect(thinning_, &QSlider::valueChanged, this, &RegistrationPanel::emitDisplay);
    connect(residual_mode_, &QComboBox::currentIndexChanged, this, [this] {
        display_.residual_to_plane = residual_mode_->currentIndex() == 1;
        if (const int index = selectedRun(); index >= 0) ensureResiduals(*runs_[static_cast<std::size_t>(index)]);
        showRun(selectedRun());
        emitDisplay();
    });
    connect(pin_scale_, &QPushButton::clicked, this, [this] { pinRunLengths(selectedRun()); });
    connect(export_, &QPushButton::clicked, this, [this] { if (selectedRun() >= 0) emit exportRequested(selectedRun()); });
    connect(report_, &QPushButton::clicked, this, [this] { if (selectedRun() >= 0) emit reportRequested(selectedRun()); });
    connect(point_pairs_, &QPushButton::clicked, this, &RegistrationPanel::pointPairsRequested);
    loadPreset();
    retranslate();
    showRun(-1);
    guardWheel(this);  // the panel scrolls: a control passing under the pointer keeps its value
}

RegistrationPanel::~RegistrationPanel() = default;

void RegistrationPanel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QWidget::changeEvent(event);
}

void RegistrationPanel::retranslate() {
    source_label_->setText(tr("Source"));
    source_->setToolTip(tr("The reconstruction to move: splats, a mesh or points"));
    target_label_->setText(tr("Target"));
    target_->setToolTip(tr("The scan of the room it is registered to"));
    preset_label_->setText(tr("Preset"));
    preset_->setToolTip(tr("auto: the paper's settings scaled to the data (a room keeps them); paper-realworld: the paper's settings "
                           "for headset scans, never scaled; paper-replica: simulated scans; fast: coarser voxels; robust: larger noise "
                           "bound and budgets"));
    coarse_label_->setText(tr("Coarse"));
    const QStringList coarse_names = {tr("TLS-clique (TEASER++-style)"), tr("TurboClique"), tr("RANSAC"), tr("FGR"), tr("None (start from the current pose)")};
    for (int i = 0; i < coarse_names.size(); ++i) coarse_->setItemText(i, coarse_names[i]);
    fine_label_->setText(tr("Fine"));
    const QStringList fine_names = {tr("VGICP"), tr("GICP"), tr("ICP (point to point)"), tr("ICP (point to plane)"), tr("None")};
    for (int i = 0; i < fine_names.size(); ++i) fine_->setItemText(i, fine_names[i]);
    use_filters_->setText(tr("Filter the source as the Filters panel shows"));
    use_filters_->setToolTip(tr("On: crop, box, density, opacity and τ as set in the Filters panel. Off: the preset's source filters "
                                "(the paper's: 10 m crop, 0.2 m / 3 density, τ at the median)"));
    parameters_toggle_->setText(tr("Parameters"));
    run_->setText(tr("Run registration"));
    refine_->setText(tr("Refine from here"));
    refine_->setToolTip(tr("Only the fine stage, starting from the source's current placement"));
    cancel_->setText(tr("Cancel"));
    results_->setHorizontalHeaderLabels({tr("#"), tr("Method"), tr("Time (s)"), tr("Fitness"), tr("RMSE (cm)"), tr("Verdict")});
    display_box_->setTitle(tr("Display"));
    pose_label_->setText(tr("Pose"));
    residual_range_->setSuffix(unitSuffix("cm"));
    pose_->setItemText(0, tr("Before"));
    pose_->setItemText(1, tr("Coarse"));
    pose_->setItemText(2, tr("Final"));
    pose_->setItemText(3, tr("As placed (moved since)"));
    animate_->setText(tr("Animate coarse ↔ final"));
    overlay_->setText(tr("Contrasting colours (source orange, target blue)"));
    residual_map_->setText(tr("Residual map up to"));
    residual_mode_->setItemText(0, tr("to the nearest scan point"));
    residual_mode_->setItemText(1, tr("to the scan's local plane"));
    residual_mode_->setToolTip(tr("Nearest point: cloud-to-cloud distance (includes the scan's point spacing). Local plane: distance to the plane "
                                  "through the 8 nearest scan points"));
    correspondences_->setText(tr("Correspondences"));
    thinning_->setToolTip(tr("Share of the correspondences drawn"));
    slider_->setText(tr("3D Slider preview"));
    slider_->setToolTip(tr("The target seen through a hemisphere in the source, as in the headset; drag the sphere's handles to move and size it"));
    slider_inverted_->setText(tr("Inverted"));
    export_box_->setTitle(tr("Export"));
    anchor_kind_label_->setText(tr("Anchored to"));
    anchor_kind_->setItemText(0, tr("Scan frame"));
    anchor_kind_->setItemText(1, tr("Spatial anchor"));
    anchor_name_label_->setText(tr("Anchor name"));
    anchor_uuid_label_->setText(tr("Anchor UUID"));
    export_->setText(tr("Export transform..."));
    pin_scale_->setText(tr("Keep these lengths"));
    pin_scale_->setToolTip(tr("Put the selected run's lengths into the parameters, where they stay as set: later runs no longer scale them"));
    report_->setText(tr("Report..."));
    point_pairs_->setText(tr("Align by point pairs..."));
    for (int row = 0; row < results_->rowCount() && row < static_cast<int>(runs_.size()); ++row)
        if (QTableWidgetItem* item = results_->item(row, 5)) item->setText(verdictCell(runs_[static_cast<std::size_t>(row)]->result.validity));
    showRun(selectedRun());
}

void RegistrationPanel::setAssets(const std::vector<StudioAsset>* assets) {
    assets_ = assets;
    refreshPickers();
}

void RegistrationPanel::refreshPickers() {
    const int source = source_->currentData().isValid() ? source_->currentData().toInt() : -1;
    const int target = target_->currentData().isValid() ? target_->currentData().toInt() : -1;
    const QSignalBlocker b1(source_), b2(target_);
    source_->clear();
    target_->clear();
    if (!assets_) return;
    for (std::size_t i = 0; i < assets_->size(); ++i) {
        const StudioAsset& a = (*assets_)[i];
        const QString name = QFileInfo(a.path).fileName();
        source_->addItem(name, static_cast<int>(i));
        target_->addItem(name, static_cast<int>(i));
    }
    // Keep the choice; otherwise the first reconstruction (or asset) and the first other scan (or asset).
    auto first = [&](bool want_reconstruction, int not_this) {
        for (int pass = 0; pass < 2; ++pass)
            for (std::size_t i = 0; i < assets_->size(); ++i)
                if (static_cast<int>(i) != not_this && (pass == 1 || (*assets_)[i].isReconstruction() == want_reconstruction))
                    return static_cast<int>(i);
        return -1;
    };
    const int s = source_->findData(source) >= 0 ? source : first(true, -1);
    const int t = target_->findData(target) >= 0 && target != s ? target : first(false, s);
    source_->setCurrentIndex(source_->findData(s));
    target_->setCurrentIndex(target_->findData(t));
    emit assetsChosen(sourceIndex(), targetIndex());  // the pickers were refilled behind blocked signals
}

int RegistrationPanel::sourceIndex() const { return source_->currentData().isValid() ? source_->currentData().toInt() : -1; }
int RegistrationPanel::targetIndex() const { return target_->currentData().isValid() ? target_->currentData().toInt() : -1; }

void RegistrationPanel::setSource(int asset_index) { source_->setCurrentIndex(source_->findData(asset_index)); }
void RegistrationPanel::setTarget(int asset_index) { target_->setCurrentIndex(target_->findData(asset_index)); }
void RegistrationPanel::setPreset(const QString& name) { preset_->setCurrentText(name); }

void RegistrationPanel::loadPreset() {
    kept_lengths_.clear();
    const registration::PipelineParams p = registration::preset(preset_->currentText().toStdString());
    parameters_->setParameters(registration::pipelineParameterSpecs(), registration::pipelineParameterValues(p));
    coarse_->setCurrentIndex(coarse_->findData(QString::fromLatin1(registration::toString(p.coarse))));
    fine_->setCurrentIndex(fine_->findData(p.fine_enabled ? QString::fromLatin1(registration::toString(p.fine.method)) : QString("none")));
}

registration::PipelineParams RegistrationPanel::currentParams() const {
    registration::PipelineParams p = registration::preset(preset_->currentText().toStdString());
    const plugin::ParameterValues preset_values = registration::pipelineParameterValues(p);
    plugin::ParameterValues edits;
    const plugin::ParameterValues shown = parameters_->values();  // a named copy: all() refers into it
    for (const auto& [name, value] : shown.all())
        if (!sameValue(value, preset_values.all().at(name))) {
            edits.set(name, value);
            p.scale.pinned.push_back(name);  // a length the user set is theirs: auto scales the others
        }
    registration::applyPipelineParameters(p, edits);
    p.scale.pinned.insert(p.scale.pinned.end(), kept_lengths_.begin(), kept_lengths_.end());
    p.retry.enabled = true;  // an invalid first try is retried at neighbouring scales (the CLI's --retry)
    p.coarse = registration::coarseMethodFromString(coarse_->currentData().toString().toStdString());
    const QString fine = fine_->currentData().toString();
    p.fine_enabled = fine != "none";
    if (p.fine_enabled) {
        const registration::FineMethod chosen = registration::fineMethodFromString(fine.toStdString());
        if (chosen != p.fine.method) p.scale.pinned.emplace_back("fine.method");  // changed from the preset's: the user's
        p.fine.method = chosen;
    }
    const int source = source_->currentData().isValid() ? source_->currentData().toInt() : -1;
    if (use_filters_->isChecked() && assets_ && source >= 0 && (*assets_)[static_cast<std::size_t>(source)].filters) {
        // Exactly what the Filters panel shows: a filter it has off is off here too.
        const FilterSettings& f = *(*assets_)[static_cast<std::size_t>(source)].filters;
        p.source.enabled = true;
        p.source.crop_radius_m = f.base.crop ? f.base.crop_radius_m : 1e9;
        p.source.crop_centre_m = f.base.crop_centre_m;
        p.source.box_m = f.base.box ? std::optional<Eigen::AlignedBox3d>(f.base.box_m) : std::nullopt;
        p.source.density_cell_m = f.base.density_cell_m;
        p.source.density_min_points = f.base.density ? f.base.density_min_points : 1;
        p.source.min_opacity = f.base.min_opacity;
        p.source.tau = f.tau ? *f.tau : -1.0;
        p.scale.pinned.insert(p.scale.pinned.end(), {"source.crop_radius_m", "source.density_cell_m"});
    }
    return p;
}

std::optional<RegistrationRun> RegistrationPanel::prepareRun() {
    if (!assets_ || sourceIndex() < 0 || targetIndex() < 0) {
        emit message(tr("Open a reconstruction and a scan first."));
        return std::nullopt;
    }
    RegistrationRun r;
    r.source_index = sourceIndex();
    r.target_index = targetIndex();
    if (r.source_index == r.target_index) {
        emit message(tr("Source and target are the same asset."));
        return std::nullopt;
    }
    try {
        r.params = currentParams();
    } catch (const std::exception& e) {
        emit message(tr("Registration parameters: %1").arg(QString::fromStdString(e.what())));
        return std::nullopt;
    }
    return r;
}

void RegistrationPanel::run() {
    if (auto r = prepareRun()) start(std::move(*r));
}

void RegistrationPanel::refineFromCurrentPose() {
    auto r = prepareRun();
    if (!r) return;
    r->params.coarse = registration::CoarseMethod::None;
    r->params.fine_enabled = true;  // refining needs a fine stage
    const StudioAsset& target = (*assets_)[static_cast<std::size_t>(r->target_index)];
    // The pipeline works in the target's own frame: the source's pose relative to the target.
    r->initial = Transform::fromMatrix(target.placement.matrix().inverse() * (*assets_)[static_cast<std::size_t>(r->source_index)].placement.matrix());
    start(std::move(*r));
}

void RegistrationPanel::start(RegistrationRun r) {
    if (runner_->busy()) return;
    const StudioAsset& source = (*assets_)[static_cast<std::size_t>(r.source_index)];
    const StudioAsset& target = (*assets_)[static_cast<std::size_t>(r.target_index)];
    r.id = runs_.empty() ? 1 : runs_.back()->id + 1;
    r.source_path = source.path;
    r.target_path = target.path;
    r.placement_before = source.placement;
    run_->setEnabled(false);
    refine_->setEnabled(false);
    cancel_->setEnabled(true);
    progress_->setValue(0);
    stage_->setText(tr("Starting..."));
    emit message(tr("Registering %1 to %2 (%3)").arg(QFileInfo(source.path).fileName(), QFileInfo(target.path).fileName(), r.methodText()));
    runner_->start(std::move(r), source.data, target.data);
}

void RegistrationPanel::cancel() { runner_->cancel(); }
bool RegistrationPanel::running() const { return runner_->busy(); }

void RegistrationPanel::addRun(std::shared_ptr<RegistrationRun> r) {
    runs_.push_back(r);
    const int row = results_->rowCount();
    const QSignalBlocker block(results_);
    results_->insertRow(row);
    const auto& res = r->result;
    const QStringList cells = {QString::number(r->id), r->methodText(), QLocale().toString(res.total_seconds, 'f', 2),
                               QStringLiteral("%L1 %").arg(res.fitness * 100, 0, 'f', 1), QLocale().toString(res.inlier_rmse_m * 100, 'f', 2),
                               verdictCell(res.validity)};
    for (int c = 0; c < cells.size(); ++c) {
        auto* item = new QTableWidgetItem(cells[c]);
        if (c == 5)
            item->setForeground(res.validity.valid ? QColor(30, 130, 50) : res.validity.doubtful ? QColor(180, 110, 0) : QColor(190, 40, 30));
        results_->setItem(row, c, item);
    }
}

void RegistrationPanel::setRuns(const std::vector<std::shared_ptr<RegistrationRun>>& runs) {
    {
        const QSignalBlocker block(results_);
        results_->clearSelection();
        results_->setRowCount(0);
    }
    runs_.clear();
    for (const auto& run : runs) addRun(run);
    refreshPickers();
    showRun(-1);
}

void RegistrationPanel::showPoseAs(ResultDisplay::Pose pose) {
    const QSignalBlocker block(pose_);
    pose_->setCurrentIndex(static_cast<int>(pose));
    display_.pose = pose;
}

int RegistrationPanel::selectedRun() const {
    const auto rows = results_->selectionModel() ? results_->selectionModel()->selectedRows() : QModelIndexList{};
    return rows.isEmpty() ? -1 : rows.first().row();
}

void RegistrationPanel::selectRun(int index) {
    if (index < 0 || index >= results_->rowCount()) return;
    results_->selectRow(index);
}

QString RegistrationPanel::verdictText() const { return verdict_->text(); }

void RegistrationPanel::showRun(int index) {
    const bool has = index >= 0 && index < static_cast<int>(runs_.size());
    display_box_->setEnabled(has);
    export_->setEnabled(has);
    report_->setEnabled(has);
    if (!has) {
        verdict_->setText(tr("No registration selected. Pick a source and a target and press Run."));
        verdict_->setStyleSheet({});
        metrics_->clear();
        scale_->clear();
        pin_scale_->setEnabled(false);
        convergence_->setHistory({});
        histogram_->setDistances({}, display_.residual_range_m);
        return;
    }
    const RegistrationRun& r = *runs_[static_cast<std::size_t>(index)];
    const auto& res = r.result;
    const registration::PipelineParams& used = registration::parametersUsed(res, r.params);
    QString headline;
    QString colour;
    if (res.validity.doubtful) {
        // Not a failure and not a result: the pose cannot be told apart from a wrong one.
        headline = tr("⚠ Doubtful: the pose may be wrong");
        colour = "#fbe3b3";
    } else if (!res.validity.valid) {
        headline = tr("✘ Registration failed");
        colour = "#f4c7c3";
    } else if (!res.validity.reasons.empty()) {
        headline = tr("⚠ Registered, with doubts");
        colour = "#fbe3b3";
    } else {
        headline = tr("✔ Registered");
        colour = "#c8e6c9";
    }
    QString text = QStringLiteral("<b style='font-size:large'>%1</b><br>").arg(headline);
    // Two measures, two names: the verdict's fitness is over the fine stage's even sample; the
    // residuals are every source element's distance at the final pose.
    if (res.fitness > 0)
        text += tr("Fitness: %L1 % of the fine stage's sample within %L2 cm of the scan, RMSE %L3 cm")
                    .arg(res.fitness * 100, 0, 'f', 1)
                    .arg(used.fitness_distance_m * 100, 0, 'g', 3)
                    .arg(res.inlier_rmse_m * 100, 0, 'f', 2);
    else
        text += tr("No result: no point of the fine stage's sample lies within %L1 cm of the scan").arg(used.fitness_distance_m * 100, 0, 'g', 3);
    // At a failed pose, distances say nothing about the reconstruction: left out.
    if (!r.residuals.distance_m.empty() && res.validity.valid) {
        text += "<br>" + tr("Every source point: %L1 % within 1 cm, %L2 % within 2 cm, %L3 % within 5 cm (median %L4 cm)")
                             .arg(r.residuals.within_1cm * 100, 0, 'f', 1)
                             .arg(r.residuals.within_2cm * 100, 0, 'f', 1)
                             .arg(r.residuals.within_5cm * 100, 0, 'f', 1)
                             .arg(r.residuals.median_m * 100, 0, 'f', 2);
        if (r.residuals.median_m > used.fitness_distance_m)
            text += "<br>• " + tr("The median distance is beyond the fitness distance: the scan may be sparser than the source (LiDAR lines), "
                                  "or the pose off where the sample did not look");
    }
    for (const auto& reason : res.validity.reasons) text += "<br>• " + engineText(reason).toHtmlEscaped();
    for (std::size_t i = 0; i < res.attempts.size(); ++i) {
        const auto& a = res.attempts[i];
        text += "<br>" + tr("Attempt %1 (%2): %3, fitness %L4 %%5")
                             .arg(i + 1)
                             .arg(engineText(a.change).toHtmlEscaped())
                             .arg(statusName(a.status))
                             .arg(a.fitness * 100, 0, 'f', 1)
                             .arg(static_cast<int>(i) == res.chosen_attempt ? tr(" — the result") : QString());
    }
    verdict_->setText(text);
    verdict_->setStyleSheet(QStringLiteral("QLabel { background: %1; color: black; border-radius: 4px; }").arg(colour));
    const auto q = res.transform.quaternionWxyz();
    const auto& t = res.transform.translation();
    metrics_->setText(tr("%1 in %L2 s · %L3 → %L4 source points, %L5 → %L6 scan points · %L7 correspondences, %L8 coarse inliers\n"
                         "rotation (w x y z) %L9 %L10 %L11 %L12 · translation %L13 %L14 %L15 m")
                          .arg(r.methodText())
                          .arg(res.total_seconds, 0, 'f', 2)
                          .arg(res.source_points)
                          .arg(res.source_after_filters)
                          .arg(res.target_points)
                          .arg(res.target_after_filters)
                          .arg(res.correspondences)
                          .arg(res.coarse_inliers)
                          .arg(q[0], 0, 'f', 5)
                          .arg(q[1], 0, 'f', 5)
                          .arg(q[2], 0, 'f', 5)
                          .arg(q[3], 0, 'f', 5)
                          .arg(t.x(), 0, 'f', 4)
                          .arg(t.y(), 0, 'f', 4)
                          .arg(t.z(), 0, 'f', 4));
    if (res.tls.max_clique > 0)
        metrics_->setText(metrics_->text() + "\n" +
                          (res.tls.clique_exact ? tr("max clique %L1 (exact)").arg(res.tls.max_clique)
                                                : tr("max clique %L1 (the exact search hit its time budget: the best found)").arg(res.tls.max_clique)));
    if (res.source_outside_crop > 0)
        metrics_->setText(metrics_->text() + "\n" +
                          tr("The %L1 m radius crop left out %L2 of the source's %L3 points (%4 %)")
                              .arg(used.source.crop_radius_m, 0, 'f', 1)
                              .arg(res.source_outside_crop)
                              .arg(res.source_points)
                              .arg(QLocale().toString(100.0 * static_cast<double>(res.source_outside_crop) / static_cast<double>(std::max<std::size_t>(1, res.source_points)), 'f', 1)));
    scale_->setText(tr("Scale: %1\nLengths used: voxel %L2 m, normals %L3 m, FPFH %L4 m, noise bound %L5 m, fine voxel %L6 m, "
                       "fitness within %L7 m")
                        .arg(res.scale.explanation.empty() ? tr("as set") : engineText(res.scale.explanation))
                        .arg(used.features.voxel_m, 0, 'g', 4)
                        .arg(used.features.normal_radius_m, 0, 'g', 4)
                        .arg(used.features.fpfh_radius_m, 0, 'g', 4)
                        .arg(used.tls.noise_bound_m, 0, 'g', 4)
                        .arg(used.fine_voxel_m, 0, 'g', 4)
                        .arg(used.fitness_distance_m, 0, 'g', 4));
    pin_scale_->setEnabled(res.parameters_used.has_value());
    convergence_->setHistory(res.fine_history);
    histogram_->setDistances(r.residuals.distance_m, residual_range_->value() / 100.0);
    fitHeight();
}

void RegistrationPanel::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    fitHeight();
}

void RegistrationPanel::fitHeight() {
    const int wanted = heightForWidth(width());
    if (wanted > 0 && wanted != minimumHeight()) setMinimumHeight(wanted);
}

void RegistrationPanel::pinRunLengths(int index) {
    if (index < 0 || index >= static_cast<int>(runs_.size()) || !runs_[static_cast<std::size_t>(index)]->result.parameters_used) return;
    const registration::PipelineParams& used = *runs_[static_cast<std::size_t>(index)]->result.parameters_used;
    parameters_->setParameters(registration::pipelineParameterSpecs(), registration::pipelineParameterValues(used));
    // Every scaled length is pinned, also those equal to the preset's (factor 1), until the preset is chosen again.
    kept_lengths_ = registration::scaledLengthNames();
    kept_lengths_.insert(kept_lengths_.end(), registration::downsamplingVoxelNames().begin(), registration::downsamplingVoxelNames().end());
    parameters_toggle_->setChecked(true);
    emit message(tr("The lengths of run %1 are kept: %2").arg(index + 1).arg(engineText(runs_[static_cast<std::size_t>(index)]->result.scale.explanation)));
}

void RegistrationPanel::emitDisplay() {
    display_.pose = static_cast<ResultDisplay::Pose>(pose_->currentIndex());
    display_.animate = animate_->isChecked();
    display_.overlay_colours = overlay_->isChecked();
    display_.residual_map = residual_map_->isChecked();
    display_.residual_range_m = residual_range_->value() / 100.0;
    display_.residual_to_plane = residual_mode_->currentIndex() == 1;
    display_.correspondences = correspondences_->isChecked();
    display_.correspondence_percent = thinning_->value();
    display_.slider = slider_->isChecked();
    display_.slider_inverted = slider_inverted_->isChecked();
    emit displayChanged(display_);
}

void RegistrationPanel::setDisplay(const ResultDisplay& d) {
    {
        const QSignalBlocker b0(pose_), b1(animate_), b2(overlay_), b3(residual_map_), b4(residual_range_), b5(correspondences_), b6(thinning_),
            b7(slider_), b8(slider_inverted_);
        slider_->setChecked(d.slider);
        const QSignalBlocker b9(residual_mode_);
        residual_mode_->setCurrentIndex(d.residual_to_plane ? 1 : 0);
        slider_inverted_->setChecked(d.slider_inverted);
        pose_->setCurrentIndex(static_cast<int>(d.pose));
        animate_->setChecked(d.animate);
        overlay_->setChecked(d.overlay_colours);
        residual_map_->setChecked(d.residual_map);
        residual_range_->setValue(d.residual_range_m * 100);
        correspondences_->setChecked(d.correspondences);
        thinning_->setValue(d.correspondence_percent);
    }
    if (const int index = selectedRun(); index >= 0) ensureResiduals(*runs_[static_cast<std::size_t>(index)]);  // in the mode shown
    showRun(selectedRun());
    emitDisplay();
}

void RegistrationPanel::ensureResiduals(RegistrationRun& run) {
    const registration::ResidualMode mode = residual_mode_->currentIndex() == 1 ? registration::ResidualMode::LocalPlane
                                                                                : registration::ResidualMode::NearestPoint;
    if (!run.residuals.distance_m.empty() && run.residual_mode == mode) return;
    if (!assets_ || run.source_index >= static_cast<int>(assets_->size()) || run.target_index >= static_cast<int>(assets_->size())) return;
    const StudioAsset& source = (*assets_)[static_cast<std::size_t>(run.source_index)];
    const StudioAsset& target = (*assets_)[static_cast<std::size_t>(run.target_index)];
    try {
        // On the GUI thread: a million source points take about a second (a kd-tree query each).
        computeRunResiduals(run, *source.data, asPointCloud(*target.data), mode);
    } catch (const std::exception& e) {
        emit message(tr("Residuals: %1").arg(QString::fromStdString(e.what())));
    }
}

RegistrationPanel::Anchor RegistrationPanel::anchor() const {
    // The transform lands in the world frame, +y up whatever the scan's file says (each asset's
    // up axis is its import option): the anchor's frame is +y up.
    return {anchor_kind_->currentData().toString(), anchor_name_->text().trimmed(), anchor_uuid_->text().trimmed(), "+y"};
}

void RegistrationPanel::setAnchor(const Anchor& a) {
    anchor_kind_->setCurrentIndex(std::max(0, anchor_kind_->findData(a.kind)));
    anchor_name_->setText(a.name);
    anchor_uuid_->setText(a.uuid);
}

}  // namespace mrc::studio
