#include "filters/filter_panel.h"

#include "filters/rho_histogram.h"
#include "widgets/units.h"
#include "widgets/wheel_guard.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>

#include <cmath>

#include <QApplication>
#include <QMetaObject>
#include <QPointer>
#include <QThreadPool>

namespace mrc::studio {
namespace {
constexpr int kSliderSteps = 700;  // log10 τ from -7 to 0 in steps of 0.01
}

double FilterPanel::tauFromSlider(int value) { return std::pow(10.0, -7.0 + 7.0 * value / kSliderSteps); }
int FilterPanel::sliderFromTau(double tau) {
    return static_cast<int>(std::lround((std::log10(std::clamp(tau, 1e-7, 1.0)) + 7.0) / 7.0 * kSliderSteps));
}

FilterPanel::FilterPanel(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    title_ = new QLabel(this);
    layout->addWidget(title_);
    preview_ = new QCheckBox(this);
    layout->addWidget(preview_);
    registration_note_ = new QLabel(this);
    registration_note_->setWordWrap(true);
    registration_note_->setStyleSheet("color: palette(mid);");
    layout->addWidget(registration_note_);
    auto* form = new QFormLayout;
    form->setRowWrapPolicy(QFormLayout::WrapLongRows);  // a narrow dock puts a long label above its field
    crop_ = new QCheckBox(this);
    crop_radius_ = new QDoubleSpinBox(this);
    crop_radius_->setRange(0.1, 1000.0);
    crop_radius_->setValue(BaseFilterSettings{}.crop_radius_m);
    form->addRow(crop_, crop_radius_);
    centre_label_ = new QLabel(this);
    auto* centre_row = new QHBoxLayout;
    for (QDoubleSpinBox*& spin : centre_) {
        spin = new QDoubleSpinBox(this);
        spin->setRange(-1e4, 1e4);  // 10 km: any room or site
        spin->setDecimals(2);
        spin->setSingleStep(0.1);
        centre_row->addWidget(spin);
    }
    form->addRow(centre_label_, centre_row);
    box_ = new QCheckBox(this);
    auto* box_row = new QHBoxLayout;
    box_extent_ = new QLabel(this);
    fit_box_ = new QPushButton(this);
    box_row->addWidget(box_extent_, 1);
    box_row->addWidget(fit_box_);
    form->addRow(box_, box_row);
    density_ = new QCheckBox(this);
    auto* density_row = new QHBoxLayout;
    density_cell_ = new QDoubleSpinBox(this);
    density_cell_->setRange(0.01, 10.0);
    density_cell_->setSingleStep(0.05);
    density_cell_->setValue(BaseFilterSettings{}.density_cell_m);
    density_min_ = new QSpinBox(this);
    density_min_->setRange(1, 1000);
    density_min_->setValue(BaseFilterSettings{}.density_min_points);
    density_row->addWidget(density_cell_);
    density_row->addWidget(density_min_);
    form->addRow(density_, density_row);
    opacity_label_ = new QLabel(this);
    min_opacity_ = new QDoubleSpinBox(this);
    min_opacity_->setRange(0.0, 1.0);
    min_opacity_->setSingleStep(0.05);
    form->addRow(opacity_label_, min_opacity_);
    layout->addLayout(form);

    auto* tau_row = new QHBoxLayout;
    tau_label_ = new QLabel(this);
    tau_slider_ = new QSlider(Qt::Horizontal, this);
    tau_slider_->setRange(0, kSliderSteps);
    tau_slider_->setValue(kSliderSteps);
    auto_tau_ = new QPushButton(this);
    tau_row->addWidget(tau_slider_, 1);
    tau_row->addWidget(auto_tau_);
    layout->addWidget(tau_label_);
    layout->addLayout(tau_row);
    histogram_ = new RhoHistogram(this);
    layout->addWidget(histogram_);
    kept_ = new QLabel(this);
    layout->addWidget(kept_);
    auto* effect_row = new QHBoxLayout;
    removed_label_ = new QLabel(this);
    removed_effect_ = new QComboBox(this);
    removed_effect_->addItems({QString(), QString(), QString()});
    removed_effect_->setCurrentIndex(1);  // dim: the reconstruction still reads as itself on opening
    effect_row->addWidget(removed_label_);
    effect_row->addWidget(removed_effect_, 1);
    layout->addLayout(effect_row);
    colour_by_rho_ = new QCheckBox(this);
    layout->addWidget(colour_by_rho_);
    layout->addStretch(1);

    for (QCheckBox* box : {crop_, density_, box_}) connect(box, &QCheckBox::toggled, this, &FilterPanel::baseChanged);
    for (QDoubleSpinBox* spin : {crop_radius_, density_cell_, min_opacity_, centre_[0], centre_[1], centre_[2]})
        connect(spin, &QDoubleSpinBox::valueChanged, this, &FilterPanel::baseChanged);
    connect(fit_box_, &QPushButton::clicked, this, [this] {
        fitBoxToCloud();
        baseChanged();
    });
    connect(density_min_, &QSpinBox::valueChanged, this, &FilterPanel::baseChanged);
    connect(tau_slider_, &QSlider::valueChanged, this, [this](int value) {
        tau_ = tauFromSlider(value);
        refilter();
    });
    connect(auto_tau_, &QPushButton::clicked, this, [this] { setTau(std::nullopt); });
    connect(removed_effect_, &QComboBox::currentIndexChanged, this, &FilterPanel::refilter);
    connect(colour_by_rho_, &QCheckBox::toggled, this, &FilterPanel::refilter);
    connect(preview_, &QCheckBox::toggled, this, &FilterPanel::refilter);
    // Reaching for a filter means wanting to see it: the user's own changes turn the preview on.
    for (QCheckBox* box : {crop_, density_, box_, colour_by_rho_})
        connect(box, &QCheckBox::clicked, this, [this] { setPreview(true); });
    connect(tau_slider_, &QSlider::sliderMoved, this, [this] { setPreview(true); });
    connect(auto_tau_, &QPushButton::clicked, this, [this] { setPreview(true); });
    connect(removed_effect_, &QComboBox::activated, this, [this] { setPreview(true); });
    retranslate();
    setEnabled(false);
    guardWheel(this);
}

void FilterPanel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QWidget::changeEvent(event);
}

