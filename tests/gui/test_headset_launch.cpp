// "Open in headset" in the studio: it starts mrcompare-xr on the current state (a temporary
// project), shows the session's state in the status bar, and a second click ends the session.
// The headset is our simulator: as the active runtime, or offered when no runtime is active.
#include "app/headset_launcher.h"
#include "app/main_window.h"
#include "viewport/headset_mirror.h"
#include "viewport/vtk_viewport.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "mrc/document/registration_document.h"
#include "mrc/eval/headset_viewpoints.h"
#include "mrc/sample/sample_scene.h"

#include <QAction>
#include <QJsonObject>
#include <QDir>
#include <QStandardPaths>
#include <QStatusBar>
#include <QtTest>

#include <csignal>
#include <fstream>

using mrc::studio::HeadsetLauncher;

class HeadsetLaunchTest : public QObject {
    Q_OBJECT
    QString reconstruction_, scan_;

private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("MR-Compare-tests");
        const QString dir = QString(MRC_TEST_TMP_DIR) + "/headset";
        QDir().mkpath(dir);
        const auto files = mrc::sample::writeSampleScene(mrc::sample::generateSampleScene(), dir.toStdString());
        reconstruction_ = QString::fromStdString(files.reconstruction);
        scan_ = QString::fromStdString(files.scan);
        // Small eyes, no window, 72 Hz: the session runs until it is stopped.
        qputenv("MRC_XR_SIM_EYE_SIZE", "64x64");
        qputenv("MRC_XR_SIM_WINDOW", "off");
        qputenv("MRC_XR_SIM_ANCHORS", (dir + "/anchors.json").toUtf8());
        qunsetenv("MRC_XR_SIM_SCRIPT");
        QVERIFY2(!HeadsetLauncher::program().isEmpty(), "mrcompare-xr is built beside the test");
    }

    void startsAndStopsASessionOnTheActiveRuntime() {
        qputenv("XR_RUNTIME_JSON", MRC_XR_SIMULATOR_MANIFEST);
        QString runtime;
        QVERIFY(HeadsetLauncher::runtimeActive(&runtime));
        QVERIFY2(runtime.startsWith("MR-Compare headset simulator"), qPrintable(runtime));
        mrc::studio::MainWindow window;
        window.setConfirmClose(false);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QCOMPARE(window.openFiles({reconstruction_, scan_}), 2);
        QCOMPARE(window.headsetAction()->text(), QString("Open in headset"));
        QVERIFY2(!window.viewpointAction()->isEnabled(), "no viewpoint without a session");
        QFile::remove(window.viewpointsFile());
        window.headsetAction()->trigger();
        HeadsetLauncher* launcher = window.headsetLauncher();
        QVERIFY(launcher->isActive());
        QTRY_COMPARE_WITH_TIMEOUT(launcher->state(), HeadsetLauncher::State::Running, 30000);
        QVERIFY2(window.statusBar()->currentMessage().startsWith("Headset: running"), qPrintable(window.statusBar()->currentMessage()));
        QCOMPARE(window.headsetAction()->text(), QString("Stop headset"));
        // The session's line to the studio: poses come in (a mirror view's data), a command goes out.
        QTRY_VERIFY_WITH_TIMEOUT(launcher->linked(), 10000);
        QTRY_VERIFY_WITH_TIMEOUT(launcher->lastPose().contains("eyes"), 10000);
        int switched_to = -1;
        QString switched_by;
        connect(launcher, &HeadsetLauncher::sessionEvent, this, [&](const QJsonObject& e) {
            if (e.value("kind").toString() == "switch") {
                switched_to = e.value("index").toInt();
                switched_by = e.value("by").toString();
            }
        });
        launcher->sendCommand({{"command", "show"}, {"index", 1}});
        QTRY_COMPARE_WITH_TIMEOUT(switched_to, 1, 10000);
        QCOMPARE(switched_by, QString("studio"));
        // The mirror: the head where the session reports it, in the studio's world (no run: STAGE is the world).
        QTRY_VERIFY_WITH_TIMEOUT(window.headsetMirror() && window.headsetMirror()->visible(), 10000);
        const Eigen::Vector3d head = window.headsetMirror()->headPosition();
        QVERIFY2(std::abs(head.y() - 1.6) < 1e-3, qPrintable(QString::number(head.y())));  // standing at the stage origin
        QVERIFY(head.head<2>().norm() < 1e-3 || std::abs(head.x()) < 1e-3);
        vtkCamera* camera = window.viewport()->renderer()->GetActiveCamera();  // look at the mirrored head
        camera->SetFocalPoint(head.x(), head.y(), head.z());
        camera->SetPosition(head.x() + 0.8, head.y() + 0.5, head.z() + 1.2);
        camera->SetViewUp(0, 1, 0);
        window.viewport()->renderer()->ResetCameraClippingRange();
        window.viewport()->update();
        QTest::qWait(200);
        const QImage shot = window.viewport()->grabFramebuffer();  // for a person to look at
        QVERIFY(shot.width() > 0);
        shot.save(QString(MRC_TEST_TMP_DIR) + "/headset-mirror.png");
        // File > Capture evaluation viewpoint: the session records one into the project's viewpoint
        // file, the status bar following its window of passthrough alone.
        QVERIFY(window.viewpointAction()->isEnabled());
        QStringList viewpoint_states;
        connect(launcher, &HeadsetLauncher::sessionEvent, this, [&](const QJsonObject& e) {
            if (e.value("kind").toString() == "viewpoint") viewpoint_states << e.value("state").toString();
        });
        window.viewpointAction()->trigger();
        QTRY_VERIFY_WITH_TIMEOUT(window.statusBar()->currentMessage().contains("take the headset's screenshot now"), 10000);
        QTRY_COMPARE_WITH_TIMEOUT(viewpoint_states, (QStringList{"started", "recorded"}), 20000);
        QVERIFY2(window.statusBar()->currentMessage().contains("viewpoint-001 recorded in " + window.viewpointsFile()),
                 qPrintable(window.statusBar()->currentMessage()));
        QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(window.viewpointsFile()), 5000);
        const auto viewpoints = mrc::eval::readHeadsetViewpoints(window.viewpointsFile().toStdString());
        QCOMPARE(viewpoints.viewpoints.size(), std::size_t(1));
        QCOMPARE(viewpoints.viewpoints[0].eyes[0].width, 64);
        window.headsetAction()->trigger();  // the second click ends it, as leaving in the headset would
        QTRY_COMPARE_WITH_TIMEOUT(launcher->state(), HeadsetLauncher::State::Ended, 20000);
        QVERIFY2(launcher->message().contains("the user left"), qPrintable(launcher->message()));
        QVERIFY2(!window.headsetMirror()->visible(), "the mirror goes when the session ends");
        const QString temporary = QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
                                      .filePath(QStringLiteral("headset-%1.mrcproj").arg(QCoreApplication::applicationPid()));
        QVERIFY2(!QFile::exists(temporary), "the temporary project goes with the session");
        QCOMPARE(window.headsetAction()->text(), QString("Open in headset"));
    }

    void offersTheSimulatorWhenNoRuntimeIsActive() {
        qputenv("XR_RUNTIME_JSON", QByteArray(MRC_TEST_TMP_DIR) + "/no-such-runtime.json");
        QVERIFY(!HeadsetLauncher::runtimeActive());
        mrc::studio::MainWindow window;
        window.setConfirmClose(false);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QCOMPARE(window.openFiles({reconstruction_}), 1);
        window.setHeadsetSimulatorAnswer(false);  // the user says no: nothing starts
        window.headsetAction()->trigger();
        QVERIFY(!window.headsetLauncher()->isActive());
        QVERIFY2(window.statusBar()->currentMessage().contains("no OpenXR runtime"), qPrintable(window.statusBar()->currentMessage()));
        window.setHeadsetSimulatorAnswer(true);  // yes: the simulator
        window.headsetAction()->trigger();
        QTRY_COMPARE_WITH_TIMEOUT(window.headsetLauncher()->state(), HeadsetLauncher::State::Running, 30000);
        window.headsetLauncher()->stop();
        QTRY_COMPARE_WITH_TIMEOUT(window.headsetLauncher()->state(), HeadsetLauncher::State::Ended, 20000);
    }

    void aCrashOfTheHeadsetProcessLeavesTheStudioRunning() {
        qputenv("XR_RUNTIME_JSON", MRC_XR_SIMULATOR_MANIFEST);
        mrc::studio::MainWindow window;
        window.setConfirmClose(false);
        window.show();
        QCOMPARE(window.openFiles({reconstruction_}), 1);
        window.headsetAction()->trigger();
        QTRY_COMPARE_WITH_TIMEOUT(window.headsetLauncher()->state(), HeadsetLauncher::State::Running, 30000);
        // Kill it as a crash would: the studio says so and goes on.
        QVERIFY(window.headsetLauncher()->processId() > 0);
        ::kill(static_cast<pid_t>(window.headsetLauncher()->processId()), SIGKILL);
        QTRY_COMPARE_WITH_TIMEOUT(window.headsetLauncher()->state(), HeadsetLauncher::State::Ended, 20000);
        QVERIFY2(window.headsetLauncher()->message().contains("crashed"), qPrintable(window.headsetLauncher()->message()));
        QVERIFY(window.isVisible());
        QCOMPARE(window.openFiles({scan_}), 1);  // still working
    }
};

QTEST_MAIN(HeadsetLaunchTest)
#include "test_headset_launch.moc"
