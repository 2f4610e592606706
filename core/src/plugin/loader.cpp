#include "mrc/plugin/loader.h"

#include "mrc/plugin/entry_point.h"
#include "mrc/util/error.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <set>

namespace mrc::plugin {

namespace fs = std::filesystem;

namespace {

std::mutex& loadedMutex() {
    static std::mutex mutex;
    return mutex;
}
std::set<std::string>& loadedFiles() {
    static std::set<std::string> files;
    return files;
}

void loadOne(const fs::path& file, Registry& registry, PluginLoadReport& report) {
    std::error_code ec;
    const std::string canonical = fs::canonical(file, ec).string();
    const std::string key = ec ? file.string() : canonical;
    {
        std::lock_guard lock(loadedMutex());
        if (!loadedFiles().insert(key).second) return;
    }
    // Handles stay open for the life of the process: registered components' code lives in them.
    void* handle = ::dlopen(key.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        report.errors.push_back(file.string() + ": cannot load plugin: " + ::dlerror());
        return;
    }
    auto entry = reinterpret_cast<MrcPluginEntryFunction>(::dlsym(handle, MRC_PLUGIN_ENTRY_SYMBOL));
    if (!entry) {
        report.errors.push_back(file.string() + ": not an MR-Compare plugin (no " MRC_PLUGIN_ENTRY_SYMBOL " symbol)");
        return;
    }
    const MrcPluginInfo* info = entry();
    if (!info || !info->name || !info->register_components) {
        report.errors.push_back(file.string() + ": plugin entry returned no valid description");
        return;
    }
    if (info->abi_version != MRC_PLUGIN_ABI_VERSION) {
        report.errors.push_back(file.string() + ": plugin '" + info->name + "' was built for plugin ABI " +
                                std::to_string(info->abi_version) + ", this core has ABI " +
                                std::to_string(MRC_PLUGIN_ABI_VERSION));
        return;
    }
    char message[512] = {0};
    int status = 0;
    try {
        status = info->register_components(&registry, message, sizeof message - 1);
    } catch (const std::exception& e) {
        status = -1;
        std::snprintf(message, sizeof message, "%s", e.what());
    }
    if (status != 0) {
        report.errors.push_back(file.string() + ": plugin '" + info->name + "' failed to register: " + message);
        return;
    }
    report.loaded.push_back({key, info->name, info->version ? info->version : "", info->description ? info->description : ""});
}

}  // namespace

PluginLoadReport loadPlugins(const std::string& file_or_folder, Registry& registry) {
    PluginLoadReport report;
    std::error_code ec;
    const fs::path path(file_or_folder);
    if (fs::is_regular_file(path, ec)) {
        loadOne(path, registry, report);
        return report;
    }
    if (!fs::is_directory(path, ec)) return report;  // a missing folder is simply empty
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(path, ec))
        if (entry.is_regular_file(ec) && entry.path().extension() == ".so") files.push_back(entry.path());
    std::sort(files.begin(), files.end());  // a stable order, so name clashes resolve the same way
    for (const auto& file : files) loadOne(file, registry, report);
    return report;
}

std::vector<std::string> defaultPluginFolders() {
    std::vector<std::string> folders;
    std::error_code ec;
    const fs::path executable = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) folders.push_back((executable.parent_path().parent_path() / "lib" / "mrcompare" / "plugins").string());
    if (const char* extra = std::getenv("MRC_PLUGIN_PATH")) {
        std::string list = extra;
        std::size_t start = 0;
        while (start <= list.size()) {
            const std::size_t end = std::min(list.find(':', start), list.size());
            if (end > start) folders.push_back(list.substr(start, end - start));
            start = end + 1;
        }
    }
    return folders;
}

const PluginLoadReport& loadDefaultPlugins() {
    static const PluginLoadReport report = [] {
        PluginLoadReport all;
        for (const auto& folder : defaultPluginFolders()) {
            PluginLoadReport one = loadPlugins(folder, Registry::global());
            all.loaded.insert(all.loaded.end(), one.loaded.begin(), one.loaded.end());
            all.errors.insert(all.errors.end(), one.errors.begin(), one.errors.end());
        }
        return all;
    }();
    return report;
}

}  // namespace mrc::plugin
