#include "app/main_window.h"

#include "app/engine_text.h"
#include "scene/asset_facts.h"
#include "app/headset_launcher.h"
#include "viewport/headset_mirror.h"

#include "app/language.h"
#include "widgets/function_command.h"

#include "app/asset_loader.h"

#include "alignment/alignment_panel.h"
#include "alignment/placement_command.h"
#include "filters/filter_panel.h"
#include "registration/registration_panel.h"
#include "registration/result_view.h"

#include "scene/asset_panel.h"
#include "scene/scene_tree.h"
#include "viewport/asset_props.h"
#include "viewport/region_widgets.h"
#include "viewport/splat_prop.h"
#include "viewport/vtk_viewport.h"

#include "mrc/inspect/asset_info.h"
#include "mrc/util/error.h"
#include "mrc/version.h"

#include <QAction>
#include <QApplication>
#include <QActionGroup>
#include <QDesktopServices>
#include <QUrl>
#include <QDir>
#include <QDockWidget>
#include <QToolBar>
#include <QSplitter>
#include <QScrollArea>
#include <QKeySequence>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontDatabase>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QPlainTextEdit>
#include <QStatusBar>
#include <QUndoStack>
#include <QCloseEvent>
#include <QTimer>




#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkProp3D.h>
#include <vtkRenderer.h>

