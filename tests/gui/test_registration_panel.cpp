// Studio part 2 under a real display: registration from the panel, inspection, export.
#include "alignment/alignment_panel.h"
#include "app/language.h"
#include "app/main_window.h"
#include "registration/registration_panel.h"
#include "scene/scene_tree.h"
#include "scene/asset_panel.h"
#include "registration/result_charts.h"
#include "registration/result_view.h"
#include "viewport/slider_preview_prop.h"
#include "viewport/vtk_viewport.h"

#include <vtkBoxRepresentation.h>
#include <vtkBoxWidget2.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkTransform.h>
#include <vtkProp.h>
#include <vtkSphereRepresentation.h>
#include <vtkSphereWidget2.h>
#include "widgets/parameter_editor.h"

#include "mrc/io/ply_formats.h"
#include "mrc/registration/pipeline_parameters.h"
#include "mrc/document/registration_document.h"
#include "mrc/sample/sample_scene.h"
#include "mrc/util/error.h"

#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QProcess>
#include <QStandardPaths>
#include <QRegularExpression>
#include <QScrollArea>
#include <QScrollBar>
#include <QTableWidget>
#include <QUndoStack>
#include <QCheckBox>
#include <QtTest>

#include <nlohmann/json.hpp>

#include <fstream>
#include <functional>

namespace {

const QString kSource = QString(MRC_SHARED_DATA_DIR) + "/registration/smallgicp-source.ply";
const QString kTarget = QString(MRC_SHARED_DATA_DIR) + "/registration/smallgicp-target.ply";

double matrixDifference(const mrc::Transform& a, const mrc::Transform& b) { return (a.matrix() - b.matrix()).norm(); }

// The built-in sample written to `folder` and opened as a user's two files in `window`, shown at
// 1400 x 900 with the Registration panel up. False when a step fails.
bool openSample(mrc::studio::MainWindow& window, const QString& folder, const mrc::sample::SampleScene& scene) {
    const auto files = mrc::sample::writeSampleScene(scene, folder.toStdString());
    window.resize(1400, 900);
    window.show();
    if (!QTest::qWaitForWindowExposed(&window)) return false;
    if (window.openFiles({QString::fromStdString(files.reconstruction), QString::fromStdString(files.scan)}) != 2) return false;
    window.showRegistrationPanel();
    return true;
}

// GICP with the CLI's fine-only settings (0.3 m correspondences, fitness within 10 cm) and no turn
// search: from identity, the fine stage alone slides the sample room along its walls and keeps
// 68 % of it on the scan, which the fitness test alone would pass.
void chooseTheFineOnlySlide(mrc::studio::RegistrationPanel& panel) {
    panel.fineChooser()->setCurrentIndex(panel.fineChooser()->findData("gicp"));
    panel.parameters()->setValue("fine.max_correspondence_m", 0.3);
    panel.parameters()->setValue("fitness_distance_m", 0.1);
    panel.parameters()->setValue("try_turns", 0);
}

// The model's silhouette on a 32 × 32 grid: the pixels that differ from the background (an image
// of the empty view, or one colour), cropped to their box, the lower-left corner (the studio's
// orientation axes) left out. Scale and framing drop out; which way up the model is does not.
std::vector<bool> silhouette(const QImage& image, const QImage* empty, QColor background) {
    int x0 = image.width(), y0 = image.height(), x1 = -1, y1 = -1;
    std::vector<bool> fore(static_cast<std::size_t>(image.width() * image.height()));
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            if (x < 90 && y > image.height() - 90) continue;
            const QColor a = image.pixelColor(x, y), b = empty ? empty->pixelColor(x, y) : background;
            const bool f = std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) + std::abs(a.blue() - b.blue()) > 30;
            fore[static_cast<std::size_t>(y * image.width() + x)] = f;
            if (f) x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
        }
    std::vector<int> hits(32 * 32, 0), total(32 * 32, 0);
    if (x1 < 0) return std::vector<bool>(32 * 32, false);
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            const int gx = std::min(31, (x - x0) * 32 / std::max(1, x1 - x0 + 1)), gy = std::min(31, (y - y0) * 32 / std::max(1, y1 - y0 + 1));
            hits[gy * 32 + gx] += fore[static_cast<std::size_t>(y * image.width() + x)];
            ++total[gy * 32 + gx];
        }
    std::vector<bool> grid(32 * 32);
    for (int i = 0; i < 32 * 32; ++i) grid[i] = total[i] && hits[i] * 4 >= total[i];  // a quarter covered
    return grid;
}

double overlap(const std::vector<bool>& a, const std::vector<bool>& b, bool flip_b = false) {
    int both = 0, either = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            const bool pa = a[y * 32 + x], pb = b[(flip_b ? 31 - y : y) * 32 + x];
            both += pa && pb;
            either += pa || pb;
        }
    return either ? static_cast<double>(both) / either : 0.0;
}

}  // namespace

class RegistrationPanelTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("MR-Compare-tests");
        QDir().mkpath(MRC_TEST_TMP_DIR);
    }

    // The panel's run gives the CLI's result for the same parameters (the pipeline is
    // deterministic), shows the verdict, and its files export and read back.
    void runFromThePanelMatchesTheCli() {
        if (!QFile::exists(kSource)) QSKIP("shared data not found: registration/smallgicp-*.ply");
        mrc::studio::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QCOMPARE(window.openFiles({kSource, kTarget}), 2);
        mrc::studio::RegistrationPanel* panel = window.registrationPanel();
        panel->setSource(0);
        panel->setTarget(1);
        panel->setPreset("paper-realworld");
        panel->run();
        QVERIFY2(panel->running(), qPrintable(window.logText().right(300)));
        QTRY_VERIFY_WITH_TIMEOUT(!panel->running(), 120000);
        QCOMPARE(panel->runs().size(), std::size_t(1));
        const auto& run = *panel->runs().front();
        QVERIFY(run.result.validity.valid);
        QVERIFY2(panel->verdictText().contains("Registered"), qPrintable(panel->verdictText()));
        // The residual shares on screen are the run's measured ones, not just the template's words.
        QVERIFY2(panel->verdictText().contains(QString("%1 % within 1 cm").arg(run.residuals.within_1cm * 100, 0, 'f', 1)),
                 qPrintable(panel->verdictText()));
        QVERIFY(run.residuals.within_1cm > 0.0 && run.residuals.within_1cm < 1.0);
        // The verdict's fitness and the residuals are two measures with two names; the LiDAR pair's
        // residuals (median beyond 5 cm) get a histogram range that holds 95 % of them.
        QVERIFY2(panel->verdictText().contains("Fitness: ") && panel->verdictText().contains("Every source point: "), qPrintable(panel->verdictText()));
        QVERIFY2(panel->residualHistogram()->rangeM() > 0.05, qPrintable(QString::number(panel->residualHistogram()->rangeM())));
        QCOMPARE(panel->resultsTable()->rowCount(), 1);
        QVERIFY(panel->convergencePlot()->iterations() > 0);
        QVERIFY(!panel->residualHistogram()->bins().empty());
        // The source now sits where the result puts it.
        QVERIFY(matrixDifference(window.assets()[0].placement, run.result.transform) < 1e-9);
        // Undo puts the source back, and the panel's pose says so (it said "Final" before).
        QCOMPARE(panel->display().pose, mrc::studio::ResultDisplay::Pose::Final);
        window.undoStack()->undo();
        QCOMPARE(panel->display().pose, mrc::studio::ResultDisplay::Pose::Before);
        window.undoStack()->redo();
        QCOMPARE(panel->display().pose, mrc::studio::ResultDisplay::Pose::Final);
        // Manual alignment measures the fit at the pose now, live: registered it is good; nudged
        // half a metre off it drops.
        window.findChild<QDockWidget*>("alignment")->show();
        window.findChild<QDockWidget*>("alignment")->raise();
        QTRY_VERIFY(window.alignmentPanel()->isVisible());
        window.alignmentPanel()->refreshMarkers();
        const auto share = [&] {
            const QRegularExpressionMatch m = QRegularExpression("([0-9.]+) % of the source within 5 cm").match(window.alignmentPanel()->fitText());
            return m.hasMatch() ? m.captured(1).toDouble() : -1.0;
        };
        const double registered_share = share();
        QVERIFY2(registered_share > 30, qPrintable(window.alignmentPanel()->fitText()));
        window.alignmentPanel()->stepSize()->setValue(0.5);
        window.alignmentPanel()->nudge(0, 1.0, false);
        QVERIFY2(share() < registered_share / 2, qPrintable(window.alignmentPanel()->fitText()));
        window.undoStack()->undo();  // the nudge
        QCOMPARE(share(), registered_share);
        window.findChild<QDockWidget*>("alignment")->hide();

        const QString cli_json = QString(MRC_TEST_TMP_DIR) + "/cli-smallgicp.json";
        QProcess cli;
        // The studio retries an invalid run; the paper's fixed preset keeps the clique search well inside
        // its time budget (auto takes this pair uncropped: 2 000 correspondences, 0.15 of its 0.2 s,
        // where a loaded machine can stop it at another clique).
        cli.start(MRC_CLI_PATH, {"register", kSource, kTarget, "--preset", "paper-realworld", "--retry", "--out", cli_json});
        QVERIFY(cli.waitForFinished(120000));
        QCOMPARE(cli.exitCode(), 0);
        const mrc::Transform from_cli = mrc::document::readTransformFile(cli_json.toStdString());
        QVERIFY2(matrixDifference(from_cli, run.result.transform) < 1e-9,
                 qPrintable(QString("panel and CLI differ by %1").arg(matrixDifference(from_cli, run.result.transform))));
        window.grab().save(QString(MRC_TEST_TMP_DIR) + "/window-registered.png");
        panel->grab().save(QString(MRC_TEST_TMP_DIR) + "/registration-panel.png");  // its verdict, scale and lengths, to look at

        // Export with an anchor, read back, and apply it to a moved source.
        mrc::studio::RegistrationPanel::Anchor anchor;
        anchor.kind = "spatial_anchor";
        anchor.name = "lab";
        anchor.uuid = "0f8fad5b-d9cb-469f-a165-70867728950e";
        panel->setAnchor(anchor);
        const QString exported = QString(MRC_TEST_TMP_DIR) + "/smallgicp.registration.json";
        const QStringList written = window.exportRunTo(0, exported, true);
        QCOMPARE(written.size(), 4);
        for (const QString& file : written) QVERIFY2(QFile::exists(file), qPrintable(file));
        QVERIFY(written.contains(QString(MRC_TEST_TMP_DIR) + "/smallgicp.matrix.txt"));
        nlohmann::json doc;
        std::ifstream(exported.toStdString()) >> doc;
        QCOMPARE(QString::fromStdString(doc["anchor"]["uuid"]), anchor.uuid);
        QVERIFY(doc["source"]["content_hash"].get<std::string>().rfind("xxh3-128:", 0) == 0);
        QVERIFY(doc.contains("residuals"));
        // The CLI's anchored export of the same registration is the same document (timings aside)
        // and the same side files.
        {
            const QString cli_anchored = QString(MRC_TEST_TMP_DIR) + "/cli-smallgicp.registration.json";
            QProcess anchored;
            anchored.start(MRC_CLI_PATH, {"register", kSource, kTarget, "--preset", "paper-realworld", "--retry", "--anchor", "lab:" + anchor.uuid, "--unity", "--matrix", "--out", cli_anchored});
            QVERIFY(anchored.waitForFinished(120000));
            QVERIFY2(anchored.exitCode() == 0, qPrintable(QString::fromUtf8(anchored.readAllStandardError())));
            nlohmann::json from_cli;
            std::ifstream(cli_anchored.toStdString()) >> from_cli;
            std::function<void(nlohmann::json&)> untimed = [&](nlohmann::json& j) {
                if (!j.is_object() && !j.is_array()) return;
                if (j.is_object())
                    for (auto it = j.begin(); it != j.end();)
                        if (it.key().find("seconds") != std::string::npos || it.key().find("timings") != std::string::npos) it = j.erase(it);
                        else ++it;
                for (auto& child : j) untimed(child);
            };
            nlohmann::json a = doc, b = from_cli;
            untimed(a);
            untimed(b);
            const nlohmann::json difference = nlohmann::json::diff(a, b);
            QVERIFY2(difference.empty(), qPrintable(QString::fromStdString(difference.dump().substr(0, 1500))));
            for (const char* side : {"/cli-smallgicp.unity.json", "/cli-smallgicp.matrix.txt"}) {
                QFile cli_file(QString(MRC_TEST_TMP_DIR) + side), studio_file(QString(MRC_TEST_TMP_DIR) + QString(side).replace("/cli-", "/"));
                QVERIFY(cli_file.open(QIODevice::ReadOnly) && studio_file.open(QIODevice::ReadOnly));
                QCOMPARE(cli_file.readAll(), studio_file.readAll());
            }
            // mrcompare export re-anchors an existing result: the same document with the new anchor.
            const QString reanchored = QString(MRC_TEST_TMP_DIR) + "/reanchored.registration.json";
            QProcess reexport;
            reexport.start(MRC_CLI_PATH, {"export", cli_json, "--anchor", "lab:" + anchor.uuid, "--out", reanchored});
            QVERIFY(reexport.waitForFinished(60000));
            QVERIFY2(reexport.exitCode() == 0, qPrintable(QString::fromUtf8(reexport.readAllStandardError())));
            nlohmann::json again;
            std::ifstream(reanchored.toStdString()) >> again;
            QCOMPARE(QString::fromStdString(again["anchor"].dump()), QString::fromStdString(doc["anchor"].dump()));
            QVERIFY(matrixDifference(mrc::document::readTransformFile(reanchored.toStdString()), run.result.transform) < 1e-9);
        }
        window.setAssetPlacement(0, mrc::Transform{});
        QVERIFY(window.importTransform(0, exported));
        QVERIFY(matrixDifference(window.assets()[0].placement, run.result.transform) < 1e-9);
        QVERIFY(window.importTransform(0, QString(MRC_TEST_TMP_DIR) + "/smallgicp.matrix.txt"));
        QVERIFY(matrixDifference(window.assets()[0].placement, run.result.transform) < 1e-9);
        // Unity's file is left-handed: read back it is mirrored into the world again, not applied as is.
        window.setAssetPlacement(0, mrc::Transform{});
        QVERIFY(window.importTransform(0, QString(MRC_TEST_TMP_DIR) + "/smallgicp.unity.json"));
        QVERIFY2(matrixDifference(window.assets()[0].placement, run.result.transform) < 1e-9,
                 qPrintable(QString("the Unity file places it %1 off").arg(matrixDifference(window.assets()[0].placement, run.result.transform))));
        // `render --transform` reads each exported file to the same placement: the same picture.
        QByteArray first_png;
        for (const QString& file : {exported, QString(MRC_TEST_TMP_DIR) + "/smallgicp.unity.json", QString(MRC_TEST_TMP_DIR) + "/smallgicp.matrix.txt"}) {
            const QString png = file + ".png";
            QProcess render;
            render.start(MRC_CLI_PATH, {"render", kSource, kTarget, "--transform", file, "--size", "96x64", "--out", png});
            QVERIFY(render.waitForFinished(60000));
            QVERIFY2(render.exitCode() == 0, qPrintable(QString::fromUtf8(render.readAllStandardError())));
            QFile picture(png);
            QVERIFY(picture.open(QIODevice::ReadOnly));
            const QByteArray bytes = picture.readAll();
            if (first_png.isEmpty()) first_png = bytes;
            QVERIFY2(bytes == first_png, qPrintable(file + " renders another placement than the result document"));
        }
        QVERIFY(!window.importTransform(0, exported + ".missing"));  // logged, not thrown
        QVERIFY(window.logText().contains(".missing"));
        // The report from the studio: HTML with its pictures and a three-page PDF (page 1 rendered to look at).
        const QString html = QString(MRC_TEST_TMP_DIR) + "/studio-report.html", pdf = QString(MRC_TEST_TMP_DIR) + "/studio-report.pdf";
        QVERIFY(window.writeReport(0, html, pdf));
        QVERIFY2(QFile::exists(QString(MRC_TEST_TMP_DIR) + "/studio-report_files/overlay.png"), qPrintable(window.logText().right(400)));
        QVERIFY(QFile::exists(pdf));
        // poppler-utils is one of ./mrc's packages: without it this check fails rather than pass unseen.
        QVERIFY2(!QStandardPaths::findExecutable("pdfinfo").isEmpty(), "pdfinfo (Debian poppler-utils) is not installed");
        QProcess info;
        info.start("pdfinfo", {pdf});
        QVERIFY(info.waitForFinished(20000) && info.exitCode() == 0);
        QVERIFY2(QString::fromUtf8(info.readAllStandardOutput()).contains(QRegularExpression("Pages:\\s+3\\b")), "the PDF has not 3 pages");
        QProcess page;
        page.start("pdftoppm", {"-r", "60", "-f", "1", "-l", "1", "-png", pdf, QString(MRC_TEST_TMP_DIR) + "/studio-report-page"});
        QVERIFY(page.waitForFinished(20000) && page.exitCode() == 0);
        // The viewport still draws after the offscreen report rendering.
        QVERIFY(!window.viewport()->grabFramebuffer().isNull());

        // A malformed anchor UUID is refused with a message, nothing is written.
        anchor.uuid = "lab-1";
        panel->setAnchor(anchor);
        bool refused = false;
        try {
            window.exportRunTo(0, QString(MRC_TEST_TMP_DIR) + "/bad.registration.json", false);
        } catch (const mrc::Error&) {
            refused = true;
        }
        QVERIFY(refused);
        QVERIFY(!QFile::exists(QString(MRC_TEST_TMP_DIR) + "/bad.registration.json"));
    }

    // The demo's path: the built-in sample opened in the studio, registered from the panel, read
    // off the screen, exported and reported. The window is saved for a person to look at.
    void demoSampleEndToEnd() {
        const QString folder = QString(MRC_TEST_TMP_DIR) + "/sample";
        const mrc::sample::SampleScene scene = mrc::sample::generateSampleScene({});
        mrc::studio::MainWindow window;
        QVERIFY(openSample(window, folder, scene));
        mrc::studio::RegistrationPanel* panel = window.registrationPanel();
        QCOMPARE(panel->sourceIndex(), 0);  // the reconstruction
        QCOMPARE(panel->targetIndex(), 1);  // the scan
        QElapsedTimer clock;
        clock.start();
        panel->run();
        QTRY_VERIFY_WITH_TIMEOUT(!panel->running(), 120000);
        QCOMPARE(panel->runs().size(), std::size_t(1));
        const auto& run = *panel->runs().front();
        const double rotation_deg = run.result.transform.rotationErrorDegrees(scene.reconstruction_to_scan);
        const double translation_m = run.result.transform.translationErrorMetres(scene.reconstruction_to_scan);
        QVERIFY2(rotation_deg < 0.5 && translation_m < 0.01, qPrintable(QString("%1 deg, %2 m").arg(rotation_deg).arg(translation_m)));
        QVERIFY(panel->verdictText().contains("Registered"));
        QVERIFY2(panel->verdictText().contains(QString("%1 % within 2 cm").arg(run.residuals.within_2cm * 100, 0, 'f', 1)),
                 qPrintable(panel->verdictText()));
        QVERIFY(run.residuals.within_2cm > 0.5);  // the sample lands within 1 cm: most residuals are small
        qInfo("sample in the studio: %.2f s until the result was on screen (pipeline %.2f s); error %.3f deg, %.1f mm; verdict: %s",
              clock.elapsed() / 1000.0, run.result.total_seconds, rotation_deg, translation_m * 1000,
              qPrintable(QString(panel->verdictText()).remove(QRegularExpression("<[^>]*>"))));
        mrc::studio::ResultDisplay display = panel->display();
        display.residual_map = true;
        panel->setDisplay(display);
        QTest::qWait(100);
        window.grab().save(QString(MRC_TEST_TMP_DIR) + "/window-demo-registered.png");
        QCOMPARE(window.exportRunTo(0, folder + "/sample.registration.json", false).size(), 3);
        QVERIFY(window.writeReport(0, folder + "/sample-report.html", folder + "/sample-report.pdf"));
    }

    // The Parameters editor in the studio's language: every registration parameter's label and
    // description (the engine's, marked for translation) in German.
    void theParametersEditorIsInTheStudiosLanguage() {
        const auto specs = mrc::registration::pipelineParameterSpecs();
        QVERIFY(mrc::studio::applyLanguage(*qApp, "en"));
        QStringList english_labels;
        for (const auto& spec : specs) english_labels << mrc::studio::parameterLabel(spec);
        QVERIFY(mrc::studio::applyLanguage(*qApp, "de"));
        mrc::studio::MainWindow window;
        mrc::studio::ParameterEditor* editor = window.registrationPanel()->parameters();
        QStringList untranslated;
        for (std::size_t i = 0; i < specs.size(); ++i) {
            const QString label = mrc::studio::parameterLabel(specs[i]);
            const QString same_in_german[] = {"Voxel", "Pivots"};
            if (label == english_labels[int(i)] && std::find(std::begin(same_in_german), std::end(same_in_german), label) == std::end(same_in_german))
                untranslated << QString::fromStdString(specs[i].name) + " label";
            auto* field = editor->findChild<QWidget*>(QString::fromStdString(specs[i].name));
            if (!field) continue;  // the panel shows the parameters of the methods chosen
            if (field->toolTip().startsWith(QString::fromStdString(specs[i].description))) untranslated << QString::fromStdString(specs[i].name);
        }
        QVERIFY2(untranslated.isEmpty(), qPrintable(untranslated.join(", ")));
        auto* crop = editor->findChild<QWidget*>("source.crop_radius_m");
        QVERIFY(crop);
        QVERIFY2(crop->toolTip().startsWith(QString::fromUtf8("Quellpunkte innerhalb")), qPrintable(crop->toolTip()));
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        editor->grab().save(QString(MRC_TEST_TMP_DIR) + "/parameters-de.png");  // for a person to look at
        QVERIFY(mrc::studio::applyLanguage(*qApp, "en"));
    }

    // The report in the studio's language: its headings, verdict, captions and chart labels are
    // German (its reasons too: theVerdictsReasonsAreInTheStudiosLanguage), numbers with decimal commas; the PDF's
    // first page is rendered for a person to look at (tmp/report-de-1.png).
    void theReportIsInTheStudiosLanguage() {
        const QString folder = QString(MRC_TEST_TMP_DIR) + "/sample-de";
        const mrc::sample::SampleScene scene = mrc::sample::generateSampleScene({});
        QVERIFY(mrc::studio::applyLanguage(*qApp, "de"));
        mrc::studio::MainWindow window;
        QVERIFY(openSample(window, folder, scene));
        mrc::studio::RegistrationPanel* panel = window.registrationPanel();
        panel->run();
        QTRY_VERIFY_WITH_TIMEOUT(!panel->running(), 120000);
        QVERIFY(window.writeReport(0, folder + "/report.html", folder + "/report.pdf"));
        QFile html(folder + "/report.html");
        QVERIFY(html.open(QIODevice::ReadOnly));
        const QString page = QString::fromUtf8(html.readAll());
        for (const char* german : {"<h1>Registrierungsbericht</h1>", "Registriert", "der Quelle innerhalb von", "Residuen und Konvergenz",
                                   "Eingaben", "Transformation (Quelle zum Ziel, Meter)", "Residuenhistogramm", "Feinstufe: Kosten und Inlier je Iteration"})
            QVERIFY2(page.contains(QString::fromUtf8(german)), german);
        QVERIFY2(!page.contains("Registration report") && !page.contains("Residuals and convergence"), "English headings left");
        QVERIFY2(QRegularExpression("\\d,\\d+ % der Quelle").match(page).hasMatch(), "decimal commas");
        QVERIFY(mrc::studio::applyLanguage(*qApp, "en"));
        if (QStandardPaths::findExecutable("pdftoppm").isEmpty()) return;
        QProcess::execute("pdftoppm", {"-png", "-r", "60", "-f", "1", "-l", "2", folder + "/report.pdf", QString(MRC_TEST_TMP_DIR) + "/report-de"});
        QVERIFY(QFile::exists(QString(MRC_TEST_TMP_DIR) + "/report-de-1.png"));
    }

    // The verdict's reasons are the engine's sentences: in German they are German, in the panel,
    // the log and the report written from the result document, with the numbers in German form.
    void theVerdictsReasonsAreInTheStudiosLanguage() {
        const QString folder = QString(MRC_TEST_TMP_DIR) + "/sample-reasons-de";
        const mrc::sample::SampleScene scene = mrc::sample::generateSampleScene({});
        QVERIFY(mrc::studio::applyLanguage(*qApp, "de"));
        mrc::studio::MainWindow window;
        QVERIFY(openSample(window, folder, scene));
        mrc::studio::RegistrationPanel* panel = window.registrationPanel();
        // The verdict doubts the slide, and says why.
        chooseTheFineOnlySlide(*panel);
        panel->refineFromCurrentPose();
        QTRY_VERIFY_WITH_TIMEOUT(!panel->running(), 120000);
        QCOMPARE(panel->runs().size(), std::size_t(1));
        const auto& reasons = panel->runs().front()->result.validity.reasons;
        QVERIFY(!reasons.empty());
        const QString english = QString::fromStdString(reasons.front().text());
        QVERIFY2(english.startsWith("doubtful: moved "), qPrintable(english));
        const QString verdict = panel->verdictText();
        window.grab().save(QString(MRC_TEST_TMP_DIR) + "/window-reasons-de.png");
        QVERIFY2(verdict.contains(QString::fromUtf8("zweifelhaft: um ")) && verdict.contains(QString::fromUtf8("auf dem Ziel")),
                 qPrintable(verdict));
        QVERIFY2(QRegularExpression("um \\d+,\\d\\d m entlang").match(verdict).hasMatch(), qPrintable(verdict));  // 0,45 m
        QVERIFY2(!verdict.contains("doubtful:") && !verdict.contains("the pose may have slid"), qPrintable(verdict));
        QVERIFY2(window.logText().contains(QString::fromUtf8("zweifelhaft: um ")), qPrintable(window.logText()));
        // The panel fits its dock at 1400 px, in German's longer words too: nothing of it (the
        // verdict's end, the Verdict column) lies past a horizontal scroll.
        QScrollArea* area = nullptr;
        for (QWidget* w = panel->parentWidget(); w && !area; w = w->parentWidget()) area = qobject_cast<QScrollArea*>(w);
        QVERIFY(area);
        QVERIFY2(!area->horizontalScrollBar()->isVisible(),
                 qPrintable(QString("the panel needs %1 px, the dock gives %2").arg(panel->minimumSizeHint().width()).arg(area->viewport()->width())));
        // The report reads the reasons back from the result document, still as sentences.
        QVERIFY(window.writeReport(0, folder + "/report.html", folder + "/report.pdf"));
        QFile html(folder + "/report.html");
        QVERIFY(html.open(QIODevice::ReadOnly));
        const QString page = QString::fromUtf8(html.readAll());
        QVERIFY2(page.contains(QString::fromUtf8("zweifelhaft: um ")) && !page.contains("doubtful: moved"), "the report's reasons in German");
        // A change of language shows the shown verdict in the new one.
        QVERIFY(mrc::studio::applyLanguage(*qApp, "zh_CN"));
        QTRY_VERIFY2(panel->verdictText().contains(QString::fromUtf8("存疑：沿")), qPrintable(panel->verdictText()));
        QCOMPARE(panel->resultsTable()->item(0, 5)->text(), QString::fromUtf8("存疑"));
        QVERIFY(mrc::studio::applyLanguage(*qApp, "en"));
        QTRY_VERIFY2(panel->verdictText().contains(english.toHtmlEscaped()), qPrintable(panel->verdictText()));
    }

    // "Refine from current pose" on a model that was never placed: the fine stage alone slides the
    // sample room along its walls. The panel must not call that registered. (With the verdict's
    // turn search on, the default, the room is found again from there: checked at the end.)
    void refineFromAnUnplacedModelIsNotCalledRegistered() {
        const mrc::sample::SampleScene scene = mrc::sample::generateSampleScene({});
        mrc::studio::MainWindow window;
        QVERIFY(openSample(window, QString(MRC_TEST_TMP_DIR) + "/sample-unplaced", scene));
        mrc::studio::RegistrationPanel* panel = window.registrationPanel();
        chooseTheFineOnlySlide(*panel);
        QCOMPARE(panel->currentParams().fitness_distance_m, 0.1);
        QVERIFY(!panel->currentParams().turns.enabled);
        panel->refineFromCurrentPose();
        QTRY_VERIFY_WITH_TIMEOUT(!panel->running(), 120000);
        QCOMPARE(panel->runs().size(), std::size_t(1));
        const auto& run = *panel->runs().front();
        const double error_m = run.result.transform.translationErrorMetres(scene.reconstruction_to_scan);
        const QString verdict = panel->verdictText();
        window.grab().save(QString(MRC_TEST_TMP_DIR) + "/window-refine-unplaced.png");
        qInfo("refine from identity: %.3f m from the truth; verdict: %s", error_m,
              qPrintable(QString(verdict).remove(QRegularExpression("<[^>]*>"))));
        QVERIFY2(error_m > 0.05, "the premise: from identity the fine stage alone does not find the room");
        QVERIFY2(run.result.fitness > 0.3, "the premise: fitness alone would pass it");
        QVERIFY2(run.result.validity.doubtful, qPrintable(verdict));
        QVERIFY2(verdict.contains("Doubtful") && !verdict.contains("✔"), qPrintable(verdict));
        QCOMPARE(panel->resultsTable()->item(0, 5)->text(), QString("doubtful"));

        // The turn search on: from where the fine stage leaves it, a turn of the room moved onto
        // the scan's middle is the truth, and the verdict says it turned.
        panel->parameters()->setValue("try_turns", 1);
        panel->refineFromCurrentPose();
        QTRY_VERIFY_WITH_TIMEOUT(!panel->running(), 120000);
        QCOMPARE(panel->runs().size(), std::size_t(2));
        const auto& found = *panel->runs().back();
        QVERIFY2(found.result.transform.translationErrorMetres(scene.reconstruction_to_scan) < 0.02, qPrintable(panel->verdictText()));
        QVERIFY2(found.result.validity.valid, qPrintable(panel->verdictText()));
        QVERIFY2(panel->verdictText().contains("turned:"), qPrintable(panel->verdictText()));
    }

    // Cancel stops a run: no result is added and the panel says so.
    void cancelMidRun() {
        if (!QFile::exists(kSource)) QSKIP("shared data not found");
        mrc::studio::MainWindow window;
        QCOMPARE(window.openFiles({kSource, kTarget}), 2);
        mrc::studio::RegistrationPanel* panel = window.registrationPanel();
        panel->setPreset("robust");  // the longest
        panel->run();
        QVERIFY(panel->running());
        panel->cancel();
        QTRY_VERIFY_WITH_TIMEOUT(!panel->running(), 60000);
        QCOMPARE(panel->runs().size(), std::size_t(0));
        QVERIFY(window.logText().contains("Registration cancelled."));
    }

    // Inspecting: correspondences as lines (thinned), the residual map with its colour bar, the
    // before and coarse poses, and the animation between coarse and final.
    void inspectTheResult() {
        if (!QFile::exists(kSource)) QSKIP("shared data not found");
        mrc::studio::MainWindow window;
        window.viewport()->setFixedSize(640, 420);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QCOMPARE(window.openFiles({kSource, kTarget}), 2);
        mrc::studio::RegistrationPanel* panel = window.registrationPanel();
        panel->run();
        QTRY_VERIFY_WITH_TIMEOUT(!panel->running(), 120000);
        QCOMPARE(panel->runs().size(), std::size_t(1));
        const auto& run = *panel->runs().front();
        mrc::studio::ResultView* view = window.resultView();
        QCOMPARE(view->correspondencesDrawn(), std::size_t(0));
        mrc::studio::ResultDisplay display = panel->display();
        display.correspondences = true;
        display.residual_map = true;
        panel->setDisplay(display);
        QCOMPARE(view->correspondencesDrawn(), run.result.coarse_correspondences.size());
        QVERIFY(view->colourBarShown());
        window.viewport()->grabFramebuffer().save(QString(MRC_TEST_TMP_DIR) + "/viewport-residuals-correspondences.png");
        // Residuals to the scan's local plane: smaller than to its nearest points (the spacing goes).
        const double nearest_median = run.residuals.median_m;
        display.residual_to_plane = true;
        panel->setDisplay(display);
        QVERIFY(run.residual_mode == mrc::registration::ResidualMode::LocalPlane);
        QVERIFY2(run.residuals.median_m < nearest_median, qPrintable(QString("%1 vs %2").arg(run.residuals.median_m).arg(nearest_median)));
        display.residual_to_plane = false;
        panel->setDisplay(display);
        QCOMPARE(run.residuals.median_m, nearest_median);
        display.correspondence_percent = 10;
        panel->setDisplay(display);
        QVERIFY(view->correspondencesDrawn() <= run.result.coarse_correspondences.size() / 10 + 1);
        display.pose = mrc::studio::ResultDisplay::Pose::Before;
        panel->setDisplay(display);
        QVERIFY(matrixDifference(window.assets()[0].placement, mrc::Transform{}) < 1e-12);
        display.pose = mrc::studio::ResultDisplay::Pose::Coarse;
        display.residual_map = false;
        panel->setDisplay(display);
        QVERIFY(!view->colourBarShown());
        QVERIFY(matrixDifference(view->shownPose(), run.result.coarse_transform) < 1e-12);
        display.animate = true;
        panel->setDisplay(display);
        // The animation moves between the two poses: samples over its 1.6 s sweep lie strictly
        // between them (farther than rounding from both) and differ from one another.
        const double span = matrixDifference(run.result.coarse_transform, run.result.transform);
        QVERIFY2(span > 1e-4, "coarse and final poses must differ for this check");
        std::vector<mrc::Transform> samples;
        for (int i = 0; i < 4; ++i) {
            QTest::qWait(300);
            samples.push_back(view->shownPose());
        }
        int between = 0;
        for (const auto& pose : samples)
            between += matrixDifference(pose, run.result.coarse_transform) > 1e-3 * span &&
                       matrixDifference(pose, run.result.transform) > 1e-3 * span;
        QVERIFY2(between >= 2, qPrintable(QString("%1 of 4 samples between the poses").arg(between)));
        QVERIFY(matrixDifference(samples.front(), samples.back()) > 1e-3 * span);
        display = {};
        panel->setDisplay(display);
        QVERIFY(matrixDifference(window.assets()[0].placement, run.result.transform) < 1e-9);
        window.grab().save(QString(MRC_TEST_TMP_DIR) + "/window-inspect.png");

        // The desktop 3D Slider: the scan inside a hemisphere in the source; moving it changes the view.
        const QImage plain = window.viewport()->grabFramebuffer();
        display.slider = true;
        display.overlay_colours = false;
        panel->setDisplay(display);
        QVERIFY(view->sliderShown());
        QVERIFY(!window.assets()[0].prop->GetVisibility() && !window.assets()[1].prop->GetVisibility());  // the preview stands in
        const QImage with_slider = window.viewport()->grabFramebuffer();
        with_slider.save(QString(MRC_TEST_TMP_DIR) + "/viewport-3d-slider.png");
        auto* sphere = vtkSphereRepresentation::SafeDownCast(view->sliderWidget()->GetRepresentation());
        double centre[3];
        sphere->GetCenter(centre);
        centre[0] += 5.0;
        sphere->SetCenter(centre);
        view->sliderWidget()->InvokeEvent(vtkCommand::InteractionEvent);
        QVERIFY(std::abs(view->sliderProp()->sliderCentre().x() - centre[0]) < 1e-9);
        const QImage moved = window.viewport()->grabFramebuffer();
        moved.save(QString(MRC_TEST_TMP_DIR) + "/viewport-3d-slider-moved.png");
        QVERIFY(moved != with_slider);
        display.slider = false;
        panel->setDisplay(display);
        QVERIFY(!view->sliderShown());
        QVERIFY(window.assets()[0].prop->GetVisibility() && window.assets()[1].prop->GetVisibility());
        Q_UNUSED(plain);
        // The user's own look for the source in Properties: "Contrasting colours" lets go of it.
        display.overlay_colours = true;
        panel->setDisplay(display);
        QVERIFY(panel->display().overlay_colours);
        window.sceneTree()->selectAsset(0);
        mrc::studio::AssetAppearance own = window.assets()[0].appearance;
        own.single_colour = true;
        own.colour = {0.1f, 0.9f, 0.1f};
        window.assetPanel()->setAppearance(own);
        QVERIFY(!panel->display().overlay_colours);
        QVERIFY(window.assets()[0].appearance.single_colour && window.assets()[0].appearance.colour[1] > 0.8f);
    }

    // Manual alignment: three point pairs, solved with Umeyama (rigid, then with scale), each pair's
    // residual shown; the move, nudges and a registration all undo and redo.
    void pointPairsNudgesAndUndo() {
        const QString scan = QString(MRC_SHARED_DATA_DIR) + "/scans/open3d-redwood-livingroom-fragment.pcd";
        if (!QFile::exists(scan) || !QFile::exists(kSource)) QSKIP("shared data not found");
        mrc::studio::MainWindow window;
        QCOMPARE(window.openFiles({kSource, scan}), 2);
        mrc::studio::AlignmentPanel* align = window.alignmentPanel();
        QCOMPARE(align->source(), 0);
        QCOMPARE(align->target(), 1);
        // A known motion: 30° about z, then (1, -2, 0.5) m; four pairs from it (the last for a residual check).
        Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
        m.block<3, 3>(0, 0) = Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        m.block<3, 1>(0, 3) = Eigen::Vector3d(1, -2, 0.5);
        const mrc::Transform truth = mrc::Transform::fromMatrix(m);
        const std::vector<Eigen::Vector3d> picks = {{0, 0, 0}, {2, 0, 0}, {0, 3, 0.2}};
        align->addPair(picks[0], truth.apply(picks[0]));
        align->addPair(picks[1], truth.apply(picks[1]));
        QVERIFY(!align->solve());  // two are not enough
        // The third as picked in the viewport (world points; the target sits at identity).
        QVERIFY2(align->nextPickText().contains("on the source"), qPrintable(align->nextPickText()));
        align->addPickedPoint(picks[2]);
        QVERIFY2(align->nextPickText().contains("on the target"), qPrintable(align->nextPickText()));
        align->addPickedPoint(truth.apply(picks[2]));
        QCOMPARE(align->pairCount(), std::size_t(3));
        const auto solved = align->solve();
        QVERIFY(solved.has_value());
        QVERIFY(matrixDifference(*solved, truth) < 1e-9);
        QCOMPARE(align->pairResidualsM().size(), std::size_t(3));
        for (double r : align->pairResidualsM()) QVERIFY(r < 1e-9);
        QVERIFY(align->apply());
        QVERIFY(matrixDifference(window.assets()[0].placement, truth) < 1e-9);
        // With scale: target points twice as far apart.
        align->clearPairs();
        for (const auto& p : picks) align->addPair(p, 2.0 * p);
        align->withScale()->setChecked(true);
        const auto scaled = align->solve();
        QVERIFY(scaled && std::abs(scaled->scale() - 2.0) < 1e-9);
        align->withScale()->setChecked(false);
        // Collinear pairs cannot be solved: a message, no move.
        align->clearPairs();
        for (int i = 0; i < 3; ++i) align->addPair(Eigen::Vector3d(i, 0, 0), Eigen::Vector3d(i, 0, 0));
        QVERIFY(!align->apply());

        QUndoStack* undo = window.undoStack();
        const int steps = undo->count();
        align->nudge(0, +1, false);  // +x by the step (1 cm)
        align->nudge(0, +1, false);  // merges with the first
        QCOMPARE(undo->count(), steps + 1);
        QVERIFY((window.assets()[0].placement.translation() - truth.translation() - Eigen::Vector3d(0.02, 0, 0)).norm() < 1e-9);
        align->nudge(2, -1, true);  // turns about the source's centre: the merge key is the same, one step still
        undo->undo();
        QVERIFY(matrixDifference(window.assets()[0].placement, truth) < 1e-9);
        undo->undo();  // the point-pair alignment
        QVERIFY(matrixDifference(window.assets()[0].placement, mrc::Transform{}) < 1e-12);
        undo->redo();
        QVERIFY(matrixDifference(window.assets()[0].placement, truth) < 1e-9);

        // The handles: a drag of the box by (0, 0.5, 0) m moves the source by as much, undoably.
        align->setHandlesShown(true);
        QVERIFY(align->handlesShown());
        auto* box = vtkBoxRepresentation::SafeDownCast(align->handles()->GetRepresentation());
        vtkNew<vtkTransform> shift;
        shift->Translate(0, 0.5, 0);
        box->SetTransform(shift);
        align->handles()->InvokeEvent(vtkCommand::EndInteractionEvent);
        QVERIFY((window.assets()[0].placement.translation() - truth.translation() - Eigen::Vector3d(0, 0.5, 0)).norm() < 1e-9);
        undo->undo();
        QVERIFY(matrixDifference(window.assets()[0].placement, truth) < 1e-9);
        align->setHandlesShown(false);
    }

    // Projects: save and open again (assets, looks, placements, runs, anchor); a killed session's
    // autosave is found and recovered; a broken project file is refused with its name.
    // Removing an asset takes the runs that used it along and renumbers the others; undo restores both.
    void removingAnAssetKeepsTheRunsRight() {
        QStringList paths;
        for (const char* name : {"a", "b", "c"}) {
            mrc::PointCloud cloud;
            for (int i = 0; i < 30; ++i) cloud.addPoint({float(i) * 0.05f, float(name[0] - 'a'), 0.0f});
            paths << QString(MRC_TEST_TMP_DIR) + "/runs-" + name + ".ply";
            mrc::io::writePlyPointCloud(paths.back().toStdString(), cloud);
        }
        mrc::studio::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QCOMPARE(window.openFiles(paths), 3);
        auto* panel = window.registrationPanel();
        auto run = std::make_shared<mrc::studio::RegistrationRun>();
        run->id = 1;
        run->source_index = 1;
        run->target_index = 2;
        run->source_path = paths[1];
        run->target_path = paths[2];
        panel->addRun(run);
        window.removeAsset(0);  // not in the run: the run's indices close the gap
        QCOMPARE(panel->runs().size(), std::size_t(1));
        QCOMPARE(panel->runs()[0]->source_index, 0);
        QCOMPARE(panel->runs()[0]->target_index, 1);
        window.removeAsset(0);  // the run's source: the run goes too
        QVERIFY(panel->runs().empty());
        window.undoStack()->undo();
        QCOMPARE(panel->runs().size(), std::size_t(1));
        QCOMPARE(window.assets()[static_cast<std::size_t>(panel->runs()[0]->source_index)].path, paths[1]);
        window.undoStack()->undo();
        QCOMPARE(panel->runs()[0]->source_index, 1);
        QCOMPARE(panel->runs()[0]->target_index, 2);
        QCOMPARE(window.assets()[2].path, paths[2]);
    }

    // Each shared file drawn by the studio and by `mrcompare render` from the default view: the
    // same silhouette, the same way up (upside down it matches worse for the shapes that have an up).
    void studioAndCliAgreeOnEachSharedFile() {
        struct Case {
            const char* file;
            bool has_an_up;  // asymmetric top to bottom
        };
        const Case cases[] = {{"gaussians/biker.spz", true}, {"gaussians/guitar.compressed.ply", true},
                              {"meshes/habitat-simple_room.glb", false}, {"meshes/tinyobjloader-cornell_box.obj", false},
                              {"scans/open3d-redwood-livingroom-fragment.pcd", false}};
        int checked = 0;
        for (const Case& c : cases) {
            const QString path = QString(MRC_SHARED_DATA_DIR) + "/" + c.file;
            if (!QFile::exists(path)) continue;
            mrc::studio::MainWindow window;
            window.viewport()->setFixedSize(320, 240);
            window.show();
            QVERIFY(QTest::qWaitForWindowExposed(&window));
            const QImage empty = window.viewport()->grabFramebuffer();
            QCOMPARE(window.openFiles({path}), 1);
            window.viewport()->setStandardView(mrc::studio::StandardView::Iso);
            const QImage studio = window.viewport()->grabFramebuffer();
            const QString png = QString(MRC_TEST_TMP_DIR) + "/cli-" + QFileInfo(path).fileName() + ".png";
            QProcess render;
            render.start(MRC_CLI_PATH, {"render", path, "--size", "320x240", "--out", png});
            QVERIFY(render.waitForFinished(120000));
            QVERIFY2(render.exitCode() == 0, qPrintable(QString::fromUtf8(render.readAllStandardError())));
            const QImage cli(png);
            QVERIFY(!cli.isNull());
            studio.save(QString(MRC_TEST_TMP_DIR) + "/studio-" + QFileInfo(path).fileName() + ".png");
            const auto a = silhouette(studio, &empty, {}), b = silhouette(cli, nullptr, QColor(102, 102, 102));
            const double same = overlap(a, b), flipped = overlap(a, b, true);
            qInfo("%s: silhouettes overlap %.2f (%.2f with the CLI's upside down)", c.file, same, flipped);
            QVERIFY2(same > 0.6, qPrintable(QString("%1: the studio and the CLI draw it differently (%2)").arg(c.file).arg(same)));
            if (c.has_an_up) QVERIFY2(same > flipped + 0.1, qPrintable(QString("%1: up is not told apart (%2 vs %3)").arg(c.file).arg(same).arg(flipped)));
            ++checked;
        }
        if (checked == 0) QSKIP("shared data not found");
    }

    void projectSaveOpenKillAndRecover() {
        if (!QFile::exists(kSource)) QSKIP("shared data not found");
        const QString project = QString(MRC_TEST_TMP_DIR) + "/pair.mrcproj";
        mrc::Transform registered;
        {
            mrc::studio::MainWindow window;
            QCOMPARE(window.openFiles({kSource, kTarget}), 2);
            QVERIFY(window.isModified());
            mrc::studio::RegistrationPanel* panel = window.registrationPanel();
            panel->setPreset("fast");
            panel->run();
            QTRY_VERIFY_WITH_TIMEOUT(!panel->running(), 120000);
            QCOMPARE(panel->runs().size(), std::size_t(1));
            registered = panel->runs().front()->result.transform;
            mrc::studio::RegistrationPanel::Anchor anchor;
            anchor.name = "office";
            panel->setAnchor(anchor);
            window.alignmentPanel()->addPair({0.1, 0.2, 0.3}, {1.0, 2.0, 3.0});  // point pairs are work too
            window.alignmentPanel()->addPickedPoint({0.5, 0.5, 0.5});             // and the open one
            QVERIFY(window.saveProject(project));
            QVERIFY(!window.isModified());
            QVERIFY(window.windowTitle().startsWith("pair.mrcproj"));
        }
        {
            mrc::studio::MainWindow window;
            QVERIFY(window.openProject(project));
            QCOMPARE(window.assets().size(), std::size_t(2));
            QVERIFY(matrixDifference(window.assets()[0].placement, registered) < 1e-9);
            mrc::studio::RegistrationPanel* panel = window.registrationPanel();
            QCOMPARE(panel->runs().size(), std::size_t(1));
            QVERIFY(matrixDifference(panel->runs().front()->result.transform, registered) < 1e-9);
            QCOMPARE(panel->runs().front()->params.features.voxel_m, mrc::registration::preset("fast").features.voxel_m);
            QCOMPARE(panel->anchor().name, QString("office"));
            const auto pairs = window.alignmentPanel()->pairs();
            QCOMPARE(pairs.size(), std::size_t(2));
            QVERIFY(pairs[0].first && pairs[0].second && (*pairs[0].second - Eigen::Vector3d(1, 2, 3)).norm() < 1e-12);
            QVERIFY(pairs[1].first && !pairs[1].second);
            QVERIFY(!window.isModified());
        }
        // A killed studio leaves its autosave; a new session finds it and recovers the assets.
        const QString autosaves = QString(MRC_TEST_TMP_DIR) + "/autosave";
        QDir(autosaves).removeRecursively();
        QProcess studio;
        QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
        environment.insert("QT_QPA_PLATFORM", "xcb");
        studio.setProcessEnvironment(environment);
        studio.start(MRC_STUDIO_PATH, {"--autosave-interval", "200", "--autosave-dir", autosaves, "--no-recovery", kSource, kTarget});
        QVERIFY(studio.waitForStarted());
        const QString autosave = autosaves + QStringLiteral("/autosave-%1.mrcproj").arg(studio.processId());
        QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(autosave), 30000);
        QTest::qWait(500);  // both files loaded and autosaved
        studio.kill();
        QVERIFY(studio.waitForFinished(10000));
        const QStringList lost = mrc::studio::MainWindow::recoverableSessions(autosaves);
        QCOMPARE(lost.size(), 1);
        {
            mrc::studio::MainWindow window;
            QVERIFY(window.openProject(lost.first()));
            window.markRecovered(lost.first());
            QVERIFY(window.assets().size() >= 1);
            QVERIFY(window.isModified());
            QVERIFY(window.projectPath().isEmpty());
        }
        // A project whose second asset went missing opens with the first, without the runs, and says so.
        {
            QFile saved_project(project);
            QVERIFY(saved_project.open(QIODevice::ReadOnly));
            nlohmann::json doc = nlohmann::json::parse(saved_project.readAll().toStdString());
            doc["assets"][1]["path"] = "/nonexistent/scan.ply";
            doc["assets"][1]["relative_path"] = nullptr;
            const QString moved = QString(MRC_TEST_TMP_DIR) + "/missing-asset.mrcproj";
            std::ofstream(moved.toStdString()) << doc.dump();
            mrc::studio::MainWindow window;
            QVERIFY(!window.openProject(moved));
            QCOMPARE(window.assets().size(), std::size_t(1));
            QCOMPARE(window.registrationPanel()->runs().size(), std::size_t(0));
            QVERIFY(window.logText().contains("/nonexistent/scan.ply"));
            QVERIFY(window.logText().contains("registrations are left out"));
        }
        // Broken projects: truncated, or another kind of JSON.
        const QString broken = QString(MRC_TEST_TMP_DIR) + "/broken.mrcproj";
        QFile file(broken);
        QVERIFY(file.open(QIODevice::WriteOnly));
        QFile saved(project);
        QVERIFY(saved.open(QIODevice::ReadOnly));
        file.write(saved.readAll().left(300));
        file.close();
        mrc::studio::MainWindow window;
        QVERIFY(!window.openProject(broken));
        QVERIFY(window.logText().contains("broken.mrcproj"));
        QVERIFY(window.assets().empty());
    }
};

QTEST_MAIN(RegistrationPanelTest)
#include "test_registration_panel.moc"
