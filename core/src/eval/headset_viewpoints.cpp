#include "mrc/eval/headset_viewpoints.h"

#include "image_folder.h"

#include "mrc/util/atomic_file.h"
#include "mrc/util/error.h"
#include "mrc/util/text_file.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <regex>

namespace mrc::eval {

namespace {

constexpr const char* kFormat = "mrcompare-headset-viewpoints";

std::string utcText(double unix_s) {
    const auto seconds = static_cast<std::time_t>(std::floor(unix_s));
    std::tm tm{};
    gmtime_r(&seconds, &tm);
    char text[64];
    const int ms = std::clamp(static_cast<int>(std::lround((unix_s - std::floor(unix_s)) * 1000.0)), 0, 999);
    std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday,
                  tm.tm_hour, tm.tm_min, tm.tm_sec, ms);
    return text;
}

// The time as a Meta Quest stamps a screenshot's name, in this computer's time zone.
std::string screenshotStamp(double unix_s) {
    const auto seconds = static_cast<std::time_t>(std::floor(unix_s));
    std::tm tm{};
    localtime_r(&seconds, &tm);
    char text[32];
    std::strftime(text, sizeof text, "%Y%m%d-%H%M%S", &tm);
    return text;
}

// Reads fields of one JSON document, throwing FileError with the field's path.
struct Reader {
    const std::filesystem::path& file;
    [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
        throw FileError(file.string(), field + ": " + problem);
    }
    const nlohmann::json& member(const nlohmann::json& j, const char* key, const std::string& field) const {
        if (!j.is_object() || !j.contains(key)) fail(field, std::string("missing \"") + key + "\"");
        return j[key];
    }
    double number(const nlohmann::json& j, const std::string& field) const {
        if (!j.is_number()) fail(field, "expected a number");
        const double v = j.get<double>();
        if (!std::isfinite(v)) fail(field, "not a finite number");
        return v;
    }
    std::vector<double> numbers(const nlohmann::json& j, std::size_t count, const std::string& field) const {
        if (!j.is_array() || j.size() != count) fail(field, "expected " + std::to_string(count) + " numbers");
        std::vector<double> v;
        for (std::size_t i = 0; i < count; ++i) v.push_back(number(j[i], field + "[" + std::to_string(i) + "]"));
        return v;
    }
};

HeadsetEye readEye(const Reader& r, const nlohmann::json& j, const std::string& field) {
    HeadsetEye eye;
    const auto p = r.numbers(r.member(j, "position", field), 3, field + ".position");
    const auto q = r.numbers(r.member(j, "orientation", field), 4, field + ".orientation");
    const Eigen::Quaterniond rotation(q[3], q[0], q[1], q[2]);
    if (!(std::fabs(rotation.norm() - 1.0) < 1e-3)) r.fail(field + ".orientation", "not a unit quaternion [x, y, z, w]");
    eye.eye_to_scan.linear() = rotation.normalized().toRotationMatrix();
    eye.eye_to_scan.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
    const auto& fov = r.member(j, "fov_rad", field);
    eye.fov_left_rad = r.number(r.member(fov, "left", field + ".fov_rad"), field + ".fov_rad.left");
    eye.fov_right_rad = r.number(r.member(fov, "right", field + ".fov_rad"), field + ".fov_rad.right");
    eye.fov_down_rad = r.number(r.member(fov, "down", field + ".fov_rad"), field + ".fov_rad.down");
    eye.fov_up_rad = r.number(r.member(fov, "up", field + ".fov_rad"), field + ".fov_rad.up");
    const double limit = M_PI / 2 - 1e-3;
    for (double a : {eye.fov_left_rad, eye.fov_right_rad, eye.fov_down_rad, eye.fov_up_rad})
        if (std::fabs(a) >= limit) r.fail(field + ".fov_rad", "an angle of 90 degrees or more");
    if (!(eye.fov_left_rad < eye.fov_right_rad) || !(eye.fov_down_rad < eye.fov_up_rad))
        r.fail(field + ".fov_rad", "left must be less than right and down less than up");
    const auto size = r.numbers(r.member(j, "size", field), 2, field + ".size");
    if (size[0] < 1 || size[1] < 1 || size[0] > 65536 || size[1] > 65536 || size[0] != std::floor(size[0]) ||
        size[1] != std::floor(size[1]))
        r.fail(field + ".size", "expected [width, height] in whole pixels");
    eye.width = static_cast<int>(size[0]);
    eye.height = static_cast<int>(size[1]);
    return eye;
}

nlohmann::json eyeJson(const HeadsetEye& eye) {
    const Eigen::Quaterniond q(eye.eye_to_scan.rotation());
    const Eigen::Vector3d& t = eye.eye_to_scan.translation();
    return {{"position", {t.x(), t.y(), t.z()}},
            {"orientation", {q.x(), q.y(), q.z(), q.w()}},
            {"fov_rad", {{"left", eye.fov_left_rad}, {"right", eye.fov_right_rad}, {"down", eye.fov_down_rad}, {"up", eye.fov_up_rad}}},
            {"size", {eye.width, eye.height}}};
}

}  // namespace

