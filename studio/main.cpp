#include "app/language.h"
#include "app/main_window.h"
#include "viewport/vtk_viewport.h"

#include "mrc/model/scene.h"
#include "mrc/plugin/loader.h"
#include "mrc/document/registration_document.h"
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
#include <string>

namespace {

// The command line, built once for the help-only path and once for the real one.
struct Options {
    QCommandLineOption language{"language", "User interface language (en, de, zh_CN).", "code"};
    QCommandLineOption quit{"quit-after", "Quit after showing the window for this many milliseconds (for tests).", "ms"};
    QCommandLineOption screenshot{"screenshot", "Load the files, render one frame of the viewport to this PNG and exit.", "png"};
    QCommandLineOption size{"size", "Viewport size for --screenshot, WIDTHxHEIGHT.", "size", "1280x720"};
    QCommandLineOption view{"view", "Camera for --screenshot: iso, top or front.", "view", "iso"};
    QCommandLineOption transform{"transform", "Place the first file by this registration result, Unity transform or 4x4 matrix.", "file"};
    QCommandLineOption project{"project", "Open this project (.mrcproj).", "file"};
    QCommandLineOption autosave{"autosave-interval", "Autosave the session this often while it has changes (0: never).", "ms", "60000"};
    QCommandLineOption autosave_dir{"autosave-dir", "Where autosaves go (default: the application data folder).", "folder"};
    QCommandLineOption no_recovery{"no-recovery", "Do not offer to recover sessions that ended without closing."};
    QCommandLineOption study{"study", "Open this study (.mrcstudy) in the study window (plan and experimenter console).", "file"};

    void addTo(QCommandLineParser& parser) const {
        parser.setApplicationDescription("MR-Compare Studio: compare 3D reconstructions with the room they came from.");
        parser.addHelpOption();
        parser.addVersionOption();
        for (const QCommandLineOption* o : {&language, &quit, &screenshot, &size, &view, &transform, &project, &autosave, &autosave_dir, &no_recovery, &study})
            parser.addOption(*o);
        parser.addPositionalArgument("files", "Reconstructions and scans to open.", "[files...]");
    }
};

void nameApplication() {
    QCoreApplication::setOrganizationName("MR-Compare");
    QCoreApplication::setApplicationName("MR-Compare Studio");
    QCoreApplication::setApplicationVersion(QString::fromUtf8(mrc::kVersion));
}

}  // namespace

int main(int argc, char** argv) {
    // --help and --version need no display: answer them before the GUI (which aborts without one).
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "-h" || arg == "--help" || arg == "--help-all" || arg == "-v" || arg == "--version") {
            QCoreApplication core(argc, argv);
            nameApplication();
            QCommandLineParser parser;
            Options().addTo(parser);
            parser.process(core);  // prints and exits
            return 0;
        }
    }
    QApplication app(argc, argv);
    nameApplication();
    const Options options;
    QCommandLineParser parser;
    options.addTo(parser);
    parser.process(app);

    const QString language = parser.isSet(options.language) ? parser.value(options.language) : mrc::studio::preferredLanguage();
    if (language != "en" && !mrc::studio::applyLanguage(app, language))
        qWarning("No translation for language '%s'; using English.", qPrintable(language));
    for (const auto& problem : mrc::plugin::loadDefaultPlugins().errors) qWarning("%s", problem.c_str());

    // --transform places the first file given: without one it would be dropped unseen.
    if (parser.isSet(options.transform) && parser.positionalArguments().isEmpty()) {
        std::fprintf(stderr, "mrcompare-studio: error: --transform %s places the first file given, and no file was given\n",
                     qPrintable(parser.value(options.transform)));
        return 2;
    }
    mrc::studio::MainWindow window;
    if (parser.isSet(options.transform)) {
        // As File > Import transform reads it: a result document, a Unity transform (mirrored back) or a 4x4 matrix.
        try {
            window.setPlacement(parser.positionalArguments().first(),
                                mrc::document::readTransformFile(parser.value(options.transform).toStdString()));
        } catch (const std::exception& e) {
            std::fprintf(stderr, "mrcompare-studio: error: %s\n", e.what());
            return 2;
        }
    }
    // Automated runs never stop at a question.
    if (parser.isSet(options.screenshot) || parser.isSet(options.quit)) window.setConfirmClose(false);
    if (parser.isSet(options.screenshot)) {
        // For automation and bug reports: one frame of the viewport, then exit.
        const QStringList size = parser.value(options.size).split('x');
        const int width = size.size() == 2 ? size[0].toInt() : 0, height = size.size() == 2 ? size[1].toInt() : 0;
        const QString view = parser.value(options.view);
        if (width <= 0 || height <= 0 || width > 8192 || height > 8192) {
            std::fprintf(stderr, "mrcompare-studio: error: --size must be WIDTHxHEIGHT (got '%s')\n", qPrintable(parser.value(options.size)));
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
        if (image.isNull() || !image.save(parser.value(options.screenshot))) {
            std::fprintf(stderr, "mrcompare-studio: error: %s: cannot write the screenshot\n", qPrintable(parser.value(options.screenshot)));
            return 1;
        }
        std::printf("%d file(s) loaded; %dx%d screenshot written to %s\n", loaded, image.width(), image.height(),
                    qPrintable(parser.value(options.screenshot)));
        return loaded == parser.positionalArguments().size() ? 0 : 1;
    }
    window.show();
    const QString autosave_dir = parser.isSet(options.autosave_dir) ? parser.value(options.autosave_dir)
                                                                   : mrc::studio::MainWindow::defaultAutosaveDirectory();
    if (const int interval = parser.value(options.autosave).toInt(); interval > 0) window.setAutosave(interval, autosave_dir);
    if (parser.isSet(options.project)) window.openProject(parser.value(options.project));
    if (parser.isSet(options.study)) window.showStudyWindow(parser.value(options.study));
    if (!parser.isSet(options.no_recovery) && !parser.isSet(options.quit) && !parser.isSet(options.project) &&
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
    if (parser.isSet(options.quit)) QTimer::singleShot(parser.value(options.quit).toInt(), &app, &QApplication::quit);
    return app.exec();
}
