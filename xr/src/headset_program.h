// The headset mode's program (hello_xr's "program" part): instance -> system -> session ->
// swapchains -> frame loop, showing the registered reconstructions over the room with the 3D
// Slider. The runtime decides the composition:
//  (a) XR_FB_passthrough under a projection layer with BLEND_TEXTURE_SOURCE_ALPHA (Meta Link),
//  (b) the ALPHA_BLEND environment blend (WiVRn, Monado),
//  (c) neither (SteamVR): OPAQUE, with the scan drawn as a stand-in for the room (said on stdout
//      and in the log).
#pragma once

#include "content.h"

#include <filesystem>
#include <memory>
#include <string>

namespace mrc::xr {

class StudySession;  // study_session.h (Qt: kept out of this header)

struct HeadsetOptions {
    Content content;
    std::filesystem::path log;  // the session log (JSON Lines); empty = none
    // Make a spatial anchor at the scan's origin (STAGE's) and save it, so an export anchored to
    // its UUID finds the room again in later sessions (XR_FB_spatial_entity runtimes).
    bool create_anchor = false;
    bool hud = true;  // the panel naming the reconstruction and the mode (tests comparing pixels turn it off)
    std::string studio_socket;  // the studio's local socket (studio_link.h); empty = none
    std::filesystem::path scan_folder = ".";  // where on-the-fly scans are written
    // No reconstruction: the room through passthrough alone (mrcompare-xr --simulator without files).
    bool preview = false;
    // A study session (mrcompare-xr --study): blind letters on the HUD, the questionnaire panel
    // (left menu button, or the console), the session recorded in the study.
    std::shared_ptr<StudySession> study;
    std::string language = "en";  // the panel's questionnaire texts
    // Evaluation viewpoints (viewpoint_capture.h) are added to this file; empty: beside the log
    // (LOG-viewpoints.json), or viewpoints.json in the current folder without a log.
    std::filesystem::path viewpoints_file;
    double viewpoint_hold_s = 3.0;  // the pure-passthrough window for the headset's screenshot
};

struct HeadsetResult {
    bool ok = false;
    std::string composition;  // "XR_FB_passthrough", "ALPHA_BLEND" or "scan stand-in"
    unsigned long long frames = 0;
    std::string ended;        // why the session ended ("the user left", "the runtime lost the session", ...)
    std::string created_anchor;  // the UUID of the anchor create_anchor saved
    bool anchored = false;       // the content followed content.anchor_uuid's anchor
};

HeadsetResult runHeadsetSession(HeadsetOptions options);

// Asks a running session to end as the user leaving would (xrRequestExitSession); safe to call
// from a signal handler (SIGTERM, SIGINT: the studio's Stop, Ctrl+C).
void requestHeadsetStop();

}  // namespace mrc::xr
