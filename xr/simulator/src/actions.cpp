// Action sets, actions, suggested bindings and input state. Every interaction profile the
// specification defines is accepted (applications suggest several at once); two are emulated and
// checked component by component: /interaction_profiles/oculus/touch_controller, bound first when
// the application suggests it, and /interaction_profiles/khr/simple_controller.
#include "api_common.h"
#include "entry_points.h"

#include <algorithm>
#include <cmath>

namespace mrc::xrsim {

namespace {

const std::string kTouch = "/interaction_profiles/oculus/touch_controller";
const std::string kSimple = "/interaction_profiles/khr/simple_controller";

// Profiles of OpenXR 1.0 and of well-known extensions, with the top-level user paths each uses.
const std::vector<std::pair<std::string, std::vector<std::string>>>& knownProfiles() {
    static const std::vector<std::string> hands = {"/user/hand/left", "/user/hand/right"};
    static const std::vector<std::pair<std::string, std::vector<std::string>>> list = {
        {kSimple, hands},
        {"/interaction_profiles/google/daydream_controller", hands},
        {"/interaction_profiles/htc/vive_controller", hands},
        {"/interaction_profiles/htc/vive_pro", {"/user/head"}},
        {"/interaction_profiles/microsoft/motion_controller", hands},
        {"/interaction_profiles/microsoft/xbox_controller", {"/user/gamepad"}},
        {"/interaction_profiles/oculus/go_controller", hands},
        {kTouch, hands},
        {"/interaction_profiles/valve/index_controller", hands},
        {"/interaction_profiles/hp/mixed_reality_controller", hands},
        {"/interaction_profiles/samsung/odyssey_controller", hands},
        {"/interaction_profiles/htc/vive_cosmos_controller", hands},
        {"/interaction_profiles/htc/vive_focus3_controller", hands},
        {"/interaction_profiles/huawei/controller", hands},
        {"/interaction_profiles/facebook/touch_controller_pro", hands},
        {"/interaction_profiles/meta/touch_pro_controller", hands},
        {"/interaction_profiles/meta/touch_controller_plus", hands},
        {"/interaction_profiles/meta/touch_plus_controller", hands},
        {"/interaction_profiles/bytedance/pico4_controller", hands},
        {"/interaction_profiles/bytedance/pico_neo3_controller", hands},
        {"/interaction_profiles/ml/ml2_controller", hands},
        {"/interaction_profiles/khr/generic_controller", hands},
        {"/interaction_profiles/ext/hand_interaction_ext", hands},
        {"/interaction_profiles/microsoft/hand_interaction", hands},
        {"/interaction_profiles/ext/eye_gaze_interaction", {"/user/eyes_ext"}},
    };
    return list;
}

const std::vector<std::string>* userPathsOf(const std::string& profile) {
    for (const auto& [p, users] : knownProfiles())
        if (p == profile) return &users;
    return nullptr;
}

// The components of the two emulated profiles (after /user/hand/<side>), with and without features.
bool emulatedComponent(const std::string& profile, const std::string& side, const std::string& rest) {
    static const std::vector<std::string> simple = {"input/select", "input/select/click", "input/menu", "input/menu/click",
                                                    "input/grip", "input/grip/pose", "input/aim", "input/aim/pose", "output/haptic"};
    static const std::vector<std::string> touch_both = {
        "input/squeeze", "input/squeeze/value", "input/trigger", "input/trigger/value", "input/trigger/touch", "input/thumbstick",
        "input/thumbstick/x", "input/thumbstick/y", "input/thumbstick/click", "input/thumbstick/touch", "input/thumbrest",
        "input/thumbrest/touch", "input/grip", "input/grip/pose", "input/aim", "input/aim/pose", "output/haptic"};
    static const std::vector<std::string> touch_left = {"input/x", "input/x/click", "input/x/touch", "input/y", "input/y/click",
                                                        "input/y/touch", "input/menu", "input/menu/click"};
    static const std::vector<std::string> touch_right = {"input/a",      "input/a/click", "input/a/touch", "input/b",
                                                         "input/b/click", "input/b/touch", "input/system", "input/system/click"};
    auto in = [&](const std::vector<std::string>& v) { return std::find(v.begin(), v.end(), rest) != v.end(); };
    if (profile == kSimple) return in(simple);
    return in(touch_both) || in(side == "left" ? touch_left : touch_right);
}

bool validName(const char* name, std::size_t max) {
    const std::size_t n = strnlen(name, max);
    if (n == 0 || n >= max) return false;
    for (std::size_t i = 0; i < n; ++i) {
        const char c = name[i];
        if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.')) return false;
    }
    return true;
}

// What one binding reads now: a boolean, a float and a 2D value, and whether the device is there.
struct Reading {
    bool present = false;
    bool b = false;
    float f = 0.f;
    Eigen::Vector2f v = Eigen::Vector2f::Zero();
};

Reading read(const DeviceState& d, const std::string& binding) {
    Reading r;
    const bool left = binding.rfind("/user/hand/left/", 0) == 0;
    if (!left && binding.rfind("/user/hand/right/", 0) != 0) return r;
    const ControllerState& c = d.hands[left ? kLeft : kRight];
    if (!c.tracked) return r;
    const std::string rest = binding.substr(left ? 16 : 17);  // after "/user/hand/<side>/"
    auto is = [&](const char* component) { return rest == component || rest.rfind(std::string(component) + "/", 0) == 0; };
    auto feature = [&](const char* f) { return rest.size() > std::strlen(f) && rest.compare(rest.size() - std::strlen(f), std::string::npos, f) == 0; };
    r.present = true;
    if (is("input/trigger") || is("input/select")) {
        r.f = is("input/select") ? (c.trigger > 0.5f ? 1.f : 0.f) : c.trigger;
        r.b = feature("/touch") ? c.trigger > 0.05f : c.trigger > 0.5f;
        if (feature("/touch")) r.f = r.b ? 1.f : 0.f;
    } else if (is("input/squeeze")) {
        r.f = c.squeeze;
        r.b = c.squeeze > 0.5f;
    } else if (is("input/thumbstick")) {
        r.v = c.thumbstick;
        if (feature("/x")) r.f = c.thumbstick.x();
        else if (feature("/y")) r.f = c.thumbstick.y();
        else if (feature("/touch")) r.b = c.thumbstick_click || c.thumbstick.norm() > 0.f;
        else r.b = c.thumbstick_click;
        if (feature("/click") || feature("/touch")) r.f = r.b ? 1.f : 0.f;
    } else if (is("input/a") || is("input/x")) {
        r.b = c.button_lower;
        r.f = r.b ? 1.f : 0.f;
    } else if (is("input/b") || is("input/y")) {
        r.b = c.button_upper;
        r.f = r.b ? 1.f : 0.f;
    } else if (is("input/menu")) {
        r.b = c.menu;
        r.f = r.b ? 1.f : 0.f;
    } else if (is("input/grip") || is("input/aim")) {
        r.b = true;  // a pose: active while tracked
    } else {
        r.present = is("input/system") || is("input/thumbrest") || is("output/haptic");  // there, never pressed (system is the runtime's)
    }
    return r;
}

std::vector<std::string> boundPaths(const Session& s, const Action& a, const std::string& subaction) {
    std::vector<std::string> out;
    for (const auto& [user, profile] : s.current_profile) {
        if (!subaction.empty() && subaction != user) continue;
        auto it = a.bindings.find(profile);
        if (it == a.bindings.end()) continue;
        for (const std::string& b : it->second)
            if (b.rfind(user + "/", 0) == 0) out.push_back(b);
    }
    return out;
}

XrResult checkSubaction(const Instance& inst, const Action& a, XrPath subaction, std::string& name) {
    name.clear();
    if (subaction == XR_NULL_PATH) return XR_SUCCESS;
    const std::string* s = inst.paths.find(subaction);
    if (!s) return XR_ERROR_PATH_INVALID;
    if (std::find(a.subactions.begin(), a.subactions.end(), subaction) == a.subactions.end()) return XR_ERROR_PATH_UNSUPPORTED;
    name = *s;
    return XR_SUCCESS;
}

template <class State>
XrResult actionState(XrSession session, const XrActionStateGetInfo* info, XrActionType type, State* state, XrStructureType state_type,
                     Action::State& out) {
    MRC_XR_GET(Session, s, session, Kind::Session);
    MRC_XR_CHECK_TYPE(info, XR_TYPE_ACTION_STATE_GET_INFO);
    MRC_XR_CHECK_TYPE(state, state_type);
    MRC_XR_GET(Action, a, info->action, Kind::Action);
    if (a->set->instance != s->instance) return XR_ERROR_HANDLE_INVALID;
    if (a->type != type) return XR_ERROR_ACTION_TYPE_MISMATCH;
    if (!a->set->attached) return XR_ERROR_ACTIONSET_NOT_ATTACHED;
    std::string sub;
    if (XrResult r = checkSubaction(*s->instance, *a, info->subactionPath, sub); XR_FAILED(r)) return r;
    auto it = a->states.find(sub);
    out = it == a->states.end() ? Action::State{} : it->second;
    return XR_SUCCESS;
}

}  // namespace

namespace api {

XrResult xrCreateActionSet(XrInstance instance, const XrActionSetCreateInfo* info, XrActionSet* set) {
    MRC_XR_LOCK;
    MRC_XR_GET(Instance, inst, instance, Kind::Instance);
    MRC_XR_CHECK_TYPE(info, XR_TYPE_ACTION_SET_CREATE_INFO);
    if (!set) return XR_ERROR_VALIDATION_FAILURE;
    if (!validName(info->actionSetName, XR_MAX_ACTION_SET_NAME_SIZE)) return XR_ERROR_PATH_FORMAT_INVALID;
    if (strnlen(info->localizedActionSetName, XR_MAX_LOCALIZED_ACTION_SET_NAME_SIZE) == 0) return XR_ERROR_LOCALIZED_NAME_INVALID;
    for (Object* o : runtime().registry.children(inst->handle, Kind::ActionSet)) {
        auto* other = static_cast<ActionSet*>(o);
        if (other->name == info->actionSetName) return XR_ERROR_NAME_DUPLICATED;
        if (other->localized_name == info->localizedActionSetName) return XR_ERROR_LOCALIZED_NAME_DUPLICATED;
    }
    auto object = std::make_unique<ActionSet>();
    object->instance = inst;
    object->name = info->actionSetName;
    object->localized_name = info->localizedActionSetName;
    object->priority = info->priority;
    *set = handleOf<XrActionSet>(runtime().registry.add(std::move(object), inst->handle));
    return XR_SUCCESS;
}

XrResult xrDestroyActionSet(XrActionSet set) {
    MRC_XR_LOCK;
    MRC_XR_GET(ActionSet, as, set, Kind::ActionSet);
    runtime().registry.destroy(as->handle);
    return XR_SUCCESS;
}

XrResult xrCreateAction(XrActionSet set, const XrActionCreateInfo* info, XrAction* action) {
    MRC_XR_LOCK;
    MRC_XR_GET(ActionSet, as, set, Kind::ActionSet);
    MRC_XR_CHECK_TYPE(info, XR_TYPE_ACTION_CREATE_INFO);
    if (!action) return XR_ERROR_VALIDATION_FAILURE;
    if (as->attached) return XR_ERROR_ACTIONSETS_ALREADY_ATTACHED;
    if (!validName(info->actionName, XR_MAX_ACTION_NAME_SIZE)) return XR_ERROR_PATH_FORMAT_INVALID;
    if (strnlen(info->localizedActionName, XR_MAX_LOCALIZED_ACTION_NAME_SIZE) == 0) return XR_ERROR_LOCALIZED_NAME_INVALID;
    switch (info->actionType) {
    case XR_ACTION_TYPE_BOOLEAN_INPUT:
    case XR_ACTION_TYPE_FLOAT_INPUT:
    case XR_ACTION_TYPE_VECTOR2F_INPUT:
    case XR_ACTION_TYPE_POSE_INPUT:
    case XR_ACTION_TYPE_VIBRATION_OUTPUT: break;
    default: return XR_ERROR_VALIDATION_FAILURE;
    }
    for (Object* o : runtime().registry.children(as->handle, Kind::Action)) {
        auto* other = static_cast<Action*>(o);
        if (other->name == info->actionName) return XR_ERROR_NAME_DUPLICATED;
        if (other->localized_name == info->localizedActionName) return XR_ERROR_LOCALIZED_NAME_DUPLICATED;
    }
    auto object = std::make_unique<Action>();
    if (info->countSubactionPaths > 0 && !info->subactionPaths) return XR_ERROR_VALIDATION_FAILURE;
    for (uint32_t i = 0; i < info->countSubactionPaths; ++i) {
        const std::string* p = as->instance->paths.find(info->subactionPaths[i]);
        if (!p) return XR_ERROR_PATH_INVALID;
        static const std::vector<std::string> top = {"/user/hand/left", "/user/hand/right", "/user/head", "/user/gamepad",
                                                     "/user/treadmill"};
        if (std::find(top.begin(), top.end(), *p) == top.end()) return XR_ERROR_PATH_UNSUPPORTED;
        if (std::find(object->subactions.begin(), object->subactions.end(), info->subactionPaths[i]) != object->subactions.end())
            return XR_ERROR_PATH_UNSUPPORTED;  // duplicated
        object->subactions.push_back(info->subactionPaths[i]);
    }
    object->set = as;
    object->name = info->actionName;
    object->localized_name = info->localizedActionName;
    object->type = info->actionType;
    const std::uint64_t handle = runtime().registry.add(std::move(object), as->handle);
    as->actions.push_back(handle);
    *action = handleOf<XrAction>(handle);
    return XR_SUCCESS;
}

XrResult xrDestroyAction(XrAction action) {
    MRC_XR_LOCK;
    MRC_XR_GET(Action, a, action, Kind::Action);
    auto& list = a->set->actions;
    list.erase(std::remove(list.begin(), list.end(), a->handle), list.end());
    runtime().registry.destroy(a->handle);
    return XR_SUCCESS;
}

XrResult xrSuggestInteractionProfileBindings(XrInstance instance, const XrInteractionProfileSuggestedBinding* info) {
    MRC_XR_LOCK;
    MRC_XR_GET(Instance, inst, instance, Kind::Instance);
    MRC_XR_CHECK_TYPE(info, XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING);
    const std::string* profile = inst->paths.find(info->interactionProfile);
    if (!profile) return XR_ERROR_PATH_INVALID;
    const std::vector<std::string>* users = userPathsOf(*profile);
    if (!users) return XR_ERROR_PATH_UNSUPPORTED;
    if (info->countSuggestedBindings == 0 || !info->suggestedBindings) return XR_ERROR_VALIDATION_FAILURE;
    std::map<std::uint64_t, std::vector<std::string>> suggested;
    for (uint32_t i = 0; i < info->countSuggestedBindings; ++i) {
        const XrActionSuggestedBinding& b = info->suggestedBindings[i];
        Action* a = runtime().registry.get<Action>(id(b.action), Kind::Action);
        if (!a || a->set->instance != inst) return XR_ERROR_HANDLE_INVALID;
        if (a->set->attached) return XR_ERROR_ACTIONSETS_ALREADY_ATTACHED;
        const std::string* path = inst->paths.find(b.binding);
        if (!path) return XR_ERROR_PATH_INVALID;
        // /user/<top>/(input|output)/<component>[/<feature>] with a top-level path of this profile.
        bool ok = false;
        for (const std::string& user : *users) {
            if (path->rfind(user + "/input/", 0) != 0 && path->rfind(user + "/output/", 0) != 0) continue;
            ok = true;
            if (*profile == kTouch || *profile == kSimple)
                ok = emulatedComponent(*profile, user == "/user/hand/left" ? "left" : "right", path->substr(user.size() + 1));
            break;
        }
        if (!ok) return XR_ERROR_PATH_UNSUPPORTED;
        suggested[a->handle].push_back(*path);
    }
    // A new suggestion for a profile replaces the previous one (specification 11.4).
    for (Object* set : runtime().registry.children(inst->handle, Kind::ActionSet))
        for (Object* ao : runtime().registry.children(set->handle, Kind::Action)) static_cast<Action*>(ao)->bindings.erase(*profile);
    for (auto& [handle, paths] : suggested) runtime().registry.get<Action>(handle, Kind::Action)->bindings[*profile] = paths;
    return XR_SUCCESS;
}

XrResult xrAttachSessionActionSets(XrSession session, const XrSessionActionSetsAttachInfo* info) {
    MRC_XR_LOCK;
    MRC_XR_GET(Session, s, session, Kind::Session);
    MRC_XR_CHECK_TYPE(info, XR_TYPE_SESSION_ACTION_SETS_ATTACH_INFO);
    if (!s->attached_action_sets.empty()) return XR_ERROR_ACTIONSETS_ALREADY_ATTACHED;
    if (info->countActionSets == 0 || !info->actionSets) return XR_ERROR_VALIDATION_FAILURE;
    std::vector<ActionSet*> sets;
    for (uint32_t i = 0; i < info->countActionSets; ++i) {
        ActionSet* as = runtime().registry.get<ActionSet>(id(info->actionSets[i]), Kind::ActionSet);
        if (!as || as->instance != s->instance) return XR_ERROR_HANDLE_INVALID;
        sets.push_back(as);
    }
    bool touch = false, simple = false;
    for (ActionSet* as : sets) {
        as->attached = true;
        s->attached_action_sets.push_back(as->handle);
        for (std::uint64_t h : as->actions) {
            const Action* a = runtime().registry.get<Action>(h, Kind::Action);
            touch |= a->bindings.count(kTouch) != 0;
            simple |= a->bindings.count(kSimple) != 0;
        }
    }
    // The simulated controllers are Touch controllers; simple_controller is what every runtime emulates.
    const std::string chosen = touch ? kTouch : simple ? kSimple : std::string();
    if (!chosen.empty()) {
        s->current_profile["/user/hand/left"] = chosen;
        s->current_profile["/user/hand/right"] = chosen;
        s->instance->paths.intern(chosen);
        XrEventDataBuffer buffer{};
        auto* e = reinterpret_cast<XrEventDataInteractionProfileChanged*>(&buffer);
        e->type = XR_TYPE_EVENT_DATA_INTERACTION_PROFILE_CHANGED;
        e->session = handleOf<XrSession>(s->handle);
        pushEvent(*s->instance, buffer);
    }
    return XR_SUCCESS;
}

XrResult xrGetCurrentInteractionProfile(XrSession session, XrPath top, XrInteractionProfileState* state) {
    MRC_XR_LOCK;
    MRC_XR_GET(Session, s, session, Kind::Session);
    MRC_XR_CHECK_TYPE(state, XR_TYPE_INTERACTION_PROFILE_STATE);
    if (s->attached_action_sets.empty()) return XR_ERROR_ACTIONSET_NOT_ATTACHED;
    const std::string* p = s->instance->paths.find(top);
    if (!p) return XR_ERROR_PATH_INVALID;
    static const std::vector<std::string> tops = {"/user/hand/left", "/user/hand/right", "/user/head", "/user/gamepad", "/user/treadmill"};
    if (std::find(tops.begin(), tops.end(), *p) == tops.end()) return XR_ERROR_PATH_UNSUPPORTED;
    auto it = s->current_profile.find(*p);
    state->interactionProfile = it == s->current_profile.end() ? XR_NULL_PATH : s->instance->paths.intern(it->second);
    return XR_SUCCESS;
}

XrResult xrSyncActions(XrSession session, const XrActionsSyncInfo* info) {
    MRC_XR_LOCK;
    MRC_XR_GET(Session, s, session, Kind::Session);
    MRC_XR_CHECK_TYPE(info, XR_TYPE_ACTIONS_SYNC_INFO);
    if (s->loss_pending) return XR_ERROR_SESSION_LOST;
    if (info->countActiveActionSets > 0 && !info->activeActionSets) return XR_ERROR_VALIDATION_FAILURE;
    std::vector<ActionSet*> active;
    for (uint32_t i = 0; i < info->countActiveActionSets; ++i) {
        ActionSet* as = runtime().registry.get<ActionSet>(id(info->activeActionSets[i].actionSet), Kind::ActionSet);
        if (!as || as->instance != s->instance) return XR_ERROR_HANDLE_INVALID;
        if (!as->attached) return XR_ERROR_ACTIONSET_NOT_ATTACHED;
        const XrPath sub = info->activeActionSets[i].subactionPath;
        if (sub != XR_NULL_PATH && !s->instance->paths.find(sub)) return XR_ERROR_PATH_INVALID;
        active.push_back(as);
    }
    const bool focused = s->state == XR_SESSION_STATE_FOCUSED;
    for (std::uint64_t sh : s->attached_action_sets) {
        ActionSet* as = runtime().registry.get<ActionSet>(sh, Kind::ActionSet);
        const bool is_active = focused && std::find(active.begin(), active.end(), as) != active.end();
        for (std::uint64_t h : as->actions) {
            Action* a = runtime().registry.get<Action>(h, Kind::Action);
            std::vector<std::string> subs = {""};
            for (XrPath p : a->subactions) subs.push_back(*s->instance->paths.find(p));
            for (const std::string& sub : subs) {
                Action::State next;
                for (const std::string& binding : is_active ? boundPaths(*s, *a, sub) : std::vector<std::string>{}) {
                    const Reading r = read(s->devices, binding);
                    if (!r.present) continue;
                    next.active = true;
                    next.b = next.b || r.b;
                    if (std::abs(r.f) > std::abs(next.f)) next.f = r.f;
                    if (r.v.norm() > next.v.norm()) next.v = r.v;
                }
                Action::State& prev = a->states[sub];
                const bool changed = next.active && prev.active &&
                                     (next.b != prev.b || next.f != prev.f || next.v != prev.v);
                next.changed = changed;
                next.last_change = changed || (next.active && !prev.active) ? s->last_predicted_ns : prev.last_change;
                prev = next;
            }
        }
    }
    return focused ? XR_SUCCESS : XR_SESSION_NOT_FOCUSED;
}

XrResult xrGetActionStateBoolean(XrSession session, const XrActionStateGetInfo* info, XrActionStateBoolean* state) {
    MRC_XR_LOCK;
    Action::State st;
    if (XrResult r = actionState(session, info, XR_ACTION_TYPE_BOOLEAN_INPUT, state, XR_TYPE_ACTION_STATE_BOOLEAN, st); XR_FAILED(r))
        return r;
    state->currentState = st.b ? XR_TRUE : XR_FALSE;
    state->changedSinceLastSync = st.changed ? XR_TRUE : XR_FALSE;
    state->lastChangeTime = st.last_change;
    state->isActive = st.active ? XR_TRUE : XR_FALSE;
    return XR_SUCCESS;
}

XrResult xrGetActionStateFloat(XrSession session, const XrActionStateGetInfo* info, XrActionStateFloat* state) {
    MRC_XR_LOCK;
    Action::State st;
    if (XrResult r = actionState(session, info, XR_ACTION_TYPE_FLOAT_INPUT, state, XR_TYPE_ACTION_STATE_FLOAT, st); XR_FAILED(r))
        return r;
    state->currentState = st.f;
    state->changedSinceLastSync = st.changed ? XR_TRUE : XR_FALSE;
    state->lastChangeTime = st.last_change;
    state->isActive = st.active ? XR_TRUE : XR_FALSE;
    return XR_SUCCESS;
}

XrResult xrGetActionStateVector2f(XrSession session, const XrActionStateGetInfo* info, XrActionStateVector2f* state) {
    MRC_XR_LOCK;
    Action::State st;
    if (XrResult r = actionState(session, info, XR_ACTION_TYPE_VECTOR2F_INPUT, state, XR_TYPE_ACTION_STATE_VECTOR2F, st); XR_FAILED(r))
        return r;
    state->currentState = {st.v.x(), st.v.y()};
    state->changedSinceLastSync = st.changed ? XR_TRUE : XR_FALSE;
    state->lastChangeTime = st.last_change;
    state->isActive = st.active ? XR_TRUE : XR_FALSE;
    return XR_SUCCESS;
}

XrResult xrGetActionStatePose(XrSession session, const XrActionStateGetInfo* info, XrActionStatePose* state) {
    MRC_XR_LOCK;
    Action::State st;
    if (XrResult r = actionState(session, info, XR_ACTION_TYPE_POSE_INPUT, state, XR_TYPE_ACTION_STATE_POSE, st); XR_FAILED(r))
        return r;
    state->isActive = st.active ? XR_TRUE : XR_FALSE;
    return XR_SUCCESS;
}

XrResult xrEnumerateBoundSourcesForAction(XrSession session, const XrBoundSourcesForActionEnumerateInfo* info, uint32_t capacity,
                                          uint32_t* count, XrPath* sources) {
    MRC_XR_LOCK;
    MRC_XR_GET(Session, s, session, Kind::Session);
    MRC_XR_CHECK_TYPE(info, XR_TYPE_BOUND_SOURCES_FOR_ACTION_ENUMERATE_INFO);
    MRC_XR_GET(Action, a, info->action, Kind::Action);
    if (!a->set->attached) return XR_ERROR_ACTIONSET_NOT_ATTACHED;
    std::vector<XrPath> paths;
    for (const std::string& b : boundPaths(*s, *a, "")) paths.push_back(s->instance->paths.intern(b));
    return fillArray(capacity, count, sources, paths);
}

XrResult xrGetInputSourceLocalizedName(XrSession session, const XrInputSourceLocalizedNameGetInfo* info, uint32_t capacity,
                                       uint32_t* count, char* buffer) {
    MRC_XR_LOCK;
    MRC_XR_GET(Session, s, session, Kind::Session);
    MRC_XR_CHECK_TYPE(info, XR_TYPE_INPUT_SOURCE_LOCALIZED_NAME_GET_INFO);
    if (s->attached_action_sets.empty()) return XR_ERROR_ACTIONSET_NOT_ATTACHED;
    const std::string* path = s->instance->paths.find(info->sourcePath);
    if (!path) return XR_ERROR_PATH_INVALID;
    if (info->whichComponents == 0) return XR_ERROR_VALIDATION_FAILURE;
    const bool left = path->rfind("/user/hand/left", 0) == 0;
    std::string name;
    auto add = [&](const std::string& part) { name += (name.empty() ? "" : " ") + part; };
    if (info->whichComponents & XR_INPUT_SOURCE_LOCALIZED_NAME_USER_PATH_BIT) add(left ? "Left Hand" : "Right Hand");
    if (info->whichComponents & XR_INPUT_SOURCE_LOCALIZED_NAME_INTERACTION_PROFILE_BIT) {
        auto it = s->current_profile.find(left ? "/user/hand/left" : "/user/hand/right");
        add(it != s->current_profile.end() && it->second == kTouch ? "Oculus Touch Controller" : "Simple Controller");
    }
    if (info->whichComponents & XR_INPUT_SOURCE_LOCALIZED_NAME_COMPONENT_BIT) {
        const auto input = path->find("/input/");
        std::string component = input == std::string::npos ? *path : path->substr(input + 7);
        component = component.substr(0, component.find('/'));
        if (!component.empty()) component[0] = static_cast<char>(std::toupper(component[0]));
        add(component);
    }
    return fillString(capacity, count, buffer, name);
}

XrResult xrApplyHapticFeedback(XrSession session, const XrHapticActionInfo* info, const XrHapticBaseHeader* feedback) {
    MRC_XR_LOCK;
    MRC_XR_GET(Session, s, session, Kind::Session);
    MRC_XR_CHECK_TYPE(info, XR_TYPE_HAPTIC_ACTION_INFO);
    MRC_XR_CHECK_TYPE(feedback, XR_TYPE_HAPTIC_VIBRATION);
    MRC_XR_GET(Action, a, info->action, Kind::Action);
    if (a->type != XR_ACTION_TYPE_VIBRATION_OUTPUT) return XR_ERROR_ACTION_TYPE_MISMATCH;
    if (!a->set->attached) return XR_ERROR_ACTIONSET_NOT_ATTACHED;
    std::string sub;
    if (XrResult r = checkSubaction(*s->instance, *a, info->subactionPath, sub); XR_FAILED(r)) return r;
    const auto* v = reinterpret_cast<const XrHapticVibration*>(feedback);
    if (s->state != XR_SESSION_STATE_FOCUSED) return XR_SESSION_NOT_FOCUSED;
    for (const std::string& b : boundPaths(*s, *a, sub))
        s->devices.hands[b.rfind("/user/hand/left", 0) == 0 ? kLeft : kRight].haptic_amplitude = std::clamp(v->amplitude, 0.f, 1.f);
    return XR_SUCCESS;
}

XrResult xrStopHapticFeedback(XrSession session, const XrHapticActionInfo* info) {
    MRC_XR_LOCK;
    MRC_XR_GET(Session, s, session, Kind::Session);
    MRC_XR_CHECK_TYPE(info, XR_TYPE_HAPTIC_ACTION_INFO);
    MRC_XR_GET(Action, a, info->action, Kind::Action);
    if (a->type != XR_ACTION_TYPE_VIBRATION_OUTPUT) return XR_ERROR_ACTION_TYPE_MISMATCH;
    if (!a->set->attached) return XR_ERROR_ACTIONSET_NOT_ATTACHED;
    std::string sub;
    if (XrResult r = checkSubaction(*s->instance, *a, info->subactionPath, sub); XR_FAILED(r)) return r;
    if (s->state != XR_SESSION_STATE_FOCUSED) return XR_SESSION_NOT_FOCUSED;
    for (const std::string& b : boundPaths(*s, *a, sub))
        s->devices.hands[b.rfind("/user/hand/left", 0) == 0 ? kLeft : kRight].haptic_amplitude = 0.f;
    return XR_SUCCESS;
}

}  // namespace api
}  // namespace mrc::xrsim
