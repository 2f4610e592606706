// The study's plan, edited: conditions, rooms (each a studio project), participants, the order
// design (Latin square, Williams, or an order file), the questionnaires and their scales. Makes a
// new study file, or applies changes to the open one (participants added keep their orders; those
// already there keep theirs, so their answers keep their meaning).
#pragma once

#include "mrc/study/plan.h"

#include <QWidget>

#include <optional>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace mrc::studio {

class PlanEditor : public QWidget {
    Q_OBJECT
public:
    explicit PlanEditor(QWidget* parent = nullptr);
    void setPlan(const study::StudyPlan& plan);  // the open study's
    void setCurrentProject(const QString& project_path, const QStringList& reconstruction_files);  // for "Add the open project"
    // The plan the fields describe, checked (orders made); nullopt with the problems said.
    std::optional<study::StudyPlan> makePlan(QString* problems) const;
    void showOrders(const study::StudyPlan& plan);

    QLineEdit* conditionsEdit() const { return conditions_; }
    QTableWidget* roomsTable() const { return rooms_; }
    QSpinBox* participantsSpin() const { return participants_; }
    QComboBox* designCombo() const { return design_; }
    QTableWidget* ordersTable() const { return orders_; }
    void retranslate();

signals:
    void createRequested();  // "Save as new study..."
    void applyRequested();   // "Apply to the open study"

private:
    void addRoom(const QString& name, const QString& project);
    QLineEdit *name_ = nullptr, *conditions_ = nullptr, *order_file_ = nullptr;
    QTableWidget *rooms_ = nullptr, *orders_ = nullptr;
    QSpinBox* participants_ = nullptr;
    QComboBox *design_ = nullptr, *tlx_scale_ = nullptr, *umux_scale_ = nullptr;
    QCheckBox *tlx_weights_ = nullptr, *headset_rates_ = nullptr, *visual_ = nullptr, *alignment_ = nullptr, *tlx_ = nullptr, *ssq_ = nullptr,
              *umux_ = nullptr;
    QPushButton *add_room_ = nullptr, *add_project_ = nullptr, *remove_room_ = nullptr, *from_project_ = nullptr, *preview_ = nullptr,
                *create_ = nullptr, *apply_ = nullptr, *browse_order_ = nullptr;
    QLabel *problems_ = nullptr;
    QString project_path_;
    QStringList project_files_;
    std::optional<study::StudyPlan> open_plan_;
    std::vector<QLabel*> labels_;
};

}  // namespace mrc::studio