namespace mrc::studio {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    views_ = new QSplitter(this);
    viewport_ = new VtkViewport(views_);
    second_viewport_ = new VtkViewport(views_);
    second_viewport_->shareCamera(viewport_);
    second_viewport_->hide();
    views_->addWidget(viewport_);
    views_->addWidget(second_viewport_);
    setCentralWidget(views_);
    connect(viewport_, &VtkViewport::cameraChanged, second_viewport_, qOverload<>(&QWidget::update));
    connect(second_viewport_, &VtkViewport::cameraChanged, viewport_, qOverload<>(&QWidget::update));
    log_ = new QPlainTextEdit(this);
    log_->setReadOnly(true);
    log_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    log_dock_ = new QDockWidget(this);
    log_dock_->setObjectName("log");
    log_dock_->setWidget(log_);
    addDockWidget(Qt::BottomDockWidgetArea, log_dock_);
    filter_panel_ = new FilterPanel(this);
    filter_dock_ = new QDockWidget(this);
    filter_dock_->setObjectName("filters");
    filter_dock_->setWidget(filter_panel_);
    addDockWidget(Qt::RightDockWidgetArea, filter_dock_);
    registration_panel_ = new RegistrationPanel(this);
    registration_panel_->setAssets(&assets_);
    auto* registration_scroll = new QScrollArea(this);
    registration_scroll->setWidget(registration_panel_);
    registration_scroll->setWidgetResizable(true);
    registration_dock_ = new QDockWidget(this);
    registration_dock_->setObjectName("registration");
    registration_dock_->setWidget(registration_scroll);
    addDockWidget(Qt::RightDockWidgetArea, registration_dock_);
    tabifyDockWidget(filter_dock_, registration_dock_);
    filter_dock_->raise();
    result_view_ = new ResultView(this);
    undo_stack_ = new QUndoStack(this);
    alignment_panel_ = new AlignmentPanel(this, this);
    alignment_dock_ = new QDockWidget(this);
    alignment_dock_->setObjectName("alignment");
    // In a scroll area, as the registration panel: its nudge grid must not widen the dock at the 3D view's cost.
    auto* alignment_scroll = new QScrollArea(this);
    alignment_scroll->setWidget(alignment_panel_);
    alignment_scroll->setWidgetResizable(true);
    alignment_dock_->setWidget(alignment_scroll);
    connect(alignment_panel_, &AlignmentPanel::pairsChanged, this, &MainWindow::markModified);
    // While point pairs are picked the camera holds still: a double-click picks, it does not fly.
    connect(alignment_dock_, &QDockWidget::visibilityChanged, this, [this](bool visible) {
        viewport_->setFlyToPicked(!visible);
        second_viewport_->setFlyToPicked(!visible);
        if (visible) alignment_panel_->refreshMarkers();  // and the fit at the pose now
    });
    addDockWidget(Qt::RightDockWidgetArea, alignment_dock_);
    tabifyDockWidget(registration_dock_, alignment_dock_);
    filter_dock_->raise();
    connect(registration_panel_, &RegistrationPanel::assetsChosen, alignment_panel_, &AlignmentPanel::setAssets);
    connect(registration_panel_, &RegistrationPanel::pointPairsRequested, this, [this] {
        alignment_dock_->show();
        alignment_dock_->raise();
        if (!side_by_side_) setSideBySide(true);
    });
    connect(alignment_panel_, &AlignmentPanel::message, this, [this](const QString& text) { log_->appendPlainText(text); });
    connect(registration_panel_, &RegistrationPanel::message, this, [this](const QString& text) {
        log_->appendPlainText(text);
        statusBar()->showMessage(text, 8000);
    });
    connect(registration_panel_, &RegistrationPanel::runFinished, this, [this](int index) {
        const RegistrationRun& run = *registration_panel_->runs().at(static_cast<std::size_t>(index));
        const QString summary = tr("Registration %1 (%2): %3, fitness %L4 %, RMSE %L5 cm, %L6 s")
                                    .arg(run.id)
                                    .arg(run.methodText())
                                    .arg(run.result.validity.valid ? tr("valid") : run.result.validity.doubtful ? tr("doubtful") : tr("invalid"))
                                    .arg(run.result.fitness * 100, 0, 'f', 1)
                                    .arg(run.result.inlier_rmse_m * 100, 0, 'f', 2)
                                    .arg(run.result.total_seconds, 0, 'f', 2);
        log_->appendPlainText(summary);
        statusBar()->showMessage(summary, 15000);
        for (const auto& reason : run.result.validity.reasons) log_->appendPlainText("  " + engineText(reason));
        const Transform after = Transform::fromMatrix(
            assets_.at(static_cast<std::size_t>(run.target_index)).placement.matrix() * run.result.transform.matrix(), 1e-6);
        moveAsset(run.source_index, after, tr("Apply registration %1").arg(run.id));
    });
    connect(registration_panel_, &RegistrationPanel::runSelected, this, [this](int index) {
        result_view_->show(registration_panel_->runs().at(static_cast<std::size_t>(index)), registration_panel_->display());
    });
    connect(registration_panel_, &RegistrationPanel::displayChanged, this, [this](const ResultDisplay& display) {
        const int index = registration_panel_->selectedRun();
        if (index >= 0) result_view_->show(registration_panel_->runs().at(static_cast<std::size_t>(index)), display);
    });
    connect(registration_panel_, &RegistrationPanel::exportRequested, this, &MainWindow::showExportDialog);
    connect(registration_panel_, &RegistrationPanel::reportRequested, this, &MainWindow::showReportDialog);
    scene_tree_ = new SceneTree(this);
    scene_dock_ = new QDockWidget(this);
    scene_dock_->setObjectName("scene");
    scene_dock_->setWidget(scene_tree_);
    addDockWidget(Qt::LeftDockWidgetArea, scene_dock_);
    asset_panel_ = new AssetPanel(this);
    properties_dock_ = new QDockWidget(this);
    properties_dock_->setObjectName("properties");
    properties_dock_->setWidget(asset_panel_);
    addDockWidget(Qt::LeftDockWidgetArea, properties_dock_);
    connect(scene_tree_, &SceneTree::assetSelected, this, &MainWindow::selectAsset);
    connect(scene_tree_, &SceneTree::removeRequested, this, &MainWindow::removeAsset);
    connect(scene_tree_, &SceneTree::visibilityChanged, this, [this](int index, bool visible) {
        StudioAsset& asset = assets_.at(static_cast<std::size_t>(index));
        for (vtkProp* prop : {asset.prop.Get(), asset.second_prop.Get()})
            if (prop) prop->SetVisibility(visible ? 1 : 0);
        updateViewports();
    });
    connect(asset_panel_, &AssetPanel::appearanceChanged, this, [this](const AssetAppearance& appearance) {
        const int index = scene_tree_->selectedAsset();
        if (index < 0) return;
        StudioAsset& asset = assets_[static_cast<std::size_t>(index)];
        asset.appearance = appearance;
        markModified();
        // The user's own look for an asset the result view shows in contrasting colours: the
        // look wins and the check box says so (it stayed ticked over the asset's own colours).
        if (const int run = registration_panel_->selectedRun(); run >= 0 && registration_panel_->display().overlay_colours) {
            const RegistrationRun& r = *registration_panel_->runs().at(static_cast<std::size_t>(run));
            if (r.source_index == index || r.target_index == index) {
                ResultDisplay display = registration_panel_->display();
                display.overlay_colours = false;
                registration_panel_->setDisplay(display);  // re-shows the run with the assets' own looks
                return;
            }
        }
        for (vtkProp* prop : {asset.prop.Get(), asset.second_prop.Get()})
            if (prop) applyAppearance(prop, *asset.data, appearance);
        updateViewports();
    });
    connect(asset_panel_, &AssetPanel::reloadRequested, this, [this](const plugin::ParameterValues& options) {
        if (const int index = scene_tree_->selectedAsset(); index >= 0) reloadAsset(index, options);
    });
    setAcceptDrops(true);