void FilterPanel::retranslate() {
    title_->setText(tr("Source filters of the selected reconstruction"));
    preview_->setText(tr("Show the filters in the view"));
    preview_->setToolTip(tr("Off: the reconstruction as captured. On: what the filters below remove is hidden, dimmed or shown in red."));
    registration_note_->setText(tr("Registration filters its source with the preset's defaults (the paper's: τ = median ρ, "
                                   "10 m crop, density 0.2 m × 3) unless the Registration panel is set to use these."));
    crop_->setText(tr("Radius crop"));
    crop_radius_->setSuffix(unitSuffix("m"));
    density_cell_->setSuffix(unitSuffix("m"));
    centre_label_->setText(tr("Crop centre (m)"));
    box_->setText(tr("Box region"));
    fit_box_->setText(tr("Fit to splats"));
    fit_box_->setToolTip(tr("Place the box around the splats, a tenth inside each side"));
    density_->setText(tr("Density (cell, min. splats)"));
    opacity_label_->setText(tr("Minimum opacity"));
    auto_tau_->setText(tr("Auto (median)"));
    removed_label_->setText(tr("Removed splats:"));
    removed_effect_->setItemText(0, tr("Hide"));
    removed_effect_->setItemText(1, tr("Dim"));
    removed_effect_->setItemText(2, tr("Show in red"));
    colour_by_rho_->setText(tr("Colour by anisotropy ρ"));
    refilter();
}

