// The studio's main window under a real display (Xvfb with the xcb platform in CI).
#include "app/language.h"
#include "app/main_window.h"
#include "filters/filter_panel.h"
#include "registration/registration_panel.h"
#include "scene/asset_panel.h"
#include "scene/scene_tree.h"
#include "viewport/region_widgets.h"
#include "viewport/vtk_viewport.h"
#include "widgets/parameter_editor.h"

#include "mrc/filters/filters.h"
#include "mrc/io/world_import.h"

#include <QRegularExpression>
#include <QElapsedTimer>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QWheelEvent>
#include <QPushButton>
#include <QSlider>
#include <QTimer>

#include "mrc/io/ply_formats.h"

#include <QApplication>

#include <vtkBoxRepresentation.h>
#include <vtkBoxWidget2.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkRenderer.h>
#include <vtkSphereRepresentation.h>
#include <vtkSphereWidget2.h>
#include <QDir>
#include <QFileInfo>
#include <QDockWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QToolBar>
#include <QUndoCommand>
#include <QUndoStack>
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
        QVERIFY2(QRegularExpression("\\bpoints +10\\n").match(window.logText()).hasMatch(), qPrintable(window.logText()));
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
        const auto cloud = std::get<mrc::GaussianCloud>(mrc::io::loadIntoWorld(biker.toStdString()).data);  // as the studio holds it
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
        // The reconstruction opened as captured and stays so until the user shows the filters.
        QVERIFY(!panel->preview());
        const QImage after = window.viewport()->grabFramebuffer();
        QVERIFY(after == before);
        panel->setPreview(true);
        const QImage shown = window.viewport()->grabFramebuffer();
        QVERIFY(shown != before);
        window.grab().save(QString(MRC_TEST_TMP_DIR) + "/window-tau-slider.png");
        // The user's own move of a filter control turns the preview on by itself.
        panel->setPreview(false);
        QVERIFY(window.viewport()->grabFramebuffer() == before);
        emit panel->tauSlider()->sliderMoved(400);
        QVERIFY(panel->preview());
        // Filter changes are undoable: the slider's moves are one step, back to auto (the median).
        QVERIFY(panel->settings().tau.has_value());
        QVERIFY(window.undoStack()->canUndo());
        while (window.undoStack()->canUndo()) window.undoStack()->undo();
        QVERIFY(!panel->settings().tau.has_value());
        QCOMPARE(panel->lastResult().kept, mrc::filters::anisotropyAtMost(cloud, {}, median).size());
        window.undoStack()->redo();
        QVERIFY(panel->settings().tau.has_value());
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
        QTRY_VERIFY_WITH_TIMEOUT(!window.filterPanel()->filtering(), 20000);  // a million: filtered on a worker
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
        // A base filter change (density on) refilters the million and rebuilds the τ index on a
        // worker: the GUI thread only starts it.
        QElapsedTimer base;
        base.start();
        window.filterPanel()->findChildren<QCheckBox*>().at(3)->setChecked(true);  // preview, crop, box, density
        const double gui_ms = base.nsecsElapsed() / 1e6;
        QVERIFY(window.filterPanel()->filtering());
        QTRY_VERIFY_WITH_TIMEOUT(!window.filterPanel()->filtering(), 20000);
        QVERIFY(window.filterPanel()->baseSettings().density);
        const auto dense = mrc::filters::voxelDensity(cloud.means, mrc::filters::allIndices(cloud.size()), 0.2f, 3);
        const float last_tau = static_cast<float>(std::pow(10.0, -7.0 + 7.0 * 699 / 700.0));
        QCOMPARE(window.filterPanel()->lastResult().kept, mrc::filters::anisotropyAtMost(cloud, dense, last_tau).size());
        // (the wait includes drawing the million on llvmpipe, seconds a frame)
        qInfo("density filter switched on for 1 M splats: GUI thread busy %.2f ms, result shown after %.1f ms", gui_ms,
              base.nsecsElapsed() / 1e6);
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

    // The crop sphere and the box region in the viewport: the panel shows them, a finished drag
    // refilters with the new region, and the kept count is core's for that region.
    void regionWidgetsDriveTheFilters() {
        const QString biker = QString(MRC_SHARED_DATA_DIR) + "/gaussians/biker.spz";
        if (!QFile::exists(biker)) QSKIP("shared data not found: gaussians/biker.spz");
        mrc::studio::MainWindow window;
        window.viewport()->setFixedSize(480, 320);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QCOMPARE(window.openFiles({biker}), 1);
        const auto cloud = std::get<mrc::GaussianCloud>(mrc::io::loadIntoWorld(biker.toStdString()).data);  // as the studio holds it
        mrc::studio::FilterPanel* panel = window.filterPanel();
        mrc::studio::RegionWidgets* regions = window.regionWidgets();
        QVERIFY(!regions->sphereShown() && !regions->boxShown());
        panel->setTau(1.0);  // keep every shape: the regions alone decide
        panel->setCropEnabled(true);
        QVERIFY(regions->sphereShown());
        // A drag of the sphere as the widget finishes it: centre on the first splat, radius 0.3 m.
        const Eigen::Vector3d centre = cloud.mean(0).cast<double>();
        auto* sphere = vtkSphereRepresentation::SafeDownCast(regions->sphereWidget()->GetRepresentation());
        sphere->SetCenter(const_cast<double*>(centre.data()));
        sphere->SetRadius(0.3);
        regions->sphereWidget()->InvokeEvent(vtkCommand::EndInteractionEvent);
        QVERIFY((panel->baseSettings().crop_centre_m - centre).norm() < 0.01);  // the panel shows 2 decimals
        const auto in_sphere = mrc::filters::sphereCrop(cloud.means, mrc::filters::allIndices(cloud.size()),
                                                        panel->baseSettings().crop_centre_m.cast<float>(), 0.3f);
        QCOMPARE(panel->lastResult().kept, mrc::filters::anisotropyAtMost(cloud, in_sphere, 1.0f).size());
        QVERIFY(panel->lastResult().kept < cloud.size());
        window.viewport()->grabFramebuffer().save(QString(MRC_TEST_TMP_DIR) + "/viewport-crop-sphere.png");
        window.grab().save(QString(MRC_TEST_TMP_DIR) + "/window-crop-sphere.png");

        panel->setCropEnabled(false);
        panel->setBoxEnabled(true);
        QVERIFY(!regions->sphereShown() && regions->boxShown());
        const Eigen::AlignedBox3d fitted = panel->baseSettings().box_m;
        QVERIFY((regions->box().min() - fitted.min()).norm() < 1e-6);
        // Drag the box to its lower half in y.
        Eigen::AlignedBox3d half = fitted;
        half.max().y() = fitted.center().y();
        double bounds[6] = {half.min().x(), half.max().x(), half.min().y(), half.max().y(), half.min().z(), half.max().z()};
        vtkBoxRepresentation::SafeDownCast(regions->boxWidget()->GetRepresentation())->PlaceWidget(bounds);
        regions->boxWidget()->InvokeEvent(vtkCommand::EndInteractionEvent);
        QVERIFY((panel->baseSettings().box_m.max() - half.max()).norm() < 1e-6);
        const auto in_box = mrc::filters::boxCrop(cloud.means, mrc::filters::allIndices(cloud.size()), half.cast<float>());
        QCOMPARE(panel->lastResult().kept, mrc::filters::anisotropyAtMost(cloud, in_box, 1.0f).size());
        window.viewport()->grabFramebuffer();  // renders the refiltered frame
        window.grab().save(QString(MRC_TEST_TMP_DIR) + "/window-box-region.png");

        // The settings belong to the asset: select another reconstruction and come back.
        mrc::GaussianCloud other;
        other.resize(10, 0);
        for (std::size_t i = 0; i < other.size(); ++i)
            other.setSplat(i, {double(i), 0, 0}, Eigen::Quaterniond::Identity(), {0.1, 0.1, 0.1}, 0.5, {0.5, 0.5, 0.5});
        const QString other_path = QString(MRC_TEST_TMP_DIR) + "/ten-splats.ply";
        mrc::io::writePlyGaussians(other_path.toStdString(), other);
        const std::size_t kept_in_box = panel->lastResult().kept;
        QCOMPARE(window.openFiles({other_path}), 1);  // selected: the panel shows its defaults
        QVERIFY(!panel->settings().base.box);
        QCOMPARE(panel->lastResult().total, std::size_t(10));
        window.sceneTree()->setCurrentItem(window.sceneTree()->topLevelItem(0)->child(0));
        QVERIFY(panel->settings().base.box && panel->settings().tau && *panel->settings().tau == 1.0);
        QCOMPARE(panel->lastResult().kept, kept_in_box);
        QVERIFY(regions->boxShown());
    }

    // The picker: a splat wall at z = 0 behind a point-cloud wall at z = 0.5, seen from the front
    // (the world's +z; the RDF splats turn about x, which leaves their wall at z = 0);
    // the point under the centre is on the nearer one, then on the splats once the points hide.
    void pickerReportsThePointUnderTheCursor() {
        mrc::GaussianCloud splats;
        splats.resize(101 * 101, 0);
        for (int i = 0; i <= 100; ++i)
            for (int j = 0; j <= 100; ++j)
                splats.setSplat(static_cast<std::size_t>(i * 101 + j), {-1.0 + 0.02 * i, -1.0 + 0.02 * j, 0.0},
                                Eigen::Quaterniond::Identity(), {0.01, 0.01, 0.01}, 0.9, {0.8, 0.3, 0.2});
        mrc::PointCloud wall;
        for (int i = 0; i <= 60; ++i)
            for (int j = 0; j <= 60; ++j) wall.addPoint({float(-0.3 + 0.01 * i), float(-0.3 + 0.01 * j), 0.5f});
        const QString splat_path = QString(MRC_TEST_TMP_DIR) + "/splat-wall.ply", wall_path = QString(MRC_TEST_TMP_DIR) + "/point-wall.ply";
        mrc::io::writePlyGaussians(splat_path.toStdString(), splats);
        mrc::io::writePlyPointCloud(wall_path.toStdString(), wall);
        mrc::studio::MainWindow window;
        window.viewport()->setFixedSize(400, 400);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QCOMPARE(window.openFiles({splat_path, wall_path}), 2);
        window.viewport()->setStandardView(mrc::studio::StandardView::Front);
        QTest::qWait(50);
        const QPointF centre(200, 200);
        auto picked = window.viewport()->pickPoint(centre);
        QVERIFY(picked.has_value());
        QVERIFY2(std::abs(picked->z() - 0.5) < 1e-3 && picked->head<2>().norm() < 0.03,
                 qPrintable(QString("picked %1 %2 %3").arg(picked->x()).arg(picked->y()).arg(picked->z())));
        window.sceneTree()->topLevelItem(1)->child(0)->setCheckState(0, Qt::Unchecked);  // hide the points
        picked = window.viewport()->pickPoint(centre);
        QVERIFY(picked.has_value());
        QVERIFY2(std::abs(picked->z()) < 1e-3 && picked->head<2>().norm() < 0.03,
                 qPrintable(QString("picked %1 %2 %3").arg(picked->x()).arg(picked->y()).arg(picked->z())));
        QVERIFY(!window.viewport()->pickPoint(QPointF(2, 2)).has_value());  // empty space in the corner
        // A double-click there flies to it and reports it; while point pairs are picked it only reports.
        QSignalSpy spy(window.viewport(), &mrc::studio::VtkViewport::pointPicked);
        window.viewport()->setFlyToPicked(false);
        double focal_before[3];
        window.viewport()->renderer()->GetActiveCamera()->GetFocalPoint(focal_before);
        QTest::mouseDClick(window.viewport(), Qt::LeftButton, {}, centre.toPoint());
        QCOMPARE(spy.count(), 1);
        double focal_after[3];
        window.viewport()->renderer()->GetActiveCamera()->GetFocalPoint(focal_after);
        QVERIFY(focal_after[0] == focal_before[0] && focal_after[1] == focal_before[1] && focal_after[2] == focal_before[2]);
        window.viewport()->setFlyToPicked(true);
        QTest::mouseDClick(window.viewport(), Qt::LeftButton, {}, centre.toPoint());
        QCOMPARE(spy.count(), 2);
        window.viewport()->renderer()->GetActiveCamera()->GetFocalPoint(focal_after);
        QVERIFY(std::abs(focal_after[2]) < 1e-3);  // flew to the picked splat (the points are hidden by now)
        QVERIFY(window.logText().contains("Picked: "));
    }

    // Appearance per asset: a single colour tints the splats, opacity 0 leaves the empty view; a
    // reload with other import options (SPZ axes) reads the file again in place.
    void appearanceAndImportOptions() {
        const QString biker = QString(MRC_SHARED_DATA_DIR) + "/gaussians/biker.spz";
        if (!QFile::exists(biker)) QSKIP("shared data not found: gaussians/biker.spz");
        mrc::studio::MainWindow window;
        window.viewport()->setFixedSize(320, 240);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        const QImage empty = window.viewport()->grabFramebuffer();
        QCOMPARE(window.openFiles({biker}), 1);
        const QImage own = window.viewport()->grabFramebuffer();
        mrc::studio::AssetPanel* panel = window.assetPanel();
        mrc::studio::AssetAppearance look = panel->appearance();
        look.single_colour = true;
        look.colour = {0.0f, 1.0f, 0.0f};
        panel->setAppearance(look);
        QVERIFY(window.assets()[0].appearance.single_colour);
        const QImage green = window.viewport()->grabFramebuffer();
        green.save(QString(MRC_TEST_TMP_DIR) + "/viewport-biker-green.png");
        int greener = 0;
        for (int y = 0; y < green.height(); ++y)
            for (int x = 0; x < green.width(); ++x)
                greener += green.pixelColor(x, y).green() > own.pixelColor(x, y).green() + 20;
        QVERIFY2(greener > green.width() * green.height() / 20, qPrintable(QString("%1 greener pixels").arg(greener)));
        look.opacity = 0.0f;
        panel->setAppearance(look);
        const QImage none = window.viewport()->grabFramebuffer();
        int differ = 0;  // outside the orientation axes in the lower left, which turned with the camera
        for (int y = 0; y < none.height() * 3 / 4; ++y)
            for (int x = 0; x < none.width(); ++x) differ += none.pixel(x, y) != empty.pixel(x, y);
        QCOMPARE(differ, 0);

        // Import options: the SPZ importer's axes, read as RDF instead of the version's default.
        QVERIFY(!panel->importOptions()->specs().empty());
        QVERIFY(panel->importOptions()->editorFor("axes") != nullptr);
        const auto before = std::get<mrc::GaussianCloud>(*window.assets()[0].data).means;
        const auto as_rdf = std::get<mrc::GaussianCloud>(*[&] {
            mrc::io::LoadOptions options;
            options.options.set("axes", std::string("RDF"));
            return std::make_shared<mrc::AssetData>(mrc::io::loadIntoWorld(biker.toStdString(), options).data);
        }());
        panel->importOptions()->setValue("axes", std::string("RDF"));
        panel->reloadButton()->click();
        QTRY_VERIFY_WITH_TIMEOUT(!window.isLoading(), 20000);
        QCOMPARE(window.assets().size(), std::size_t(1));
        const auto& after = std::get<mrc::GaussianCloud>(*window.assets()[0].data);
        QCOMPARE(after.means[1], as_rdf.means[1]);
        QVERIFY(window.assets()[0].import_options.has("axes"));
        QVERIFY(window.assets()[0].appearance.single_colour);  // the look stays
        qInfo("first splat y: %g as loaded, %g as RDF", double(before[1]), double(after.means[1]));
    }

    // Removing an asset (Delete in the scene tree) is one undo step; undo puts it back in its place.
    void removeAssetAndUndo() {
        const QString first = QString(MRC_TEST_TMP_DIR) + "/remove-a.ply", second = QString(MRC_TEST_TMP_DIR) + "/remove-b.ply";
        for (const QString& path : {first, second}) {
            mrc::PointCloud cloud;
            for (int i = 0; i < 20; ++i) cloud.addPoint({float(i) * 0.1f, path == first ? 0.0f : 1.0f, 0.0f});
            mrc::io::writePlyPointCloud(path.toStdString(), cloud);
        }
        mrc::studio::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QCOMPARE(window.openFiles({first, second}), 2);
        auto* tree = window.sceneTree();
        tree->selectAsset(0);
        QCOMPARE(tree->selectedAsset(), 0);
        tree->setFocus();
        QTest::keyClick(tree, Qt::Key_Delete);
        QTRY_COMPARE(window.assets().size(), std::size_t(1));
        QCOMPARE(window.assets()[0].path, second);
        QCOMPARE(tree->topLevelItem(1)->childCount(), 1);  // Scans: the one left
        QVERIFY(window.logText().contains("Removed"));
        window.undoStack()->undo();
        QCOMPARE(window.assets().size(), std::size_t(2));
        QCOMPARE(window.assets()[0].path, first);
        QCOMPARE(window.assets()[1].path, second);
        QCOMPARE(tree->topLevelItem(1)->childCount(), 2);
        window.undoStack()->redo();
        QCOMPARE(window.assets().size(), std::size_t(1));
    }

    // Closing with unsaved changes asks; Cancel keeps the window (and the autosave), Discard closes.
    void closeAsksToSave() {
        const QString autosave_dir = QString(MRC_TEST_TMP_DIR) + "/close-autosave";
        QDir(autosave_dir).removeRecursively();
        mrc::PointCloud cloud;
        for (int i = 0; i < 20; ++i) cloud.addPoint({float(i), 0, 0});
        const QString path = QString(MRC_TEST_TMP_DIR) + "/close-me.ply";
        mrc::io::writePlyPointCloud(path.toStdString(), cloud);
        mrc::studio::MainWindow window;
        window.setAutosave(3600000, autosave_dir);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QCOMPARE(window.openFiles({path}), 1);
        QVERIFY(window.isModified());
        const auto answer = [&](QMessageBox::StandardButton button, bool* asked) {
            QTimer::singleShot(50, [button, asked, &autosave_dir] {
                auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
                *asked = box && box->objectName() == "save_question";
                // While the question is open, the session is on disk.
                *asked = *asked && !QDir(autosave_dir).entryList({"autosave-*.mrcproj"}, QDir::Files).isEmpty();
                if (box) box->button(button)->click();
            });
        };
        bool asked = false;
        answer(QMessageBox::Cancel, &asked);
        QVERIFY(!window.close());
        QVERIFY(asked);
        QVERIFY(window.isVisible());
        answer(QMessageBox::Discard, &asked);
        QVERIFY(window.close());
        QVERIFY(asked);
    }

    // View > Panels brings back a closed dock; the toolbar holds the everyday actions; the first
    // start leaves the 3D view most of the window.
    void panelsToolbarAndFirstLayout() {
        QSettings().remove("window");
        mrc::studio::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QTRY_VERIFY(window.viewport()->width() > window.width() / 2);
        qInfo("first start: window %d px wide, 3D view %d px", window.width(), window.viewport()->width());
        QVERIFY2(window.width() >= 1600 || window.isMaximized(), qPrintable(QString("window %1 px wide").arg(window.width())));
        QStringList toolbar;
        for (QAction* a : window.mainToolBar()->actions())
            if (!a->isSeparator()) toolbar << a->text();
        for (const char* name : {"&Open...", "&Save project", "Register", "Report", "Undo", "Redo"})
            QVERIFY2(toolbar.contains(name), qPrintable(toolbar.join(", ")));
        // Short names that stay short (the stack's "Undo Apply registration 1" was cut in German);
        // the step they take is in the tooltip, and they are off while there is nothing to take.
        QAction* undo = nullptr;
        for (QAction* a : window.mainToolBar()->actions())
            if (a->text() == "Undo") undo = a;
        QVERIFY(undo && !undo->isEnabled());
        window.undoStack()->push(new QUndoCommand("Move the asset"));
        QVERIFY(undo->isEnabled());
        QCOMPARE(undo->text(), QString("Undo"));
        QVERIFY2(undo->toolTip().contains("Move the asset"), qPrintable(undo->toolTip()));
        undo->trigger();
        QVERIFY(!undo->isEnabled());
        QDockWidget* filters = window.findChild<QDockWidget*>("filters");
        QVERIFY(filters);
        filters->close();
        QVERIFY(!filters->isVisible());
        QAction* toggle = nullptr;
        for (QAction* a : window.panelsMenu()->actions())
            if (a == filters->toggleViewAction()) toggle = a;
        QVERIFY(toggle);
        toggle->trigger();
        QVERIFY(filters->isVisible());
        // The layout outlives the window: a new one opens where this one was.
        window.resize(1300, 900);
        window.saveLayout();
        mrc::studio::MainWindow again;
        QCOMPARE(again.size(), QSize(1300, 900));
        QSettings().remove("window");
    }

    // The registration parameters under headings, τ's -1 shown as "auto", and the wheel scrolling
    // the panel instead of changing the control under the pointer.
    void parametersReadAsTheyMean() {
        mrc::studio::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        auto* editor = window.registrationPanel()->parameters();
        QStringList headings;
        for (QLabel* label : editor->findChildren<QLabel*>())
            if (label->text().startsWith("<b>")) headings << label->text();
        QVERIFY2(headings.size() >= 5, qPrintable(headings.join(" | ")));
        QVERIFY(headings.join(" ").contains("Source filters (the reconstruction)"));
        QVERIFY(headings.join(" ").contains("Target filters (the scan)"));
        auto* tau = qobject_cast<QDoubleSpinBox*>(editor->editorFor("source.tau"));
        QVERIFY(tau);
        QCOMPARE(tau->text(), QString("auto"));
        // A slider of the panel, enabled and away from its ends so that a wheel step would move it.
        window.showRegistrationPanel();
        window.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&window, 30000));  // slow under a loaded Xvfb (ctest -j2)
        QSlider* slider = window.registrationPanel()->findChild<QSlider*>();
        QVERIFY(slider);
        slider->setEnabled(true);
        slider->parentWidget()->setEnabled(true);
        slider->setValue((slider->minimum() + slider->maximum()) / 2);
        QVERIFY(slider->isEnabled());
        const int before = slider->value();
        QWheelEvent wheel(QPointF(5, 5), slider->mapToGlobal(QPointF(5, 5)), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                          Qt::NoScrollPhase, false);
        QApplication::sendEvent(slider, &wheel);
        QCOMPARE(slider->value(), before);
        slider->setFocus();
        QTRY_VERIFY(slider->hasFocus());
        QApplication::sendEvent(slider, &wheel);  // once the user is in it, the wheel is its own
        QVERIFY(slider->value() != before);
    }

    // The Properties panel's facts in the studio's language, numbers in its form.
    void assetFactsInTheStudiosLanguage() {
        const QString scan = QString(MRC_SHARED_DATA_DIR) + "/scans/open3d-redwood-livingroom-fragment.pcd";
        if (!QFile::exists(scan)) QSKIP("shared data not found");
        QVERIFY(mrc::studio::applyLanguage(*qApp, "de"));
        {
            mrc::studio::MainWindow window;
            QCOMPARE(window.openFiles({scan}), 1);
            const QString facts = window.propertiesText();
            QVERIFY2(facts.contains("Punkte") && facts.contains("113.662"), qPrintable(facts));
            QVERIFY2(facts.contains("Normalen") && facts.contains("ja") && facts.contains("Meter"), qPrintable(facts));
            QVERIFY2(facts.contains("Grenzen (m)") && facts.contains("1,1520"), qPrintable(facts));  // German decimal commas
            // No English label is left, nor the engine's own sentences: why -y is up, and the
            // loader's warning that it is a guess, whose advice names the studio's control.
            const QRegularExpression english_label("^\\s+(points|normals|colours|units|bounds)\\s", QRegularExpression::MultilineOption);
            QVERIFY2(!english_label.match(facts).hasMatch(), qPrintable(facts));
            QVERIFY2(facts.contains("aus den Normalen geschätzt: 68 % zeigen zu einem Betrachter"), qPrintable(facts));
            QVERIFY2(facts.contains("Hochachse -y, aus den Normalen") && facts.contains("Hochachse +y unter Importoptionen"), qPrintable(facts));
            QVERIFY2(!facts.contains("guessed") && !facts.contains("up=+y"), qPrintable(facts));
            window.resize(1400, 900);
            window.show();
            if (QTest::qWaitForWindowExposed(&window)) window.grab().save(QString(MRC_TEST_TMP_DIR) + "/window-facts-de.png");
        }
        QVERIFY(mrc::studio::applyLanguage(*qApp, "zh_CN"));
        {
            mrc::studio::MainWindow window;
            QCOMPARE(window.openFiles({scan}), 1);
            const QString facts = window.propertiesText();
            QVERIFY2(facts.contains(QString::fromUtf8("法线")) && facts.contains(QString::fromUtf8("点云")), qPrintable(facts));
            QVERIFY2(facts.contains(QString::fromUtf8("根据法线推测")) && !facts.contains("guessed"), qPrintable(facts));
        }
        QVERIFY(mrc::studio::applyLanguage(*qApp, "en"));
        mrc::studio::MainWindow window;
        QCOMPARE(window.openFiles({scan}), 1);
        const QString facts = window.propertiesText();
        QVERIFY2(facts.contains("points") && facts.contains("113,662") && facts.contains("metres"), qPrintable(facts));
        // The studio's English names its own control where the CLI's names the read option.
        QVERIFY2(facts.contains("guessed from the normals: 68 %") && facts.contains("Up +y under Import options keeps the file's axes"),
                 qPrintable(facts));
        // English plurals are English ("2 iteration(s)" once read "2 files").
        QCOMPARE(QCoreApplication::translate("mrc::studio::ConvergencePlot", "%n iteration(s)", nullptr, 2), QString("2 iterations"));
    }

    void germanMenus() {
        mrc::studio::MainWindow window;
        QVERIFY(mrc::studio::applyLanguage(*qApp, "de"));
        QCoreApplication::processEvents();
        const auto menus = window.menuBar()->actions();
        QVERIFY(!menus.isEmpty());
        QCOMPARE(menus.first()->text(), QString("&Datei"));
        // Numbers in German form, and Qt's own buttons in German too (Debian's Qt translations).
        QCOMPARE(QLocale().toString(20000), QString("20.000"));
        QCOMPARE(QCoreApplication::translate("QPlatformTheme", "Cancel"), QString("Abbrechen"));
        // The language is a menu choice, not only --language.
        QMenu* view = nullptr;
        for (QAction* a : menus)
            if (a->menu() && a->text() == "&Ansicht") view = a->menu();
        QVERIFY(view);
        QStringList languages;
        for (QAction* a : view->actions())
            if (a->menu())
                for (QAction* l : a->menu()->actions()) languages << l->text();
        QVERIFY2(languages.contains("Deutsch") && languages.contains("English"), qPrintable(languages.join(", ")));
        QVERIFY(mrc::studio::applyLanguage(*qApp, "zh_CN"));
        QCoreApplication::processEvents();
        QCOMPARE(window.menuBar()->actions().first()->text(), QString::fromUtf8("文件(&F)"));
        // Units in the same words as the sentences around them (it mixed 米 and m).
        QCOMPARE(window.filterPanel()->findChildren<QDoubleSpinBox*>().first()->suffix(), QString::fromUtf8(" 米"));
        QVERIFY(mrc::studio::applyLanguage(*qApp, "en"));
        QCoreApplication::processEvents();
        QCOMPARE(window.menuBar()->actions().first()->text(), QString("&File"));
    }
};

QTEST_MAIN(MainWindowTest)
#include "test_main_window.moc"
