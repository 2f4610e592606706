// Evaluate… (the objective evaluation from the studio, docs/evaluation.md): one reconstruction of
// the project, placed where it is registered, rendered from the evaluation viewpoints (COLMAP
// cameras.txt / images.txt, a TUM trajectory with one pinhole camera, or the viewpoints captured in
// the headset with its screenshots as the images) and compared with the images of the same views
// (eval visual); optionally also the registration error at ArUco markers (eval aruco).
// The steps run as mrcompare child processes beside the studio, so the window stays responsive and the
// numbers are the command line's; the tables and the worst and best views are shown when they end.
#pragma once

#include <QDialog>
#include <QProcess>
#include <QStringList>

#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTextBrowser;

namespace mrc::studio {

class EvaluationDialog : public QDialog {
    Q_OBJECT
  public:
    struct Reconstruction {
        QString name, path;
        QString transform_json;    // {"matrix_row_major": ...}: its placement in the world
        QStringList read_options;  // name=value, as the studio read it
    };
    explicit EvaluationDialog(QWidget* parent = nullptr);

    void setReconstructions(const std::vector<Reconstruction>& reconstructions, int selected);
    // The fields, for the window's tests and for a user who types them.
    QLineEdit* camerasEdit() const { return cameras_; }
    QLineEdit* viewpointsEdit() const { return viewpoints_; }
    QLineEdit* imagesEdit() const { return images_; }
    QLineEdit* outputEdit() const { return output_; }
    QLineEdit* markerCameraEdit() const { return marker_camera_; }
    QDoubleSpinBox* markerSizeSpin() const { return marker_size_; }
    QLineEdit* dictionaryEdit() const { return dictionary_; }
    QLineEdit* trajectoryEdit() const { return trajectory_; }
    QLineEdit* intrinsicsEdit() const { return intrinsics_; }
    QLineEdit* sizeEdit() const { return size_; }
    QLineEdit* lpipsEdit() const { return lpips_; }
    QLineEdit* distsEdit() const { return dists_; }
    QLineEdit* headsetViewpointsEdit() const { return headset_viewpoints_; }
    QCheckBox* markersCheck() const { return markers_; }

    bool start();  // false, with the reason shown, when a field is missing or a run is going on
    bool running() const { return process_.state() != QProcess::NotRunning; }
    QString lastMessage() const { return last_message_; }
    QString tables() const;  // what the results view shows, as plain text

  signals:
    void finished(bool ok);

  protected:
    void changeEvent(QEvent* event) override;

  private:
    void retranslate();
    void say(const QString& text);
    void nextStep();
    void showResults();
    std::vector<Reconstruction> reconstructions_;
    QComboBox* reconstruction_ = nullptr;
    QLineEdit *cameras_ = nullptr, *viewpoints_ = nullptr, *images_ = nullptr, *output_ = nullptr,
              *marker_camera_ = nullptr, *dictionary_ = nullptr;
    QLineEdit *trajectory_ = nullptr, *intrinsics_ = nullptr, *size_ = nullptr, *lpips_ = nullptr, *dists_ = nullptr,
              *headset_viewpoints_ = nullptr;
    QCheckBox* markers_ = nullptr;
    QDoubleSpinBox* marker_size_ = nullptr;
    QPushButton *run_ = nullptr, *close_ = nullptr;
    QLabel *message_ = nullptr, *views_ = nullptr;
    std::vector<QLabel*> labels_;  // the fields' names, in order
    QTextBrowser* results_ = nullptr;
    QProcess process_;
    std::vector<QStringList> steps_;  // the mrcompare command lines still to run
    QStringList step_names_;
    QString last_message_, output_folder_, error_text_;
};

}  // namespace mrc::studio