    // Loading off the GUI thread, with progress and cancel in the status bar.
    loader_ = new AssetLoader(this);
    progress_ = new QProgressBar(this);
    progress_->setMaximumWidth(220);
    cancel_ = new QPushButton(this);
    statusBar()->addPermanentWidget(progress_);
    statusBar()->addPermanentWidget(cancel_);
    progress_->hide();
    cancel_->hide();
    connect(cancel_, &QPushButton::clicked, this, &MainWindow::cancelLoading);
    connect(loader_, &AssetLoader::loaded, this,
            [this](const QString& path, std::shared_ptr<io::LoadResult> result, const QString& description) {
                addLoaded(path, *result, description);
            });
    connect(loader_, &AssetLoader::failed, this, [this](const QString& path, const QString& message) {
        pending_reloads_.erase(path);
        reportError(message);
    });
    connect(loader_, &AssetLoader::progress, this, [this](int done, int total) {
        progress_->setRange(0, total);
        progress_->setValue(done);
    });
    connect(loader_, &AssetLoader::finished, this, [this](bool cancelled) {
        progress_->hide();
        cancel_->hide();
        if (cancelled) log_->appendPlainText(tr("Loading cancelled."));
        pending_reloads_.clear();
        statusBar()->showMessage(cancelled ? tr("Loading cancelled") : tr("Ready"), 5000);
    });
    region_widgets_ = new RegionWidgets(viewport_);
    connect(filter_panel_, &FilterPanel::regionsChanged, this, [this](const BaseFilterSettings& settings) {
        if (filtered_asset_ < 0) return region_widgets_->hide();
        region_widgets_->show(settings, assets_.at(static_cast<std::size_t>(filtered_asset_)).placement.matrix());
    });
    connect(filter_panel_, &FilterPanel::settingsChanged, this, [this](const FilterSettings& settings) {
        if (filtered_asset_ < 0) return;
        auto& filters = assets_.at(static_cast<std::size_t>(filtered_asset_)).filters;
        if (filters && sameSettings(*filters, settings)) return;  // showing is not changing
        if (!filters || applying_filter_undo_) {  // first shown, or an undo putting settings back
            filters = settings;
            return;
        }
        markModified();
        // A filter change is an undo step (consecutive changes of one asset's filters fold into one).
        const FilterSettings before = *filters;
        filters = settings;
        const int asset = filtered_asset_;
        const auto put = [this, asset](const FilterSettings& s) {
            if (asset >= static_cast<int>(assets_.size())) return;
            applying_filter_undo_ = true;
            assets_[static_cast<std::size_t>(asset)].filters = s;
            if (filtered_asset_ == asset) {
                const StudioAsset& a = assets_[static_cast<std::size_t>(asset)];
                filter_panel_->setCloud(std::shared_ptr<const GaussianCloud>(a.data, &std::get<GaussianCloud>(*a.data)), s);
            }
            applying_filter_undo_ = false;
        };
        undo_stack_->push(new FunctionCommand(tr("Filter change"), [put, settings] { put(settings); }, [put, before] { put(before); },
                                              kFilterMergeId + asset, /*already_done=*/true));
    });
    connect(region_widgets_, &RegionWidgets::sphereMoved, filter_panel_, &FilterPanel::setCropSphere);
    connect(region_widgets_, &RegionWidgets::boxMoved, filter_panel_, &FilterPanel::setBox);
    for (VtkViewport* view : {viewport_, second_viewport_})
        connect(view, &VtkViewport::pointPicked, this, [this](const Eigen::Vector3d& p) {
            const QString text = tr("Point (%L1, %L2, %L3) m in the world frame").arg(p.x(), 0, 'f', 3).arg(p.y(), 0, 'f', 3).arg(p.z(), 0, 'f', 3);
            log_->appendPlainText(tr("Picked: %1").arg(text));
            statusBar()->showMessage(text, 10000);
            if (alignment_dock_->isVisible()) {  // picking point pairs: say which cloud is next
                alignment_panel_->addPickedPoint(p);
                statusBar()->showMessage(text + " · " + alignment_panel_->nextPickText(), 15000);
            }
        });
    connect(filter_panel_, &FilterPanel::styleChanged, this, [this](const render::SplatStyle& style) {
        if (!filtered_prop_) return;
        filtered_prop_->setStyle(style);  // the mask changes, the splats stay uploaded
        viewport_->update();
    });
    // After an undo or redo the result panel names the pose the source is at now.
    connect(undo_stack_, &QUndoStack::indexChanged, this, [this] {
        const int index = registration_panel_->selectedRun();
        if (index < 0) return;
        const RegistrationRun& run = *registration_panel_->runs().at(static_cast<std::size_t>(index));
        if (run.source_index >= static_cast<int>(assets_.size()) || run.target_index >= static_cast<int>(assets_.size())) return;
        const Eigen::Matrix4d placed = assets_[static_cast<std::size_t>(run.source_index)].placement.matrix();
        const Eigen::Matrix4d target = assets_[static_cast<std::size_t>(run.target_index)].placement.matrix();
        const auto at = [&](const Eigen::Matrix4d& m) { return (placed - m).cwiseAbs().maxCoeff() < 1e-9; };
        ResultDisplay::Pose pose = ResultDisplay::Pose::AsPlaced;
        if (at(target * run.result.transform.matrix())) pose = ResultDisplay::Pose::Final;
        else if (at(target * run.result.coarse_transform.matrix())) pose = ResultDisplay::Pose::Coarse;
        else if (at(run.placement_before.matrix())) pose = ResultDisplay::Pose::Before;
        registration_panel_->showPoseAs(pose);
    });
    createMenus();
    createToolBar();
    retranslate();
    restoreLayout();
}

