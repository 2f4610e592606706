// What a simulator run looks like: the runtime profile it mimics, the eye size, the frame pacing,
// and where its input, captures and "real world" come from. Read at xrCreateInstance from the
// runtime manifest's "mrcompare_simulator" object, then from MRC_XR_SIM_* environment variables,
// which win (docs/headset-simulator.md lists them).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mrc::xrsim {

// Which real runtime the simulator behaves like (extensions and blend modes, nothing else).
enum class Profile {
    QuestLink,  // Meta's PC developer runtime over Link: OPAQUE, XR_FB_passthrough, anchors, depth
    WiVRn,      // WiVRn/Monado streaming to a Quest 3: ALPHA_BLEND and OPAQUE, no FB extensions
    VrOnly,     // SteamVR-like: OPAQUE, none of them
};
std::string profileName(Profile profile);
std::optional<Profile> profileFromName(const std::string& name);

enum class WindowMode { Auto, Off, Left, Right, Both };

struct Settings {
    Profile profile = Profile::QuestLink;  // most of the paper's users run a Quest 3 over Link
    // Per-eye recommended image size, pixels. Quest 3 recommends 2064 x 2208 over Link; tests use
    // small eyes (e.g. 320 x 352) because llvmpipe renders everything on the CPU.
    std::uint32_t eye_width = 2064, eye_height = 2208;
    // Display refresh rate xrWaitFrame paces to, Hz; 0 = unpaced (each call returns at once and the
    // predicted display time still advances by one 72 Hz period, so scripted runs are repeatable).
    double refresh_hz = 72.0;
    double ipd_m = 0.063;             // Quest 3's default lens spacing is near the adult median
    double head_height_m = 1.6;       // the standing head above the floor (STAGE/LOCAL_FLOOR origin)
    std::filesystem::path script;     // headless input timeline (JSON); empty = keyboard and mouse
    std::filesystem::path capture_dir;  // where scripted captures go (PNG per eye)
    std::filesystem::path frame_log;    // JSON log of the frames; empty = none
    std::filesystem::path world;        // the "real world" passthrough shows: a mesh, cloud or 3DGS
    std::vector<std::string> world_options;  // read options for it ("up=+z")
    std::filesystem::path anchor_store;      // the saved spatial anchors, kept between sessions (JSON)
    WindowMode window = WindowMode::Auto;
    // Finish the GPU's work in each xrEndFrame, so the frame log's compose_ms is the whole cost
    // (benchmarks); off by default, as a real compositor runs beside the application.
    bool synchronous_frames = false;
};

// Throws std::runtime_error naming the setting and the value when one is malformed.
Settings readSettings();

}  // namespace mrc::xrsim
