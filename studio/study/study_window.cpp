#include "study/study_window.h"

#include "study/experimenter_console.h"
#include "study/plan_editor.h"

#include "mrc/study/export.h"

#include <QEvent>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QTabWidget>
#include <QVBoxLayout>

namespace mrc::studio {

StudyWindow::StudyWindow(HeadsetLauncher* headset, QWidget* parent) : QWidget(parent, Qt::Window), headset_(headset) {
    setObjectName("study_window");
    auto* layout = new QVBoxLayout(this);
    auto* top = new QHBoxLayout;
    file_ = new QLabel;
    file_->setObjectName("study_file");
    open_ = new QPushButton;
    export_ = new QPushButton;
    export_->setObjectName("study_export");
    top->addWidget(file_, 1);
    top->addWidget(open_);
    top->addWidget(export_);
    layout->addLayout(top);
    tabs_ = new QTabWidget;
    plan_ = new PlanEditor;
    console_ = new ExperimenterConsole(headset);
    tabs_->addTab(plan_, QString());
    tabs_->addTab(console_, QString());
    layout->addWidget(tabs_, 1);
    message_ = new QLabel;
    message_->setObjectName("study_message");
    message_->setWordWrap(true);
    layout->addWidget(message_);
    connect(console_, &ExperimenterConsole::message, this, &StudyWindow::say);
    connect(open_, &QPushButton::clicked, this, [this] {
        const QString file = QFileDialog::getOpenFileName(this, tr("Open study"), QString(), tr("MR-Compare studies (*.mrcstudy)"));
        if (!file.isEmpty()) openStudy(file);
    });
    connect(export_, &QPushButton::clicked, this, [this] {
        const QString folder = QFileDialog::getExistingDirectory(this, tr("Export the study as CSV into"));
        if (!folder.isEmpty()) exportCsv(folder);
    });
    connect(plan_, &PlanEditor::createRequested, this, [this] {
        QString file = QFileDialog::getSaveFileName(this, tr("New study"), QStringLiteral("study.mrcstudy"), tr("MR-Compare studies (*.mrcstudy)"));
        if (file.isEmpty()) return;
        if (!file.endsWith(".mrcstudy")) file += ".mrcstudy";
        createStudy(file);
    });
    connect(plan_, &PlanEditor::applyRequested, this, &StudyWindow::applyPlan);
    resize(1100, 800);
    retranslate();
}

StudyWindow::~StudyWindow() { console_->setStudy(nullptr); }

void StudyWindow::say(const QString& text) {
    last_message_ = text;
    message_->setText(text);
}

void StudyWindow::retranslate() {
    setWindowTitle(study_ ? tr("Study %1 - MR-Compare Studio").arg(QString::fromStdString(study_->plan().name)) : tr("Study - MR-Compare Studio"));
    file_->setText(study_ ? tr("Study file: %1").arg(QString::fromStdString(study_->path()))
                          : tr("No study open: plan one (and save it as a new study), or open one"));
    open_->setText(tr("Open study..."));
    export_->setText(tr("Export CSV..."));
    export_->setEnabled(study_ != nullptr);
    tabs_->setTabText(0, tr("Plan"));
    tabs_->setTabText(1, tr("Experimenter console"));
    plan_->retranslate();
    console_->retranslate();
}

void StudyWindow::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QWidget::changeEvent(event);
}

bool StudyWindow::openStudy(const QString& path) {
    try {
        auto opened = std::make_unique<study::StudyDatabase>(path.toStdString());
        console_->setStudy(nullptr);
        study_ = std::move(opened);
    } catch (const std::exception& e) {
        say(tr("The study was not opened: %1").arg(QString::fromUtf8(e.what())));
        return false;
    }
    plan_->setPlan(study_->plan());
    console_->setStudy(study_.get());
    tabs_->setCurrentWidget(console_);
    say(tr("Opened %1: %2 participants, %3 answers so far").arg(path).arg(study_->plan().participants.size()).arg(study_->answerCount()));
    retranslate();
    return true;
}

bool StudyWindow::createStudy(const QString& path) {
    QString problems;
    const auto plan = plan_->makePlan(&problems);
    if (!plan) {
        say(tr("The study was not made: %1").arg(problems));
        return false;
    }
    try {
        study::StudyDatabase::create(path.toStdString(), *plan);
    } catch (const std::exception& e) {
        say(tr("The study was not made: %1").arg(QString::fromUtf8(e.what())));
        return false;
    }
    return openStudy(path);
}

bool StudyWindow::applyPlan() {
    if (!study_) return false;
    QString problems;
    const auto plan = plan_->makePlan(&problems);
    if (!plan) {
        say(tr("The plan was not changed: %1").arg(problems));
        return false;
    }
    try {
        study_->replacePlan(*plan);
    } catch (const std::exception& e) {
        say(tr("The plan was not changed: %1").arg(QString::fromUtf8(e.what())));
        return false;
    }
    plan_->setPlan(study_->plan());
    console_->setStudy(study_.get());
    say(tr("The plan is changed: %1 participants").arg(study_->plan().participants.size()));
    return true;
}

bool StudyWindow::exportCsv(const QString& folder) {
    if (!study_) return false;
    try {
        const auto files = study::exportCsv(*study_, folder.toStdString());
        say(tr("Exported %1 CSV files to %2").arg(files.size()).arg(folder));
        return true;
    } catch (const std::exception& e) {
        say(tr("Nothing was exported: %1").arg(QString::fromUtf8(e.what())));
        return false;
    }
}

void StudyWindow::setCurrentProject(const QString& project_path, const QStringList& reconstruction_files) {
    plan_->setCurrentProject(project_path, reconstruction_files);
}

}  // namespace mrc::studio