void MainWindow::createMenus() {
    file_menu_ = menuBar()->addMenu(QString());
    open_action_ = file_menu_->addAction(QString(), this, &MainWindow::showOpenDialog);
    open_action_->setShortcut(QKeySequence::Open);
    recent_menu_ = file_menu_->addMenu(QString());
    file_menu_->addSeparator();
    open_project_action_ = file_menu_->addAction(QString(), this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open a project"), lastFolder(), tr("MR-Compare projects (*.mrcproj)"));
        if (path.isEmpty()) return;
        rememberFolder(path);
        openProjectInAWindow(path);
    });
    save_project_action_ = file_menu_->addAction(QString(), this, [this] {
        if (project_path_.isEmpty()) save_project_as_action_->trigger();
        else saveProject(project_path_);
    });
    save_project_action_->setShortcut(QKeySequence::Save);
    save_project_as_action_ = file_menu_->addAction(QString(), this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Save the project"), project_path_.isEmpty() ? lastFolder() : project_path_,
                                                          tr("MR-Compare projects (*.mrcproj)"));
        if (path.isEmpty()) return;
        rememberFolder(path);
        saveProject(path.endsWith(".mrcproj") ? path : path + ".mrcproj");
    });
    save_project_as_action_->setShortcut(QKeySequence::SaveAs);
    file_menu_->addSeparator();
    import_transform_action_ = file_menu_->addAction(QString(), this, [this] {
        const int index = scene_tree_->selectedAsset();
        if (index < 0) {
            statusBar()->showMessage(tr("Select the asset to place first"), 5000);
            return;
        }
        const QString path = QFileDialog::getOpenFileName(this, tr("Import a transform"), lastFolder(),
                                                          tr("Transforms (*.json *.txt);;All files (*)"));
        if (path.isEmpty()) return;
        rememberFolder(path);
        importTransform(index, path);
    });
    file_menu_->addSeparator();
    // Every window closes (each asking to save); the application ends with the last.
    quit_action_ = file_menu_->addAction(QString(), qApp, &QApplication::closeAllWindows);
    quit_action_->setShortcut(QKeySequence::Quit);
    edit_menu_ = menuBar()->addMenu(QString());
    undo_action_ = undo_stack_->createUndoAction(this);
    undo_action_->setShortcut(QKeySequence::Undo);
    redo_action_ = undo_stack_->createRedoAction(this);
    redo_action_->setShortcut(QKeySequence::Redo);
    edit_menu_->addAction(undo_action_);
    edit_menu_->addAction(redo_action_);
    view_menu_ = menuBar()->addMenu(QString());
    reset_view_action_ = view_menu_->addAction(QString(), this, [this] { viewport_->resetView(); });
    reset_view_action_->setShortcut(Qt::Key_R);
    side_by_side_action_ = view_menu_->addAction(QString(), this, [this](bool on) { setSideBySide(on); });
    side_by_side_action_->setCheckable(true);
    side_by_side_action_->setShortcut(Qt::Key_J);
    view_menu_->addSeparator();
    iso_view_action_ = view_menu_->addAction(QString(), this, [this] { viewport_->setStandardView(StandardView::Iso); });
    top_view_action_ = view_menu_->addAction(QString(), this, [this] { viewport_->setStandardView(StandardView::Top); });
    front_view_action_ = view_menu_->addAction(QString(), this, [this] { viewport_->setStandardView(StandardView::Front); });
    // View > Language: each language in its own words; the choice applies at once and is kept.
    language_menu_ = view_menu_->addMenu(QString());
    auto* languages = new QActionGroup(this);
    const QString current = preferredLanguage();
    for (const auto& [code, name] : {std::pair<QString, QString>{"en", "English"}, {"de", "Deutsch"}, {"zh_CN", QString::fromUtf8("中文（简体）")}}) {
        QAction* action = language_menu_->addAction(name, this, [code = code] {
            savePreferredLanguage(code);
            applyLanguage(*qApp, code);
        });
        action->setCheckable(true);
        action->setChecked(code == current);
        action->setData(code);
        languages->addAction(action);
    }
    study_menu_ = menuBar()->addMenu(QString());
    study_action_ = study_menu_->addAction(QString(), this, [this] { showStudyWindow(); });
    evaluate_action_ = study_menu_->addAction(QString(), this, [this] { showEvaluationDialog(); });
    help_menu_ = menuBar()->addMenu(QString());
    documentation_action_ = help_menu_->addAction(QString(), this, [this] {
        const QString docs = documentationFolder();
        if (docs.isEmpty() || !QDesktopServices::openUrl(QUrl::fromLocalFile(docs + "/studio.md")))
            statusBar()->showMessage(tr("No documentation viewer could be started; the documentation is in %1").arg(docs.isEmpty() ? tr("the source tree's docs/ folder") : docs), 10000);
    });
    documentation_action_->setShortcut(QKeySequence::HelpContents);
    about_action_ = help_menu_->addAction(QString(), this, &MainWindow::showAbout);
}

