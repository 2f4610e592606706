#include "study/study_window.h"

#include "study/experimenter_console.h"
#include "study/plan_editor.h"

#include "report/html_to_pdf.h"

#include "mrc/report/study_report.h"
#include "mrc/study/analysis.h"
#include "mrc/study/export.h"

#include <QEvent>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QTabWidget>
#include <QThread>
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
    report_ = new QPushButton;
    report_->setObjectName("study_report");
    top->addWidget(report_);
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
    connect(report_, &QPushButton::clicked, this, [this] {
        QString file = QFileDialog::getSaveFileName(this, tr("Study report"), QStringLiteral("study-report.pdf"), tr("PDF (*.pdf)"));
        if (file.isEmpty()) return;
        if (!file.endsWith(".pdf")) file += ".pdf";
        startReport(file);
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

StudyWindow::~StudyWindow() {
    if (report_thread_) report_thread_->wait();  // it holds its own connection: let it finish the page
    console_->setStudy(nullptr);
}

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
    report_->setText(tr("Report..."));
    report_->setEnabled(study_ != nullptr && !report_thread_);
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

bool StudyWindow::startReport(const QString& pdf_path) {
    if (!study_ || report_thread_) return false;
    QString html_path = pdf_path;
    if (html_path.endsWith(".pdf")) html_path.chop(4);
    html_path += ".html";
    struct Outcome {
        QString error;
        int models = 0, fitted = 0;
        bool simulated = false;
    };
    auto outcome = std::make_shared<Outcome>();
    const std::string study_path = study_->path(), page = html_path.toStdString();
    // A few seconds of model fits: off the window's thread, with a connection of its own.
    report_thread_ = QThread::create([outcome, study_path, page] {
        try {
            study::StudyDatabase db(study_path);
            const study::StudyAnalysis analysis = study::analyseStudy(db);
            report::writeStudyReport(analysis, page);
            outcome->models = static_cast<int>(analysis.items.size());
            for (const auto& item : analysis.items) outcome->fitted += item.ok() ? 1 : 0;
            outcome->simulated = analysis.simulated;
        } catch (const std::exception& e) {
            outcome->error = QString::fromUtf8(e.what());
        }
    });
    connect(report_thread_, &QThread::finished, this, [this, outcome, html_path, pdf_path] {
        report_thread_->deleteLater();
        report_thread_ = nullptr;
        retranslate();
        if (outcome->error.isEmpty()) outcome->error = htmlToPdf(html_path, pdf_path);
        if (!outcome->error.isEmpty()) {
            say(tr("No report was written: %1").arg(outcome->error));
            emit reportFinished(false);
            return;
        }
        say(tr("Report written: %1 (%2 of %3 models fitted%4; the page and its figures: %5)")
                .arg(pdf_path)
                .arg(outcome->fitted)
                .arg(outcome->models)
                .arg(outcome->simulated ? tr(", simulated data") : QString())
                .arg(html_path));
        emit reportFinished(true);
    });
    say(tr("Writing the study report..."));
    report_thread_->start();
    retranslate();
    return true;
}

void StudyWindow::setCurrentProject(const QString& project_path, const QStringList& reconstruction_files) {
    plan_->setCurrentProject(project_path, reconstruction_files);
}

}  // namespace mrc::studio
