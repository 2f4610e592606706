// The studio's main window under a real display (Xvfb with the xcb platform in CI).
#include "app/language.h"
#include "app/main_window.h"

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