void MainWindow::retranslate() {
    updateTitle();
    file_menu_->setTitle(tr("&File"));
    open_action_->setText(tr("&Open..."));
    recent_menu_->setTitle(tr("Open &Recent"));
    import_transform_action_->setText(tr("&Import transform for the selected asset..."));
    open_project_action_->setText(tr("Open &project..."));
    save_project_action_->setText(tr("&Save project"));
    save_project_as_action_->setText(tr("Save project &as..."));
    cancel_->setText(tr("Cancel"));
    rebuildRecentMenu();
    quit_action_->setText(tr("&Quit"));
    study_menu_->setTitle(tr("S&tudy"));
    study_action_->setText(tr("Study and &experimenter console..."));
    evaluate_action_->setText(tr("&Evaluate against images of the room..."));
    help_menu_->setTitle(tr("&Help"));
    about_action_->setText(tr("&About MR-Compare Studio"));
    documentation_action_->setText(tr("&Documentation"));
    log_->setPlaceholderText(tr("Open a reconstruction or a scan (File > Open) to see what it holds."));
    log_dock_->setWindowTitle(tr("Log"));
    scene_dock_->setWindowTitle(tr("Scene"));
    properties_dock_->setWindowTitle(tr("Properties"));
    scene_tree_->retranslate();
    view_menu_->setTitle(tr("&View"));
    language_menu_->setTitle(tr("&Language"));
    edit_menu_->setTitle(tr("&Edit"));
    alignment_dock_->setWindowTitle(tr("Manual alignment"));
    reset_view_action_->setText(tr("&Reset view"));
    side_by_side_action_->setText(tr("&Side by side (reconstructions | scans)"));
    iso_view_action_->setText(tr("&Isometric"));
    top_view_action_->setText(tr("&Top"));
    front_view_action_->setText(tr("&Front"));
    main_toolbar_->setWindowTitle(tr("Main toolbar"));
    toolbar_undo_->setText(tr("Undo"));
    toolbar_redo_->setText(tr("Redo"));
    panels_menu_->setTitle(tr("&Panels"));
    register_action_->setText(tr("Register"));
    register_action_->setToolTip(tr("Register the chosen source to the chosen target (Registration panel)"));
    report_action_->setText(tr("Report"));
    report_action_->setToolTip(tr("Write a PDF report of the selected (or last) registration"));
    const bool headset_running = headset_launcher_ && headset_launcher_->isActive();
    headset_action_->setText(headset_running ? tr("Stop headset") : tr("Open in headset"));
    headset_action_->setToolTip(headset_running ? tr("End the headset session")
                                                : tr("Show the registered reconstructions over the room in the headset, with the 3D Slider"));
    viewpoint_action_->setText(tr("Capture evaluation &viewpoint"));
    viewpoint_action_->setToolTip(tr("Record the headset's view for the objective evaluation and show the room alone for a "
                                     "moment: take the headset's screenshot then (the right grip does the same)"));
    viewpoint_action_->setEnabled(headset_running && !headset_launcher_->isStudySession());
    filter_dock_->setWindowTitle(tr("Filters"));
    registration_dock_->setWindowTitle(tr("Registration"));
    if (!headset_running) statusBar()->showMessage(tr("Ready"));
}

