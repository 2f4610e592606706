// The study window: a plan made in the plan editor becomes a study file; the experimenter's
// console takes answers from the keyboard (with the unanswered cells marked and the progress
// counted), shows answers the headset stored, keeps changed answers as history, refuses values
// off the scale; with the simulator, it starts the participant's headset session, follows which
// reconstruction the headset shows and shows another from the console. Screenshots of both tabs.
#include "app/headset_launcher.h"
#include "app/main_window.h"
#include "evaluation/evaluation_dialog.h"
#include "study/answer_grid.h"
#include "study/experimenter_console.h"
#include "study/plan_editor.h"
#include "study/study_window.h"

#include "mrc/document/registration_document.h"
#include "mrc/eval/headset_viewpoints.h"
#include "mrc/sample/sample_scene.h"
#include "mrc/study/simulated_study.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QLabel>
#include <QLineEdit>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTabWidget>
#include <QTableWidget>
#include <QtTest>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <fstream>

using namespace mrc::studio;

class StudyConsoleTest : public QObject {
    Q_OBJECT
    QString dir_, lab_, office_;

    // A room: the demo sample's reconstruction as three conditions, registered, and its scan.
    QString writeRoom(const QString& name, const mrc::sample::SampleSceneFiles& files, const mrc::sample::SampleScene& scene) {
        nlohmann::json assets = nlohmann::json::array();
        for (const char* c : {"splatfacto", "mcmc", "postshot"}) {
            const QString copy = dir_ + "/" + name + "_" + c + ".ply";
            QFile::remove(copy);
            QFile::copy(QString::fromStdString(files.reconstruction), copy);
            assets.push_back({{"path", copy.toStdString()}, {"placement", mrc::toJson(mrc::Transform::fromMatrix(scene.reconstruction_to_scan.matrix()))}});
        }
        assets.push_back({{"path", files.scan}});
        const QString project = dir_ + "/" + name + ".mrcproj";
        std::ofstream(project.toStdString()) << nlohmann::json({{"schema", "mrcompare.project/1"}, {"assets", assets},
                                                                {"runs", {{{"id", 1}, {"source", 0}, {"target", 3}}}}, {"selected_run", 0}})
                                                    .dump(2);
        return project;
    }

    void fillPlan(PlanEditor* editor) {
        editor->conditionsEdit()->setText("splatfacto, mcmc, postshot");
        QTableWidget* rooms = editor->roomsTable();
        rooms->setRowCount(2);
        rooms->setItem(0, 0, new QTableWidgetItem("lab"));
        rooms->setItem(0, 1, new QTableWidgetItem(lab_));
        rooms->setItem(1, 0, new QTableWidgetItem("office"));
        rooms->setItem(1, 1, new QTableWidgetItem(office_));
        editor->participantsSpin()->setValue(3);
        editor->designCombo()->setCurrentIndex(editor->designCombo()->findData("williams"));
    }

