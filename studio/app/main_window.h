// The studio's main window: the 3D viewport in the centre, a log dock with what was opened and the
// facts core reports about each file, menus. (Scene tree, properties and filters follow.)
#pragma once

#include "mrc/io/load.h"
#include "project/project_file.h"
#include "scene/studio_asset.h"

#include <memory>
#include <optional>

#include <QMainWindow>

#include <map>

class QPlainTextEdit;
class QDockWidget;
class QMenu;
class QAction;
class QJsonObject;
class QCloseEvent;
class QToolBar;
class QDragEnterEvent;
class QDropEvent;
class QProgressBar;
class QSplitter;
class QPushButton;
class QUndoStack;
class QTimer;

namespace mrc::studio {

class VtkViewport;
class FilterPanel;
class SceneTree;
class SplatProp;
class AssetPanel;
class RegionWidgets;
class RegistrationPanel;
class HeadsetLauncher;
class HeadsetMirror;
class ResultView;
class AlignmentPanel;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    // Loads files through core now and logs their facts (or the error); returns how many loaded.
    // For scripts and tests; the menu, drag and drop and the command line use openInBackground.
    int openFiles(const QStringList& paths);
    // Loads on a worker thread with progress and a cancel button in the status bar.
    void openInBackground(const QStringList& paths);
    bool isLoading() const;
    void cancelLoading();
    QStringList recentFiles() const;
    // Places the file, when it is opened, by this transform (e.g. a registration result).
    void setPlacement(const QString& path, const Transform& transform);
    QString logText() const;
    VtkViewport* viewport() const { return viewport_; }
    VtkViewport* secondViewport() const { return second_viewport_; }
    // Juxtaposition: reconstructions on the left, scans on the right, one camera for both.
    void setSideBySide(bool on);
    bool sideBySide() const { return side_by_side_; }
    FilterPanel* filterPanel() const { return filter_panel_; }
    SceneTree* sceneTree() const { return scene_tree_; }
    const std::vector<StudioAsset>& assets() const { return assets_; }
    QString propertiesText() const;
    AssetPanel* assetPanel() const { return asset_panel_; }
    RegionWidgets* regionWidgets() const { return region_widgets_; }
    RegistrationPanel* registrationPanel() const { return registration_panel_; }
    void showRegistrationPanel();  // raises its dock
    ResultView* resultView() const { return result_view_; }
    // Writes the run's transform files (and the moved source) without a dialog; returns the paths.
    QStringList exportRunTo(int run, const QString& json_path, bool write_aligned_source);
    // Places an asset by a transform file (a result document or a 4x4 text); false and a logged
    // error when the file is no transform.
    bool importTransform(int asset, const QString& path);
    // The run's report as HTML (pictures beside it) and, when `pdf_path` is given, PDF; false and
    // a logged error on failure.
    bool writeReport(int run, const QString& html_path, const QString& pdf_path);
    // Moves an asset as a user's step: undoable (Edit > Undo); `merge_key` merges consecutive steps.
    void moveAsset(int asset, const Transform& placement, const QString& description, int merge_key = 0);
    QUndoStack* undoStack() const { return undo_stack_; }
    AlignmentPanel* alignmentPanel() const { return alignment_panel_; }

    // Projects (.mrcproj): false and a logged error when it fails; the window is unchanged then.
    ProjectState projectState() const;
    bool saveProject(const QString& path);
    bool openProject(const QString& path);  // into an empty window
    void openProjectInAWindow(const QString& path);  // this one when empty, else a new one
    QString projectPath() const { return project_path_; }
    bool isModified() const { return modified_; }
    // Autosave: every `interval_ms` while modified, to DIR/autosave-<pid>.mrcproj (removed on a
    // clean close). Sessions that died leave theirs behind: recoverableSessions() lists them.
    void setAutosave(int interval_ms, const QString& directory);
    QString autosavePath() const;
    bool autosaveNow();
    static QStringList recoverableSessions(const QString& directory);
    static QString defaultAutosaveDirectory();
    // After opening a recovered autosave: untitled and modified, so it is saved somewhere real.
    void markRecovered(const QString& autosave);
    // Moves an asset (e.g. by a registration result) and redraws.
    void setAssetPlacement(int index, const Transform& placement);
    // Takes the asset out of the scene as one undoable step; the registrations that used it go
    // with it and come back on undo.
    void removeAsset(int index);

