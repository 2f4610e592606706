// MainWindow's Study menu: the study window, told which project is open (its reconstructions are
// a study's conditions, the project one of its rooms), and the objective evaluation.
#include "app/main_window.h"

#include "evaluation/evaluation_dialog.h"
#include "study/study_window.h"

#include <QFileInfo>
#include <QLineEdit>

#include <nlohmann/json.hpp>

namespace mrc::studio {

StudyWindow* MainWindow::showStudyWindow(const QString& study_path) {
    if (!study_window_) study_window_ = new StudyWindow(headset_launcher_, this);
    QStringList reconstructions;
    const int scan = headsetScanAsset();
    for (std::size_t i = 0; i < assets_.size(); ++i)
        if (static_cast<int>(i) != scan) reconstructions << assets_[i].path;
    study_window_->setCurrentProject(project_path_, reconstructions);
    if (!study_path.isEmpty()) study_window_->openStudy(study_path);
    study_window_->show();
    study_window_->raise();
    study_window_->activateWindow();
    return study_window_;
}

EvaluationDialog* MainWindow::showEvaluationDialog() {
    if (!evaluation_dialog_) evaluation_dialog_ = new EvaluationDialog(this);
    // The reconstructions where they are placed now (a registration moved them), relative to the scan
    // (the viewpoints' frame, as the headset's STAGE), read as the studio read them.
    const int scan = headsetScanAsset();
    const Eigen::Matrix4d scan_from_world =
        scan >= 0 ? assets_[static_cast<std::size_t>(scan)].placement.inverse().matrix() : Eigen::Matrix4d::Identity();
    std::vector<EvaluationDialog::Reconstruction> reconstructions;
    for (const StudioAsset& asset : assets_) {
        if (!asset.isReconstruction()) continue;
        const Eigen::Matrix4d m = scan_from_world * asset.placement.matrix();
        nlohmann::json rows = nlohmann::json::array();
        for (int r = 0; r < 4; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
        QStringList options;
        for (const auto& [name, value] : asset.import_options.all()) {
            const std::string text = std::visit(
                [](const auto& v) -> std::string {
                    using V = std::decay_t<decltype(v)>;
                    if constexpr (std::is_same_v<V, std::string>) return v;
                    else if constexpr (std::is_same_v<V, bool>) return v ? "true" : "false";
                    else return nlohmann::json(v).dump();
                },
                value);
            options << QString::fromStdString(name + "=" + text);
        }
        reconstructions.push_back({QFileInfo(asset.path).completeBaseName(), asset.path,
                                   QString::fromStdString(nlohmann::json({{"matrix_row_major", rows}}).dump()), options});
    }
    evaluation_dialog_->setReconstructions(reconstructions, 0);
    // The viewpoints this project's headset sessions captured, when there are some.
    const QString viewpoints = viewpointsFile();
    if (evaluation_dialog_->headsetViewpointsEdit()->text().isEmpty() && QFileInfo::exists(viewpoints))
        evaluation_dialog_->headsetViewpointsEdit()->setText(viewpoints);
    evaluation_dialog_->show();
    evaluation_dialog_->raise();
    evaluation_dialog_->activateWindow();
    return evaluation_dialog_;
}

}  // namespace mrc::studio
