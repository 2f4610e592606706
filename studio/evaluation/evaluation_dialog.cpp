#include "evaluation/evaluation_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDir>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPixmap>
#include <QPushButton>
#include <QTextBrowser>
#include <QVBoxLayout>

namespace mrc::studio {

namespace {

// A line edit with a Browse button that picks a file or a folder.
QWidget* withBrowse(QLineEdit* edit, bool folder, QWidget* parent) {
    auto* row = new QWidget(parent);
    auto* layout = new QHBoxLayout(row);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(edit, 1);
    auto* browse =
        new QPushButton(QCoreApplication::translate("mrc::studio::EvaluationDialog", "Browse..."), row);
    layout->addWidget(browse);
    QObject::connect(browse, &QPushButton::clicked, row, [edit, folder, row] {
        const QString chosen = folder ? QFileDialog::getExistingDirectory(row, QString(), edit->text())
                                      : QFileDialog::getOpenFileName(row, QString(), edit->text());
        if (!chosen.isEmpty()) edit->setText(chosen);
    });
    return row;
}

QString readText(const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? QString::fromUtf8(file.readAll()) : QString();
}

}  // namespace

EvaluationDialog::EvaluationDialog(QWidget* parent) : QDialog(parent) {
    setObjectName("evaluation_dialog");
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    reconstruction_ = new QComboBox;
    cameras_ = new QLineEdit;
    viewpoints_ = new QLineEdit;
    images_ = new QLineEdit;
    output_ = new QLineEdit;
    marker_camera_ = new QLineEdit;
    dictionary_ = new QLineEdit(QStringLiteral("DICT_4X4_50"));
    trajectory_ = new QLineEdit;
    intrinsics_ = new QLineEdit;
    intrinsics_->setPlaceholderText(QStringLiteral("fx,fy,cx,cy"));
    size_ = new QLineEdit;
    size_->setPlaceholderText(QStringLiteral("1920x1080"));
    lpips_ = new QLineEdit;
    dists_ = new QLineEdit;
    headset_viewpoints_ = new QLineEdit;
    markers_ = new QCheckBox;
    markers_->setObjectName("evaluation_markers");
    marker_size_ = new QDoubleSpinBox;
    marker_size_->setRange(0.01, 2.0);
    marker_size_->setDecimals(3);
    marker_size_->setSingleStep(0.01);
    marker_size_->setValue(0.2);
    marker_size_->setSuffix(QStringLiteral(" m"));
    QWidget* fields[] = {reconstruction_,
                         withBrowse(cameras_, false, this),
                         withBrowse(viewpoints_, false, this),
                         withBrowse(trajectory_, false, this),
                         intrinsics_,
                         size_,
                         withBrowse(headset_viewpoints_, false, this),
                         withBrowse(images_, true, this),
                         withBrowse(output_, true, this),
                         withBrowse(lpips_, false, this),
                         withBrowse(dists_, false, this),
                         markers_,
                         withBrowse(marker_camera_, false, this),
                         marker_size_,
                         dictionary_};
    for (QWidget* field : fields) {
        labels_.push_back(new QLabel);
        form->addRow(labels_.back(), field);
    }
    layout->addLayout(form);
    auto* buttons = new QHBoxLayout;
    run_ = new QPushButton;
    run_->setObjectName("evaluation_run");
    close_ = new QPushButton;
    buttons->addStretch(1);
    buttons->addWidget(run_);
    buttons->addWidget(close_);
    layout->addLayout(buttons);
    message_ = new QLabel;
    message_->setObjectName("evaluation_message");
    message_->setWordWrap(true);
    layout->addWidget(message_);
    results_ = new QTextBrowser;
    results_->setObjectName("evaluation_results");
    layout->addWidget(results_, 1);
    views_ = new QLabel;
    views_->setObjectName("evaluation_views");
    views_->setAlignment(Qt::AlignCenter);
    layout->addWidget(views_, 2);
    connect(run_, &QPushButton::clicked, this, &EvaluationDialog::start);
    // A marker camera means measuring at the markers.
    connect(marker_camera_, &QLineEdit::textChanged, this, [this](const QString& text) {
        if (!text.isEmpty()) markers_->setChecked(true);
    });
    connect(close_, &QPushButton::clicked, this, &QDialog::close);
    connect(&process_, &QProcess::finished, this, [this](int code, QProcess::ExitStatus status) {
        const QString err = QString::fromUtf8(process_.readAllStandardError()).trimmed();
        if (status != QProcess::NormalExit || code != 0) {
            // mrcompare's own line says why ("mrcompare: error: ..."): shown as it is.
            const QString why =
                err.section('\n', -1).isEmpty() ? tr("exit status %1").arg(code) : err.section('\n', -1);
            steps_.clear();
            say(tr("%1 failed: %2").arg(step_names_.value(0), why));
            step_names_.clear();
            run_->setEnabled(true);
            emit finished(false);
            return;
        }
        if (!err.isEmpty()) error_text_ += err + "\n";  // warnings: pairs that were left out
        if (!step_names_.isEmpty()) step_names_.removeFirst();
        nextStep();
    });
    connect(&process_, &QProcess::errorOccurred, this, [this](QProcess::ProcessError error) {
        if (error != QProcess::FailedToStart) return;
        steps_.clear();
        step_names_.clear();
        say(tr("mrcompare did not start (%1); it belongs in the studio's folder")
                .arg(process_.errorString()));
        run_->setEnabled(true);
        emit finished(false);
    });
    resize(900, 900);
    retranslate();
}

void EvaluationDialog::setReconstructions(const std::vector<Reconstruction>& reconstructions, int selected) {
    reconstructions_ = reconstructions;
    reconstruction_->clear();
    for (const auto& r : reconstructions) reconstruction_->addItem(r.name);
    if (selected >= 0 && selected < reconstruction_->count()) reconstruction_->setCurrentIndex(selected);
}

void EvaluationDialog::say(const QString& text) {
    last_message_ = text;
    message_->setText(text);
}

bool EvaluationDialog::start() {
    if (running()) return false;
    const int r = reconstruction_->currentIndex();
    QString missing;
    if (r < 0)
        missing = tr("a reconstruction (open one in the studio)");
    else if (headset_viewpoints_->text().isEmpty() && trajectory_->text().isEmpty() &&
             (cameras_->text().isEmpty() || viewpoints_->text().isEmpty()))
        missing = tr("the viewpoints (COLMAP cameras.txt and images.txt, a TUM trajectory, or the headset's viewpoints)");
    else if (headset_viewpoints_->text().isEmpty() && !trajectory_->text().isEmpty() &&
             (intrinsics_->text().split(',').size() != 4 || !size_->text().contains('x')))
        missing = tr("the trajectory's camera (fx,fy,cx,cy) and image size (WIDTHxHEIGHT)");
    else if (images_->text().isEmpty())
        missing = tr("the folder of images of the same views");
    else if (output_->text().isEmpty())
        missing = tr("an output folder");
    else if (markers_->isChecked() && marker_camera_->text().isEmpty() && headset_viewpoints_->text().isEmpty())
        missing = tr("the markers' camera (the headset's viewpoints bring their own)");
    if (!missing.isEmpty()) {
        say(tr("Nothing was evaluated: give %1").arg(missing));
        return false;
    }
    const Reconstruction& rec = reconstructions_.at(static_cast<std::size_t>(r));
    output_folder_ = output_->text();
    QDir().mkpath(output_folder_);
    const QString renders = QDir(output_folder_).filePath("renders/" + rec.name);
    const QString transform = QDir(output_folder_).filePath(rec.name + ".placement.json");
    QFile placement(transform);
    if (!placement.open(QIODevice::WriteOnly) || placement.write(rec.transform_json.toUtf8()) < 0) {
        say(tr("Nothing was evaluated: %1 cannot be written").arg(transform));
        return false;
    }
    placement.close();
    QStringList render = {"eval",  "render", "--reconstruction", rec.path, "--transform", transform,
                          "--out", renders};
    if (!headset_viewpoints_->text().isEmpty())
        render << "--viewpoints" << headset_viewpoints_->text() << "--screenshots" << images_->text();
    else if (trajectory_->text().isEmpty())
        render << "--cameras" << cameras_->text() << "--images" << viewpoints_->text();
    else
        render << "--trajectory" << trajectory_->text() << "--intrinsics" << intrinsics_->text().remove(' ')
               << "--size" << size_->text().trimmed();
    for (const QString& option : rec.read_options) render << "--read-option" << option;
    QStringList visual = {"eval",     "visual",        "--renders", rec.name + "=" + renders,
                          "--images", images_->text(), "--out",     QDir(output_folder_).filePath("visual")};
    if (!lpips_->text().isEmpty()) visual << "--lpips" << lpips_->text();
    if (!dists_->text().isEmpty()) visual << "--dists" << dists_->text();
    steps_ = {render, visual};
    step_names_ = {tr("Rendering the viewpoints"), tr("Comparing with the images")};
    if (markers_->isChecked()) {
        QStringList aruco = {"eval", "aruco", "--images", images_->text(), "--renders", renders};
        if (!marker_camera_->text().isEmpty()) aruco << "--camera" << marker_camera_->text();
        else aruco << "--viewpoints" << headset_viewpoints_->text();  // the screenshots' own camera
        aruco << "--marker-size" << QString::number(marker_size_->value(), 'g', 6) << "--dictionary" << dictionary_->text() << "--out"
              << QDir(output_folder_).filePath("aruco");
        steps_.push_back(aruco);
        step_names_ << tr("Measuring at the markers");
    }
    error_text_.clear();
    results_->clear();
    views_->clear();
    run_->setEnabled(false);
    nextStep();
    return true;
}

void EvaluationDialog::nextStep() {
    if (steps_.empty()) {
        showResults();
        run_->setEnabled(true);
        emit finished(true);
        return;
    }
    const QStringList arguments = steps_.front();
    steps_.erase(steps_.begin());
    say(step_names_.value(0) + "...");
    process_.start(QDir(QCoreApplication::applicationDirPath()).filePath("mrcompare"), arguments);
}

QString EvaluationDialog::tables() const { return results_->toPlainText(); }

void EvaluationDialog::showResults() {
    QString markdown = "### " + tr("Visual consistency") + "\n\n" +
                       readText(QDir(output_folder_).filePath("visual/summary.md"));
    const QString aruco = readText(QDir(output_folder_).filePath("aruco/summary.md"));
    if (!aruco.isEmpty()) markdown += "\n### " + tr("Registration error at the markers") + "\n\n" + aruco;
    if (!error_text_.isEmpty())
        markdown += "\n### " + tr("Left out") + "\n\n" + error_text_.trimmed().replace("\n", "\n\n");
    results_->setMarkdown(markdown);
    const QPixmap views(QDir(output_folder_).filePath("visual/views.png"));
    if (!views.isNull())
        views_->setPixmap(views.scaledToWidth(std::min(views.width(), 860), Qt::SmoothTransformation));
    say(tr("Evaluated: the tables and pictures are in %1").arg(output_folder_));
}

void EvaluationDialog::retranslate() {
    setWindowTitle(tr("Evaluate - MR-Compare Studio"));
    const QString labels[] = {tr("Reconstruction"),
                              tr("Viewpoints: cameras.txt"),
                              tr("Viewpoints: images.txt"),
                              tr("Or a TUM trajectory"),
                              tr("Its camera: fx,fy,cx,cy"),
                              tr("Its image size"),
                              tr("Or the headset's viewpoints"),
                              tr("Images of the views (the headset's screenshots)"),
                              tr("Output folder"),
                              tr("LPIPS model, ONNX (optional)"),
                              tr("DISTS model, ONNX (optional)"),
                              tr("ArUco markers"),
                              tr("Marker camera"),
                              tr("Marker size"),
                              tr("Marker dictionary")};
    for (std::size_t row = 0; row < labels_.size(); ++row) labels_[row]->setText(labels[row]);
    markers_->setText(tr("Measure the registration error at the markers"));
    headset_viewpoints_->setPlaceholderText(tr("viewpoints.json (mrcompare-xr's viewpoint button)"));
    run_->setText(tr("Evaluate"));
    close_->setText(tr("Close"));
}

void EvaluationDialog::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QDialog::changeEvent(event);
}

}  // namespace mrc::studio
