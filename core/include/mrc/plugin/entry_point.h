/* The one C entry point every plugin library exports. The loader checks the ABI version before it
   lets the plugin touch core's C++ registry, so a plugin built against another core is refused with
   a clear message instead of crashing. */
#pragma once

#include <stddef.h>
#include <stdint.h>

#define MRC_PLUGIN_ABI_VERSION 1u
#define MRC_PLUGIN_ENTRY_SYMBOL "mrc_plugin_entry"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct MrcPluginInfo {
    uint32_t abi_version; /* MRC_PLUGIN_ABI_VERSION the plugin was built with */
    const char* name;
    const char* version;
    const char* description;
    /* Registers the plugin's components into `registry` (an mrc::plugin::Registry*). Returns 0 on
       success; otherwise writes a message of at most error_size bytes into `error`. */
    int (*register_components)(void* registry, char* error, size_t error_size);
} MrcPluginInfo;

typedef const MrcPluginInfo* (*MrcPluginEntryFunction)(void);

#ifdef __cplusplus
}
#endif

/* Defines the entry point in a plugin: MRC_DEFINE_PLUGIN(info) where info is a static MrcPluginInfo. */
#define MRC_DEFINE_PLUGIN(info) \
    extern "C" __attribute__((visibility("default"))) const MrcPluginInfo* mrc_plugin_entry(void) { return &(info); }
