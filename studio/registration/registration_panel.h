// The Registration panel: pick source and target, a preset and the methods, edit any parameter
// (with its unit, default and what it does), run in the background with per-stage progress and
// cancel, and keep the runs in a results list to compare. The selected run's verdict and metrics
// are shown prominently, with its convergence and residual charts and how to display it.
#pragma once

#include "registration/registration_run.h"
#include "scene/studio_asset.h"

#include <QWidget>

#include <memory>
#include <optional>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSlider;
class QTableWidget;
class QToolButton;

namespace mrc::studio {

class ConvergencePlot;
class ParameterEditor;
class RegistrationRunner;
class ResidualHistogram;

// How the selected run is shown in the viewport.
struct ResultDisplay {
    enum class Pose { Before, Coarse, Final, AsPlaced } pose = Pose::Final;  // AsPlaced: moved since (undo, nudges)
    bool animate = false;          // move between the coarse and the final pose, back and forth
    bool overlay_colours = true;   // source orange, target blue
    bool residual_map = false;     // source coloured by its distance to the target
    double residual_range_m = 0.05;
    bool residual_to_plane = false;  // distance to the target's local plane instead of its nearest point
    bool correspondences = false;  // the coarse stage's pairs: inliers green, outliers red
    int correspondence_percent = 100;  // thinning: this share of the pairs is drawn
    bool slider = false;           // desktop 3D Slider: the target seen through a hemisphere in the source
    bool slider_inverted = false;  // λ = 1: the source inside the hemisphere, the target around it
    bool operator==(const ResultDisplay&) const = default;
};

class RegistrationPanel : public QWidget {
    Q_OBJECT
public:
    explicit RegistrationPanel(QWidget* parent = nullptr);
    ~RegistrationPanel() override;

    // The window's assets; call again when they change (the pickers list them).
    void setAssets(const std::vector<StudioAsset>* assets);
    int sourceIndex() const;  // -1 when none
    int targetIndex() const;
    void setSource(int asset_index);
    void setTarget(int asset_index);
    void setPreset(const QString& name);
    ParameterEditor* parameters() const { return parameters_; }
    QComboBox* coarseChooser() const { return coarse_; }
    QComboBox* fineChooser() const { return fine_; }
    QCheckBox* useFilterPanel() const { return use_filters_; }

    // The parameters the panel would run with now (preset, methods, edits, the source's filters).
    registration::PipelineParams currentParams() const;
    void run();                 // as the Run button; needs a source and a target
    void refineFromCurrentPose();  // the fine stage only, from the source's placement now
    void cancel();
    bool running() const;

    const std::vector<std::shared_ptr<RegistrationRun>>& runs() const { return runs_; }
    void addRun(std::shared_ptr<RegistrationRun> run);  // e.g. read back from a project
    void setRuns(const std::vector<std::shared_ptr<RegistrationRun>>& runs);  // replaces the list (none selected)
    int selectedRun() const;    // index into runs(), -1 when none
    void selectRun(int index);
    const ResultDisplay& display() const { return display_; }
    void setDisplay(const ResultDisplay& display);  // as the user would set the controls
    // The pose the source is shown at now, after it moved outside the panel (an undo): the combo
    // follows without moving anything.
    void showPoseAs(ResultDisplay::Pose pose);
    QString verdictText() const;
    QTableWidget* resultsTable() const { return results_; }
    const ResidualHistogram* residualHistogram() const { return histogram_; }
    const ConvergencePlot* convergencePlot() const { return convergence_; }

    // The anchor the export writes (from the panel's fields).
    struct Anchor {
        QString kind = "scan_frame", name = "scan", uuid, up_axis = "+y";
    };
    Anchor anchor() const;
    void setAnchor(const Anchor& anchor);

signals:
    void runFinished(int index);  // a new entry in runs()
    void assetsChosen(int source, int target);
    void runSelected(int index);
    void displayChanged(const mrc::studio::ResultDisplay& display);
    void exportRequested(int index);
    void reportRequested(int index);
    void pointPairsRequested();
    void message(const QString& text);  // for the log

protected:
    void changeEvent(QEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    void retranslate();
    void refreshPickers();
    void loadPreset();
    std::optional<RegistrationRun> prepareRun();  // the chosen assets and parameters; nullopt with a message
    void start(RegistrationRun run);
    void showRun(int index);
    void pinRunLengths(int index);
    // The scroll area sizes the panel by its size hint, which for word-wrapped labels is one line
    // each: the verdict showed its headline alone. Its height for its width is made its minimum.
    void fitHeight();  // the run's lengths into the parameter editor, pinned
    void emitDisplay();
    // The selected run's per-point residuals in the display's mode (after a mode change, or for a
    // run read from a project, which keeps only their summary).
    void ensureResiduals(RegistrationRun& run);

    const std::vector<StudioAsset>* assets_ = nullptr;
    RegistrationRunner* runner_ = nullptr;
    std::vector<std::shared_ptr<RegistrationRun>> runs_;
    ResultDisplay display_;

    QLabel* source_label_ = nullptr;
    QComboBox* source_ = nullptr;
    QLabel* target_label_ = nullptr;
    QComboBox* target_ = nullptr;
    QLabel* preset_label_ = nullptr;
    QComboBox* preset_ = nullptr;
    QLabel* coarse_label_ = nullptr;
    QComboBox* coarse_ = nullptr;
    QLabel* fine_label_ = nullptr;
    QComboBox* fine_ = nullptr;
    QCheckBox* use_filters_ = nullptr;
    QToolButton* parameters_toggle_ = nullptr;
    ParameterEditor* parameters_ = nullptr;
    QWidget* parameters_area_ = nullptr;
    QPushButton* run_ = nullptr;
    QPushButton* refine_ = nullptr;
    QPushButton* cancel_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QLabel* stage_ = nullptr;
    QTableWidget* results_ = nullptr;
    QLabel* verdict_ = nullptr;
    QLabel* metrics_ = nullptr;
    ConvergencePlot* convergence_ = nullptr;
    ResidualHistogram* histogram_ = nullptr;
    QGroupBox* display_box_ = nullptr;
    QComboBox* pose_ = nullptr;
    QCheckBox* animate_ = nullptr;
    QCheckBox* overlay_ = nullptr;
    QCheckBox* residual_map_ = nullptr;
    QDoubleSpinBox* residual_range_ = nullptr;
    QComboBox* residual_mode_ = nullptr;
    QCheckBox* correspondences_ = nullptr;
    QSlider* thinning_ = nullptr;
    QCheckBox* slider_ = nullptr;
    QCheckBox* slider_inverted_ = nullptr;
    QGroupBox* export_box_ = nullptr;
    QComboBox* anchor_kind_ = nullptr;
    QLineEdit* anchor_name_ = nullptr;
    QLineEdit* anchor_uuid_ = nullptr;
    QPushButton* export_ = nullptr;
    QLabel* scale_ = nullptr;
    QPushButton* pin_scale_ = nullptr;
    std::vector<std::string> kept_lengths_;  // parameter names "Keep these lengths" pinned
    QPushButton* report_ = nullptr;
    QPushButton* point_pairs_ = nullptr;
    QLabel* anchor_kind_label_ = nullptr;
    QLabel* anchor_name_label_ = nullptr;
    QLabel* anchor_uuid_label_ = nullptr;
    QLabel* pose_label_ = nullptr;
};

}  // namespace mrc::studio
