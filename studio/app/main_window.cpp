#include "app/main_window.h"

#include "app/asset_loader.h"

#include "alignment/alignment_panel.h"
#include "alignment/placement_command.h"
#include "filters/filter_panel.h"
#include "registration/registration_panel.h"
#include "registration/result_view.h"
#include "registration/run_export.h"
#include "report/html_to_pdf.h"

#include "mrc/report/registration_report.h"
#include "scene/asset_panel.h"
#include "scene/scene_tree.h"
#include "viewport/asset_props.h"
#include "viewport/region_widgets.h"
#include "viewport/splat_prop.h"
#include "viewport/vtk_viewport.h"

#include "mrc/inspect/asset_info.h"
#include "mrc/registration/result_export.h"
#include "mrc/util/error.h"
#include "mrc/version.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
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
#include <QCoreApplication>
#include <QDir>
#include <QStandardPaths>
#include <QTimer>
#include <QEventLoop>

#include <atomic>
#include <thread>
#include <QDesktopServices>
#include <QUrl>

#include <nlohmann/json.hpp>

#include <vtkCamera.h>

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
    alignment_dock_->setWidget(alignment_panel_);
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
        const QString summary = tr("Registration %1 (%2): %3, fitness %4 %, RMSE %5 cm, %6 s")
                                    .arg(run.id)
                                    .arg(run.methodText())
                                    .arg(run.result.validity.valid ? tr("valid") : tr("invalid"))
                                    .arg(run.result.fitness * 100, 0, 'f', 1)
                                    .arg(run.result.inlier_rmse_m * 100, 0, 'f', 2)
                                    .arg(run.result.total_seconds, 0, 'f', 2);
        log_->appendPlainText(summary);
        statusBar()->showMessage(summary, 15000);
        for (const auto& reason : run.result.validity.reasons) log_->appendPlainText("  " + QString::fromStdString(reason));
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
        if (filters) markModified();
        filters = settings;
    });
    connect(region_widgets_, &RegionWidgets::sphereMoved, filter_panel_, &FilterPanel::setCropSphere);
    connect(region_widgets_, &RegionWidgets::boxMoved, filter_panel_, &FilterPanel::setBox);
    for (VtkViewport* view : {viewport_, second_viewport_})
        connect(view, &VtkViewport::pointPicked, this, [this](const Eigen::Vector3d& p) {
            if (alignment_dock_->isVisible()) alignment_panel_->addPickedPoint(p);  // picking point pairs
            const QString text = tr("Point (%1, %2, %3) m").arg(p.x(), 0, 'f', 3).arg(p.y(), 0, 'f', 3).arg(p.z(), 0, 'f', 3);
            statusBar()->showMessage(text, 10000);
            log_->appendPlainText(tr("Picked: %1").arg(text));
        });
    connect(filter_panel_, &FilterPanel::styleChanged, this, [this](const render::SplatStyle& style) {
        if (!filtered_prop_) return;
        filtered_prop_->setStyle(style);  // the mask changes, the splats stay uploaded
        viewport_->update();
    });
    createMenus();
    retranslate();
    resize(1100, 720);
}

