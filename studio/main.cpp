#include "app/language.h"
#include "app/main_window.h"

#include "mrc/plugin/loader.h"
#include "mrc/version.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>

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
    parser.addOption(language_option);
    parser.addOption(quit_option);
    parser.addPositionalArgument("files", "Reconstructions and scans to open.", "[files...]");
    parser.process(app);

    const QString language = parser.isSet(language_option) ? parser.value(language_option) : mrc::studio::preferredLanguage();
    if (language != "en" && !mrc::studio::applyLanguage(app, language))
        qWarning("No translation for language '%s'; using English.", qPrintable(language));
    for (const auto& problem : mrc::plugin::loadDefaultPlugins().errors) qWarning("%s", problem.c_str());

    mrc::studio::MainWindow window;
    window.show();
    window.openFiles(parser.positionalArguments());
    if (parser.isSet(quit_option)) QTimer::singleShot(parser.value(quit_option).toInt(), &app, &QApplication::quit);
    return app.exec();
}
