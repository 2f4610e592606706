// MainWindow's way out for registration results: transform files, reports, imported transforms.
#include "app/main_window.h"

#include "app/engine_text.h"
#include "registration/registration_panel.h"
#include "registration/run_export.h"
#include "report/html_to_pdf.h"
#include "viewport/vtk_viewport.h"

#include "mrc/document/registration_document.h"
#include "mrc/report/registration_report.h"
#include "mrc/util/error.h"

#include <QCoreApplication>
#include <QDesktopServices>
#include <QEventLoop>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QStatusBar>
#include <QTimer>
#include <QUndoStack>
#include <QUrl>

#include <nlohmann/json.hpp>

#include <atomic>
#include <thread>

namespace mrc::studio {

QStringList MainWindow::exportRunTo(int index, const QString& json_path, bool write_aligned_source) {
    const RegistrationRun& run = *registration_panel_->runs().at(static_cast<std::size_t>(index));
    return exportRun(run, assets_.at(static_cast<std::size_t>(run.source_index)), assets_.at(static_cast<std::size_t>(run.target_index)),
                     registration_panel_->anchor(), json_path, write_aligned_source);
}

bool MainWindow::importTransform(int index, const QString& path) {
    try {
        const Transform t = document::readTransformFile(path.toStdString());
        moveAsset(index, t, tr("Import transform"));
        log_->appendPlainText(tr("Placed %1 by %2").arg(QFileInfo(assets_.at(static_cast<std::size_t>(index)).path).fileName(), path));
        return true;
    } catch (const Error& e) {
        reportError(QString::fromStdString(e.what()));
        return false;
    }
}

bool MainWindow::writeReport(int index, const QString& html_path, const QString& pdf_path) {
    const RegistrationRun& run = *registration_panel_->runs().at(static_cast<std::size_t>(index));
    const StudioAsset& source = assets_.at(static_cast<std::size_t>(run.source_index));
    const StudioAsset& target = assets_.at(static_cast<std::size_t>(run.target_index));
    try {
        report::ReportInputs inputs;
        inputs.source = source.data.get();
        inputs.target = target.data.get();
        report::ReportOptions options;
        options.residual_range_m = registration_panel_->display().residual_range_m;
        // In the studio's language (QCoreApplication::translate is thread-safe: the page is written on a worker).
        options.language = engineLanguage();
        const nlohmann::json doc = runDocument(run, source, target, registration_panel_->anchor());
        // On a thread of its own: the report renders offscreen in an EGL context, which cannot be
        // made current on the GUI thread beside the viewports' context; the window stays live meanwhile.
        report::ReportOutcome outcome;
        std::exception_ptr failure;
        std::atomic<bool> done = false;
        std::thread worker([&] {
            try {
                outcome = report::writeRegistrationReport(doc, inputs, html_path.toStdString(), options);
            } catch (...) {
                failure = std::current_exception();
            }
            done = true;
        });
        statusBar()->showMessage(tr("Writing the report..."));
        QEventLoop wait;
        QTimer poll;
        connect(&poll, &QTimer::timeout, &wait, [&] {
            if (done) wait.quit();
        });
        poll.start(20);
        wait.exec(QEventLoop::ExcludeUserInputEvents);
        worker.join();
        if (failure) std::rethrow_exception(failure);
        for (const auto& warning : outcome.warnings) log_->appendPlainText(tr("Report: %1").arg(QString::fromStdString(warning)));
    } catch (const Error& e) {
        reportError(QString::fromStdString(e.what()));
        return false;
    }
    if (!pdf_path.isEmpty()) {
        if (const QString error = htmlToPdf(html_path, pdf_path); !error.isEmpty()) {
            reportError(error);
            return false;
        }
    }
    log_->appendPlainText(tr("Report written: %1%2").arg(html_path, pdf_path.isEmpty() ? QString() : ", " + pdf_path));
    statusBar()->showMessage(tr("Report written to %1").arg(pdf_path.isEmpty() ? html_path : pdf_path), 10000);
    updateViewports();
    return true;
}

void MainWindow::showReportDialog(int index) {
    const RegistrationRun& run = *registration_panel_->runs().at(static_cast<std::size_t>(index));
    const QString suggested = QFileInfo(run.source_path).absolutePath() + "/" + QFileInfo(run.source_path).completeBaseName() + "-report.pdf";
    const QString pdf = QFileDialog::getSaveFileName(this, tr("Write the report"), suggested, tr("PDF (*.pdf)"));
    if (pdf.isEmpty()) return;
    const QString html = QFileInfo(pdf).absolutePath() + "/" + QFileInfo(pdf).completeBaseName() + ".html";
    if (writeReport(index, html, pdf) && !QDesktopServices::openUrl(QUrl::fromLocalFile(pdf))) {  // the user's PDF viewer
        const QString message = tr("No PDF viewer could be started; the report is at %1").arg(pdf);
        log_->appendPlainText(message);
        statusBar()->showMessage(message, 15000);
    }
}

void MainWindow::showExportDialog(int index) {
    const RegistrationRun& run = *registration_panel_->runs().at(static_cast<std::size_t>(index));
    const QString suggested = QFileInfo(run.source_path).absolutePath() + "/" + QFileInfo(run.source_path).completeBaseName() + ".registration.json";
    const QString path = QFileDialog::getSaveFileName(this, tr("Export the transform"), suggested, tr("Registration result (*.json)"));
    if (path.isEmpty()) return;
    const bool aligned = QMessageBox::question(this, tr("Export the transform"), tr("Also write the source moved into the scan's frame (PLY)?")) ==
                         QMessageBox::Yes;
    try {
        const QStringList written = exportRunTo(index, path, aligned);
        log_->appendPlainText(tr("Exported: %1").arg(written.join(", ")));
        statusBar()->showMessage(tr("Exported %n file(s)", nullptr, static_cast<int>(written.size())), 8000);
    } catch (const Error& e) {
        reportError(QString::fromStdString(e.what()));
    }
}

}  // namespace mrc::studio
