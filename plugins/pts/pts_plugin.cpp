// Registers the PTS importer and exporter with core.
#include "pts_format.h"

#include "mrc/io/load.h"
#include "mrc/plugin/entry_point.h"
#include "mrc/plugin/registry.h"

#include <cctype>
#include <cstdio>

namespace {

using namespace mrc;

class PtsImporter final : public plugin::Importer {
public:
    std::string name() const override { return "pts"; }
    std::string description() const override { return "Leica PTS laser-scan text (x y z [intensity] [r g b])"; }
    std::vector<std::string> extensions() const override { return {"pts"}; }
    int probe(std::span<const std::uint8_t> head, const std::string& path) const override {
        if (io::extensionOf(path) != "pts") return 0;
        // Content check: the first line is a bare count.
        std::size_t i = 0;
        while (i < head.size() && std::isspace(head[i])) ++i;
        const std::size_t start = i;
        while (i < head.size() && std::isdigit(head[i])) ++i;
        const bool count_line = i > start && (i == head.size() || head[i] == '\n' || head[i] == '\r');
        return count_line ? 95 : 50;
    }
    plugin::ImportResult read(const std::string& path, const plugin::ParameterValues&) const override {
        plugin::ImportResult result{PointCloud{}, {}, LengthUnit::Metres};
        result.data = pts::readPts(path, result.report);
        return result;
    }
};

class PtsExporter final : public plugin::Exporter {
public:
    std::string name() const override { return "pts"; }
    std::string description() const override { return "Leica PTS laser-scan text"; }
    std::vector<std::string> extensions() const override { return {"pts"}; }
    bool accepts(AssetKind kind) const override { return kind == AssetKind::PointCloud; }
    void write(const std::string& path, const AssetData& data, const plugin::ParameterValues&) const override {
        pts::writePts(path, std::get<PointCloud>(data));
    }
};

int registerComponents(void* registry_pointer, char* error, size_t error_size) {
    try {
        auto& registry = *static_cast<plugin::Registry*>(registry_pointer);
        registry.add(std::shared_ptr<const plugin::Importer>(std::make_shared<PtsImporter>()), "mrc_format_pts");
        registry.add(std::shared_ptr<const plugin::Exporter>(std::make_shared<PtsExporter>()), "mrc_format_pts");
        return 0;
    } catch (const std::exception& e) {
        std::snprintf(error, error_size, "%s", e.what());
        return 1;
    }
}

const MrcPluginInfo kPluginInfo = {MRC_PLUGIN_ABI_VERSION, "pts", "1.0",
                                   "Leica PTS point clouds from terrestrial laser scanners", &registerComponents};

}  // namespace

MRC_DEFINE_PLUGIN(kPluginInfo)
