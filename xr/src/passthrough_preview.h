// The one session the headset mode runs before the comparison itself arrives (the headset-mode
// issue): the room through passthrough, as the runtime offers it — XR_FB_passthrough under a
// transparent projection layer (Meta Link), the ALPHA_BLEND environment blend (WiVRn, Monado), or
// a plain grey view where the runtime has no passthrough (SteamVR). It runs until the runtime
// ends the session (the user leaves, or the simulator's script says so).
#pragma once

#include <string>

namespace mrc::xr {

struct PreviewResult {
    bool ran = false;
    std::string passthrough;  // "XR_FB_passthrough", "ALPHA_BLEND" or "none"
    unsigned long long frames = 0;
    std::string error;        // what stopped it, when it did not run to the end
};

PreviewResult runPassthroughPreview();

}  // namespace mrc::xr
