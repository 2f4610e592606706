#include "viewpoint_capture.h"

#include "openxr_util.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace mrc::xr {

namespace {

double unixNow() {
    return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// The number in "viewpoint-007"; 0 for other names.
int numberOf(const std::string& name) {
    int n = 0;
    char rest = 0;
    return std::sscanf(name.c_str(), "viewpoint-%d%c", &n, &rest) == 1 ? n : 0;
}

}  // namespace

ViewpointCapture::ViewpointCapture(std::filesystem::path file, double hold_s) : file_(std::move(file)), hold_s_(hold_s) {
    if (!(hold_s_ > 0) || !std::isfinite(hold_s_)) hold_s_ = kDefaultHoldS;
    std::error_code error;
    if (!std::filesystem::exists(file_, error)) return;
    try {
        written_ = eval::readHeadsetViewpoints(file_);
        for (const auto& v : written_.viewpoints) next_number_ = std::max(next_number_, numberOf(v.name) + 1);
    } catch (const std::exception& e) {
        unusable_ = std::string("viewpoints are not captured: ") + e.what() + " (give another file with --viewpoints)";
    }
}

ViewpointCapture::~ViewpointCapture() {
    if (writer_.valid()) writer_.wait();
}

std::string ViewpointCapture::begin(const std::array<XrView, 2>& views, const Eigen::Isometry3d& content_frame, XrTime time,
                                    int eye_width, int eye_height, const std::string& reconstruction) {
    eval::HeadsetViewpoint v;
    char name[32];
    std::snprintf(name, sizeof name, "viewpoint-%03d", next_number_++);
    v.name = name;
    const Eigen::Isometry3d stage_to_scan = content_frame.inverse();
    for (int eye : {0, 1}) {
        eval::HeadsetEye& e = v.eyes[eye];
        e.eye_to_scan = stage_to_scan * isometry(views[eye].pose);
        e.fov_left_rad = views[eye].fov.angleLeft;
        e.fov_right_rad = views[eye].fov.angleRight;
        e.fov_down_rad = views[eye].fov.angleDown;
        e.fov_up_rad = views[eye].fov.angleUp;
        e.width = eye_width;
        e.height = eye_height;
    }
    v.display_time_ns = time;
    v.start_unix_s = v.end_unix_s = unixNow();
    v.reconstruction = reconstruction;
    start_eye_in_stage_ = isometry(views[0].pose);
    start_time_ = time;
    current_ = v;
    return v.name;
}

std::optional<eval::HeadsetViewpoint> ViewpointCapture::update(const std::array<XrView, 2>& views, XrTime time) {
    if (!current_) return std::nullopt;
    const Eigen::Isometry3d eye = isometry(views[0].pose);
    current_->moved_m = std::max(current_->moved_m, (eye.translation() - start_eye_in_stage_.translation()).norm());
    const double turned = Eigen::AngleAxisd(eye.rotation() * start_eye_in_stage_.rotation().transpose()).angle() * 180.0 / EIGEN_PI;
    current_->turned_deg = std::max(current_->turned_deg, turned);
    // The window counts in the runtime's display time, as the frames are shown.
    if (static_cast<double>(time - start_time_) * 1e-9 < hold_s_) return std::nullopt;
    current_->end_unix_s = unixNow();
    eval::HeadsetViewpoint done = *current_;
    current_.reset();
    written_.viewpoints.push_back(done);
    if (writer_.valid()) writer_.wait();  // one write at a time, in order
    std::error_code error;
    if (file_.has_parent_path()) std::filesystem::create_directories(file_.parent_path(), error);
    writer_ = std::async(std::launch::async, [file = file_, copy = written_]() -> std::string {
        try {
            eval::writeHeadsetViewpoints(file, copy);
            return {};
        } catch (const std::exception& e) {
            return e.what();
        }
    });
    return done;
}

std::optional<std::string> ViewpointCapture::takeWriteError() {
    if (!writer_.valid() || writer_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return std::nullopt;
    const std::string error = writer_.get();
    if (error.empty()) return std::nullopt;
    return "the viewpoints could not be written: " + error;
}

}  // namespace mrc::xr
