#include "input_script.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

namespace mrc::xrsim {

namespace {

constexpr double kAimPitchRad = -0.6981;  // 40° down: Touch controllers point their aim ray ahead of the grip

[[noreturn]] void fail(const std::string& where, const std::string& field, const std::string& what) {
    throw std::runtime_error(where + ": " + field + ": " + what);
}

double finiteNumber(const nlohmann::json& j, const std::string& where, const std::string& field) {
    if (!j.is_number()) fail(where, field, "expected a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(where, field, "not a finite number");
    return v;
}

Eigen::Vector3d vector3(const nlohmann::json& j, const std::string& where, const std::string& field) {
    if (!j.is_array() || j.size() != 3) fail(where, field, "expected [x, y, z] in metres");
    return {finiteNumber(j[0], where, field + "[0]"), finiteNumber(j[1], where, field + "[1]"),
            finiteNumber(j[2], where, field + "[2]")};
}

void checkKeys(const nlohmann::json& j, std::initializer_list<const char*> known, const std::string& where,
               const std::string& field) {
    for (const auto& [key, value] : j.items()) {
        if (std::none_of(known.begin(), known.end(), [&](const char* k) { return key == k; })) {
            std::string list;
            for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
            fail(where, field + "." + key, "unknown field (known: " + list + ")");
        }
    }
}

// {"position": [x,y,z], "orientation": [x,y,z,w]} or yaw/pitch/roll in degrees (yaw about +y first).
Pose pose(const nlohmann::json& j, const Pose& previous, const std::string& where, const std::string& field) {
    if (!j.is_object()) fail(where, field, "expected an object with position and orientation");
    checkKeys(j, {"position", "orientation", "yaw_deg", "pitch_deg", "roll_deg"}, where, field);
    Pose p = previous;
    if (j.contains("position")) p.position = vector3(j["position"], where, field + ".position");
    if (j.contains("orientation")) {
        const auto& q = j["orientation"];
        if (!q.is_array() || q.size() != 4) fail(where, field + ".orientation", "expected a quaternion [x, y, z, w]");
        Eigen::Quaterniond o(finiteNumber(q[3], where, field + ".orientation[3]"), finiteNumber(q[0], where, field + ".orientation[0]"),
                             finiteNumber(q[1], where, field + ".orientation[1]"), finiteNumber(q[2], where, field + ".orientation[2]"));
        if (std::abs(o.norm() - 1.0) > 1e-3) fail(where, field + ".orientation", "not a unit quaternion");
        p.orientation = o.normalized();
    }
    if (j.contains("yaw_deg") || j.contains("pitch_deg") || j.contains("roll_deg")) {
        auto angle = [&](const char* key) {
            return j.contains(key) ? finiteNumber(j[key], where, field + "." + key) * M_PI / 180.0 : 0.0;
        };
        p.orientation = Eigen::AngleAxisd(angle("yaw_deg"), Eigen::Vector3d::UnitY()) *
                        Eigen::AngleAxisd(angle("pitch_deg"), Eigen::Vector3d::UnitX()) *
                        Eigen::AngleAxisd(angle("roll_deg"), Eigen::Vector3d::UnitZ());
    }
    return p;
}

float unitValue(const nlohmann::json& j, const std::string& where, const std::string& field, float lo) {
    const double v = finiteNumber(j, where, field);
    if (v < lo || v > 1.0) fail(where, field, "outside [" + std::to_string(static_cast<int>(lo)) + ", 1]");
    return static_cast<float>(v);
}

void controller(const nlohmann::json& j, ControllerState& c, const std::string& where, const std::string& field) {
    if (!j.is_object()) fail(where, field, "expected an object");
    checkKeys(j, {"grip", "tracked", "trigger", "squeeze", "thumbstick", "buttons"}, where, field);
    if (j.contains("grip")) c.grip = pose(j["grip"], c.grip, where, field + ".grip");
    if (j.contains("tracked")) {
        if (!j["tracked"].is_boolean()) fail(where, field + ".tracked", "expected true or false");
        c.tracked = j["tracked"].get<bool>();
    }
    if (j.contains("trigger")) c.trigger = unitValue(j["trigger"], where, field + ".trigger", 0.f);
    if (j.contains("squeeze")) c.squeeze = unitValue(j["squeeze"], where, field + ".squeeze", 0.f);
    if (j.contains("thumbstick")) {
        const auto& t = j["thumbstick"];
        if (!t.is_array() || t.size() != 2) fail(where, field + ".thumbstick", "expected [x, y] in [-1, 1]");
        c.thumbstick = {unitValue(t[0], where, field + ".thumbstick[0]", -1.f), unitValue(t[1], where, field + ".thumbstick[1]", -1.f)};
    }
    if (j.contains("buttons")) {
        const auto& b = j["buttons"];
        if (!b.is_array()) fail(where, field + ".buttons", "expected a list of the buttons held, e.g. [\"a\", \"thumbstick\"]");
        c.button_lower = c.button_upper = c.menu = c.thumbstick_click = false;
        for (const auto& name : b) {
            const std::string n = name.is_string() ? name.get<std::string>() : name.dump();
            if (n == "a" || n == "x") c.button_lower = true;
            else if (n == "b" || n == "y") c.button_upper = true;
            else if (n == "menu") c.menu = true;
            else if (n == "thumbstick") c.thumbstick_click = true;
            else fail(where, field + ".buttons", "unknown button \"" + n + "\" (a, b, x, y, menu, thumbstick)");
        }
    }
}

}  // namespace

Pose ControllerState::aim() const {
    Pose p = grip;
    p.orientation = (grip.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(kAimPitchRad, Eigen::Vector3d::UnitX()))).normalized();
    return p;
}

DeviceState DeviceState::standing(double head_height_m) {
    DeviceState s;
    s.head.position = {0.0, head_height_m, 0.0};
    for (int hand : {kLeft, kRight}) {
        s.hands[hand].grip.position = {hand == kLeft ? -0.2 : 0.2, head_height_m - 0.35, -0.35};
    }
    return s;
}

InputScript InputScript::load(const std::filesystem::path& path, double head_height_m) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path.string() + ": cannot open the input script");
    nlohmann::json json = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
    if (json.is_discarded()) throw std::runtime_error(path.string() + ": not valid JSON");
    return parse(json, path.string(), head_height_m);
}

