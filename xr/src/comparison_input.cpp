#include "comparison_input.h"

#include "openxr_util.h"

#include <cstring>
#include <utility>
#include <vector>

namespace mrc::xr {

namespace {

XrAction makeAction(XrInstance instance, XrActionSet set, const char* name, const char* localized, XrActionType type) {
    XrActionCreateInfo info{XR_TYPE_ACTION_CREATE_INFO};
    std::strncpy(info.actionName, name, XR_MAX_ACTION_NAME_SIZE - 1);
    std::strncpy(info.localizedActionName, localized, XR_MAX_LOCALIZED_ACTION_NAME_SIZE - 1);
    info.actionType = type;
    XrAction action = XR_NULL_HANDLE;
    check(instance, xrCreateAction(set, &info, &action), "xrCreateAction");
    return action;
}

XrPath path(XrInstance instance, const char* s) {
    XrPath p = XR_NULL_PATH;
    check(instance, xrStringToPath(instance, s, &p), "xrStringToPath");
    return p;
}

}  // namespace

Actions makeActions(XrInstance instance) {
    Actions a;
    XrActionSetCreateInfo info{XR_TYPE_ACTION_SET_CREATE_INFO};
    std::strcpy(info.actionSetName, "comparison");
    std::strcpy(info.localizedActionSetName, "Comparison");
    check(instance, xrCreateActionSet(instance, &info, &a.set), "xrCreateActionSet");
    a.slider_pose = makeAction(instance, a.set, "slider_pose", "Slider (left hand)", XR_ACTION_TYPE_POSE_INPUT);
    a.stick = makeAction(instance, a.set, "slider_size", "Slider size or opacity", XR_ACTION_TYPE_VECTOR2F_INPUT);
    a.invert = makeAction(instance, a.set, "invert", "Invert or switch", XR_ACTION_TYPE_BOOLEAN_INPUT);
    a.mode = makeAction(instance, a.set, "slider_mode", "Next slider mode", XR_ACTION_TYPE_BOOLEAN_INPUT);
    a.next = makeAction(instance, a.set, "next_reconstruction", "Next reconstruction", XR_ACTION_TYPE_BOOLEAN_INPUT);
    a.previous = makeAction(instance, a.set, "previous_reconstruction", "Previous reconstruction", XR_ACTION_TYPE_BOOLEAN_INPUT);
    a.recenter = makeAction(instance, a.set, "recenter", "Re-centre here", XR_ACTION_TYPE_BOOLEAN_INPUT);
    a.scan = makeAction(instance, a.set, "scan", "Scan (hold) or select on the panel", XR_ACTION_TYPE_BOOLEAN_INPUT);
    a.pointer_pose = makeAction(instance, a.set, "pointer_pose", "Panel pointer (right hand)", XR_ACTION_TYPE_POSE_INPUT);
    a.questionnaire = makeAction(instance, a.set, "questionnaire", "Questionnaire panel", XR_ACTION_TYPE_BOOLEAN_INPUT);
    a.viewpoint = makeAction(instance, a.set, "viewpoint", "Evaluation viewpoint", XR_ACTION_TYPE_BOOLEAN_INPUT);
    a.pulse = makeAction(instance, a.set, "pulse", "Viewpoint pulse", XR_ACTION_TYPE_VIBRATION_OUTPUT);
    auto suggest = [&](const char* profile, std::vector<std::pair<XrAction, const char*>> bindings) {
        std::vector<XrActionSuggestedBinding> list;
        for (auto [action, binding] : bindings) list.push_back({action, path(instance, binding)});
        XrInteractionProfileSuggestedBinding s{XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING};
        s.interactionProfile = path(instance, profile);
        s.countSuggestedBindings = static_cast<uint32_t>(list.size());
        s.suggestedBindings = list.data();
        check(instance, xrSuggestInteractionProfileBindings(instance, &s), profile);
    };
    suggest("/interaction_profiles/oculus/touch_controller",
            {{a.slider_pose, "/user/hand/left/input/grip/pose"}, {a.stick, "/user/hand/left/input/thumbstick"},
             {a.invert, "/user/hand/left/input/x/click"}, {a.mode, "/user/hand/left/input/y/click"},
             {a.next, "/user/hand/right/input/a/click"}, {a.previous, "/user/hand/right/input/b/click"},
             {a.recenter, "/user/hand/right/input/thumbstick/click"}, {a.scan, "/user/hand/right/input/trigger/value"},
             {a.pointer_pose, "/user/hand/right/input/aim/pose"}, {a.questionnaire, "/user/hand/left/input/menu/click"},
             {a.viewpoint, "/user/hand/right/input/squeeze/value"}, {a.pulse, "/user/hand/right/output/haptic"}});
    suggest("/interaction_profiles/khr/simple_controller",
            {{a.slider_pose, "/user/hand/left/input/grip/pose"}, {a.invert, "/user/hand/left/input/select/click"},
             {a.mode, "/user/hand/left/input/menu/click"}, {a.next, "/user/hand/right/input/select/click"},
             {a.pointer_pose, "/user/hand/right/input/aim/pose"}, {a.pulse, "/user/hand/right/output/haptic"}});
    return a;
}

bool pressed(XrSession session, XrAction action, bool& was) {
    XrActionStateGetInfo get{XR_TYPE_ACTION_STATE_GET_INFO};
    get.action = action;
    XrActionStateBoolean state{XR_TYPE_ACTION_STATE_BOOLEAN};
    if (XR_FAILED(xrGetActionStateBoolean(session, &get, &state)) || !state.isActive) {
        was = false;
        return false;
    }
    const bool down = state.currentState && !was;
    was = state.currentState;
    return down;
}

void pulse(XrSession session, const Actions& actions) {
    XrHapticActionInfo info{XR_TYPE_HAPTIC_ACTION_INFO};
    info.action = actions.pulse;
    XrHapticVibration vibration{XR_TYPE_HAPTIC_VIBRATION};
    vibration.duration = 80'000'000;  // 80 ms: felt, not a buzz
    vibration.frequency = XR_FREQUENCY_UNSPECIFIED;
    vibration.amplitude = 0.6f;
    xrApplyHapticFeedback(session, &info, reinterpret_cast<const XrHapticBaseHeader*>(&vibration));  // a missing controller is no error
}

}  // namespace mrc::xr
