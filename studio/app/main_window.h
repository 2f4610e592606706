// The studio's main window. In this first version: menus, a log of what was opened and the facts
// core reports about each file; the 3D viewports arrive with the studio issues.
#pragma once

#include <QMainWindow>

class QPlainTextEdit;
class QMenu;
class QAction;

namespace mrc::studio {

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);

    // Loads files through core and logs their facts (or the error). Returns how many loaded.
    int openFiles(const QStringList& paths);
    QString logText() const;

protected:
    void changeEvent(QEvent* event) override;

private:
    void createMenus();
    void retranslate();
    void showOpenDialog();
    void showAbout();

    QPlainTextEdit* log_ = nullptr;
    QMenu* file_menu_ = nullptr;
    QMenu* help_menu_ = nullptr;
    QAction* open_action_ = nullptr;
    QAction* quit_action_ = nullptr;
    QAction* about_action_ = nullptr;
};

}  // namespace mrc::studio
