// The studio's main window under a real display (Xvfb with the xcb platform in CI).
#include "app/language.h"
#include "app/main_window.h"
#include "filters/filter_panel.h"
#include "scene/scene_tree.h"
#include "viewport/vtk_viewport.h"

#include "mrc/filters/filters.h"
#include "mrc/io/load.h"

#include <QElapsedTimer>
#include <QSlider>
#include <QTimer>

#include "mrc/io/ply_formats.h"

#include <QApplication>

#include <vtkRenderer.h>
#include <QDir>
#include <QFileInfo>
#include <QMenuBar>
#include <QtTest>

class MainWindowTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("MR-Compare-tests");
        QDir().mkpath(MRC_TEST_TMP_DIR);
    }

    void opensAFileAndShowsItsFacts() {
        mrc::PointCloud cloud;
        for (int i = 0; i < 10; ++i) cloud.addPoint({float(i), 1, 2});
        const QString path = QString(MRC_TEST_TMP_DIR) + "/ten.ply";
        mrc::io::writePlyPointCloud(path.toStdString(), cloud);
        mrc::studio::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QCOMPARE(window.openFiles({path}), 1);
        QVERIFY(window.logText().contains("points        10"));
    }

    void badFileIsLoggedNotFatal() {
        const QString path = QString(MRC_TEST_TMP_DIR) + "/bad.ply";
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("ply\nformat ascii 1.0\nelement vertex 5\n");
        file.close();
        mrc::studio::MainWindow window;
        QCOMPARE(window.openFiles({path}), 0);
        QVERIFY(window.logText().contains("bad.ply"));
    }

    // The viewport shows a shared 3DGS file: a good share of its pixels differ from the empty view.
    void viewportShowsTheSplats() {
        const QString biker = QString(MRC_SHARED_DATA_DIR) + "/gaussians/biker.spz";
        if (!QFile::exists(biker)) QSKIP("shared data not found: gaussians/biker.spz");
        mrc::studio::MainWindow window;
        window.viewport()->setFixedSize(480, 320);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        const QImage empty = window.viewport()->grabFramebuffer();
        QCOMPARE(window.openFiles({biker}), 1);
        const QImage shown = window.viewport()->grabFramebuffer();
        empty.save(QString(MRC_TEST_TMP_DIR) + "/viewport-empty.png");
        shown.save(QString(MRC_TEST_TMP_DIR) + "/viewport-biker.png");
        QCOMPARE(shown.size(), empty.size());
        int changed = 0;
        for (int y = 0; y < shown.height(); ++y)
            for (int x = 0; x < shown.width(); ++x) {
                const QColor a = empty.pixelColor(x, y), b = shown.pixelColor(x, y);
                changed += std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) + std::abs(a.blue() - b.blue()) > 24;  // a dark suit on a dark background
            }
        QVERIFY2(changed > shown.width() * shown.height() / 20, qPrintable(QString("only %1 pixels changed").arg(changed)));
    }

    // Moving the τ slider refilters live: the kept count matches core's filter and the view changes.
    void tauSliderFiltersLive() {
        const QString biker = QString(MRC_SHARED_DATA_DIR) + "/gaussians/biker.spz";
        if (!QFile::exists(biker)) QSKIP("shared data not found: gaussians/biker.spz");
        mrc::studio::MainWindow window;
        window.viewport()->setFixedSize(480, 320);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QCOMPARE(window.openFiles({biker}), 1);
        const auto cloud = std::get<mrc::GaussianCloud>(mrc::io::load(biker.toStdString()).data);
        mrc::studio::FilterPanel* panel = window.filterPanel();
        QVERIFY(panel->isEnabled());
        float median = 0.0f;
        mrc::filters::anisotropyAtMost(cloud, {}, -1.0f, &median);
        QCOMPARE(panel->lastResult().kept, mrc::filters::anisotropyAtMost(cloud, {}, median).size());  // auto at first
        const QImage before = window.viewport()->grabFramebuffer();
        double slowest_ms = 0.0;
        for (const int value : {650, 500, 300}) {  // τ = 10^(-7 + 7 v / 700)
            panel->tauSlider()->setValue(value);
            const float tau = static_cast<float>(std::pow(10.0, -7.0 + 7.0 * value / 700.0));
            QCOMPARE(panel->lastResult().kept, mrc::filters::anisotropyAtMost(cloud, {}, tau).size());
            slowest_ms = std::max(slowest_ms, panel->lastResult().milliseconds);
        }
        const QImage after = window.viewport()->grabFramebuffer();
        QVERIFY(after != before);
        window.grab().save(QString(MRC_TEST_TMP_DIR) + "/window-tau-slider.png");
        qInfo("slowest τ refilter on %zu splats: %.2f ms", cloud.size(), slowest_ms);
    }

    // Loading runs off the GUI thread: cancel drops it at once; a load that runs to the end adds the
    // asset; the event loop keeps turning meanwhile (the longest gap between timer ticks is logged).
    void backgroundLoadingAndCancel() {
        mrc::GaussianCloud cloud;
        cloud.resize(1 << 20, 3);
        for (std::size_t i = 0; i < cloud.size(); ++i)
            cloud.setSplat(i, {double(i % 1000) * 0.01, double(i / 1000 % 1000) * 0.01, 0.0}, Eigen::Quaterniond::Identity(),
                           {0.01, 0.01, 0.001}, 0.5, {0.5, 0.5, 0.5});
        const QString path = QString(MRC_TEST_TMP_DIR) + "/million.ply";
        mrc::io::writePlyGaussians(path.toStdString(), cloud);
        mrc::studio::MainWindow window;
        window.viewport()->setFixedSize(320, 240);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));

        window.openInBackground({path, path});
        QVERIFY(window.isLoading());
        window.cancelLoading();
        QVERIFY(!window.isLoading());
        QTest::qWait(1500);  // whatever the worker finishes now is dropped
        QVERIFY(!window.filterPanel()->isEnabled());
        QVERIFY(window.logText().contains("Loading cancelled."));

        // Gaps between timer ticks while the worker reads the file, until the handover to the GUI
        // thread (after which the first frame renders: with llvmpipe, software rendering).
        QElapsedTimer clock;
        qint64 last = 0, longest_while_loading = 0, loaded_ms = -1;
        QTimer ticker;
        connect(&ticker, &QTimer::timeout, [&] {
            if (loaded_ms < 0 && window.filterPanel()->isEnabled()) loaded_ms = clock.elapsed();
            if (loaded_ms < 0) longest_while_loading = std::max(longest_while_loading, clock.elapsed() - last);
            last = clock.elapsed();
        });
        clock.start();
        ticker.start(10);
        window.openInBackground({path});
        QTRY_VERIFY_WITH_TIMEOUT(!window.isLoading(), 20000);
        QTRY_VERIFY_WITH_TIMEOUT(loaded_ms >= 0, 20000);
        const qint64 first_frame_done = clock.elapsed();
        ticker.stop();
        QVERIFY(window.filterPanel()->isEnabled());
        QCOMPARE(window.filterPanel()->lastResult().total, cloud.size());
        QVERIFY2(longest_while_loading < 1000, "the GUI thread stalled while the worker was loading");
        qInfo("1 M-splat file: on screen after %lld ms; longest GUI-thread gap while the worker loaded %lld ms",
              first_frame_done, longest_while_loading);
        // τ slider latency on the million: the filter update and the mask handed to the renderer.
        double slowest_filter_ms = 0.0, slowest_change_ms = 0.0;
        for (const int value : {100, 300, 500, 650, 699}) {
            QElapsedTimer change;
            change.start();
            window.filterPanel()->tauSlider()->setValue(value);
            slowest_change_ms = std::max(slowest_change_ms, change.nsecsElapsed() / 1e6);
            slowest_filter_ms = std::max(slowest_filter_ms, window.filterPanel()->lastResult().milliseconds);
        }
        qInfo("τ slider on 1 M splats: filter at most %.2f ms, whole change (filter, mask, style) at most %.2f ms",
              slowest_filter_ms, slowest_change_ms);
    }

    // Every shared 3DGS file and a shared scan: the scene tree groups them with the right counts,
    // the properties show the selected one, and hiding an asset changes the view.
    void sceneTreeAndProperties() {
        const QString dir = QString(MRC_SHARED_DATA_DIR);
        const QString scan = dir + "/scans/open3d-redwood-livingroom-fragment.pcd";
        if (!QFile::exists(scan)) QSKIP("shared data not found");
        QStringList files = QDir(dir + "/gaussians").entryList(QDir::Files, QDir::Name);
        for (QString& f : files) f = dir + "/gaussians/" + f;
        mrc::studio::MainWindow window;
        window.viewport()->setFixedSize(400, 300);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QCOMPARE(window.openFiles(files), files.size());
        QCOMPARE(window.openFiles({scan}), 1);
        mrc::studio::SceneTree* tree = window.sceneTree();
        QCOMPARE(tree->topLevelItem(0)->childCount(), files.size());  // reconstructions
        QCOMPARE(tree->topLevelItem(1)->childCount(), 1);             // scans
        for (int i = 0; i < files.size(); ++i) {
            const auto cloud = std::get<mrc::GaussianCloud>(mrc::io::load(files[i].toStdString()).data);
            QCOMPARE(tree->topLevelItem(0)->child(i)->text(1), QLocale().toString(static_cast<qulonglong>(cloud.size())));
        }
        const auto points = std::get<mrc::PointCloud>(mrc::io::load(scan.toStdString()).data);
        QCOMPARE(tree->topLevelItem(1)->child(0)->text(1), QLocale().toString(static_cast<qulonglong>(points.size())));
        QVERIFY(window.propertiesText().contains("open3d-redwood-livingroom-fragment.pcd"));  // the newest is selected
        tree->setCurrentItem(tree->topLevelItem(0)->child(0));
        QVERIFY(window.propertiesText().contains(QFileInfo(files[0]).fileName()));
        const QImage shown = window.viewport()->grabFramebuffer();
        tree->topLevelItem(1)->child(0)->setCheckState(0, Qt::Unchecked);  // hide the scan
        QVERIFY(window.viewport()->grabFramebuffer() != shown);
        window.grab().save(QString(MRC_TEST_TMP_DIR) + "/window-scene.png");
    }

    // Juxtaposition: reconstructions left, scans right, one camera.
    void sideBySideViewportsShareTheCamera() {
        const QString dir = QString(MRC_SHARED_DATA_DIR);
        const QString biker = dir + "/gaussians/biker.spz", scan = dir + "/scans/open3d-redwood-livingroom-fragment.pcd";
        if (!QFile::exists(biker) || !QFile::exists(scan)) QSKIP("shared data not found");
        mrc::studio::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QCOMPARE(window.openFiles({biker, scan}), 2);
        window.setSideBySide(true);
        QVERIFY(window.secondViewport()->isVisible());
        QTest::qWait(100);
        vtkRenderer* left = window.viewport()->renderer();
        vtkRenderer* right = window.secondViewport()->renderer();
        const auto& assets = window.assets();
        QVERIFY(left->HasViewProp(assets[0].prop));  // the splats
        QVERIFY(!left->HasViewProp(assets[1].prop) && right->HasViewProp(assets[1].second_prop));  // the scan
        QCOMPARE(window.viewport()->renderer()->GetActiveCamera(), window.secondViewport()->renderer()->GetActiveCamera());
        const QImage right_image = window.secondViewport()->grabFramebuffer();
        window.grab().save(QString(MRC_TEST_TMP_DIR) + "/window-side-by-side.png");
        window.viewport()->setStandardView(mrc::studio::StandardView::Top);  // moves both
        const QImage right_top = window.secondViewport()->grabFramebuffer();
        right_top.save(QString(MRC_TEST_TMP_DIR) + "/side-by-side-right-top.png");
        QVERIFY(right_top != right_image);
        window.setSideBySide(false);
        QVERIFY(left->HasViewProp(assets[0].prop) && left->HasViewProp(assets[1].prop));
        QVERIFY(!right->HasViewProp(assets[1].second_prop));
    }

    void germanMenus() {
        mrc::studio::MainWindow window;
        QVERIFY(mrc::studio::applyLanguage(*qApp, "de"));
        QCoreApplication::processEvents();
        const auto menus = window.menuBar()->actions();
        QVERIFY(!menus.isEmpty());
        QCOMPARE(menus.first()->text(), QString("&Datei"));
        QVERIFY(mrc::studio::applyLanguage(*qApp, "zh_CN"));
        QCoreApplication::processEvents();
        QCOMPARE(window.menuBar()->actions().first()->text(), QString::fromUtf8("文件(&F)"));
        QVERIFY(mrc::studio::applyLanguage(*qApp, "en"));
        QCoreApplication::processEvents();
        QCOMPARE(window.menuBar()->actions().first()->text(), QString("&File"));
    }
};

QTEST_MAIN(MainWindowTest)
#include "test_main_window.moc"
