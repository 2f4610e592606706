// mrcompare convert IN OUT: between every format core reads and writes.
#include "../command.h"
#include "mrc/filters/filters.h"
#include "mrc/inspect/asset_info.h"
#include "mrc/io/mesh_writers.h"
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
            io::LoadResult loaded = io::load(args->input, load);
            for (const auto& warning : loaded.report.warnings) context.err << "mrcompare: warning: " << warning << "\n";

            // The exporter: the one named, or the first that writes this kind with the output's
            // extension. Splats and meshes go to point-only formats (PCD, XYZ) as their centres or vertices.
            AssetData data = std::move(loaded.data);  // a million splats are not copied to be written
            std::string exporter_name = args->out_format;
            std::shared_ptr<const plugin::Exporter> exporter;
            const auto writes = [&](const plugin::Exporter& e, AssetKind kind) {
                const auto extensions = e.extensions();
                return e.accepts(kind) && (!args->out_format.empty() ||
                                           std::find(extensions.begin(), extensions.end(), io::extensionOf(args->output)) != extensions.end());
            };
            const auto candidates = [&]() -> std::vector<std::shared_ptr<const plugin::Exporter>> {
                if (exporter_name.empty()) return registry.exporters();
                const auto named = registry.exporter(exporter_name);
                if (!named) {
                    std::string names;
                    for (const auto& e : registry.exporters()) names += (names.empty() ? "" : ", ") + e->name();
                    throw ParameterError("no exporter named '" + exporter_name + "' (exporters: " + names + ")");
                }
                return {named};
            }();
            const AssetKind kind = kindOf(data);
            for (const auto& e : candidates)
                if (writes(*e, kind)) {
                    exporter = e;
                    break;
                }
            std::string as_points;
            if (!exporter && kind != AssetKind::PointCloud)
                for (const auto& e : candidates)
                    if (writes(*e, AssetKind::PointCloud)) {
                        exporter = e;
                        if (const auto* splats = std::get_if<GaussianCloud>(&data)) {
                            data = io::splatCentres(*splats);
                            as_points = " (the splats' centres, with colour, opacity and anisotropy)";
                        } else {
                            data = filters::meshVertices(std::get<TriangleMesh>(data));
                            as_points = " (the mesh's vertices)";
                        }
                        break;
                    }
            if (!exporter) {
                std::string ways;
                for (const auto& e : registry.exporters())
                    if (e->accepts(kind))
                        for (const auto& x : e->extensions()) ways += (ways.empty() ? "." : ", .") + x + " (" + e->name() + ")";
                throw ParameterError(args->output + ": no exporter writes a " + toString(kind) +
                                     (args->out_format.empty() ? " as '." + io::extensionOf(args->output) + "'" : " with '" + exporter_name + "'") +
                                     "; a " + toString(kind) + " can be written as " + ways);
            }
            exporter_name = exporter->name();
            const auto out_specs = exporter->parameters();
            const auto out_options = plugin::parseParameterPairs(args->out_options, out_specs, "exporter '" + exporter_name + "'");
            io::save(args->output, data, exporter_name, out_options);
            const inspect::AssetInfo info = inspect::describe(args->output, io::load(args->output));
            if (context.json) {
                context.out << nlohmann::json{{"input", args->input}, {"reader", loaded.format}, {"writer", exporter_name},
                                              {"output", inspect::toJson(info)}}
                                   .dump(2)
                            << "\n";
            } else {
                context.out << args->input << " (" << loaded.format << ") -> " << args->output << " (" << exporter_name
                            << "): " << info.count << " " << toString(info.kind) << " elements" << as_points << ", " << info.file_bytes
                            << " bytes\n";
            }
            return 0;
        };
    });
}

}  // namespace mrc::cli