InputScript InputScript::parse(const nlohmann::json& json, const std::string& where, double head_height_m) {
    if (!json.is_object()) fail(where, "(top)", "expected an object with keyframes, events and capture");
    checkKeys(json, {"keyframes", "events", "capture", "screenshots", "comment"}, where, "(top)");
    InputScript script;
    DeviceState state = DeviceState::standing(head_height_m);
    auto frameOf = [&](const nlohmann::json& j, const std::string& field) -> std::uint64_t {
        if (!j.is_number_integer() || j.get<long long>() < 0) fail(where, field, "expected a frame number (0 or more)");
        return j.get<std::uint64_t>();
    };
    if (json.contains("keyframes")) {
        const auto& list = json["keyframes"];
        if (!list.is_array()) fail(where, "keyframes", "expected a list");
        for (std::size_t i = 0; i < list.size(); ++i) {
            const std::string field = "keyframes[" + std::to_string(i) + "]";
            const auto& k = list[i];
            if (!k.is_object() || !k.contains("frame")) fail(where, field, "expected an object with a frame");
            checkKeys(k, {"frame", "head", "left", "right"}, where, field);
            Keyframe key;
            key.frame = frameOf(k["frame"], field + ".frame");
            if (!script.keyframes_.empty() && key.frame <= script.keyframes_.back().frame)
                fail(where, field + ".frame", "keyframes must come in increasing frame order");
            if (k.contains("head")) state.head = pose(k["head"], state.head, where, field + ".head");
            if (k.contains("left")) controller(k["left"], state.hands[kLeft], where, field + ".left");
            if (k.contains("right")) controller(k["right"], state.hands[kRight], where, field + ".right");
            key.state = state;
            script.keyframes_.push_back(key);
        }
    }
    if (json.contains("events")) {
        const auto& list = json["events"];
        if (!list.is_array()) fail(where, "events", "expected a list");
        for (std::size_t i = 0; i < list.size(); ++i) {
            const std::string field = "events[" + std::to_string(i) + "]";
            const auto& e = list[i];
            if (!e.is_object() || !e.contains("frame") || !e.contains("type"))
                fail(where, field, "expected an object with frame and type");
            checkKeys(e, {"frame", "type", "anchor", "translation_m", "yaw_deg"}, where, field);
            ScriptEvent event;
            event.frame = frameOf(e["frame"], field + ".frame");
            const std::string type = e["type"].is_string() ? e["type"].get<std::string>() : e["type"].dump();
            if (type == "lose_session") event.type = ScriptEvent::Type::LoseSession;
            else if (type == "request_exit") event.type = ScriptEvent::Type::RequestExit;
            else if (type == "reset_reference_space") event.type = ScriptEvent::Type::ResetReferenceSpace;
            else if (type == "move_anchor") {
                event.type = ScriptEvent::Type::MoveAnchor;
                if (!e.contains("anchor") || !e["anchor"].is_string())
                    fail(where, field + ".anchor", "move_anchor needs the anchor's UUID (or \"*\" for all)");
                event.anchor = e["anchor"].get<std::string>();
                if (e.contains("translation_m")) event.translation_m = vector3(e["translation_m"], where, field + ".translation_m");
                if (e.contains("yaw_deg")) event.yaw_deg = finiteNumber(e["yaw_deg"], where, field + ".yaw_deg");
            } else
                fail(where, field + ".type",
                     "unknown event \"" + type + "\" (lose_session, request_exit, reset_reference_space, move_anchor)");
            script.events_.push_back(event);
        }
    }
    if (json.contains("capture")) {
        const auto& list = json["capture"];
        if (!list.is_array()) fail(where, "capture", "expected a list of frame numbers");
        for (std::size_t i = 0; i < list.size(); ++i)
            script.capture_frames_.insert(frameOf(list[i], "capture[" + std::to_string(i) + "]"));
    }
    if (json.contains("screenshots")) {
        const auto& list = json["screenshots"];
        if (!list.is_array()) fail(where, "screenshots", "expected a list of frame numbers");
        for (std::size_t i = 0; i < list.size(); ++i)
            script.screenshot_frames_.insert(frameOf(list[i], "screenshots[" + std::to_string(i) + "]"));
    }
    return script;
}

