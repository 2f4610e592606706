// mrcompare plugins: the components available, where each came from, and plugin load problems.
#include "../command.h"
#include "mrc/plugin/loader.h"

#include <nlohmann/json.hpp>

#include <iomanip>

namespace mrc::cli {

void addPluginsCommand(CLI::App& app, Context& context) {
    auto* command = app.add_subcommand("plugins", "List formats, estimators and metrics, built in and from plugins");
    command->callback([&context] {
        context.action = [&context] {
            const auto& report = plugin::loadDefaultPlugins();
            const auto entries = plugin::Registry::global().entries();
            if (context.json) {
                nlohmann::json components = nlohmann::json::array(), loaded = nlohmann::json::array();
                for (const auto& e : entries)
                    components.push_back({{"kind", plugin::toString(e.kind)}, {"name", e.name},
                                          {"description", e.description}, {"origin", e.origin}});
                for (const auto& p : report.loaded)
                    loaded.push_back({{"name", p.name}, {"version", p.version}, {"path", p.path}});
                context.out << nlohmann::json{{"components", components}, {"plugins", loaded},
                                              {"folders", plugin::defaultPluginFolders()}, {"errors", report.errors}}
                                   .dump(2)
                            << "\n";
                return 0;
            }
            context.out << "Components:\n";
            for (const auto& e : entries)
                context.out << "  " << std::left << std::setw(17) << plugin::toString(e.kind) << std::setw(18) << e.name
                            << e.description << (e.origin == "built-in" ? "" : "  [" + e.origin + "]") << "\n";
            context.out << "Plugin folders searched:\n";
            for (const auto& folder : plugin::defaultPluginFolders()) context.out << "  " << folder << "\n";
            context.out << "Plugins loaded: " << report.loaded.size() << "\n";
            for (const auto& p : report.loaded) context.out << "  " << p.name << " " << p.version << "  " << p.path << "\n";
            return 0;
        };
    });
}

}  // namespace mrc::cli