void FilterPanel::setCloud(std::shared_ptr<const GaussianCloud> cloud, const std::optional<FilterSettings>& settings) {
    cloud_ = std::move(cloud);
    filters_ = nullptr;  // made by baseChanged below, with the asset's settings
    pending_generation_ = 0;
    ++generation_;
    log_rho_.clear();
    setEnabled(cloud_ != nullptr);
    const FilterSettings s = settings.value_or(FilterSettings{});
    {
        // Showing the asset's settings is not the user changing them: one refilter at the end.
        const QSignalBlocker b0(crop_), b1(crop_radius_), b2(centre_[0]), b3(centre_[1]), b4(centre_[2]), b5(box_), b6(density_),
            b7(density_cell_), b8(density_min_), b9(min_opacity_), b10(removed_effect_), b11(colour_by_rho_);
        crop_->setChecked(s.base.crop);
        crop_radius_->setValue(s.base.crop_radius_m);
        for (int k = 0; k < 3; ++k) centre_[k]->setValue(s.base.crop_centre_m[k]);
        box_->setChecked(s.base.box);
        density_->setChecked(s.base.density);
        density_cell_->setValue(s.base.density_cell_m);
        density_min_->setValue(s.base.density_min_points);
        min_opacity_->setValue(s.base.min_opacity);
        removed_effect_->setCurrentIndex(std::clamp(s.removed_effect, 0, 2));
        colour_by_rho_->setChecked(s.colour_by_rho);
        const QSignalBlocker b12(preview_);
        preview_->setChecked(s.preview);
    }
    base_.box_m = s.base.box_m;
    tau_ = s.tau;
    if (!settings) fitBoxToCloud();  // a box that fits this reconstruction, applied when the user enables it
    baseChanged();
}

FilterSettings FilterPanel::settings() const {
    FilterSettings s;
    s.base = base_;
    s.tau = tau_;
    s.removed_effect = removed_effect_->currentIndex();
    s.colour_by_rho = colour_by_rho_->isChecked();
    s.preview = preview_->isChecked();
    return s;
}

void FilterPanel::fitBoxToCloud() {
    if (!cloud_) return;
    // The splats' own box, shrunk by a tenth each side: a first region that visibly cuts.
    Eigen::AlignedBox3d bounds;
    const GaussianCloud& cloud = *cloud_;
    for (std::size_t i = 0; i < cloud.size(); ++i) bounds.extend(cloud.mean(i).cast<double>());
    if (bounds.isEmpty()) return;
    const Eigen::Vector3d margin = 0.1 * bounds.sizes();
    base_.box_m = Eigen::AlignedBox3d(bounds.min() + margin, bounds.max() - margin);
}

void FilterPanel::setCropSphere(const Eigen::Vector3d& centre_m, double radius_m) {
    {
        const QSignalBlocker b0(centre_[0]), b1(centre_[1]), b2(centre_[2]), b3(crop_radius_);
        for (int k = 0; k < 3; ++k) centre_[k]->setValue(centre_m[k]);
        crop_radius_->setValue(radius_m);
    }
    baseChanged();
}

void FilterPanel::setBox(const Eigen::AlignedBox3d& box_m) {
    base_.box_m = box_m;
    baseChanged();
}

void FilterPanel::setCropEnabled(bool on) { crop_->setChecked(on); }
void FilterPanel::setPreview(bool on) { preview_->setChecked(on); }
bool FilterPanel::preview() const { return preview_->isChecked(); }
void FilterPanel::setBoxEnabled(bool on) { box_->setChecked(on); }

void FilterPanel::showBox() {
    const Eigen::Vector3d size = base_.box_m.isEmpty() ? Eigen::Vector3d::Zero().eval() : base_.box_m.sizes().eval();
    box_extent_->setText(tr("%L1 × %L2 × %L3 m").arg(size.x(), 0, 'f', 2).arg(size.y(), 0, 'f', 2).arg(size.z(), 0, 'f', 2));
}

void FilterPanel::setTau(std::optional<double> tau) {
    tau_ = tau;
    if (filters_) {
        const QSignalBlocker block(tau_slider_);
        tau_slider_->setValue(sliderFromTau(tau ? *tau : std::max<double>(filters_->index().medianRho(), 1e-7)));
    }
    refilter();
}

