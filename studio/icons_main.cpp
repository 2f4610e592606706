// mrcompare-icons DIR: the studio's icon as the icon theme's PNG sizes, DIR/NxN/apps/org.mrcompare.Studio.png
// (a build-time tool, not installed).
#include "app/app_icon.h"

#include <QDir>
#include <QGuiApplication>

#include <cstdio>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: mrcompare-icons DIR\n");
        return 2;
    }
    qputenv("QT_QPA_PLATFORM", "offscreen");  // painting only: no display
    QGuiApplication app(argc, argv);
    for (int size : {16, 22, 24, 32, 48, 64, 128, 256, 512}) {
        const QString folder = QDir(QString::fromLocal8Bit(argv[1])).filePath(QStringLiteral("%1x%1/apps").arg(size));
        QDir().mkpath(folder);
        const QString file = QDir(folder).filePath("org.mrcompare.Studio.png");
        if (!mrc::studio::drawAppIcon(size).save(file)) {
            std::fprintf(stderr, "mrcompare-icons: error: %s: cannot write the icon\n", qPrintable(file));
            return 1;
        }
    }
    return 0;
}