DeviceState InputScript::at(std::uint64_t frame) const {
    if (keyframes_.empty()) return DeviceState::standing(1.6);
    if (frame <= keyframes_.front().frame) return keyframes_.front().state;
    if (frame >= keyframes_.back().frame) return keyframes_.back().state;
    const auto next = std::upper_bound(keyframes_.begin(), keyframes_.end(), frame,
                                       [](std::uint64_t f, const Keyframe& k) { return f < k.frame; });
    const Keyframe& b = *next;
    const Keyframe& a = *(next - 1);
    const double t = static_cast<double>(frame - a.frame) / static_cast<double>(b.frame - a.frame);
    auto mix = [t](const Pose& p, const Pose& q) {
        Pose r;
        r.position = (1.0 - t) * p.position + t * q.position;
        r.orientation = p.orientation.slerp(t, q.orientation);
        return r;
    };
    DeviceState s = a.state;  // buttons hold
    s.head = mix(a.state.head, b.state.head);
    for (int h : {kLeft, kRight}) {
        s.hands[h].grip = mix(a.state.hands[h].grip, b.state.hands[h].grip);
        s.hands[h].trigger = static_cast<float>((1 - t) * a.state.hands[h].trigger + t * b.state.hands[h].trigger);
        s.hands[h].squeeze = static_cast<float>((1 - t) * a.state.hands[h].squeeze + t * b.state.hands[h].squeeze);
        s.hands[h].thumbstick = ((1 - t) * a.state.hands[h].thumbstick + t * b.state.hands[h].thumbstick).eval();
    }
    return s;
}

std::vector<ScriptEvent> InputScript::eventsAt(std::uint64_t frame) const {
    std::vector<ScriptEvent> out;
    for (const auto& e : events_)
        if (e.frame == frame) out.push_back(e);
    return out;
}

std::uint64_t InputScript::lastFrameOfInterest() const {
    std::uint64_t last = keyframes_.empty() ? 0 : keyframes_.back().frame;
    for (const auto& e : events_) last = std::max(last, e.frame);
    if (!capture_frames_.empty()) last = std::max(last, *capture_frames_.rbegin());
    if (!screenshot_frames_.empty()) last = std::max(last, *screenshot_frames_.rbegin());
    return last;
}

}  // namespace mrc::xrsim