void MainWindow::createMenus() {
    file_menu_ = menuBar()->addMenu(QString());
    open_action_ = file_menu_->addAction(QString(), this, &MainWindow::showOpenDialog);
    open_action_->setShortcut(QKeySequence::Open);
    recent_menu_ = file_menu_->addMenu(QString());
    file_menu_->addSeparator();
    open_project_action_ = file_menu_->addAction(QString(), this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open a project"), QString(), tr("MR-Compare projects (*.mrcproj)"));
        if (path.isEmpty()) return;
        if (!assets_.empty()) {  // a project opens in a window of its own
            auto* other = new MainWindow;
            other->setAttribute(Qt::WA_DeleteOnClose);
            other->show();
            other->openProject(path);
        } else {
            openProject(path);
        }
    });
    save_project_action_ = file_menu_->addAction(QString(), this, [this] {
        if (project_path_.isEmpty()) save_project_as_action_->trigger();
        else saveProject(project_path_);
    });
    save_project_action_->setShortcut(QKeySequence::Save);
    save_project_as_action_ = file_menu_->addAction(QString(), this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Save the project"), project_path_, tr("MR-Compare projects (*.mrcproj)"));
        if (!path.isEmpty()) saveProject(path.endsWith(".mrcproj") ? path : path + ".mrcproj");
    });
    save_project_as_action_->setShortcut(QKeySequence::SaveAs);
    file_menu_->addSeparator();
    import_transform_action_ = file_menu_->addAction(QString(), this, [this] {
        const int index = scene_tree_->selectedAsset();
        if (index < 0) {
            statusBar()->showMessage(tr("Select the asset to place first"), 5000);
            return;
        }
        const QString path = QFileDialog::getOpenFileName(this, tr("Import a transform"), QString(),
                                                          tr("Transforms (*.json *.txt);;All files (*)"));
        if (!path.isEmpty()) importTransform(index, path);
    });
    file_menu_->addSeparator();
    quit_action_ = file_menu_->addAction(QString(), qApp, &QApplication::quit);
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
    help_menu_ = menuBar()->addMenu(QString());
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
    help_menu_->setTitle(tr("&Help"));
    about_action_->setText(tr("&About MR-Compare Studio"));
    log_->setPlaceholderText(tr("Open a reconstruction or a scan (File > Open) to see what it holds."));
    log_dock_->setWindowTitle(tr("Log"));
    scene_dock_->setWindowTitle(tr("Scene"));
    properties_dock_->setWindowTitle(tr("Properties"));
    scene_tree_->retranslate();
    view_menu_->setTitle(tr("&View"));
    edit_menu_->setTitle(tr("&Edit"));
    alignment_dock_->setWindowTitle(tr("Manual alignment"));
    reset_view_action_->setText(tr("&Reset view"));
    side_by_side_action_->setText(tr("&Side by side (reconstructions | scans)"));
    iso_view_action_->setText(tr("&Isometric"));
    top_view_action_->setText(tr("&Top"));
    front_view_action_->setText(tr("&Front"));
    filter_dock_->setWindowTitle(tr("Filters"));
    registration_dock_->setWindowTitle(tr("Registration"));
    statusBar()->showMessage(tr("Ready"));
}

void MainWindow::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QMainWindow::changeEvent(event);
}

