// mrcompare info FILE...: what a file holds (kind, counts, bounds, SH degree, anisotropy).
#include "../command.h"
#include "mrc/inspect/asset_info.h"
#include "mrc/io/world_import.h"
#include "mrc/util/error.h"

#include <nlohmann/json.hpp>

namespace mrc::cli {

void addInfoCommand(CLI::App& app, Context& context) {
    auto* command = app.add_subcommand("info", "Show what files hold: kind, counts, bounds, SH degree, anisotropy");
    auto files = std::make_shared<std::vector<std::string>>();
    auto format = std::make_shared<std::string>();
    auto read_options = std::make_shared<std::vector<std::string>>();
    auto raw = std::make_shared<bool>(false);
    command->add_option("files", *files, "Point clouds, 3DGS reconstructions or meshes")->required();
    command->add_option("--format", *format, "Importer to use instead of detecting the format");
    command->add_option("--read-option", *read_options, "Importer option name=value, e.g. units=mm or up=+z (repeatable)");
    command->add_flag("--file-frame", *raw, "Bounds in the file's own coordinates (no unit scaling, no turn to +y up)");
    command->callback([&context, files, format, read_options, raw] {
        context.action = [&context, files, format, read_options, raw] {
            int status = 0;
            nlohmann::json all = nlohmann::json::array();
            for (const auto& path : *files) {
                try {
                    const io::LoadOptions options = io::loadOptionsFromText(path, *read_options, *format);
                    const io::LoadResult loaded = *raw ? io::load(path, options) : io::loadIntoWorld(path, options);
                    const inspect::AssetInfo info = inspect::describe(path, loaded);
                    if (context.json) all.push_back(inspect::toJson(info));
                    else context.out << inspect::toText(info);
                } catch (const Error& e) {
                    status = reportError(context, e.what());
                }
            }
            if (context.json) context.out << all.dump(2) << "\n";
            return status;
        };
    });
}

}  // namespace mrc::cli