void MainWindow::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QMainWindow::changeEvent(event);
}

int MainWindow::openFiles(const QStringList& paths) {
    int loaded = 0;
    for (const QString& path : paths) {
        try {
            io::LoadResult result = io::loadIntoWorld(path.toStdString());
            const QString description = AssetFacts::text(inspect::describe(path.toStdString(), result));
            loaded += addLoaded(path, result, description) ? 1 : 0;
        } catch (const Error& e) {
            log_->appendPlainText(tr("Error: %1").arg(QString::fromStdString(e.what())));
        }
    }
    statusBar()->showMessage(tr("Opened %n file(s)", nullptr, loaded));
    return loaded;
}

void MainWindow::openInBackground(const QStringList& paths) {
    if (paths.isEmpty()) return;
    if (loader_->busy()) {
        statusBar()->showMessage(tr("Still loading; try again when it is done"), 5000);
        return;
    }
    progress_->setRange(0, 0);  // busy until the first file is in
    progress_->show();
    cancel_->show();
    statusBar()->showMessage(tr("Loading %n file(s)...", nullptr, static_cast<int>(paths.size())));
    loader_->start(paths);
}

bool MainWindow::isLoading() const { return loader_->busy(); }
void MainWindow::cancelLoading() { loader_->cancel(); }

bool MainWindow::addLoaded(const QString& path, io::LoadResult& result, const QString& description) {
    log_->appendPlainText(description);
    if (const auto reload = pending_reloads_.find(path); reload != pending_reloads_.end()) {
        // The same file read again with other import options: it keeps its place, look and filters' panel.
        const int index = reload->second.first;
        StudioAsset& asset = assets_.at(static_cast<std::size_t>(index));
        asset.import_options = reload->second.second;
        pending_reloads_.erase(reload);
        asset.format = QString::fromStdString(result.format);
        asset.description = description;
        // Another up axis or unit turns the data: keep the model where the user had it in the world.
        const io::ImportFrame frame = io::importFrameOf(result);
        asset.placement = asset.placement * asset.import_frame.transform * frame.transform.inverse();
        asset.import_frame = frame;
        asset.data = std::make_shared<const AssetData>(std::move(result.data));
        const bool was_filtered = filtered_prop_ && filtered_prop_ == SplatProp::SafeDownCast(asset.prop);
        if (was_filtered) filtered_prop_ = nullptr, filtered_asset_ = -1;
        for (vtkRenderer* renderer : {viewport_->renderer(), second_viewport_->renderer()})
            for (vtkProp* prop : {asset.prop.Get(), asset.second_prop.Get()})
                if (prop) renderer->RemoveViewProp(prop);
        asset.second_prop = nullptr;
        makeProps(asset);
        placeProps(asset);
        scene_tree_->updateAsset(index, asset);
        if (scene_tree_->selectedAsset() == index) selectAsset(index);
        updateViewports();
        return true;
    }
    StudioAsset asset;
    asset.path = path;
    asset.import_frame = io::importFrameOf(result);
    asset.format = QString::fromStdString(result.format);
    asset.description = description;
    asset.data = std::make_shared<const AssetData>(std::move(result.data));
    if (const auto placed = placements_.find(path); placed != placements_.end()) asset.placement = placed->second;
    makeProps(asset);
    assets_.push_back(asset);
    placeProps(assets_.back());
    scene_tree_->addAsset(static_cast<int>(assets_.size() - 1), assets_.back());  // selects it
    registration_panel_->setAssets(&assets_);
    markModified();
    if (first_view_pending_) viewport_->setStandardView(StandardView::Iso);
    first_view_pending_ = false;
    viewport_->update();
    rememberRecent(path);
    return true;
}

void MainWindow::makeProps(StudioAsset& asset) {
    asset.prop = makeAssetProp(asset.data).prop;
    applyAppearance(asset.prop, *asset.data, asset.appearance);
    setPropTransform(asset.prop, asset.placement.matrix());
}

