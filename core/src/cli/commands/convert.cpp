// mrcompare convert IN OUT: between every format core reads and writes.
#include "../command.h"
#include "mrc/inspect/asset_info.h"
#include "mrc/util/error.h"

#include <nlohmann/json.hpp>

namespace mrc::cli {


void addConvertCommand(CLI::App& app, Context& context) {
    auto* command = app.add_subcommand("convert", "Convert between formats (splats, point clouds)");
    struct Arguments {
        std::string input, output, in_format, out_format;
        std::vector<std::string> in_options, out_options;
    };
    auto args = std::make_shared<Arguments>();
    command->add_option("input", args->input, "File to read")->required();
    command->add_option("output", args->output, "File to write; the format follows its extension")->required();
    command->add_option("--from", args->in_format, "Importer to read with (default: detected)");
    command->add_option("--to", args->out_format, "Exporter to write with (default: by extension and content)");
    command->add_option("--read-option", args->in_options, "Importer option name=value (repeatable)");
    command->add_option("--write-option", args->out_options, "Exporter option name=value, e.g. version=3 (repeatable)");
    command->callback([&context, args] {
        context.action = [&context, args] {
            auto& registry = plugin::Registry::global();
            io::LoadOptions load;
            load.format = args->in_format;
            const auto importer = load.format.empty() ? io::detectImporter(args->input) : registry.importer(load.format);
            if (!importer) throw ParameterError("no importer named '" + load.format + "'");
            load.format = importer->name();
            load.options = plugin::parseParameterPairs(args->in_options, importer->parameters(), "importer '" + importer->name() + "'");
            const io::LoadResult loaded = io::load(args->input, load);
            for (const auto& warning : loaded.report.warnings) context.err << "mrcompare: warning: " << warning << "\n";

            std::vector<plugin::ParameterSpec> out_specs;
            std::string exporter_name = args->out_format;
            if (!exporter_name.empty()) {
                const auto exporter = registry.exporter(exporter_name);
                if (!exporter) throw ParameterError("no exporter named '" + exporter_name + "'");
                out_specs = exporter->parameters();
            } else {
                for (const auto& exporter : registry.exporters()) {
                    const auto extensions = exporter->extensions();
                    if (exporter->accepts(kindOf(loaded.data)) &&
                        std::find(extensions.begin(), extensions.end(), io::extensionOf(args->output)) != extensions.end()) {
                        exporter_name = exporter->name();
                        out_specs = exporter->parameters();
                        break;
                    }
                }
                if (exporter_name.empty())
                    throw ParameterError(args->output + ": no exporter writes a " + toString(kindOf(loaded.data)) + " as '." +
                                         io::extensionOf(args->output) + "'");
            }
            const auto out_options = plugin::parseParameterPairs(args->out_options, out_specs, "exporter '" + exporter_name + "'");
            io::save(args->output, loaded.data, exporter_name, out_options);
            const inspect::AssetInfo info = inspect::describe(args->output, io::load(args->output));
            if (context.json) {
                context.out << nlohmann::json{{"input", args->input}, {"reader", loaded.format}, {"writer", exporter_name},
                                              {"output", inspect::toJson(info)}}
                                   .dump(2)
                            << "\n";
            } else {
                context.out << args->input << " (" << loaded.format << ") -> " << args->output << " (" << exporter_name
                            << "): " << info.count << " " << toString(info.kind) << " elements, " << info.file_bytes
                            << " bytes\n";
            }
            return 0;
        };
    });
}

}  // namespace mrc::cli
