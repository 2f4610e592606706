// Evaluation viewpoints captured in the headset (mrcompare-xr's viewpoint button, the right grip):
// the eyes' poses and fields of view at the moment the user asked, in the scan's frame, and the
// wall-clock window during which the app showed pure passthrough, so that the headset's own
// screenshot taken in that window is a see-through image of exactly that view. PC applications
// cannot read the passthrough pixels; the screenshot is matched to its viewpoint by its time.
// The file is JSON (docs/evaluation.md, "Viewpoints from the headset"), written by the headset and
// read by mrcompare eval viewpoints and eval render.
#pragma once

#include "mrc/eval/viewpoints.h"

#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mrc::eval {

struct HeadsetEye {
    // OpenXR's view: x right, y up, looking along −z; metres, in the scan's frame (where eval render
    // places the registered reconstruction).
    Eigen::Isometry3d eye_to_scan = Eigen::Isometry3d::Identity();
    // OpenXR's XrFovf, radians: left and down are negative for a centred eye.
    double fov_left_rad = 0, fov_right_rad = 0, fov_down_rad = 0, fov_up_rad = 0;
    int width = 0, height = 0;  // the eye's image as the runtime recommends it, pixels
};

struct HeadsetViewpoint {
    std::string name;                // "viewpoint-001"
    std::array<HeadsetEye, 2> eyes;  // left, right
    std::int64_t display_time_ns = 0;  // the runtime's XrTime of the frame recorded
    // The pure-passthrough window on the wall clock, seconds since 1970 (UTC).
    double start_unix_s = 0, end_unix_s = 0;
    // How far the left eye moved and turned from the recorded pose during the window: a screenshot
    // taken after a move does not show the recorded view.
    double moved_m = 0, turned_deg = 0;
    std::string reconstruction;  // the reconstruction shown before the capture (its file), for the record
};

struct HeadsetViewpointFile {
    std::vector<HeadsetViewpoint> viewpoints;
};

// Throws FileError naming the file and the field ("viewpoints[2].eyes[0].fov").
HeadsetViewpointFile readHeadsetViewpoints(const std::filesystem::path& path);
// Written atomically (the previous file stays whole if writing fails).
void writeHeadsetViewpoints(const std::filesystem::path& path, const HeadsetViewpointFile& file);

// A move or turn beyond these during the window makes the viewpoint unsteady (said when matching).
inline constexpr double kSteadyMovedM = 0.01, kSteadyTurnedDeg = 1.0;
inline bool isSteady(const HeadsetViewpoint& v) { return v.moved_m <= kSteadyMovedM && v.turned_deg <= kSteadyTurnedDeg; }

// The eye (0 left, 1 right) as a pinhole viewpoint named `name`, at `width` x `height` pixels (0:
// the eye's own size). A headset screenshot is the eye's image resampled, so a different size scales
// the intrinsics; a different aspect ratio means the screenshot is a crop of unknown extent, and
// throws ParameterError saying both sizes.
Viewpoint viewpointOf(const HeadsetViewpoint& viewpoint, int eye, const std::string& name, int width = 0, int height = 0);

// When a screenshot was taken: from a date and time in its name (YYYYMMDD, then HHMMSS, as Meta
// Quest and Android name them: com.oculus.vrshell-20261224-153012.jpg), read in this computer's
// time zone and one second long; otherwise from the file's modification time.
struct ScreenshotTime {
    double start_unix_s = 0, end_unix_s = 0;
    bool from_name = false;
};
ScreenshotTime screenshotTime(const std::filesystem::path& file);

// Which screenshot belongs to which viewpoint: a screenshot whose time (plus clock_offset_s, the
// headset's clock behind the computer's) overlaps a viewpoint's window widened by tolerance_s goes to
// the nearest such viewpoint; a viewpoint with several keeps the one nearest its window's middle.
struct ScreenshotMatch {
    std::vector<std::optional<std::filesystem::path>> screenshot_of;  // per viewpoint
    std::vector<std::filesystem::path> unmatched;                      // screenshots in no window
    std::vector<std::string> notes;  // one line each: extra screenshots, unsteady viewpoints, times from file dates
};
ScreenshotMatch matchScreenshots(const std::vector<HeadsetViewpoint>& viewpoints,
                                 const std::vector<std::filesystem::path>& screenshots, double tolerance_s = 1.0,
                                 double clock_offset_s = 0.0);

// The viewpoints of the screenshots in `folder`: each matched screenshot's viewpoint, named as the
// screenshot (without extension, as eval visual pairs images and renders) at its size, for the eye
// (0 left, 1 right) the headset's screenshots show. Throws FileError for a missing folder or an
// unreadable screenshot, ParameterError for a screenshot of another aspect ratio.
struct ScreenshotViewpoints {
    std::vector<Viewpoint> viewpoints;  // in the order of the viewpoint file
    std::vector<std::string> viewpoint_names;  // the headset viewpoint each came from
    ScreenshotMatch match;
};
ScreenshotViewpoints screenshotViewpoints(const HeadsetViewpointFile& file, const std::filesystem::path& folder, int eye = 0,
                                          double tolerance_s = 1.0, double clock_offset_s = 0.0);

// The one pinhole camera all the screenshots share (the eye's field of view is fixed), for the
// marker measurement; throws ParameterError when there is none or two differ by over half a pixel.
const Viewpoint& commonCamera(const ScreenshotViewpoints& screenshots);

}  // namespace mrc::eval
