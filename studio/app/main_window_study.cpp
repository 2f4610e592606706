// MainWindow's Study menu: the study window, told which project is open (its reconstructions are
// a study's conditions, the project one of its rooms).
#include "app/main_window.h"

#include "study/study_window.h"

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

}  // namespace mrc::studio
