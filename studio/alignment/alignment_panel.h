// Manual alignment when automatic registration fails: point pairs picked on the source and the
// target (double-click in the viewports; side by side helps), solved with Umeyama (rigid or with
// scale) with the residual of each pair; nudges by a step along or about each axis; and move
// handles in the viewport. Every change goes through the window's undo stack.
#pragma once

#include "mrc/model/transform.h"

#include <QWidget>

#include <vtkSmartPointer.h>

#include <Eigen/Core>

#include <optional>
#include <vector>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QTableWidget;
class QGroupBox;
class vtkActor;
class vtkBoxWidget2;
class vtkObject;

namespace mrc::studio {

class MainWindow;

class AlignmentPanel : public QWidget {
    Q_OBJECT
public:
    explicit AlignmentPanel(MainWindow* window, QWidget* parent = nullptr);

    void setAssets(int source, int target);  // which asset moves, and onto which
    int source() const { return source_; }
    int target() const { return target_; }

    // A picked world point: it completes the open pair (source first, then target).
    void addPickedPoint(const Eigen::Vector3d& world_m);
    // A pair in the assets' own frames (for scripts and tests).
    void addPair(const Eigen::Vector3d& source_m, const Eigen::Vector3d& target_m);
    void clearPairs();
    std::size_t pairCount() const;
    // All pairs, the open one too (for the project), and back.
    using PointPair = std::pair<std::optional<Eigen::Vector3d>, std::optional<Eigen::Vector3d>>;
    std::vector<PointPair> pairs() const;
    void setPairs(const std::vector<PointPair>& pairs);

    // Umeyama on the complete pairs: source-to-target (own frames); nullopt with a message when
    // there are fewer than 3 or they are collinear.
    std::optional<Transform> solve();
    const std::vector<double>& pairResidualsM() const { return residuals_m_; }
    bool apply();  // solve and move the source, undoably
    void nudge(int axis, double sign, bool rotate);  // one step along / about world axis 0, 1, 2
    QCheckBox* withScale() const { return with_scale_; }
    QDoubleSpinBox* stepSize() const { return step_m_; }
    QDoubleSpinBox* stepAngle() const { return step_deg_; }
    // Handles in the viewport around the source: drag a face to move it, a corner... the box's
    // rotation handles to turn it; a finished drag is one undoable step.
    void setHandlesShown(bool on);
    bool handlesShown() const;
    vtkBoxWidget2* handles() const;

    // "Next: a point on the source (NAME)" or the target's: what the next double-click picks.
    QString nextPickText() const;
    // After a placement changed: the markers follow, and the fit at the pose now is measured.
    void refreshMarkers() {
        updateMarkers();
        updateFit();
    }
    // The live fit of the source to the target at their placements now (2 000 source points):
    // "42.0 % within 5 cm, median 3.1 cm"; "" when there is nothing to measure.
    QString fitText() const;

signals:
    void message(const QString& text);
    void pairsChanged();  // picked, added, removed or cleared: work the project keeps

protected:
    void changeEvent(QEvent* event) override;

private:
    void placeHandles();
    void updateMarkers();  // a dot at each picked point (orange: source, blue: target), where it is now
    void updateFit();      // while the panel is shown: the fit label
    void onHandlesDragged(vtkObject*, unsigned long, void*);

    struct Pair {
        std::optional<Eigen::Vector3d> source, target;  // own frames
    };
    void retranslate();
    void refreshTable();

    MainWindow* window_;
    int source_ = -1, target_ = -1;
    std::vector<Pair> pairs_;
    std::vector<double> residuals_m_;
    QLabel* help_ = nullptr;
    QLabel* assets_label_ = nullptr;
    QTableWidget* table_ = nullptr;
    QCheckBox* with_scale_ = nullptr;
    QPushButton* solve_ = nullptr;
    QPushButton* clear_ = nullptr;
    QPushButton* remove_last_ = nullptr;
    QLabel* solution_ = nullptr;
    QGroupBox* nudge_box_ = nullptr;
    QLabel* step_label_ = nullptr;
    QDoubleSpinBox* step_m_ = nullptr;
    QDoubleSpinBox* step_deg_ = nullptr;
    std::vector<QPushButton*> nudge_buttons_;
    QCheckBox* show_handles_ = nullptr;
    vtkSmartPointer<vtkBoxWidget2> handles_;
    vtkSmartPointer<vtkActor> markers_;
    QLabel* next_ = nullptr;  // which cloud the next double-click picks on
    QLabel* fit_ = nullptr;
    Transform placement_at_handles_;  // the source's placement when the handles were placed
};

}  // namespace mrc::studio
