#include "app/language.h"
#include "app/main_window.h"
#include "viewport/vtk_viewport.h"

#include "mrc/model/scene.h"
#include "mrc/plugin/loader.h"
#include "mrc/registration/result_export.h"
#include "mrc/util/error.h"
#include "mrc/version.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QFile>
#include <QFileInfo>
#include <QMessageBox>
#include <QDateTime>

#include <nlohmann/json.hpp>
#include <QImage>
#include <QTimer>

#include <cstdio>

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setOrganizationName("MR-Compare");
    QApplication::setApplicationName("MR-Compare Studio");
    QApplication::setApplicationVersion(QString::fromUtf8(mrc::kVersion));

    QCommandLineParser parser;
    parser.setApplicationDescription("MR-Compare Studio: compare 3D reconstructions with the room they came from.");
    parser.addHelpOption();
    parser.addVersionOption();
    QCommandLineOption language_option("language", "User interface language (en, de, zh_CN).", "code");
    QCommandLineOption quit_option("quit-after", "Quit after showing the window for this many milliseconds (for tests).",
                                   "ms");
    QCommandLineOption screenshot_option("screenshot", "Load the files, render one frame of the viewport to this PNG and exit.",
                                         "png");
    QCommandLineOption size_option("size", "Viewport size for --screenshot, WIDTHxHEIGHT.", "size", "1280x720");
    QCommandLineOption view_option("view", "Camera for --screenshot: iso, top or front.", "view", "iso");
    parser.addOption(language_option);
    parser.addOption(quit_option);
    parser.addOption(screenshot_option);
    parser.addOption(size_option);
    parser.addOption(view_option);
    QCommandLineOption transform_option("transform", "Place the first file by this registration result or transform JSON.", "json");
    parser.addOption(transform_option);
    QCommandLineOption project_option("project", "Open this project (.mrcproj).", "file");
    QCommandLineOption autosave_option("autosave-interval", "Autosave the session this often while it has changes (0: never).", "ms", "60000");
    QCommandLineOption autosave_dir_option("autosave-dir", "Where autosaves go (default: the application data folder).", "folder");
    QCommandLineOption no_recovery_option("no-recovery", "Do not offer to recover sessions that ended without closing.");
    parser.addOption(project_option);
    parser.addOption(autosave_option);
    parser.addOption(autosave_dir_option);
    parser.addOption(no_recovery_option);
    parser.addPositionalArgument("files", "Reconstructions and scans to open.", "[files...]");
    parser.process(app);

    const QString language = parser.isSet(language_option) ? parser.value(language_option) : mrc::studio::preferredLanguage();
    if (language != "en" && !mrc::studio::applyLanguage(app, language))
        qWarning("No translation for language '%s'; using English.", qPrintable(language));
    for (const auto& problem : mrc::plugin::loadDefaultPlugins().errors) qWarning("%s", problem.c_str());

    // --transform places the first file given: without one it would be dropped unseen.
    if (parser.isSet(transform_option) && parser.positionalArguments().isEmpty()) {
        std::fprintf(stderr, "mrcompare-studio: error: --transform %s places the first file given, and no file was given\n",
                     qPrintable(parser.value(transform_option)));
        return 2;
    }
    mrc::studio::MainWindow window;
    if (parser.isSet(transform_option)) {
        // As File > Import transform reads it: a result document, a Unity transform (mirrored back) or a 4x4 matrix.
        try {
            window.setPlacement(parser.positionalArguments().first(),
                                mrc::registration::readTransformFile(parser.value(transform_option).toStdString()));
        } catch (const std::exception& e) {
            std::fprintf(stderr, "mrcompare-studio: error: %s\n", e.what());
            return 2;
        }
    }
    if (parser.isSet(screenshot_option)) {
        // For automation and bug reports: one frame of the viewport, then exit.
        const QStringList size = parser.value(size_option).split('x');
        const int width = size.size() == 2 ? size[0].toInt() : 0, height = size.size() == 2 ? size[1].toInt() : 0;
        const QString view = parser.value(view_option);
        if (width <= 0 || height <= 0 || width > 8192 || height > 8192) {
            std::fprintf(stderr, "mrcompare-studio: error: --size must be WIDTHxHEIGHT (got '%s')\n", qPrintable(parser.value(size_option)));
            return 2;
        }
        if (view != "iso" && view != "top" && view != "front") {
            std::fprintf(stderr, "mrcompare-studio: error: --view must be iso, top or front (got '%s')\n", qPrintable(view));
            return 2;
        }
        window.viewport()->setFixedSize(width, height);
        window.show();
        const int loaded = window.openFiles(parser.positionalArguments());
        window.viewport()->setStandardView(view == "top"     ? mrc::studio::StandardView::Top
                                           : view == "front" ? mrc::studio::StandardView::Front
                                                             : mrc::studio::StandardView::Iso);
        QApplication::processEvents();
        const QImage image = window.viewport()->grabFramebuffer();
        if (image.isNull() || !image.save(parser.value(screenshot_option))) {
            std::fprintf(stderr, "mrcompare-studio: error: %s: cannot write the screenshot\n", qPrintable(parser.value(screenshot_option)));
            return 1;
        }
        std::printf("%d file(s) loaded; %dx%d screenshot written to %s\n", loaded, image.width(), image.height(),
                    qPrintable(parser.value(screenshot_option)));
        return loaded == parser.positionalArguments().size() ? 0 : 1;
    }
    window.show();
    const QString autosave_dir = parser.isSet(autosave_dir_option) ? parser.value(autosave_dir_option)
                                                                   : mrc::studio::MainWindow::defaultAutosaveDirectory();
    if (const int interval = parser.value(autosave_option).toInt(); interval > 0) window.setAutosave(interval, autosave_dir);
    if (parser.isSet(project_option)) window.openProject(parser.value(project_option));
    if (!parser.isSet(no_recovery_option) && !parser.isSet(quit_option) && !parser.isSet(project_option) &&
        parser.positionalArguments().isEmpty()) {
        // A session that ended without closing (a crash, a kill) left its autosave: offer it.
        const QStringList lost = mrc::studio::MainWindow::recoverableSessions(autosave_dir);
        if (!lost.isEmpty() &&
            QMessageBox::question(&window, QObject::tr("Recover"),
                                  QObject::tr("A session ended without closing on %1. Recover its work?")
                                      .arg(QFileInfo(lost.first()).lastModified().toString())) == QMessageBox::Yes &&
            window.openProject(lost.first()))
            window.markRecovered(lost.first());
        for (const QString& file : lost) QFile::remove(file);  // recovered into this session, or declined
    }
    window.openInBackground(parser.positionalArguments());
    if (parser.isSet(quit_option)) QTimer::singleShot(parser.value(quit_option).toInt(), &app, &QApplication::quit);
    return app.exec();
}
