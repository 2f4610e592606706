#include "mrc/cli/cli.h"

#include "command.h"
#include "mrc/plugin/loader.h"
#include "mrc/model/scene.h"
#include "mrc/util/error.h"
#include "mrc/version.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace mrc::cli {


int reportError(Context& context, const std::string& message) {
    context.err << "mrcompare: error: " << message << "\n";
    return 1;
}

namespace {

// troff text: backslashes doubled, a line starting with a dot or quote guarded.
std::string troffLine(const std::string& line) {
    std::string out;
    for (char c : line) out += c == '\\' ? std::string("\\e") : std::string(1, c);
    if (!out.empty() && (out[0] == '.' || out[0] == '\'')) out = "\\&" + out;
    return out;
}

// Every command as a path of names: {"mrcompare"}, {"mrcompare", "eval"}, {"mrcompare", "eval", "render"}, ...
void collect(CLI::App& app, std::vector<std::string> path, std::vector<std::pair<std::vector<std::string>, CLI::App*>>& all) {
    all.emplace_back(path, &app);
    for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
        auto longer = path;
        longer.push_back(sub->get_name());
        collect(*sub, longer, all);
    }
}

std::string joined(const std::vector<std::string>& words, const char* by) {
    std::string out;
    for (std::size_t i = 0; i < words.size(); ++i) out += (i ? by : "") + words[i];
    return out;
}

// One man page a command (mrcompare.1, mrcompare-eval-render.1, ...), made from its own --help,
// so that the pages never say other than the program.
void writeManPages(CLI::App& app, const std::string& folder) {
    std::vector<std::pair<std::vector<std::string>, CLI::App*>> all;
    collect(app, {"mrcompare"}, all);
    std::filesystem::create_directories(folder);
    for (const auto& [path, command] : all) {
        const std::string name = joined(path, "-");
        std::ofstream page(std::filesystem::path(folder) / (name + ".1"));
        if (!page) throw FileError(folder, "cannot write the man page " + name + ".1");
        std::string upper = name;
        std::transform(upper.begin(), upper.end(), upper.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
        page << ".TH " << upper << " 1 \"\" \"mrcompare " << kVersion << "\" \"MR-Compare Studio\"\n"
             << ".SH NAME\n" << name << " \\- " << troffLine(command->get_description()) << "\n"
             << ".SH SYNOPSIS\n.B " << joined(path, " ") << "\n[OPTIONS]\n"
             << ".SH DESCRIPTION\nThe command's own help (" << joined(path, " ") << " --help):\n.PP\n.nf\n";
        std::istringstream help(command->help());
        for (std::string line; std::getline(help, line);) page << troffLine(line) << "\n";
        page << ".fi\n";
        const auto subs = command->get_subcommands([](CLI::App*) { return true; });
        if (!subs.empty()) {
            page << ".SH COMMANDS\n";
            for (const CLI::App* sub : subs) page << ".TP\n.B " << sub->get_name() << "\n" << troffLine(sub->get_description()) << " (see\n.BR "
                                                  << name << "-" << sub->get_name() << " (1))\n";
        }
        page << ".SH SEE ALSO\n" << (path.size() > 1 ? ".BR mrcompare (1);\n" : "")
             << "the documentation in share/doc/mrcompare of the installation (/usr/share/doc/mrcompare)\n";
    }
}

// A bash completion: the command words at each level, then that command's options.
void writeBashCompletion(CLI::App& app, const std::string& file) {
    std::vector<std::pair<std::vector<std::string>, CLI::App*>> all;
    collect(app, {"mrcompare"}, all);
    std::ofstream out(file);
    if (!out) throw FileError(file, "cannot write the bash completion");
    out << "# bash completion for mrcompare, made from its own commands and options (mrcompare --write-bash-completion)\n"
        << "_mrcompare() {\n"
        << "    local cur=${COMP_WORDS[COMP_CWORD]} path=mrcompare i w\n"
        << "    for ((i = 1; i < COMP_CWORD; i++)); do\n"
        << "        w=${COMP_WORDS[i]}\n"
        << "        [[ $w == -* ]] && continue\n"
        << "        case \"$path $w\" in\n";
    for (const auto& [path, command] : all)
        if (path.size() > 1) out << "            " << std::quoted(joined(path, " ")) << ") path=\"$path $w\" ;;\n";
    out << "        esac\n"
        << "    done\n"
        << "    local words\n"
        << "    case \"$path\" in\n";
    for (const auto& [path, command] : all) {
        std::vector<std::string> words;
        for (const CLI::App* sub : command->get_subcommands([](CLI::App*) { return true; })) words.push_back(sub->get_name());
        for (const CLI::Option* option : command->get_options())
            for (const std::string& long_name : option->get_lnames()) words.push_back("--" + long_name);
        out << "        " << std::quoted(joined(path, " ")) << ") words=" << std::quoted(joined(words, " ")) << " ;;\n";
    }
    out << "    esac\n"
        << "    if [[ $cur == -* || -z $words ]]; then COMPREPLY=($(compgen -W \"$words\" -- \"$cur\")); compopt -o default 2> /dev/null\n"
        << "    else COMPREPLY=($(compgen -W \"$words\" -- \"$cur\")); [[ ${#COMPREPLY[@]} -eq 0 ]] && COMPREPLY=($(compgen -f -- \"$cur\"))\n"
        << "    fi\n"
        << "}\n"
        << "complete -F _mrcompare mrcompare\n";
}

}  // namespace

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

    // For the build: the man pages and the bash completion, from the commands themselves.
    if (argc == 3 && (std::string(argv[1]) == "--write-man-pages" || std::string(argv[1]) == "--write-bash-completion")) {
        try {
            if (std::string(argv[1]) == "--write-man-pages") writeManPages(app, argv[2]);
            else writeBashCompletion(app, argv[2]);
            return 0;
        } catch (const std::exception& e) {
            return reportError(context, e.what());
        }
    }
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
