#include "settings.h"

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace mrc::xrsim {

std::string profileName(Profile profile) {
    switch (profile) {
    case Profile::QuestLink: return "quest-link";
    case Profile::WiVRn: return "wivrn";
    case Profile::VrOnly: return "vr-only";
    }
    return "?";
}

std::optional<Profile> profileFromName(const std::string& name) {
    for (Profile p : {Profile::QuestLink, Profile::WiVRn, Profile::VrOnly})
        if (profileName(p) == name) return p;
    return std::nullopt;
}

namespace {

// One setting, named as the manifest spells it (snake case) and as the environment does.
struct Source {
    nlohmann::json manifest;  // the manifest's "mrcompare_simulator" object, or null
    std::optional<std::string> text(const char* key, const char* variable) const {
        if (const char* value = std::getenv(variable); value && *value) return std::string(value);
        if (manifest.is_object() && manifest.contains(key)) {
            const auto& v = manifest[key];
            return v.is_string() ? v.get<std::string>() : v.dump();
        }
        return std::nullopt;
    }
};

[[noreturn]] void bad(const char* variable, const std::string& value, const std::string& expected) {
    throw std::runtime_error(std::string("MR-Compare headset simulator: ") + variable + " is \"" + value + "\"; expected " +
                             expected);
}

double number(const char* variable, const std::string& value, double lo, double hi) {
    try {
        std::size_t used = 0;
        const double v = std::stod(value, &used);
        if (used == value.size() && v >= lo && v <= hi) return v;
    } catch (const std::exception&) {
    }
    bad(variable, value, "a number from " + std::to_string(lo) + " to " + std::to_string(hi));
}

nlohmann::json manifestSettings() {
    const char* path = std::getenv("XR_RUNTIME_JSON");
    if (!path || !*path) return nullptr;
    std::ifstream in(path);
    if (!in) return nullptr;
    const nlohmann::json manifest = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
    if (manifest.is_discarded() || !manifest.is_object()) return nullptr;  // the loader has already judged it
    return manifest.value("mrcompare_simulator", nlohmann::json());
}

std::filesystem::path defaultAnchorStore() {
    if (const char* data = std::getenv("XDG_DATA_HOME"); data && *data)
        return std::filesystem::path(data) / "mrcompare" / "simulator-anchors.json";
    if (const char* home = std::getenv("HOME"); home && *home)
        return std::filesystem::path(home) / ".local/share/mrcompare/simulator-anchors.json";
    return "mrcompare-simulator-anchors.json";
}

}  // namespace

Settings readSettings() {
    const Source source{manifestSettings()};
    Settings s;
    if (auto v = source.text("profile", "MRC_XR_SIM_PROFILE")) {
        const auto p = profileFromName(*v);
        if (!p) bad("MRC_XR_SIM_PROFILE", *v, "quest-link, wivrn or vr-only");
        s.profile = *p;
    }
    if (auto v = source.text("eye_size", "MRC_XR_SIM_EYE_SIZE")) {
        const auto x = v->find('x');
        if (x == std::string::npos) bad("MRC_XR_SIM_EYE_SIZE", *v, "WIDTHxHEIGHT, e.g. 320x352");
        s.eye_width = static_cast<std::uint32_t>(number("MRC_XR_SIM_EYE_SIZE", v->substr(0, x), 16, 8192));
        s.eye_height = static_cast<std::uint32_t>(number("MRC_XR_SIM_EYE_SIZE", v->substr(x + 1), 16, 8192));
    }
    if (auto v = source.text("refresh_hz", "MRC_XR_SIM_REFRESH_HZ")) {
        if (*v == "unpaced") s.refresh_hz = 0.0;
        else s.refresh_hz = number("MRC_XR_SIM_REFRESH_HZ", *v, 1, 1000);
    }
    if (auto v = source.text("ipd_m", "MRC_XR_SIM_IPD_M")) s.ipd_m = number("MRC_XR_SIM_IPD_M", *v, 0.04, 0.09);
    if (auto v = source.text("script", "MRC_XR_SIM_SCRIPT")) s.script = *v;
    if (auto v = source.text("capture_dir", "MRC_XR_SIM_CAPTURE_DIR")) s.capture_dir = *v;
    if (auto v = source.text("frame_log", "MRC_XR_SIM_FRAME_LOG")) s.frame_log = *v;
    if (auto v = source.text("world", "MRC_XR_SIM_WORLD")) s.world = *v;
    if (auto v = source.text("world_options", "MRC_XR_SIM_WORLD_OPTIONS")) {
        std::size_t start = 0;
        while (start <= v->size()) {
            const std::size_t comma = v->find(',', start);
            const std::string item = v->substr(start, comma == std::string::npos ? std::string::npos : comma - start);
            if (!item.empty()) s.world_options.push_back(item);
            if (comma == std::string::npos) break;
            start = comma + 1;
        }
    }
    s.anchor_store = source.text("anchor_store", "MRC_XR_SIM_ANCHORS").value_or(defaultAnchorStore().string());
    if (auto v = source.text("window", "MRC_XR_SIM_WINDOW")) {
        if (*v == "auto") s.window = WindowMode::Auto;
        else if (*v == "0" || *v == "off") s.window = WindowMode::Off;
        else if (*v == "left") s.window = WindowMode::Left;
        else if (*v == "right") s.window = WindowMode::Right;
        else if (*v == "1" || *v == "both" || *v == "on") s.window = WindowMode::Both;
        else bad("MRC_XR_SIM_WINDOW", *v, "auto, off, left, right or both");
    }
    if (auto v = source.text("sync", "MRC_XR_SIM_SYNC")) {
        if (*v == "1" || *v == "on") s.synchronous_frames = true;
        else if (*v == "0" || *v == "off") s.synchronous_frames = false;
        else bad("MRC_XR_SIM_SYNC", *v, "0 or 1");
    }
    return s;
}

}  // namespace mrc::xrsim
