#include "mrc/plugin/registry.h"

#include "mrc/util/error.h"

namespace mrc::plugin {

const char* toString(ComponentKind kind) {
    switch (kind) {
        case ComponentKind::Importer: return "importer";
        case ComponentKind::Exporter: return "exporter";
        case ComponentKind::CoarseEstimator: return "coarse-estimator";
        case ComponentKind::FineEstimator: return "fine-estimator";
        case ComponentKind::ImageMetric: return "image-metric";
    }
    return "?";
}

Registry& Registry::global() {
    static Registry* registry = [] {
        auto* r = new Registry();  // never destroyed: plugin components may outlive static destruction order
        registerBuiltins(*r);
        return r;
    }();
    return *registry;
}

template <typename T>
void Registry::addTo(std::vector<Slot<T>>& slots, ComponentKind kind, std::shared_ptr<const T> component,
                     std::string origin) {
    if (!component) throw ParameterError("cannot register a null component");
    const std::string name = component->name();
    if (name.empty()) throw ParameterError(std::string("a ") + toString(kind) + " from " + origin + " has no name");
    std::lock_guard lock(mutex_);
    for (const auto& slot : slots)
        if (slot.component->name() == name)
            throw ParameterError(std::string(toString(kind)) + " '" + name + "' from " + origin +
                                 " is already registered (from " + slot.origin + ")");
    slots.push_back({std::move(component), std::move(origin)});
}

template <typename T>
std::vector<std::shared_ptr<const T>> Registry::list(const std::vector<Slot<T>>& slots) const {
    std::lock_guard lock(mutex_);
    std::vector<std::shared_ptr<const T>> result;
    for (const auto& slot : slots) result.push_back(slot.component);
    return result;
}

template <typename T>
std::shared_ptr<const T> Registry::find(const std::vector<Slot<T>>& slots, const std::string& name) const {
    std::lock_guard lock(mutex_);
    for (const auto& slot : slots)
        if (slot.component->name() == name) return slot.component;
    return nullptr;
}

void Registry::add(std::shared_ptr<const Importer> c, std::string o) { addTo(importers_, ComponentKind::Importer, std::move(c), std::move(o)); }
void Registry::add(std::shared_ptr<const Exporter> c, std::string o) { addTo(exporters_, ComponentKind::Exporter, std::move(c), std::move(o)); }
void Registry::add(std::shared_ptr<const CoarseEstimator> c, std::string o) { addTo(coarse_, ComponentKind::CoarseEstimator, std::move(c), std::move(o)); }
void Registry::add(std::shared_ptr<const FineEstimator> c, std::string o) { addTo(fine_, ComponentKind::FineEstimator, std::move(c), std::move(o)); }
void Registry::add(std::shared_ptr<const ImageMetric> c, std::string o) { addTo(metrics_, ComponentKind::ImageMetric, std::move(c), std::move(o)); }

std::vector<std::shared_ptr<const Importer>> Registry::importers() const { return list(importers_); }
std::vector<std::shared_ptr<const Exporter>> Registry::exporters() const { return list(exporters_); }
std::vector<std::shared_ptr<const CoarseEstimator>> Registry::coarseEstimators() const { return list(coarse_); }
std::vector<std::shared_ptr<const FineEstimator>> Registry::fineEstimators() const { return list(fine_); }
std::vector<std::shared_ptr<const ImageMetric>> Registry::imageMetrics() const { return list(metrics_); }

std::shared_ptr<const Importer> Registry::importer(const std::string& n) const { return find(importers_, n); }
std::shared_ptr<const Exporter> Registry::exporter(const std::string& n) const { return find(exporters_, n); }
std::shared_ptr<const CoarseEstimator> Registry::coarseEstimator(const std::string& n) const { return find(coarse_, n); }
std::shared_ptr<const FineEstimator> Registry::fineEstimator(const std::string& n) const { return find(fine_, n); }
std::shared_ptr<const ImageMetric> Registry::imageMetric(const std::string& n) const { return find(metrics_, n); }

std::vector<RegistryEntry> Registry::entries() const {
    std::lock_guard lock(mutex_);
    std::vector<RegistryEntry> result;
    auto collect = [&](const auto& slots, ComponentKind kind) {
        for (const auto& slot : slots)
            result.push_back({kind, slot.component->name(), slot.component->description(), slot.origin});
    };
    collect(importers_, ComponentKind::Importer);
    collect(exporters_, ComponentKind::Exporter);
    collect(coarse_, ComponentKind::CoarseEstimator);
    collect(fine_, ComponentKind::FineEstimator);
    collect(metrics_, ComponentKind::ImageMetric);
    return result;
}

}  // namespace mrc::plugin
