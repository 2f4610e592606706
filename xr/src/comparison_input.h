// The comparison's input (one action set): the slider's hand pose, the left thumbstick (radius or
// opacity), invert, mode, next / previous reconstruction, re-centre, scan and the study panel's
// pointer, the evaluation viewpoint (right grip) with its pulse, suggested for Touch
// controllers and for the simple controller every runtime emulates.
#pragma once

#include <openxr/openxr.h>

namespace mrc::xr {

struct Actions {
    XrActionSet set = XR_NULL_HANDLE;
    XrAction slider_pose = XR_NULL_HANDLE, stick = XR_NULL_HANDLE, invert = XR_NULL_HANDLE, mode = XR_NULL_HANDLE,
             next = XR_NULL_HANDLE, previous = XR_NULL_HANDLE, recenter = XR_NULL_HANDLE, scan = XR_NULL_HANDLE;
    // The study's questionnaire panel: the right aim ray points, the right trigger (scan's) selects,
    // the left menu button opens and closes it.
    XrAction pointer_pose = XR_NULL_HANDLE, questionnaire = XR_NULL_HANDLE;
    // An evaluation viewpoint (viewpoint_capture.h): the right grip; the pulse marks its window.
    XrAction viewpoint = XR_NULL_HANDLE, pulse = XR_NULL_HANDLE;
    XrSpace slider_space = XR_NULL_HANDLE, pointer_space = XR_NULL_HANDLE;
    bool invert_was = false, mode_was = false, next_was = false, previous_was = false, recenter_was = false, questionnaire_was = false,
         viewpoint_was = false;
};

Actions makeActions(XrInstance instance);  // throws XrFailure
// True on the frame the button went down (was: its state at the last call).
bool pressed(XrSession session, XrAction action, bool& was);
// A short vibration of the right controller (the viewpoint window's start and end).
void pulse(XrSession session, const Actions& actions);

}  // namespace mrc::xr