HeadsetViewpointFile readHeadsetViewpoints(const std::filesystem::path& path) {
    const nlohmann::json j = readJsonFile(path.string());
    const Reader r{path};
    if (!j.is_object() || j.value("format", "") != kFormat)
        r.fail("format", std::string("not a headset viewpoint file (expected \"format\": \"") + kFormat + "\")");
    if (r.number(r.member(j, "version", "version"), "version") != 1) r.fail("version", "this version is unknown (expected 1)");
    const auto& list = r.member(j, "viewpoints", "viewpoints");
    if (!list.is_array()) r.fail("viewpoints", "expected a list");
    HeadsetViewpointFile file;
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string field = "viewpoints[" + std::to_string(i) + "]";
        const auto& v = list[i];
        HeadsetViewpoint h;
        const auto& name = r.member(v, "name", field);
        if (!name.is_string() || name.get<std::string>().empty()) r.fail(field + ".name", "expected a name");
        h.name = name.get<std::string>();
        if (h.name.find_first_of("/\\") != std::string::npos || h.name == "." || h.name == "..")
            r.fail(field + ".name", "a name cannot be a path");
        const auto& eyes = r.member(v, "eyes", field);
        if (!eyes.is_array() || eyes.size() != 2) r.fail(field + ".eyes", "expected the left and the right eye");
        for (int e : {0, 1}) h.eyes[e] = readEye(r, eyes[e], field + ".eyes[" + std::to_string(e) + "]");
        h.start_unix_s = r.number(r.member(v, "start_unix_s", field), field + ".start_unix_s");
        h.end_unix_s = r.number(r.member(v, "end_unix_s", field), field + ".end_unix_s");
        if (!(h.end_unix_s >= h.start_unix_s)) r.fail(field + ".end_unix_s", "the window ends before it starts");
        if (v.contains("display_time_ns")) {
            if (!v["display_time_ns"].is_number_integer()) r.fail(field + ".display_time_ns", "expected a whole number");
            h.display_time_ns = v["display_time_ns"].get<std::int64_t>();
        }
        if (v.contains("moved_m")) h.moved_m = r.number(v["moved_m"], field + ".moved_m");
        if (v.contains("turned_deg")) h.turned_deg = r.number(v["turned_deg"], field + ".turned_deg");
        if (v.contains("reconstruction") && v["reconstruction"].is_string()) h.reconstruction = v["reconstruction"].get<std::string>();
        for (const auto& earlier : file.viewpoints)
            if (earlier.name == h.name) r.fail(field + ".name", "\"" + h.name + "\" is used twice");
        file.viewpoints.push_back(std::move(h));
    }
    return file;
}

void writeHeadsetViewpoints(const std::filesystem::path& path, const HeadsetViewpointFile& file) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& v : file.viewpoints)
        list.push_back({{"name", v.name},
                        {"start_utc", utcText(v.start_unix_s)},
                        {"start_unix_s", v.start_unix_s},
                        // Which screenshot is this viewpoint's: the one whose name's time lies in here.
                        {"screenshot_named", {screenshotStamp(v.start_unix_s), screenshotStamp(v.end_unix_s)}},
                        {"end_unix_s", v.end_unix_s},
                        {"display_time_ns", v.display_time_ns},
                        {"moved_m", v.moved_m},
                        {"turned_deg", v.turned_deg},
                        {"reconstruction", v.reconstruction},
                        {"eyes", {eyeJson(v.eyes[0]), eyeJson(v.eyes[1])}}});
    const nlohmann::json j = {
        {"format", kFormat},
        {"version", 1},
        {"frame", "the scan's frame (metres, +y up); eyes as OpenXR views: x right, y up, looking along -z"},
        {"screenshots", "each viewpoint's headset screenshot is the one taken between start and end (wall clock, UTC)"},
        {"viewpoints", list}};
    writeFileAtomically(path.string(), [&](std::ostream& out) { out << j.dump(2) << "\n"; });
}

