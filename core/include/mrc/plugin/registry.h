// Holds every component core knows: the built-in ones and those plugins registered. One registry
// serves the CLI, the studio and the headset mode.
#pragma once

#include "mrc/plugin/interfaces.h"

#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace mrc::plugin {

enum class ComponentKind { Importer, Exporter, CoarseEstimator, FineEstimator, ImageMetric };
const char* toString(ComponentKind kind);

struct RegistryEntry {
    ComponentKind kind;
    std::string name;
    std::string description;
    std::string origin;  // "built-in" or the plugin file it came from
};

class Registry {
public:
    // The process-wide registry with the built-in components (plugins are added by loadPlugins).
    static Registry& global();

    // Each throws ParameterError when a component of that kind and name is already registered.
    void add(std::shared_ptr<const Importer> component, std::string origin = "built-in");
    void add(std::shared_ptr<const Exporter> component, std::string origin = "built-in");
    void add(std::shared_ptr<const CoarseEstimator> component, std::string origin = "built-in");
    void add(std::shared_ptr<const FineEstimator> component, std::string origin = "built-in");
    void add(std::shared_ptr<const ImageMetric> component, std::string origin = "built-in");

    std::vector<std::shared_ptr<const Importer>> importers() const;
    std::vector<std::shared_ptr<const Exporter>> exporters() const;
    std::vector<std::shared_ptr<const CoarseEstimator>> coarseEstimators() const;
    std::vector<std::shared_ptr<const FineEstimator>> fineEstimators() const;
    std::vector<std::shared_ptr<const ImageMetric>> imageMetrics() const;

    // By name; nullptr when absent.
    std::shared_ptr<const Importer> importer(const std::string& name) const;
    std::shared_ptr<const Exporter> exporter(const std::string& name) const;
    std::shared_ptr<const CoarseEstimator> coarseEstimator(const std::string& name) const;
    std::shared_ptr<const FineEstimator> fineEstimator(const std::string& name) const;
    std::shared_ptr<const ImageMetric> imageMetric(const std::string& name) const;

    std::vector<RegistryEntry> entries() const;

private:
    template <typename T>
    struct Slot {
        std::shared_ptr<const T> component;
        std::string origin;
    };
    template <typename T>
    void addTo(std::vector<Slot<T>>& slots, ComponentKind kind, std::shared_ptr<const T> component, std::string origin);
    template <typename T>
    std::vector<std::shared_ptr<const T>> list(const std::vector<Slot<T>>& slots) const;
    template <typename T>
    std::shared_ptr<const T> find(const std::vector<Slot<T>>& slots, const std::string& name) const;

    mutable std::mutex mutex_;
    std::vector<Slot<Importer>> importers_;
    std::vector<Slot<Exporter>> exporters_;
    std::vector<Slot<CoarseEstimator>> coarse_;
    std::vector<Slot<FineEstimator>> fine_;
    std::vector<Slot<ImageMetric>> metrics_;
};

// Registers core's own components into a registry (called once for Registry::global()).
void registerBuiltins(Registry& registry);

}  // namespace mrc::plugin
