#include "app/main_window.h"

#include "filters/filter_panel.h"
#include "viewport/asset_props.h"
#include "viewport/splat_prop.h"
#include "viewport/vtk_viewport.h"

#include "mrc/inspect/asset_info.h"
#include "mrc/util/error.h"
#include "mrc/version.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QEvent>
#include <QFileDialog>
#include <QFontDatabase>
#include <QMenuBar>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QStatusBar>

#include <vtkRenderer.h>

namespace mrc::studio {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    viewport_ = new VtkViewport(this);
    setCentralWidget(viewport_);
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
    file_menu_->addSeparator();
    quit_action_ = file_menu_->addAction(QString(), qApp, &QApplication::quit);
    quit_action_->setShortcut(QKeySequence::Quit);
    help_menu_ = menuBar()->addMenu(QString());
    about_action_ = help_menu_->addAction(QString(), this, &MainWindow::showAbout);
}

void MainWindow::retranslate() {
    setWindowTitle(tr("MR-Compare Studio"));
    file_menu_->setTitle(tr("&File"));
    open_action_->setText(tr("&Open..."));
    quit_action_->setText(tr("&Quit"));
    help_menu_->setTitle(tr("&Help"));
    about_action_->setText(tr("&About MR-Compare Studio"));
    log_->setPlaceholderText(tr("Open a reconstruction or a scan (File > Open) to see what it holds."));
    log_dock_->setWindowTitle(tr("Log"));
    filter_dock_->setWindowTitle(tr("Filters"));
    statusBar()->showMessage(tr("Ready"));
}

void MainWindow::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QMainWindow::changeEvent(event);
}

int MainWindow::openFiles(const QStringList& paths) {
    int loaded = 0;
    for (const QString& path : paths) {
        const std::string file = path.toStdString();
        try {
            io::LoadResult result = io::load(file);
            if (const auto* cloud = std::get_if<GaussianCloud>(&result.data); cloud && loaded == 0)
                viewport_->setYDown(cloud->convention == AxisConvention::RDF);
            log_->appendPlainText(QString::fromStdString(inspect::toText(inspect::describe(file, result))));
            const auto data = std::make_shared<const AssetData>(std::move(result.data));
            const AssetProp asset = makeAssetProp(data);
            viewport_->renderer()->AddViewProp(asset.prop);
            if (auto* splats = SplatProp::SafeDownCast(asset.prop)) {  // the newest reconstruction gets the Filters panel
                filtered_prop_ = splats;
                filter_panel_->setCloud(std::shared_ptr<const GaussianCloud>(data, &std::get<GaussianCloud>(*data)));
            }
            ++loaded;
        } catch (const Error& e) {
            log_->appendPlainText(tr("Error: %1").arg(QString::fromStdString(e.what())));
        }
    }
    if (loaded) viewport_->setStandardView(StandardView::Iso);
    statusBar()->showMessage(tr("Opened %n file(s)", nullptr, loaded));
    return loaded;
}

QString MainWindow::logText() const { return log_->toPlainText(); }

void MainWindow::showOpenDialog() {
    const QStringList paths = QFileDialog::getOpenFileNames(
        this, tr("Open reconstructions and scans"), QString(),
        tr("3D files (*.ply *.spz *.splat *.ksplat *.sog *.pcd *.xyz *.csv *.obj *.glb *.gltf *.fbx *.stl *.pts);;All files (*)"));
    if (!paths.isEmpty()) openFiles(paths);
}

void MainWindow::showAbout() {
    QMessageBox::about(this, tr("About MR-Compare Studio"),
                       tr("MR-Compare Studio %1\nCompare 3D reconstructions with the room they came from.")
                           .arg(QString::fromUtf8(kVersion)));
}

}  // namespace mrc::studio
