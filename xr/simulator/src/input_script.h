// The headless input timeline (docs/headset-simulator.md, "Input script"): keyframes of head and
// controller poses, buttons and axes; session events at given frames; the frames to capture and
// those of headset screenshots.
// Poses are interpolated between keyframes (positions linearly, orientations by slerp), axes
// linearly, buttons hold the last keyframe's value.
#pragma once

#include "devices.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace mrc::xrsim {

struct ScriptEvent {
    enum class Type { LoseSession, RequestExit, ResetReferenceSpace, MoveAnchor };
    std::uint64_t frame = 0;
    Type type = Type::RequestExit;
    std::string anchor;                                       // MoveAnchor: a UUID, or "*" for every saved anchor
    Eigen::Vector3d translation_m = Eigen::Vector3d::Zero();  // MoveAnchor: added to its position in STAGE
    double yaw_deg = 0.0;                                     // MoveAnchor: turned about +y, in place
};

class InputScript {
public:
    // Throws std::runtime_error naming the file and the JSON field ("keyframes[2].head.position").
    static InputScript load(const std::filesystem::path& path, double head_height_m);
    static InputScript parse(const nlohmann::json& json, const std::string& where, double head_height_m);

    DeviceState at(std::uint64_t frame) const;
    std::vector<ScriptEvent> eventsAt(std::uint64_t frame) const;
    bool captures(std::uint64_t frame) const { return capture_frames_.count(frame) != 0; }
    // A headset screenshot at this frame (the left eye, named by the time as a Meta Quest names it).
    bool screenshots(std::uint64_t frame) const { return screenshot_frames_.count(frame) != 0; }
    std::uint64_t lastFrameOfInterest() const;  // the last keyframe, event or capture

private:
    struct Keyframe {
        std::uint64_t frame = 0;
        DeviceState state;
    };
    std::vector<Keyframe> keyframes_;
    std::vector<ScriptEvent> events_;
    std::set<std::uint64_t> capture_frames_, screenshot_frames_;
};

}  // namespace mrc::xrsim
