#include "mrc/cli/cli.h"

#include "command.h"
#include "mrc/plugin/loader.h"
#include "mrc/model/scene.h"
#include "mrc/util/error.h"
#include "mrc/version.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace mrc::cli {


int reportError(Context& context, const std::string& message) {
    context.err << "mrcompare: error: " << message << "\n";
    return 1;
}

int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
    Context context{out, err};
    CLI::App app{"MR-Compare Studio command line: inspect, convert and register 3D reconstructions against room scans.",
                 "mrcompare"};
    app.set_version_flag("--version", std::string("mrcompare ") + kVersion);
    app.add_flag("--json", context.json, "Machine-readable JSON output on stdout");
    app.require_subcommand(1);
    app.fallthrough();  // --json may come after the subcommand too
    addInfoCommand(app, context);
    addDemoCommand(app, context);
    addConvertCommand(app, context);
    addRegisterCommand(app, context);
    addScanSimCommand(app, context);
    addBenchCommand(app, context);
    addRenderCommand(app, context);
    addReportCommand(app, context);
    addExportCommand(app, context);
    addStudyCommand(app, context);
    addEvalCommand(app, context);
    addPluginsCommand(app, context);

    // An unknown first word is a mistyped command, said as such rather than as an "extra argument".
    for (int i = 1; i < argc; ++i) {
        const std::string word = argv[i];
        if (word.empty() || word[0] == '-') continue;
        const auto subcommands = app.get_subcommands([](CLI::App*) { return true; });
        const bool known = std::any_of(subcommands.begin(), subcommands.end(),
                                       [&](const CLI::App* sub) { return sub->get_name() == word; });
        if (!known) {
            err << "mrcompare: error: unknown command '" << word << "' (commands: ";
            for (std::size_t k = 0; k < subcommands.size(); ++k) err << (k ? ", " : "") << subcommands[k]->get_name();
            err << "; see mrcompare --help)\n";
            return 2;
        }
        break;
    }

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        out << app.help();
        return 0;
    } catch (const CLI::CallForAllHelp&) {
        out << app.help("", CLI::AppFormatMode::All);
        return 0;
    } catch (const CLI::CallForVersion& e) {
        out << e.what() << "\n";
        return 0;
    } catch (const CLI::ParseError& e) {
        err << "mrcompare: error: " << e.what() << " (see mrcompare --help)\n";
        return 2;
    }
    // Help of a subcommand ("mrcompare info --help") is handled by CLI11 above; here a command runs.
    const auto& plugins = plugin::loadDefaultPlugins();
    for (const auto& problem : plugins.errors) err << "mrcompare: warning: " << problem << "\n";
    if (!context.action) return reportError(context, "no command given (see mrcompare --help)");
    try {
        return context.action();
    } catch (const ParameterError& e) {
        err << "mrcompare: error: " << e.what() << "\n";
        return 2;
    } catch (const Error& e) {
        return reportError(context, e.what());
    } catch (const std::bad_alloc&) {
        return reportError(context, "out of memory");
    } catch (const std::exception& e) {
        return reportError(context, std::string("unexpected failure: ") + e.what());
    }
}

}  // namespace mrc::cli