Viewpoint viewpointOf(const HeadsetViewpoint& viewpoint, int eye, const std::string& name, int width, int height) {
    if (eye != 0 && eye != 1) throw ParameterError("the eye is 0 (left) or 1 (right)");
    const HeadsetEye& e = viewpoint.eyes[eye];
    if (width <= 0 || height <= 0) {
        width = e.width;
        height = e.height;
    }
    const double own = static_cast<double>(e.width) / e.height, given = static_cast<double>(width) / height;
    if (std::fabs(given / own - 1.0) > 0.01)
        throw ParameterError(name + " is " + std::to_string(width) + "x" + std::to_string(height) + " and viewpoint " + viewpoint.name +
                             "'s eye " + std::to_string(e.width) + "x" + std::to_string(e.height) +
                             ": another aspect ratio, so not the whole eye's view (set the headset's screenshots to the eye's "
                             "aspect ratio)");
    Viewpoint v;
    v.name = name;
    v.width = width;
    v.height = height;
    // The image's edges lie half a pixel outside its first and last pixel centres (viewOf's convention).
    const double tl = std::tan(e.fov_left_rad), tr = std::tan(e.fov_right_rad);
    const double td = std::tan(e.fov_down_rad), tu = std::tan(e.fov_up_rad);
    v.fx = width / (tr - tl);
    v.fy = height / (tu - td);
    v.cx = -0.5 - v.fx * tl;
    v.cy = -0.5 + v.fy * tu;
    // OpenXR's eye (y up, looking along −z) to OpenCV's camera (y down, z forward).
    Eigen::Isometry3d camera_to_scan = e.eye_to_scan;
    camera_to_scan.linear() = e.eye_to_scan.linear() * Eigen::Vector3d(1, -1, -1).asDiagonal();
    v.world_to_camera = camera_to_scan.inverse();
    return v;
}

ScreenshotTime screenshotTime(const std::filesystem::path& file) {
    static const std::regex stamp(R"((\d{4})(\d{2})(\d{2})[-_ T]?(\d{2})(\d{2})(\d{2}))");
    std::smatch m;
    const std::string stem = file.stem().string();
    if (std::regex_search(stem, m, stamp)) {
        std::tm tm{};
        tm.tm_year = std::stoi(m[1]) - 1900;
        tm.tm_mon = std::stoi(m[2]) - 1;
        tm.tm_mday = std::stoi(m[3]);
        tm.tm_hour = std::stoi(m[4]);
        tm.tm_min = std::stoi(m[5]);
        tm.tm_sec = std::stoi(m[6]);
        tm.tm_isdst = -1;  // the time zone's rule for that date
        const bool plausible = tm.tm_year >= 100 && tm.tm_mon <= 11 && tm.tm_mday >= 1 && tm.tm_mday <= 31 && tm.tm_hour <= 23 &&
                               tm.tm_min <= 59 && tm.tm_sec <= 60;
        if (plausible) {
            const std::time_t t = std::mktime(&tm);
            if (t != static_cast<std::time_t>(-1)) return {static_cast<double>(t), static_cast<double>(t) + 1.0, true};
        }
    }
    std::error_code error;
    const auto modified = std::filesystem::last_write_time(file, error);
    if (error) throw FileError(file.string(), "cannot read when it was taken: " + error.message());
    const auto system = std::chrono::file_clock::to_sys(modified);
    const double t = std::chrono::duration<double>(system.time_since_epoch()).count();
    return {t, t, false};
}