    void type(QWidget* w, const QString& keys) {
        for (QChar c : keys) QTest::keyClick(w, c.toLatin1());
    }

private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("MR-Compare-tests");
        dir_ = QString(MRC_TEST_TMP_DIR) + "/study";
        QDir(dir_).removeRecursively();
        QDir().mkpath(dir_);
        const auto scene = mrc::sample::generateSampleScene();
        const auto files = mrc::sample::writeSampleScene(scene, dir_.toStdString());
        lab_ = writeRoom("lab", files, scene);
        office_ = writeRoom("office", files, scene);
    }

    void thePlanEditorMakesAStudyAndTheConsoleTakesAnswers() {
        StudyWindow window(nullptr);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        fillPlan(window.planEditor());
        QString problems;
        const auto plan = window.planEditor()->makePlan(&problems);
        QVERIFY2(plan, qPrintable(problems));
        window.planEditor()->showOrders(*plan);
        QCOMPARE(window.planEditor()->ordersTable()->rowCount(), 3);
        QVERIFY2(window.planEditor()->ordersTable()->item(1, 0)->text().startsWith(QString::fromUtf8("office: splatfacto \u2192 postshot \u2192 mcmc")), qPrintable(window.planEditor()->ordersTable()->item(1, 0)->text()));
        window.grab().save(dir_ + "/study-plan.png");
        const QString file = dir_ + "/console.mrcstudy";
        QFile::remove(file);
        QVERIFY2(window.createStudy(file), qPrintable(window.lastMessage()));
        QCOMPARE(window.tabs()->currentWidget(), window.console());

        ExperimenterConsole* console = window.console();
        console->selectParticipant("P01", "lab");
        console->selectQuestionnaire("visual_consistency");
        AnswerGrid* grid = console->grid();
        QCOMPARE(grid->rowCount(), 8);
        QCOMPARE(grid->columnCount(), 3);
        QCOMPARE(grid->item(0, 0)->text(), QString::fromUtf8("\u2014"));  // unanswered, marked
        QCOMPARE(console->answered(), 0);
        grid->setFocus();
        grid->setCurrentCell(0, 0);
        type(grid, "+2");
        QTest::keyClick(grid, Qt::Key_Return);
        // +2 on the -3..+3 display is 6 on the stored 1..7 scale.
        mrc::study::StudyDatabase db(file.toStdString());
        auto answers = db.currentAnswers("P01", "lab");
        QCOMPARE(answers.size(), std::size_t(1));
        QCOMPARE(answers[0].value, 6.0);
        QCOMPARE(answers[0].key.condition, std::string("splatfacto"));
        QCOMPARE(answers[0].device, std::string("console"));
        QCOMPARE(grid->item(0, 0)->text(), QString("+2"));
        QCOMPARE(grid->currentColumn(), 1);  // on to the next reconstruction
        type(grid, "9");
        QTest::keyClick(grid, Qt::Key_Return);
        QVERIFY2(window.lastMessage().contains("not on this scale"), qPrintable(window.lastMessage()));
        QCOMPARE(db.answerCount(), 1);  // nothing written
        // A single keystroke on a 0-3 scale; then a changed answer keeps the first as history.
        console->selectQuestionnaire("ssq");
        QCOMPARE(grid->columnCount(), 1);
        grid->setCurrentCell(0, 0);
        type(grid, "3");
        grid->setCurrentCell(0, 0);
        type(grid, "1");
        answers = db.currentAnswers("P01", "lab");
        QCOMPARE(answers.size(), std::size_t(2));
        QCOMPARE(answers[1].value, 1.0);
        QVERIFY(answers[1].replaces != 0);
        QVERIFY2(grid->item(0, 0)->toolTip().contains("replaced 3"), qPrintable(grid->item(0, 0)->toolTip()));
        QTest::keyClick(grid, Qt::Key_Delete);
        QVERIFY2(window.lastMessage().contains("never deleted"), qPrintable(window.lastMessage()));
        // The headset panel's answers (another process, same file) show up.
        db.record({"P01", "lab", "", "ssq", "fatigue"}, 2, "headset");
        console->refresh();
        QCOMPARE(grid->item(1, 0)->text(), QString("2"));
        QVERIFY(grid->item(1, 0)->toolTip().contains("headset"));
        QCOMPARE(console->answered(), 3);
        QCOMPARE(console->expected(), (8 + 4) * 3 + 6 + 16 + 2);
        window.grab().save(dir_ + "/study-console.png");
        // The export holds them.
        QVERIFY(window.exportCsv(dir_ + "/csv"));
        QVERIFY(QFile::exists(dir_ + "/csv/answers.csv"));
        // Applying a grown plan keeps the participants' orders.
        window.planEditor()->participantsSpin()->setValue(5);
        QVERIFY2(window.applyPlan(), qPrintable(window.lastMessage()));
        QCOMPARE(window.study()->plan().participants.size(), std::size_t(5));
        QCOMPARE(window.study()->plan().participants[0].visits[0].conditions, plan->participants[0].visits[0].conditions);
        // A study that does not open says why.
        QVERIFY(!window.openStudy(dir_ + "/lab.mrcproj"));
        QVERIFY2(window.lastMessage().contains("not a study"), qPrintable(window.lastMessage()));
    }

    void theConsoleRunsAndFollowsTheHeadsetSession() {
        qputenv("MRC_XR_SIM_EYE_SIZE", "64x64");
        qputenv("MRC_XR_SIM_WINDOW", "off");
        qputenv("MRC_XR_SIM_ANCHORS", (dir_ + "/anchors.json").toUtf8());
        // The participant presses A (next reconstruction) after a moment; the session then runs
        // until the console ends it.
        const QString script = dir_ + "/script.json";
        std::ofstream(script.toStdString()) << R"({"keyframes": [{"frame": 0, "head": {"position": [2, 1.6, 2.8]}},
            {"frame": 40, "right": {"buttons": ["a"]}}, {"frame": 41, "right": {"buttons": []}}]})";
        qputenv("MRC_XR_SIM_SCRIPT", script.toUtf8());
        HeadsetLauncher launcher;
        StudyWindow window(&launcher);
        window.show();
        fillPlan(window.planEditor());
        const QString file = dir_ + "/headset.mrcstudy";
        QFile::remove(file);
        QVERIFY2(window.createStudy(file), qPrintable(window.lastMessage()));
        ExperimenterConsole* console = window.console();
        console->selectParticipant("P02", "office");
        console->findChild<QCheckBox*>("console_simulator")->setChecked(true);
        console->findChild<QPushButton*>("console_start")->click();
        QTRY_COMPARE_WITH_TIMEOUT(launcher.state(), HeadsetLauncher::State::Running, 30000);
        QTRY_VERIFY_WITH_TIMEOUT(launcher.linked(), 10000);
        const auto order = window.study()->plan().participant("P02")->visit("office")->conditions;
        // The grid's columns are this participant's order in this room.
        QCOMPARE(console->grid()->horizontalHeaderItem(1)->text(), QString("B  %1").arg(QString::fromStdString(order[1])));
        QTRY_COMPARE_WITH_TIMEOUT(console->headsetShows(), QString("B (%1)").arg(QString::fromStdString(order[1])), 60000);
        auto* show_c = console->findChild<QPushButton*>("console_show_C");
        QVERIFY(show_c && show_c->isEnabled());
        show_c->click();
        QTRY_COMPARE_WITH_TIMEOUT(console->headsetShows(), QString("C (%1)").arg(QString::fromStdString(order[2])), 60000);
        console->findChild<QPushButton*>("console_panel")->click();  // the panel opens in the headset
        QTest::qWait(300);
        window.grab().save(dir_ + "/study-console-headset.png");
        console->findChild<QPushButton*>("console_start")->click();  // End headset session
        QTRY_COMPARE_WITH_TIMEOUT(launcher.state(), HeadsetLauncher::State::Ended, 20000);
        QVERIFY2(launcher.message().contains("the user left"), qPrintable(launcher.message()));
        // The session is recorded in the study, its log joined on export.
        mrc::study::StudyDatabase db(file.toStdString());
        const auto sessions = db.sessions();
        QCOMPARE(sessions.size(), std::size_t(1));
        QCOMPARE(sessions[0].participant, std::string("P02"));
        QVERIFY(QFile::exists(QString::fromStdString(sessions[0].log_path)));
        QFile log(QString::fromStdString(sessions[0].log_path));
        QVERIFY(log.open(QIODevice::ReadOnly));
        const QByteArray text = log.readAll();
        QVERIFY2(text.contains("\"kind\":\"panel\""), "the console opened the panel");
        qunsetenv("MRC_XR_SIM_SCRIPT");
    }

    // Study > Evaluate...: the open reconstruction rendered from a COLMAP viewpoint and compared
    // with an image of that view, through mrcompare beside the studio; the table and the views shown.
    void theEvaluateDialogRunsTheObjectiveEvaluation() {
        const QString room = dir_ + "/evaluate";
        QDir(room).removeRecursively();
        QDir().mkpath(room + "/images");
        // A quad with a marker-like pattern 1.5 m ahead, one camera looking at it.
        cv::Mat texture(256, 256, CV_8UC3, cv::Scalar(255, 255, 255));
        cv::rectangle(texture, cv::Rect(40, 40, 176, 176), cv::Scalar(0, 0, 0), cv::FILLED);
        cv::rectangle(texture, cv::Rect(90, 70, 60, 100), cv::Scalar(255, 255, 255), cv::FILLED);
        cv::imwrite((room + "/pattern.png").toStdString(), texture);
        std::ofstream((room + "/quad.mtl").toStdString()) << "newmtl m\nKd 1 1 1\nmap_Kd pattern.png\n";
        std::ofstream((room + "/quad.obj").toStdString()) << "mtllib quad.mtl\nv -0.3 -0.3 -1.5\nv 0.3 -0.3 -1.5\nv 0.3 0.3 -1.5\nv -0.3 0.3 -1.5\n"
                                                             "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl m\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n";
        std::ofstream((room + "/cameras.txt").toStdString()) << "1 PINHOLE 320 240 260 260 159.5 119.5\n";
        std::ofstream((room + "/images.txt").toStdString()) << "1 0 1 0 0 0 0 0 1 view1.jpg\n\n";
        // The image of the view: the same quad rendered, a little darker (a real camera never matches exactly).
        QProcess render;
        render.start(QCoreApplication::applicationDirPath() + "/mrcompare", {"eval", "render", "--reconstruction", room + "/quad.obj", "--cameras",
                                                                             room + "/cameras.txt", "--images", room + "/images.txt", "--out", room + "/seen"});
        QVERIFY(render.waitForFinished(60000));
        QVERIFY2(render.exitCode() == 0, render.readAllStandardError().constData());
        cv::Mat seen = cv::imread((room + "/seen/view1.png").toStdString(), cv::IMREAD_COLOR);
        QVERIFY(!seen.empty());
        seen.convertTo(seen, -1, 0.9, 0);
        cv::imwrite((room + "/images/view1.png").toStdString(), seen);

        MainWindow window;
        window.show();
        QCOMPARE(window.openFiles({room + "/quad.obj"}), 1);
        EvaluationDialog* dialog = window.showEvaluationDialog();
        QVERIFY(dialog);
        QVERIFY(!dialog->start());  // nothing given yet: says what is missing
        QVERIFY2(dialog->lastMessage().contains("viewpoints"), qPrintable(dialog->lastMessage()));
        dialog->camerasEdit()->setText(room + "/cameras.txt");
        dialog->viewpointsEdit()->setText(room + "/images.txt");
        dialog->imagesEdit()->setText(room + "/images");
        dialog->outputEdit()->setText(room + "/out");
        QSignalSpy finished(dialog, &EvaluationDialog::finished);
        QVERIFY(dialog->start());
        QVERIFY(finished.wait(120000));
        QVERIFY2(finished.takeFirst().at(0).toBool(), qPrintable(dialog->lastMessage()));
        QVERIFY2(dialog->tables().contains("quad"), qPrintable(dialog->tables()));
        QVERIFY(QFile::exists(room + "/out/visual/summary.json"));
        QVERIFY(!dialog->findChild<QLabel*>("evaluation_views")->pixmap().isNull());
        dialog->grab().save(dir_ + "/evaluate-dialog.png");
        // A viewpoint file that names a camera it lacks: the step's own error line is shown.
        std::ofstream((room + "/bad.txt").toStdString()) << "1 0 1 0 0 0 0 0 9 view1.jpg\n\n";
        dialog->viewpointsEdit()->setText(room + "/bad.txt");
        QVERIFY(dialog->start());
        QVERIFY(finished.wait(60000));
        QCOMPARE(finished.takeFirst().at(0).toBool(), false);
        QVERIFY2(dialog->lastMessage().contains("names camera 9"), qPrintable(dialog->lastMessage()));
        // The same view as a TUM trajectory (camera to world: the same 180° turn about x) with its camera.
        QDir().mkpath(room + "/images_tum");
        QFile::copy(room + "/images/view1.png", room + "/images_tum/1.000000.png");
        std::ofstream((room + "/poses.tum").toStdString()) << "1 0 0 0 1 0 0 0\n";
        dialog->camerasEdit()->clear();
        dialog->viewpointsEdit()->clear();
        dialog->trajectoryEdit()->setText(room + "/poses.tum");
        dialog->sizeEdit()->setText("320x240");
        QVERIFY(!dialog->start());  // no camera yet
        QVERIFY2(dialog->lastMessage().contains("fx,fy,cx,cy"), qPrintable(dialog->lastMessage()));
        dialog->intrinsicsEdit()->setText("260, 260, 159.5, 119.5");
        dialog->imagesEdit()->setText(room + "/images_tum");
        dialog->outputEdit()->setText(room + "/out_tum");
        QVERIFY(dialog->start());
        QVERIFY(finished.wait(120000));
        QVERIFY2(finished.takeFirst().at(0).toBool(), qPrintable(dialog->lastMessage()));
        QVERIFY2(dialog->tables().contains("quad"), qPrintable(dialog->tables()));
        QVERIFY(QFile::exists(room + "/out_tum/renders/quad/1.000000.png"));
        // The same view captured in the headset: an OpenXR eye at the origin looking along -z with
        // the camera's field of view; its screenshot named by the time in its window.
        mrc::eval::HeadsetViewpointFile headset;
        mrc::eval::HeadsetViewpoint v;
        v.name = "viewpoint-001";
        for (auto& e : v.eyes) {
            e.width = 320;
            e.height = 240;
            e.fov_left_rad = std::atan(-160.0 / 260);
            e.fov_right_rad = std::atan(160.0 / 260);
            e.fov_up_rad = std::atan(120.0 / 260);
            e.fov_down_rad = -std::atan(120.0 / 260);
        }
        v.start_unix_s = 1798030200.5;
        v.end_unix_s = v.start_unix_s + 3;
        headset.viewpoints.push_back(v);
        mrc::eval::writeHeadsetViewpoints((room + "/viewpoints.json").toStdString(), headset);
        QDir().mkpath(room + "/screenshots");
        const QString shot = "com.oculus.vrshell-" + QDateTime::fromSecsSinceEpoch(1798030201).toString("yyyyMMdd-HHmmss") + ".png";
        QFile::copy(room + "/images/view1.png", room + "/screenshots/" + shot);
        dialog->trajectoryEdit()->clear();
        dialog->headsetViewpointsEdit()->setText(room + "/viewpoints.json");
        dialog->imagesEdit()->setText(room + "/screenshots");
        dialog->outputEdit()->setText(room + "/out_headset");
        QVERIFY(dialog->start());
        QVERIFY(finished.wait(120000));
        QVERIFY2(finished.takeFirst().at(0).toBool(), qPrintable(dialog->lastMessage()));
        QVERIFY2(dialog->tables().contains("quad"), qPrintable(dialog->tables()));
        QVERIFY(QFile::exists(room + "/out_headset/renders/quad/" + QFileInfo(shot).completeBaseName() + ".png"));
        // Markers asked for without a camera and without the headset's viewpoints: said.
        dialog->headsetViewpointsEdit()->clear();
        dialog->trajectoryEdit()->setText(room + "/poses.tum");
        dialog->markersCheck()->setChecked(true);
        QVERIFY(!dialog->start());
        QVERIFY2(dialog->lastMessage().contains("markers' camera"), qPrintable(dialog->lastMessage()));
        dialog->markersCheck()->setChecked(false);
        // A DISTS model goes to eval visual: a missing one fails that step, naming the file.
        dialog->trajectoryEdit()->clear();
        dialog->headsetViewpointsEdit()->setText(room + "/viewpoints.json");
        dialog->distsEdit()->setText(room + "/no-dists.onnx");
        QVERIFY(dialog->start());
        QVERIFY(finished.wait(120000));
        QCOMPARE(finished.takeFirst().at(0).toBool(), false);
        QVERIFY2(dialog->lastMessage().contains("Comparing with the images failed") && dialog->lastMessage().contains("no-dists.onnx"),
                 qPrintable(dialog->lastMessage()));
        dialog->distsEdit()->clear();
    }

    // Report... on a simulated study: the analysis runs off the window's thread (the window stays
    // responsive), then the PDF is printed; its first page says the data are simulated.
    void theReportButtonWritesTheStudyReport() {
        const QString file = dir_ + "/simulated.mrcstudy";
        QFile::remove(file);
        mrc::study::SimulatedStudyRequest request;
        request.participants = 10;
        request.rooms = {"office"};
        mrc::study::writeSimulatedStudy(file.toStdString(), request);
        HeadsetLauncher launcher;
        StudyWindow window(&launcher);
        window.show();
        QVERIFY(!window.findChild<QPushButton*>("study_report")->isEnabled());  // no study yet
        QVERIFY2(window.openStudy(file), qPrintable(window.lastMessage()));
        QVERIFY(window.findChild<QPushButton*>("study_report")->isEnabled());
        QSignalSpy finished(&window, &StudyWindow::reportFinished);
        const QString pdf = dir_ + "/study-report.pdf";
        QFile::remove(pdf);
        QVERIFY(window.startReport(pdf));
        QVERIFY(!window.startReport(pdf));  // one at a time
        QVERIFY(!window.findChild<QPushButton*>("study_report")->isEnabled());
        QVERIFY(finished.wait(120000));
        QCOMPARE(finished.takeFirst().at(0).toBool(), true);
        QVERIFY2(window.lastMessage().contains("Report written") && window.lastMessage().contains("simulated data"), qPrintable(window.lastMessage()));
        QFile written(pdf);
        QVERIFY(written.open(QIODevice::ReadOnly));
        QCOMPARE(written.read(4), QByteArray("%PDF"));
        QVERIFY(QFile::exists(dir_ + "/study-report.html"));
        QVERIFY(window.findChild<QPushButton*>("study_report")->isEnabled());
        // The first page as a picture, to look at.
        QProcess page;
        page.start("pdftoppm", {"-r", "70", "-f", "1", "-l", "3", "-png", pdf, dir_ + "/study-report-page"});
        page.waitForFinished(30000);
    }
};

QTEST_MAIN(StudyConsoleTest)
#include "test_study_console.moc"