void MainWindow::setAssetPlacement(int index, const Transform& placement) {
    StudioAsset& asset = assets_.at(static_cast<std::size_t>(index));
    if ((asset.placement.matrix() - placement.matrix()).norm() > 0) markModified();
    asset.placement = placement;
    for (vtkProp* prop : {asset.prop.Get(), asset.second_prop.Get()})
        if (prop) setPropTransform(prop, placement.matrix());
    alignment_panel_->refreshMarkers();
    updateViewports();
}

void MainWindow::reloadAsset(int index, const plugin::ParameterValues& options) {
    const StudioAsset& asset = assets_.at(static_cast<std::size_t>(index));
    if (loader_->busy()) {
        statusBar()->showMessage(tr("Still loading; try again when it is done"), 5000);
        return;
    }
    pending_reloads_[asset.path] = {index, options};
    progress_->setRange(0, 0);
    progress_->show();
    cancel_->show();
    statusBar()->showMessage(tr("Reloading %1...").arg(QFileInfo(asset.path).fileName()));
    loader_->start(QList<AssetLoader::Request>{{asset.path, options}});
}

void MainWindow::moveAsset(int index, const Transform& placement, const QString& description, int merge_key) {
    const Transform before = assets_.at(static_cast<std::size_t>(index)).placement;
    undo_stack_->push(new PlacementCommand([this](int asset, const Transform& t) { setAssetPlacement(asset, t); }, index, before,
                                           placement, description, merge_key));
}

void MainWindow::showRegistrationPanel() {
    registration_dock_->show();
    registration_dock_->raise();
}

void MainWindow::updateViewports() {
    viewport_->update();
    second_viewport_->update();
}

void MainWindow::selectAsset(int index) {
    if (index < 0 || index >= static_cast<int>(assets_.size())) {
        asset_panel_->setAsset(nullptr);
        return;
    }
    const StudioAsset& asset = assets_[static_cast<std::size_t>(index)];
    asset_panel_->setAsset(&asset);
    if (auto* splats = SplatProp::SafeDownCast(asset.prop); splats && splats != filtered_prop_) {
        if (filtered_prop_) filtered_prop_->setStyle({});  // the previous one shows unfiltered again
        filtered_prop_ = splats;
        filtered_asset_ = index;
        const std::optional<FilterSettings> saved = asset.filters;  // the panel writes the asset's settings back as it shows them
        filter_panel_->setCloud(std::shared_ptr<const GaussianCloud>(asset.data, &std::get<GaussianCloud>(*asset.data)), saved);
    }
}

QString MainWindow::propertiesText() const { return asset_panel_->factsText(); }

void MainWindow::setPlacement(const QString& path, const Transform& transform) { placements_[path] = transform; }

void MainWindow::placeProps(StudioAsset& asset) {
    const bool right = side_by_side_ && !asset.isReconstruction();
    vtkRenderer* left_renderer = viewport_->renderer();
    vtkRenderer* right_renderer = second_viewport_->renderer();
    if (right && !asset.second_prop) {  // a prop of its own: GL objects belong to one window's context
        asset.second_prop = makeAssetProp(asset.data).prop;
        applyAppearance(asset.second_prop, *asset.data, asset.appearance);
        setPropTransform(asset.second_prop, asset.placement.matrix());
        asset.second_prop->SetVisibility(asset.prop->GetVisibility());
    }
    if (right) {
        left_renderer->RemoveViewProp(asset.prop);
        if (!right_renderer->HasViewProp(asset.second_prop)) right_renderer->AddViewProp(asset.second_prop);
    } else {
        if (asset.second_prop) right_renderer->RemoveViewProp(asset.second_prop);
        if (!left_renderer->HasViewProp(asset.prop)) left_renderer->AddViewProp(asset.prop);
    }
}

void MainWindow::setSideBySide(bool on) {
    side_by_side_ = on;
    {
        const QSignalBlocker block(side_by_side_action_);
        side_by_side_action_->setChecked(on);
    }
    for (StudioAsset& asset : assets_) placeProps(asset);
    second_viewport_->setVisible(on);
    if (on) {
        const int half = std::max(1, views_->width() / 2);
        views_->setSizes({half, half});
    }
    viewport_->resetView();
    second_viewport_->update();
}

QStringList MainWindow::recentFiles() const { return QSettings().value("recentFiles").toStringList(); }

void MainWindow::openProjectInAWindow(const QString& path) {
    if (assets_.empty()) {
        openProject(path);
        return;
    }
    auto* other = new MainWindow;  // a project opens in a window of its own
    other->setAttribute(Qt::WA_DeleteOnClose);
    other->show();
    other->openProject(path);
}

