// Finds and loads plugin libraries at run time: from the install's plugin folder
// (<prefix>/lib/mrcompare/plugins, found relative to the running executable) and from the folders
// in MRC_PLUGIN_PATH (colon-separated).
#pragma once

#include "mrc/plugin/registry.h"

#include <string>
#include <vector>

namespace mrc::plugin {

struct LoadedPlugin {
    std::string path;
    std::string name;
    std::string version;
    std::string description;
};

struct PluginLoadReport {
    std::vector<LoadedPlugin> loaded;
    std::vector<std::string> errors;  // one line each: which file, what went wrong
};

// Loads one plugin file, or every *.so in a folder, into `registry`. A broken plugin is reported
// and skipped; it never stops the others. A file already loaded is not loaded twice.
PluginLoadReport loadPlugins(const std::string& file_or_folder, Registry& registry);

// The install folder next to the executable, then MRC_PLUGIN_PATH's folders.
std::vector<std::string> defaultPluginFolders();

// Loads the default folders into Registry::global() once per process; later calls return the
// first call's report.
const PluginLoadReport& loadDefaultPlugins();

}  // namespace mrc::plugin
