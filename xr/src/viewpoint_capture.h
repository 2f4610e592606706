// Evaluation viewpoints in the headset (the objective evaluation's VST viewpoints): the right grip
// (or the studio's command) records both eyes' poses in the scan's frame, their fields of view,
// the image size and the time, then opens a window of pure passthrough (hold_s seconds, no
// reconstruction, HUD or panel) in which the user takes the headset's own screenshot; a short
// pulse on the right controller marks the window's start and end. PC applications cannot read the
// passthrough pixels, so the screenshot is matched to its viewpoint afterwards by its time
// (mrcompare eval viewpoints). Viewpoints are added to one file (mrc/eval/headset_viewpoints.h),
// rewritten atomically on a worker thread, so the frame loop never waits on the disk.
#pragma once

#include "mrc/eval/headset_viewpoints.h"

#include "openxr_extensions.h"
#include "openxr_gl.h"

#include <array>
#include <filesystem>
#include <future>
#include <optional>
#include <string>

namespace mrc::xr {

class ViewpointCapture {
public:
    static constexpr double kDefaultHoldS = 3.0;  // time to press the headset's screenshot buttons
    // Reads `file` when it exists (its viewpoints are kept; new ones continue the numbering).
    ViewpointCapture(std::filesystem::path file, double hold_s);
    ~ViewpointCapture();  // waits for the last write
    ViewpointCapture(const ViewpointCapture&) = delete;
    ViewpointCapture& operator=(const ViewpointCapture&) = delete;

    // Why viewpoints cannot be captured (the file is no viewpoint file); empty when they can.
    const std::string& unusable() const { return unusable_; }
    const std::filesystem::path& file() const { return file_; }
    bool holding() const { return current_.has_value(); }

    // Opens the window at this frame: `views` located in STAGE, content_frame the scan's frame in
    // STAGE. Returns the new viewpoint's name.
    std::string begin(const std::array<XrView, 2>& views, const Eigen::Isometry3d& content_frame, XrTime time, int eye_width,
                      int eye_height, const std::string& reconstruction);
    // Each frame while holding: follows the left eye's motion; at the window's end returns the
    // viewpoint, which is then written.
    std::optional<eval::HeadsetViewpoint> update(const std::array<XrView, 2>& views, XrTime time);
    // A failed write of the file, once (the viewpoints stay in memory and go out with the next).
    std::optional<std::string> takeWriteError();

private:
    std::filesystem::path file_;
    double hold_s_;
    std::string unusable_;
    eval::HeadsetViewpointFile written_;
    std::optional<eval::HeadsetViewpoint> current_;
    Eigen::Isometry3d start_eye_in_stage_ = Eigen::Isometry3d::Identity();
    XrTime start_time_ = 0;
    int next_number_ = 1;
    std::future<std::string> writer_;  // the error text, empty on success
};

}  // namespace mrc::xr
