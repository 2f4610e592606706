#include "objects.h"

#include <algorithm>
#include <cstdio>

namespace mrc::xrsim {

XrPath PathTable::intern(const std::string& s) {
    if (auto it = ids.find(s); it != ids.end()) return it->second;
    const XrPath path = strings.size();
    strings.push_back(s);
    ids.emplace(s, path);
    return path;
}

const std::string* PathTable::find(XrPath path) const {
    return path > 0 && path < strings.size() ? &strings[path] : nullptr;
}

std::uint64_t Registry::add(std::unique_ptr<Object> object, std::uint64_t parent) {
    const std::uint64_t handle = ++next_;
    object->handle = handle;
    object->parent = parent;
    objects_.emplace(handle, std::move(object));
    return handle;
}

Object* Registry::find(std::uint64_t handle) const {
    auto it = objects_.find(handle);
    return it == objects_.end() ? nullptr : it->second.get();
}

std::vector<Object*> Registry::children(std::uint64_t parent, Kind kind) const {
    std::vector<Object*> out;
    for (const auto& [h, o] : objects_)
        if (o->parent == parent && o->kind == kind) out.push_back(o.get());
    std::sort(out.begin(), out.end(), [](const Object* a, const Object* b) { return a->handle < b->handle; });
    return out;
}

void Registry::destroy(std::uint64_t handle) {
    std::vector<std::uint64_t> kids;
    for (const auto& [h, o] : objects_)
        if (o->parent == handle) kids.push_back(h);
    std::sort(kids.rbegin(), kids.rend());  // newest first
    for (std::uint64_t k : kids) destroy(k);
    // Erase before running the destructor's GL work would leave a dangling lookup; move it out first.
    auto it = objects_.find(handle);
    if (it == objects_.end()) return;
    std::unique_ptr<Object> doomed = std::move(it->second);
    objects_.erase(it);
    doomed.reset();
}

Runtime& runtime() {
    static Runtime* r = new Runtime;  // never destroyed: the loader may call in during process exit
    return *r;
}

void logError(const std::string& message) { std::fprintf(stderr, "[MR-Compare headset simulator] %s\n", message.c_str()); }

void pushEvent(Instance& instance, const XrEventDataBuffer& event) {
    constexpr std::size_t kQueueLimit = 256;
    if (instance.events.size() >= kQueueLimit) {
        instance.events.pop_front();
        XrEventDataBuffer lost{};
        auto* e = reinterpret_cast<XrEventDataEventsLost*>(&lost);
        e->type = XR_TYPE_EVENT_DATA_EVENTS_LOST;
        e->lostEventCount = 1;
        instance.events.push_front(lost);
    }
    instance.events.push_back(event);
}

}  // namespace mrc::xrsim