int MainWindow::openFiles(const QStringList& paths) {
    int loaded = 0;
    for (const QString& path : paths) {
        try {
            io::LoadResult result = io::load(path.toStdString());
            const QString description = QString::fromStdString(inspect::toText(inspect::describe(path.toStdString(), result)));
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
    if (const auto* cloud = std::get_if<GaussianCloud>(&result.data); cloud && first_view_pending_)
        viewport_->setYDown(cloud->convention == AxisConvention::RDF);
    StudioAsset asset;
    asset.path = path;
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

QStringList MainWindow::exportRunTo(int index, const QString& json_path, bool write_aligned_source) {
    const RegistrationRun& run = *registration_panel_->runs().at(static_cast<std::size_t>(index));
    return exportRun(run, assets_.at(static_cast<std::size_t>(run.source_index)), assets_.at(static_cast<std::size_t>(run.target_index)),
                     registration_panel_->anchor(), json_path, write_aligned_source);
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

bool MainWindow::importTransform(int index, const QString& path) {
    try {
        const Transform t = registration::readTransformFile(path.toStdString());
        moveAsset(index, t, tr("Import transform"));
        log_->appendPlainText(tr("Placed %1 by %2").arg(QFileInfo(assets_.at(static_cast<std::size_t>(index)).path).fileName(), path));
        return true;
    } catch (const Error& e) {
        reportError(QString::fromStdString(e.what()));
        return false;
    }
}

bool MainWindow::writeReport(int index, const QString& html_path, const QString& pdf_path) {
    const RegistrationRun& run = *registration_panel_->runs().at(static_cast<std::size_t>(index));
    const StudioAsset& source = assets_.at(static_cast<std::size_t>(run.source_index));
    const StudioAsset& target = assets_.at(static_cast<std::size_t>(run.target_index));
    try {
        report::ReportInputs inputs;
        inputs.source = source.data.get();
        inputs.target = target.data.get();
        report::ReportOptions options;
        options.residual_range_m = registration_panel_->display().residual_range_m;
        const nlohmann::json doc = runDocument(run, source, target, registration_panel_->anchor());
        // On a thread of its own: the report renders offscreen in an EGL context, which cannot be
        // made current on the GUI thread beside the viewports' context; the window stays live meanwhile.
        report::ReportOutcome outcome;
        std::exception_ptr failure;
        std::atomic<bool> done = false;
        std::thread worker([&] {
            try {
                outcome = report::writeRegistrationReport(doc, inputs, html_path.toStdString(), options);
            } catch (...) {
                failure = std::current_exception();
            }
            done = true;
        });
        statusBar()->showMessage(tr("Writing the report..."));
        QEventLoop wait;
        QTimer poll;
        connect(&poll, &QTimer::timeout, &wait, [&] {
            if (done) wait.quit();
        });
        poll.start(20);
        wait.exec(QEventLoop::ExcludeUserInputEvents);
        worker.join();
        if (failure) std::rethrow_exception(failure);
        for (const auto& warning : outcome.warnings) log_->appendPlainText(tr("Report: %1").arg(QString::fromStdString(warning)));
    } catch (const Error& e) {
        reportError(QString::fromStdString(e.what()));
        return false;
    }
    if (!pdf_path.isEmpty()) {
        if (const QString error = htmlToPdf(html_path, pdf_path); !error.isEmpty()) {
            reportError(error);
            return false;
        }
    }
    log_->appendPlainText(tr("Report written: %1%2").arg(html_path, pdf_path.isEmpty() ? QString() : ", " + pdf_path));
    updateViewports();
    return true;
}

void MainWindow::showReportDialog(int index) {
    const RegistrationRun& run = *registration_panel_->runs().at(static_cast<std::size_t>(index));
    const QString suggested = QFileInfo(run.source_path).absolutePath() + "/" + QFileInfo(run.source_path).completeBaseName() + "-report.pdf";
    const QString pdf = QFileDialog::getSaveFileName(this, tr("Write the report"), suggested, tr("PDF (*.pdf)"));
    if (pdf.isEmpty()) return;
    const QString html = QFileInfo(pdf).absolutePath() + "/" + QFileInfo(pdf).completeBaseName() + ".html";
    if (writeReport(index, html, pdf)) QDesktopServices::openUrl(QUrl::fromLocalFile(pdf));  // the user's PDF viewer
}

void MainWindow::showExportDialog(int index) {
    const RegistrationRun& run = *registration_panel_->runs().at(static_cast<std::size_t>(index));
    const QString suggested = QFileInfo(run.source_path).absolutePath() + "/" + QFileInfo(run.source_path).completeBaseName() + ".registration.json";
    const QString path = QFileDialog::getSaveFileName(this, tr("Export the transform"), suggested, tr("Registration result (*.json)"));
    if (path.isEmpty()) return;
    const bool aligned = QMessageBox::question(this, tr("Export the transform"), tr("Also write the source moved into the scan's frame (PLY)?")) ==
                         QMessageBox::Yes;
    try {
        const QStringList written = exportRunTo(index, path, aligned);
        log_->appendPlainText(tr("Exported: %1").arg(written.join(", ")));
        statusBar()->showMessage(tr("Exported %n file(s)", nullptr, static_cast<int>(written.size())), 8000);
    } catch (const Error& e) {
        reportError(QString::fromStdString(e.what()));
    }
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
    for (const QString& path : recentFiles())
        recent_menu_->addAction(QFileInfo(path).fileName(), this, [this, path] { openInBackground({path}); })->setToolTip(path);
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
        this, tr("Open reconstructions and scans"), QString(),
        tr("3D files (*.ply *.spz *.splat *.ksplat *.sog *.pcd *.xyz *.csv *.obj *.glb *.gltf *.fbx *.stl *.pts);;All files (*)"));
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

ProjectState MainWindow::projectState() const {
    ProjectState state;
    for (const StudioAsset& a : assets_)
        state.assets.push_back({QFileInfo(a.path).absoluteFilePath(), a.import_options, a.appearance, a.placement, a.filters,
                                a.prop && a.prop->GetVisibility() != 0});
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
    for (const ProjectState::Asset& a : state.assets) {
        try {
            io::LoadOptions options;
            options.options = a.import_options;
            io::LoadResult result = io::load(a.path.toStdString(), options);
            const QString description = QString::fromStdString(inspect::toText(inspect::describe(a.path.toStdString(), result)));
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
        for (const auto& run : state.runs) registration_panel_->addRun(run);
    } else {
        log_->appendPlainText(tr("%n asset(s) of the project could not be opened; its registrations are left out.", nullptr, missing));
    }
    registration_panel_->setAnchor(state.anchor);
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
    if (!autosave_directory_.isEmpty()) QFile::remove(autosavePath());  // a clean end: nothing to recover
}

void MainWindow::showAbout() {
    QMessageBox::about(this, tr("About MR-Compare Studio"),
                       tr("MR-Compare Studio %1\nCompare 3D reconstructions with the room they came from.")
                           .arg(QString::fromUtf8(kVersion)));
}

}  // namespace mrc::studio
