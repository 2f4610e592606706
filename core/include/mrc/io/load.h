// The one entry for reading and writing assets. The format is found from the file's content (and
// its name only where the content cannot tell), among every importer in the registry: built-in
// ones and those plugins added.
#pragma once

#include "mrc/plugin/registry.h"
#include "mrc/util/message.h"

#include <memory>
#include <string>

namespace mrc::io {

struct LoadOptions {
    std::string format;                 // importer name; empty = detect
    plugin::ParameterValues options;    // the importer's own parameters
    // The file's axis that points up, for loadIntoWorld (mrc/io/world_import.h): "auto" (what the
    // file or its format states, else a guess from the shape) or "+x" ... "-z". Not an importer's
    // parameter: every format takes it, as the read option "up".
    std::string up = "auto";
};

struct LoadResult {
    AssetData data;
    std::string format;  // the importer that read it
    ReadReport report;
    LengthUnit units = LengthUnit::Metres;
    std::string up_axis;  // as the format or file states it; "" when unknown
    bool up_axis_by_format = false;  // up_axis is the format's convention (glTF's +y), not the file's own word
    // Set by loadIntoWorld: what took the file's coordinates into the world frame (scale by the
    // units, turn the up axis to +y), the up axis taken and why. Identity and "" after load().
    Transform import_transform;
    std::string world_up;
    Message world_up_reason;
};

// The importer that reads `path` best; throws FileError when none recognises it.
std::shared_ptr<const plugin::Importer> detectImporter(const std::string& path,
                                                       const plugin::Registry& registry = plugin::Registry::global());

LoadResult load(const std::string& path, const LoadOptions& options = {},
                const plugin::Registry& registry = plugin::Registry::global());

// Writes with the named exporter, or the first whose extension matches and that accepts the
// data's kind. Throws ParameterError when none fits.
void save(const std::string& path, const AssetData& data, const std::string& format = {},
          const plugin::ParameterValues& options = {}, const plugin::Registry& registry = plugin::Registry::global());

// Lower-case extension without the dot ("ply"); "" when none.
std::string extensionOf(const std::string& path);

// Registers the built-in importers and exporters.
void registerBuiltinFormats(plugin::Registry& registry);

}  // namespace mrc::io