void FilterPanel::baseChanged() {
    BaseFilterSettings& s = base_;
    s.crop = crop_->isChecked();
    s.crop_radius_m = crop_radius_->value();
    for (int k = 0; k < 3; ++k) s.crop_centre_m[k] = centre_[k]->value();
    s.box = box_->isChecked();
    showBox();
    if (!cloud_) return;
    s.density = density_->isChecked();
    s.density_cell_m = density_cell_->value();
    s.density_min_points = density_min_->value();
    s.min_opacity = min_opacity_->value();
    emit regionsChanged(s);
    // Below a few hundred thousand splats the base filters take a few milliseconds: at once. Larger
    // clouds (64 ms for a million here, more for more) are refiltered on a worker; a newer request
    // supersedes an older one that is still running.
    constexpr std::size_t kWorkerFrom = 300000;
    const std::uint64_t generation = ++generation_;
    if (cloud_->size() < kWorkerFrom) {
        baseReady(std::make_shared<LiveSourceFilters>(cloud_, s));
        return;
    }
    pending_generation_ = generation;
    kept_->setText(tr("Filtering %L1 splats...").arg(cloud_->size()));
    const QPointer<FilterPanel> self(this);
    QThreadPool::globalInstance()->start([self, cloud = cloud_, s, generation] {
        auto filters = std::make_shared<LiveSourceFilters>(cloud, s);
        QMetaObject::invokeMethod(
            qApp,
            [self, filters, generation] {
                if (!self || generation != self->generation_) return;  // superseded, or another cloud by now
                self->pending_generation_ = 0;
                self->baseReady(filters);
            },
            Qt::QueuedConnection);
    });
}

void FilterPanel::baseReady(std::shared_ptr<LiveSourceFilters> filters) {
    filters_ = std::move(filters);
    histogram_->setValues(filters_->index().sortedRho());
    if (!tau_) setTau(std::nullopt);
    else setTau(tau_);  // the slider to τ, and refilter
}

void FilterPanel::refilter() {
    if (!filters_) {
        kept_->setText(tr("Open a reconstruction to filter it."));
        tau_label_->setText(tr("Anisotropy threshold τ"));
        return;
    }
    result_ = filters_->apply(tau_ ? std::optional<float>(static_cast<float>(*tau_)) : std::nullopt, removed_);
    histogram_->setTau(result_.tau_used);
    tau_label_->setText(tau_ ? tr("Anisotropy threshold τ = %1").arg(result_.tau_used, 0, 'g', 3)
                             : tr("Anisotropy threshold τ = %1 (median)").arg(result_.tau_used, 0, 'g', 3));
    const double share = result_.total ? 100.0 * static_cast<double>(result_.kept) / static_cast<double>(result_.total) : 0.0;
    kept_->setText(tr("Kept %L1 of %L2 splats (%3 %), filtered in %4 ms")
                       .arg(result_.kept)
                       .arg(result_.total)
                       .arg(share, 0, 'f', 1)
                       .arg(result_.milliseconds, 0, 'f', 1));
    render::SplatStyle style;
    if (!preview_->isChecked()) {  // as captured: the counts above still say what the filters would keep
        emit styleChanged(style);
        emit settingsChanged(settings());
        return;
    }
    style.mask = removed_;
    style.mask_effect = removed_effect_->currentIndex() == 0   ? render::MaskEffect::Hide
                        : removed_effect_->currentIndex() == 1 ? render::MaskEffect::Dim
                                                               : render::MaskEffect::Highlight;
    if (colour_by_rho_->isChecked()) {
        const GaussianCloud& cloud = filters_->cloud();
        if (log_rho_.size() != cloud.size()) {
            log_rho_.resize(cloud.size());
            for (std::size_t i = 0; i < cloud.size(); ++i) log_rho_[i] = std::log10(std::max(cloud.anisotropy(i), 1e-7f));
        }
        style.mode = render::ColourMode::Scalar;
        style.scalar = log_rho_;
        style.scalar_min = -4.0f;
        style.scalar_max = 0.0f;
    }
    emit styleChanged(style);
    emit settingsChanged(settings());
}

}  // namespace mrc::studio