ScreenshotMatch matchScreenshots(const std::vector<HeadsetViewpoint>& viewpoints, const std::vector<std::filesystem::path>& screenshots,
                                 double tolerance_s, double clock_offset_s) {
    if (!(tolerance_s >= 0) || !std::isfinite(clock_offset_s)) throw ParameterError("the tolerance must be 0 s or more and the clock offset finite");
    ScreenshotMatch match;
    match.screenshot_of.resize(viewpoints.size());
    std::vector<std::vector<std::pair<double, std::filesystem::path>>> candidates(viewpoints.size());
    std::size_t from_dates = 0;
    for (const auto& shot : screenshots) {
        const ScreenshotTime time = screenshotTime(shot);
        from_dates += time.from_name ? 0 : 1;
        const double a = time.start_unix_s + clock_offset_s, b = time.end_unix_s + clock_offset_s, mid = 0.5 * (a + b);
        std::optional<std::size_t> nearest;
        double nearest_distance = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < viewpoints.size(); ++i) {
            const HeadsetViewpoint& v = viewpoints[i];
            if (b < v.start_unix_s - tolerance_s || a > v.end_unix_s + tolerance_s) continue;
            const double distance = std::fabs(mid - 0.5 * (v.start_unix_s + v.end_unix_s));
            if (distance < nearest_distance) {
                nearest_distance = distance;
                nearest = i;
            }
        }
        if (nearest) candidates[*nearest].emplace_back(nearest_distance, shot);
        else match.unmatched.push_back(shot);
    }
    for (std::size_t i = 0; i < viewpoints.size(); ++i) {
        auto& list = candidates[i];
        std::sort(list.begin(), list.end());
        if (!list.empty()) match.screenshot_of[i] = list.front().second;
        for (std::size_t k = 1; k < list.size(); ++k)
            match.notes.push_back(list[k].second.filename().string() + " was also taken in " + viewpoints[i].name + "'s window; " +
                                  list.front().second.filename().string() + " is used");
        if (!list.empty() && !isSteady(viewpoints[i])) {
            char line[200];
            std::snprintf(line, sizeof line, " moved %.1f cm and turned %.1f degrees during its window: its screenshot may not show the recorded view",
                          100.0 * viewpoints[i].moved_m, viewpoints[i].turned_deg);
            match.notes.push_back(viewpoints[i].name + line);
        }
    }
    if (from_dates)
        match.notes.push_back(std::to_string(from_dates) + (from_dates == 1 ? " screenshot has" : " screenshots have") +
                              " no date and time in the name: matched by the file's modification time, which copying may change");
    return match;
}

ScreenshotViewpoints screenshotViewpoints(const HeadsetViewpointFile& file, const std::filesystem::path& folder, int eye,
                                          double tolerance_s, double clock_offset_s) {
    std::vector<std::string> problems;
    const auto images = detail::imagesByName(folder.string(), problems);
    std::vector<std::filesystem::path> shots;
    for (const auto& [name, path] : images) shots.emplace_back(path);
    ScreenshotViewpoints out;
    out.match = matchScreenshots(file.viewpoints, shots, tolerance_s, clock_offset_s);
    out.match.notes.insert(out.match.notes.begin(), problems.begin(), problems.end());
    for (std::size_t i = 0; i < file.viewpoints.size(); ++i) {
        const auto& shot = out.match.screenshot_of[i];
        if (!shot) continue;
        const cv::Mat image = cv::imread(shot->string(), cv::IMREAD_UNCHANGED);
        if (image.empty()) throw FileError(shot->string(), "cannot be read as an image");
        out.viewpoints.push_back(viewpointOf(file.viewpoints[i], eye, shot->stem().string(), image.cols, image.rows));
        out.viewpoint_names.push_back(file.viewpoints[i].name);
    }
    return out;
}

const Viewpoint& commonCamera(const ScreenshotViewpoints& screenshots) {
    if (screenshots.viewpoints.empty()) throw ParameterError("no screenshot belongs to a viewpoint: there is no camera");
    const Viewpoint& first = screenshots.viewpoints.front();
    for (const auto& v : screenshots.viewpoints)
        if (v.width != first.width || v.height != first.height || std::fabs(v.fx - first.fx) > 0.5 || std::fabs(v.fy - first.fy) > 0.5 ||
            std::fabs(v.cx - first.cx) > 0.5 || std::fabs(v.cy - first.cy) > 0.5)
            throw ParameterError(v.name + "'s camera differs from " + first.name +
                                 "'s (another size or field of view): the screenshots share no single camera");
    return first;
}

}  // namespace mrc::eval
