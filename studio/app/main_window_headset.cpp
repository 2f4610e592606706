// MainWindow's "Open in headset": the state goes to mrcompare-xr as a project file (the saved one
// when nothing changed since, otherwise a temporary copy), then HeadsetLauncher runs it.
#include "app/main_window.h"

#include "app/headset_launcher.h"
#include "project/project_file.h"
#include "registration/registration_panel.h"
#include "viewport/headset_mirror.h"
#include "viewport/vtk_viewport.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonObject>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QStandardPaths>
#include <QStatusBar>

namespace mrc::studio {

int MainWindow::headsetScanAsset() const {
    // The target of the selected run, else of the last: the scan mrcompare-xr takes as STAGE.
    const auto& runs = registration_panel_->runs();
    const int selected = registration_panel_->selectedRun() >= 0 ? registration_panel_->selectedRun() : static_cast<int>(runs.size()) - 1;
    if (selected < 0 || selected >= static_cast<int>(runs.size())) return -1;
    const int target = runs[static_cast<std::size_t>(selected)]->target_index;
    return target >= 0 && target < static_cast<int>(assets_.size()) ? target : -1;
}

void MainWindow::mirrorHeadset(const QJsonObject& event) {
    // A study session shows a study room's project, not this window's: its STAGE is not this scan.
    if (event.value("kind").toString() != "pose" || headset_launcher_->isStudySession()) return;
    // Lines still in the socket after the process ended must not bring back the mirror it hid.
    if (!headset_launcher_->isActive()) return;
    if (!headset_mirror_) headset_mirror_ = std::make_unique<HeadsetMirror>(viewport_->renderer());
    // STAGE is the scan's frame: where the scan is in the studio.
    const int scan = headsetScanAsset();
    const Eigen::Matrix4d stage_to_world = scan >= 0 ? assets_[static_cast<std::size_t>(scan)].placement.matrix() : Eigen::Matrix4d::Identity();
    if (headset_mirror_->update(event, stage_to_world)) viewport_->update();
}

QString MainWindow::viewpointsFile() const {
    if (!project_path_.isEmpty()) {
        const QFileInfo project(project_path_);
        return project.dir().filePath(project.completeBaseName() + "-viewpoints.json");
    }
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).filePath("viewpoints.json");
}

void MainWindow::headsetViewpointEvent(const QJsonObject& event) {
    if (event.value("kind").toString() != "viewpoint") return;
    const QString name = event.value("name").toString(), state = event.value("state").toString();
    QString text;
    if (state == "started")
        text = tr("Headset: %1: the room alone for a moment - take the headset's screenshot now").arg(name);
    else if (state == "recorded" && event.value("steady").toBool())
        text = tr("Headset: %1 recorded in %2").arg(name, event.value("file").toString());
    else if (state == "recorded")
        text = tr("Headset: %1 recorded, but the head moved %L2 cm during it: take it again")
                   .arg(name)
                   .arg(100.0 * event.value("moved_m").toDouble(), 0, 'f', 1);
    if (text.isEmpty()) return;
    statusBar()->showMessage(text, 10000);
    log_->appendPlainText(text);
}

void MainWindow::openInHeadset() {
    if (headset_launcher_->isActive()) {
        statusBar()->showMessage(tr("Headset: ending the session..."));
        headset_launcher_->stop();
        return;
    }
    if (assets_.empty()) {
        statusBar()->showMessage(tr("Open a reconstruction and its scan, and register them, before opening the headset"), 8000);
        return;
    }
    if (HeadsetLauncher::program().isEmpty()) {
        QMessageBox::warning(this, tr("Open in headset"), tr("mrcompare-xr is not installed beside the studio (%1).")
                                                             .arg(QCoreApplication::applicationDirPath()));
        return;
    }
    // The saved project as it is, or the current state in a temporary one only this user can read.
    QString path = project_path_;
    if (path.isEmpty() || modified_) {
        const QString folder = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
        QDir().mkpath(folder);
        path = QDir(folder).filePath(QStringLiteral("headset-%1.mrcproj").arg(QCoreApplication::applicationPid()));
        try {
            writeProject(path, projectState());
            QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
            headset_temp_project_ = path;
        } catch (const std::exception& e) {
            QMessageBox::warning(this, tr("Open in headset"), QString::fromStdString(e.what()));
            return;
        }
    }
    bool simulator = false;
    if (!HeadsetLauncher::runtimeActive()) {
        const QString question =
            tr("No OpenXR runtime is active. Runtimes that work: Meta Quest Link on Windows (with its developer runtime "
               "features and passthrough over Link on), WiVRn or Monado on Linux, SteamVR (without passthrough).\n\n"
               "Open the session in MR-Compare's headset simulator instead?");
        const bool yes = headset_simulator_answer_ ? *headset_simulator_answer_
                                                   : QMessageBox::question(this, tr("Open in headset"), question) == QMessageBox::Yes;
        if (!yes) {
            statusBar()->showMessage(tr("Headset: no OpenXR runtime is active"), 8000);
            if (!headset_temp_project_.isEmpty()) QFile::remove(headset_temp_project_);
            headset_temp_project_.clear();
            return;
        }
        simulator = true;
    }
    const int scan = headsetScanAsset();
    headset_launcher_->start(path, simulator, scan >= 0 ? assets_[static_cast<std::size_t>(scan)].path : QString(), viewpointsFile());
}

}  // namespace mrc::studio
