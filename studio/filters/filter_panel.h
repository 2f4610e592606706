// The Filters panel for the selected reconstruction: radius crop, voxel-hash density, opacity and
// the anisotropy threshold τ on a logarithmic slider (1e-7 .. 1) with "Auto (median)". Each change
// refilters live and emits the splat style that hides, dims or highlights what was removed.
#pragma once

#include "filters/live_filters.h"
#include "mrc/render/splat_style.h"

#include <QWidget>

#include <memory>
#include <optional>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QSpinBox;

namespace mrc::studio {

class RhoHistogram;

class FilterPanel : public QWidget {
    Q_OBJECT
public:
    explicit FilterPanel(QWidget* parent = nullptr);

    // null: nothing to filter. Without settings the defaults, with a box fitted to the splats.
    void setCloud(std::shared_ptr<const GaussianCloud> cloud, const std::optional<FilterSettings>& settings = std::nullopt);
    FilterSettings settings() const;
    void setTau(std::optional<double> tau);                      // nullopt = auto (median)
    QSlider* tauSlider() const { return tau_slider_; }
    // From the viewport's widgets (model frame of the reconstruction); refilter as if typed.
    void setCropSphere(const Eigen::Vector3d& centre_m, double radius_m);
    void setBox(const Eigen::AlignedBox3d& box_m);
    void setCropEnabled(bool on);
    void setBoxEnabled(bool on);
    // Whether the view shows what the filters remove (off: the splats as captured).
    void setPreview(bool on);
    bool preview() const;
    const BaseFilterSettings& baseSettings() const { return base_; }
    // True while the base filters of a large cloud are recomputed on a worker (the τ slider keeps
    // working on the previous result meanwhile).
    bool filtering() const { return pending_generation_ != 0; }
    const LiveFilterResult& lastResult() const { return result_; }
    const std::vector<std::uint8_t>& removedMask() const { return removed_; }

signals:
    void styleChanged(const mrc::render::SplatStyle& style);
    // The crop sphere and box as they are now, for the viewport's widgets (model frame).
    void regionsChanged(const mrc::studio::BaseFilterSettings& settings);
    void settingsChanged(const mrc::studio::FilterSettings& settings);  // after every refilter

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();
    void baseChanged();
    void refilter();
    static double tauFromSlider(int value);
    static int sliderFromTau(double tau);

    void showBox();
    void fitBoxToCloud();

    void baseReady(std::shared_ptr<LiveSourceFilters> filters);

    std::shared_ptr<const GaussianCloud> cloud_;
    std::shared_ptr<LiveSourceFilters> filters_;
    std::uint64_t generation_ = 0, pending_generation_ = 0;  // of the newest base request, and of one running
    BaseFilterSettings base_;
    std::optional<double> tau_;  // nullopt = auto
    std::vector<std::uint8_t> removed_;
    std::vector<float> log_rho_;  // per splat, for "colour by ρ" (computed on first use)
    LiveFilterResult result_;

    QLabel* title_ = nullptr;
    QCheckBox* preview_ = nullptr;
    QLabel* registration_note_ = nullptr;
    QCheckBox* crop_ = nullptr;
    QDoubleSpinBox* crop_radius_ = nullptr;
    QLabel* centre_label_ = nullptr;
    QDoubleSpinBox* centre_[3] = {};
    QCheckBox* box_ = nullptr;
    QPushButton* fit_box_ = nullptr;
    QLabel* box_extent_ = nullptr;
    QCheckBox* density_ = nullptr;
    QDoubleSpinBox* density_cell_ = nullptr;
    QSpinBox* density_min_ = nullptr;
    QLabel* opacity_label_ = nullptr;
    QDoubleSpinBox* min_opacity_ = nullptr;
    QLabel* tau_label_ = nullptr;
    QSlider* tau_slider_ = nullptr;
    QPushButton* auto_tau_ = nullptr;
    QLabel* removed_label_ = nullptr;
    QComboBox* removed_effect_ = nullptr;
    QCheckBox* colour_by_rho_ = nullptr;
    RhoHistogram* histogram_ = nullptr;
    QLabel* kept_ = nullptr;
};

}  // namespace mrc::studio
