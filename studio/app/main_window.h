// The studio's main window: the 3D viewport in the centre, a log dock with what was opened and the
// facts core reports about each file, menus. (Scene tree, properties and filters follow.)
#pragma once

#include <QMainWindow>

class QPlainTextEdit;
class QDockWidget;
class QMenu;
class QAction;

namespace mrc::studio {

class VtkViewport;
class FilterPanel;
class SplatProp;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);

    // Loads files through core and logs their facts (or the error). Returns how many loaded.
    int openFiles(const QStringList& paths);
    QString logText() const;
    VtkViewport* viewport() const { return viewport_; }
    FilterPanel* filterPanel() const { return filter_panel_; }

protected:
    void changeEvent(QEvent* event) override;

private:
    void createMenus();
    void retranslate();
    void showOpenDialog();
    void showAbout();

    VtkViewport* viewport_ = nullptr;
    QDockWidget* log_dock_ = nullptr;
    QDockWidget* filter_dock_ = nullptr;
    FilterPanel* filter_panel_ = nullptr;
    SplatProp* filtered_prop_ = nullptr;  // the reconstruction the Filters panel acts on
    QPlainTextEdit* log_ = nullptr;
    QMenu* file_menu_ = nullptr;
    QMenu* help_menu_ = nullptr;
    QAction* open_action_ = nullptr;
    QAction* quit_action_ = nullptr;
    QAction* about_action_ = nullptr;
};

}  // namespace mrc::studio
