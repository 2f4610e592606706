// mrcompare eval viewpoints: the viewpoints captured in the headset, and which of the headset's
// screenshots belongs to each (by its time), for checking a capture before rendering; optionally
// the screenshots' pinhole camera as an OpenCV file for eval aruco.
#include "../command.h"
#include "mrc/eval/headset_viewpoints.h"
#include "mrc/eval/marker_error.h"
#include "mrc/util/error.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>

namespace mrc::cli {

namespace {

std::string localTime(double unix_s) {
    const auto seconds = static_cast<std::time_t>(std::floor(unix_s));
    std::tm tm{};
    localtime_r(&seconds, &tm);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S", &tm);
    return text;
}

double degrees(double rad) { return rad * 180.0 / M_PI; }

}  // namespace

void addEvalViewpointsCommand(CLI::App& eval, Context& context) {
    auto* command = eval.add_subcommand(
        "viewpoints", "The viewpoints captured in the headset and the screenshot that belongs to each");
    struct Arguments {
        std::string file, screenshots, eye = "left", camera_out;
        double tolerance_s = 1.0, clock_offset_s = 0.0;
    };
    auto a = std::make_shared<Arguments>();
    command->add_option("viewpoints", a->file, "The headset's viewpoint file (mrcompare-xr --viewpoints)")->required();
    command->add_option("--screenshots", a->screenshots, "The headset's screenshots, copied from the headset");
    command->add_option("--eye", a->eye, "The eye the screenshots show")
        ->check(CLI::IsMember({"left", "right"}))
        ->capture_default_str();
    command->add_option("--tolerance", a->tolerance_s, "Seconds a screenshot may lie outside its viewpoint's window")
        ->capture_default_str();
    command->add_option("--clock-offset", a->clock_offset_s, "Seconds the headset's clock is behind this computer's")
        ->capture_default_str();
    command->add_option("--camera-out", a->camera_out,
                        "Write the screenshots' pinhole camera (OpenCV FileStorage) for eval aruco --camera");
    command->callback([&context, a] {
        context.action = [&context, a] {
            if (!a->camera_out.empty() && a->screenshots.empty())
                throw ParameterError("--camera-out needs --screenshots (the camera is the screenshots')");
            const eval::HeadsetViewpointFile file = eval::readHeadsetViewpoints(a->file);
            const int eye = a->eye == "right" ? 1 : 0;
            std::optional<eval::ScreenshotViewpoints> shots;
            if (!a->screenshots.empty())
                shots = eval::screenshotViewpoints(file, a->screenshots, eye, a->tolerance_s, a->clock_offset_s);
            nlohmann::json doc = {{"file", a->file}, {"viewpoints", nlohmann::json::array()}};
            if (!context.json) {
                context.out << a->file << ": " << file.viewpoints.size()
                            << (file.viewpoints.size() == 1 ? " viewpoint" : " viewpoints") << " captured in the headset\n";
            }
            std::size_t next_shot = 0, missing = 0;
            for (std::size_t i = 0; i < file.viewpoints.size(); ++i) {
                const eval::HeadsetViewpoint& v = file.viewpoints[i];
                const eval::HeadsetEye& e = v.eyes[eye];
                nlohmann::json line = {{"name", v.name},
                                       {"start_unix_s", v.start_unix_s},
                                       {"end_unix_s", v.end_unix_s},
                                       {"local_time", localTime(v.start_unix_s)},
                                       {"moved_m", v.moved_m},
                                       {"turned_deg", v.turned_deg},
                                       {"steady", eval::isSteady(v)},
                                       {"eye_size", {e.width, e.height}},
                                       {"field_of_view_deg",
                                        {degrees(e.fov_right_rad - e.fov_left_rad), degrees(e.fov_up_rad - e.fov_down_rad)}}};
                std::string shot_text;
                if (shots) {
                    if (const auto& shot = shots->match.screenshot_of[i]) {
                        const eval::Viewpoint& camera = shots->viewpoints[next_shot++];
                        line["screenshot"] = shot->string();
                        line["screenshot_size"] = {camera.width, camera.height};
                        shot_text = "  <- " + shot->filename().string() + " (" + std::to_string(camera.width) + "x" +
                                    std::to_string(camera.height) + ")";
                    } else {
                        ++missing;
                        line["screenshot"] = nullptr;
                        shot_text = "  no screenshot in its window";
                    }
                }
                doc["viewpoints"].push_back(line);
                if (context.json) continue;
                char text[200];
                std::snprintf(text, sizeof text, "  %-16s %s  held %.1f s, moved %.1f cm, turned %.1f deg%s", v.name.c_str(),
                              localTime(v.start_unix_s).c_str(), v.end_unix_s - v.start_unix_s, 100.0 * v.moved_m, v.turned_deg,
                              eval::isSteady(v) ? "" : " (unsteady)");
                context.out << text << shot_text << "\n";
            }
            if (shots) {
                doc["unmatched_screenshots"] = nlohmann::json::array();
                for (const auto& s : shots->match.unmatched) doc["unmatched_screenshots"].push_back(s.string());
                doc["notes"] = shots->match.notes;
                if (!context.json) {
                    for (const auto& s : shots->match.unmatched)
                        context.out << "Taken in no viewpoint's window: " << s.filename().string() << "\n";
                    for (const auto& n : shots->match.notes) context.out << "Note: " << n << "\n";
                }
            }
            if (!a->camera_out.empty()) {
                const eval::Viewpoint& first = eval::commonCamera(*shots);
                eval::CameraIntrinsics camera;
                camera.matrix << first.fx, 0, first.cx, 0, first.fy, first.cy, 0, 0, 1;
                eval::writeOpenCvCamera(a->camera_out, camera, first.width, first.height);
                doc["camera"] = a->camera_out;
                if (!context.json) context.out << "The screenshots' camera: " << a->camera_out << "\n";
            }
            if (context.json) context.out << doc.dump(2) << "\n";
            return shots && (missing || !shots->match.unmatched.empty()) ? 1 : 0;
        };
    });
}

}  // namespace mrc::cli
