#include "study/plan_editor.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

namespace mrc::studio {

namespace {

std::vector<std::string> splitNames(const QString& text) {
    std::vector<std::string> names;
    for (const QString& part : text.split(',', Qt::SkipEmptyParts))
        if (!part.trimmed().isEmpty()) names.push_back(part.trimmed().toStdString());
    return names;
}

}  // namespace

PlanEditor::PlanEditor(QWidget* parent) : QWidget(parent) {
    setObjectName("plan_editor");
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    auto label = [&] {
        auto* l = new QLabel;
        labels_.push_back(l);
        return l;
    };
    name_ = new QLineEdit("study");
    name_->setObjectName("plan_name");
    form->addRow(label(), name_);
    auto* conditions_row = new QHBoxLayout;
    conditions_ = new QLineEdit;
    conditions_->setObjectName("plan_conditions");
    from_project_ = new QPushButton;
    conditions_row->addWidget(conditions_, 1);
    conditions_row->addWidget(from_project_);
    form->addRow(label(), conditions_row);
    rooms_ = new QTableWidget(0, 2);
    rooms_->setObjectName("plan_rooms");
    rooms_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
    rooms_->setMaximumHeight(130);
    auto* room_buttons = new QHBoxLayout;
    add_project_ = new QPushButton;
    add_room_ = new QPushButton;
    remove_room_ = new QPushButton;
    room_buttons->addWidget(add_project_);
    room_buttons->addWidget(add_room_);
    room_buttons->addWidget(remove_room_);
    room_buttons->addStretch();
    auto* rooms_box = new QVBoxLayout;
    rooms_box->addWidget(rooms_);
    rooms_box->addLayout(room_buttons);
    form->addRow(label(), rooms_box);
    participants_ = new QSpinBox;
    participants_->setObjectName("plan_participants");
    participants_->setRange(1, 999);
    participants_->setValue(10);
    form->addRow(label(), participants_);
    design_ = new QComboBox;
    design_->setObjectName("plan_design");
    design_->addItem(QString(), "latin");
    design_->addItem(QString(), "williams");
    design_->addItem(QString(), "order_file");
    form->addRow(label(), design_);
    auto* order_row = new QHBoxLayout;
    order_file_ = new QLineEdit;
    browse_order_ = new QPushButton;
    order_row->addWidget(order_file_, 1);
    order_row->addWidget(browse_order_);
    form->addRow(label(), order_row);
    auto* q = new QVBoxLayout;
    visual_ = new QCheckBox;
    alignment_ = new QCheckBox;
    tlx_ = new QCheckBox;
    ssq_ = new QCheckBox;
    umux_ = new QCheckBox;
    tlx_weights_ = new QCheckBox;
    headset_rates_ = new QCheckBox;
    headset_rates_->setObjectName("plan_headset_rates");
    for (QCheckBox* box : {visual_, alignment_, tlx_, ssq_, umux_}) box->setChecked(true);
    tlx_scale_ = new QComboBox;
    tlx_scale_->addItem("0-10", "paper");
    tlx_scale_->addItem("0-100", "standard");
    umux_scale_ = new QComboBox;
    umux_scale_->addItem("1-5", "paper");
    umux_scale_->addItem("1-7", "standard");
    q->addWidget(visual_);
    q->addWidget(alignment_);
    auto* tlx_row = new QHBoxLayout;
    tlx_row->addWidget(tlx_);
    tlx_row->addWidget(tlx_scale_);
    tlx_row->addWidget(tlx_weights_);
    tlx_row->addStretch();
    q->addLayout(tlx_row);
    q->addWidget(ssq_);
    auto* umux_row = new QHBoxLayout;
    umux_row->addWidget(umux_);
    umux_row->addWidget(umux_scale_);
    umux_row->addStretch();
    q->addLayout(umux_row);
    q->addWidget(headset_rates_);
    form->addRow(label(), q);
    layout->addLayout(form);
    auto* buttons = new QHBoxLayout;
    preview_ = new QPushButton;
    preview_->setObjectName("plan_preview");
    create_ = new QPushButton;
    create_->setObjectName("plan_create");
    apply_ = new QPushButton;
    apply_->setObjectName("plan_apply");
    apply_->setEnabled(false);
    buttons->addWidget(preview_);
    buttons->addStretch();
    buttons->addWidget(apply_);
    buttons->addWidget(create_);
    layout->addLayout(buttons);
    problems_ = new QLabel;
    problems_->setObjectName("plan_problems");
    problems_->setWordWrap(true);
    problems_->setStyleSheet("color: #b71c1c");
    layout->addWidget(problems_);
    orders_ = new QTableWidget;
    orders_->setObjectName("plan_orders");
    orders_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    layout->addWidget(orders_, 1);

    connect(from_project_, &QPushButton::clicked, this, [this] {
        QStringList names;
        for (const QString& f : project_files_) names << QFileInfo(f).completeBaseName();
        conditions_->setText(names.join(", "));
    });
    connect(add_project_, &QPushButton::clicked, this, [this] {
        if (!project_path_.isEmpty()) addRoom(QFileInfo(project_path_).completeBaseName(), project_path_);
    });
    connect(add_room_, &QPushButton::clicked, this, [this] {
        const QString file = QFileDialog::getOpenFileName(this, tr("A room's project"), QString(), tr("MR-Compare projects (*.mrcproj)"));
        if (!file.isEmpty()) addRoom(QFileInfo(file).completeBaseName(), file);
    });
    connect(remove_room_, &QPushButton::clicked, this, [this] {
        if (rooms_->currentRow() >= 0) rooms_->removeRow(rooms_->currentRow());
    });
    connect(browse_order_, &QPushButton::clicked, this, [this] {
        const QString file = QFileDialog::getOpenFileName(this, tr("Order file"), QString(), tr("CSV (*.csv *.txt)"));
        if (!file.isEmpty()) {
            order_file_->setText(file);
            design_->setCurrentIndex(design_->findData("order_file"));
        }
    });
    connect(preview_, &QPushButton::clicked, this, [this] {
        QString problems;
        if (auto plan = makePlan(&problems)) showOrders(*plan);
    });
    connect(create_, &QPushButton::clicked, this, &PlanEditor::createRequested);
    connect(apply_, &QPushButton::clicked, this, &PlanEditor::applyRequested);
    retranslate();
}

void PlanEditor::retranslate() {
    const QStringList texts = {tr("Name"), tr("Conditions"), tr("Rooms"), tr("Participants"), tr("Order"), tr("Order file"), tr("Questionnaires")};
    for (std::size_t k = 0; k < labels_.size() && k < static_cast<std::size_t>(texts.size()); ++k) labels_[k]->setText(texts[static_cast<int>(k)]);
    conditions_->setPlaceholderText(tr("the methods compared, comma-separated: splatfacto, mcmc, postshot"));
    from_project_->setText(tr("From the open project"));
    from_project_->setToolTip(tr("One condition per reconstruction of the open project, named after its file"));
    rooms_->setHorizontalHeaderLabels({tr("Room"), tr("Project (its assets are the conditions' reconstructions)")});
    add_project_->setText(tr("Add the open project"));
    add_room_->setText(tr("Add a project..."));
    remove_room_->setText(tr("Remove"));
    design_->setItemText(0, tr("Latin square (the paper's)"));
    design_->setItemText(1, tr("Williams design (balanced for carry-over)"));
    design_->setItemText(2, tr("From an order file"));
    order_file_->setPlaceholderText(tr("CSV: participant,room,conditions (names, or letters such as ABECD)"));
    browse_order_->setText(tr("Browse..."));
    visual_->setText(tr("Visual consistency (8 items, 7 points, per reconstruction)"));
    alignment_->setText(tr("Perceived alignment (4 items, 5 points, per reconstruction)"));
    tlx_->setText(tr("NASA-TLX after each room"));
    tlx_weights_->setText(tr("with the 15 pairwise weights"));
    ssq_->setText(tr("SSQ after each room (16 items, 0-3)"));
    umux_->setText(tr("UMUX-LITE after each room"));
    headset_rates_->setText(tr("The participant also rates the reconstructions in the headset (else the experimenter enters them)"));
    preview_->setText(tr("Preview orders"));
    create_->setText(tr("Save as new study..."));
    apply_->setText(tr("Apply to the open study"));
    apply_->setToolTip(tr("Participants already in the study keep their orders; new ones get the design's next orders"));
}

void PlanEditor::addRoom(const QString& name, const QString& project) {
    const int row = rooms_->rowCount();
    rooms_->insertRow(row);
    rooms_->setItem(row, 0, new QTableWidgetItem(name));
    rooms_->setItem(row, 1, new QTableWidgetItem(project));
}

void PlanEditor::setCurrentProject(const QString& project_path, const QStringList& reconstruction_files) {
    project_path_ = project_path;
    project_files_ = reconstruction_files;
    add_project_->setEnabled(!project_path.isEmpty());
    from_project_->setEnabled(!reconstruction_files.isEmpty());
}

void PlanEditor::setPlan(const study::StudyPlan& plan) {
    open_plan_ = plan;
    apply_->setEnabled(true);
    name_->setText(QString::fromStdString(plan.name));
    QStringList conditions;
    for (const auto& c : plan.conditions) conditions << QString::fromStdString(c);
    conditions_->setText(conditions.join(", "));
    rooms_->setRowCount(0);
    for (const auto& r : plan.rooms) addRoom(QString::fromStdString(r.id), QString::fromStdString(r.project));
    participants_->setValue(static_cast<int>(plan.participants.size()));
    design_->setCurrentIndex(std::max(0, design_->findData(QString::fromStdString(plan.design))));
    std::map<std::string, std::string> variants;
    for (const auto& q : plan.questionnaires) variants[q.id] = q.variant;
    visual_->setChecked(variants.count("visual_consistency"));
    alignment_->setChecked(variants.count("alignment"));
    tlx_->setChecked(variants.count("nasa_tlx"));
    tlx_weights_->setChecked(variants.count("nasa_tlx_weights"));
    ssq_->setChecked(variants.count("ssq"));
    umux_->setChecked(variants.count("umux_lite"));
    if (variants.count("nasa_tlx")) tlx_scale_->setCurrentIndex(std::max(0, tlx_scale_->findData(QString::fromStdString(variants["nasa_tlx"]))));
    if (variants.count("umux_lite")) umux_scale_->setCurrentIndex(std::max(0, umux_scale_->findData(QString::fromStdString(variants["umux_lite"]))));
    headset_rates_->setChecked(plan.headset_rates_reconstructions);
    showOrders(plan);
}

std::optional<study::StudyPlan> PlanEditor::makePlan(QString* problems) const {
    study::PlanRequest request;
    request.name = name_->text().trimmed().toStdString();
    request.conditions = splitNames(conditions_->text());
    for (int r = 0; r < rooms_->rowCount(); ++r) {
        const QString name = rooms_->item(r, 0) ? rooms_->item(r, 0)->text().trimmed() : QString();
        const QString project = rooms_->item(r, 1) ? rooms_->item(r, 1)->text().trimmed() : QString();
        study::RoomRequest room{name.toStdString(), project.toStdString(), {}};
        // Assets the open study already maps keep their mapping.
        if (open_plan_)
            if (const auto* old = open_plan_->room(room.id); old && old->project == room.project) room.assets = old->assets;
        request.rooms.push_back(room);
    }
    request.participants = participants_->value();
    request.design = design_->currentData().toString().toStdString();
    if (request.design == "order_file") request.order_file = order_file_->text().trimmed().toStdString();
    request.questionnaires.clear();
    if (visual_->isChecked()) request.questionnaires.push_back({"visual_consistency", ""});
    if (alignment_->isChecked()) request.questionnaires.push_back({"alignment", ""});
    if (tlx_->isChecked()) request.questionnaires.push_back({"nasa_tlx", tlx_scale_->currentData().toString().toStdString()});
    if (tlx_->isChecked() && tlx_weights_->isChecked()) request.questionnaires.push_back({"nasa_tlx_weights", ""});
    if (ssq_->isChecked()) request.questionnaires.push_back({"ssq", ""});
    if (umux_->isChecked()) request.questionnaires.push_back({"umux_lite", umux_scale_->currentData().toString().toStdString()});
    request.headset_rates_reconstructions = headset_rates_->isChecked();
    if (request.design == "order_file" && request.order_file.empty()) {
        *problems = tr("Choose the order file");
        problems_->setText(*problems);
        return std::nullopt;
    }
    try {
        if (request.design == "order_file") request.participants = 0;
        study::StudyPlan plan = study::makePlan(request);
        // Participants already in the open study keep the orders they were given.
        if (open_plan_)
            for (auto& p : plan.participants)
                if (const auto* old = open_plan_->participant(p.id)) p.visits = old->visits;
        problems_->clear();
        return plan;
    } catch (const std::exception& e) {
        *problems = QString::fromUtf8(e.what());
        problems_->setText(*problems);
        return std::nullopt;
    }
}

void PlanEditor::showOrders(const study::StudyPlan& plan) {
    orders_->clear();
    orders_->setRowCount(static_cast<int>(plan.participants.size()));
    const int visits = plan.participants.empty() ? 0 : static_cast<int>(plan.participants[0].visits.size());
    orders_->setColumnCount(visits);
    QStringList header, rows;
    for (int k = 0; k < visits; ++k) header << tr("Room %1").arg(k + 1);
    orders_->setHorizontalHeaderLabels(header);
    for (std::size_t p = 0; p < plan.participants.size(); ++p) {
        rows << QString::fromStdString(plan.participants[p].id);
        for (std::size_t k = 0; k < plan.participants[p].visits.size() && static_cast<int>(k) < visits; ++k) {
            const auto& v = plan.participants[p].visits[k];
            QStringList names;
            for (const auto& c : v.conditions) names << QString::fromStdString(c);
            orders_->setItem(static_cast<int>(p), static_cast<int>(k),
                             new QTableWidgetItem(QStringLiteral("%1: %2").arg(QString::fromStdString(v.room), names.join(QStringLiteral(" \u2192 ")))));
        }
    }
    orders_->setVerticalHeaderLabels(rows);
    orders_->resizeColumnsToContents();
}

}  // namespace mrc::studio