    // Whether closing with unsaved changes asks to save (off for --screenshot and --quit-after runs).
    void setConfirmClose(bool on) { confirm_close_ = on; }
    // Open in headset (main_window_headset.cpp): saves the state (a temporary project when none is
    // saved), starts mrcompare-xr on it, or stops the running one. Without an active OpenXR
    // runtime it offers the headset simulator; tests answer that question here instead.
    void openInHeadset();
    // Study > Study and experimenter console; with a file, that study open in it.
    class StudyWindow* showStudyWindow(const QString& study_path = {});
    // Study > Evaluate...: the objective evaluation of the project's reconstructions (EvaluationDialog).
    class EvaluationDialog* showEvaluationDialog();
    HeadsetLauncher* headsetLauncher() const { return headset_launcher_; }
    QAction* headsetAction() const { return headset_action_; }
    // File > Capture evaluation viewpoint: asks the running session for one (viewpoint_capture.h),
    // into viewpointsFile(): beside the saved project, else in the studio's data folder.
    QAction* viewpointAction() const { return viewpoint_action_; }
    QString viewpointsFile() const;
    void setHeadsetSimulatorAnswer(std::optional<bool> answer) { headset_simulator_answer_ = answer; }
    HeadsetMirror* headsetMirror() const { return headset_mirror_.get(); }  // the session in the 3D view
    // With unsaved changes: asks Save / Discard / Cancel (the autosave is written first and kept
    // until the answer); true when the window may close.
    bool maybeSave();
    QToolBar* mainToolBar() const { return main_toolbar_; }
    QMenu* panelsMenu() const { return panels_menu_; }
    // The window's size, place and dock layout as the last session left them (QSettings); the
    // first time a size that leaves the 3D view most of the window.
    void restoreLayout();
    void saveLayout() const;

protected:
    void changeEvent(QEvent* event) override;
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void createMenus();
    void createToolBar();  // after createMenus: it reuses the menus' actions
    void retranslate();
    void showOpenDialog();
    void showAbout();
    // Into the scene and the viewport; `description` as AssetFacts::text gives it.
    bool addLoaded(const QString& path, io::LoadResult& result, const QString& description);
    // Recent files and projects (File > Open Recent), and the folder the file dialogs open in.
    void rememberRecent(const QString& path);
    static QString lastFolder();
    static void rememberFolder(const QString& path);
    static QString documentationFolder();  // "" when not found
    void rebuildRecentMenu();
    void selectAsset(int index);
    void placeProps(StudioAsset& asset);  // in which viewport(s) its props belong now
    void makeProps(StudioAsset& asset);   // (re)makes its props with its appearance and placement
    void reloadAsset(int index, const plugin::ParameterValues& options);
    void updateViewports();
    void showExportDialog(int run);
    void showReportDialog(int run);
    void markModified();
    void reportError(const QString& message);  // in the log and, for a while, the status bar
    void updateTitle();
    // What removeAsset took out, to put back on undo.
    struct RemovedAsset {
        int index = -1;
        StudioAsset asset;
        bool visible = true;
        std::vector<std::pair<int, std::shared_ptr<RegistrationRun>>> runs;  // at their places in the list
    };
    RemovedAsset takeAsset(int index);
    void restoreAsset(const RemovedAsset& removed);
    void rebuildSceneTree(int select);