QString MainWindow::lastFolder() { return QSettings().value("dialogs/last_folder", QDir::homePath()).toString(); }
void MainWindow::rememberFolder(const QString& path) { QSettings().setValue("dialogs/last_folder", QFileInfo(path).absolutePath()); }

void MainWindow::rememberRecent(const QString& path) {
    QStringList recent = recentFiles();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    recent.removeAll(absolute);
    recent.prepend(absolute);
    while (recent.size() > 10) recent.removeLast();
    QSettings().setValue("recentFiles", recent);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
    if (!recent_menu_) return;
    recent_menu_->clear();
    // "name — folder": two files of one name in different folders stay apart; projects open as projects.
    for (const QString& path : recentFiles()) {
        const QFileInfo info(path);
        const QString text = QStringLiteral("%1 — %2").arg(info.fileName(), info.absoluteDir().dirName());
        QAction* action = recent_menu_->addAction(text, this, [this, path] {
            if (path.endsWith(".mrcproj")) openProjectInAWindow(path);
            else openInBackground({path});
        });
        action->setToolTip(path);
        action->setStatusTip(path);
    }
    recent_menu_->setToolTipsVisible(true);
    recent_menu_->setEnabled(!recent_menu_->isEmpty());
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
    QStringList paths;
    for (const QUrl& url : event->mimeData()->urls())
        if (url.isLocalFile()) paths << url.toLocalFile();
    openInBackground(paths);
    event->acceptProposedAction();
}

QString MainWindow::logText() const { return log_->toPlainText(); }

void MainWindow::showOpenDialog() {
    const QStringList paths = QFileDialog::getOpenFileNames(
        this, tr("Open reconstructions and scans"), lastFolder(),
        tr("3D files (*.ply *.spz *.splat *.ksplat *.sog *.pcd *.xyz *.csv *.obj *.glb *.gltf *.fbx *.stl *.pts);;All files (*)"));
    if (!paths.isEmpty()) rememberFolder(paths.first());
    openInBackground(paths);
}

void MainWindow::reportError(const QString& message) {
    log_->appendPlainText(tr("Error: %1").arg(message));
    statusBar()->showMessage(tr("Error: %1").arg(message), 8000);  // a notice that blocks nothing
}

void MainWindow::markModified() {
    if (!modified_) {
        modified_ = true;
        updateTitle();
    }
    autosave_pending_ = true;
}

void MainWindow::updateTitle() {
    const QString name = project_path_.isEmpty() ? tr("Untitled") : QFileInfo(project_path_).fileName();
    setWindowTitle(tr("%1%2 — MR-Compare Studio").arg(name, modified_ ? QStringLiteral(" *") : QString()));
}

QString MainWindow::documentationFolder() {
    // Beside the installed program first, then the source tree it was built from.
    for (const QString& folder : {QCoreApplication::applicationDirPath() + "/../share/doc/mrcompare", QStringLiteral(MRC_DOCS_DIR)})
        if (QFileInfo::exists(folder + "/studio.md")) return QFileInfo(folder).absoluteFilePath();
    return {};
}

void MainWindow::showAbout() {
    const QString docs = documentationFolder();
    QString links;
    for (const auto& [file, title] : {std::pair<const char*, QString>{"studio.md", tr("The studio: panels, registration, export")},
                                      {"conventions.md", tr("World frame, units and up axes of every format")},
                                      {"registration-result.md", tr("The registration result document")},
                                      {"report.md", tr("The registration report")},
                                      {"benchmarks.md", tr("Benchmarks and their figures")}})
        if (!docs.isEmpty()) links += QStringLiteral("<li><a href=\"%1\">%2</a></li>").arg(QUrl::fromLocalFile(docs + "/" + file).toString(), title.toHtmlEscaped());
    QMessageBox box(this);
    box.setWindowTitle(tr("About MR-Compare Studio"));
    box.setTextFormat(Qt::RichText);
    box.setText(tr("<b>MR-Compare Studio %1</b><br>Compare 3D reconstructions (3D Gaussian splats, meshes) with a scan of the room "
                   "they came from: register them, inspect the result, export the transform for the headset.")
                    .arg(QString::fromUtf8(kVersion)) +
                (links.isEmpty() ? "<p>" + tr("The documentation was not found beside the program.") + "</p>" : "<ul>" + links + "</ul>") +
                "<p>" + tr("Command line: <tt>mrcompare --help</tt>. Built with Qt %1, VTK, PCL, OpenCV and assimp.").arg(QString::fromLatin1(qVersion())) + "</p>");
    box.setTextInteractionFlags(Qt::TextBrowserInteraction);
    box.exec();
}

}  // namespace mrc::studio
