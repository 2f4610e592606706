#include "mrc/io/load.h"

#include "mrc/util/error.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <filesystem>

namespace mrc::io {

std::string extensionOf(const std::string& path) {
    std::string extension = std::filesystem::path(path).extension().string();
    if (!extension.empty() && extension.front() == '.') extension.erase(0, 1);
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension;
}

namespace {

std::vector<std::uint8_t> readHead(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw FileError(path, "no such file");
    if (std::filesystem::is_directory(path, ec)) throw FileError(path, "is a folder, not a file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw FileError(path, "cannot open for reading");
    std::vector<std::uint8_t> head(4096);
    in.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    return head;
}

}  // namespace

std::shared_ptr<const plugin::Importer> detectImporter(const std::string& path, const plugin::Registry& registry) {
    const std::vector<std::uint8_t> head = readHead(path);
    if (head.empty()) throw FileError(path, "file is empty");
    std::shared_ptr<const plugin::Importer> best;
    int best_score = 0;
    for (const auto& importer : registry.importers()) {
        const int score = importer->probe(head, path);
        if (score > best_score) {
            best_score = score;
            best = importer;
        }
    }
    if (!best) throw FileError(path, "unrecognised file format (no importer reads it)", FileLocation::atByte(0));
    return best;
}

LoadResult load(const std::string& path, const LoadOptions& options, const plugin::Registry& registry) {
    std::shared_ptr<const plugin::Importer> importer;
    if (options.format.empty()) {
        importer = detectImporter(path, registry);
    } else {
        importer = registry.importer(options.format);
        if (!importer) throw ParameterError("no importer named '" + options.format + "'");
        readHead(path);  // clear errors for missing files and folders
    }
    plugin::validate(importer->name(), importer->parameters(), options.options);
    plugin::ImportResult imported = importer->read(path, options.options);
    std::visit([](const auto& data) { data.validate(); }, imported.data);
    LoadResult result{std::move(imported.data), importer->name(), std::move(imported.report), imported.units,
                      std::move(imported.up_axis)};
    result.up_axis_by_format = imported.up_axis_by_format;
    return result;
}

void save(const std::string& path, const AssetData& data, const std::string& format,
          const plugin::ParameterValues& options, const plugin::Registry& registry) {
    const AssetKind kind = kindOf(data);
    std::shared_ptr<const plugin::Exporter> exporter;
    if (!format.empty()) {
        exporter = registry.exporter(format);
        if (!exporter) throw ParameterError("no exporter named '" + format + "'");
        if (!exporter->accepts(kind))
            throw ParameterError("exporter '" + format + "' cannot write a " + std::string(toString(kind)));
    } else {
        const std::string extension = extensionOf(path);
        for (const auto& candidate : registry.exporters()) {
            const auto extensions = candidate->extensions();
            if (candidate->accepts(kind) && std::find(extensions.begin(), extensions.end(), extension) != extensions.end()) {
                exporter = candidate;
                break;
            }
        }
        if (!exporter)
            throw ParameterError(path + ": no exporter writes a " + std::string(toString(kind)) + " as '." + extension + "'");
    }
    plugin::validate(exporter->name(), exporter->parameters(), options);
    exporter->write(path, data, options);
}

}  // namespace mrc::io
