// MainWindow's projects: the state written to and read from .mrcproj, autosave and recovery.
#include "scene/asset_facts.h"
#include "app/main_window.h"

#include "alignment/alignment_panel.h"

#include "app/asset_loader.h"
#include "registration/registration_panel.h"
#include "scene/scene_tree.h"
#include "viewport/asset_props.h"
#include "viewport/headset_mirror.h"
#include "viewport/vtk_viewport.h"

#include "mrc/inspect/asset_info.h"
#include "mrc/util/error.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QPlainTextEdit>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTimer>
#include <QUndoStack>

#include <vtkCamera.h>
#include <vtkProp.h>
#include <vtkRenderer.h>

namespace mrc::studio {

ProjectState MainWindow::projectState() const {
    ProjectState state;
    for (const StudioAsset& a : assets_)
        state.assets.push_back({QFileInfo(a.path).absoluteFilePath(), a.import_options, a.appearance, a.placement,
                                a.import_frame.transform, a.filters, a.prop && a.prop->GetVisibility() != 0});
    state.runs = registration_panel_->runs();
    vtkCamera* camera = viewport_->renderer()->GetActiveCamera();
    ProjectState::Camera c;
    camera->GetPosition(c.position.data());
    camera->GetFocalPoint(c.focal_point.data());
    camera->GetViewUp(c.view_up.data());
    c.view_angle_deg = camera->GetViewAngle();
    state.camera = c;
    state.side_by_side = side_by_side_;
    state.anchor = registration_panel_->anchor();
    state.selected_run = registration_panel_->selectedRun();
    state.point_pairs = alignment_panel_->pairs();
    return state;
}

bool MainWindow::saveProject(const QString& path) {
    try {
        writeProject(path, projectState());
    } catch (const Error& e) {
        reportError(QString::fromStdString(e.what()));
        return false;
    }
    project_path_ = path;
    modified_ = false;
    updateTitle();
    rememberRecent(path);
    log_->appendPlainText(tr("Saved the project %1").arg(path));
    statusBar()->showMessage(tr("Saved %1").arg(QFileInfo(path).fileName()), 5000);
    return true;
}

bool MainWindow::openProject(const QString& path) {
    ProjectState state;
    try {
        state = readProject(path);
    } catch (const Error& e) {
        reportError(QString::fromStdString(e.what()));
        return false;
    }
    if (!assets_.empty()) {
        log_->appendPlainText(tr("Error: a project opens into an empty window"));
        return false;
    }
    int missing = 0;
    std::vector<Transform> converted;  // per saved asset: its saved coordinates from today's (identity when they agree)
    for (ProjectState::Asset& a : state.assets) {
        try {
            io::LoadOptions options;
            options.options = a.import_options;
            io::LoadResult result = io::loadIntoWorld(a.path.toStdString(), options);
            const QString description = AssetFacts::text(inspect::describe(a.path.toStdString(), result));
            // A file that comes into the world differently than when saved (a project from before
            // the world frame, another up guess): the saved coordinates are C · today's.
            converted.push_back(a.import_transform * result.import_transform.inverse());
            a.placement = a.placement * converted.back();
            placements_[a.path] = a.placement;
            addLoaded(a.path, result, description);
        } catch (const Error& e) {
            // The project still opens; the runs that need this asset are dropped below.
            log_->appendPlainText(tr("Error: %1").arg(QString::fromStdString(e.what())));
            ++missing;
            continue;
        }
        StudioAsset& asset = assets_.back();
        asset.import_options = a.import_options;
        asset.appearance = a.appearance;
        asset.filters = a.filters;
        applyAppearance(asset.prop, *asset.data, asset.appearance);
        asset.prop->SetVisibility(a.visible ? 1 : 0);
        scene_tree_->setAssetVisible(static_cast<int>(assets_.size() - 1), a.visible);
    }
    if (missing == 0) {
        bool any_converted = false;
        for (const Transform& c : converted) any_converted = any_converted || !c.isApprox(Transform{}, 1e-9);
        for (const auto& run : state.runs) {
            if (any_converted && run->source_index >= 0 && run->target_index >= 0 &&
                run->source_index < static_cast<int>(converted.size()) && run->target_index < static_cast<int>(converted.size())) {
                // A run maps saved source coordinates to saved target ones: T' = C_t⁻¹ T C_s.
                const Transform& cs = converted[static_cast<std::size_t>(run->source_index)];
                const Transform cti = converted[static_cast<std::size_t>(run->target_index)].inverse();
                run->result.transform = cti * run->result.transform * cs;
                run->result.coarse_transform = cti * run->result.coarse_transform * cs;
                run->initial = cti * run->initial * cs;
                run->placement_before = run->placement_before * cs;
            }
            registration_panel_->addRun(run);
        }
        if (any_converted)
            log_->appendPlainText(tr("Some files of this project now read into the world frame differently (units or up axis); "
                                     "their placements and registrations were converted to match."));
    } else {
        log_->appendPlainText(tr("%n asset(s) of the project could not be opened; its registrations are left out.", nullptr, missing));
    }
    registration_panel_->setAnchor(state.anchor);
    if (missing == 0) alignment_panel_->setPairs(state.point_pairs);
    if (state.side_by_side) setSideBySide(true);
    if (state.camera) {
        vtkCamera* camera = viewport_->renderer()->GetActiveCamera();
        camera->SetPosition(state.camera->position.data());
        camera->SetFocalPoint(state.camera->focal_point.data());
        camera->SetViewUp(state.camera->view_up.data());
        camera->SetViewAngle(state.camera->view_angle_deg);
        viewport_->renderer()->ResetCameraClippingRange();
    }
    if (const int selected = scene_tree_->selectedAsset(); selected >= 0) selectAsset(selected);  // the Filters panel shows the saved settings
    if (missing == 0 && state.selected_run >= 0) registration_panel_->selectRun(state.selected_run);
    // Showing the selected run may move its source: the saved placement is the truth.
    for (std::size_t i = 0; missing == 0 && i < state.assets.size(); ++i) setAssetPlacement(static_cast<int>(i), state.assets[i].placement);
    undo_stack_->clear();
    project_path_ = path;
    if (!QFileInfo(path).fileName().startsWith("autosave-")) rememberRecent(path);
    modified_ = false;
    autosave_pending_ = false;
    updateTitle();
    updateViewports();
    log_->appendPlainText(tr("Opened the project %1").arg(path));
    return missing == 0;
}

QString MainWindow::defaultAutosaveDirectory() {
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/autosave";
}

void MainWindow::setAutosave(int interval_ms, const QString& directory) {
    autosave_directory_ = directory;
    if (!autosave_timer_) {
        autosave_timer_ = new QTimer(this);
        connect(autosave_timer_, &QTimer::timeout, this, [this] {
            if (autosave_pending_) autosaveNow();
        });
    }
    autosave_timer_->start(interval_ms);
}

QString MainWindow::autosavePath() const {
    if (autosave_directory_.isEmpty()) return {};
    return autosave_directory_ + QStringLiteral("/autosave-%1.mrcproj").arg(QCoreApplication::applicationPid());
}

bool MainWindow::autosaveNow() {
    if (autosave_directory_.isEmpty() || assets_.empty()) return false;
    QDir().mkpath(autosave_directory_);
    try {
        writeProject(autosavePath(), projectState());  // atomic: a crash mid-write leaves the last one whole
    } catch (const Error& e) {
        log_->appendPlainText(tr("Autosave failed: %1").arg(QString::fromStdString(e.what())));
        return false;
    }
    autosave_pending_ = false;
    return true;
}

QStringList MainWindow::recoverableSessions(const QString& directory) {
    QStringList found;
    const QStringList files = QDir(directory).entryList({"autosave-*.mrcproj"}, QDir::Files, QDir::Time);
    for (const QString& name : files) {
        const QString pid = name.mid(9, name.size() - 9 - 8);  // autosave-<pid>.mrcproj
        if (pid.toLongLong() == QCoreApplication::applicationPid()) continue;
        // A session whose process still runs is not lost (Linux: its /proc entry).
        if (QFileInfo::exists("/proc/" + pid) && QFileInfo::exists("/proc/self")) continue;
        found << QDir(directory).absoluteFilePath(name);
    }
    return found;
}

void MainWindow::markRecovered(const QString& autosave) {
    project_path_.clear();
    markModified();
    log_->appendPlainText(tr("Recovered the session autosaved in %1; save it as a project to keep it.").arg(autosave));
}

MainWindow::~MainWindow() {
    // The undo stack is a child, cleared after the members are gone: it must not call back into them.
    disconnect(undo_stack_, nullptr, this, nullptr);
    if (!autosave_directory_.isEmpty()) QFile::remove(autosavePath());  // a clean end: nothing to recover
}

}  // namespace mrc::studio
