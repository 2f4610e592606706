// MainWindow's frame: the main toolbar, View > Panels, the window's size and dock layout kept
// between sessions, and closing that asks to save.
#include "app/main_window.h"

#include "app/headset_launcher.h"
#include "viewport/headset_mirror.h"
#include "viewport/vtk_viewport.h"

#include "registration/registration_panel.h"

#include <QAction>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFile>
#include <QGuiApplication>
#include <QMenu>
#include <QMenuBar>
#include <QPlainTextEdit>
#include <QStatusBar>
#include <QMessageBox>
#include <QScreen>
#include <QSettings>
#include <QStatusBar>
#include <QStyle>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>

namespace mrc::studio {
namespace {
constexpr int kLayoutVersion = 1;  // bump when the docks change, so an old saved state is not restored onto new ones
}

void MainWindow::createToolBar() {
    main_toolbar_ = addToolBar(QString());
    main_toolbar_->setObjectName("main_toolbar");
    main_toolbar_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    open_action_->setIcon(style()->standardIcon(QStyle::SP_DialogOpenButton));
    save_project_action_->setIcon(style()->standardIcon(QStyle::SP_DialogSaveButton));
    main_toolbar_->addAction(open_action_);
    main_toolbar_->addAction(save_project_action_);
    main_toolbar_->addSeparator();
    register_action_ = main_toolbar_->addAction(style()->standardIcon(QStyle::SP_MediaPlay), QString(), this, [this] {
        showRegistrationPanel();
        registration_panel_->run();  // says in the panel what is missing (a source, a target)
    });
    report_action_ = main_toolbar_->addAction(style()->standardIcon(QStyle::SP_FileDialogDetailedView), QString(), this, [this] {
        const int run = registration_panel_->selectedRun() >= 0 ? registration_panel_->selectedRun()
                                                                : static_cast<int>(registration_panel_->runs().size()) - 1;
        if (run < 0) {
            statusBar()->showMessage(tr("Register first: the report is of a registration"), 5000);
            return;
        }
        showReportDialog(run);
    });
    headset_action_ = main_toolbar_->addAction(style()->standardIcon(QStyle::SP_DesktopIcon), QString(), this, &MainWindow::openInHeadset);
    headset_launcher_ = new HeadsetLauncher(this);
    connect(headset_launcher_, &HeadsetLauncher::stateChanged, this, [this] {
        statusBar()->showMessage(headset_launcher_->message());  // stays until the next state
        log_->appendPlainText(headset_launcher_->message());
        retranslate();  // the button reads Stop while a session runs
        if (!headset_launcher_->isActive() && headset_mirror_) {
            headset_mirror_->hide();
            viewport_->update();
        }
        if (!headset_launcher_->isActive() && !headset_temp_project_.isEmpty()) {
            QFile::remove(headset_temp_project_);
            headset_temp_project_.clear();
        }
    });
    connect(headset_launcher_, &HeadsetLauncher::sessionEvent, this, &MainWindow::mirrorHeadset);
    connect(headset_launcher_, &HeadsetLauncher::sessionEvent, this, &MainWindow::headsetViewpointEvent);
    viewpoint_action_ = new QAction(this);
    viewpoint_action_->setObjectName("viewpoint_action");
    viewpoint_action_->setEnabled(false);
    connect(viewpoint_action_, &QAction::triggered, this, [this] { headset_launcher_->sendCommand({{"command", "viewpoint"}}); });
    file_menu_->insertAction(quit_action_, headset_action_);
    file_menu_->insertAction(quit_action_, viewpoint_action_);
    file_menu_->insertSeparator(quit_action_);
    // Undo and Redo with short names: the stack's own actions read "Undo Apply registration 1", and
    // in German a toolbar button that long was cut at both ends. The step they take is the tooltip.
    main_toolbar_->addSeparator();
    toolbar_undo_ = main_toolbar_->addAction(QString(), undo_stack_, &QUndoStack::undo);
    toolbar_redo_ = main_toolbar_->addAction(QString(), undo_stack_, &QUndoStack::redo);
    const auto follow = [this] {
        toolbar_undo_->setEnabled(undo_stack_->canUndo());
        toolbar_undo_->setToolTip(undo_action_->text());
        toolbar_redo_->setEnabled(undo_stack_->canRedo());
        toolbar_redo_->setToolTip(redo_action_->text());
    };
    // After the stack's own actions, which were connected first (createMenus), have their new text.
    connect(undo_stack_, &QUndoStack::canUndoChanged, this, follow);
    connect(undo_stack_, &QUndoStack::canRedoChanged, this, follow);
    connect(undo_stack_, &QUndoStack::undoTextChanged, this, follow);
    connect(undo_stack_, &QUndoStack::redoTextChanged, this, follow);
    follow();

    // View > Panels: every dock, so a closed one comes back (the dock area's context menu, which
    // QMainWindow builds from the same toggle actions, lists them too).
    panels_menu_ = view_menu_->addMenu(QString());
    for (QDockWidget* dock : {scene_dock_, properties_dock_, filter_dock_, registration_dock_, alignment_dock_, log_dock_})
        panels_menu_->addAction(dock->toggleViewAction());
    panels_menu_->addAction(main_toolbar_->toggleViewAction());
}

void MainWindow::restoreLayout() {
    const QSettings settings;
    if (settings.value("window/layout_version").toInt() == kLayoutVersion && restoreGeometry(settings.value("window/geometry").toByteArray())) {
        restoreState(settings.value("window/state").toByteArray(), kLayoutVersion);
        return;
    }
    // First start: the docks at widths that leave the 3D view most of the window.
    const QScreen* screen = QGuiApplication::primaryScreen();
    const QSize available = screen ? screen->availableGeometry().size() : QSize(1920, 1080);
    resize(std::min(1680, available.width()), std::min(1050, available.height()));
    // Dock sizes take once the window is laid out: after the first show.
    QTimer::singleShot(0, this, [this] {
        resizeDocks({scene_dock_, filter_dock_}, {300, 380}, Qt::Horizontal);
        resizeDocks({log_dock_}, {110}, Qt::Vertical);
    });
    if (available.width() < 1920) setWindowState(windowState() | Qt::WindowMaximized);  // a laptop: every pixel
}

void MainWindow::saveLayout() const {
    QSettings settings;
    settings.setValue("window/layout_version", kLayoutVersion);
    settings.setValue("window/geometry", saveGeometry());
    settings.setValue("window/state", saveState(kLayoutVersion));
}

bool MainWindow::maybeSave() {
    if (!modified_ || assets_.empty() || !confirm_close_) return true;
    autosaveNow();  // kept until the user has answered: a crash in the dialog loses nothing
    QMessageBox box(QMessageBox::Warning, tr("Unsaved changes"),
                    project_path_.isEmpty() ? tr("This session has changes that are in no project. Save them as a project?")
                                            : tr("Save the changes to %1?").arg(project_path_),
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
    box.setObjectName("save_question");
    box.setDefaultButton(QMessageBox::Save);
    switch (box.exec()) {
        case QMessageBox::Save:
            save_project_action_->trigger();  // asks for a name when there is none yet
            return !modified_;                // cancelled or failed: stay open
        case QMessageBox::Discard: return true;
        default: return false;
    }
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    saveLayout();
    event->accept();
}

}  // namespace mrc::studio
