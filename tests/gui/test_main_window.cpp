// The studio's main window under a real display (Xvfb with the xcb platform in CI).
#include "app/language.h"
#include "app/main_window.h"
#include "viewport/vtk_viewport.h"

#include "mrc/io/ply_formats.h"

#include <QApplication>
#include <QDir>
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
