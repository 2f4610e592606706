// MainWindow's assets leaving and coming back: removal from the scene (context menu, Delete) as an
// undoable step that keeps the registration runs' asset indices right.
#include "app/main_window.h"

#include "filters/filter_panel.h"
#include "registration/registration_panel.h"
#include "registration/result_view.h"
#include "scene/scene_tree.h"
#include "viewport/region_widgets.h"
#include "viewport/splat_prop.h"
#include "viewport/vtk_viewport.h"
#include "widgets/function_command.h"

#include <QFileInfo>
#include <QPlainTextEdit>
#include <QUndoStack>

#include <vtkProp.h>
#include <vtkRenderer.h>

namespace mrc::studio {

void MainWindow::removeAsset(int index) {
    if (index < 0 || index >= static_cast<int>(assets_.size())) return;
    auto removed = std::make_shared<RemovedAsset>();
    removed->index = index;
    undo_stack_->push(new FunctionCommand(
        tr("Remove %1").arg(QFileInfo(assets_[static_cast<std::size_t>(index)].path).fileName()),
        [this, removed] { *removed = takeAsset(removed->index); }, [this, removed] { restoreAsset(*removed); }));
}

MainWindow::RemovedAsset MainWindow::takeAsset(int index) {
    RemovedAsset removed;
    removed.index = index;
    result_view_->show(nullptr, registration_panel_->display());  // its looks go back while the indices still hold
    StudioAsset& asset = assets_.at(static_cast<std::size_t>(index));
    removed.visible = asset.prop && asset.prop->GetVisibility() != 0;
    if (filtered_asset_ == index) {
        filtered_prop_ = nullptr;
        filtered_asset_ = -1;
        filter_panel_->setCloud(nullptr);
        region_widgets_->hide();
    } else if (filtered_asset_ > index) {
        --filtered_asset_;
    }
    for (vtkRenderer* renderer : {viewport_->renderer(), second_viewport_->renderer()})
        for (vtkProp* prop : {asset.prop.Get(), asset.second_prop.Get()})
            if (prop) renderer->RemoveViewProp(prop);
    // Runs that used it leave with it; the others' indices close the gap.
    std::vector<std::shared_ptr<RegistrationRun>> kept;
    const auto& runs = registration_panel_->runs();
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const auto& run = runs[i];
        if (run->source_index == index || run->target_index == index) {
            removed.runs.emplace_back(static_cast<int>(i), run);
            continue;
        }
        if (run->source_index > index) --run->source_index;
        if (run->target_index > index) --run->target_index;
        kept.push_back(run);
    }
    removed.asset = std::move(asset);
    assets_.erase(assets_.begin() + index);
    registration_panel_->setAssets(&assets_);
    registration_panel_->setRuns(kept);
    rebuildSceneTree(std::min(index, static_cast<int>(assets_.size()) - 1));
    log_->appendPlainText(tr("Removed %1 from the scene (Edit > Undo brings it back)").arg(removed.asset.path));
    markModified();
    updateViewports();
    return removed;
}

void MainWindow::restoreAsset(const RemovedAsset& removed) {
    std::vector<std::shared_ptr<RegistrationRun>> runs = registration_panel_->runs();
    for (const auto& run : runs) {
        if (run->source_index >= removed.index) ++run->source_index;
        if (run->target_index >= removed.index) ++run->target_index;
    }
    for (const auto& [position, run] : removed.runs)
        runs.insert(runs.begin() + std::min<std::ptrdiff_t>(position, static_cast<std::ptrdiff_t>(runs.size())), run);
    if (filtered_asset_ >= removed.index) ++filtered_asset_;
    assets_.insert(assets_.begin() + removed.index, removed.asset);
    StudioAsset& asset = assets_[static_cast<std::size_t>(removed.index)];
    asset.prop->SetVisibility(removed.visible ? 1 : 0);
    placeProps(asset);
    registration_panel_->setAssets(&assets_);
    registration_panel_->setRuns(runs);
    rebuildSceneTree(removed.index);
    log_->appendPlainText(tr("Put %1 back into the scene").arg(asset.path));
    markModified();
    updateViewports();
}

void MainWindow::rebuildSceneTree(int select) {
    {
        const QSignalBlocker block(scene_tree_);
        scene_tree_->clearAssets();
        for (std::size_t i = 0; i < assets_.size(); ++i) {
            scene_tree_->addAsset(static_cast<int>(i), assets_[i]);
            scene_tree_->setAssetVisible(static_cast<int>(i), assets_[i].prop && assets_[i].prop->GetVisibility() != 0);
        }
    }
    scene_tree_->selectAsset(select);
    selectAsset(scene_tree_->selectedAsset());
}

}  // namespace mrc::studio