    VtkViewport* viewport_ = nullptr;
    VtkViewport* second_viewport_ = nullptr;
    QSplitter* views_ = nullptr;
    bool side_by_side_ = false;
    QAction* side_by_side_action_ = nullptr;
    QDockWidget* log_dock_ = nullptr;
    QDockWidget* filter_dock_ = nullptr;
    QDockWidget* scene_dock_ = nullptr;
    QDockWidget* properties_dock_ = nullptr;
    SceneTree* scene_tree_ = nullptr;
    AssetPanel* asset_panel_ = nullptr;
    std::map<QString, std::pair<int, plugin::ParameterValues>> pending_reloads_;  // path -> asset, options
    std::vector<StudioAsset> assets_;
    std::map<QString, Transform> placements_;
    QMenu* view_menu_ = nullptr;
    QAction* reset_view_action_ = nullptr;
    QAction* iso_view_action_ = nullptr;
    QAction* top_view_action_ = nullptr;
    QAction* front_view_action_ = nullptr;
    FilterPanel* filter_panel_ = nullptr;
    SplatProp* filtered_prop_ = nullptr;  // the reconstruction the Filters panel acts on
    int filtered_asset_ = -1;
    RegionWidgets* region_widgets_ = nullptr;  // its crop sphere and box in the viewport
    RegistrationPanel* registration_panel_ = nullptr;
    QDockWidget* registration_dock_ = nullptr;
    ResultView* result_view_ = nullptr;
    AlignmentPanel* alignment_panel_ = nullptr;
    QDockWidget* alignment_dock_ = nullptr;
    QUndoStack* undo_stack_ = nullptr;
    QString project_path_;
    bool modified_ = false, autosave_pending_ = false;
    QTimer* autosave_timer_ = nullptr;
    QString autosave_directory_;
    QAction* open_project_action_ = nullptr;
    QAction* save_project_action_ = nullptr;
    QAction* save_project_as_action_ = nullptr;
    QMenu* edit_menu_ = nullptr;
    QAction* undo_action_ = nullptr;
    QAction* redo_action_ = nullptr;
    QAction* toolbar_undo_ = nullptr;  // the toolbar's short-named Undo and Redo (createToolBar)
    QAction* toolbar_redo_ = nullptr;
    QPlainTextEdit* log_ = nullptr;
    QMenu* file_menu_ = nullptr;
    QMenu* help_menu_ = nullptr;
    QAction* open_action_ = nullptr;
    QAction* import_transform_action_ = nullptr;
    QMenu* recent_menu_ = nullptr;
    class AssetLoader* loader_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QPushButton* cancel_ = nullptr;
    bool first_view_pending_ = true;  // frame the view on the first asset
    QAction* quit_action_ = nullptr;
    QToolBar* main_toolbar_ = nullptr;
    QMenu* panels_menu_ = nullptr;
    QMenu* language_menu_ = nullptr;
    QAction* register_action_ = nullptr;
    QAction* report_action_ = nullptr;
    bool confirm_close_ = true;
    HeadsetLauncher* headset_launcher_ = nullptr;
    QAction* headset_action_ = nullptr;
    QAction* viewpoint_action_ = nullptr;
    std::optional<bool> headset_simulator_answer_;
    std::unique_ptr<HeadsetMirror> headset_mirror_;
    class StudyWindow* study_window_ = nullptr;
    QMenu* study_menu_ = nullptr;
    QAction* study_action_ = nullptr;
    QAction* evaluate_action_ = nullptr;
    class EvaluationDialog* evaluation_dialog_ = nullptr;
    QString headset_temp_project_;  // the temporary project a session runs on; removed when it ends
    void mirrorHeadset(const QJsonObject& event);
    int headsetScanAsset() const;
    void headsetViewpointEvent(const QJsonObject& event);  // the status bar follows a viewpoint's window  // index into assets_ of the session's scan, -1 when there is none
    bool applying_filter_undo_ = false;  // an undo or redo is putting filter settings back
    static constexpr int kFilterMergeId = 0x46000;  // + asset index
    QAction* about_action_ = nullptr;
    QAction* documentation_action_ = nullptr;
};

}  // namespace mrc::studio
